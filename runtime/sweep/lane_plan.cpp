#include "runtime/sweep/lane_plan.h"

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

LanePlan PlanLanes(const Model& model, const RunOptions& base, int requested) {
  if (requested == 1) return Scalar("one lane asked for");
  if (base.tier == Tier::Interp) return Scalar("--tier interp");
  if (!runtime::JitAvailable()) return Scalar("this build has no JIT (INTGRL_JIT=OFF)");
  lang::DiagnosticSink sink;
  std::vector<runtime::RunSpec> own;
  const std::vector<runtime::RunSpec>* specs = model.impl().SpecsFor(base, sink, own);
  if (specs == nullptr) return Scalar("the run options have errors");
  std::string why;
  const runtime::MethodInfo* method = LaneMethod(*specs, why);
  if (method == nullptr) return Scalar(why);
  const runtime::Program& program = model.impl().in.program();
  if (program.state_count == 0) return Scalar("the model has no states");
  const int width = requested > 0 ? requested : runtime::HostLaneWidth();
  runtime::JitOptions jit;
  jit.code_cache = base.code_cache;
  std::shared_ptr<runtime::NativeCode> native = runtime::NativeCode::Compile(program, jit);
  if (native->For(program.derivative) == nullptr) return Scalar("DERIVATIVE is not compiled natively");
  const runtime::LaneStep& step = native->LaneStepFor(*method->tableau, width);
  if (step.fn == nullptr) return Scalar(step.why_not);
  LanePlan plan;
  plan.width = width;
  plan.native = std::move(native);
  plan.description =
      "lanes: " + std::to_string(width) + " runs per lane group (METHOD " + std::string(method->name) + ")";
  return plan;
}

}  // namespace intgrl::sweep
