// What the analysis subcommands (linearize, bode, trim, graph) share on the
// command line: name lists checked against the listing with a suggestion,
// the operating point from --at, output files, diagnostics.
#pragma once

#include <string>
#include <vector>

#include "runtime/analysis/linear_model.h"
#include "runtime/analysis/names.h"
#include "runtime/analysis/operating_point.h"
#include "runtime/cli/common_options.h"

namespace intgrl::cli {

// The interpreter's options for the listing options of the command line.
Options AnalysisOptions(const CommonArgs& args);
// Loads the listing into `in` and prints its diagnostics; returns the exit
// status, or -1 if it loaded.
int LoadListing(Interpreter& in, const std::string& file);

// Checks every name of `option` (--inputs, --free, ...) for `role`; prints
// "intgrl <command>: --inputs K9: the listing has no variable K9; did you
// mean K1?" for each one that fails. False if any does.
bool CheckNames(const Interpreter& in, const std::string& command, const std::string& option,
                const std::vector<std::string>& names, analysis::NameRole role);

// Prints diagnostics (rendered with their source lines).
void PrintDiagnostics(const Interpreter& in, const lang::DiagnosticSink& diags);

// The operating point at --at T, with its diagnostics printed; false if
// there is none (the status to exit with in `status`).
bool FindPoint(const Interpreter& in, double at, analysis::OperatingPoint& point, int& status);

// The command and option names a message about --inputs/--outputs uses.
struct NamedOptions {
  std::string command;  // "bode"
  std::string inputs;   // "--input"
  std::string outputs;  // "--output"
};

// Checks the request's names, finds the operating point at TIME `at` and
// linearizes there, printing every diagnostic; false, with the exit status
// in `status`, if any step fails (64 for a name, as FindPoint, 70 for the
// linearization).
bool LinearizeAt(const Interpreter& in, const NamedOptions& names, double at,
                 const analysis::LinearizeRequest& request, analysis::OperatingPoint& point,
                 analysis::LinearModel& model, int& status);

// Writes `text` to `path`; false, with "intgrl: cannot write PATH", if it cannot.
bool WriteTextFile(const std::string& path, const std::string& text);

// Splits a list at the commas outside parentheses ("AMAX1(A,B)=0,C=1" is two
// items), items upper-cased outside quotes, blanks dropped.
std::vector<std::string> SplitTopLevel(const std::vector<std::string>& items);

// The number formatted for a table or message: 6 significant digits.
std::string Short(double v);
// The number in its shortest round-trip form.
std::string RoundTrip(double v);

}  // namespace intgrl::cli
