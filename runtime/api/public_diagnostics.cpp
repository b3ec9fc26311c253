#include "runtime/api/public_diagnostics.h"

namespace intgrl {

std::string RenderAll(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += d.rendered;
  return out;
}

bool HasErrors(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == Severity::Error) return true;
  }
  return false;
}

}  // namespace intgrl

namespace intgrl::runtime {
namespace {

Location Where(const lang::SourceSpan& span, const lang::SourceManager& sources) {
  Location where;
  if (!span.loc.valid()) return where;
  if (const lang::SourceFile* f = sources.file(span.loc.file_id)) where.file = f->name();
  where.line = static_cast<int>(span.loc.line);
  where.column = static_cast<int>(span.loc.col);
  return where;
}

Severity PublicSeverity(lang::Severity s) {
  switch (s) {
    case lang::Severity::Note: return Severity::Note;
    case lang::Severity::Warning: return Severity::Warning;
    case lang::Severity::Error: return Severity::Error;
  }
  return Severity::Error;
}

}  // namespace

Diagnostic ToPublic(const lang::Diagnostic& d, const lang::SourceManager& sources) {
  Diagnostic out;
  out.code = lang::DiagCodeName(d.code);
  out.severity = PublicSeverity(d.severity);
  out.where = Where(d.span, sources);
  out.message = d.message;
  for (const lang::DiagNote& n : d.notes) out.notes.push_back(DiagnosticNote{Where(n.span, sources), n.message});
  out.rendered = lang::Render(d, sources);
  return out;
}

std::vector<Diagnostic> ToPublic(const lang::DiagnosticSink& sink, const lang::SourceManager& sources,
                                 std::size_t first) {
  std::vector<Diagnostic> out;
  for (std::size_t i = first; i < sink.all().size(); ++i) out.push_back(ToPublic(sink.all()[i], sources));
  return out;
}

}  // namespace intgrl::runtime
