// The options and helpers every subcommand that reads a listing shares: the
// listing's file and dialect options, --tier, NAME=VALUE settings, name lists.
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
  std::string tier = "auto";  // run and plot: the evaluator (runtime/eval/jit.h)
};

// FILE, --dialect, --cols72, --ibm-float, --nstar.
void AddCommon(CLI::App& cmd, CommonArgs& args);
// The same without FILE (`intgrl test` reads them from a case's NAME.args).
void AddListingOptions(CLI::App& cmd, CommonArgs& args);
// --tier, for the subcommands that run a listing.
void AddTier(CLI::App& cmd, CommonArgs& args);

intgrl::Options MakeOptions(const CommonArgs& args);

// The options of `intgrl run` that change what its runs compute, beyond the
// listing options: --set, --method and the limits. `intgrl run` and the
// NAME.args of `intgrl test` take them alike.
struct ComputeArgs {
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string method;                 // --method
  runtime::RunLimits limits;          // --max-steps, --max-evaluations, --timeout
};
void AddComputeOptions(CLI::App& cmd, ComputeArgs& args);

// Parses NAME=VALUE (NAME upper-cased); false if it is not of that form.
bool ParseSetting(const std::string& text, std::string& name, double& value);
// Adds --set settings to `overrides`; false, with a message, if one is malformed.
bool ParseSettings(const std::vector<std::string>& settings, std::map<std::string, double>& overrides);

// Loads the listing and prints its diagnostics; returns an exit status, or -1 if loaded.
int Load(intgrl::Interpreter& in, const std::string& file);

// Reports the warnings about GRAPH cards (unknown options) of every run into
// `sink` and prints them.
void CheckGraphs(const intgrl::Interpreter& in, lang::DiagnosticSink& sink);

// Splits "A,B" items into upper-case names.
std::vector<std::string> Names(const std::vector<std::string>& items);

// The file name of a path without directory and extension.
std::string Stem(const std::string& path);

}  // namespace intgrl::cli
