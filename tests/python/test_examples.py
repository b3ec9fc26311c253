"""examples/python run as a user would, and write their PNGs."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = ROOT / "examples" / "python"


def run_example(name, outdir):
    return subprocess.run([sys.executable, str(EXAMPLES / name), str(outdir)], check=True,
                          capture_output=True, text=True).stdout


def test_figures_4_23_and_4_24(tmp_path):
    pytest.importorskip("matplotlib")
    out = run_example("thesis_fig_4_23_4_24.py", tmp_path)
    # The thesis's printed maxima (Figs. 4.23, 4.24: 0.09086, 0.02417 rad),
    # within two units of their fifth decimal (test_thesis.py says why 4.23
    # is 1.6 units off).
    found = dict(re.findall(r"Fig\. (4\.2[34]): max \|THCOM-TH\| = ([0-9.]+) rad", out))
    assert abs(float(found["4.23"]) - 0.09086) <= 2e-5 and abs(float(found["4.24"]) - 0.02417) <= 2e-5
    for f in ("fig_4_23.png", "fig_4_24.png"):
        assert (tmp_path / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_mu_sweep(tmp_path):
    pytest.importorskip("matplotlib")
    import pandas as pd

    import intgrl
    import numpy as np

    run_example("mu_sweep.py", tmp_path)
    table = pd.read_csv(tmp_path / "mu_sweep.csv", float_precision="round_trip")
    assert list(table.columns) == ["RUN", "MU", "EMAX", "EEND"] and len(table) == 9
    assert list(table["MU"]) == [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]
    # A row is what an ordinary run gives (the CSV keeps round-trip digits).
    r = intgrl.load(ROOT / "examples" / "thesis" / "appendix_b_sine.csmp").run(set={"K1": 30, "MU": 0.3})
    assert table["EMAX"][6] == np.max(np.abs(r["THCOM"] - r["TH"]))
    assert (tmp_path / "mu_sweep.png").read_bytes()[:4] == b"\x89PNG"


def test_notebook_code_runs_as_a_script(tmp_path):
    # CI has no Jupyter (jupyter-nbconvert would add many packages and
    # minutes): the notebook's code cells are run in order as one script.
    pytest.importorskip("matplotlib")
    import json

    notebook = json.loads((EXAMPLES / "gimbal.ipynb").read_text())
    script = "\n\n".join("".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "code")
    (tmp_path / "gimbal.py").write_text(script)
    import intgrl

    package_dir = str(pathlib.Path(intgrl.__file__).resolve().parents[1])
    out = subprocess.run([sys.executable, "gimbal.py"], cwd=tmp_path, check=True, capture_output=True,
                         text=True, env={**os.environ, "INTGRL_ROOT": str(ROOT), "PYTHONPATH": package_dir}).stdout
    found = dict(re.findall(r"Fig\. (4\.2[34]): max \|THCOM-TH\| = ([0-9.]+) rad", out))
    assert abs(float(found["4.23"]) - 0.09086) <= 2e-5 and abs(float(found["4.24"]) - 0.02417) <= 2e-5
    for f in ("fig_4_23.png", "fig_4_24.png", "mu_sweep.png"):
        assert (tmp_path / "notebook_out" / f).read_bytes()[:4] == b"\x89PNG"
