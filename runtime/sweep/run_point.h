// The one thing a sweep asks of the engine: run the loaded model once at
// one point (the --set values plus the point's swept values), feeding an
// observer, under per-run limits. Everything else in runtime/sweep/ is
// independent of how runs are made.
//
// The model (intgrl/model.h) is loaded and compiled once; Run copies the
// run specifications with the point's values (no recompiling) and runs
// them, and may be called from many threads at once: each call has its own
// state and diagnostics.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "intgrl/model.h"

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
  // `base`: --method, the tier (the --set values are the model's load options).
  RunPoint(std::shared_ptr<const Model> model, RunOptions base) : model_(std::move(model)), base_(std::move(base)) {}

  PointOutcome Run(const std::map<std::string, double>& values, const RunLimits& limits, Observer& observer) const;

 private:
  std::shared_ptr<const Model> model_;
  RunOptions base_;
};

}  // namespace intgrl::sweep
