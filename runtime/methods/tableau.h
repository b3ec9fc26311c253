// Butcher tableaux of the explicit Runge-Kutta formulas, as data.
//
// The fixed-step methods RECT, TRAPZ, SIMP, RKSFX, RKSDP and RK5 are rows of
// the table in tableau.cpp; RKS and MILNE take their fourth-order steps from
// the RKSFX row. Adding a fixed-step Runge-Kutta method is adding a row.
#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace intgrl::runtime {

struct Tableau {
  std::string_view name;   // the METHOD card's name
  int order;               // the order of convergence
  std::vector<double> c;   // stage times, c[0] == 0
  std::vector<std::vector<double>> a;  // a[i] has i entries
  std::vector<double> b;   // weights
  std::string_view doc;
  // Under --ibm-float the states stay double precision ("Runge-Kutta double
  // precision", RKSDP); the other rows round them to S/360 floats.
  bool double_precision = false;

  int stages() const { return static_cast<int>(c.size()); }
};

// The tableau of a fixed-step method by METHOD name (exact, after aliases
// are resolved), or nullptr.
const Tableau* FindTableau(std::string_view name);
std::span<const Tableau> AllTableaux();

}  // namespace intgrl::runtime
