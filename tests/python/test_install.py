"""cmake --install puts the package in the prefix's Python path."""

import os
import pathlib
import shutil
import subprocess
import sys

import pytest


def test_installed_package_imports_and_runs(tmp_path):
    build = os.environ.get("INTGRL_BUILD_DIR")
    cmake = shutil.which("cmake")
    if not build or not cmake:
        pytest.skip("needs INTGRL_BUILD_DIR (set by ctest) and cmake")
    subprocess.run([cmake, "--install", build, "--component", "python", "--prefix", str(tmp_path)], check=True,
                   stdout=subprocess.DEVNULL)
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = tmp_path / "lib" / version / "site-packages"
    assert (site / "intgrl" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    listing = pathlib.Path(__file__).resolve().parents[2] / "examples" / "thesis" / "appendix_b_sine.csmp"
    code = ("import intgrl, sys; r = intgrl.load(sys.argv[1]).run(set={'K1': 30}); "
            "print(intgrl.__file__); print(len(r.time))")
    out = subprocess.run([sys.executable, "-c", code, str(listing)], env=env, check=True, capture_output=True,
                         text=True).stdout.split()
    assert out[0].startswith(str(site)) and out[1] == "1001"
