// Run limits: counters compared every step, the clock read every few steps.
#include "runtime/run/run_budget.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "runtime/common/number_format.h"

namespace intgrl::runtime {
namespace {

// Reading the clock costs tens of nanoseconds, a step of a small model not
// much more; every 32nd step keeps the overhead negligible and the timeout
// late by at most 32 steps.
constexpr long long kClockEvery = 32;

}  // namespace

RunBudget::RunBudget(const RunLimits& limits)
    : limits_(limits), start_(std::chrono::steady_clock::now()) {}

RunStatus RunBudget::Check(long long steps, long long evaluations) {
  if (limits_.interrupted != nullptr && *limits_.interrupted != 0) return RunStatus::Interrupted;
  steps_hit_ = limits_.max_steps > 0 && steps >= limits_.max_steps;
  if (steps_hit_) return RunStatus::StepLimit;
  if (limits_.max_evaluations > 0 && evaluations >= limits_.max_evaluations) return RunStatus::StepLimit;
  if (limits_.timeout_seconds > 0.0 && ++checks_ % kClockEvery == 0) {
    std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start_;
    if (spent.count() >= limits_.timeout_seconds) return RunStatus::Timeout;
  }
  return RunStatus::Ok;
}

long long RunBudget::StepsLeft(long long steps, long long evaluations, long long evaluations_per_step) const {
  long long left = std::numeric_limits<long long>::max();
  if (limits_.max_steps > 0) left = std::min(left, std::max(0LL, limits_.max_steps - steps));
  if (limits_.max_evaluations > 0 && evaluations_per_step > 0) {
    // A step is made while the evaluations before it are below the limit.
    const long long room = std::max(0LL, limits_.max_evaluations - evaluations);
    left = std::min(left, (room + evaluations_per_step - 1) / evaluations_per_step);
  }
  return left;
}

std::string RunBudget::Message(RunStatus why, double time, int run, const std::string& time_name) const {
  std::string where = fmt::format("at {} = {} in run {}", time_name, FormatRoundTrip(time), run);
  switch (why) {
    case RunStatus::StepLimit:
      return steps_hit_
                 ? fmt::format("the step limit (--max-steps {}) was reached {}; the run stops",
                               limits_.max_steps, where)
                 : fmt::format("the evaluation limit (--max-evaluations {}) was reached {}; the run stops",
                               limits_.max_evaluations, where);
    case RunStatus::Timeout:
      return fmt::format("the wall-clock limit (--timeout {} s) was reached {}; the run stops",
                         limits_.timeout_seconds, where);
    case RunStatus::Interrupted:
      return fmt::format("interrupted {}; the run stops", where);
    default:
      return where;
  }
}

}  // namespace intgrl::runtime
