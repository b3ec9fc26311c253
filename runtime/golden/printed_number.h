// A number as a printout shows it, read with the precision it was printed to.
//
// Printouts of CSMP runs hold FORTRAN's output forms: CSMP III's own
// (.30000, -.99317, 10436., 1.2780E-02, .0), the D exponents of PDV82's
// TIME column and of the timer banner (5.000000D+00), FORTRAN's letterless
// exponent for three-digit exponents (1.2345-100), and the asterisks FORTRAN
// prints when a value does not fit its field. The golden comparer
// (runtime/golden/compare.h) accepts a run's value within one unit of the
// last digit printed, so a number carries that unit along with its value.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace intgrl::golden {

struct PrintedNumber {
  double value = 0.0;
  // One unit of the last digit printed: 1E-05 for .73576, 1 for 10436.,
  // 1E-06 for 1.2780E-02. Zero for a printed zero (CSMP prints every value
  // that is not exactly zero with 5 significant digits, so a zero asks for
  // zero) and for full-precision values (CSV).
  double unit = 0.0;
  std::string text;         // as printed
  bool comparable = true;   // false for FORTRAN's field overflow, "*****"
};

// The token as a FORTRAN number, or nothing if it is not one. NaN and Inf
// (as intgrl prints them) are numbers, equal only to themselves.
std::optional<PrintedNumber> ReadPrintedNumber(std::string_view token);

}  // namespace intgrl::golden
