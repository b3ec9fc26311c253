"""Model.sweep is the engine of `intgrl sweep`: the same run list (grids,
lists, random draws from a seed), metrics and RUN order. The command line is
another front end of that engine, so its CSV is what the DataFrame must
equal bit for bit (its numbers are shortest round-trip text, so read back
they are the doubles it computed); the values themselves are checked against
independent sources: the thesis's printed errors, and the draws recomputed
here from the generator's published definition (docs/sweeps.md,
runtime/sweep/counter_random.h)."""

import io
import subprocess

import numpy as np
import pandas as pd
import pytest

import intgrl
from conftest import FAMILY, SINE

EMAX = "max(abs(THCOM-TH))"
# The error on the PRINT grid alone (every 0.01 s; the output points are
# every 0.001 s): |THCOM-TH| times 1 where TIME is a multiple of 0.01, else 0.
EPRINT = "max(abs(THCOM-TH)*(ABS(TIME*100.0-ANINT(TIME*100.0)).LT.1.0E-6))"


def cli_sweep(binary, listing, *options):
    """The command line's results table as a DataFrame, numbers read back
    exactly."""
    done = subprocess.run([binary, "sweep", str(listing), "--quiet", *options], check=True,
                          capture_output=True, text=True)
    return pd.read_csv(io.StringIO(done.stdout), float_precision="round_trip")


def assert_same_numbers(frame, cli):
    assert list(frame.columns) == list(cli.columns)
    for name in cli.columns:
        if name == "ERROR":
            assert [e or "" for e in frame[name]] == [("" if pd.isna(e) else e) for e in cli[name]]
            continue
        a, b = frame[name].to_numpy(dtype=float), cli[name].to_numpy(dtype=float)
        # Bit for bit: equal as doubles, NaN (an empty metric) where the CLI has an empty field.
        assert np.array_equal(a, b, equal_nan=True), name


def test_thesis_errors_through_a_sweep_metric(sine_model):
    s = sine_model.sweep(grid={"G1": [30, 500]}, set={"K1": 30}, metrics={"EPRINT": EPRINT, "EMAX": EMAX})
    k30, g500 = s["EPRINT"]
    # Thesis Figs. 4.23/4.24: 0.09086 for K1 = G1 = 30 (intgrl and the
    # independent reference simulation are 1.6 units of the fifth decimal
    # above it, test_thesis.py), 0.02417 for G1 = 500, on the 0.01 grid.
    assert abs(k30 - 0.09086) <= 2e-5
    assert round(g500, 5) == 0.02417
    # Over every output point the maximum can only be larger.
    assert (s["EMAX"] >= s["EPRINT"]).all()


def test_grid_sweep_equals_the_cli_csv(sine_model, intgrl_binary):
    metrics = {"EMAX": EMAX, "EEND": "final(THCOM-TH)", "TPEAK": "argmax(TH)", "TH05": "at(0.5, TH)",
               "IAE": "integral(abs(THCOM-TH))", "TCROSS": "cross(TH, 0.1)", "NEVER": "cross(TH, 99.0)"}
    s = sine_model.sweep(grid={"K1": "10:40:4", "MU": [0.1, 0.3]}, metrics=metrics, jobs=2)
    cli = cli_sweep(intgrl_binary, SINE, "--grid", "K1=10:40:4", "--list", "MU=0.1,0.3", "-j", "2",
                    *[f"--metric={n}={t}" for n, t in metrics.items()])
    assert_same_numbers(s, cli)
    # The grid's first name is the outer loop; FROM:TO:COUNT includes both ends.
    assert list(s["K1"]) == [10.0, 10.0, 20.0, 20.0, 30.0, 30.0, 40.0, 40.0]
    assert list(s["RUN"]) == list(range(1, 9))
    # A metric with no value (TH never reaches 99) is NaN, an empty field in the CSV.
    assert s["NEVER"].isna().all()


def test_random_sweep_equals_the_cli_csv(sine_model, intgrl_binary):
    random = {"MU": "uniform(0.1,0.3)", "G1": "lognormal(5.5,0.5)", "K1": "triangular(20,30,40)"}
    s = sine_model.sweep(grid={"PERIOD": [0.5, 1.0]}, random=random, samples=6, seed=2718,
                         metrics={"EMAX": EMAX}, jobs=2)
    cli = cli_sweep(intgrl_binary, SINE, "--list", "PERIOD=0.5,1.0", *[f"--random={n}={d}" for n, d in random.items()],
                    "--samples", "6", "--seed", "2718", "--metric", f"EMAX={EMAX}")
    assert_same_numbers(s, cli)
    assert len(s) == 12


