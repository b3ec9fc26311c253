// ADAMS: the second-order Adams-Bashforth method with a fixed step.
//
//   Y(n+1) = Y(n) + DELT/2 * (3*X(n) - X(n-1))
//
// (csmp-language.md 5.3). X(n-1) is only known after one step, so the first
// step of a run, and the first step after every discontinuity (a time
// event, a reset), is a TRAPZ (Heun) step: it has the same order, so the
// starter does not spoil the order of the method. When a step is shortened
// to land on an event the variable-step form of the formula is used,
//   Y(n+1) = Y(n) + h * ((1 + r/2)*X(n) - (r/2)*X(n-1)),  r = h / h(n-1),
// which is the same formula when r = 1. One evaluation per step.
#include "runtime/solve/adams.h"

namespace intgrl::runtime {

AdamsBashforth2::AdamsBashforth2(std::uint32_t n)
    : n_(n), f_prev_(n), heun_(*FindTableau("TRAPZ"), n) {}

void AdamsBashforth2::Start(StepModel&, double, bool) {
  if (have_prev_) ++stats_.restarts;
  have_prev_ = false;
}

StepResult AdamsBashforth2::Step(StepModel& model, const StepRequest& request) {
  StepResult r;
  r.t = request.t_end;
  const double h = r.h = request.h_fixed;
  double* y = model.y();
  const double* f = model.f();
  if (!have_prev_) {
    for (std::uint32_t q = 0; q < n_; ++q) f_prev_[q] = f[q];
    if (!heun_.Advance(model, request.t, h, request.window)) r.status = StepResult::Status::Fault;
    have_prev_ = true;
    h_prev_ = h;
    return r;
  }
  if (h == h_prev_) {
    for (std::uint32_t q = 0; q < n_; ++q) y[q] = y[q] + h / 2.0 * (3.0 * f[q] - f_prev_[q]);
  } else {
    const double ratio = h / h_prev_;
    for (std::uint32_t q = 0; q < n_; ++q) {
      y[q] = y[q] + h * ((1.0 + ratio / 2.0) * f[q] - ratio / 2.0 * f_prev_[q]);
    }
  }
  for (std::uint32_t q = 0; q < n_; ++q) f_prev_[q] = f[q];
  h_prev_ = h;
  return r;
}

}  // namespace intgrl::runtime
