"""The module's numbers are the command line's, bit for bit: `intgrl run --csv`
writes shortest round-trip numbers, so float() of each field is the double the
engine computed, and must equal the array's value exactly."""

import csv
import subprocess

import numpy as np
import pytest

import intgrl
from conftest import FAMILY, SINE


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(x) for x in row] for row in rows[1:]])
    return header, values


def test_single_run_equals_the_cli_csv(intgrl_binary, tmp_path):
    out = tmp_path / "sine.csv"
    subprocess.run([intgrl_binary, "run", str(SINE), "--set", "K1=30", "--csv", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    header, values = read_csv(out)
    r = intgrl.load(SINE).run(set={"K1": 30})
    assert header == ["TIME"] + r.names
    assert np.array_equal(values[:, 0], r.time)
    for j, name in enumerate(r.names, start=1):
        assert np.array_equal(values[:, j], r[name]), name


def test_family_equals_the_cli_csv_with_its_run_column(intgrl_binary, tmp_path):
    listing = tmp_path / "family.csmp"
    listing.write_text(FAMILY)
    out = tmp_path / "family.csv"
    subprocess.run([intgrl_binary, "run", str(listing), "--csv", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    header, values = read_csv(out)
    r = intgrl.load(listing).run()
    assert header == ["RUN", "TIME", "Y"]
    assert len(r.runs) == 2 and [x.run_number for x in r.runs] == [1, 2]
    assert np.array_equal(values[:, 0], r.run)
    assert np.array_equal(values[:, 1], r.time)
    assert np.array_equal(values[:, 2], r["Y"])
    # Y = K*TIME, K = 1 and 2 (to rounding: RKS's stages sum fractions of DELT).
    for run, k in zip(r.runs, (1.0, 2.0)):
        assert np.allclose(run["Y"], k * run.time, rtol=1e-14, atol=1e-15)
        assert run.family == ("K", k)


def test_to_pandas_indexes(sine_model):
    import pandas as pd

    df = sine_model.run(set={"K1": 30}, vars=["TH", "THCOM"]).to_pandas()
    assert isinstance(df.index, pd.Index) and df.index.name == "TIME"
    assert list(df.columns) == ["TH", "THCOM"]
    fam = intgrl.loads("family.csmp", FAMILY).run().to_pandas()
    assert fam.index.names == ["RUN", "TIME"]
    assert fam.loc[(2, 1.0), "Y"] == pytest.approx(2.0, rel=1e-14)  # K*TIME, to rounding


def test_vars_records_variables_that_are_not_output(sine_model):
    r = sine_model.run(vars=["X", "XDOT"])
    assert r.names == ["X", "XDOT"]
    assert "TH" not in r
    assert len(r["X"]) == len(r.time)


def test_stats_count_the_steps(sine_model):
    r = sine_model.run()
    # FINTIM = 1.0 in fixed steps of DELT = 0.0001 (METHOD RK5): 10000 steps.
    assert r.stats["steps"] == 10000 and r.stats["runs"] == 1


def test_ibm_float_equals_the_cli_csv(intgrl_binary, tmp_path):
    # --ibm-float truncates every REAL to an S/360 short hexadecimal float:
    # other numbers than the double run, the same ones as the command line.
    out = tmp_path / "sine_ibm.csv"
    subprocess.run([intgrl_binary, "run", str(SINE), "--ibm-float", "--csv", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    header, values = read_csv(out)
    r = intgrl.load(SINE, ibm_float=True).run()
    assert header == ["TIME"] + r.names
    for j, name in enumerate(r.names, start=1):
        assert np.array_equal(values[:, j], r[name]), name
    double = intgrl.load(SINE).run()
    assert not np.array_equal(double["TH"], r["TH"])
    assert np.allclose(double["TH"], r["TH"], atol=1e-4)