def test_latin_hypercube_equals_the_cli_csv(sine_model, intgrl_binary):
    s = sine_model.sweep(random={"MU": "uniform(0,0.4)"}, samples=10, seed=5, lhs=True, metrics={"EMAX": EMAX})
    cli = cli_sweep(intgrl_binary, SINE, "--random", "MU=uniform(0,0.4)", "--samples", "10", "--seed", "5", "--lhs",
                    "--metric", f"EMAX={EMAX}")
    assert_same_numbers(s, cli)
    # One value in each tenth of (0, 0.4).
    assert sorted(int(mu / 0.04) for mu in s["MU"]) == list(range(10))


def test_listing_runs_and_keep_going_equal_the_cli_csv(tmp_path, intgrl_binary):
    # FAMILY makes two runs per point (K = 1, 2; Y = K*TIME): LISTING_RUN.
    listing = tmp_path / "family.csmp"
    listing.write_text(FAMILY)
    m = intgrl.load(listing)
    s = m.sweep(grid={"FINTIM": [1.0, 2.0]}, metrics={"YEND": "final(Y)"})
    cli = cli_sweep(intgrl_binary, listing, "--list", "FINTIM=1,2", "--metric", "YEND=final(Y)")
    assert_same_numbers(s, cli)
    assert list(s["LISTING_RUN"]) == [1, 2, 1, 2]
    # Y = K*FINTIM at the end (RKS integrates a constant rate exactly, to rounding).
    assert np.allclose(s["YEND"], [1.0, 2.0, 2.0, 4.0], rtol=1e-14)

    # SQRT of a negative number fails the run at its first step.
    failing = tmp_path / "root.csmp"
    failing.write_text("PARAM K=1.0\nY = INTGRL(0.0, SQRT(K))\nTIMER FINTIM=1.0, DELT=0.125, PRDEL=0.25\n"
                       "PRINT Y\nEND\nSTOP\n")
    f = intgrl.load(failing)
    kept = f.sweep(grid={"K": [1.0, -1.0, 4.0]}, metrics={"YEND": "final(Y)"}, keep_going=True)
    cli = cli_sweep(intgrl_binary, failing, "--list", "K=1,-1,4", "--metric", "YEND=final(Y)", "--keep-going")
    assert_same_numbers(kept, cli)
    assert kept["ERROR"][0] == "" and "SQRT" in kept["ERROR"][1].upper() and np.isnan(kept["YEND"][1])
    # Y = SQRT(K)*TIME: 1 and 2 at TIME = 1.
    assert np.allclose(kept["YEND"][[0, 2]], [1.0, 2.0], rtol=1e-14)
    with pytest.raises(intgrl.IntgrlError, match="RUN 2") as e:
        f.sweep(grid={"K": [1.0, -1.0, 4.0]}, metrics={"YEND": "final(Y)"}, jobs=1)
    assert e.value.diagnostics and e.value.diagnostics[0].severity == "error"
    assert list(e.value.result["RUN"]) == [1]  # the rows before the failed run


def splitmix64(x):
    mask = (1 << 64) - 1
    x = (x + 0x9E3779B97F4A7C15) & mask
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & mask
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & mask
    return x ^ (x >> 31)


def uniform_draw(seed, sample, axis):
    """docs/sweeps.md: u is a hash of (seed, sample, the name's place among
    the random names), SplitMix64 chained; u = (top 53 bits + 1/2) / 2**53."""
    def pair(key, counter):
        return splitmix64(key ^ splitmix64(counter))
    word = pair(pair(seed, axis), sample)
    return (float(word >> 11) + 0.5) * 2.0 ** -53


def test_draws_are_the_published_generator_and_depend_on_seed_and_index_only(sine_model):
    kw = dict(random={"MU": "uniform(0.1,0.3)", "K1": "uniform(20,40)"}, samples=5, metrics={"E": "final(TH)"})
    s = sine_model.sweep(grid={"G1": [30, 500]}, seed=42, **kw)
    for row in range(10):
        sample = row % 5  # the random factor is the inner loop: every G1 gets the same 5 draws
        assert s["MU"][row] == 0.1 + (0.3 - 0.1) * uniform_draw(42, sample, 0)
        assert s["K1"][row] == 20.0 + (40.0 - 20.0) * uniform_draw(42, sample, 1)
    # The same seed, the same rows, whatever jobs is; another seed, other draws.
    assert s.equals(sine_model.sweep(grid={"G1": [30, 500]}, seed=42, jobs=1, **kw))
    assert s.equals(sine_model.sweep(grid={"G1": [30, 500]}, seed=42, jobs=2, **kw))
    other = sine_model.sweep(grid={"G1": [30, 500]}, seed=43, **kw)
    assert not np.intersect1d(other["MU"], s["MU"]).size
    # The default seed is the command line's, 1.
    assert sine_model.sweep(**kw).equals(sine_model.sweep(seed=1, **kw))


