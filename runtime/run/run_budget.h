// Bounds on a listing's runs: --max-steps, --max-evaluations, --timeout and
// an interrupt (SIGINT), checked by the run loop once per accepted step.
//
// A run that hits one ends like a run that fails: its message, the rows
// written so far (every observer's EndRun is called, CSV rows are complete
// and flushed), no TERMINAL, no later runs. The CLI maps each reason to its
// own exit status (docs/diagnostics.md).
#pragma once

#include <chrono>
#include <csignal>
#include <string>

#include "runtime/run/run_status.h"

namespace intgrl::runtime {

using intgrl::RunLimits;

// The clock and counters of one RunListing call.
class RunBudget {
 public:
  explicit RunBudget(const RunLimits& limits);

  // Ok, or why the runs must stop now, given the totals so far.
  RunStatus Check(long long steps, long long evaluations);
  // How many steps of `evaluations_per_step` evaluations each the step and
  // evaluation limits allow from these totals (checked before each step, as
  // Check does), or LLONG_MAX: a caller that makes several steps between two
  // Checks makes no more (the clock and the interrupt are read at each Check).
  long long StepsLeft(long long steps, long long evaluations, long long evaluations_per_step) const;
  // The message for a reason Check returned.
  std::string Message(RunStatus why, double time, int run, const std::string& time_name) const;

 private:
  RunLimits limits_;
  std::chrono::steady_clock::time_point start_;
  long long checks_ = 0;
  bool steps_hit_ = false;  // the step limit, not the evaluation limit, stopped the run
};

}  // namespace intgrl::runtime
