"""Loading listings and running them."""

from __future__ import annotations

import difflib
import os

from . import _intgrl
from ._diagnostics import IntgrlError, diagnostics_from
from ._result import result_from

_DIALECTS = {None: "auto", "auto": "auto", "csmp3": "csmp3", "dslvs": "dslvs", "fst": "fst"}
_NSTAR = ("increment", "repeat")
_TIERS = (None, "auto", "jit", "interp")


def _choice(what: str, value, allowed):
    names = [a for a in allowed if a is not None]
    if value in allowed:
        return value
    text = str(value).lower() if isinstance(value, str) else value
    if text in allowed:
        return text
    near = difflib.get_close_matches(str(value).lower(), names, n=1)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    raise ValueError(f"{what}={value!r} is not one of {', '.join(map(repr, names))}{hint}")


def _load_args(dialect, ibm_float, cols72, nstar, float32):
    args = _intgrl.LoadArgs()
    args.dialect = _DIALECTS[_choice("dialect", dialect, tuple(_DIALECTS))]
    if ibm_float and float32:
        raise ValueError("ibm_float=True and float32=True ask for two different REALs; choose one")
    args.ibm_float = bool(ibm_float)
    args.float32 = bool(float32)
    args.cols72 = bool(cols72)
    args.nstar = _choice("nstar", nstar, _NSTAR)
    return args


def _finish_load(loaded, name, text, options):
    handle, raw, unreadable = loaded
    diagnostics = diagnostics_from(raw)
    if handle is None:
        what = "cannot read" if unreadable else "errors in"
        raise IntgrlError(f"{what} {name}", diagnostics)
    return Model(handle, text, options)


def load(path, dialect=None, ibm_float=False, *, cols72=False, nstar="increment", float32=False) -> "Model":
    """Loads the listing in `path`: parses, checks, sorts and compiles it once.

    dialect    None or "auto" (FST for a .fst file or FST-only cards; else
               DSL/VS if the deck has a DERIVATIVE, CONTRL or SAVE card, CSMP
               III otherwise), "csmp3", "dslvs" or "fst" (docs/fst.md)
    ibm_float  compute REALs as IBM System/360 short hexadecimal floats, to
               match old printouts digit for digit (docs/ibm-float.md)
    float32    compute REALs as IEEE single floats, rounded after every
               operation and store, as FST's FORTRAN on a PC (docs/fst.md)
    cols72     ignore card columns 73-80 (sequence numbers)
    nstar      n*v in a PARAM list: "increment" (CSMP III) or "repeat" (S/360)

    Raises IntgrlError (its .diagnostics say where) if the listing has
    errors or cannot be read; the load's warnings are Model.diagnostics.
    """
    path = os.fspath(path)
    options = dict(dialect=dialect, ibm_float=ibm_float, cols72=cols72, nstar=nstar, float32=float32)
    args = _load_args(dialect, ibm_float, cols72, nstar, float32)
    loaded = _intgrl.load_file(path, args)
    text = None
    if loaded[0] is not None:
        with open(path, encoding="latin-1", newline="") as f:
            text = f.read()
    return _finish_load(loaded, path, text, options)


def loads(name, text, dialect=None, ibm_float=False, *, cols72=False, nstar="increment", float32=False) -> "Model":
    """Loads a listing from the string `text`; `name` is what its diagnostics
    call the file. The options are load()'s."""
    options = dict(dialect=dialect, ibm_float=ibm_float, cols72=cols72, nstar=nstar, float32=float32)
    args = _load_args(dialect, ibm_float, cols72, nstar, float32)
    return _finish_load(_intgrl.load_string(name, text, args), name, text, options)


def _upper_set(set):
    if set is None:
        return {}
    out = {}
    for name, value in dict(set).items():
        try:
            out[str(name).upper()] = float(value)
        except (TypeError, ValueError):
            raise TypeError(f"set: the value of {name} must be a number, not {value!r}") from None
    return out