def test_metric_errors_are_the_cli_diagnostics(sine_model, intgrl_binary):
    with pytest.raises(intgrl.IntgrlError) as e:
        sine_model.sweep(grid={"MU": [0.1]}, metrics={"EMAX": "max(abs(THCOMM-TH))", "E2": "mx(TH)"})
    assert isinstance(e.value, intgrl.MetricError) and isinstance(e.value, ValueError)
    unknown, reducer = e.value.diagnostics
    assert (unknown.code, unknown.file, unknown.line, unknown.column) == ("E1501", "metrics", 1, 14)
    assert unknown.message.endswith("did you mean THCOM?")
    assert reducer.code == "E1502" and "did you mean max?" in reducer.message
    # The command line says the same of the same texts.
    cli = subprocess.run([intgrl_binary, "sweep", str(SINE), "--list", "MU=0.1", "--quiet",
                          "--metric", "EMAX=max(abs(THCOMM-TH))", "--metric", "E2=mx(TH)"],
                         capture_output=True, text=True)
    assert cli.returncode == 64
    assert f"--metric:1:14: error[E1501]: {unknown.message}" in cli.stderr
    assert f"--metric:1:4: error[E1502]: {reducer.message}" in cli.stderr
    assert "^~~~~~" in str(e.value)  # the caret under THCOMM


def test_option_mistakes(sine_model):
    with pytest.raises(ValueError, match="samples"):
        sine_model.sweep(random={"MU": "uniform(0.1,0.3)"}, metrics={"E": EMAX})
    with pytest.raises(ValueError, match="a < b"):
        sine_model.sweep(random={"MU": "uniform(0.3,0.1)"}, samples=3, metrics={"E": EMAX})
    with pytest.raises(ValueError, match="FROM:TO:COUNT"):
        sine_model.sweep(grid={"MU": "0:1"}, metrics={"E": EMAX})
    with pytest.raises(ValueError, match="swept twice"):
        sine_model.sweep(grid={"MU": [0.1]}, random={"mu": "uniform(0,1)"}, samples=2, metrics={"E": EMAX})
    with pytest.raises(ValueError, match="both set and swept"):
        sine_model.sweep(grid={"MU": [0.1]}, set={"MU": 0.2}, metrics={"E": EMAX})
    with pytest.raises(intgrl.IntgrlError, match="THCOM is swept"):
        sine_model.sweep(grid={"THCOM": [0.1]}, metrics={"E": EMAX})


def test_dask_random_sweep_is_the_local_one(sine_model):
    distributed = pytest.importorskip("distributed")
    kw = dict(grid={"G1": [30.0, 500.0]}, random={"MU": "normal(0.2,0.05)"}, samples=7, seed=99,
              metrics={"EMAX": EMAX})
    local = sine_model.sweep(**kw, jobs=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        remote = sine_model.sweep(**kw, client=client)
    # Chunks of point indices ran on two processes; the draws depend on the
    # index and the seed only, so the frame is the same bit for bit.
    assert remote.equals(local)


def test_grid_text_may_have_blanks(sine_model):
    # "FROM:TO:COUNT" with blanks is the same grid: 10, 25, 40.
    s = sine_model.sweep(grid={"K1": " 10 : 40 : 3 "}, metrics={"E": "final(TH)"})
    assert list(s["K1"]) == [10.0, 25.0, 40.0]


def test_lane_width_follows_jobs_as_on_the_command_line(sine_model, intgrl_binary):
    """Model.sweep runs the engine's Sweep.run(points, jobs): its lanes are
    chosen for the threads it runs on as `intgrl sweep -j N` chooses them
    (with AVX-512, 8 lanes on one thread and 4 on two), which the engine's
    own account (Sweep.lanes) and the command line's --stats line say alike;
    and the rows are the same bits whichever width ran them."""
    from intgrl import _sweep

    spec = dict(axes=[("grid", "K1=10:40:6", False, "grid")], samples=0, seed=1, lhs=False,
                metrics=["EMAX=" + EMAX], metric_source="metrics", set={}, method="", tier="auto",
                max_steps=0, timeout=0.0, keep_going=False)
    handle = _sweep._prepare(sine_model._handle, spec)
    for jobs in (1, 2):
        done = subprocess.run([intgrl_binary, "sweep", str(SINE), "--grid", "K1=10:40:6", "--metric", "EMAX=" + EMAX,
                               "--quiet", "--stats", "-j", str(jobs)], check=True, capture_output=True, text=True)
        threads = "1 thread" if jobs == 1 else f"{jobs} threads"
        assert done.stderr == f"intgrl sweep: {handle.lanes(jobs)}, on {threads}\n"
    one = sine_model.sweep(grid={"K1": "10:40:6"}, metrics={"EMAX": EMAX}, jobs=1)
    two = sine_model.sweep(grid={"K1": "10:40:6"}, metrics={"EMAX": EMAX}, jobs=2)
    assert np.array_equal(one["EMAX"].to_numpy(), two["EMAX"].to_numpy())
