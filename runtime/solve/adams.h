// Internal to runtime/: METHOD ADAMS, second-order Adams-Bashforth.
#pragma once

#include "runtime/solve/rk.h"

namespace intgrl::runtime {

class AdamsBashforth2 : public Integrator {
 public:
  explicit AdamsBashforth2(std::uint32_t n);
  void Start(StepModel& model, double t, bool input_change) override;
  StepResult Step(StepModel& model, const StepRequest& request) override;

 private:
  std::uint32_t n_;
  bool have_prev_ = false;
  double h_prev_ = 0.0;
  std::vector<double> f_prev_;  // X(n-1)
  ExplicitRungeKutta heun_;     // the starter
};

}  // namespace intgrl::runtime
