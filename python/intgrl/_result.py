"""The results of Model.run: numpy columns, and pandas on request."""

from __future__ import annotations

import difflib

import numpy as np


class Result:
    """The output points of a run (or of every run of a listing).

    r.time          numpy float64 array: the output points (the union of the
                    PRINT, SAVE and OUTPUT grids, as `intgrl run --csv` has them)
    r["TH"]         numpy float64 array of TH at r.time (KeyError, with the
                    nearest names, for a name not recorded)
    r.names         the recorded variables, in the CSV's order (TIME not among them)
    r.print_points  numpy bool array: which points are PRINT times
    r.stats         the counters of the listing's runs together: steps, evaluations, ...
    r.runs          one Result per run; a listing with several runs (END decks,
                    a PARAM family, CALL RERUN) has its runs concatenated in r
                    itself, r.run telling which run each point belongs to
    r.diagnostics   the runs' warnings
    r.to_pandas()   a DataFrame indexed by TIME (by RUN and TIME when there
                    are several runs)

    Columns are the engine's own memory handed to numpy, never copied
    value by value. A single run's arrays are read-only views of it.
    """

    def __init__(self, time, columns, names, print_points, run, runs, stats, diagnostics, time_name,
                 run_number=1, title="", method="", family=None):
        self.time = time
        self._columns = columns
        self.names = list(names)
        self.print_points = print_points
        self.run = run
        self.runs = runs if runs is not None else [self]
        self.stats = stats
        self.diagnostics = diagnostics
        self.time_name = time_name
        self.run_number = run_number
        self.title = title
        self.method = method
        self.family = family

    def __getitem__(self, name: str):
        key = name.upper()
        if key == self.time_name:
            return self.time
        try:
            return self._columns[key]
        except KeyError:
            near = difflib.get_close_matches(key, self.names, n=3)
            hint = f"; did you mean {', '.join(near)}?" if near else ""
            raise KeyError(f"{name} is not among the recorded variables {self.names}{hint}"
                           " (Model.run(vars=[...]) records more)") from None

    def __contains__(self, name: str) -> bool:
        return name.upper() in self._columns or name.upper() == self.time_name

    def __len__(self) -> int:
        return len(self.time)

    def __repr__(self) -> str:
        runs = f", {len(self.runs)} runs" if len(self.runs) > 1 else ""
        return f"<intgrl.Result {len(self.time)} points{runs}: {', '.join(self.names)}>"

    def to_pandas(self):
        """A pandas DataFrame: a column per variable, indexed by TIME, or by
        (RUN, TIME) when the listing made several runs."""
        import pandas as pd

        if len(self.runs) > 1:
            index = pd.MultiIndex.from_arrays([self.run, self.time], names=["RUN", self.time_name])
        else:
            index = pd.Index(self.time, name=self.time_name)
        return pd.DataFrame({n: self._columns[n] for n in self.names}, index=index)


def _one_run(raw: dict, stats, diagnostics, time_name) -> Result:
    columns = {}
    for name, column in zip(raw["names"], raw["columns"]):
        column.flags.writeable = False
        columns[name] = column
    raw["time"].flags.writeable = False
    family = (raw["family_name"], raw["family_value"]) if raw["family_name"] else None
    run = np.full(len(raw["time"]), raw["run_number"], dtype=np.int64)
    return Result(raw["time"], columns, raw["names"], raw["print_points"], run, None, stats, diagnostics,
                  time_name, raw["run_number"], raw["title"], raw["method"], family)


def result_from(raw: dict, keep, diagnostics, time_name) -> Result:
    """A Result from the extension's run dict. `keep`: the names to keep
    (None: the listing's output variables, as recorded)."""
    runs = [_one_run(r, raw["stats"], diagnostics, time_name) for r in raw["runs"]]
    if keep is not None:
        for r in runs:
            r.names = [n for n in keep if n in r._columns]
            r._columns = {n: r._columns[n] for n in r.names}
    if len(runs) == 1:
        return runs[0]
    names = []
    for r in runs:
        names += [n for n in r.names if n not in names]
    empty = np.empty(0)
    time = np.concatenate([r.time for r in runs]) if runs else empty
    columns = {}
    for n in names:
        columns[n] = np.concatenate(
            [r._columns[n] if n in r._columns else np.full(len(r.time), np.nan) for r in runs])
    print_points = np.concatenate([r.print_points for r in runs]) if runs else np.empty(0, dtype=bool)
    run = np.concatenate([r.run for r in runs]) if runs else np.empty(0, dtype=np.int64)
    return Result(time, columns, names, print_points, run, runs, raw["stats"], diagnostics, time_name,
                  title=runs[0].title if runs else "", method=runs[0].method if runs else "")
