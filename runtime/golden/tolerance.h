// When a run's value matches an expected one.
//
// A printed value matches when the run's value is within one unit of its
// last printed digit (.73576 accepts 0.73575 to 0.73577): whether the
// printer rounded or truncated, and whatever rounding the run's last digit
// took, the printed digits then agree to one unit. --atol and --rtol widen
// that: the allowed difference is
//   unit + atol + rtol * |expected|.
// Full-precision (CSV) values have no unit; their rtol is 1e-12 unless
// given. A printed zero has no unit either (CSMP prints a value that is not
// exactly zero with 5 significant digits), so noise around zero needs
// --atol.
#pragma once

#include <optional>

#include "runtime/golden/printed_number.h"

namespace intgrl::golden {

struct Tolerance {
  std::optional<double> rtol;  // --rtol; unset: 0 for printouts, kCsvRtol for CSV
  double atol = 0.0;           // --atol
};

constexpr double kCsvRtol = 1e-12;

// The difference allowed between `expected` and a run's value.
double Allowed(const PrintedNumber& expected, const Tolerance& tolerance, bool full_precision);

// Whether `got` is within `allowed` of `expected`. A decimal unit such as
// 1E-05 is not exact in binary, so the comparison leaves a relative 1e-9 of
// it for the rounding of the subtraction: .73577 against .73576 is one unit.
bool Matches(const PrintedNumber& expected, double got, double allowed);

}  // namespace intgrl::golden
