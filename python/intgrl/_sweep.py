"""Model.sweep: many runs of one model, one row of metrics per run.

The sweep is the C++ engine of `intgrl sweep` (intgrl/sweep.h, bound as
_intgrl.prepare_sweep): the run list (grids, lists, random draws from a
seed), the metric language, the threads and the RUN order are that one
implementation's, so a sweep here and the same sweep on the command line
give the same rows, bit for bit. This file turns Python's arguments into
the command line's axis texts and the engine's columns into a DataFrame;
with a Dask client, it sends chunks of point indices to the workers, which
run them with the same engine (a point's values depend only on its index
and the seed, never on which worker runs it).
"""

from __future__ import annotations

import functools
import math
import os

import numpy as np

from . import _intgrl
from ._diagnostics import IntgrlError, MetricError, diagnostics_from


def _number_text(name, value, what):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{what}: the values of {name} must be numbers, not {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{what}: {name} = {v} is not a finite number")
    return repr(v)  # the shortest text that reads back as v: the engine gets v exactly


def _values_text(name, values, what):
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"{what}: {name} needs a list of values, not {values!r}")
    texts = [_number_text(name, v, what) for v in values]
    if not texts:
        raise ValueError(f"{what}: {name} has no values")
    return f"{name}=" + ",".join(texts)


def _axes(grid, lists, random):
    """The engine's axes, (kind, NAME=text, together, option), outermost
    first: the grid's names in order, the paired lists, then the random
    names (one factor of `samples` points, the innermost loop)."""
    axes = []
    for name, values in dict(grid or {}).items():
        key = str(name).upper()
        if isinstance(values, str):  # "FROM:TO:COUNT", as --grid
            axes.append(("grid", f"{key}={''.join(values.split())}", False, "grid"))
        else:  # the values themselves, as --list
            axes.append(("list", _values_text(key, values, "grid"), False, "grid"))
    for i, (name, values) in enumerate(dict(lists or {}).items()):
        axes.append(("list", _values_text(str(name).upper(), values, "list"), i > 0, "list"))
    for name, dist in dict(random or {}).items():
        if not isinstance(dist, str):
            raise TypeError(f"random: the distribution of {name} is text such as 'uniform(0.1,0.3)', "
                            f"not {dist!r}")
        axes.append(("random", f"{str(name).upper()}={dist}", False, "random"))
    if not axes:
        raise ValueError("sweep: give grid={NAME: [values] or 'FROM:TO:COUNT'}, list={NAME: [values]} or "
                         "random={NAME: 'uniform(a,b)'} with samples=N")
    return axes


def _random_options(random, samples, seed, lhs):
    if random:
        if samples is None:
            raise ValueError("sweep: random= needs samples=N, how many points to draw")
        if int(samples) != samples or samples < 1:
            raise ValueError(f"sweep: samples={samples!r} must be a whole number from 1 up")
    else:
        for what, value in (("samples", samples), ("seed", seed)):
            if value is not None:
                raise ValueError(f"sweep: {what}= is for random=: no name is drawn at random")
        if lhs:
            raise ValueError("sweep: lhs=True is for random=: no name is drawn at random")
    seed = 1 if seed is None else seed
    if int(seed) != seed or not 0 <= seed < 2 ** 64:
        raise ValueError(f"sweep: seed={seed!r} must be a whole number from 0 to 2**64-1")
    return (0 if samples is None else int(samples)), int(seed), bool(lhs)


def _metric_texts(metrics):
    texts = []
    for name, text in dict(metrics or {}).items():
        if not isinstance(text, str):
            raise TypeError(f"metrics: {name} must be text such as 'max(abs(THCOM-TH))', not {text!r}")
        texts.append(f"{name}={text}")
    return texts


