// METHOD STIFF: TR-BDF2 with Newton iteration and a numeric Jacobian.
//
// CSMP III's STIFF is "an implicit variable-step method" whose algorithm is
// not known (csmp-language.md 5.3); this is the recommended kind, a
// second-order implicit method. With gamma = 2 - sqrt(2), d = gamma/2:
//   trapezoid  Z - d*h*X(t + gamma*h, Z) = Y + d*h*X(t, Y)
//   BDF2       Y1 - d*h*X(t + h, Y1) = cz*Z + cy*Y,
//              cz = 1/(gamma*(2-gamma)), cy = -(1-gamma)^2/(gamma*(2-gamma))
//   error      est = 2*k*h*(X0/gamma - Xg/(gamma*(1-gamma)) + X1/(1-gamma)),
//              k = (-3*gamma^2 + 4*gamma - 2)/(12*(2-gamma)),
//              filtered as e = (I - d*h*J)^-1 est (Hosea and Shampine), so
//              that stiff components do not inflate it.
// A step is accepted when |e_i| <= ABSERR_i + RELERR_i*|Y1_i| for every
// integrator; the next step is h * clamp(0.9*ratio^(-1/3), 0.2, 4) (the
// estimate is third order). Both stages share one Jacobian (forward
// differences, one evaluation per state) and one LU factorisation; the
// Jacobian is recomputed when Newton fails to converge with an old one and
// every stiff_jacobian_max_age steps. Xg and X1 are taken from the stage
// equations (Xg = (Z - rhs)/(d*h)), which saves an evaluation per stage.
#include "runtime/solve/stiff.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "runtime/solve/variable_step.h"

