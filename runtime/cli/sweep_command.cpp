// `intgrl sweep FILE --grid NAME=FROM:TO:COUNT --metric NAME=REDUCER(e) ...`:
// a parameter study in one command (docs/sweeps.md). The listing is loaded
// and compiled once; its runs are made at every point of the run list on
// -j threads, and each run's metrics become one row of the results table.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/interrupt.h"
#include "runtime/cli/sweep_command.h"
#include "runtime/sweep/metric.h"
#include "runtime/sweep/results_writer.h"
#include "runtime/sweep/run_list.h"
#include "runtime/sweep/shard.h"
#include "runtime/sweep/sweep_plot.h"
#include "runtime/sweep/sweep_runner.h"

namespace intgrl::cli {
namespace {

struct SweepArgs {
  CommonArgs common;
  std::vector<std::string> settings;
  std::string method;
  std::vector<std::string> grids, lists, randoms;
  long long samples = 0;
  std::uint64_t seed = 1;
  bool lhs = false;
  std::vector<std::string> metrics;
  std::string out;
  std::string json;
  int jobs = 0;
  std::string shard;
  bool resume = false;
  bool keep_going = false;
  double timeout = 0.0;
  long long max_steps = 0;
  std::vector<std::string> plot;
  std::string outdir;
  std::string plot_format = "png";
  bool quiet = false;
  std::string lanes = "auto";
  bool stats = false;
};

// --lanes: "auto" (0) or 1..16.
bool ParseLanes(const std::string& text, int& lanes) {
  if (text == "auto") {
    lanes = 0;
    return true;
  }
  char* end = nullptr;
  long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 1 || n > 16) return false;
  lanes = static_cast<int>(n);
  return true;
}

int Usage(const std::string& message) {
  std::cerr << "intgrl sweep: " << message << "\n";
  return kExitUsage;
}

// The swept axes in the order their options were typed: CLI11 keeps each
// option's values apart, and parse_order() says how they interleave.
bool ReadAxes(const CLI::App& cmd, const SweepArgs& a, std::vector<sweep::SweepAxis>& axes, std::string& error) {
  const CLI::Option* grid = cmd.get_option("--grid");
  const CLI::Option* list = cmd.get_option("--list");
  const CLI::Option* random = cmd.get_option("--random");
  std::size_t g = 0, l = 0, r = 0;
  for (const CLI::Option* o : cmd.parse_order()) {
    sweep::SweepAxis axis;
    bool ok = true;
    if (o == grid && g < a.grids.size()) {
      ok = sweep::ParseGrid(a.grids[g++], axis, error);
    } else if (o == list && l < a.lists.size()) {
      ok = sweep::ParseList(a.lists[l++], axis, error);
    } else if (o == random && r < a.randoms.size()) {
      ok = sweep::ParseRandom(a.randoms[r++], axis, error);
    } else {
      continue;
    }
    if (!ok) return false;
    axes.push_back(std::move(axis));
  }
  return sweep::CheckAxes(axes, error);
}

bool CheckRandomOptions(const SweepArgs& a, const std::vector<sweep::SweepAxis>& axes, std::string& error) {
  bool random = std::any_of(axes.begin(), axes.end(), [](const auto& x) { return x.kind == sweep::SweepAxis::Kind::Random; });
  if (random && a.samples <= 0) {
    error = "--random needs --samples N (how many points to draw)";
  } else if (!random && a.samples > 0) {
    error = "--samples is for --random: no name is drawn at random";
  } else if (!random && a.lhs) {
    error = "--lhs is for --random: no name is drawn at random";
  }
  return error.empty();
}

// The points this invocation makes: its shard of the list, less those a
// resumed file already has.
std::vector<long long> PointsToRun(const sweep::RunList& list, const sweep::Shard& shard,
                                   const std::set<long long>& done) {
  std::vector<long long> points;
  for (long long p = 0; p < list.size(); ++p) {
    if (shard.Contains(p) && done.count(p) == 0) points.push_back(p);
  }
  return points;
}

// --resume: the rows of `path` whose points are whole and whose swept values
// are those the run list gives (a file from another sweep is refused).
bool ReadResume(const std::string& path, const sweep::TableLayout& layout, const sweep::RunList& list,
                int runs_per_point, sweep::ResultsFile& kept, std::set<long long>& done, std::string& error) {
  sweep::ResultsFile file;
  if (!sweep::ReadResults(path, file, error)) return false;
  if (file.header != sweep::HeaderLine(layout)) {
    error = path + ": its columns (" + file.header + ") are not this sweep's (" + sweep::HeaderLine(layout) +
            "); --resume goes on with the same options only";
    return false;
  }
  std::map<long long, int> rows_of_point;
  for (const auto& [run, line] : file.rows) {
    long long point = (run - 1) / runs_per_point;
    if (point >= list.size()) {
      error = path + ": RUN " + std::to_string(run) + " is beyond this sweep's " +
              std::to_string(list.size() * runs_per_point) + " runs";
      return false;
    }
    sweep::ResultRow expect;
    expect.run = run;
    expect.listing_run = static_cast<int>((run - 1) % runs_per_point) + 1;
    expect.values = list.Point(point);
    std::string prefix = sweep::RowLine(sweep::TableLayout{layout.swept, {}, layout.listing_run, false}, expect);
    if (line.compare(0, prefix.size(), prefix) != 0 || (line.size() > prefix.size() && line[prefix.size()] != ',')) {
      error = path + ": RUN " + std::to_string(run) + " has other swept values than this sweep gives it (" + prefix +
              "): the file comes from another run list";
      return false;
    }
    ++rows_of_point[point];
  }
  kept.header = file.header;
  for (const auto& [run, line] : file.rows) {
    long long point = (run - 1) / runs_per_point;
    if (rows_of_point[point] == runs_per_point) {
      kept.rows[run] = line;
      done.insert(point);
    }
  }
  return true;
}

bool WriteJson(const std::string& path, const std::string& listing, const sweep::TableLayout& layout,
               const sweep::ResultsFile& rows, std::string& error) {
  nlohmann::ordered_json doc;
  doc["listing"] = listing;
  std::vector<std::string> columns = {"RUN"};
  if (layout.listing_run) columns.push_back("LISTING_RUN");
  columns.insert(columns.end(), layout.swept.begin(), layout.swept.end());
  columns.insert(columns.end(), layout.metrics.begin(), layout.metrics.end());
  doc["columns"] = columns;
  if (layout.error) doc["columns"].push_back("ERROR");
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& [run, line] : rows.rows) {
    nlohmann::ordered_json row;
    std::size_t begin = 0;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::size_t comma = line.find(',', begin);
      std::string field = line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
      begin = comma == std::string::npos ? line.size() : comma + 1;
      char* end = nullptr;
      double v = std::strtod(field.c_str(), &end);
      row[columns[c]] = field.empty() || *end != '\0' || !std::isfinite(v) ? nlohmann::ordered_json(nullptr)
                                                                           : nlohmann::ordered_json(v);
      if (c < 2 && std::isfinite(v) && (c == 0 || layout.listing_run)) row[columns[c]] = static_cast<long long>(v);
    }
    if (layout.error) {
      std::string rest = line.substr(std::min(begin, line.size()));
      if (rest.size() >= 2 && rest.front() == '"') {
        std::string unq;
        for (std::size_t i = 1; i + 1 < rest.size(); ++i) {
          unq += rest[i];
          if (rest[i] == '"') ++i;
        }
        rest = unq;
      }
      row["ERROR"] = rest;
    }
    list.push_back(std::move(row));
  }
  doc["rows"] = std::move(list);
  std::ofstream out(path);
  out << doc.dump(1) << "\n";
  if (!out) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

