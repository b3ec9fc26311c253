// Numbers in the style of CSMP III V1M3 printouts (csmp-language.md 6.1).
#pragma once

#include <string>

namespace intgrl::runtime {

// `digits` significant digits; fixed notation without a leading zero when
// 0.1 <= |v| < 10^digits (.48771, 1.9025, 10.000, 10000.), otherwise one digit,
// a point, digits-1 decimals and an exponent (2.1614E-02). Zero is ".0".
std::string FormatCsmp(double v, int digits = 5);

// FORTRAN's 1PEw.d without the field width: one digit, a point, `decimals`
// decimals and an exponent (1.5625E-02), a value exactly halfway rounded
// away from zero as FORTRAN does (fmt alone would round it to even).
std::string FormatFortranE(double v, int decimals);

// Shortest text that reads back as the same double (for CSV and JSON).
std::string FormatRoundTrip(double v);

}  // namespace intgrl::runtime
