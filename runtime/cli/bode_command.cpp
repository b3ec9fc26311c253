// `intgrl bode FILE --input U --output Y --from F0 --to F1 [--points N]
// [--at T] [--csv OUT.csv] [--outdir DIR]`: the frequency response from one
// input to one output of the linear model about the point at TIME T, F0 to
// F1 Hz log-spaced; the gain and phase margins and the bandwidth when they
// exist; CSV columns FREQ_HZ,MAG_DB,PHASE_DEG; DIR/<listing>_bode.png.
#include "runtime/cli/bode_command.h"

#include <cmath>

#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "runtime/analysis/bode_plot.h"
#include "runtime/analysis/frequency_response.h"
#include "runtime/analysis/linear_model.h"
#include "runtime/analysis/loop_margins.h"
#include "runtime/cli/analysis_args.h"
#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {
namespace {

std::string Csv(const std::vector<analysis::FrequencyPoint>& r) {
  std::string out = "FREQ_HZ,MAG_DB,PHASE_DEG\n";
  for (const analysis::FrequencyPoint& p : r) {
    out += fmt::format("{},{},{}\n", RoundTrip(p.hz), RoundTrip(p.magnitude_db),
                       RoundTrip(p.phase_deg));
  }
  return out;
}

// |G| = 0 at every point: the output does not depend on the input at all.
bool NoResponse(const std::vector<analysis::FrequencyPoint>& response) {
  for (const analysis::FrequencyPoint& p : response) {
    if (!std::isinf(p.magnitude_db) || p.magnitude_db > 0) return false;
  }
  return !response.empty();
}

std::string Summary(const analysis::LoopMargins& m, double f0, double f1) {
  const std::string range = fmt::format("between {} and {} Hz", Short(f0), Short(f1));
  std::string out;
  out += m.dc_gain_db ? fmt::format("DC gain            {} dB\n", Short(*m.dc_gain_db))
                      : "DC gain            none (A is singular: an integrator, or G(0) = 0)\n";
  if (m.bandwidth_hz) {
    out += fmt::format("bandwidth          {} Hz (-3 dB from the DC gain)\n", Short(*m.bandwidth_hz));
  } else if (m.bandwidth_below_range) {
    out += fmt::format("bandwidth          below {} Hz (|G| is already 3 dB below the DC gain there)\n", Short(f0));
  } else {
    out += m.dc_gain_db ? fmt::format("bandwidth          above {} Hz (|G| stays within 3 dB of the DC gain)\n", Short(f1))
                        : "bandwidth          none (no DC gain)\n";
  }
  out += m.gain ? fmt::format("gain margin        {} dB at {} Hz (phase -180 deg)\n", Short(m.gain->value), Short(m.gain->hz))
                : "gain margin        none: the phase does not cross -180 deg " + range + "\n";
  out += m.phase ? fmt::format("phase margin       {} deg at {} Hz (|G| = 0 dB)\n", Short(m.phase->value),
                               Short(m.phase->hz))
                 : "phase margin       none: |G| does not cross 0 dB " + range + "\n";
  return out;
}

class BodeCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("bode", "the frequency response from one input to one output, with "
                                               "gain and phase margins, bandwidth, CSV and a Bode plot");
    AddCommon(*cmd, common_);
    cmd->add_option("--input", input_, "U: the input, a data name (PARAM, CONST, INCON)")->required();
    cmd->add_option("--output", output_, "Y: the output, any variable")->required();
    cmd->add_option("--from", f0_, "F0: the lowest frequency, Hz (cycles per unit of TIME)")
        ->required()->check(AboveZero());
    cmd->add_option("--to", f1_, "F1: the highest frequency, Hz")->required()->check(AboveZero());
    cmd->add_option("--points", points_, "N: log-spaced frequencies from F0 to F1 (default 200)")
        ->check(CLI::Range(2, 1000000));
    cmd->add_option("--at", at_, "linearize at this TIME of the first run (default 0: after INITIAL)")
        ->check(ZeroOrAbove());
    cmd->add_option("--set", settings_, "NAME=VALUE: as for run; repeatable");
    cmd->add_option("--csv", csv_, "write FREQ_HZ,MAG_DB,PHASE_DEG to this CSV file");
    cmd->add_option("--outdir", outdir_, "draw the Bode plot into DIR/<listing>_bode.png");
    return cmd;
  }

  int Execute() override {
    if (!(f1_ > f0_)) {
      std::cerr << "intgrl bode: --to " << Short(f1_) << " must be above --from " << Short(f0_) << "\n";
      return kExitUsage;
    }
    Options options = AnalysisOptions(common_);
    if (!ParseSettings(settings_, options.overrides)) return kExitUsage;
    Interpreter in(options);
    if (int status = LoadListing(in, common_.file); status >= 0) return status;
    analysis::LinearizeRequest request{Names({input_}), Names({output_})};
    if (request.inputs.size() != 1 || request.outputs.size() != 1) {
      std::cerr << "intgrl bode: --input and --output take one name each\n";
      return kExitUsage;
    }
    int status = kExitOk;
    analysis::OperatingPoint point;
    analysis::LinearModel model;
    if (!LinearizeAt(in, {"bode", "--input", "--output"}, at_, request, point, model, status)) return status;
    const auto response = analysis::FrequencyResponse(model, 0, 0, f0_, f1_, points_);
    if (NoResponse(response)) {
      // A blank plot and a CSV of -inf would look like a result.
      std::cerr << fmt::format("intgrl bode: {} does not respond to {} in the model linearized at {} = {}: "
                               "G is zero at every frequency (no path from the input to the output; "
                               "`intgrl linearize` shows B, C and D)\n",
                               request.outputs[0], request.inputs[0],
                               in.program().system_name(runtime::SystemSlot::Time), RoundTrip(point.time));
      return kExitDataError;
    }
    const analysis::LoopMargins margins = analysis::FindMargins(model, 0, 0, response);
    const std::string& time_name = in.program().system_name(runtime::SystemSlot::Time);
    const std::string at = fmt::format("{} = {}", time_name, RoundTrip(point.time));
    std::cout << fmt::format("frequency response of {} from {} to {} at {} (run 1), {} to {} Hz, {} points\n",
                             common_.file, request.inputs[0], request.outputs[0], at, Short(f0_), Short(f1_),
                             points_)
              << Summary(margins, f0_, f1_);
    if (!csv_.empty() && !WriteTextFile(csv_, Csv(response))) return kExitIoError;
    if (!outdir_.empty()) return DrawPlot(response, request, at);
    return kExitOk;
  }

 private:
  int DrawPlot(const std::vector<analysis::FrequencyPoint>& response, const analysis::LinearizeRequest& request,
               const std::string& at) {
    std::error_code ec;
    std::filesystem::create_directories(outdir_, ec);
    const std::string path = outdir_ + "/" + Stem(common_.file) + "_bode.png";
    analysis::BodePlotRequest plot;
    plot.caption = {fmt::format("BODE PLOT: {} TO {}", request.inputs[0], request.outputs[0]),
                    fmt::format("linearized at {}", at)};
    plot.footer = common_.file.substr(common_.file.find_last_of('/') + 1);
    std::string error;
    if (!runtime::RenderPlot(analysis::LayOutBodePlot(response, plot), runtime::PlotFormat::Png, path, error)) {
      std::cerr << "intgrl: " << error << "\n";
      return kExitIoError;
    }
    std::cout << path << "\n";
    return kExitOk;
  }

  CommonArgs common_;
  std::string input_, output_, csv_, outdir_;
  double f0_ = 0.0, f1_ = 0.0, at_ = 0.0;
  int points_ = 200;
  std::vector<std::string> settings_;
};

}  // namespace

std::unique_ptr<Command> MakeBodeCommand() { return std::make_unique<BodeCommand>(); }

}  // namespace intgrl::cli
