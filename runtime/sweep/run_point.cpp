#include "runtime/sweep/run_point.h"

namespace intgrl::sweep {

PointOutcome RunPoint::Run(const std::map<std::string, double>& values, const runtime::RunLimits& limits,
                           runtime::Observer& observer) const {
  runtime::RunRequest request;
  request.overrides = base_.overrides;
  for (const auto& [name, value] : values) request.overrides[name] = value;
  request.method = base_.method;
  request.tier = base_.tier;
  request.limits = limits;
  request.plan = loaded_.run_plan();
  request.output_evaluation = loaded_.model().dialect == lang::Dialect::Csmp3;
  lang::DiagnosticSink diags;
  PointOutcome outcome;
  outcome.status = runtime::RunListing(loaded_.listing(), loaded_.program(), request, observer, diags);
  for (const lang::Diagnostic& d : diags.all()) {
    if (d.severity != lang::Severity::Error) continue;
    std::string text = lang::Render(d, loaded_.sources());
    outcome.error = text.substr(0, text.find('\n'));
    break;
  }
  if (outcome.status != runtime::RunStatus::Ok && outcome.error.empty()) outcome.error = "the run failed";
  return outcome;
}

}  // namespace intgrl::sweep