class Model:
    """A listing loaded once (intgrl.load, intgrl.loads), to be run any number
    of times, from any number of threads at once: it is immutable, and each
    run makes its own state.

    m.name         the file, or the name given to loads()
    m.diagnostics  the load's warnings (a list of Diagnostic)
    m.parameters   {name: value} of the CONST, PARAM and INCON values and the
                   first run's timer values (FINTIM, DELT, ...)
    m.variables    every variable name of the listing
    m.run(...)     runs it: a Result
    m.sweep(...)   runs it over a grid, a list or random samples of values: a
                   pandas DataFrame of metrics, one row per run
    """

    def __init__(self, handle, text, options):
        self._handle = handle
        self._text = text
        self._options = options
        self.diagnostics = diagnostics_from(handle.diagnostics)
        self._time_name = handle.system_names[0]

    def __repr__(self) -> str:
        return f"<intgrl.Model {self.name!r}>"

    def __reduce__(self):
        # A Model travels (pickle, Dask) as its text and load options, and
        # is loaded again where it arrives.
        return (_reload, (self.name, self._text, self._options))

    @property
    def name(self) -> str:
        return self._handle.name

    @property
    def parameters(self) -> dict:
        """{name: value}: CONST, PARAM, INCON values as the first run starts
        with them, then FINTIM, DELT, DELMIN, DELMAX, PRDEL, OUTDEL (by the
        listing's names)."""
        return dict(self._handle.parameters)

    @property
    def variables(self) -> list:
        """Every variable of the listing (TIME included)."""
        return list(self._handle.variable_names)

    @property
    def planned_runs(self) -> int:
        """The runs the listing makes (0 when CALL RERUN may add runs)."""
        return self._handle.planned_runs

    @property
    def text(self) -> str:
        """The listing's text (what travels to Dask workers)."""
        return self._text

    def _check_vars(self, vars):
        if vars is None:
            return None
        if isinstance(vars, str):
            vars = [v for v in vars.replace(",", " ").split()]
        names = []
        known = set(self._handle.variable_names)
        for v in vars:
            key = str(v).upper()
            if key not in known:
                near = difflib.get_close_matches(key, sorted(known), n=3)
                hint = f"; did you mean {', '.join(near)}?" if near else ""
                raise KeyError(f"vars: {v} is not a variable of {self.name}{hint}")
            if key != self._time_name and key not in names:
                names.append(key)
        return names

    def _check_set_names(self, overrides, what="set"):
        """IntgrlError, with the nearest names, for a set= name the listing
        does not have (the engine's diagnostic says it has none)."""
        known = set(self._handle.variable_names) | set(self.parameters)
        unknown = [n for n in overrides if n not in known]
        if not unknown:
            return
        hints = []
        for n in unknown:
            near = difflib.get_close_matches(n, sorted(known), n=3)
            hints.append(f"{n} is not a name of {self.name}" + (f"; did you mean {', '.join(near)}?" if near else ""))
        problems = diagnostics_from(self._handle.check_options(overrides, ""))
        raise IntgrlError(f"{what}: " + "; ".join(hints), problems)

    def run(self, set=None, method=None, vars=None, *, tier=None, max_steps=0, timeout=0.0):
        """Runs every run of the listing and returns a Result.

        set        {name: value}: CONST/PARAM/INCON values, a name the listing
                   reads but never sets, or timer values (FINTIM, DELT, PRDEL,
                   OUTDEL, DELMIN, DELMAX), as `intgrl run --set`
        method     replaces the METHOD cards: "RKS", "RECT", "TRAPZ", "ADAMS",
                   "SIMP", "RKSFX", "RKSDP", "RK5", "MILNE", "RKDRIV", "STIFF",
                   "CVODE", "CVODEADAMS" (docs/methods.md)
        vars       the variables to return (any of the listing's); None: the
                   PRINT, SAVE and OUTPUT variables
        tier       None/"auto", "jit" or "interp": the evaluator
        max_steps  stop after this many accepted steps (0: no limit)
        timeout    stop after this many seconds (0: no limit)

        The GIL is released while it runs, so Python threads run models in
        parallel; Ctrl-C (KeyboardInterrupt) stops it at its next step.
        Raises IntgrlError for a name or method the listing cannot take, or
        for a run that fails (its .result has the points computed before).
        """
        overrides = _upper_set(set)
        method = "" if method is None else str(method).upper()
        tier = _choice("tier", tier, _TIERS) or "auto"
        keep = self._check_vars(vars)
        self._check_set_names(overrides)
        raw = self._handle.run(overrides, method, keep or [], tier, int(max_steps), float(timeout))
        diagnostics = diagnostics_from(raw["diagnostics"])
        result = result_from(raw, keep, diagnostics, self._time_name)
        status = raw["status"]
        if status == "interrupted":
            raise KeyboardInterrupt
        if status != "ok":
            errors = [d for d in diagnostics if d.severity == "error"]
            first = errors[0].message if errors else status
            raise IntgrlError(f"{self.name}: run failed ({status}): {first}", diagnostics, result)
        return result

    def sweep(self, grid=None, random=None, samples=None, seed=None, metrics=None, set=None, *,
              list=None, lhs=False, method=None, jobs=None, client=None, tier=None, keep_going=False,
              max_steps=0, timeout=0.0):
        """Runs the listing once per point of a run list; a pandas DataFrame
        with one row per run: RUN, LISTING_RUN (when the listing makes
        several runs itself), the swept names, the metrics, ERROR (under
        keep_going).

        This is the engine of `intgrl sweep` (docs/sweeps.md): the same run
        list, metric language, threads and RUN order, so the numbers equal
        the command line's CSV bit for bit.

        grid      {name: values}: every combination, the first name the
                  outermost loop. values is a list of numbers (as `--list
                  NAME=V1,V2,...`) or the text "FROM:TO:COUNT" (as `--grid`:
                  COUNT values from FROM to TO, both ends exact)
        list      {name: [values...]}: lists taken together, value i of each
                  with value i of the others (all as long); one more factor
                  after the grid's
        random    {name: "distribution"}: "uniform(a,b)", "normal(m,s)",
                  "lognormal(m,s)" (of the logarithm), "triangular(a,c,b)",
                  as `--random`; the random names together are the innermost
                  factor, of `samples` points, so every grid point gets the
                  same draws
        samples   how many points random= draws (`--samples`)
        seed      the draws' seed (`--seed`, default 1): a point's values
                  depend only on the seed and its index, so they are the
                  command line's for the same seed, for any jobs or client
        lhs       Latin hypercube sampling (`--lhs`)
        metrics   {NAME: "REDUCER(expression)"}: one number per run, over its
                  output points, e.g. {"EMAX": "max(abs(THCOM-TH))"}; the
                  reducers max, min, mean, rms, final, at(T, e), integral,
                  argmax, argmin, cross(e, level); the expression in the
                  listing's syntax (`--metric`). A metric with no value
                  (cross never crossing) is NaN
        set       overrides for every run (as Model.run, `--set`)
        method    replaces the METHOD cards in every run (`--method`)
        jobs      threads (None: one per core), sharing the compiled model
        client    a dask.distributed Client: chunks of points go to its
                  workers (the listing's text travels, each worker loads it
                  once); the DataFrame is the same, row for row and bit for
                  bit
        keep_going  record a failed run (empty metrics, the error in an
                  ERROR column) and go on, instead of raising
        max_steps, timeout
                  bounds on each run (a run that reaches one fails)

        Raises MetricError (an IntgrlError and a ValueError, with the
        command line's diagnostics: caret, "did you mean") for a metric that
        does not parse, IntgrlError for a swept or set name the listing
        cannot take and for a failed run (its .result: the rows before it),
        ValueError for malformed axes. The GIL is released while the runs
        go; Ctrl-C (KeyboardInterrupt) stops them at their next step.
        """
        from ._sweep import sweep

        return sweep(self, grid=grid, list=list, random=random, samples=samples, seed=seed, lhs=lhs,
                     metrics=metrics, set=set, method=method, jobs=jobs, client=client, tier=tier,
                     keep_going=keep_going, max_steps=max_steps, timeout=timeout)


def _reload(name, text, options):
    return loads(name, text, **options)
