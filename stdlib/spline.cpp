#include "stdlib/spline.h"

namespace intgrl::stdlib {
namespace {

// The natural spline on the points first .. last (x increasing): the
// tridiagonal system h[k-1] m[k-1] + 2 (h[k-1] + h[k]) m[k] + h[k] m[k+1] =
// 6 (slope[k] - slope[k-1]) for the inner points, m = 0 at both ends,
// solved by elimination down and substitution up (the Thomas algorithm).
void SolvePiece(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                std::size_t last, std::vector<double>& m) {
  if (last - first < 2) return;
  std::vector<double> diagonal(last - first + 1, 0.0), rhs(last - first + 1, 0.0);
  for (std::size_t k = first + 1; k < last; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const std::size_t j = k - first;
    diagonal[j] = 2.0 * (h0 + h1);
    rhs[j] = 6.0 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0);
    if (k > first + 1) {
      const double factor = h0 / diagonal[j - 1];
      diagonal[j] -= factor * h0;
      rhs[j] -= factor * rhs[j - 1];
    }
  }
  for (std::size_t k = last - 1; k > first; --k) {
    const std::size_t j = k - first;
    const double h1 = x[k + 1] - x[k];
    m[k] = (rhs[j] - h1 * m[k + 1]) / diagonal[j];
  }
}

}  // namespace

std::vector<double> NaturalSplineCurvature(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> m(x.size(), 0.0);
  std::size_t first = 0;
  for (std::size_t k = 1; k <= x.size(); ++k) {
    if (k == x.size() || !(x[k] > x[k - 1])) {
      SolvePiece(x, y, first, k - 1, m);
      first = k;
    }
  }
  return m;
}

double SplineAt(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m,
                std::size_t i, double v) {
  const double h = x[i] - x[i - 1];
  const double a = (x[i] - v) / h, b = (v - x[i - 1]) / h;
  return a * y[i - 1] + b * y[i] + ((a * a * a - a) * m[i - 1] + (b * b * b - b) * m[i]) * (h * h) / 6.0;
}

}  // namespace intgrl::stdlib
