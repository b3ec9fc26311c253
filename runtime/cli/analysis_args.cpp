// Shared command-line pieces of the analysis subcommands.
#include "runtime/cli/analysis_args.h"

#include <cctype>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "intgrl/status.h"
#include "runtime/analysis/linear_model.h"
#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {

Options AnalysisOptions(const CommonArgs& args) { return ToInterpreterOptions(MakeLoadOptions(args)); }

int LoadListing(Interpreter& in, const std::string& file) {
  const bool ok = in.LoadFile(file);
  std::cerr << in.RenderDiagnostics();
  if (ok) return -1;
  return in.file_unreadable() ? kExitNoInput : kExitDataError;
}

bool CheckNames(const Interpreter& in, const std::string& command, const std::string& option,
                const std::vector<std::string>& names, analysis::NameRole role) {
  bool ok = true;
  for (const std::string& n : names) {
    const std::string why = analysis::CheckName(in.model(), n, role);
    if (why.empty()) continue;
    std::cerr << "intgrl " << command << ": " << option << " " << n << ": " << why << "\n";
    ok = false;
  }
  return ok;
}

void PrintDiagnostics(const Interpreter& in, const lang::DiagnosticSink& diags) {
  for (const lang::Diagnostic& d : diags.all()) std::cerr << lang::Render(d, in.sources());
}

bool LinearizeAt(const Interpreter& in, const NamedOptions& names, double at,
                 const analysis::LinearizeRequest& request, analysis::OperatingPoint& point,
                 analysis::LinearModel& model, int& status) {
  const bool inputs_ok = CheckNames(in, names.command, names.inputs, request.inputs, analysis::NameRole::Input);
  const bool outputs_ok = CheckNames(in, names.command, names.outputs, request.outputs, analysis::NameRole::Output);
  if (!inputs_ok || !outputs_ok) {
    status = kExitUsage;
    return false;
  }
  if (!FindPoint(in, at, point, status)) return false;
  lang::DiagnosticSink diags;
  const bool ok = analysis::Linearize(in, point, request, model, diags);
  PrintDiagnostics(in, diags);
  if (!ok) status = kExitRuntime;
  return ok;
}

bool FindPoint(const Interpreter& in, double at, analysis::OperatingPoint& point, int& status) {
  lang::DiagnosticSink diags;
  analysis::PointRequest request;
  request.at = at;
  runtime::RunStatus run = runtime::RunStatus::Ok;
  const bool ok = analysis::FindOperatingPoint(in, request, point, diags, &run);
  PrintDiagnostics(in, diags);
  if (!ok) status = ExitCode(run);
  return ok;
}

bool WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (out) return true;
  std::cerr << "intgrl: cannot write " << path << "\n";
  return false;
}

std::vector<std::string> SplitTopLevel(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) {
    std::string current;
    int depth = 0;
    bool quoted = false;
    for (char c : item + ",") {
      if (c == '\'') quoted = !quoted;
      if (!quoted && c == '(') ++depth;
      if (!quoted && c == ')') --depth;
      if (!quoted && depth <= 0 && c == ',') {
        if (!current.empty()) out.push_back(current);
        current.clear();
        continue;
      }
      if (!quoted && (c == ' ' || c == '\t')) continue;
      current += quoted ? c : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
  }
  return out;
}

std::string Short(double v) { return fmt::format("{:.6g}", v); }

std::string RoundTrip(double v) { return fmt::format("{}", v); }

}  // namespace intgrl::cli
