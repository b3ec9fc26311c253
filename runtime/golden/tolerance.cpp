// The golden comparer's tolerance (runtime/golden/tolerance.h).
#include "runtime/golden/tolerance.h"

#include <cmath>

namespace intgrl::golden {

double Allowed(const PrintedNumber& expected, const Tolerance& tolerance, bool full_precision) {
  const double rtol = tolerance.rtol.value_or(full_precision ? kCsvRtol : 0.0);
  const double magnitude = std::isfinite(expected.value) ? std::fabs(expected.value) : 0.0;
  return expected.unit + tolerance.atol + rtol * magnitude;
}

bool Matches(const PrintedNumber& expected, double got, double allowed) {
  if (!expected.comparable) return true;  // FORTRAN's asterisks: nothing printed to compare
  if (std::isnan(expected.value)) return std::isnan(got);
  if (std::isinf(expected.value)) return got == expected.value;
  if (!std::isfinite(got)) return false;
  return std::fabs(got - expected.value) <= allowed * (1.0 + 1e-9);
}

}  // namespace intgrl::golden