bool DrawPlots(const SweepArgs& a, const std::vector<sweep::SweepAxis>& axes, const sweep::ResultsWriter& results,
               std::string& error) {
  std::string dir = a.outdir.empty() ? "." : a.outdir;
  std::error_code made;
  std::filesystem::create_directories(dir, made);  // a failure shows as the plot's own error
  for (const std::string& metric : Names(a.plot)) {
    std::string listing = a.common.file.substr(a.common.file.find_last_of('/') + 1);
    std::string path = dir + "/" + Stem(a.common.file) + "_" + metric + "." + a.plot_format;
    if (!sweep::DrawSweepPlot(axes, results.layout(), results.rows(), metric, "intgrl sweep " + listing,
                              a.plot_format, path, error)) {
      return false;
    }
    std::cout << path << "\n";
  }
  return true;
}

int RunSweepCommand(const CLI::App& cmd, SweepArgs& a) {
  std::string error;
  std::vector<sweep::SweepAxis> axes;
  if (!ReadAxes(cmd, a, axes, error)) return Usage(error);
  if (axes.empty()) return Usage("nothing to sweep: give --grid NAME=FROM:TO:COUNT, --list NAME=V1,V2,... or --random NAME=DIST");
  if (!CheckRandomOptions(a, axes, error)) return Usage(error);
  sweep::Shard shard;
  if (!a.shard.empty() && !sweep::ParseShard(a.shard, shard, error)) return Usage(error);
  if (a.resume && a.out.empty()) return Usage("--resume goes on with the file of --out: give --out");
  if (!a.plot.empty() && a.out.empty() && a.json.empty()) {
    // Plots are drawn from the rows in memory; no file is needed.
  }
  sweep::RunList list(axes, sweep::RandomOptions{a.samples, a.seed, a.lhs});

  LoadOptions load = MakeLoadOptions(a.common);
  if (!ParseSettings(a.settings, load.set)) return kExitUsage;
  load.method = a.method;
  for (char& c : load.method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const sweep::SweepAxis& axis : axes) {
    if (load.set.count(axis.name) != 0) return Usage(axis.name + " is both --set and swept (" + axis.option + ")");
  }
  int status = 0;
  LoadResult loaded = Load(a.common.file, load, status);
  if (!loaded) return status;
  std::shared_ptr<const Model> model = loaded.model;
  // The swept names are checked as --set checks its names: the first
  // point's values given to the model, which refuses a name it cannot set.
  RunOptions first_point;
  std::vector<double> first = list.Point(0);
  for (std::size_t i = 0; i < axes.size(); ++i) first_point.set[axes[i].name] = first[i];
  std::vector<Diagnostic> refused = model->CheckOptions(first_point);
  if (HasErrors(refused)) {
    std::cerr << RenderAll(refused);
    // The messages say --set, the check being --set's: name the option too.
    for (const Diagnostic& d : refused) {
      for (const sweep::SweepAxis& axis : axes) {
        if (d.message.rfind("--set " + axis.name + ":", 0) == 0) {
          std::cerr << "intgrl sweep: " << axis.name << " is swept by " << axis.option
                    << "; a swept name must be one --set can set\n";
        }
      }
    }
    return kExitDataError;
  }
  int runs_per_point = model->planned_runs();
  if (runs_per_point == 0) {
    std::cerr << "intgrl sweep: " << a.common.file
              << " calls RERUN, so how many runs it makes is known only as it runs; a sweep needs it known "
                 "(RUN numbers are fixed before any run)\n";
    return kExitDataError;
  }

  std::vector<std::string> taken = {"RUN", "LISTING_RUN", "ERROR"};
  for (const sweep::SweepAxis& axis : axes) taken.push_back(axis.name);
  std::string metric_messages;
  std::optional<std::vector<sweep::Metric>> metrics = sweep::ParseMetrics(a.metrics, taken, *model, metric_messages);
  std::cerr << metric_messages;
  if (!metrics) return kExitUsage;

  sweep::TableLayout layout;
  for (const sweep::SweepAxis& axis : axes) layout.swept.push_back(axis.name);
  for (const sweep::Metric& m : *metrics) layout.metrics.push_back(m.name);
  layout.listing_run = runs_per_point > 1;
  layout.error = a.keep_going;
  for (const std::string& p : Names(a.plot)) {
    if (std::find(layout.metrics.begin(), layout.metrics.end(), p) == layout.metrics.end()) {
      return Usage("--plot " + p + ": no --metric of that name");
    }
  }

  sweep::ResultsFile kept;
  std::set<long long> done;
  if (a.resume && std::ifstream(a.out).good()) {
    if (!ReadResume(a.out, layout, list, runs_per_point, kept, done, error)) {
      std::cerr << "intgrl sweep: " << error << "\n";
      return kExitDataError;
    }
    if (!sweep::WriteResults(a.out, kept, error)) {
      std::cerr << "intgrl sweep: " << error << "\n";
      return kExitIoError;
    }
  }
  bool appending = a.resume && !kept.header.empty();
  sweep::ResultsWriter results(layout, kept);
  if (!a.out.empty() && !results.Open(a.out, appending, error)) {
    std::cerr << "intgrl sweep: " << error << "\n";
    return kExitIoError;
  }
  std::vector<long long> points = PointsToRun(list, shard, done);

  sweep::SweepSettings settings;
  settings.jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  settings.keep_going = a.keep_going;
  settings.runs_per_point = runs_per_point;
  settings.per_run.timeout_seconds = a.timeout;
  settings.per_run.max_steps = a.max_steps;
  settings.interrupted = InstallInterruptHandler();
  settings.per_run.interrupted = settings.interrupted;
  RunOptions base;
  base.tier = ParseTier(a.common.tier);
  if (std::string why = TierUnavailable(a.common); !why.empty()) {
    std::cerr << "intgrl: " << why << "\n";
    return kExitUnavailable;
  }
  base.code_cache = !a.common.no_cache;
  int lanes = 0;
  if (!ParseLanes(a.lanes, lanes)) return Usage("--lanes " + a.lanes + ": give auto or a number of lanes from 1 to 16");
  sweep::RunPoint engine(model, base, lanes);
  if (a.stats) {
    const int threads = sweep::SweepThreads(settings.jobs, points.size());
    std::cerr << "intgrl sweep: " << engine.lanes(threads).description << ", on " << threads << " thread"
              << (threads == 1 ? "" : "s") << "\n";
  }
  sweep::Progress progress(std::cerr, sweep::Progress::StyleFor(2, a.quiet),
                           static_cast<long long>(points.size()) * runs_per_point);
  sweep::SweepSummary summary = sweep::RunSweep(list, points, engine, *metrics, settings, results, progress);
  progress.Finish(summary.points_done * runs_per_point, summary.failed_points);

  if (!results.ok()) {
    std::cerr << "intgrl sweep: error writing " << a.out << "\n";
    return kExitIoError;
  }
  if (appending && !sweep::WriteResults(a.out, results.rows(), error)) {  // back in RUN order
    std::cerr << "intgrl sweep: " << error << "\n";
    return kExitIoError;
  }
  if (a.out.empty() && a.json.empty()) {
    std::cout << sweep::HeaderLine(layout) << "\n";  // (the rows' header is set only by Open)
    for (const auto& [run, line] : results.rows().rows) std::cout << line << "\n";
  }
  if (!a.json.empty() && !WriteJson(a.json, a.common.file, layout, results.rows(), error)) {
    std::cerr << "intgrl sweep: " << error << "\n";
    return kExitIoError;
  }
  std::string where = a.out.empty() ? "" : " in " + a.out;
  if (summary.interrupted) {
    std::cerr << "intgrl sweep: interrupted; " << results.rows().rows.size() << " rows" << where
              << (a.out.empty() ? "" : ", --resume runs the rest") << "\n";
    return kExitInterrupted;
  }
  if (summary.stopped_by_failure) {
    std::cerr << "intgrl sweep: " << summary.first_failure << "\n"
              << "intgrl sweep: stopped at the first failed run (--keep-going records failures and goes on); "
              << results.rows().rows.size() << " rows" << where << "\n";
    return ExitCode(summary.first_failure_status);
  }
  if (summary.failed_points > 0) {
    std::cerr << "intgrl sweep: " << summary.failed_points << " points had a failed run (ERROR column); the first: "
              << summary.first_failure << "\n";
  }
  if (!a.plot.empty() && !DrawPlots(a, axes, results, error)) {
    std::cerr << "intgrl sweep: " << error << "\n";
    return kExitIoError;
  }
  return kExitOk;
}

class SweepCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    cmd_ = app.add_subcommand("sweep", "run a listing over a grid, a list or random draws of values, "
                                       "one results row per run with its metrics (docs/sweeps.md)");
    SweepArgs& a = args_;
    AddCommon(*cmd_, a.common);
    AddTier(*cmd_, a.common);
    cmd_->add_option("--set", a.settings, "NAME=VALUE: a fixed override for every run, as for run; repeatable")
        ->allow_extra_args(false);
    cmd_->add_option("--method", a.method, "integration method, replacing the METHOD card");
    cmd_->add_option("--grid", a.grids, "NAME=FROM:TO:COUNT: COUNT values from FROM to TO, both included; "
                                        "repeatable, the first given is the outermost loop")
        ->allow_extra_args(false);
    cmd_->add_option("--list", a.lists, "NAME=V1,V2,...: these values; combines with --grid as a product")
        ->allow_extra_args(false);
    cmd_->add_option("--random", a.randoms, "NAME=DIST: uniform(a,b), normal(m,s), lognormal(m,s) or "
                                            "triangular(a,c,b), --samples draws; repeatable")
        ->allow_extra_args(false);
    cmd_->add_option("--samples", a.samples, "how many points --random draws")->check(AboveZero());
    cmd_->add_option("--seed", a.seed, "the seed of --random (default 1): the same seed, the same values");
    cmd_->add_flag("--lhs", a.lhs, "Latin hypercube sampling: each --random name takes one value in each of "
                                   "--samples equal-probability strata");
    cmd_->add_option("--metric", a.metrics, "NAME=REDUCER(expression): max, min, mean, rms, final, at(T,e), "
                                            "integral, argmax, argmin, cross(e,level); repeatable")
        ->allow_extra_args(false);
    cmd_->add_option("--out", a.out, "the results table (CSV); without --out or --json it goes to stdout");
    cmd_->add_option("--json", a.json, "the results as JSON");
    cmd_->add_option("-j,--jobs", a.jobs, "threads (default: all cores)")->check(AboveZero());
    cmd_->add_option("--shard", a.shard, "K/N: run only the K-th of N interleaved slices (job arrays); "
                                         "`intgrl merge` joins the shards' files");
    cmd_->add_flag("--resume", a.resume, "keep the rows already in --out and run only the missing ones");
    cmd_->add_flag("--keep-going", a.keep_going, "record a failed run (an ERROR column) and go on");
    cmd_->add_option("--timeout", a.timeout, "stop any one run after this many seconds (a failure)")
        ->check(AboveZero());
    cmd_->add_option("--max-steps", a.max_steps, "stop any one run after this many steps (a failure)")
        ->check(AboveZero());
    cmd_->add_option("--plot", a.plot, "METRIC[,METRIC]: draw these metrics against the swept names")
        ->allow_extra_args(false);
    cmd_->add_option("--outdir", a.outdir, "where --plot draws (default: .)");
    cmd_->add_option("--plot-format", a.plot_format, "png (default), svg or pdf")
        ->check(CLI::IsMember({"png", "svg", "pdf"}));
    cmd_->add_flag("--quiet", a.quiet, "no progress on stderr");
    cmd_->add_option("--lanes", a.lanes,
                     "auto (default: 4 with AVX2; with AVX-512 8 on one thread, 4 on more; 2 without) or N: runs made at "
                     "once per thread, one per SIMD lane, for fixed-step methods; 1: none");
    cmd_->add_flag("--stats", a.stats, "say on stderr whether the runs are made in lanes, and if not why");
    return cmd_;
  }
  int Execute() override { return RunSweepCommand(*cmd_, args_); }

 private:
  CLI::App* cmd_ = nullptr;
  SweepArgs args_;
};

}  // namespace

std::unique_ptr<Command> MakeSweepCommand() { return std::make_unique<SweepCommand>(); }

}  // namespace intgrl::cli
