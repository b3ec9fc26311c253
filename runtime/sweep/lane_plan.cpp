#include "runtime/sweep/lane_plan.h"

#include <algorithm>

#include "runtime/api/model_impl.h"
#include "runtime/methods/tableau.h"
#include "runtime/run/lane_group.h"

namespace intgrl::sweep {
namespace {

LanePlan Scalar(const std::string& why) {
  LanePlan plan;
  plan.description = "lanes: not used: " + why + "; runs are scalar";
  return plan;
}

// The method of the first run that steps with a fixed-step Runge-Kutta
// method, or null with `why`.
const runtime::MethodInfo* LaneMethod(const std::vector<runtime::RunSpec>& specs, std::string& why) {
  for (const runtime::RunSpec& spec : specs) {
    if (spec.method != nullptr && spec.method->kind == runtime::MethodKind::RungeKutta) return spec.method;
  }
  const runtime::MethodInfo* m = specs.empty() ? nullptr : specs.front().method;
  if (m == nullptr) {
    why = "the listing makes no run";
  } else if (m->kind == runtime::MethodKind::Adams) {
    why = "METHOD ADAMS makes no stage evaluations to share (its one evaluation per step is the accepted "
          "point's)";
  } else {
    why = "METHOD " + std::string(m->name) + " chooses its own steps (lanes are for fixed-step methods)";
  }
  return nullptr;
}

}  // namespace

int LaneWidthFor(int requested, int threads) {
  if (requested > 0) return requested;
  const int host = runtime::HostLaneWidth();
  return threads > 1 ? std::min(host, 4) : host;
}

LanePlanner::LanePlanner(const Model& model, const RunOptions& base, int requested) : requested_(requested) {
  if (requested == 1) {
    why_not_ = "one lane asked for";
    return;
  }
  if (base.tier == Tier::Interp) {
    why_not_ = "--tier interp";
    return;
  }
  if (!runtime::JitAvailable()) {
    why_not_ = runtime::JitUnavailableReason();
    return;
  }
  lang::DiagnosticSink sink;
  std::vector<runtime::RunSpec> own;
  const std::vector<runtime::RunSpec>* specs = model.impl().SpecsFor(base, sink, own);
  if (specs == nullptr) {
    why_not_ = "the run options have errors";
    return;
  }
  const runtime::MethodInfo* method = LaneMethod(*specs, why_not_);
  if (method == nullptr) return;
  const runtime::Program& program = model.impl().in.program();
  if (program.state_count == 0) {
    why_not_ = "the model has no states";
    return;
  }
  runtime::JitOptions jit;
  jit.code_cache = base.code_cache;
  std::shared_ptr<runtime::NativeCode> native = runtime::NativeCode::Compile(program, jit);
  if (native->For(program.derivative) == nullptr) {
    why_not_ = "DERIVATIVE is not compiled natively";
    return;
  }
  method_ = method;
  native_ = std::move(native);
}

LanePlan LanePlanner::For(int threads) const {
  if (method_ == nullptr) return Scalar(why_not_);
  const int width = LaneWidthFor(requested_, threads);
  const runtime::LaneStep& step = native_->LaneStepFor(*method_->tableau, width);
  if (step.fn == nullptr) return Scalar(step.why_not);
  LanePlan plan;
  plan.width = width;
  plan.native = native_;
  plan.description =
      "lanes: " + std::to_string(width) + " runs per lane group (METHOD " + std::string(method_->name) + ")";
  return plan;
}

}  // namespace intgrl::sweep