def _prepare(handle, spec):
    """The engine's Sweep for `spec` (a dict of the engine's options), or
    the error it was refused for."""
    args = _intgrl.SweepArgs()
    for key, value in spec.items():
        setattr(args, key, value)
    sweep, problem, message, raw = _intgrl.prepare_sweep(handle, args)
    if sweep is not None:
        return sweep
    diagnostics = diagnostics_from(raw)
    if problem == "metric":
        raise MetricError(f"sweep: {message}", diagnostics)
    if problem == "listing":
        raise IntgrlError(f"sweep: {message}", diagnostics)
    raise ValueError(f"sweep: {message}")


def _frame(parts):
    """One DataFrame from the engine's column dicts (one per chunk, in RUN
    order)."""
    import pandas as pd

    order = parts[0]["order"]
    data = {}
    for name in order:
        columns = [p["columns"][name] for p in parts]
        if isinstance(columns[0], list):  # ERROR: text
            data[name] = pd.Series([e for c in columns for e in c], dtype=object)
        else:
            data[name] = np.concatenate(columns) if len(columns) > 1 else columns[0]
    return pd.DataFrame(data, columns=order)


def _check_ended(parts, model):
    """Raises for the first part (in RUN order) that did not end well: a
    KeyboardInterrupt, or an IntgrlError with the rows made before."""
    for i, part in enumerate(parts):
        status = part["status"]
        if status == "ok":
            continue
        if status == "interrupted":
            raise KeyboardInterrupt
        raise IntgrlError(f"sweep of {model.name}: {part['failure']} (stopped at the first failed run; "
                          "keep_going=True records failures in an ERROR column and goes on)",
                          diagnostics_from(part["diagnostics"]), _frame(parts[:i + 1]))


def sweep(model, *, grid, list, random, samples, seed, lhs, metrics, set, method, jobs, client, tier,
          keep_going, max_steps, timeout):
    from ._model import _choice, _TIERS, _upper_set

    axes = _axes(grid, list, random)
    samples, seed, lhs = _random_options(random, samples, seed, lhs)
    overrides = _upper_set(set)
    model._check_set_names(overrides)
    model._check_set_names({text.split("=", 1)[0]: 0.0 for _, text, _, _ in axes}, "sweep")
    spec = dict(axes=axes, samples=samples, seed=seed, lhs=lhs, metrics=_metric_texts(metrics),
                metric_source="metrics", set=overrides, method="" if method is None else str(method).upper(),
                tier=_choice("tier", tier, _TIERS) or "auto", max_steps=int(max_steps), timeout=float(timeout),
                keep_going=bool(keep_going))
    handle = _prepare(model._handle, spec)
    if client is not None:
        parts = _dask_parts(model, client, spec, handle.size)
    else:
        jobs = (os.cpu_count() or 1) if jobs is None else int(jobs)
        if jobs < 1:
            raise ValueError("jobs must be 1 or more")
        parts = [handle.run(None, jobs)]
    _check_ended(parts, model)
    return _frame(parts)


# ---- Dask ----

@functools.lru_cache(maxsize=8)
def _worker_model(name, text, options):
    """The model on a Dask worker, loaded once per worker process (the cache
    is the worker's own) from the text that travelled."""
    from ._model import loads

    return loads(name, text, **dict(options))


def _dask_chunk(name, text, options, spec, points):
    """A worker's share: the points given (0-based indices), run by the same
    engine; the engine's column dict."""
    model = _worker_model(name, text, options)
    return _prepare(model._handle, spec).run(points, 1)


def _dask_parts(model, client, spec, size):
    if model.text is None:
        raise ValueError("sweep: this model has no text to send to the workers")
    workers = max(1, len(client.scheduler_info().get("workers", {})))
    chunk = max(1, -(-size // (4 * workers)))
    options = tuple(sorted(model._options.items()))
    futures = [client.submit(_dask_chunk, model.name, model.text, options, spec,
                             [*range(start, min(start + chunk, size))], pure=False)
               for start in range(0, size, chunk)]
    return client.gather(futures)  # in submission order, whatever finished first
