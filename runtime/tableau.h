// Butcher tableaux of the fixed-step explicit Runge-Kutta methods, as data.
//
// Adding a fixed-step method is adding a row to the table in tableau.cpp.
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

  int stages() const { return static_cast<int>(c.size()); }
};

// The tableau of a fixed-step method by METHOD name, or nullptr.
const Tableau* FindTableau(std::string_view name);
std::span<const Tableau> AllTableaux();

}  // namespace intgrl::runtime
