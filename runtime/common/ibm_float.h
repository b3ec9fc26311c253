// IBM System/360 short hexadecimal floating point, emulated in doubles.
//
// `intgrl run --ibm-float` makes a run compute as CSMP III did on a
// System/360, so that old printouts can be matched digit for digit
// (csmp-language.md 10.2): a REAL is a 24-bit fraction f in [1/16, 1) times
// 16^e, and every arithmetic result and every stored REAL is truncated
// toward zero to that form. The values stay doubles; only their low bits are
// cleared. IEEE double remains the default.
#pragma once

namespace intgrl::runtime {

// v truncated toward zero to the nearest S/360 short float: 24 fraction
// bits after the leading hexadecimal digit, so 21 to 24 significant bits
// depending on that digit. Zero, infinities and NaN are returned as they
// are. The S/360 exponent range is kept: a value below 16^-65 becomes
// zero (exponent underflow, which FORTRAN sets to zero) and one of 16^63 or
// more becomes infinite (exponent overflow), for the run's non-finite check
// to report.
double HexFloatTruncate(double v);

// --float32: x rounded to the nearest IEEE single (FST's REAL on the PCs it
// runs on), returned as a double.
inline double Ieee32Round(double x) { return static_cast<double>(static_cast<float>(x)); }

}  // namespace intgrl::runtime
