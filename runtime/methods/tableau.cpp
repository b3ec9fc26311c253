// The fixed-step Runge-Kutta methods (csmp-language.md 5.3).
//
// RECT is CSMP's rectangular (explicit Euler) integration; verified exactly
// against PDV82's printout.
// TRAPZ is Heun's method ("trapezoidal or modified Euler"): a predictor
// Yp = Y + DELT*X(t,Y), the rates at (t+DELT, Yp), then
// Y(t+DELT) = Y + DELT/2*(X(t,Y) + X(t+DELT,Yp)); the run loop then
// evaluates the model once more at the new point with KEEP = 1, as CSMP
// does. Verified to 5 digits against Stenstrom's ex. 6 and 7.
// SIMP is read as Simpson's rule fed by Euler half-steps (the form the notes
// suggest): Ym = Y + DELT/2*X1, Ye = Ym + DELT/2*X2 with X2 = X(t+DELT/2, Ym)
// and X3 = X(t+DELT, Ye), then Y(t+DELT) = Y + DELT/6*(X1 + 4*X2 + X3). On
// Y' = lambda*Y it gives 1 + z + z^2/2 + z^3/24 (z = lambda*DELT), so it is
// of order 2, which is the order Stenstrom's table gives SIMP.
// RKSFX is the classical fourth-order formula. RKSDP is the same formula:
// Stenstrom's "Runge-Kutta double precision" keeps the states in double
// precision, which every state here already is.
// RK5 is the DSL/VS name in the thesis listings, read as a fixed-step
// fifth-order method (csmp-language.md section 9) and implemented with
// Butcher's six-stage fifth-order formula (J.C. Butcher, J. Austral. Math.
// Soc. 4, 1964), which needs no more stages than order 5 requires.
#include "runtime/methods/tableau.h"

namespace intgrl::runtime {
namespace {

const std::vector<Tableau>& Table() {
  static const std::vector<Tableau> kTableaux = {
      {"RECT", 1, {0.0}, {{}}, {1.0}, "rectangular (explicit Euler) integration, fixed step"},
      {"TRAPZ", 2,
       {0.0, 1.0},
       {{}, {1.0}},
       {0.5, 0.5},
       "trapezoidal (Heun's modified Euler) integration, fixed step"},
      {"SIMP", 2,
       {0.0, 0.5, 1.0},
       {{}, {0.5}, {0.5, 0.5}},
       {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0},
       "Simpson's rule on Euler half-steps, fixed step (second order)"},
      {"RKSFX", 4,
       {0.0, 0.5, 0.5, 1.0},
       {{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}},
       {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
       "classical fourth-order Runge-Kutta, fixed step"},
      {"RKSDP", 4,
       {0.0, 0.5, 0.5, 1.0},
       {{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}},
       {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
       "classical fourth-order Runge-Kutta, fixed step, double-precision states", true},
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
