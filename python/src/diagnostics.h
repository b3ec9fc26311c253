// Diagnostics handed to Python as plain tuples; the package's Diagnostic
// class (intgrl/_diagnostics.py) is made from them.
#pragma once

#include <vector>

#include <pybind11/pybind11.h>

#include "intgrl/diagnostic.h"

namespace intgrl::python {

// (code, severity, file, line, column, message, notes, rendered), severity
// "error", "warning" or "note", each note (file, line, column, message).
pybind11::tuple DiagnosticTuple(const Diagnostic& d);
pybind11::list DiagnosticList(const std::vector<Diagnostic>& diagnostics);

}  // namespace intgrl::python
