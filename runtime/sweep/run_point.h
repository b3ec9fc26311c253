// The one thing a sweep asks of the engine: run the loaded model once at
// one point (the --set values plus the point's swept values), feeding an
// observer, under per-run limits. Everything else in runtime/sweep/ is
// independent of how runs are made.
//
// The model (intgrl/model.h) is loaded and compiled once; Run copies the
// run specifications with the point's values (no recompiling) and runs
// them, and may be called from many threads at once: each call has its own
// state and diagnostics.
//
// For a fixed-step method the runs are made in lanes (lane_plan.h): the
// model is compiled natively once here, and each run is a lane of a lane
// group (runtime/run/lane_group.h) that makes W runs' steps at once; W is
// chosen for the threads a sweep runs on (lanes(threads)).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "intgrl/model.h"
#include "runtime/sweep/lane_plan.h"

namespace intgrl::runtime {
class LaneHook;
}

namespace intgrl::sweep {

struct PointOutcome {
  RunStatus status = RunStatus::Ok;
  // The first error, as one line: "FILE:LINE:COL: error[E0xxx]: message".
  std::string error;
  // A failed run's diagnostics, as data (empty when it did not fail).
  std::vector<Diagnostic> diagnostics;
};

class RunPoint {
 public:
  // `base`: --method, the tier (the --set values are the model's load
  // options). `lanes`: the lane width asked for (0: LaneWidthFor's
  // choice for the sweep's threads, 1: none).
  RunPoint(std::shared_ptr<const Model> model, RunOptions base, int lanes = 0);

  // `lane`: the lane group this run is a lane of (a sweep worker's, made
  // from lanes(threads)), or null.
  PointOutcome Run(const std::map<std::string, double>& values, const RunLimits& limits, Observer& observer,
                   runtime::LaneHook* lane = nullptr) const;

  // The lanes of a sweep on `threads` threads (LanePlanner::For).
  LanePlan lanes(int threads) const { return lanes_.For(threads); }

 private:
  std::shared_ptr<const Model> model_;
  RunOptions base_;
  LanePlanner lanes_;
};

}  // namespace intgrl::sweep
