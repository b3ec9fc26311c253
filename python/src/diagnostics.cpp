#include "diagnostics.h"

namespace py = pybind11;

namespace intgrl::python {
namespace {

const char* SeverityName(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

}  // namespace

py::tuple DiagnosticTuple(const Diagnostic& d) {
  py::list notes;
  for (const DiagnosticNote& n : d.notes) {
    notes.append(py::make_tuple(n.where.file, n.where.line, n.where.column, n.message));
  }
  return py::make_tuple(d.code, SeverityName(d.severity), d.where.file, d.where.line, d.where.column,
                        d.message, notes, d.rendered);
}

py::list DiagnosticList(const std::vector<Diagnostic>& diagnostics) {
  py::list out;
  for (const Diagnostic& d : diagnostics) out.append(DiagnosticTuple(d));
  return out;
}

}  // namespace intgrl::python
