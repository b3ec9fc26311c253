// The intgrl command line: run, check and dump CSMP / DSL/VS listings.
//
// Exit status (sysexits.h style, as clox and Wren use):
//   0  success            64  usage error (bad command line)
//   65 the listing has errors (nothing was run, or a run could not start)
//   66 the listing cannot be read
//   70 a run failed part-way (output written until then is kept)
//   74 an output file cannot be written
//   75 --max-steps or --max-evaluations stopped a run (EX_TEMPFAIL: try again with more)
//   124 --timeout stopped a run (as timeout(1) does)
//   130 SIGINT stopped a run (128 + SIGINT, the shell's convention)
// In the last four cases the output written so far is complete and flushed.
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "runtime/graph_spec.h"
#include "runtime/intgrl.h"
#include "runtime/plot_writer.h"
#include "runtime/print_plot.h"
#include "runtime/range_table.h"
#include "runtime/report.h"

namespace {

constexpr int kExitUsage = 64;
constexpr int kExitDataError = 65;
constexpr int kExitNoInput = 66;
constexpr int kExitRuntime = 70;
constexpr int kExitIoError = 74;
constexpr int kExitStepLimit = 75;
constexpr int kExitTimeout = 124;
constexpr int kExitInterrupted = 130;

// The program's one piece of global mutable state, and unavoidably so: a
// signal handler may only communicate through a volatile std::sig_atomic_t
// with static storage ([support.signal]). The run loop polls it between
// steps through RunLimits::interrupted, so a run stops at a step boundary
// with its output complete. A second SIGINT kills the process as usual.
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void OnInterrupt(int) {
  g_interrupted = 1;
  std::signal(SIGINT, SIG_DFL);
}

struct CommonArgs {
  std::string file;
  std::string dialect = "auto";
  std::string nstar = "increment";
  bool cols72 = false;
  bool ibm_float = false;
  std::string tier = "auto";  // run and plot: the evaluator (runtime/jit.h)
};

void AddCommon(CLI::App& cmd, CommonArgs& args) {
  cmd.add_option("file", args.file, "the listing (a CSMP III or DSL/VS deck)")->required();
  cmd.add_option("--dialect", args.dialect,
                 "auto (DSL/VS if the deck has DERIVATIVE, CONTRL or SAVE), csmp3 or dslvs")
      ->check(CLI::IsMember({"auto", "csmp3", "dslvs"}));
  cmd.add_flag("--cols72", args.cols72, "ignore columns 73-80 of every card (sequence numbers)");
  cmd.add_flag("--ibm-float", args.ibm_float,
               "compute REALs as IBM System/360 short hexadecimal floats, truncated after every "
               "operation, to match old printouts digit for digit (docs/ibm-float.md)");
  cmd.add_option("--nstar", args.nstar,
                 "n*v in a PARAM list: increment (Stenstrom's CSMP III reading, the default: n more "
                 "values, each v more than the last) or repeat (S/360: v n times)")
      ->check(CLI::IsMember({"increment", "repeat"}));
}

// --tier for the subcommands that run a listing.
void AddTier(CLI::App& cmd, CommonArgs& args) {
  cmd.add_option("--tier", args.tier,
                 "the evaluator: auto (the default: interpret, compile to native code with LLVM "
                 "once a run is long), jit (compile before the run) or interp (never compile)")
      ->check(CLI::IsMember({"auto", "jit", "interp"}));
}

intgrl::lang::Dialect ParseDialect(const std::string& s) {
  if (s == "csmp3") return intgrl::lang::Dialect::Csmp3;
  if (s == "dslvs") return intgrl::lang::Dialect::DslVs;
  return intgrl::lang::Dialect::Auto;
}

// Parses NAME=VALUE; false if it is not of that form.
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

// Loads the listing and prints its diagnostics; returns an exit status, or -1 if loaded.
int Load(intgrl::Interpreter& in, const std::string& file) {
  bool ok = in.LoadFile(file);
  std::cerr << in.RenderDiagnostics();
  if (ok) return -1;
  return in.file_unreadable() ? kExitNoInput : kExitDataError;
}

intgrl::Options MakeOptions(const CommonArgs& args) {
  intgrl::Options o;
  o.dialect = ParseDialect(args.dialect);
  o.truncate_at_72 = args.cols72;
  o.ibm_float = args.ibm_float;
  intgrl::runtime::ParseTier(args.tier, o.tier);
  if (o.tier == intgrl::runtime::Tier::Jit && !intgrl::runtime::JitAvailable()) {
    std::cerr << "intgrl: --tier jit: this build has no JIT (INTGRL_JIT=OFF); interpreting\n";
  }
  o.nstar = args.nstar == "repeat" ? intgrl::lang::NStarReading::Repeat : intgrl::lang::NStarReading::Increment;
  return o;
}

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

// Splits "A,B" items into upper-case names.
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

// --vars names -> output columns (TIME, by the listing's name for it, is
// always the first column and is skipped here); false, with a message, if
// the listing lacks one.
bool ResolveVars(const intgrl::Interpreter& in, const std::vector<std::string>& names,
                 std::vector<intgrl::runtime::OutputVariable>& out) {
  const std::string& time_name = in.program().system_name(intgrl::runtime::SystemSlot::Time);
  for (const std::string& n : names) {
    if (n == time_name) continue;
    std::uint32_t slot = in.program().find(n);
    if (slot >= in.program().slot_count) {
      std::cerr << "intgrl: " << n << " is not a variable of the listing\n";
      return false;
    }
    out.push_back(intgrl::runtime::OutputVariable{n, slot});
  }
  return true;
}

// The file name of the listing without directory and extension.
std::string Stem(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

intgrl::runtime::PlotRequest MakePlotRequest(const CommonArgs& args, const OutputArgs& out) {
  intgrl::runtime::PlotRequest r;
  r.graph_cards = out.graph_cards;
  r.output_cards = out.plots == "images";
  r.variables = Names(out.plot_vars);
  r.caption = out.labels;
  r.outdir = out.outdir.empty() ? "." : out.outdir;
  r.stem = Stem(args.file);
  r.listing_name = args.file.substr(args.file.find_last_of('/') + 1);
  if (!out.plot_format.empty()) intgrl::runtime::ParsePlotFormat(out.plot_format, r.format);
  return r;
}

// Plots are drawn when asked for: GRAPH cards with --outdir, --plot-format
// or --plots images, so that a plain `intgrl run` writes no files.
bool WantsPlots(const OutputArgs& out) {
  return !out.outdir.empty() || !out.plot_format.empty() || !out.plots.empty() ||
         !out.plot_vars.empty();
}

// Reports the warnings about GRAPH cards (unknown options) of every run into
// `sink` and prints them.
void CheckGraphs(const intgrl::Interpreter& in, intgrl::lang::DiagnosticSink& sink) {
  for (std::size_t r = 0; r < in.listing().runs.size(); ++r) intgrl::runtime::ReadGraphSpecs(in.listing(), r, sink);
  for (const intgrl::lang::Diagnostic& d : sink.all()) std::cerr << intgrl::lang::Render(d, in.sources());
}

const char* StatusName(intgrl::runtime::RunStatus status) {
  switch (status) {
    case intgrl::runtime::RunStatus::Ok: return "ok";
    case intgrl::runtime::RunStatus::InputError: return "input-error";
    case intgrl::runtime::RunStatus::RuntimeError: return "runtime-error";
    case intgrl::runtime::RunStatus::StepLimit: return "step-limit";
    case intgrl::runtime::RunStatus::Timeout: return "timeout";
    case intgrl::runtime::RunStatus::Interrupted: return "interrupted";
  }
  return "runtime-error";
}

int Run(const CommonArgs& args, const std::vector<std::string>& settings, const std::string& method,
        const OutputArgs& output, bool quiet, bool stats, intgrl::runtime::RunLimits limits) {
  const std::string& csv_path = output.csv_path;
  intgrl::Options options = MakeOptions(args);
  for (const std::string& s : settings) {
    std::string name;
    double value = 0.0;
    if (!ParseSetting(s, name, value)) {
      std::cerr << "intgrl: --set wants NAME=VALUE with a number, not '" << s << "'\n";
      return kExitUsage;
    }
    options.overrides[name] = value;
  }
  options.method = method;
  limits.interrupted = &g_interrupted;
  options.limits = limits;
  std::signal(SIGINT, OnInterrupt);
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
  std::vector<intgrl::runtime::OutputVariable> columns;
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
  intgrl::lang::DiagnosticSink plot_diags;  // the same warning twice is kept once
  CheckGraphs(in, plot_diags);
  std::size_t plot_before = plot_diags.all().size();
  intgrl::runtime::ObserverList observers;
  intgrl::runtime::PrintTableWriter table(std::cout);
  intgrl::runtime::CsvWriter csv_writer(csv, in.planned_runs() != 1, columns);
  std::vector<std::string> set_names;
  for (const auto& [name, value] : options.overrides) set_names.push_back(name);
  intgrl::runtime::JsonWriter json_writer(intgrl::runtime::DataVariables(in.listing(), in.program(), set_names),
                                          columns);
  intgrl::runtime::PlotWriter plots(in.listing(), in.program(), MakePlotRequest(args, output), plot_diags);
  if (!quiet) observers.Add(&table);
  intgrl::runtime::PrintPlotWriter print_plots(in.listing(), in.program(), std::cout);
  intgrl::runtime::RangeTable ranges(in.listing(), in.program(), std::cout);
  if (!quiet) observers.Add(&print_plots);  // OUTPUT, PRTPLT after each run
  if (!quiet) observers.Add(&ranges);       // RANGE tables
  if (csv.is_open()) observers.Add(&csv_writer);
  if (json.is_open()) observers.Add(&json_writer);
  if (WantsPlots(output)) observers.Add(&plots);

  std::size_t before = in.diagnostics().all().size();
  intgrl::runtime::RunStats run_stats;
  intgrl::runtime::RunStatus status = in.Run(observers, &run_stats);
  std::cout.flush();
  const auto& all = in.diagnostics().all();
  for (std::size_t i = before; i < all.size(); ++i) std::cerr << intgrl::lang::Render(all[i], in.sources());
  for (std::size_t i = plot_before; i < plot_diags.all().size(); ++i) {
    std::cerr << intgrl::lang::Render(plot_diags.all()[i], in.sources());
  }
  if (json.is_open()) {
    intgrl::runtime::JsonSummary summary{args.file, StatusName(status), run_stats.runs, run_stats.steps,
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
    std::cerr << intgrl::runtime::FormatStats(run_stats);
  }
  if (csv.is_open() && !csv) {
    std::cerr << "intgrl: error writing " << csv_path << "\n";
    return kExitIoError;
  }
  switch (status) {
    case intgrl::runtime::RunStatus::Ok: return 0;
    case intgrl::runtime::RunStatus::InputError: return kExitDataError;
    case intgrl::runtime::RunStatus::RuntimeError: return kExitRuntime;
    case intgrl::runtime::RunStatus::StepLimit: return kExitStepLimit;
    case intgrl::runtime::RunStatus::Timeout: return kExitTimeout;
    case intgrl::runtime::RunStatus::Interrupted: return kExitInterrupted;
  }
  return kExitRuntime;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"intgrl: an interpreter for IBM CSMP III and DSL/VS simulation listings"};
  app.set_version_flag("--version", "intgrl 0.1");
  app.require_subcommand(1);

  CommonArgs run_args;
  std::vector<std::string> settings;
  std::string method;
  OutputArgs run_output;
  bool quiet = false, stats = false;
  CLI::App* run = app.add_subcommand("run", "run a listing and print its PRINT table");
  AddCommon(*run, run_args);
  AddTier(*run, run_args);
  run->add_option("--set", settings, "NAME=VALUE: override a CONST/PARAM/INCON or timer value "
                                     "(FINTIM, DELT, PRDEL, OUTDEL, DELMIN, DELMAX); repeatable");
  run->add_option("--method", method,
                  "integration method, replacing the METHOD card: RKS (the default), RECT, TRAPZ, "
                  "ADAMS, SIMP, RKSFX, RKSDP, RK5, MILNE, STIFF, CVODE, CVODEADAMS "
                  "(docs/methods.md)");
  run->add_option("--csv", run_output.csv_path, "write TIME and every PRINT/SAVE/OUTPUT variable to this CSV file");
  run->add_option("--vars", run_output.vars, "A,B,...: the CSV columns and JSON series after TIME")
      ->allow_extra_args(false);
  run->add_option("--json", run_output.json_path, "write each run's metadata and series to this JSON file");
  run->add_option("--plot", run_output.plot_vars, "A,B,...: also draw these variables against TIME")
      ->allow_extra_args(false);
  run->add_option("--plots", run_output.plots, "images: draw the OUTPUT cards as images too")
      ->check(CLI::IsMember({"images"}));
  AddOutputOptions(*run, run_output);
  run->add_flag("--quiet", quiet, "do not print the PRINT table");
  intgrl::runtime::RunLimits limits;
  run->add_option("--max-steps", limits.max_steps, "stop after this many steps, over all runs (exit 75)")
      ->check(CLI::PositiveNumber);
  run->add_option("--max-evaluations", limits.max_evaluations,
                  "stop after this many DERIVATIVE evaluations, over all runs (exit 75)")
      ->check(CLI::PositiveNumber);
  run->add_option("--timeout", limits.timeout_seconds, "stop after this many seconds of wall clock (exit 124)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--stats", stats,
                "print steps, rejected steps, evaluations, events and the method's own counters "
                "(CVODE's) on stderr");

  CommonArgs plot_args;
  std::vector<std::string> plot_settings;
  std::string plot_method;
  OutputArgs plot_output;
  plot_output.graph_cards = false;
  plot_output.list_files = true;
  CLI::App* plot = app.add_subcommand("plot", "run a listing and draw chosen variables against TIME");
  AddCommon(*plot, plot_args);
  AddTier(*plot, plot_args);
  plot->add_option("vars", plot_output.plot_vars, "the variables to draw (names, or A,B,...)")->required();
  plot->add_option("--set", plot_settings, "NAME=VALUE: as for run; repeatable");
  plot->add_option("--method", plot_method, "integration method, replacing the METHOD card");
  AddOutputOptions(*plot, plot_output);

  CommonArgs check_args;
  CLI::App* check = app.add_subcommand("check", "parse and check a listing without running it");
  AddCommon(*check, check_args);

  CommonArgs dump_args;
  bool sorted = false;
  CLI::App* dump = app.add_subcommand("dump", "show a stage of the pipeline");
  AddCommon(*dump, dump_args);
  dump->add_flag("--sorted", sorted, "the statements of each segment in the order they run");
  bool report = false;
  dump->add_flag("--report", report, "the translator report: the OUTPUT VARIABLE SEQUENCE");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }

  if (*run) return Run(run_args, settings, method, run_output, quiet, stats, limits);
  if (*plot) return Run(plot_args, plot_settings, plot_method, plot_output, true, false, {});
  if (*check) {
    intgrl::Interpreter in(MakeOptions(check_args));
    int status = Load(in, check_args.file);
    intgrl::lang::DiagnosticSink graph_diags;
    if (status < 0) CheckGraphs(in, graph_diags);
    return status >= 0 ? status : 0;
  }
  intgrl::Interpreter in(MakeOptions(dump_args));
  if (int status = Load(in, dump_args.file); status >= 0) return status;
  if (!sorted && !report) {
    std::cerr << "intgrl dump: say what to dump (--sorted, --report)\n";
    return kExitUsage;
  }
  if (report) std::cout << intgrl::runtime::TranslatorReport(in.model());
  if (sorted) std::cout << in.DumpSorted();
  return 0;
}
