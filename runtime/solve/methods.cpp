// The factory that makes an integrator for a row of the METHOD table
// (runtime/methods/method_table.h).

#include "runtime/solve/adams.h"
#include "runtime/solve/cvode.h"
#include "runtime/solve/rk.h"
#include "runtime/solve/stiff.h"
#include "runtime/solve/variable_step.h"

namespace intgrl::runtime {
namespace {

// A model without states: there is nothing to integrate, the run only
// walks the time grid.
class NoStates : public Integrator {
 public:
  explicit NoStates(bool variable) : variable_(variable) {}
  void Start(StepModel&, double, bool) override {}
  StepResult Step(StepModel&, const StepRequest& r) override {
    return StepResult{StepResult::Status::Ok, r.t_end, r.t_end - r.t};
  }
  bool variable_step() const override { return variable_; }

 private:
  bool variable_;
};

}  // namespace

std::unique_ptr<Integrator> MakeIntegrator(const MethodInfo& method, const IntegratorSetup& setup) {
  if (setup.n == 0) return std::make_unique<NoStates>(method.variable_step);
  switch (method.kind) {
    case MethodKind::RungeKutta:
      return std::make_unique<ExplicitRungeKutta>(*method.tableau, setup.n);
    case MethodKind::Adams: return std::make_unique<AdamsBashforth2>(setup.n);
    case MethodKind::Rks: return std::make_unique<Rks>(setup);
    case MethodKind::Milne: return std::make_unique<Milne>(setup);
    case MethodKind::Rkdriv: return std::make_unique<Rkdriv>(setup);
    case MethodKind::Stiff: return std::make_unique<Stiff>(setup);
    case MethodKind::CvodeBdf: return std::make_unique<Cvode>(setup, true);
    case MethodKind::CvodeAdams: return std::make_unique<Cvode>(setup, false);
  }
  return nullptr;
}

}  // namespace intgrl::runtime
