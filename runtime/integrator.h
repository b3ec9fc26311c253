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
  // False if the code faulted (see fault()).
  bool Evaluate(double time, bool keep);
  // Runs one phase's code; false if it faulted.
  bool Run(const Code& code);

  long long evaluations() const { return evaluations_; }

  // The first fault of the run: a GO TO loop that did not end. `statement`
  // indexes program().statements.
  struct Fault {
    bool active = false;
    std::uint32_t statement = 0;
    double time = 0.0;
  };
  const Fault& fault() const { return fault_; }

 private:
  const Program& program_;
  std::vector<double> slots_;
  long long evaluations_ = 0;
  Fault fault_;
};

// A one-step method. Step() is called with the derivatives of (t, y) already
// in the model's derivative slots and leaves y(t + h) in the state slots.
// False if an evaluation faulted.
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual bool Step(ModelState& model, double t, double h) = 0;
};

// An explicit Runge-Kutta method from its tableau; working memory is
// allocated once, here.
class ExplicitRungeKutta : public Integrator {
 public:
  ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count);
  bool Step(ModelState& model, double t, double h) override;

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
