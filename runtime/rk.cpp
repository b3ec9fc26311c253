// Fixed-step explicit Runge-Kutta integration, driven by a Butcher tableau.
//
// Stage i sets the states to y + h * sum_j a[i][j] k[j] (summed from zero
// in j order, so a hand-written loop gives the same bits) and TIME to
// t + c[i] h. Values set by DYNAMIC at the step's start stay as they are for
// all stages; every other variable keeps whatever the last stage left in it
// (CSMP's COMMON storage: a memory variable such as THS is updated by every
// stage, in order).
#include "runtime/rk.h"

namespace intgrl::runtime {

ExplicitRungeKutta::ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count)
    : tableau_(tableau),
      n_(state_count),
      y0_(state_count),
      k_(tableau.stages(), std::vector<double>(state_count)) {}

bool ExplicitRungeKutta::Advance(StepModel& model, double t, double h, const EvalWindow& window) {
  double* y = model.y();
  const double* dydt = model.f();
  for (std::uint32_t q = 0; q < n_; ++q) {
    y0_[q] = y[q];
    k_[0][q] = dydt[q];
  }
  const int stages = tableau_.stages();
  for (int i = 1; i < stages; ++i) {
    const std::vector<double>& a = tableau_.a[i];
    for (std::uint32_t q = 0; q < n_; ++q) {
      double acc = 0.0;
      for (int j = 0; j < i; ++j) acc += a[j] * k_[j][q];
      y[q] = y0_[q] + h * acc;
    }
    if (!model.Eval(window.At(t + tableau_.c[i] * h))) return false;
    for (std::uint32_t q = 0; q < n_; ++q) k_[i][q] = dydt[q];
  }
  for (std::uint32_t q = 0; q < n_; ++q) {
    double acc = 0.0;
    for (int i = 0; i < stages; ++i) acc += tableau_.b[i] * k_[i][q];
    y[q] = y0_[q] + h * acc;
  }
  return true;
}

StepResult ExplicitRungeKutta::Step(StepModel& model, const StepRequest& request) {
  StepResult r;
  r.h = request.h_fixed;
  r.t = request.t_end;
  if (!Advance(model, request.t, request.h_fixed, request.window)) r.status = StepResult::Status::Fault;
  return r;
}

}  // namespace intgrl::runtime
