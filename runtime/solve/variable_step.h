// Internal to runtime/: the variable-step methods RKS, MILNE and RKDRIV, and what
// they share with STIFF (the error ratio, the stiffness probe used when a
// step falls below DELMIN).
//
// Both methods change the step only by halving and doubling, as CSMP's RKS
// does; both keep it within [DELMIN, DELMAX] and never step past the end of
// the interval the run loop gives them (the next output point, DELT-grid
// point of a DSL/VS DYNAMIC section, or time event). A step whose error
// test fails is thrown away whole: the states, the derivatives and the
// memory slots go back to the step's start. The formulas are in
// docs/methods.md; the constants in step_control.h.
#pragma once

#include "runtime/solve/rk.h"

namespace intgrl::runtime {

// max_i |err_i| / (ABSERR_i + RELERR_i*min(|y0_i|, |y1_i|)); NaN counts as
// infinitely bad. The relative part is taken from the smaller of the values
// at the step's two ends: a step that blows up must not pass the test on
// the size of its own result.
double ErrorRatio(const double* err, const double* y0, const double* y1, const Tolerances& tol,
                  std::uint32_t n);

// An estimate of the spectral radius of the Jacobian at (t, y), by a few
// power iterations on finite differences of the right-hand side. Leaves the
// states, derivatives and `memory` as they were (restored from the
// arguments). Used to tell whether a step that fell below DELMIN did so
// because the problem is stiff.
double SpectralRadius(StepModel& model, double t, const std::vector<double>& y,
                      const std::vector<double>& f, const MemoryBuffer& memory,
                      const Tolerances& tol);

// METHOD RKS: classical RK4 with the RK4-minus-Simpson error estimate.
class Rks : public Integrator {
 public:
  explicit Rks(const IntegratorSetup& setup);
  void Start(StepModel& model, double t, bool input_change) override;
  StepResult Step(StepModel& model, const StepRequest& request) override;
  bool variable_step() const override { return true; }

 private:
  IntegratorSetup setup_;
  ExplicitRungeKutta rk4_;
  double h_ = 0.0;
  std::vector<double> err_;
  std::vector<double> f0_;
  MemoryBuffer memory_;
};

// METHOD RKDRIV: FST's driver as its documentation gives it, Numerical
// Recipes' ODEINT/RKQC (RK4 step doubling, Richardson extrapolation).
class Rkdriv : public Integrator {
 public:
  explicit Rkdriv(const IntegratorSetup& setup);
  void Start(StepModel& model, double t, bool input_change) override;
  StepResult Step(StepModel& model, const StepRequest& request) override;
  bool variable_step() const override { return true; }

 private:
  void Restore(StepModel& model);

  IntegratorSetup setup_;
  ExplicitRungeKutta rk4_;
  double h_ = 0.0;  // the next step to try (RKQC's HNEXT, at most DELMAX)
  std::vector<double> y0_, f0_, yscal_, half_;
  MemoryBuffer memory_;
};

// METHOD MILNE: Milne's predictor and Simpson's corrector (PECE) on equal
// steps, started and restarted with RK4 steps.
class Milne : public Integrator {
 public:
  explicit Milne(const IntegratorSetup& setup);
  void Start(StepModel& model, double t, bool input_change) override;
  StepResult Step(StepModel& model, const StepRequest& request) override;
  bool variable_step() const override { return true; }

 private:
  // The accepted points at spacing h_: [0] the latest (t_n), [3] t_(n-3).
  struct Point {
    std::vector<double> y, f;
  };
  void Push(const double* y, const double* f);
  StepResult StarterStep(StepModel& model, const StepRequest& request, double h, bool landing);
  StepResult Fail(StepModel& model, double t, double h);

  IntegratorSetup setup_;
  ExplicitRungeKutta rk4_;
  double h_ = 0.0;
  int history_ = 0;  // points at spacing h_ in points_ (the latest included)
  int steps_at_h_ = 0;
  long long switch_changes_ = -1;  // SwitchTracker::changes() at the last point
  std::vector<Point> points_;
  std::vector<double> y0_, f0_, yp_, err_;
  MemoryBuffer memory_;
};

}  // namespace intgrl::runtime
