// `intgrl run` and `intgrl plot`: run a listing, print its PRINT table and
// write the CSV, JSON and plot files asked for.
#include "runtime/cli/run_command.h"

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/interrupt.h"
#include "runtime/plot/graph_spec.h"
#include "runtime/plot/plot_writer.h"
#include "runtime/output/print_plot.h"
#include "runtime/output/range_table.h"

namespace intgrl::cli {
namespace {

// Output files besides the PRINT table: CSV, JSON and plots (docs/plotting.md).
struct OutputArgs {
  std::string csv_path;
  std::string json_path;
  std::vector<std::string> vars;        // --vars: CSV columns and JSON series
  std::vector<std::string> plot_vars;   // --plot, or the VARs of `intgrl plot`
  std::vector<std::string> labels;      // --label: caption of that graph
  std::string outdir;                   // --outdir: where plots go
  std::string plot_format;              // --plot-format png|svg|pdf
  std::string plots;                    // --plots images: OUTPUT cards as images too
  bool graph_cards = true;              // `intgrl plot` draws only its VARs
  bool list_files = false;              // `intgrl plot` prints the files it wrote
};

void AddOutputOptions(CLI::App& cmd, OutputArgs& out) {
  cmd.add_option("--outdir", out.outdir, "draw the plots into this directory (default: .); "
                                         "for run, also turns on drawing the GRAPH cards");
  cmd.add_option("--plot-format", out.plot_format, "png (default), svg or pdf")
      ->check(CLI::IsMember({"png", "svg", "pdf"}));
  cmd.add_option("--label", out.labels, "a caption line for the graph of chosen variables; repeatable")
      ->allow_extra_args(false);
}

// --vars names -> output columns (TIME, by the listing's name for it, is
// always the first column and is skipped here); false, with a message, if
// the listing lacks one.
bool ResolveVars(const intgrl::Interpreter& in, const std::vector<std::string>& names,
                 std::vector<runtime::OutputVariable>& out) {
  const std::string& time_name = in.program().system_name(runtime::SystemSlot::Time);
  for (const std::string& n : names) {
    if (n == time_name) continue;
    std::uint32_t slot = in.program().find(n);
    if (slot >= in.program().slot_count) {
      std::cerr << "intgrl: " << n << " is not a variable of the listing\n";
      return false;
    }
    out.push_back(runtime::OutputVariable{n, slot});
  }
  return true;
}

runtime::PlotRequest MakePlotRequest(const CommonArgs& args, const OutputArgs& out) {
  runtime::PlotRequest r;
  r.graph_cards = out.graph_cards;
  r.output_cards = out.plots == "images";
  r.variables = Names(out.plot_vars);
  r.caption = out.labels;
  r.outdir = out.outdir.empty() ? "." : out.outdir;
  r.stem = Stem(args.file);
  r.listing_name = args.file.substr(args.file.find_last_of('/') + 1);
  if (!out.plot_format.empty()) runtime::ParsePlotFormat(out.plot_format, r.format);
  return r;
}

// Plots are drawn when asked for: GRAPH cards with --outdir, --plot-format
// or --plots images, so that a plain `intgrl run` writes no files.
bool WantsPlots(const OutputArgs& out) {
  return !out.outdir.empty() || !out.plot_format.empty() || !out.plots.empty() ||
         !out.plot_vars.empty();
}

const char* StatusName(runtime::RunStatus status) {
  switch (status) {
    case runtime::RunStatus::Ok: return "ok";
    case runtime::RunStatus::InputError: return "input-error";
    case runtime::RunStatus::RuntimeError: return "runtime-error";
    case runtime::RunStatus::StepLimit: return "step-limit";
    case runtime::RunStatus::Timeout: return "timeout";
    case runtime::RunStatus::Interrupted: return "interrupted";
  }
  return "runtime-error";
}

int RunListing(const CommonArgs& args, const std::vector<std::string>& settings, const std::string& method,
        const OutputArgs& output, bool quiet, bool stats, runtime::RunLimits limits) {
  const std::string& csv_path = output.csv_path;
  intgrl::Options options = MakeOptions(args);
  if (!ParseSettings(settings, options.overrides)) return kExitUsage;
  options.method = method;
  limits.interrupted = InstallInterruptHandler();
  options.limits = limits;
  for (char& c : options.method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  intgrl::Interpreter in(options);
  if (int status = Load(in, args.file); status >= 0) return status;

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "intgrl: cannot write " << csv_path << "\n";
      return kExitIoError;
    }
  }
  std::vector<runtime::OutputVariable> columns;
  if (!ResolveVars(in, Names(output.vars), columns)) return kExitUsage;
  // TIME, by the listing's name for it, has a slot like any variable.
  for (const std::string& n : Names(output.plot_vars)) {
    if (in.program().find(n) >= in.program().slot_count) {
      std::cerr << "intgrl: " << n << " is not a variable of the listing\n";
      return kExitUsage;
    }
  }
  std::ofstream json;
  if (!output.json_path.empty()) {
    json.open(output.json_path);
    if (!json) {
      std::cerr << "intgrl: cannot write " << output.json_path << "\n";
      return kExitIoError;
    }
  }
  lang::DiagnosticSink plot_diags;  // the same warning twice is kept once
  CheckGraphs(in, plot_diags);
  std::size_t plot_before = plot_diags.all().size();
  runtime::ObserverList observers;
  runtime::PrintTableWriter table(std::cout);
  runtime::CsvWriter csv_writer(csv, in.planned_runs() != 1, columns);
  std::vector<std::string> set_names;
  for (const auto& [name, value] : options.overrides) set_names.push_back(name);
  runtime::JsonWriter json_writer(runtime::DataVariables(in.listing(), in.program(), set_names),
                                          columns);
  runtime::PlotWriter plots(in.listing(), in.program(), MakePlotRequest(args, output), plot_diags);
  if (!quiet) observers.Add(&table);
  runtime::PrintPlotWriter print_plots(in.listing(), in.program(), std::cout);
  runtime::RangeTable ranges(in.listing(), in.program(), std::cout);
  if (!quiet) observers.Add(&print_plots);  // OUTPUT, PRTPLT after each run
  if (!quiet) observers.Add(&ranges);       // RANGE tables
  if (csv.is_open()) observers.Add(&csv_writer);
  if (json.is_open()) observers.Add(&json_writer);
  if (WantsPlots(output)) observers.Add(&plots);

