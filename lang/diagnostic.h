// Diagnostics: data first, rendered later.
//
// Every stage reports problems as Diagnostic values into a DiagnosticSink
// owned by the caller; no library code prints or exits. The CLI renders them
// as `file:line:col: error[E1002]: message`, then the source line and a caret
// under the offending text, the way chibicc and Lua do.
#pragma once

#include <string>
#include <vector>

#include "lang/source.h"

namespace intgrl::lang {

enum class Severity { Note, Warning, Error };

enum class DiagCode {
#define DIAG(name, number, severity, summary) name,
#include "lang/diagnostic_codes.def"
#undef DIAG
};

// The stable number of a code (CSMP message number or intgrl's own).
int DiagNumber(DiagCode code);
Severity DiagDefaultSeverity(DiagCode code);
const char* DiagSummary(DiagCode code);
// "E0130", "W0129": the letter follows the catalogue's default severity.
std::string DiagCodeName(DiagCode code);

struct DiagNote {
  SourceSpan span;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  DiagCode code = DiagCode::Syntax;
  SourceSpan span;
  std::string message;
  std::vector<DiagNote> notes;
};

// Collects the diagnostics of a session in the order they were raised.
// Warnings with the same code and location are kept once.
class DiagnosticSink {
 public:
  // Raises a diagnostic with the catalogue's default severity.
  Diagnostic& report(DiagCode code, SourceSpan span, std::string message);
  Diagnostic& report(Severity severity, DiagCode code, SourceSpan span, std::string message);

  const std::vector<Diagnostic>& all() const { return items_; }
  // Adds `note` to every diagnostic raised from index `first` on (for
  // example "in the expansion of the macro used here").
  void AddNoteSince(std::size_t first, const DiagNote& note) {
    for (std::size_t i = first; i < items_.size(); ++i) items_[i].notes.push_back(note);
  }
  // --werror: every warning raised from index `first` on becomes an
  // error (notes stay notes). Returns how many did.
  std::size_t PromoteWarnings(std::size_t first = 0) {
    std::size_t n = 0;
    for (std::size_t i = first; i < items_.size(); ++i) {
      if (items_[i].severity != Severity::Warning) continue;
      items_[i].severity = Severity::Error;
      ++errors_;
      ++n;
    }
    return n;
  }
  std::size_t error_count() const { return errors_; }
  bool has_errors() const { return errors_ > 0; }

 private:
  std::vector<Diagnostic> items_;
  std::size_t errors_ = 0;
};

// Renders one diagnostic with its source line and caret, plus its notes.
std::string Render(const Diagnostic& diag, const SourceManager& sources);

}  // namespace intgrl::lang
