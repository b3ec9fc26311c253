"""Shared fixtures of the Python module's tests (run by ctest: python/CMakeLists.txt
sets PYTHONPATH to build/python and INTGRL_BINARY to the command line)."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SINE = ROOT / "examples" / "thesis" / "appendix_b_sine.csmp"

# A listing with a PARAM family of two runs: Y = INTGRL(0, K) is K*TIME
# (RKS integrates a constant rate exactly, to rounding).
FAMILY = """\
TITLE FAMILY OF TWO
PARAM K=(1.0,2.0)
Y = INTGRL(0.0, K)
TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.25
PRINT Y
END
STOP
"""


@pytest.fixture(scope="session")
def intgrl_binary():
    path = os.environ.get("INTGRL_BINARY", str(ROOT / "build" / "intgrl"))
    if not os.path.exists(path):
        pytest.skip(f"no intgrl binary at {path}")
    return path


@pytest.fixture(scope="session")
def sine_model():
    import intgrl

    return intgrl.load(SINE)
