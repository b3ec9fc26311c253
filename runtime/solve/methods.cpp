// The table of METHOD names and the factory that makes an integrator for one.
#include <array>

#include "runtime/solve/adams.h"
#include "runtime/solve/cvode.h"
#include "runtime/solve/rk.h"
#include "runtime/solve/stiff.h"
#include "runtime/solve/variable_step.h"

namespace intgrl::runtime {
namespace {

// One row per method, in the order the help text lists them. The
// Runge-Kutta rows take their formula from the tableau of the same name.
constexpr std::array<MethodInfo, 12> kMethods{{
    {"RKS", MethodKind::Rks, true,
     "fourth-order Runge-Kutta, variable step, Simpson's rule error estimate (the CSMP default)"},
    {"RECT", MethodKind::RungeKutta, false, "rectangular (explicit Euler), fixed step"},
    {"TRAPZ", MethodKind::RungeKutta, false, "trapezoidal (Heun), fixed step"},
    {"ADAMS", MethodKind::Adams, false, "second-order Adams-Bashforth, fixed step"},
    {"SIMP", MethodKind::RungeKutta, false, "Simpson's rule on Euler half-steps, fixed step"},
    {"RKSFX", MethodKind::RungeKutta, false, "fourth-order Runge-Kutta, fixed step"},
    {"RKSDP", MethodKind::RungeKutta, false, "fourth-order Runge-Kutta, fixed step, double precision"},
    {"RK5", MethodKind::RungeKutta, false, "fifth-order Runge-Kutta (Butcher), fixed step"},
    {"MILNE", MethodKind::Milne, true, "Milne predictor-corrector, variable step"},
    {"STIFF", MethodKind::Stiff, true, "TR-BDF2, implicit, variable step, for stiff problems"},
    {"CVODE", MethodKind::CvodeBdf, true, "SUNDIALS CVODE, BDF with Newton iteration, for stiff problems"},
    {"CVODEADAMS", MethodKind::CvodeAdams, true,
     "SUNDIALS CVODE, Adams with fixed-point iteration, non-stiff"},
}};

constexpr std::size_t kMinAbbreviation = 4;

// A model without states: there is nothing to integrate, the run only
// walks the time grid.
class NoStates : public Integrator {
 public:
  explicit NoStates(bool variable) : variable_(variable) {}
  void Start(StepModel&, double, bool) override {}
  StepResult Step(StepModel&, const StepRequest& r) override {
    return StepResult{StepResult::Status::Ok, r.t_end, r.t_end - r.t};
  }
  bool variable_step() const override { return variable_; }

 private:
  bool variable_;
};

}  // namespace

std::vector<const MethodInfo*> AllMethods() {
  std::vector<const MethodInfo*> all;
  for (const MethodInfo& m : kMethods) all.push_back(&m);
  return all;
}

const MethodInfo* FindMethod(std::string_view name) {
  std::vector<const MethodInfo*> all = AllMethods();
  for (const MethodInfo* m : all) {
    if (m->name == name) return m;
  }
  if (name.size() < kMinAbbreviation) return nullptr;
  const MethodInfo* found = nullptr;
  for (const MethodInfo* m : all) {
    if (m->name.substr(0, name.size()) != name) continue;
    if (found != nullptr) return nullptr;  // ambiguous
    found = m;
  }
  return found;
}

std::unique_ptr<Integrator> MakeIntegrator(const MethodInfo& method, const IntegratorSetup& setup) {
  if (setup.n == 0) return std::make_unique<NoStates>(method.variable_step);
  switch (method.kind) {
    case MethodKind::RungeKutta:
      return std::make_unique<ExplicitRungeKutta>(*FindTableau(method.name), setup.n);
    case MethodKind::Adams: return std::make_unique<AdamsBashforth2>(setup.n);
    case MethodKind::Rks: return std::make_unique<Rks>(setup);
    case MethodKind::Milne: return std::make_unique<Milne>(setup);
    case MethodKind::Stiff: return std::make_unique<Stiff>(setup);
    case MethodKind::CvodeBdf: return std::make_unique<Cvode>(setup, true);
    case MethodKind::CvodeAdams: return std::make_unique<Cvode>(setup, false);
  }
  return nullptr;
}

std::string KnownMethods() {
  std::string names;
  for (const MethodInfo* m : AllMethods()) {
    if (!names.empty()) names += ", ";
    names += m->name;
  }
  return names;
}

}  // namespace intgrl::runtime
