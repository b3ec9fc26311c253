// The integrator interface and the model's right-hand side as it sees it.
//
// The model offers one right-hand side: put the states in the front slots,
// set TIME, run the DERIVATIVE code, read the derivatives from the slots
// after the states. An integrator knows nothing of the AST or of output.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/model_state.h"
#include "runtime/tableau.h"

namespace intgrl::runtime {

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
