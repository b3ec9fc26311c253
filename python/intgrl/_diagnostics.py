"""Diagnostics as data, and the exception that carries them."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class DiagnosticNote:
    """A note under a diagnostic: where it points and what it says."""

    file: str
    line: int
    column: int
    message: str


@dataclass(frozen=True)
class Diagnostic:
    """One message of a load or a run.

    code      the IBM CSMP message number or intgrl's own ("E0136", "W1002";
              docs/diagnostics.md lists them)
    severity  "error", "warning" or "note"
    file, line, column
              where it stands (line 0 when it belongs to no place)
    message   the text
    notes     DiagnosticNote items with more detail
    rendered  the text the command line prints: file:line:column, the
              message, the source line with a caret, the notes
    """

    code: str
    severity: str
    file: str
    line: int
    column: int
    message: str
    notes: tuple = ()
    rendered: str = field(default="", compare=False, repr=False)

    def __str__(self) -> str:
        return self.rendered or f"{self.file}:{self.line}:{self.column}: {self.severity}[{self.code}]: {self.message}"


def diagnostics_from(raw) -> list:
    """Diagnostic objects from the extension's tuples."""
    out = []
    for code, severity, file, line, column, message, notes, rendered in raw:
        out.append(Diagnostic(code, severity, file, line, column, message,
                              tuple(DiagnosticNote(*n) for n in notes), rendered))
    return out


class IntgrlError(Exception):
    """A listing with errors, or a run that failed.

    .diagnostics  the Diagnostic list (errors, and the warnings before them)
    .result       for a failed run, the Result of the points computed
                  before it stopped (else None)
    str(error) is the rendered text of every diagnostic, as the command
    line prints it.
    """

    def __init__(self, message: str, diagnostics=(), result=None):
        self.diagnostics = list(diagnostics)
        self.result = result
        rendered = "".join(str(d) if str(d).endswith("\n") else str(d) + "\n" for d in self.diagnostics)
        super().__init__(message + ("\n" + rendered.rstrip("\n") if rendered else ""))


class MetricError(IntgrlError, ValueError):
    """A sweep metric that does not parse or names what the listing lacks:
    the command line's E1500-E1502, located in the metric's text (the file
    "metrics", its line being NAME=REDUCER(expression)) with a caret and,
    for a misspelt name or reducer, "did you mean". An IntgrlError (with
    .diagnostics) and a ValueError (a wrong argument)."""
