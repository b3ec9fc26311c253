// Numbers in the style of CSMP III V1M3 printouts (csmp-language.md 6.1).
#pragma once

#include <string>

namespace intgrl::runtime {

// `digits` significant digits; fixed notation without a leading zero when
// 0.1 <= |v| < 10^digits (.48771, 1.9025, 10.000, 10000.), otherwise one digit,
// a point, digits-1 decimals and an exponent (2.1614E-02). Zero is ".0".
std::string FormatCsmp(double v, int digits = 5);

// Shortest text that reads back as the same double (for CSV and JSON).
std::string FormatRoundTrip(double v);

}  // namespace intgrl::runtime
