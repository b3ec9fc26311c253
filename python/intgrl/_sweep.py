"""Model.sweep: many runs of one model, one row of metrics per run.

INTERIM until issue 15's sweep engine (runtime/sweep/) lands: the points of
grid and list axes are made here and run by the extension on a pool of C++
threads (_intgrl.run_points, on Model::Run), and the metrics are reduced by
_metrics.py. Random sampling is the sweep engine's and is refused until
then. With a Dask client the points go to its workers in chunks.
"""

from __future__ import annotations

import functools
import itertools
import os

import numpy as np

from . import _intgrl
from ._diagnostics import IntgrlError, diagnostics_from
from ._metrics import parse_metrics

_BATCH = 256  # points run at once: bounds the columns held in memory


def _axes(grid, list_):
    """(names, points): the grid's product (first name outermost), then the
    lists' values taken together, as one table of points."""
    names, factors = [], []
    for name, values in dict(grid or {}).items():
        names.append(str(name).upper())
        factors.append([(float(v),) for v in values])
    if list_:
        lists = {str(k).upper(): [float(v) for v in vs] for k, vs in dict(list_).items()}
        lengths = {len(v) for v in lists.values()}
        if len(lengths) != 1:
            raise ValueError(f"list: every name needs as many values ({', '.join(f'{k}: {len(v)}' for k, v in lists.items())})")
        names += list(lists)
        factors.append(list(zip(*lists.values())))
    if not names:
        raise ValueError("sweep: give grid={NAME: [values]} or list={NAME: [values]}")
    if len(set(names)) != len(names):
        raise ValueError(f"sweep: a name is swept twice: {names}")
    points = [tuple(itertools.chain.from_iterable(p)) for p in itertools.product(*factors)]
    return names, points


def _rows(handle, overrides, method, tier, names, points, metrics, jobs, first_run):
    """The rows of `points`: [RUN, values..., metrics...] per run, in order."""
    record = sorted({v for m in metrics for v in m.variables if v != "TIME"})
    rows = []
    run = first_run
    for start in range(0, len(points), _BATCH):
        batch = [list(p) for p in points[start:start + _BATCH]]
        outcomes = _intgrl.run_points(handle, overrides, method, tier, names, batch, record, jobs)
        for point, (status, raw, runs) in zip(batch, outcomes):
            if status == "interrupted":
                raise KeyboardInterrupt
            if status != "ok":
                values = ", ".join(f"{n}={v:g}" for n, v in zip(names, point))
                diagnostics = diagnostics_from(raw)
                errors = [d.message for d in diagnostics if d.severity == "error"]
                raise IntgrlError(f"sweep: the run at {values} failed ({status}): "
                                  f"{errors[0] if errors else status}", diagnostics)
            for _, time, columns in runs:
                rows.append([run] + point + [m.value(time, columns) for m in metrics])
                run += 1
    return rows


def _frame(names, metrics, rows):
    import pandas as pd

    columns = ["RUN"] + names + [m.name for m in metrics]
    df = pd.DataFrame(rows, columns=columns)
    df["RUN"] = df["RUN"].astype(np.int64)
    return df


def sweep(model, *, grid, list, random, samples, seed, metrics, set, method, jobs, client, tier):
    return _sweep(model, grid, list, random, samples, seed, metrics, set, method, jobs, client, tier)


def _sweep(model, grid, lists, random, samples, seed, metrics, overrides, method, jobs, client, tier):
    from ._model import _choice, _TIERS, _upper_set

    if random is not None or samples is not None or seed is not None:
        raise NotImplementedError("sweep: random=, samples= and seed= come with intgrl's sweep engine "
                                  "(issue 15), which this build does not have yet; use grid= or list=")
    names, points = _axes(grid, lists)
    parsed = parse_metrics(metrics)
    taken = {"RUN", *names}
    for m in parsed:
        if m.name in taken:
            raise ValueError(f"metric {m.name}: the name is a column already (RUN or a swept name)")
        taken.add(m.name)
        known = set(model.variables)
        for v in m.variables:
            if v not in known:
                import difflib

                near = difflib.get_close_matches(v, sorted(known), n=3)
                hint = f"; did you mean {', '.join(near)}?" if near else ""
                raise ValueError(f"metric {m.name}: {v} is not a variable of {model.name}{hint}")
    overrides = _upper_set(overrides)
    method = "" if method is None else str(method).upper()
    tier = _choice("tier", tier, _TIERS) or "auto"
    model._check_set_names(overrides)
    model._check_set_names({n: 0.0 for n in names}, "sweep")
    problems = model._handle.check_options({**overrides, **{n: p for n, p in zip(names, points[0])}}, method)
    if problems:
        raise IntgrlError("sweep: the runs cannot start", diagnostics_from(problems))
    if client is not None:
        return _frame(names, parsed, _dask_rows(model, client, overrides, method, tier, names, points, metrics))
    jobs = (os.cpu_count() or 1) if jobs is None else int(jobs)
    if jobs < 1:
        raise ValueError("jobs must be 1 or more")
    return _frame(names, parsed, _rows(model._handle, overrides, method, tier, names, points, parsed, jobs, 1))


# ---- Dask ----

@functools.lru_cache(maxsize=8)
def _worker_model(name, text, options):
    """The model on a Dask worker, loaded once per worker process (the cache
    is the worker's own) from the text that travelled."""
    from ._model import loads

    return loads(name, text, **dict(options))


def _dask_chunk(name, text, options, overrides, method, tier, names, points, metric_texts):
    model = _worker_model(name, text, options)
    metrics = parse_metrics(metric_texts)
    return _rows(model._handle, overrides, method, tier, names, points, metrics, 1, 1)


def _dask_rows(model, client, overrides, method, tier, names, points, metrics):
    if model.text is None:
        raise ValueError("sweep: this model has no text to send to the workers")
    workers = max(1, len(client.scheduler_info().get("workers", {})))
    size = max(1, -(-len(points) // (4 * workers)))
    chunks = [points[i:i + size] for i in range(0, len(points), size)]
    options = tuple(sorted(model._options.items()))
    futures = [client.submit(_dask_chunk, model.name, model.text, options, overrides, method, tier, names, chunk,
                             dict(metrics or {}), pure=False) for chunk in chunks]
    rows = []
    for part in client.gather(futures):  # in submission order, whatever finished first
        rows += part
    for i, row in enumerate(rows):  # RUN counts over the whole sweep, as locally
        row[0] = i + 1
    return rows
