"""intgrl: run IBM CSMP III and DSL/VS simulation listings from Python.

    import intgrl
    m = intgrl.load("examples/thesis/appendix_b_sine.csmp")
    r = m.run(set={"K1": 30, "G1": 500})
    err = r["THCOM"] - r["TH"]            # numpy float64 arrays at r.time
    df = r.to_pandas()                    # indexed by TIME
    s = m.sweep(grid={"MU": [0.1, 0.2, 0.3]}, metrics={"EMAX": "max(abs(THCOM-TH))"})

load(path, ...), loads(name, text, ...)
    compile a listing once: a Model (immutable, thread-safe)
Model.run(set=, method=, vars=)
    run it: a Result (numpy columns, .to_pandas(), .stats, .runs)
Model.sweep(grid=, random=, samples=, seed=, metrics=, set=, jobs=, client=)
    many runs: a pandas DataFrame, one row per run, from the engine of
    `intgrl sweep` (the same run list, metrics and RUN order, bit for bit)
IntgrlError
    a listing with errors or a failed run; .diagnostics lists Diagnostic
    (code, severity, file, line, column, message, notes); MetricError, a
    sweep metric that does not parse (also a ValueError)

Runs release the GIL; Ctrl-C stops a run at its next step. docs/python.md
in the intgrl sources describes the module.
"""

import sys as _sys

try:
    import numpy as _numpy  # noqa: F401  (the results are numpy arrays)
except ImportError as _e:
    raise ImportError(
        f"intgrl needs numpy, which {_sys.executable} does not have: use Debian's /usr/bin/python3 "
        "with python3-numpy and python3-pandas (bash .ci/install-deps), or build intgrl with "
        "-DPython3_EXECUTABLE=<a python3 that has them>") from _e

try:
    from ._intgrl import jit_available
except ImportError as _e:
    import glob as _glob
    import os as _os

    _built = [_os.path.basename(f) for f in _glob.glob(_os.path.join(_os.path.dirname(__file__), "_intgrl*.so"))]
    raise ImportError(
        f"intgrl's extension does not load in {_sys.executable} (Python "
        f"{_sys.version_info.major}.{_sys.version_info.minor}); this package has {_built or 'none'}: "
        "it is built for the Python cmake found (by default /usr/bin/python3)") from _e

from ._diagnostics import Diagnostic, DiagnosticNote, IntgrlError, MetricError
from ._model import Model, load, loads
from ._result import Result

__all__ = ["load", "loads", "Model", "Result", "Diagnostic", "DiagnosticNote", "IntgrlError", "MetricError",
           "jit_available"]
