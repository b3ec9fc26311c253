// Internal to runtime/: METHOD CVODE and CVODEADAMS, the SUNDIALS CVODE
// solver (BDF with Newton iteration and a dense linear solver, or Adams
// with fixed-point iteration) behind the Integrator interface.
//
// The SUNDIALS objects live in RAII handles; every SUNDIALS call that can
// fail goes through one check(). The state N_Vector is N_VMake_Serial over
// the model's own state slots, so CVODE writes its solution where the model
// reads it. CVODE runs in CV_ONE_STEP mode with its stop time at the end of
// the run loop's interval, so it never steps past an output point or an
// event, and every internal step is an accepted point of the run (KEEP = 1,
// memory variables committed). Tolerances come from RELERR/ABSERR through an
// error-weight function (per integrator, relative and absolute);
// DELMAX and DELMIN become CVODE's largest and smallest step.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/solve/integrator.h"

namespace intgrl::runtime {

class Cvode : public Integrator {
 public:
  Cvode(const IntegratorSetup& setup, bool bdf);
  ~Cvode() override;
  void Start(StepModel& model, double t, bool input_change) override;
  StepResult Step(StepModel& model, const StepRequest& request) override;
  bool variable_step() const override { return true; }
  bool restarts_on_input_change() const override { return true; }
  bool finds_roots() const override { return setup_.roots != nullptr; }
  bool commits_memory() const override { return true; }
  IntegratorStats stats() const override;

  struct Impl;  // the SUNDIALS handles and the callbacks' view of the run

 private:
  IntegratorSetup setup_;
  bool bdf_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace intgrl::runtime
