// The table of METHODs (method_table.h).
#include "runtime/methods/method_table.h"

#include <vector>

namespace intgrl::runtime {
namespace {

constexpr std::size_t kMinAbbreviation = 4;

MethodInfo RungeKuttaRow(const Tableau& t) {
  return MethodInfo{t.name, MethodKind::RungeKutta, false, t.doc, &t, t.double_precision};
}

// RKS, CSMP's default, first; then the fixed-step Runge-Kutta rows in the
// tableau table's order; then the methods with formulas of their own.
const std::vector<MethodInfo>& Table() {
  static const std::vector<MethodInfo> kMethods = [] {
    std::vector<MethodInfo> rows;
    rows.push_back({"RKS", MethodKind::Rks, true,
                    "fourth-order Runge-Kutta, variable step, Simpson's rule error estimate (the CSMP default)"});
    for (const Tableau& t : AllTableaux()) rows.push_back(RungeKuttaRow(t));
    rows.push_back({"ADAMS", MethodKind::Adams, false, "second-order Adams-Bashforth, fixed step"});
    rows.push_back({"MILNE", MethodKind::Milne, true, "Milne predictor-corrector, variable step"});
    rows.push_back({"RKDRIV", MethodKind::Rkdriv, true,
                    "FST's adaptive Runge-Kutta: RK4 step doubling, Numerical Recipes' ODEINT/RKQC, variable step"});
    rows.push_back({"STIFF", MethodKind::Stiff, true, "TR-BDF2, implicit, variable step, for stiff problems"});
    rows.push_back({"CVODE", MethodKind::CvodeBdf, true,
                    "SUNDIALS CVODE, BDF with Newton iteration, for stiff problems"});
    rows.push_back({"CVODEADAMS", MethodKind::CvodeAdams, true,
                    "SUNDIALS CVODE, Adams with fixed-point iteration, non-stiff"});
    return rows;
  }();
  return kMethods;
}

// CSMP's METHODs that intgrl cannot run, and why.
struct MethodNotRun {
  std::string_view name;
  std::string_view why;
};

constexpr MethodNotRun kNotRun[] = {
    {"CENTRL", "CENTRL calls a user-supplied FORTRAN integration routine, which intgrl cannot run"},
};

}  // namespace

std::span<const MethodInfo> AllMethods() { return Table(); }

const MethodInfo& DefaultMethod() { return Table().front(); }

std::string_view WhyNotRun(std::string_view name) {
  for (const MethodNotRun& m : kNotRun) {
    if (m.name == name) return m.why;
  }
  return {};
}

const MethodInfo* FindMethod(std::string_view name) {
  for (const MethodInfo& m : AllMethods()) {
    if (m.name == name) return &m;
  }
  if (name.size() < kMinAbbreviation) return nullptr;
  const MethodInfo* found = nullptr;
  for (const MethodInfo& m : AllMethods()) {
    if (m.name.substr(0, name.size()) != name) continue;
    if (found != nullptr) return nullptr;  // ambiguous
    found = &m;
  }
  return found;
}

std::string KnownMethods() {
  std::string names;
  for (const MethodInfo& m : AllMethods()) {
    if (!names.empty()) names += ", ";
    names += m.name;
  }
  return names;
}

}  // namespace intgrl::runtime
