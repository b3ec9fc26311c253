// The one thing a sweep asks of the engine: run the loaded listing once at
// one point (its --set values plus the point's swept values), feeding an
// observer, under per-run limits. Everything else in runtime/sweep/ is
// engine-independent.
//
// The model is compiled once, when the listing is loaded; Run only copies
// the values and runs, and may be called from many threads at once (each
// call has its own model state and diagnostics).
#pragma once

#include <map>
#include <string>

#include "intgrl/intgrl.h"
#include "runtime/output/output.h"
#include "runtime/run/run_budget.h"
#include "runtime/run/run_status.h"

namespace intgrl::sweep {

struct PointOutcome {
  runtime::RunStatus status = runtime::RunStatus::Ok;
  // The first error, as one line: "FILE:LINE:COL: error[E0xxx]: message".
  std::string error;
};

class RunPoint {
 public:
  // `loaded` must have loaded the listing without errors and outlive this.
  // `base` holds the --set values and --method and the tier.
  RunPoint(const Interpreter& loaded, const Options& base) : loaded_(loaded), base_(base) {}

  PointOutcome Run(const std::map<std::string, double>& values, const runtime::RunLimits& limits,
                   runtime::Observer& observer) const;

 private:
  const Interpreter& loaded_;
  Options base_;
};

}  // namespace intgrl::sweep
