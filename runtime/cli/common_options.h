// The options and helpers every subcommand that reads a listing shares: the
// listing's file and dialect options, --tier, NAME=VALUE settings, name lists.
// The CLI uses only the public interface (intgrl/intgrl.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "intgrl/intgrl.h"

namespace intgrl::cli {

struct CommonArgs {
  std::string file;
  std::string dialect = "auto";
  std::string nstar = "increment";
  bool cols72 = false;
  bool ibm_float = false;
  bool float32 = false;       // --float32: IEEE single REALs (FST)
  std::string tier = "auto";  // run and plot: the evaluator
  bool no_cache = false;      // --no-cache: the JIT neither loads nor stores compiled code
  bool werror = false;        // --werror: warnings are errors
};

// FILE, --dialect, --cols72, --ibm-float, --float32, --nstar.
void AddCommon(CLI::App& cmd, CommonArgs& args);
// The same without FILE (`intgrl test` reads them from a case's NAME.args).
void AddListingOptions(CLI::App& cmd, CommonArgs& args);
// --tier and --no-cache, for the subcommands that run a listing.
void AddTier(CLI::App& cmd, CommonArgs& args);

// Checks for a count or a limit: a number above zero, or zero or above.
// CLI11's PositiveNumber and NonNegativeNumber say "Value 0 not in range
// 0.000000 to 179769313486231570814527...", the largest double in full.
CLI::Validator AboveZero();
CLI::Validator ZeroOrAbove();

LoadOptions MakeLoadOptions(const CommonArgs& args);
Tier ParseTier(const std::string& text);
// --tier jit asks for the JIT: "" when this process has it (loading its
// module, intgrl_jit.so), else the message to print, with why not. The
// other tiers interpret without it.
std::string TierUnavailable(const CommonArgs& args);

// The options of `intgrl run` that change what its runs compute, beyond the
// listing options: --set, --method and the limits. `intgrl run` and the
// NAME.args of `intgrl test` take them alike.
struct ComputeArgs {
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string method;                 // --method
  RunLimits limits;                   // --max-steps, --max-evaluations, --timeout
};
void AddComputeOptions(CLI::App& cmd, ComputeArgs& args);

// Parses NAME=VALUE (NAME upper-cased); false if it is not of that form.
bool ParseSetting(const std::string& text, std::string& name, double& value);
// Adds --set settings to `overrides`; false, with a message, if one is malformed.
bool ParseSettings(const std::vector<std::string>& settings, std::map<std::string, double>& overrides);

// --method NAME: false, with a usage message and a suggestion, if NAME is
// no method at all (CENTRL, a CSMP method intgrl cannot run, is refused by
// the load instead).
bool CheckMethodOption(const std::string& method);

// --werror, for the subcommands that check or run a listing.
void AddWerror(CLI::App& cmd, CommonArgs& args);

// Loads the listing (FILE `-`: standard input) and prints its diagnostics;
// `status` is the exit status when it did not load (65, or 66 when it
// cannot be read).
LoadResult Load(const std::string& file, const LoadOptions& options, int& status);

// Splits "A,B" items into upper-case names.
std::vector<std::string> Names(const std::vector<std::string>& items);

// The file name of a path without directory and extension.
std::string Stem(const std::string& path);

}  // namespace intgrl::cli
