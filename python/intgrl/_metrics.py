"""INTERIM metric reducers for Model.sweep, to be replaced by issue 15's C++
metric language (runtime/sweep/metric*.h) when it lands.

A metric is REDUCER(expression), evaluated over a run's output points (the
union of its PRINT, SAVE and OUTPUT grids):

    max(e), min(e), mean(e), first(e), final(e)
    integral(e)      the trapezoidal integral over TIME
    at(T, e)         e at TIME = T, linearly interpolated
    rms(e)

where e is arithmetic (+ - * / **, unary -) on numbers and the listing's
variables (TIME included), and abs, sqrt, exp, log, sin, cos, tan, atan,
sign, min(a, b), max(a, b) element by element.
"""

from __future__ import annotations

import ast

import numpy as np

_REDUCERS = ("max", "min", "mean", "first", "final", "integral", "at", "rms")
_FUNCTIONS = {"abs": np.abs, "sqrt": np.sqrt, "exp": np.exp, "log": np.log, "sin": np.sin, "cos": np.cos,
              "tan": np.tan, "atan": np.arctan, "sign": np.sign}
_BINARY = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply, ast.Div: np.divide,
           ast.Pow: np.power}


class Metric:
    """A parsed metric: its column name, reducer, expression and the
    variables it reads."""

    def __init__(self, name: str, text: str):
        self.name = name.upper()
        self.text = text
        try:
            tree = ast.parse(text.strip(), mode="eval").body
        except SyntaxError as e:
            raise ValueError(f"metric {name}: {text!r} is not an expression: {e.msg}") from None
        if not (isinstance(tree, ast.Call) and isinstance(tree.func, ast.Name)
                and tree.func.id.lower() in _REDUCERS):
            raise ValueError(f"metric {name}: {text!r} must be REDUCER(expression), the reducer one of "
                             f"{', '.join(_REDUCERS)}")
        self.reducer = tree.func.id.lower()
        want = 2 if self.reducer == "at" else 1
        if len(tree.args) != want or tree.keywords:
            raise ValueError(f"metric {name}: {self.reducer} takes {want} argument(s)")
        self.at = None
        if self.reducer == "at":
            self.at = float(_evaluate(tree.args[0], {}, name))
        self.expression = tree.args[-1]
        self.variables = sorted({n.id.upper() for n in ast.walk(self.expression)
                                 if isinstance(n, ast.Name) and n.id.lower() not in _FUNCTIONS
                                 and n.id.lower() not in ("min", "max")})

    def value(self, time, columns) -> float:
        e = np.broadcast_to(np.asarray(_evaluate(self.expression, columns, self.name, time), dtype=float),
                            time.shape)
        if len(time) == 0:
            return float("nan")
        if self.reducer == "max":
            return float(np.max(e))
        if self.reducer == "min":
            return float(np.min(e))
        if self.reducer == "mean":
            return float(np.mean(e))
        if self.reducer == "first":
            return float(e[0])
        if self.reducer == "final":
            return float(e[-1])
        if self.reducer == "rms":
            return float(np.sqrt(np.mean(e * e)))
        if self.reducer == "integral":
            return float(np.sum((e[1:] + e[:-1]) * np.diff(time)) / 2.0)
        return float(np.interp(self.at, time, e))


def _evaluate(node, columns, metric, time=None):
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return float(node.value)
    if isinstance(node, ast.Name):
        key = node.id.upper()
        if key == "TIME" and time is not None and key not in columns:
            return time
        if key not in columns:
            raise ValueError(f"metric {metric}: {node.id} is not a variable of the listing")
        return columns[key]
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        return _BINARY[type(node.op)](_evaluate(node.left, columns, metric, time),
                                      _evaluate(node.right, columns, metric, time))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        v = _evaluate(node.operand, columns, metric, time)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
        f = node.func.id.lower()
        args = [_evaluate(a, columns, metric, time) for a in node.args]
        if f in _FUNCTIONS and len(args) == 1:
            return _FUNCTIONS[f](args[0])
        if f in ("min", "max") and len(args) == 2:
            return (np.minimum if f == "min" else np.maximum)(*args)
        raise ValueError(f"metric {metric}: {node.func.id}({len(args)} arguments) is not a function here")
    raise ValueError(f"metric {metric}: {ast.unparse(node)!r} is not allowed in a metric")


def parse_metrics(metrics) -> list:
    return [Metric(name, text) for name, text in dict(metrics or {}).items()]
