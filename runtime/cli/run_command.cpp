// `intgrl run` and `intgrl plot`: run a listing, print its PRINT table and
// write the CSV, JSON and plot files asked for.
#include "runtime/cli/run_command.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iostream>
#include <string>
#include <vector>

#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/interrupt.h"

namespace intgrl::cli {
namespace {

// Output files besides the PRINT table: CSV, JSON and plots (docs/plotting.md).
struct OutputArgs {
  std::string csv_path;
  std::string json_path;
  std::string res_path;                 // --res: an FST listing's RES.DAT table to this file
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
bool ResolveVars(const Model& model, const std::vector<std::string>& names, std::vector<OutputVariable>& out) {
  for (const std::string& n : names) {
    if (n == model.system_names()[0]) continue;
    std::uint32_t slot = model.slot(n);
    if (slot == kNoSlot) {
      std::cerr << "intgrl: " << n << " is not a variable of the listing\n";
      return false;
    }
    out.push_back(OutputVariable{n, slot});
  }
  return true;
}

PlotOptions MakePlotOptions(const CommonArgs& args, const OutputArgs& out) {
  PlotOptions r;
  r.graph_cards = out.graph_cards;
  r.output_cards = out.plots == "images";
  r.variables = Names(out.plot_vars);
  r.caption = out.labels;
  r.outdir = out.outdir.empty() ? "." : out.outdir;
  r.stem = Stem(args.file);
  r.listing_name = args.file.substr(args.file.find_last_of('/') + 1);
  if (out.plot_format == "svg") r.format = PlotFormat::Svg;
  if (out.plot_format == "pdf") r.format = PlotFormat::Pdf;
  return r;
}

// Plots are drawn when asked for: GRAPH cards with --outdir, --plot-format
// or --plots images, so that a plain `intgrl run` writes no files.
bool WantsPlots(const OutputArgs& out) {
  return !out.outdir.empty() || !out.plot_format.empty() || !out.plots.empty() ||
         !out.plot_vars.empty();
}

// --outdir DIR: made with its parents if it does not exist; false, with a
// message, if it cannot be.
bool MakeOutdir(const std::string& dir) {
  if (dir.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return true;
  std::cerr << "intgrl: --outdir " << dir << ": cannot make the directory: " << ec.message() << "\n";
  return false;
}

// Opens `path` for writing unless it is empty; false, with a message, if it
// cannot be.
bool OpenOutput(const std::string& path, std::ofstream& file) {
  if (path.empty()) return true;
  file.open(path);
  if (file) return true;
  std::cerr << "intgrl: cannot write " << path << "\n";
  return false;
}

int RunListing(const CommonArgs& args, const std::vector<std::string>& settings, const std::string& method,
               const OutputArgs& output, bool quiet, bool stats, RunLimits limits, bool keep_going = false) {
  LoadOptions load = MakeLoadOptions(args);
  if (!ParseSettings(settings, load.set)) return kExitUsage;
  load.method = method;
  for (char& c : load.method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (!CheckMethodOption(load.method)) return kExitUsage;
  RunOptions options;
  options.keep_going = keep_going;
  options.tier = ParseTier(args.tier);
  if (std::string why = TierUnavailable(args); !why.empty()) {
    std::cerr << "intgrl: " << why << "\n";
    return kExitUnavailable;
  }
  options.code_cache = !args.no_cache;
  options.limits = limits;
  options.limits.interrupted = InstallInterruptHandler();
  int load_status = 0;
  LoadResult loaded = Load(args.file, load, load_status);
  if (!loaded) return load_status;
  const Model& model = *loaded.model;

  std::ofstream csv, json;
  if (!OpenOutput(output.csv_path, csv) || !OpenOutput(output.json_path, json)) return kExitIoError;
  std::vector<OutputVariable> columns;
  if (!ResolveVars(model, Names(output.vars), columns)) return kExitUsage;
  // TIME, by the listing's name for it, has a slot like any variable.
  for (const std::string& n : Names(output.plot_vars)) {
    if (model.slot(n) == kNoSlot) {
      std::cerr << "intgrl: " << n << " is not a variable of the listing\n";
      return kExitUsage;
    }
  }
  // An FST listing prints FST's RES.DAT table instead of the PRINT table.
  std::ofstream res_file;
  if (!output.res_path.empty() && !model.fst()) {
    std::cerr << "intgrl: --res writes the RES.DAT table of an FST listing; " << args.file << " is not one\n";
    return kExitUsage;
  }
  if (!OpenOutput(output.res_path, res_file)) return kExitIoError;
  std::unique_ptr<Observer> res = MakeResDatWriter(model, res_file.is_open() ? res_file : std::cout);
  // What the FORTRAN subprograms WRITE goes to stdout where it is made, as
  // on FST's console: between the RES.DAT rows when the table is on stdout.
  std::unique_ptr<Observer> text = MakeTextWriter(std::cout);
  ObserverList observers;
  std::unique_ptr<Observer> table = MakePrintTable(std::cout);
  std::unique_ptr<Observer> print_plots = MakePrintPlots(model, std::cout);  // OUTPUT, PRTPLT after each run
  std::unique_ptr<Observer> ranges = MakeRangeTables(model, std::cout);      // RANGE tables
  std::unique_ptr<Observer> csv_writer = MakeCsvWriter(csv, model.planned_runs() != 1, columns);
  std::unique_ptr<JsonOutput> json_writer = MakeJsonWriter(model, columns);
  std::unique_ptr<PlotOutput> plots = MakePlotWriter(model, MakePlotOptions(args, output));
  if (res != nullptr && (!quiet || res_file.is_open())) observers.Add(res.get());
  if (res != nullptr && !quiet) observers.Add(text.get());
  if (!quiet) {
    if (res == nullptr) observers.Add(table.get());
    observers.Add(print_plots.get());
    observers.Add(ranges.get());
  }
  if (WantsPlots(output) && !MakeOutdir(output.outdir)) return kExitIoError;
  if (csv.is_open()) observers.Add(csv_writer.get());
  if (json.is_open()) observers.Add(json_writer.get());
  if (WantsPlots(output)) observers.Add(plots.get());

  RunOutcome outcome = model.Run(options, observers);
  std::cout.flush();
  std::cerr << RenderAll(outcome.diagnostics);
  if (json.is_open()) {
    JsonSummary summary{args.file, StatusName(outcome.status), outcome.stats.runs, outcome.stats.steps,
                        outcome.stats.evaluations, {}};
    for (const Diagnostic& d : outcome.diagnostics) summary.errors.push_back(d.message);
    json_writer->Write(json, summary);
    if (!json) {
      std::cerr << "intgrl: error writing " << output.json_path << "\n";
      return kExitIoError;
    }
  }
  if (output.list_files) {
    for (const std::string& f : plots->files()) std::cout << f << "\n";
  }
  for (const std::string& e : plots->errors()) std::cerr << "intgrl: " << e << "\n";
  if (!plots->errors().empty()) return kExitIoError;
  if (stats) std::cerr << FormatStats(outcome.stats);
  if (res_file.is_open() && !res_file) {
    std::cerr << "intgrl: error writing " << output.res_path << "\n";
    return kExitIoError;
  }
  if (csv.is_open() && !csv) {
    std::cerr << "intgrl: error writing " << output.csv_path << "\n";
    return kExitIoError;
  }
  return ExitCode(outcome.status);
}

class RunCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* run = app.add_subcommand("run", "run a listing and print its PRINT table");
    AddCommon(*run, args_);
    AddTier(*run, args_);
    AddComputeOptions(*run, compute_);
    run->add_option("--res", output_.res_path,
                    "FST listings: write the RES.DAT table to this file instead of stdout (docs/fst.md)");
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
    AddWerror(*run, args_);
    run->add_flag("--keep-going", keep_going_,
                  "when a run fails part-way (a fault such as a division by zero), report it and "
                  "still make the runs after it; exit 70 if any failed");
    run->add_flag("--stats", stats_,
                  "print steps, rejected steps, evaluations, events and the method's own counters "
                  "(CVODE's) on stderr");
    return run;
  }
  int Execute() override {
    return RunListing(args_, compute_.settings, compute_.method, output_, quiet_, stats_, compute_.limits,
                      keep_going_);
  }

 private:
  CommonArgs args_;
  ComputeArgs compute_;
  OutputArgs output_;
  bool quiet_ = false;
  bool keep_going_ = false;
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
    plot->add_option("--set", settings_, "NAME=VALUE: as for run; repeatable")
        ->allow_extra_args(false);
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
