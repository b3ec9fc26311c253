// Eigenvalues, damping ratios and natural frequencies.
#include "runtime/analysis/modes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intgrl::analysis {

std::vector<Mode> Modes(const Eigen::MatrixXd& a) {
  std::vector<Mode> modes;
  if (a.rows() == 0) return modes;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  // Parts below the rounding of the Schur form are zero: a state that only
  // integrates (eigenvalue 0) must not come out as 1.7e-16 with damping -1.
  const double rounding = 1e-12 * a.lpNorm<Eigen::Infinity>();
  auto clean = [rounding](double v) { return std::fabs(v) <= rounding ? 0.0 : v; };
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
    Mode m;
    m.eigenvalue = {clean(solver.eigenvalues()[i].real()), clean(solver.eigenvalues()[i].imag())};
    m.natural_frequency = std::abs(m.eigenvalue);
    m.damping = m.natural_frequency > 0.0 ? -m.eigenvalue.real() / m.natural_frequency
                                          : std::numeric_limits<double>::quiet_NaN();
    modes.push_back(m);
  }
  // The two of a complex pair have the same |lambda| only up to rounding:
  // compare frequencies to 12 significant digits.
  auto key = [](const Mode& m) {
    if (m.natural_frequency == 0.0) return 0.0;
    const double scale = std::pow(10.0, std::floor(std::log10(m.natural_frequency)) - 11.0);
    return std::round(m.natural_frequency / scale) * scale;
  };
  std::stable_sort(modes.begin(), modes.end(), [&](const Mode& x, const Mode& y) {
    if (key(x) != key(y)) return key(x) < key(y);
    return x.eigenvalue.imag() > y.eigenvalue.imag();
  });
  return modes;
}

}  // namespace intgrl::analysis
