// Internal to runtime/: METHOD STIFF, a second-order implicit method with a
// variable step for stiff problems.
#pragma once

#include <Eigen/Dense>

#include "runtime/solve/integrator.h"

namespace intgrl::runtime {

// TR-BDF2 (Bank et al. 1985; Hosea and Shampine 1996): a trapezoidal stage
// to t + gamma*h, then a BDF2 stage to t + h, gamma = 2 - sqrt(2), both
// solved by simplified Newton iteration with one numeric Jacobian and one LU
// factorisation (Eigen) of I - (gamma/2)*h*J. It is one-step, L-stable and
// of order 2, with an embedded third-order error estimate. Evaluations see
// the memory variables of the last accepted point (commits_memory).
class Stiff : public Integrator {
 public:
  explicit Stiff(const IntegratorSetup& setup);
  void Start(StepModel& model, double t, bool input_change) override;
  StepResult Step(StepModel& model, const StepRequest& request) override;
  bool variable_step() const override { return true; }
  bool commits_memory() const override { return true; }

 private:
  enum class Newton { Converged, Diverged, Fault };
  bool ComputeJacobian(StepModel& model, double t);
  void Factor(double h);
  // Solves z - d*h*f(t, z) = rhs for z, starting from z.
  Newton Solve(StepModel& model, double t, double h, Eigen::VectorXd& z, const Eigen::VectorXd& rhs);
  void RestoreStart(StepModel& model);
  double NewStep(double h, double ratio) const;

  IntegratorSetup setup_;
  double h_ = 0.0;
  double h_factored_ = 0.0;
  bool jacobian_valid_ = false;
  bool factored_ = false;
  int jacobian_age_ = 0;
  Eigen::MatrixXd jacobian_, iteration_matrix_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd y0_, f0_, z_, y1_, rhs_, fg_, f1_, est_, delta_, residual_;
  MemoryBuffer committed_;
};

}  // namespace intgrl::runtime
