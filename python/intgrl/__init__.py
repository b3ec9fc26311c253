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
Model.sweep(grid=, list=, random=, metrics=, jobs=, client=)
    many runs: a pandas DataFrame, one row per run
IntgrlError
    a listing with errors or a failed run; .diagnostics lists Diagnostic
    (code, severity, file, line, column, message, notes)

Runs release the GIL; Ctrl-C stops a run at its next step. docs/python.md
in the intgrl sources describes the module.
"""

from ._diagnostics import Diagnostic, DiagnosticNote, IntgrlError
from ._intgrl import jit_available
from ._model import Model, load, loads
from ._result import Result

__all__ = ["load", "loads", "Model", "Result", "Diagnostic", "DiagnosticNote", "IntgrlError",
           "jit_available"]
