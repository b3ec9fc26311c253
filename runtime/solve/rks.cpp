// METHOD RKS, CSMP's default: fourth-order Runge-Kutta with a variable step
// and Simpson's rule for the error estimate (csmp-language.md 5.3, 10.3).
//
// One step of length h is the classical RK4 step (the RKSFX tableau). The
// same stages also give Simpson's rule Y + h/6*(k1 + 4*k3 + k4); the
// difference of the two results is
//   E_i = |h/3 * (k2_i - k3_i)|,
// and the step is accepted when E_i <= ABSERR_i + RELERR_i*|Y_i| for every
// integrator. A rejected step is halved and tried again; the step is
// doubled (up to DELMAX) after an accepted step whose error ratio is below
// StepControl::rks_double_below. If halving would take the step below
// DELMIN the run stops with message 142. A step that is shortened to land
// on the end of its interval does not change the step size used after it.
#include <algorithm>
#include <cmath>

#include "runtime/solve/variable_step.h"

namespace intgrl::runtime {

double ErrorRatio(const double* err, const double* y0, const double* y1, const Tolerances& tol,
                  std::uint32_t n) {
  double worst = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    double r = std::fabs(err[i]) / tol.Of(i, std::min(std::fabs(y0[i]), std::fabs(y1[i])));
    if (!(r <= worst)) worst = std::isnan(r) ? INFINITY : r;
  }
  return worst;
}

double SpectralRadius(StepModel& model, double t, const std::vector<double>& y,
                      const std::vector<double>& f, const MemoryBuffer& memory,
                      const Tolerances& tol) {
  const std::uint32_t n = model.n();
  if (n == 0) return 0.0;
  std::vector<double> v(n), fv(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = tol.Of(i, y[i]) * ((i % 2 == 0) ? 1.0 : -1.0) * (1.0 + i);
  double y_norm = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) y_norm = std::max(y_norm, std::fabs(y[i]));
  double rho = 0.0;
  for (int iteration = 0; iteration < 12; ++iteration) {
    double v_norm = 0.0;
    for (double x : v) v_norm = std::max(v_norm, std::fabs(x));
    if (!(v_norm > 0.0) || !std::isfinite(v_norm)) break;
    const double eps = 1.0e-7 * std::max(1.0, y_norm) / v_norm;
    model.RestoreMemory(memory);
    for (std::uint32_t i = 0; i < n; ++i) model.y()[i] = y[i] + eps * v[i];
    if (!model.Eval(t)) break;
    double jv_norm = 0.0;
    for (std::uint32_t i = 0; i < n; ++i) {
      fv[i] = (model.f()[i] - f[i]) / eps;
      jv_norm = std::max(jv_norm, std::fabs(fv[i]));
    }
    rho = jv_norm / v_norm;
    v.swap(fv);
  }
  model.RestoreMemory(memory);
  for (std::uint32_t i = 0; i < n; ++i) {
    model.y()[i] = y[i];
    model.f()[i] = f[i];
  }
  return rho;
}

Rks::Rks(const IntegratorSetup& setup)
    : setup_(setup), rk4_(*FindTableau("RKSFX"), setup.n), err_(setup.n), f0_(setup.n) {
  const StepControl& c = *setup.control;
  h_ = setup.delt_given || !c.rks_first_step_is_output_interval ? setup.delt : setup.output_interval;
  h_ = std::min(h_, setup.delmax);
}

void Rks::Start(StepModel&, double, bool) {}

StepResult Rks::Step(StepModel& model, const StepRequest& request) {
  const double t = request.t;
  const double remaining = request.t_end - t;
  const std::uint32_t n = setup_.n;
  model.SaveMemory(memory_);
  for (std::uint32_t q = 0; q < n; ++q) f0_[q] = model.f()[q];
  for (;;) {
    const bool landing = h_ >= remaining;
    const double h = landing ? remaining : h_;
    if (!rk4_.Advance(model, t, h, request.window)) return StepResult{StepResult::Status::Fault, t, h};
    const double* k2 = rk4_.stage(1);
    const double* k3 = rk4_.stage(2);
    for (std::uint32_t q = 0; q < n; ++q) err_[q] = h / 3.0 * (k2[q] - k3[q]);
    const double ratio =
        ErrorRatio(err_.data(), rk4_.start_state().data(), model.y(), setup_.tolerances, n);
    if (ratio <= 1.0) {
      if (!landing && ratio <= setup_.control->rks_double_below) h_ = std::min(2.0 * h_, setup_.delmax);
      return StepResult{StepResult::Status::Ok, landing ? request.t_end : t + h, h};
    }
    // Rejected: back to the step's start, half the step.
    ++stats_.rejected;
    const std::vector<double>& y0 = rk4_.start_state();
    for (std::uint32_t q = 0; q < n; ++q) {
      model.y()[q] = y0[q];
      model.f()[q] = f0_[q];
    }
    model.RestoreMemory(memory_);
    h_ = h / 2.0;
    if (h_ < setup_.delmin) {
      StepResult r{StepResult::Status::DelminReached, t, h};
      std::vector<double> y(y0), f(f0_);
      r.stiffness = setup_.delmin *
                    SpectralRadius(model, request.window.At(t), y, f, memory_, setup_.tolerances);
      return r;
    }
  }
}

}  // namespace intgrl::runtime