  std::size_t before = in.diagnostics().all().size();
  runtime::RunStats run_stats;
  runtime::RunStatus status = in.Run(observers, &run_stats);
  std::cout.flush();
  const auto& all = in.diagnostics().all();
  for (std::size_t i = before; i < all.size(); ++i) std::cerr << lang::Render(all[i], in.sources());
  for (std::size_t i = plot_before; i < plot_diags.all().size(); ++i) {
    std::cerr << lang::Render(plot_diags.all()[i], in.sources());
  }
  if (json.is_open()) {
    runtime::JsonSummary summary{args.file, StatusName(status), run_stats.runs, run_stats.steps,
                                         run_stats.evaluations, {}};
    for (std::size_t i = before; i < all.size(); ++i) summary.errors.push_back(all[i].message);
    json_writer.Write(json, summary);
    if (!json) {
      std::cerr << "intgrl: error writing " << output.json_path << "\n";
      return kExitIoError;
    }
  }
  for (const std::string& f : plots.files()) {
    if (output.list_files) std::cout << f << "\n";
  }
  for (const std::string& e : plots.errors()) std::cerr << "intgrl: " << e << "\n";
  if (!plots.errors().empty()) return kExitIoError;
  if (stats) {
    std::cerr << runtime::FormatStats(run_stats);
  }
  if (csv.is_open() && !csv) {
    std::cerr << "intgrl: error writing " << csv_path << "\n";
    return kExitIoError;
  }
  switch (status) {
    case runtime::RunStatus::Ok: return 0;
    case runtime::RunStatus::InputError: return kExitDataError;
    case runtime::RunStatus::RuntimeError: return kExitRuntime;
    case runtime::RunStatus::StepLimit: return kExitStepLimit;
    case runtime::RunStatus::Timeout: return kExitTimeout;
    case runtime::RunStatus::Interrupted: return kExitInterrupted;
  }
  return kExitRuntime;
}


class RunCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* run = app.add_subcommand("run", "run a listing and print its PRINT table");
    AddCommon(*run, args_);
    AddTier(*run, args_);
    AddComputeOptions(*run, compute_);
    run->add_option("--csv", output_.csv_path, "write TIME and every PRINT/SAVE/OUTPUT variable to this CSV file");
    run->add_option("--vars", output_.vars, "A,B,...: the CSV columns and JSON series after TIME")
        ->allow_extra_args(false);
    run->add_option("--json", output_.json_path, "write each run's metadata and series to this JSON file");
    run->add_option("--plot", output_.plot_vars, "A,B,...: also draw these variables against TIME")
        ->allow_extra_args(false);
    run->add_option("--plots", output_.plots, "images: draw the OUTPUT cards as images too")
        ->check(CLI::IsMember({"images"}));
    AddOutputOptions(*run, output_);
    run->add_flag("--quiet", quiet_, "do not print the PRINT table");
    run->add_flag("--stats", stats_,
                  "print steps, rejected steps, evaluations, events and the method's own counters "
                  "(CVODE's) on stderr");
    return run;
  }
  int Execute() override {
    return RunListing(args_, compute_.settings, compute_.method, output_, quiet_, stats_, compute_.limits);
  }

 private:
  CommonArgs args_;
  ComputeArgs compute_;
  OutputArgs output_;
  bool quiet_ = false;
  bool stats_ = false;
};

class PlotCommand : public Command {
 public:
  PlotCommand() {
    output_.graph_cards = false;
    output_.list_files = true;
  }
  CLI::App* Register(CLI::App& app) override {
    CLI::App* plot = app.add_subcommand("plot", "run a listing and draw chosen variables against TIME");
    AddCommon(*plot, args_);
    AddTier(*plot, args_);
    plot->add_option("vars", output_.plot_vars, "the variables to draw (names, or A,B,...)")->required();
    plot->add_option("--set", settings_, "NAME=VALUE: as for run; repeatable");
    plot->add_option("--method", method_, "integration method, replacing the METHOD card");
    AddOutputOptions(*plot, output_);
    return plot;
  }
  int Execute() override { return RunListing(args_, settings_, method_, output_, true, false, {}); }

 private:
  CommonArgs args_;
  std::vector<std::string> settings_;
  std::string method_;
  OutputArgs output_;
};

}  // namespace

std::unique_ptr<Command> MakeRunCommand() { return std::make_unique<RunCommand>(); }
std::unique_ptr<Command> MakePlotCommand() { return std::make_unique<PlotCommand>(); }

}  // namespace intgrl::cli
