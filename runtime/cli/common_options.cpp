#include "runtime/cli/common_options.h"

#include <cctype>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {
namespace {

Dialect ParseDialect(const std::string& text) {
  if (text == "csmp3") return Dialect::Csmp3;
  if (text == "dslvs") return Dialect::DslVs;
  if (text == "fst") return Dialect::Fst;
  return Dialect::Auto;
}

}  // namespace

void AddCommon(CLI::App& cmd, CommonArgs& args) {
  cmd.add_option("file", args.file, "the listing (a CSMP III, DSL/VS or FST deck)")->required();
  AddListingOptions(cmd, args);
}

void AddListingOptions(CLI::App& cmd, CommonArgs& args) {
  cmd.add_option("--dialect", args.dialect,
                 "auto (FST for a .fst file or FST-only cards; DSL/VS if the deck has DERIVATIVE, "
                 "CONTRL or SAVE), csmp3, dslvs or fst (docs/fst.md)")
      ->check(CLI::IsMember({"auto", "csmp3", "dslvs", "fst"}));
  cmd.add_flag("--cols72", args.cols72, "ignore columns 73-80 of every card (sequence numbers)");
  CLI::Option* ibm = cmd.add_flag("--ibm-float", args.ibm_float,
                                  "compute REALs as IBM System/360 short hexadecimal floats, truncated "
                                  "after every operation, to match old printouts digit for digit "
                                  "(docs/ibm-float.md)");
  // One REAL arithmetic at a time: with both, one would be silently ignored.
  cmd.add_flag("--float32", args.float32,
               "compute REALs as IEEE single-precision floats, rounded after every operation and "
               "store, as FST's FORTRAN does on a PC (docs/fst.md)")
      ->excludes(ibm);
  cmd.add_option("--nstar", args.nstar,
                 "n*v in a PARAM list: increment (Stenstrom's CSMP III reading, the default: n more "
                 "values, each v more than the last) or repeat (S/360: v n times)")
      ->check(CLI::IsMember({"increment", "repeat"}));
}

void AddComputeOptions(CLI::App& cmd, ComputeArgs& args) {
  cmd.add_option("--set", args.settings, "NAME=VALUE: override a CONST/PARAM/INCON value (a family "
                                         "variable: one run with this value), a timer value (FINTIM, "
                                         "DELT, PRDEL, OUTDEL, DELMIN, DELMAX) or RELERR/ABSERR of "
                                         "every integrator; repeatable")
        ->allow_extra_args(false);
  cmd.add_option("--method", args.method,
                 "integration method, replacing the METHOD card: " + MethodNames() +
                     " (the first is the default; docs/methods.md)");
  cmd.add_option("--max-steps", args.limits.max_steps, "stop after this many steps, over all runs (exit 75)")
      ->check(AboveZero());
  cmd.add_option("--max-evaluations", args.limits.max_evaluations,
                 "stop after this many DERIVATIVE evaluations, over all runs (exit 75)")
      ->check(AboveZero());
  cmd.add_option("--timeout", args.limits.timeout_seconds, "stop after this many seconds of wall clock (exit 124)")
      ->check(AboveZero());
}

void AddTier(CLI::App& cmd, CommonArgs& args) {
  cmd.add_option("--tier", args.tier,
                 "the evaluator: auto (the default: interpret, and for a long run compile to native code "
                 "with LLVM on a second thread, switching to it when it is ready; on one or two cores a "
                 "long fixed-step run waits for the compile instead), jit (compile before the run) or "
                 "interp (never compile)")
      ->check(CLI::IsMember({"auto", "jit", "interp"}));
  cmd.add_flag("--no-cache", args.no_cache,
               "do not load native code compiled by an earlier run from the code cache "
               "($XDG_CACHE_HOME/intgrl, else ~/.cache/intgrl), nor store any there; INTGRL_NO_CACHE=1 "
               "does the same");
}

void AddWerror(CLI::App& cmd, CommonArgs& args) {
  cmd.add_flag("--werror", args.werror,
               "treat every warning about the listing as an error: report it and run nothing (exit 65)");
}

bool CheckMethodOption(const std::string& method) {
  const std::string problem = MethodNameProblem(method);
  if (problem.empty()) return true;
  std::cerr << "intgrl: --method " << problem << "\n";
  return false;
}

namespace {

CLI::Validator AtLeast(double low, bool low_allowed, const char* what) {
  return CLI::Validator(
      [low, low_allowed, what](std::string& text) -> std::string {
        double value = 0.0;
        const bool number = CLI::detail::lexical_cast(text, value);
        if (number && (value > low || (low_allowed && value == low))) return "";
        return text + " is not " + what;
      },
      what);
}

}  // namespace

CLI::Validator AboveZero() { return AtLeast(0.0, false, "a number above 0"); }
CLI::Validator ZeroOrAbove() { return AtLeast(0.0, true, "a number of 0 or more"); }

Tier ParseTier(const std::string& text) {
  if (text == "jit") return Tier::Jit;
  if (text == "interp") return Tier::Interp;
  return Tier::Auto;
}

LoadOptions MakeLoadOptions(const CommonArgs& args) {
  LoadOptions o;
  o.dialect = ParseDialect(args.dialect);
  o.cols72 = args.cols72;
  o.werror = args.werror;
  o.ibm_float = args.ibm_float;
  o.float32 = args.float32;
  o.nstar = args.nstar == "repeat" ? NStar::Repeat : NStar::Increment;
  return o;
}

std::string TierUnavailable(const CommonArgs& args) {
  if (ParseTier(args.tier) != Tier::Jit || JitAvailable()) return "";
  return "--tier jit: the JIT cannot be used: " + JitUnavailableReason();
}

bool ParseSetting(const std::string& text, std::string& name, double& value) {
  std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  name = text.substr(0, eq);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string number = text.substr(eq + 1);
  char* end = nullptr;
  value = std::strtod(number.c_str(), &end);
  return !number.empty() && end != nullptr && *end == '\0';
}

bool ParseSettings(const std::vector<std::string>& settings, std::map<std::string, double>& overrides) {
  for (const std::string& s : settings) {
    std::string name;
    double value = 0.0;
    if (!ParseSetting(s, name, value)) {
      std::cerr << "intgrl: --set wants NAME=VALUE with a number, not '" << s << "'\n";
      return false;
    }
    overrides[name] = value;
  }
  return true;
}

LoadResult Load(const std::string& file, const LoadOptions& options, int& status) {
  LoadResult loaded;
  if (file == "-") {
    // A listing piped in: INCLUDE paths are then relative to the directory
    // intgrl runs in.
    std::ostringstream text;
    text << std::cin.rdbuf();
    loaded = LoadString("<stdin>", text.str(), options);
  } else {
    loaded = LoadFile(file, options);
  }
  std::cerr << RenderAll(loaded.diagnostics);
  status = loaded ? kExitOk : loaded.unreadable ? kExitNoInput : kExitDataError;
  return loaded;
}

std::vector<std::string> Names(const std::vector<std::string>& items) {
  std::vector<std::string> names;
  for (const std::string& item : items) {
    std::string name;
    for (char c : item + ",") {
      if (c == ',' || c == ' ') {
        if (!name.empty()) names.push_back(name);
        name.clear();
      } else {
        name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
    }
  }
  return names;
}

std::string Stem(const std::string& path) {
  if (path == "-") return "stdin";
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace intgrl::cli
