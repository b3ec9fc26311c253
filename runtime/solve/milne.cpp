// METHOD MILNE: Milne's predictor-corrector with a variable step
// (csmp-language.md 5.3; the details are not known, this is a sound
// version, documented in docs/methods.md).
//
// On equally spaced points t(n-3) ... t(n) with spacing h:
//   predictor  Yp = Y(n-3) + 4h/3 * (2X(n) - X(n-1) + 2X(n-2))
//   corrector  Yc = Y(n-1) + h/3 * (X(t+h, Yp) + 4X(n) + X(n-1))
// (one evaluation at the predicted point, one at the accepted point: PECE).
// Both are fourth order; their local errors are 28/90 and -1/90 h^5 Y(5),
// so E = |Yc - Yp| / 29 estimates the corrector's error, which is tested as
// RKS tests its own: E_i <= ABSERR_i + RELERR_i*|Y_i|. A failed test halves
// the step; a step with E well inside the tolerance for a few steps doubles
// it. The back points are made with RK4 steps (the RKS step with its
// error test): at the start, after every discontinuity, after every change
// of step, around a step shortened to land on the end of an interval, and
// after a switch of the model (an IF in DERIVATIVE) changed its outcome,
// since back points from both sides of a discontinuity make the predictor
// and the corrector agree on a wrong value.
#include <algorithm>
#include <cmath>

#include "runtime/solve/variable_step.h"

namespace intgrl::runtime {

Milne::Milne(const IntegratorSetup& setup)
    : setup_(setup),
      rk4_(*FindTableau("RKSFX"), setup.n),
      points_(4),
      y0_(setup.n),
      f0_(setup.n),
      yp_(setup.n),
      err_(setup.n) {
  for (Point& p : points_) {
    p.y.resize(setup.n);
    p.f.resize(setup.n);
  }
  const StepControl& c = *setup.control;
  h_ = setup.delt_given || !c.rks_first_step_is_output_interval ? setup.delt : setup.output_interval;
  h_ = std::min(h_, setup.delmax);
}

void Milne::Start(StepModel&, double, bool) {
  if (history_ > 0) ++stats_.restarts;
  history_ = 0;
}

void Milne::Push(const double* y, const double* f) {
  std::rotate(points_.rbegin(), points_.rbegin() + 1, points_.rend());
  std::copy(y, y + setup_.n, points_[0].y.begin());
  std::copy(f, f + setup_.n, points_[0].f.begin());
  history_ = std::min(history_ + 1, 4);
}

StepResult Milne::Fail(StepModel& model, double t, double h) {
  StepResult r{StepResult::Status::DelminReached, t, h};
  r.stiffness = setup_.delmin * SpectralRadius(model, t, y0_, f0_, memory_, setup_.tolerances);
  return r;
}

// One RK4 step with the RKS error test, halving until accepted.
StepResult Milne::StarterStep(StepModel& model, const StepRequest& request, double h, bool landing) {
  const std::uint32_t n = setup_.n;
  for (;;) {
    if (!rk4_.Advance(model, request.t, h, request.window)) {
      return StepResult{StepResult::Status::Fault, request.t, h};
    }
    for (std::uint32_t q = 0; q < n; ++q) err_[q] = h / 3.0 * (rk4_.stage(1)[q] - rk4_.stage(2)[q]);
    if (ErrorRatio(err_.data(), y0_.data(), model.y(), setup_.tolerances, n) <= 1.0) {
      return StepResult{StepResult::Status::Ok, landing ? request.t_end : request.t + h, h};
    }
    ++stats_.rejected;
    std::copy(y0_.begin(), y0_.end(), model.y());
    std::copy(f0_.begin(), f0_.end(), model.f());
    model.RestoreMemory(memory_);
    h /= 2.0;
    landing = false;
    h_ = h;
    history_ = 1;  // only the current point is at the new spacing
    steps_at_h_ = 0;
    if (h < setup_.delmin) return Fail(model, request.t, h);
  }
}

StepResult Milne::Step(StepModel& model, const StepRequest& request) {
  const std::uint32_t n = setup_.n;
  const double t = request.t;
  const double remaining = request.t_end - t;
  std::copy(model.y(), model.y() + n, y0_.begin());
  std::copy(model.f(), model.f() + n, f0_.begin());
  model.SaveMemory(memory_);
  // A switch that changed since the last point (an IF in DERIVATIVE) makes
  // the back points a poor basis for the next one: start them again.
  if (const SwitchTracker* sw = model.switches()) {
    if (sw->changes() != switch_changes_) history_ = 0;
    switch_changes_ = sw->changes();
  }
  Push(y0_.data(), f0_.data());
  // A step that would overshoot is shortened and taken by RK4; the spacing
  // is then broken, so the history starts again after it.
  if (h_ > remaining * (1.0 + 1e-9)) {
    history_ = 0;
    return StarterStep(model, request, remaining, true);
  }
  const bool landing = h_ >= remaining * (1.0 - 1e-9);
  const double h = landing ? remaining : h_;
  if (history_ < 4) return StarterStep(model, request, h, landing);

  const Point& p0 = points_[0];
  const Point& p1 = points_[1];
  const Point& p2 = points_[2];
  const Point& p3 = points_[3];
  for (std::uint32_t q = 0; q < n; ++q) {
    yp_[q] = p3.y[q] + 4.0 * h / 3.0 * (2.0 * p0.f[q] - p1.f[q] + 2.0 * p2.f[q]);
    model.y()[q] = yp_[q];
  }
  if (!model.Eval(request.window.At(t + h))) return StepResult{StepResult::Status::Fault, t, h};
  const StepControl& c = *setup_.control;
  for (std::uint32_t q = 0; q < n; ++q) {
    double yc = p1.y[q] + h / 3.0 * (model.f()[q] + 4.0 * p0.f[q] + p1.f[q]);
    err_[q] = c.milne_error_constant * (yc - yp_[q]);
    model.y()[q] = c.milne_extrapolate ? yc - err_[q] : yc;
  }
  const double ratio = ErrorRatio(err_.data(), y0_.data(), model.y(), setup_.tolerances, n);
  if (ratio <= 1.0) {
    ++steps_at_h_;
    if (!landing && ratio <= c.milne_double_below && steps_at_h_ >= c.milne_steps_before_doubling &&
        2.0 * h_ <= setup_.delmax) {
      h_ *= 2.0;
      history_ = 0;
      steps_at_h_ = 0;
    }
    return StepResult{StepResult::Status::Ok, landing ? request.t_end : t + h, h};
  }
  ++stats_.rejected;
  std::copy(y0_.begin(), y0_.end(), model.y());
  std::copy(f0_.begin(), f0_.end(), model.f());
  model.RestoreMemory(memory_);
  h_ = h / 2.0;
  history_ = 1;
  steps_at_h_ = 0;
  if (h_ < setup_.delmin) return Fail(model, t, h_);
  return StarterStep(model, request, h_, false);
}

}  // namespace intgrl::runtime
