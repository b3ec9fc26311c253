#include "runtime/sweep/run_point.h"

#include "runtime/api/model_impl.h"

namespace intgrl::sweep {

RunPoint::RunPoint(std::shared_ptr<const Model> model, RunOptions base, int lanes)
    : model_(std::move(model)), base_(std::move(base)), lanes_(*model_, base_, lanes) {}

PointOutcome RunPoint::Run(const std::map<std::string, double>& values, const RunLimits& limits,
                           Observer& observer, runtime::LaneHook* lane) const {
  RunOptions options = base_;
  for (const auto& [name, value] : values) options.set[name] = value;
  options.limits = limits;
  RunOutcome ran = model_->impl().Run(options, observer, lane != nullptr ? lanes_.native() : nullptr, lane);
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
