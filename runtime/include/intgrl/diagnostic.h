// Diagnostics as data: what a load or a run reports, with its location.
//
// Every message intgrl makes is one of these: a code (the IBM CSMP message
// number, or intgrl's own from 1000 up; lang/diagnostic_codes.def is the
// catalogue), a severity, where it stands and its notes. `rendered` is the
// text the command line prints: `file:line:col: error[E1002]: message`, the
// source line and a caret under the offending text, then the notes.
#pragma once

#include <string>
#include <vector>

namespace intgrl {

enum class Severity { Note, Warning, Error };

// A place in a listing; line 0 when the message belongs to no place (an
// unreadable file, a command-line option).
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
};

struct DiagnosticNote {
  Location where;
  std::string message;
};

struct Diagnostic {
  std::string code;  // "E0136", "W0130"
  Severity severity = Severity::Error;
  Location where;
  std::string message;
  std::vector<DiagnosticNote> notes;
  std::string rendered;
};

// The rendered text of every diagnostic, in order.
std::string RenderAll(const std::vector<Diagnostic>& diagnostics);
bool HasErrors(const std::vector<Diagnostic>& diagnostics);

}  // namespace intgrl