namespace intgrl::runtime {
namespace {

const double kGamma = 2.0 - std::sqrt(2.0);
const double kD = kGamma / 2.0;
const double kCz = 1.0 / (kGamma * (2.0 - kGamma));
const double kCy = -(1.0 - kGamma) * (1.0 - kGamma) / (kGamma * (2.0 - kGamma));
const double kErr = (-3.0 * kGamma * kGamma + 4.0 * kGamma - 2.0) / (12.0 * (2.0 - kGamma));

}  // namespace

Stiff::Stiff(const IntegratorSetup& setup) : setup_(setup) {
  const auto n = static_cast<Eigen::Index>(setup.n);
  jacobian_.setZero(n, n);
  iteration_matrix_.setZero(n, n);
  for (Eigen::VectorXd* v : {&y0_, &f0_, &z_, &y1_, &rhs_, &fg_, &f1_, &est_, &delta_, &residual_}) {
    v->setZero(n);
  }
  h_ = std::min(setup.delt_given ? setup.delt : setup.output_interval, setup.delmax);
}

void Stiff::Start(StepModel&, double, bool input_change) {
  // A jump in the model can change its Jacobian; DYNAMIC's held inputs do
  // not enter it.
  if (!input_change) jacobian_valid_ = false;
}

bool Stiff::ComputeJacobian(StepModel& model, double t) {
  const std::uint32_t n = setup_.n;
  const double root_eps = std::sqrt(DBL_EPSILON);
  for (std::uint32_t j = 0; j < n; ++j) {
    model.RestoreMemory(committed_);
    for (std::uint32_t q = 0; q < n; ++q) model.y()[q] = y0_[q];
    const double delta = root_eps * std::max(std::fabs(y0_[j]), setup_.tolerances.abserr[j]);
    model.y()[j] = y0_[j] + delta;
    if (!model.Eval(t)) return false;
    const double step = model.y()[j] - y0_[j];  // the increment actually represented
    for (std::uint32_t q = 0; q < n; ++q) jacobian_(q, j) = (model.f()[q] - f0_[q]) / step;
  }
  ++stats_.jacobians;
  jacobian_valid_ = true;
  jacobian_age_ = 0;
  factored_ = false;
  return true;
}

void Stiff::Factor(double h) {
  const auto n = static_cast<Eigen::Index>(setup_.n);
  iteration_matrix_ = Eigen::MatrixXd::Identity(n, n) - (kD * h) * jacobian_;
  lu_.compute(iteration_matrix_);
  h_factored_ = h;
  factored_ = true;
  ++stats_.factorizations;
}

Stiff::Newton Stiff::Solve(StepModel& model, double t, double h, Eigen::VectorXd& z,
                           const Eigen::VectorXd& rhs) {
  const std::uint32_t n = setup_.n;
  const StepControl& c = *setup_.control;
  double previous = 0.0;
  for (int iteration = 0; iteration < c.stiff_newton_iterations; ++iteration) {
    model.RestoreMemory(committed_);
    for (std::uint32_t q = 0; q < n; ++q) model.y()[q] = z[q];
    if (!model.Eval(t)) return Newton::Fault;
    ++stats_.newton_iterations;
    for (std::uint32_t q = 0; q < n; ++q) residual_[q] = z[q] - kD * h * model.f()[q] - rhs[q];
    delta_.noalias() = lu_.solve(residual_);
    z -= delta_;
    double norm = ErrorRatio(delta_.data(), z.data(), z.data(), setup_.tolerances, n);
    if (norm <= c.stiff_newton_tolerance) return Newton::Converged;
    if (!std::isfinite(norm) || (iteration > 0 && norm > c.stiff_newton_divergence * previous)) {
      break;
    }
    previous = norm;
  }
  ++stats_.newton_failures;
  return Newton::Diverged;
}

void Stiff::RestoreStart(StepModel& model) {
  model.RestoreMemory(committed_);
  for (std::uint32_t q = 0; q < setup_.n; ++q) {
    model.y()[q] = y0_[q];
    model.f()[q] = f0_[q];
  }
}

double Stiff::NewStep(double h, double ratio) const {
  const StepControl& c = *setup_.control;
  double factor = ratio > 0.0 ? c.stiff_safety * std::pow(ratio, -1.0 / 3.0) : c.stiff_max_growth;
  factor = std::clamp(factor, c.stiff_max_shrink, c.stiff_max_growth);
  return std::min(h * factor, setup_.delmax);
}

StepResult Stiff::Step(StepModel& model, const StepRequest& request) {
  const std::uint32_t n = setup_.n;
  const double t = request.t;
  const double remaining = request.t_end - t;
  for (std::uint32_t q = 0; q < n; ++q) {
    y0_[q] = model.y()[q];
    f0_[q] = model.f()[q];
  }
  model.SaveMemory(committed_);
  for (;;) {
    const bool landing = h_ >= remaining;
    const double h = landing ? remaining : h_;
    const bool fresh = !jacobian_valid_;
    if (fresh && !ComputeJacobian(model, request.window.At(t))) {
      return StepResult{StepResult::Status::Fault, t, h};
    }
    if (!factored_ || h != h_factored_) Factor(h);
    // Trapezoidal stage to t + gamma*h.
    rhs_ = y0_ + (kD * h) * f0_;
    z_ = y0_ + (kGamma * h) * f0_;
    Newton status = Solve(model, request.window.At(t + kGamma * h), h, z_, rhs_);
    if (status == Newton::Converged) {
      fg_ = (z_ - rhs_) / (kD * h);
      // BDF2 stage to t + h.
      rhs_ = kCz * z_ + kCy * y0_;
      y1_ = z_ + ((1.0 - kGamma) * h) * fg_;
      status = Solve(model, request.window.At(t + h), h, y1_, rhs_);
    }
    if (status == Newton::Fault) return StepResult{StepResult::Status::Fault, t, h};
    if (status == Newton::Diverged) {
      ++stats_.rejected;
      RestoreStart(model);
      if (!fresh) {
        jacobian_valid_ = false;  // try again with a new Jacobian first
        continue;
      }
      h_ = h / 4.0;
      if (h_ < setup_.delmin) return StepResult{StepResult::Status::DelminReached, t, h};
      continue;
    }
    f1_ = (y1_ - rhs_) / (kD * h);
    est_ = (2.0 * kErr * h) * (f0_ / kGamma - fg_ / (kGamma * (1.0 - kGamma)) + f1_ / (1.0 - kGamma));
    est_ = lu_.solve(est_);
    const double ratio = ErrorRatio(est_.data(), y0_.data(), y1_.data(), setup_.tolerances, n);
    if (ratio <= 1.0) {
      model.RestoreMemory(committed_);
      for (std::uint32_t q = 0; q < n; ++q) model.y()[q] = y1_[q];
      double next = NewStep(h, ratio);
      if (!landing || next < h_) h_ = next;
      if (++jacobian_age_ >= setup_.control->stiff_jacobian_max_age) jacobian_valid_ = false;
      return StepResult{StepResult::Status::Ok, landing ? request.t_end : t + h, h};
    }
    ++stats_.rejected;
    RestoreStart(model);
    h_ = NewStep(h, ratio);
    if (h_ < setup_.delmin) return StepResult{StepResult::Status::DelminReached, t, h};
  }
}

}  // namespace intgrl::runtime
