// Internal to runtime/: the explicit Runge-Kutta stepper of the fixed-step
// methods, also used as the RK4 engine of RKS and MILNE's starter.
#pragma once

#include "runtime/solve/integrator.h"
#include "runtime/methods/tableau.h"

namespace intgrl::runtime {

// An explicit Runge-Kutta method from its tableau; working memory is
// allocated once, here.
class ExplicitRungeKutta : public Integrator {
 public:
  ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count);
  void Start(StepModel&, double, bool) override {}
  StepResult Step(StepModel& model, const StepRequest& request) override;

  // One step of length h from (t, y) with the derivatives of (t, y) in the
  // derivative slots; leaves y(t + h) in the state slots. False on a fault.
  bool Advance(StepModel& model, double t, double h, const EvalWindow& window);
  // The stage derivatives of the last Advance(): stage(i)[q].
  const double* stage(int i) const { return k_.data() + static_cast<std::size_t>(i) * n_; }
  const std::vector<double>& start_state() const { return y0_; }

 private:
  // The native step, looked up once the model has native code (jit.h).
  NativeStepFn NativeStep(StepModel& model);

  const Tableau& tableau_;
  NativeStepFn native_step_ = nullptr;
  bool native_looked_up_ = false;
  std::uint32_t n_;
  std::vector<double> y0_;
  std::vector<double> k_;  // the stage derivatives, stage after stage: k_[i * n_ + q]

  // y = y0 + h * sum over j < count of w[j] * k_j.
  void Combine(const double* w, int count, double h, double* y);
};

}  // namespace intgrl::runtime
