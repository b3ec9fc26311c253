// The integrator interface and the model's right-hand side as it sees it.
//
// The model offers one right-hand side: put the states in the front slots,
// set TIME, run the DERIVATIVE code, read the derivatives from the slots
// after the states. An integrator knows nothing of the AST or of output.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/eval.h"
#include "runtime/program.h"
#include "runtime/tableau.h"

namespace intgrl::runtime {

// The model's slots and its derivative evaluation.
class ModelState {
 public:
  explicit ModelState(const Program& program);

  const Program& program() const { return program_; }
  double* slots() { return slots_.data(); }
  const double* slots() const { return slots_.data(); }
  std::uint32_t state_count() const { return program_.state_count; }
  double* states() { return slots_.data(); }
  const double* derivatives() const { return slots_.data() + program_.state_count; }

  double& system(SystemSlot s) { return slots_[program_.system_slot(s)]; }

  // Evaluates the DERIVATIVE code at `time` with the current states.
  // `keep` is CSMP's KEEP flag: 1 at an accepted time point, 0 inside a step.
  void Evaluate(double time, bool keep);
  void Run(const Code& code) { Execute(code, program_, slots_.data()); }

  long long evaluations() const { return evaluations_; }

 private:
  const Program& program_;
  std::vector<double> slots_;
  long long evaluations_ = 0;
};

// A one-step method. Step() is called with the derivatives of (t, y) already
// in the model's derivative slots and leaves y(t + h) in the state slots.
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void Step(ModelState& model, double t, double h) = 0;
};

// An explicit Runge-Kutta method from its tableau; working memory is
// allocated once, here.
class ExplicitRungeKutta : public Integrator {
 public:
  ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count);
  void Step(ModelState& model, double t, double h) override;

 private:
  const Tableau& tableau_;
  std::uint32_t n_;
  std::vector<double> y0_;
  std::vector<std::vector<double>> k_;
};

// The integrator for a METHOD name, or nullptr if the name is unknown.
std::unique_ptr<Integrator> MakeIntegrator(const std::string& method, std::uint32_t state_count);

// Every METHOD name intgrl can run, for messages.
std::string KnownMethods();

}  // namespace intgrl::runtime
