#include "runtime/sweep/sweep_runner.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "runtime/common/number_format.h"
#include "runtime/run/lane_group.h"
#include "runtime/sweep/metric_observer.h"

namespace intgrl::sweep {
namespace {

struct PointResult {
  std::vector<ResultRow> rows;
  bool failed = false;
  RunStatus status = RunStatus::Ok;
  std::string error;
  std::vector<Diagnostic> diagnostics;
};

// The rows of one point: one per run of the listing. A failed run's row has
// no metrics (the run did not reach its end) and the error; the runs after
// it never happened.
PointResult MakeRows(long long point, const std::vector<double>& values, const PointOutcome& outcome,
                     const MetricObserver& observer, int runs_per_point) {
  PointResult result;
  result.failed = outcome.status != RunStatus::Ok;
  result.status = outcome.status;
  result.error = outcome.error;
  result.diagnostics = outcome.diagnostics;
  const auto& finished = observer.runs();
  auto ok_runs = static_cast<int>(finished.size());
  if (result.failed && ok_runs > 0) --ok_runs;  // EndRun is called for the run that failed too
  for (int r = 0; r < runs_per_point; ++r) {
    ResultRow row;
    row.run = point * runs_per_point + r + 1;
    row.listing_run = r + 1;
    row.values = values;
    if (r < ok_runs) {
      row.metrics = finished[static_cast<std::size_t>(r)];
    } else if (r == ok_runs) {
      row.error = outcome.error;
    } else {
      row.error = "not run: run " + std::to_string(ok_runs + 1) + " of the listing failed at this point";
    }
    result.rows.push_back(std::move(row));
  }
  return result;
}

std::string Describe(const RunList& list, const ResultRow& row) {
  std::string text = "RUN " + std::to_string(row.run);
  for (std::size_t a = 0; a < list.axes().size(); ++a) {
    text += (a == 0 ? " (" : ", ") + list.axes()[a].name + "=" + runtime::FormatRoundTrip(row.values[a]);
  }
  return text + (list.axes().empty() ? "" : ")");
}

// What the workers and the writing thread share.
class Board {
 public:
  explicit Board(std::size_t n) : results_(n) {}

  void Put(std::size_t i, PointResult r) {
    std::lock_guard lock(mutex_);
    results_[i] = std::move(r);
    ++finished_;
    changed_.notify_one();
  }
  void WorkerDone() {
    std::lock_guard lock(mutex_);
    ++workers_done_;
    changed_.notify_one();
  }
  // Waits a little for news; returns the results ready from `next` on, in
  // order, and whether every worker has ended.
  bool Take(std::size_t& next, std::vector<PointResult>& ready, int workers) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, std::chrono::milliseconds(100));
    while (next < results_.size() && results_[next]) {
      ready.push_back(std::move(*results_[next]));
      results_[next].reset();
      ++next;
    }
    return workers_done_ == workers;
  }
  // After the workers: every result left, in order (gaps skipped).
  std::vector<PointResult> Rest(std::size_t from) {
    std::lock_guard lock(mutex_);
    std::vector<PointResult> rest;
    for (std::size_t i = from; i < results_.size(); ++i) {
      if (results_[i]) rest.push_back(std::move(*results_[i]));
    }
    return rest;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::optional<PointResult>> results_;
  std::size_t finished_ = 0;
  int workers_done_ = 0;
};

}  // namespace

int SweepThreads(int jobs, std::size_t points) {
  if (jobs < 1) return 1;
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(points, 1)));
}

SweepSummary RunSweep(const RunList& list, const std::vector<long long>& points, const RunPoint& engine,
                      const std::vector<Metric>& metrics, const SweepSettings& settings, RowSink& sink,
                      Progress& progress) {
  Board board(points.size());
  std::atomic<std::size_t> next_point{0};
  std::atomic<bool> stop{false};
  std::atomic<bool> interrupted{false};
  auto signalled = [&] { return settings.interrupted != nullptr && *settings.interrupted != 0; };

  // Takes the next point and runs it, until none is left or the sweep
  // stops; `lane`: the lane group the runs are lanes of, or null.
  auto take_points = [&](runtime::LaneHook* lane) {
    MetricObserver observer(metrics);
    std::map<std::string, double> values;
    while (!stop.load() && !signalled()) {
      std::size_t i = next_point.fetch_add(1);
      if (i >= points.size()) break;
      std::vector<double> point = list.Point(points[i]);
      for (std::size_t a = 0; a < point.size(); ++a) values[list.axes()[a].name] = point[a];
      observer.Clear();
      PointOutcome outcome = engine.Run(values, settings.per_run, observer, lane);
      if (outcome.status == RunStatus::Interrupted) {
        interrupted = true;
        break;
      }
      PointResult result = MakeRows(points[i], point, outcome, observer, settings.runs_per_point);
      if (result.failed && !settings.keep_going) stop = true;
      board.Put(i, std::move(result));
    }
  };
  // Each thread runs a lane group when the plan has lanes: every lane takes
  // points as a thread would, and a lane whose points are done is masked out.
  const int jobs = SweepThreads(settings.jobs, points.size());
  const LanePlan plan = engine.lanes(jobs);
  auto work = [&] {
    if (plan.width > 0) {
      runtime::LaneGroup group(*plan.native, plan.width);
      group.Run([&](int) { take_points(&group); });
    } else {
      take_points(nullptr);
    }
    board.WorkerDone();
  };

  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back(work);

  SweepSummary summary;
  std::size_t next_written = 0;
  auto write = [&](std::vector<PointResult>& ready) {
    for (PointResult& r : ready) {
      if (r.failed && !settings.keep_going) {
        // Not written: the point is run again by --resume.
        if (!summary.stopped_by_failure) {
          summary.stopped_by_failure = true;
          summary.first_failure_status = r.status;
          summary.first_failure = Describe(list, r.rows.front()) + ": " + r.error;
          summary.first_failure_diagnostics = std::move(r.diagnostics);
        }
        continue;
      }
      if (r.failed) {
        ++summary.failed_points;
        if (summary.first_failure.empty()) {
          summary.first_failure = Describe(list, r.rows.front()) + ": " + r.error;
          summary.first_failure_diagnostics = std::move(r.diagnostics);
        }
      }
      sink.Write(r.rows);
      ++summary.points_done;
    }
    ready.clear();
  };
  bool all_done = false;
  while (!all_done) {
    std::vector<PointResult> ready;
    all_done = board.Take(next_written, ready, jobs);
    write(ready);
    progress.Update(summary.points_done * settings.runs_per_point, summary.failed_points);
  }
  for (std::thread& w : workers) w.join();
  std::vector<PointResult> rest = board.Rest(next_written);
  write(rest);
  summary.interrupted = interrupted.load() || signalled();
  return summary;
}

}  // namespace intgrl::sweep
