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
      k_(static_cast<std::size_t>(tableau.stages()) * state_count) {}

// The stage loop over contiguous arrays: y0 and the stages k live in two
// flat buffers, so each state's sum walks one array with stride n.
bool ExplicitRungeKutta::Advance(StepModel& model, double t, double h, const EvalWindow& window) {
  double* y = model.y();
  const double* dydt = model.f();
  const std::size_t n = n_;
  double* y0 = y0_.data();
  double* k = k_.data();
  std::copy(y, y + n, y0);
  std::copy(dydt, dydt + n, k);
  const int stages = tableau_.stages();
  for (int i = 1; i < stages; ++i) {
    const double* a = tableau_.a[i].data();
    for (std::size_t q = 0; q < n; ++q) {
      double acc = 0.0;
      for (int j = 0; j < i; ++j) acc += a[j] * k[j * n + q];
      y[q] = y0[q] + h * acc;
    }
    if (!model.Eval(window.At(t + tableau_.c[i] * h))) return false;
    std::copy(dydt, dydt + n, k + i * n);
  }
  const double* b = tableau_.b.data();
  for (std::size_t q = 0; q < n; ++q) {
    double acc = 0.0;
    for (int i = 0; i < stages; ++i) acc += b[i] * k[i * n + q];
    y[q] = y0[q] + h * acc;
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
