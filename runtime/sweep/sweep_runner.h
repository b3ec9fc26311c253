// Running the points of a sweep on N threads.
//
// Workers (std::thread) take the next point from an atomic counter, run it
// through RunPoint with a MetricObserver of their own and hand its rows
// back; the calling thread writes them to the RowSink in point order, as
// soon as every point before them is done, and draws the progress. So the
// rows come out in RUN order whatever N is and however long each run takes.
//
// A run that fails stops the sweep (no new points are started; the points
// under way finish and are written) unless keep_going, under which its rows
// carry the error and the sweep goes on. SIGINT (the `interrupted` flag)
// stops the runs under way at their next step; their points are not
// written, so --resume runs them again.
#pragma once

#include <csignal>
#include <cstddef>
#include <string>
#include <vector>

#include "runtime/sweep/metric.h"
#include "runtime/sweep/progress.h"
#include "runtime/sweep/results_table.h"
#include "runtime/sweep/run_list.h"
#include "runtime/sweep/run_point.h"

namespace intgrl::sweep {

// Where finished rows go, in RUN order.
class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void Write(const std::vector<ResultRow>& rows) = 0;
};

struct SweepSettings {
  int jobs = 1;
  bool keep_going = false;
  int runs_per_point = 1;             // the runs the listing makes (families, END decks)
  RunLimits per_run;         // --timeout, --max-steps, per run
  const volatile std::sig_atomic_t* interrupted = nullptr;
};

struct SweepSummary {
  long long points_done = 0;      // points whose rows were written
  long long failed_points = 0;    // ... of which a run failed (keep_going)
  bool interrupted = false;
  // The first failure: its RUN, values and error (stops the sweep without keep_going).
  bool stopped_by_failure = false;
  RunStatus first_failure_status = RunStatus::Ok;
  std::string first_failure;
  std::vector<Diagnostic> first_failure_diagnostics;  // its run's diagnostics
};

// The threads a sweep of `points` points on `jobs` jobs runs on: no more
// than there are points, at least one. Its lanes are chosen for these
// (RunPoint::lanes).
int SweepThreads(int jobs, std::size_t points);

SweepSummary RunSweep(const RunList& list, const std::vector<long long>& points, const RunPoint& engine,
                      const std::vector<Metric>& metrics, const SweepSettings& settings, RowSink& sink,
                      Progress& progress);

}  // namespace intgrl::sweep
