// Parameter studies from a program: the engine of `intgrl sweep`
// (docs/sweeps.md) as a library call. The run list is made from the same
// axes (a grid FROM:TO:COUNT, a list of values, random draws from a seed),
// the metrics are the same language, and the rows come back in the same
// RUN order with the same numbers, bit for bit; the Python module's
// Model.sweep is this.
//
//   intgrl::SweepOptions o;
//   o.axes = {{intgrl::SweepAxisOption::Kind::List, "MU=0.1,0.2,0.3"},
//             {intgrl::SweepAxisOption::Kind::Random, "K1=uniform(20,40)"}};
//   o.samples = 100;                                  // seed 1
//   o.metrics = {"EMAX=max(abs(THCOM-TH))"};
//   intgrl::SweepProblem problem;
//   std::unique_ptr<intgrl::Sweep> s = intgrl::Sweep::Prepare(loaded.model, o, problem);
//   if (!s) { std::cerr << problem.message << "\n" << intgrl::RenderAll(problem.diagnostics); ... }
//   intgrl::SweepResults r = s->Run(/*jobs=*/2);     // 300 rows, MU outermost
//
// A point's values depend only on its index and the seed, so any subset of
// the points (RunPoints: a shard, a cluster worker's chunk) gets the values
// and rows the whole sweep would.
#pragma once

#include <csignal>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "intgrl/diagnostic.h"
#include "intgrl/model.h"
#include "intgrl/status.h"

namespace intgrl {

// One swept name, as the command line's option gives it.
struct SweepAxisOption {
  enum class Kind {
    Grid,    // "NAME=FROM:TO:COUNT" (--grid): COUNT values, both ends exact
    List,    // "NAME=V1,V2,..." (--list): these values
    Random,  // "NAME=DIST" (--random): uniform(a,b), normal(m,s), lognormal(m,s), triangular(a,c,b)
  };
  Kind kind = Kind::List;
  std::string text;
  // List: value i goes with value i of the List just before (as many
  // values), instead of the two being combined as a product.
  bool together = false;
  // What messages call the option; empty: the command line's (--grid, ...).
  std::string option;
};

struct SweepOptions {
  // Combined as a product in this order, the first the outermost loop; all
  // Random axes together are one factor of `samples` points, standing where
  // the first of them stands.
  std::vector<SweepAxisOption> axes;
  long long samples = 0;         // --samples: needed with a Random axis
  std::uint64_t seed = 1;        // --seed
  bool latin_hypercube = false;  // --lhs
  // "NAME=REDUCER(expression)", as --metric; their diagnostics call each
  // text a file named `metric_source`.
  std::vector<std::string> metrics;
  std::string metric_source = "--metric";
  // --set values, --method and the tier for every run; limits.max_steps,
  // max_evaluations and timeout_seconds bound each run (limits.interrupted
  // is not used: Run takes the flag).
  RunOptions run;
  bool keep_going = false;  // a failed run is a row with its error, not the end of the sweep
  // Runs made at once by each thread, one per SIMD lane, for a fixed-step
  // method (docs/sweeps.md, "Lanes"): 0 to choose from the CPU and the
  // threads the sweep runs on (4 with AVX2; with AVX-512, 8 on one thread
  // and 4 on two or more), 1 for none, or a width, whatever the threads.
  // The rows are the same whatever it is.
  int lanes = 0;
};

// Why a sweep cannot be prepared.
struct SweepProblem {
  enum class Kind {
    None,
    Option,   // a malformed axis, samples without a random axis, a name swept twice or also set
    Listing,  // the model refuses a swept name (diagnostics), or its run count is not known (RERUN)
    Metric,   // a metric does not parse or names what the listing lacks (diagnostics E1500-E1502)
  };
  Kind kind = Kind::None;
  std::string message;
  std::vector<Diagnostic> diagnostics;
  explicit operator bool() const { return kind != Kind::None; }
};

// One run of the listing at one point.
struct SweepRow {
  long long run = 0;     // RUN: 1-based, point-major when the listing makes several runs
  int listing_run = 1;   // which run of the listing (LISTING_RUN)
  std::vector<double> values;                  // the swept values, in axis order
  // A value per metric, empty where the reducer found none; no values at
  // all for a run that failed.
  std::vector<std::optional<double>> metrics;
  std::string error;     // keep_going: why this run failed ("" if it did not)
};

struct SweepResults {
  std::vector<SweepRow> rows;  // in RUN order
  // Ok; Interrupted; or, without keep_going, the first failed run's status
  // (its point's rows are left out, and no point after it was started).
  RunStatus status = RunStatus::Ok;
  // The first failed run in RUN order: "RUN 3 (MU=0.3): FILE:LINE:COL: error[E....]: message",
  // and its run's diagnostics.
  std::string failure;
  std::vector<Diagnostic> failure_diagnostics;
  long long failed_points = 0;  // keep_going: the points whose rows carry an error
};

// A sweep checked against a loaded model, ready to run any number of times.
class Sweep {
 public:
  struct Impl;
  // Null, with `problem` saying why, if the options or the metrics are wrong
  // or the model refuses a swept name.
  static std::unique_ptr<Sweep> Prepare(std::shared_ptr<const Model> model, const SweepOptions& options,
                                        SweepProblem& problem);
  explicit Sweep(std::unique_ptr<Impl> impl);
  ~Sweep();
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  long long size() const;          // the points of the run list
  int runs_per_point() const;      // the runs the listing makes at each point
  const std::vector<std::string>& swept() const;   // the swept names, in axis order
  const std::vector<std::string>& metrics() const; // the metric names, in order
  std::vector<double> Point(long long index) const;  // point `index` (0-based): a value per axis
  // Whether Run(jobs) makes the runs in lanes, and how many per thread, or
  // why not: "lanes: 4 runs per lane group (METHOD RK5)". The width
  // follows the threads (SweepOptions::lanes).
  std::string lanes(int jobs) const;

  // Runs every point on `jobs` threads (sharing the compiled model, each
  // taking the next point), or only `points` (0-based indices, run and
  // returned in the order given). `interrupted` (SIGINT's flag) stops the
  // runs under way at their next step; their points are left out.
  SweepResults Run(int jobs, const volatile std::sig_atomic_t* interrupted = nullptr) const;
  SweepResults RunPoints(const std::vector<long long>& points, int jobs,
                         const volatile std::sig_atomic_t* interrupted = nullptr) const;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace intgrl
