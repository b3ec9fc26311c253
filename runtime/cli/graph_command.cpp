// `intgrl graph FILE [--dot | --json] [--outdir DIR]`: the equation graph
// (runtime/analysis/equation_graph.h).
//   --dot        DOT on stdout, or DIR/<listing>.dot with --outdir;
//   --json       JSON on stdout, or DIR/<listing>.json;
//   neither      DOT on stdout; with --outdir all of DIR/<listing>.dot,
//                .json and .svg (drawn by Graphviz's dot when it is
//                installed: Debian's graphviz; otherwise a note says so).
// A listing whose only errors are algebraic loops (E0136) is still drawn,
// the loops marked, and the command then exits 65 as for any listing error:
// that is when the graph is most needed.
#include "runtime/cli/graph_command.h"

#include <filesystem>
#include <iostream>

#include "runtime/analysis/equation_graph.h"
#include "runtime/analysis/graph_formats.h"
#include "runtime/analysis/graph_svg.h"
#include "runtime/cli/analysis_args.h"
#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {
namespace {

// Whether every error of the load is an algebraic loop: the model was
// checked and only the sort failed.
bool OnlyLoops(const Interpreter& in) {
  if (!in.has_model()) return false;
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.severity == lang::Severity::Error && d.code != lang::DiagCode::AlgebraicLoop) return false;
  }
  return true;
}

class GraphCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("graph", "the equation graph of a listing (statements, variables, "
                                                "algebraic loops) as Graphviz DOT, JSON or SVG");
    AddCommon(*cmd, common_);
    CLI::Option* dot = cmd->add_flag("--dot", dot_, "write Graphviz DOT (the default on stdout)");
    cmd->add_flag("--json", json_, "write JSON instead")->excludes(dot);
    cmd->add_option("--outdir", outdir_, "write DIR/<listing>.dot/.json (both, and .svg with Graphviz, "
                                         "when neither --dot nor --json is given)");
    return cmd;
  }

  int Execute() override {
    Interpreter in(AnalysisOptions(common_));
    const bool loaded = in.LoadFile(common_.file);
    std::cerr << in.RenderDiagnostics();
    if (!loaded && !OnlyLoops(in)) return in.file_unreadable() ? kExitNoInput : kExitDataError;
    const analysis::EquationGraph graph = analysis::BuildEquationGraph(in.model(), in.sources());
    const int written = outdir_.empty() ? Print(graph) : WriteFiles(graph);
    return written != kExitOk ? written : loaded ? kExitOk : kExitDataError;
  }

 private:
  int Print(const analysis::EquationGraph& graph) const {
    std::cout << (json_ ? analysis::GraphToJson(graph) : analysis::GraphToDot(graph));
    return kExitOk;
  }

  int WriteFiles(const analysis::EquationGraph& graph) const {
    std::error_code ec;
    std::filesystem::create_directories(outdir_, ec);
    const std::string base = outdir_ + "/" + Stem(common_.file);
    const std::string dot = analysis::GraphToDot(graph);
    if (!json_ && !WriteFile(base + ".dot", dot)) return kExitIoError;
    if (!dot_ && !WriteFile(base + ".json", analysis::GraphToJson(graph))) return kExitIoError;
    if (dot_ || json_) return kExitOk;
    std::string error;
    switch (analysis::DrawSvg(dot, base + ".svg", error)) {
      case analysis::SvgOutcome::Written: std::cout << base << ".svg\n"; break;
      case analysis::SvgOutcome::NoGraphviz:
        std::cerr << "intgrl graph: no SVG: Graphviz's dot is not installed (Debian package graphviz)\n";
        break;
      case analysis::SvgOutcome::Failed: std::cerr << "intgrl graph: " << error << "\n"; return kExitIoError;
    }
    return kExitOk;
  }

  static bool WriteFile(const std::string& path, const std::string& text) {
    if (!WriteTextFile(path, text)) return false;
    std::cout << path << "\n";
    return true;
  }

  CommonArgs common_;
  bool dot_ = false, json_ = false;
  std::string outdir_;
};

}  // namespace

std::unique_ptr<Command> MakeGraphCommand() { return std::make_unique<GraphCommand>(); }

}  // namespace intgrl::cli
