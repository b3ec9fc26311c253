// Central differences, one variable at a time.
#include "runtime/analysis/difference_jacobian.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace intgrl::analysis {
namespace {

// Whether forward and backward slopes of one value differ by more than a
// smooth function's curvature or rounding can explain: more than 1e-4 of the
// slopes' size, and more than 1000 roundings of the values over h.
bool Kinked(double forward, double backward, double f_scale, double h) {
  const double slope_scale = std::max(std::fabs(forward), std::fabs(backward));
  const double rounding = 1e3 * DBL_EPSILON * f_scale / h;
  return std::fabs(forward - backward) > 1e-4 * slope_scale + rounding;
}

}  // namespace

double DifferenceStep(double v) {
  const double h = std::cbrt(DBL_EPSILON) * std::max(std::fabs(v), 1.0);
  return (v + h) - v;
}

bool CentralDifferences(const VectorFunction& f, std::span<const double> v0, const std::vector<double>& f0,
                        DifferenceJacobian& out, std::size_t& failed_variable) {
  const auto rows = static_cast<Eigen::Index>(f0.size());
  const auto cols = static_cast<Eigen::Index>(v0.size());
  out.jacobian.setZero(rows, cols);
  out.kinked_variables.assign(v0.size(), false);
  std::vector<double> v(v0.begin(), v0.end()), plus, minus;
  for (Eigen::Index j = 0; j < cols; ++j) {
    const double h = DifferenceStep(v0[j]);
    const double above = v0[j] + h, below = v0[j] - h;
    v[j] = above;
    const bool ok_plus = f(v, plus);
    v[j] = below;
    const bool ok_minus = ok_plus && f(v, minus);
    v[j] = v0[j];
    if (!ok_minus) {
      failed_variable = static_cast<std::size_t>(j);
      return false;
    }
    for (Eigen::Index i = 0; i < rows; ++i) {
      out.jacobian(i, j) = (plus[i] - minus[i]) / (above - below);
      const double scale = std::max({std::fabs(plus[i]), std::fabs(minus[i]), std::fabs(f0[i])});
      const double forward = (plus[i] - f0[i]) / (above - v0[j]), backward = (f0[i] - minus[i]) / (v0[j] - below);
      if (Kinked(forward, backward, scale, h)) out.kinked_variables[j] = true;
    }
  }
  return true;
}

}  // namespace intgrl::analysis
