"""Model.sweep: rows in RUN order, the same for any jobs, a Dask cluster and
locally, metrics equal to the same reduction of Model.run's arrays."""

import numpy as np
import pytest

import intgrl
from conftest import SINE

MU = [0.0, 0.1, 0.2, 0.3]
EMAX = {"EMAX": "max(abs(THCOM-TH))"}


def test_rows_are_the_runs_in_order_with_their_metrics(sine_model):
    s = sine_model.sweep(grid={"MU": MU}, metrics=EMAX, set={"K1": 30}, jobs=2)
    assert list(s.columns) == ["RUN", "MU", "EMAX"]
    assert list(s["RUN"]) == [1, 2, 3, 4] and list(s["MU"]) == MU
    for mu, emax in zip(MU, s["EMAX"]):
        # The same reduction, by hand, of an ordinary run's arrays.
        r = sine_model.run(set={"K1": 30, "MU": mu})
        assert emax == np.max(np.abs(r["THCOM"] - r["TH"]))
    # At the listing's MU = 0.3 the PRINT-grid maximum is the thesis's
    # 0.02417 (Fig. 4.24); over every output point it can only be larger.
    assert s["EMAX"].iloc[-1] >= 0.02417 - 0.000005


def test_jobs_two_equals_jobs_one(sine_model):
    grid = {"MU": MU, "G1": [30.0, 500.0]}
    one = sine_model.sweep(grid=grid, metrics={**EMAX, "THEND": "final(TH)"}, set={"K1": 30}, jobs=1)
    two = sine_model.sweep(grid=grid, metrics={**EMAX, "THEND": "final(TH)"}, set={"K1": 30}, jobs=2)
    assert one.equals(two)
    # The grid's first name is the outer loop.
    assert list(one["MU"]) == [0.0, 0.0, 0.1, 0.1, 0.2, 0.2, 0.3, 0.3]
    assert list(one["G1"]) == [30.0, 500.0] * 4


def test_list_takes_values_together(sine_model):
    s = sine_model.sweep(list={"K1": [15, 30], "G1": [30, 500]}, metrics=EMAX)
    assert list(zip(s["K1"], s["G1"])) == [(15.0, 30.0), (30.0, 500.0)]


def test_mistakes_are_named(sine_model):
    with pytest.raises(ValueError, match="THCOM"):
        sine_model.sweep(grid={"MU": MU}, metrics={"E": "max(abs(THCOMM-TH))"})
    with pytest.raises(ValueError, match="REDUCER"):
        sine_model.sweep(grid={"MU": MU}, metrics={"E": "abs(TH)"})
    with pytest.raises(intgrl.IntgrlError, match="MUU"):
        sine_model.sweep(grid={"MUU": MU}, metrics=EMAX)


TINY = """\
PARAM K=1.0
Y = INTGRL(0.0, K)
TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.25
PRINT Y
END
STOP
"""


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4


def test_ten_thousand_runs_do_not_grow_the_process():
    m = intgrl.loads("tiny.csmp", TINY)
    values = np.linspace(0.0, 1.0, 10000)
    m.sweep(grid={"K": values[:2000]}, metrics={"YEND": "final(Y)"}, jobs=2)  # warm up
    before = resident_kib()
    s = m.sweep(grid={"K": values}, metrics={"YEND": "final(Y)"}, jobs=2)
    grown = resident_kib() - before
    assert len(s) == 10000
    # Y = K*TIME, so final(Y) = K at TIME = 1 (RKS is exact for a constant
    # rate, to rounding).
    assert np.allclose(s["YEND"].to_numpy(), s["K"].to_numpy(), rtol=1e-13, atol=1e-15)
    # The 10,000 rows are 240 KB; no run's series is kept (the engine reduces
    # the metrics while each run goes).
    assert grown < 8 * 1024, f"grew {grown} KiB"


def test_dask_local_cluster_gives_the_same_frame(sine_model):
    distributed = pytest.importorskip("distributed")
    grid = {"MU": MU, "G1": [30.0, 500.0]}
    local = sine_model.sweep(grid=grid, metrics=EMAX, set={"K1": 30})
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        remote = sine_model.sweep(grid=grid, metrics=EMAX, set={"K1": 30}, client=client)
        # Each worker loaded the model once, from the text that travelled.
        loads = client.run(lambda: __import__("intgrl._sweep", fromlist=["x"])._worker_model.cache_info().misses)
    assert remote.equals(local)
    assert max(loads.values()) == 1 and sum(loads.values()) >= 1
