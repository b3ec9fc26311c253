// `intgrl trim FILE --free NAME,... --target EXPR=0,... [--json OUT.json]`:
// damped Newton (runtime/analysis/trim.h) on the targets at the initial
// point of the first run. A target is an expression over the listing's
// variables, `EXPR=0` or `EXPR=VALUE` (read as EXPR-(VALUE)) or just EXPR;
// the lists are split at the commas outside parentheses.
#include "runtime/cli/trim_command.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "runtime/analysis/names.h"
#include "runtime/analysis/trim.h"
#include "runtime/cli/analysis_args.h"
#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {
namespace {

constexpr const char* kProbeSource = "--target";

// One target split into the expression compiled in and the value it must
// take: EXPR=VALUE with a number VALUE (0 if there is no '='), or
// EXPR=EXPR2 compiled as EXPR-(EXPR2). False, with a message, if malformed.
bool SplitTarget(const std::string& target, std::string& expression, double& value) {
  const std::size_t eq = target.find('=');
  value = 0.0;
  expression = target.substr(0, eq);
  if (eq == std::string::npos) return true;
  const std::string rhs = target.substr(eq + 1);
  if (expression.empty() || rhs.empty() || rhs.find('=') != std::string::npos) {
    std::cerr << "intgrl trim: --target " << target << ": a target is EXPR=0 (or EXPR=VALUE)\n";
    return false;
  }
  char* end = nullptr;
  value = std::strtod(rhs.c_str(), &end);
  if (end == nullptr || *end != '\0') {
    expression += "-(" + rhs + ")";
    value = 0.0;
  }
  return true;
}

// The name a W0130 (never set) in a target points at.
std::string NameAt(const Interpreter& in, const lang::Diagnostic& d) {
  const lang::SourceFile* file = in.sources().file(d.span.loc.file_id);
  const std::string_view line = file->line(d.span.loc.line);
  return std::string(line.substr(d.span.loc.col - 1, d.span.length));
}

bool InTarget(const Interpreter& in, const lang::Diagnostic& d) {
  const lang::SourceFile* file = d.span.loc.valid() ? in.sources().file(d.span.loc.file_id) : nullptr;
  return file != nullptr && file->name() == kProbeSource;
}

// Loads the listing with the targets compiled in; a name in a target that
// the listing does not have is E1094 (with a suggestion), not W0130.
int LoadWithTargets(Interpreter& in, const std::string& path) {
  const bool ok = in.LoadFile(path);
  std::vector<std::string> unknown;
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == lang::DiagCode::UndefinedName && InTarget(in, d)) unknown.push_back(NameAt(in, d));
  }
  std::vector<std::string> candidates;
  if (in.has_model()) candidates = analysis::NamesFor(in.model(), analysis::NameRole::Output);
  std::erase_if(candidates, [&](const std::string& c) { return std::find(unknown.begin(), unknown.end(), c) != unknown.end(); });
  lang::DiagnosticSink names;
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == lang::DiagCode::UndefinedName && InTarget(in, d)) {
      const std::string name = NameAt(in, d);
      names.report(lang::DiagCode::ProbeName, d.span,
                   "the listing has no variable " + name + analysis::DidYouMean(name, candidates));
      continue;
    }
    std::cerr << lang::Render(d, in.sources());
  }
  PrintDiagnostics(in, names);
  if (!names.all().empty()) return kExitUsage;
  if (ok) return -1;
  return in.file_unreadable() ? kExitNoInput : kExitDataError;
}

std::string Report(const analysis::TrimRequest& request, const analysis::TrimResult& r) {
  std::size_t width = 6;
  for (const std::string& n : request.free) width = std::max(width, n.size());
  for (const std::string& t : request.targets) width = std::max(width, t.size());
  std::string out = fmt::format("{:<{}}{:>16}{:>24}\n", "free", width, "listing", "trimmed");
  for (std::size_t k = 0; k < request.free.size(); ++k) {
    out += fmt::format("{:<{}}{:>16}{:>24}\n", request.free[k], width, Short(r.start[k]),
                       RoundTrip(r.values[k]));
  }
  out += fmt::format("\n{:<{}}{:>16}\n", "target", width, "value");
  for (std::size_t k = 0; k < request.targets.size(); ++k) {
    out += fmt::format("{:<{}}{:>16}\n", request.targets[k], width, Short(r.residuals[k]));
  }
  return out;
}

std::string Json(const analysis::TrimRequest& request, const analysis::TrimResult& r) {
  nlohmann::json j = {{"free", request.free},   {"start", r.start},         {"values", r.values},
                      {"targets", request.targets}, {"residuals", r.residuals}, {"iterations", r.iterations},
                      {"time", r.point.time}};
  return j.dump(2) + "\n";
}

class TrimCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("trim", "find values of free PARAM/CONST/INCON names that make target "
                                               "expressions zero at the initial point (damped Newton)");
    AddCommon(*cmd, common_);
    cmd->add_option("--free", free_, "NAME,...: the data names to solve for")->required()->allow_extra_args(false);
    cmd->add_option("--target", targets_, "EXPR=0,...: the conditions, as many as free names")
        ->required()->allow_extra_args(false);
    cmd->add_option("--set", settings_, "NAME=VALUE: as for run; repeatable");
    cmd->add_option("--json", json_, "also write the result to this JSON file");
    return cmd;
  }

  int Execute() override {
    analysis::TrimRequest request{Names(free_), SplitTopLevel(targets_), {}};
    if (request.free.size() != request.targets.size()) {
      std::cerr << fmt::format("intgrl trim: {} free name{} and {} target{}: trim needs as many targets as free "
                               "names\n", request.free.size(), request.free.size() == 1 ? "" : "s",
                               request.targets.size(), request.targets.size() == 1 ? "" : "s");
      return kExitUsage;
    }
    Options options = AnalysisOptions(common_);
    if (!ParseSettings(settings_, options.overrides)) return kExitUsage;
    options.probe_source = kProbeSource;
    for (const std::string& t : request.targets) {
      std::string expression;
      double value = 0.0;
      if (!SplitTarget(t, expression, value)) return kExitUsage;
      options.probes.push_back(expression);
      request.values.push_back(value);
    }
    Interpreter in(options);
    const int status = LoadWithTargets(in, common_.file);
    const bool free_ok = !in.has_model() || CheckNames(in, "trim", "--free", request.free, analysis::NameRole::Input);
    if (status >= 0) return status;
    if (!free_ok) return kExitUsage;
    lang::DiagnosticSink diags;
    analysis::TrimResult result;
    const bool ok = analysis::Trim(in, request, result, diags);
    PrintDiagnostics(in, diags);
    if (!ok) return kExitRuntime;
    std::cout << fmt::format("trim of {} at {} = {} (run 1): converged in {} iteration{}\n\n", common_.file,
                             in.program().system_name(runtime::SystemSlot::Time),
                             RoundTrip(result.point.time), result.iterations,
                             result.iterations == 1 ? "" : "s")
              << Report(request, result);
    if (!json_.empty() && !WriteTextFile(json_, Json(request, result))) return kExitIoError;
    return kExitOk;
  }

 private:
  CommonArgs common_;
  std::vector<std::string> free_, targets_, settings_;
  std::string json_;
};

}  // namespace

std::unique_ptr<Command> MakeTrimCommand() { return std::make_unique<TrimCommand>(); }

}  // namespace intgrl::cli
