// Fixed-step explicit Runge-Kutta integration, driven by a Butcher tableau.
//
// Stage i sets the states to y + h * sum_j a[i][j] k[j] (summed from zero
// in j order, so a hand-written loop gives the same bits) and TIME to
// t + c[i] h. Values set by DYNAMIC at the step's start stay as they are for
// all stages; every other variable keeps whatever the last stage left in it.
#include "runtime/integrator.h"

namespace intgrl::runtime {

ExplicitRungeKutta::ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count)
    : tableau_(tableau),
      n_(state_count),
      y0_(state_count),
      k_(tableau.stages(), std::vector<double>(state_count)) {}

bool ExplicitRungeKutta::Step(ModelState& model, double t, double h) {
  double* y = model.states();
  const double* dydt = model.derivatives();
  for (std::uint32_t q = 0; q < n_; ++q) {
    y0_[q] = y[q];
    k_[0][q] = dydt[q];
  }
  const int stages = tableau_.stages();
  for (int i = 1; i < stages; ++i) {
    const std::vector<double>& a = tableau_.a[i];
    for (std::uint32_t q = 0; q < n_; ++q) {
      double acc = 0.0;
      for (int j = 0; j < i; ++j) acc += a[j] * k_[j][q];
      y[q] = y0_[q] + h * acc;
    }
    if (!model.Evaluate(t + tableau_.c[i] * h, false)) return false;
    for (std::uint32_t q = 0; q < n_; ++q) k_[i][q] = dydt[q];
  }
  for (std::uint32_t q = 0; q < n_; ++q) {
    double acc = 0.0;
    for (int i = 0; i < stages; ++i) acc += tableau_.b[i] * k_[i][q];
    y[q] = y0_[q] + h * acc;
  }
  return true;
}

std::unique_ptr<Integrator> MakeIntegrator(const std::string& method, std::uint32_t state_count) {
  if (const Tableau* t = FindTableau(method)) {
    return std::make_unique<ExplicitRungeKutta>(*t, state_count);
  }
  return nullptr;
}

std::string KnownMethods() {
  std::string names;
  for (const Tableau& t : AllTableaux()) {
    if (!names.empty()) names += ", ";
    names += t.name;
  }
  return names;
}

}  // namespace intgrl::runtime
