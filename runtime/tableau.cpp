// The fixed-step Runge-Kutta methods.
//
// RECT is CSMP's rectangular (explicit Euler) integration. RKSFX is CSMP's
// fixed-step fourth-order Runge-Kutta (the classical formula). RK5 is the
// DSL/VS name in the thesis listings; it is read as a fixed-step fifth-order
// method (csmp-language.md section 9) and implemented with Butcher's
// six-stage fifth-order formula (J.C. Butcher, J. Austral. Math. Soc. 4,
// 1964), which needs no more stages than order 5 requires.
#include "runtime/tableau.h"

namespace intgrl::runtime {
namespace {

const std::vector<Tableau>& Table() {
  static const std::vector<Tableau> kTableaux = {
      {"RECT", 1, {0.0}, {{}}, {1.0}, "rectangular (explicit Euler) integration, fixed step"},
      {"RKSFX", 4,
       {0.0, 0.5, 0.5, 1.0},
       {{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}},
       {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
       "classical fourth-order Runge-Kutta, fixed step"},
      {"RK5", 5,
       {0.0, 0.25, 0.25, 0.5, 0.75, 1.0},
       {{},
        {0.25},
        {0.125, 0.125},
        {0.0, -0.5, 1.0},
        {3.0 / 16.0, 0.0, 0.0, 9.0 / 16.0},
        {-3.0 / 7.0, 2.0 / 7.0, 12.0 / 7.0, -12.0 / 7.0, 8.0 / 7.0}},
       {7.0 / 90.0, 0.0, 32.0 / 90.0, 12.0 / 90.0, 32.0 / 90.0, 7.0 / 90.0},
       "Butcher's six-stage fifth-order Runge-Kutta, fixed step"},
  };
  return kTableaux;
}

}  // namespace

const Tableau* FindTableau(std::string_view name) {
  for (const Tableau& t : Table()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

std::span<const Tableau> AllTableaux() { return Table(); }

}  // namespace intgrl::runtime
