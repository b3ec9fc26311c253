// METHOD RKDRIV, FST's adaptive Runge-Kutta driver as its documentation
// describes it: Press et al., Numerical Recipes (1986), ODEINT with RKQC.
// This is a reading of that documentation, not FST's code (docs/fst.md).
//
// A step of h is tried as two RK4 steps of h/2 and one of h from the same
// point; their difference D estimates the error of the two half steps
// (step doubling). With YSCAL_i = |y_i| + |h*f_i| + TINY, taken at the
// step's start with the step about to be tried,
//   ERRMAX = max_i |D_i / YSCAL_i| / EPS.
// ERRMAX > 1: the step is tried again with SAFETY*h*ERRMAX**PSHRNK.
// Otherwise it is taken, with Richardson's extrapolation y2 + D/15 (fifth
// order), and the next step is SAFETY*h*ERRMAX**PGROW, or 4h when ERRMAX
// is below ERRCON; never more than DELMAX. As in ODEINT, a step that would
// pass the end of its interval (the next output point or time event) is
// shortened to land on it, and the next step follows from the one taken.
// EPS is the integrator's RELERR (FST's EPS); the first step is DELT.
#include <algorithm>
#include <cmath>

#include "runtime/solve/variable_step.h"

namespace intgrl::runtime {
namespace {

constexpr double kSafety = 0.9;
constexpr double kGrow = -0.20;    // PGROW
constexpr double kShrink = -0.25;  // PSHRNK
constexpr double kErrcon = 6.0e-4;  // (4/SAFETY)**(1/PGROW): below it the step grows fourfold
constexpr double kTiny = 1.0e-30;

}  // namespace

Rkdriv::Rkdriv(const IntegratorSetup& setup)
    : setup_(setup), rk4_(*FindTableau("RKSFX"), setup.n), y0_(setup.n), f0_(setup.n), yscal_(setup.n),
      half_(setup.n) {
  h_ = setup.delt_given ? setup.delt : setup.output_interval;
  h_ = std::min(h_, setup.delmax);
}

void Rkdriv::Start(StepModel&, double, bool) {}

// Back to the step's start: states, derivatives, memory.
void Rkdriv::Restore(StepModel& model) {
  for (std::uint32_t q = 0; q < setup_.n; ++q) {
    model.y()[q] = y0_[q];
    model.f()[q] = f0_[q];
  }
  model.RestoreMemory(memory_);
}

StepResult Rkdriv::Step(StepModel& model, const StepRequest& request) {
  const double t = request.t;
  const std::uint32_t n = setup_.n;
  model.SaveMemory(memory_);
  for (std::uint32_t q = 0; q < n; ++q) {
    y0_[q] = model.y()[q];
    f0_[q] = model.f()[q];
    yscal_[q] = std::fabs(y0_[q]) + std::fabs(h_ * f0_[q]) + kTiny;
  }
  bool landing = h_ >= request.t_end - t;
  double h = landing ? request.t_end - t : h_;
  for (;;) {
    // The whole step first, then the two halves, whose evaluations are
    // the ones the model last saw when the step is taken.
    if (!rk4_.Advance(model, t, h, request.window)) return StepResult{StepResult::Status::Fault, t, h};
    for (std::uint32_t q = 0; q < n; ++q) half_[q] = model.y()[q];  // the whole step's y for now
    Restore(model);
    const double mid = t + 0.5 * h;
    if (!rk4_.Advance(model, t, 0.5 * h, request.window) || !model.Eval(request.window.At(mid)) ||
        !rk4_.Advance(model, mid, 0.5 * h, request.window)) {
      return StepResult{StepResult::Status::Fault, t, h};
    }
    // EPS is each integrator's RELERR (one value, FST's EPS, unless RELERR
    // cards give integrators their own).
    double errmax = 0.0;
    for (std::uint32_t q = 0; q < n; ++q) {
      half_[q] = model.y()[q] - half_[q];  // D: the halves minus the whole
      const double e = std::fabs(half_[q] / yscal_[q]) / setup_.tolerances.relerr[q];
      if (!(e <= errmax)) errmax = std::isnan(e) ? INFINITY : e;
    }
    if (errmax <= 1.0) {
      for (std::uint32_t q = 0; q < n; ++q) model.y()[q] += half_[q] / 15.0;
      h_ = std::min(errmax > kErrcon ? kSafety * h * std::pow(errmax, kGrow) : 4.0 * h, setup_.delmax);
      return StepResult{StepResult::Status::Ok, landing ? request.t_end : t + h, h};
    }
    ++stats_.rejected;
    Restore(model);
    h = kSafety * h * std::pow(errmax, kShrink);
    landing = false;
    if (h < setup_.delmin || !(t + h > t)) {
      h_ = h;
      return StepResult{StepResult::Status::DelminReached, t, h};
    }
  }
}

}  // namespace intgrl::runtime
