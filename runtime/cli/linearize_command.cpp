// `intgrl linearize FILE --inputs U1,U2 --outputs Y1,Y2 [--at T] [--set ...]
// [--json OUT.json]`: dx/dt = A x + B u, y = C x + D u about the state at
// TIME T (default 0: after INITIAL), its matrices with row and column names
// and the eigenvalues of A with damping ratio and natural frequency.
#include "runtime/cli/linearize_command.h"

#include <iostream>

#include <fmt/format.h>

#include "runtime/analysis/linear_model.h"
#include "runtime/analysis/modes.h"
#include "runtime/cli/analysis_args.h"
#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/linear_model_output.h"

namespace intgrl::cli {
namespace {

class LinearizeCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand(
        "linearize", "the state-space model dx/dt = A x + B u, y = C x + D u about an operating point");
    AddCommon(*cmd, common_);
    cmd->add_option("--inputs", inputs_, "U1,U2,...: the inputs u, data names (PARAM, CONST, INCON)")
        ->allow_extra_args(false);
    cmd->add_option("--outputs", outputs_, "Y1,Y2,...: the outputs y, any variables")->allow_extra_args(false);
    cmd->add_option("--at", at_, "linearize at this TIME of the first run (default 0: after INITIAL)")
        ->check(ZeroOrAbove());
    cmd->add_option("--set", settings_, "NAME=VALUE: as for run; repeatable");
    cmd->add_option("--json", json_, "also write the model to this JSON file");
    return cmd;
  }

  int Execute() override {
    Options options = AnalysisOptions(common_);
    if (!ParseSettings(settings_, options.overrides)) return kExitUsage;
    Interpreter in(options);
    if (int status = LoadListing(in, common_.file); status >= 0) return status;
    analysis::LinearizeRequest request{Names(inputs_), Names(outputs_)};
    int status = kExitOk;
    analysis::OperatingPoint point;
    analysis::LinearModel model;
    if (!LinearizeAt(in, {"linearize", "--inputs", "--outputs"}, at_, request, point, model, status)) return status;
    const std::vector<analysis::Mode> modes = analysis::Modes(model.a);
    const std::string& time_name = in.program().system_name(runtime::SystemSlot::Time);
    std::cout << fmt::format("linear model of {} at {} = {} (run 1): dx/dt = A x + B u, y = C x + D u\n\n",
                             common_.file, time_name, RoundTrip(point.time))
              << FormatLinearModel(model, modes, time_name);
    if (!json_.empty() && !WriteTextFile(json_, LinearModelJson(model, modes))) return kExitIoError;
    return kExitOk;
  }

 private:
  CommonArgs common_;
  std::vector<std::string> inputs_, outputs_, settings_;
  double at_ = 0.0;
  std::string json_;
};

}  // namespace

std::unique_ptr<Command> MakeLinearizeCommand() { return std::make_unique<LinearizeCommand>(); }

}  // namespace intgrl::cli
