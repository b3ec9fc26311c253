// Jacobians by central differences, with a step chosen per variable.
//
// The step for variable j at value v_j is
//     h_j = cbrt(DBL_EPSILON) * max(|v_j|, 1)      (6.06e-6 for |v_j| <= 1),
// the step that balances a central difference's truncation error (h^2/6
// times the third derivative) against its rounding error (DBL_EPSILON times
// |f| over h) for a variable of unit scale; a variable far from 1 in size
// gets a step in proportion. The step is then made exactly representable,
// h_j = (v_j + h_j) - v_j, and the quotient divides by the difference of
// the two arguments as they were represented, (v_j + h_j) - (v_j - h_j). For a linear model the central difference
// is exact up to rounding (about 1e-11 relative).
//
// The same two evaluations give the one-sided slopes too (with f at v): where
// they disagree, the model is not smooth at the point in that variable (a
// LIMIT at its corner, an IF whose condition flips within h) and the
// Jacobian there is an average of two different linear models.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace intgrl::analysis {

// f(v) -> values; false if f cannot be evaluated there.
using VectorFunction = std::function<bool(std::span<const double>, std::vector<double>&)>;

// The step for a variable whose value is v (see above).
double DifferenceStep(double v);

struct DifferenceJacobian {
  Eigen::MatrixXd jacobian;           // values x variables
  std::vector<bool> kinked_variables;  // the one-sided slopes disagree in this variable
};

// The Jacobian of f at v0 (f(v0) given as f0). False if an evaluation
// failed; `failed_variable` then says which variable's step it was.
bool CentralDifferences(const VectorFunction& f, std::span<const double> v0, const std::vector<double>& f0,
                        DifferenceJacobian& out, std::size_t& failed_variable);

}  // namespace intgrl::analysis
