// Fixed-step explicit Runge-Kutta integration, driven by a Butcher tableau.
//
// Stage i sets the states to y + h * sum_j a[i][j] k[j] (summed from zero
// in j order, so a hand-written loop gives the same bits) and TIME to
// t + c[i] h. Values set by DYNAMIC at the step's start stay as they are for
// all stages; every other variable keeps whatever the last stage left in it
// (CSMP's COMMON storage: a memory variable such as THS is updated by every
// stage, in order).
#include "runtime/rk.h"

#include <algorithm>

namespace intgrl::runtime {

ExplicitRungeKutta::ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count)
    : tableau_(tableau),
      n_(state_count),
      y0_(state_count),
      k_(static_cast<std::size_t>(tableau.stages()) * state_count),
      acc_(state_count) {}

// y[q] = y0[q] + h * (sum over j < count of w[j] * k_j[q]), each state's sum
// from zero in j order. The loop runs over the states inside the loop over
// the stages: the states are independent, so the inner loop is a vector
// loop over contiguous rows, and each state still adds its terms in the
// order a hand-written loop over j does (the same bits).
void ExplicitRungeKutta::Combine(const double* w, int count, double h, double* y) {
  const std::size_t n = n_;
  double* acc = acc_.data();
  const double* k = k_.data();
  const double* y0 = y0_.data();
  std::fill(acc, acc + n, 0.0);
  for (int j = 0; j < count; ++j) {
    const double wj = w[j];
    const double* kj = k + static_cast<std::size_t>(j) * n;
    for (std::size_t q = 0; q < n; ++q) acc[q] += wj * kj[q];
  }
  for (std::size_t q = 0; q < n; ++q) y[q] = y0[q] + h * acc[q];
}

bool ExplicitRungeKutta::Advance(StepModel& model, double t, double h, const EvalWindow& window) {
  double* y = model.y();
  const double* dydt = model.f();
  const std::size_t n = n_;
  std::copy(y, y + n, y0_.data());
  std::copy(dydt, dydt + n, k_.data());
  const int stages = tableau_.stages();
  for (int i = 1; i < stages; ++i) {
    Combine(tableau_.a[i].data(), i, h, y);
    if (!model.Eval(window.At(t + tableau_.c[i] * h))) return false;
    std::copy(dydt, dydt + n, k_.data() + static_cast<std::size_t>(i) * n);
  }
  Combine(tableau_.b.data(), stages, h, y);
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
