#include "runtime/sweep/run_point.h"

namespace intgrl::sweep {

PointOutcome RunPoint::Run(const std::map<std::string, double>& values, const RunLimits& limits,
                           Observer& observer) const {
  RunOptions options = base_;
  for (const auto& [name, value] : values) options.set[name] = value;
  options.limits = limits;
  RunOutcome ran = model_->Run(options, observer);
  PointOutcome outcome;
  outcome.status = ran.status;
  for (const Diagnostic& d : ran.diagnostics) {
    if (d.severity != Severity::Error) continue;
    outcome.error = d.rendered.substr(0, d.rendered.find('\n'));
    break;
  }
  if (outcome.status != RunStatus::Ok && outcome.error.empty()) outcome.error = "the run failed";
  if (outcome.status != RunStatus::Ok) outcome.diagnostics = std::move(ran.diagnostics);
  return outcome;
}

}  // namespace intgrl::sweep
