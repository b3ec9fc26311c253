// Diagnostics: the code catalogue and the caret renderer.
#include "lang/diagnostic.h"

#include <fmt/format.h>

namespace intgrl::lang {
namespace {

struct CodeInfo {
  int number;
  Severity severity;
  const char* summary;
};

constexpr CodeInfo kCodes[] = {
#define DIAG(name, number, severity, summary) {number, Severity::severity, summary},
#include "lang/diagnostic_codes.def"
#undef DIAG
};

const char* SeverityWord(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

// The located header, the source line and a caret line for one span.
void RenderSpan(std::string& out, const SourceSpan& span, const SourceManager& sources) {
  const SourceFile* file = sources.file(span.loc.file_id);
  if (file == nullptr) return;
  std::string_view text = file->line(span.loc.line);
  out += fmt::format("{:>5} | {}\n", span.loc.line, text);
  std::string pad;
  // Keep tabs so the caret lines up under tab-indented cards.
  for (std::uint32_t i = 1; i < span.loc.col && i - 1 < text.size(); ++i) {
    pad += text[i - 1] == '\t' ? '\t' : ' ';
  }
  std::uint32_t width = span.length == 0 ? 1 : span.length;
  out += fmt::format("      | {}^{}\n", pad, std::string(width - 1, '~'));
}

std::string Where(const SourceSpan& span, const SourceManager& sources) {
  const SourceFile* file = sources.file(span.loc.file_id);
  if (file == nullptr) return "intgrl";
  return fmt::format("{}:{}:{}", file->name(), span.loc.line, span.loc.col);
}

// `note: included from model.csmp:12` for a place in an INCLUDE file, with
// the INCLUDE card's line and caret; again for a file included from there.
void RenderIncludedFrom(std::string& out, const SourceSpan& span, const SourceManager& sources) {
  const SourceFile* file = sources.file(span.loc.file_id);
  for (int depth = 0; file != nullptr && file->included_from().valid() && depth < 64; ++depth) {
    SourceLoc at = file->included_from();
    const SourceFile* from = sources.file(at.file_id);
    if (from == nullptr) return;
    out += fmt::format("{}:{}:{}: note: included from {}:{}\n", from->name(), at.line, at.col,
                       from->name(), at.line);
    RenderSpan(out, SourceSpan{at, 1}, sources);
    file = from;
  }
}

}  // namespace

int DiagNumber(DiagCode code) { return kCodes[static_cast<int>(code)].number; }
Severity DiagDefaultSeverity(DiagCode code) { return kCodes[static_cast<int>(code)].severity; }
const char* DiagSummary(DiagCode code) { return kCodes[static_cast<int>(code)].summary; }

std::string DiagCodeName(DiagCode code) {
  char letter = DiagDefaultSeverity(code) == Severity::Error ? 'E' : 'W';
  return fmt::format("{}{:04}", letter, DiagNumber(code));
}

Diagnostic& DiagnosticSink::report(DiagCode code, SourceSpan span, std::string message) {
  return report(DiagDefaultSeverity(code), code, span, std::move(message));
}

Diagnostic& DiagnosticSink::report(Severity severity, DiagCode code, SourceSpan span,
                                   std::string message) {
  if (severity == Severity::Warning) {
    for (Diagnostic& d : items_) {
      if (d.code == code && d.span.loc == span.loc && d.message == message) return d;
    }
  }
  if (severity == Severity::Error) ++errors_;
  items_.push_back(Diagnostic{severity, code, span, std::move(message), {}});
  return items_.back();
}

std::string Render(const Diagnostic& diag, const SourceManager& sources) {
  std::string out = fmt::format("{}: {}[{}]: {}\n", Where(diag.span, sources),
                                SeverityWord(diag.severity), DiagCodeName(diag.code), diag.message);
  RenderSpan(out, diag.span, sources);
  RenderIncludedFrom(out, diag.span, sources);
  for (const DiagNote& note : diag.notes) {
    out += fmt::format("{}: note: {}\n", Where(note.span, sources), note.message);
    RenderSpan(out, note.span, sources);
  }
  return out;
}

}  // namespace intgrl::lang
