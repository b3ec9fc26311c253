// The intrinsic functions: FORTRAN library functions and the memoryless CSMP
// switching and logic blocks. Definitions follow csmp-language.md section 7;
// where a case at exactly zero is uncertain the chosen reading is noted.
#include <array>
#include <cmath>

#include "stdlib/functions.h"

namespace intgrl::stdlib {
namespace {

double Abs(const double* a, int) { return std::fabs(a[0]); }
double Sqrt(const double* a, int) { return std::sqrt(a[0]); }
double Exp(const double* a, int) { return std::exp(a[0]); }
double Log(const double* a, int) { return std::log(a[0]); }
double Log10(const double* a, int) { return std::log10(a[0]); }
double Sin(const double* a, int) { return std::sin(a[0]); }
double Cos(const double* a, int) { return std::cos(a[0]); }
double Tan(const double* a, int) { return std::tan(a[0]); }
double Cotan(const double* a, int) { return 1.0 / std::tan(a[0]); }
double Atan(const double* a, int) { return std::atan(a[0]); }
double Asin(const double* a, int) { return std::asin(a[0]); }
double Acos(const double* a, int) { return std::acos(a[0]); }
double Sinh(const double* a, int) { return std::sinh(a[0]); }
double Cosh(const double* a, int) { return std::cosh(a[0]); }
double Tanh(const double* a, int) { return std::tanh(a[0]); }
double Erf(const double* a, int) { return std::erf(a[0]); }
double Erfc(const double* a, int) { return std::erfc(a[0]); }
double Gamma(const double* a, int) { return std::tgamma(a[0]); }
double Lgamma(const double* a, int) { return std::lgamma(a[0]); }
double Aint(const double* a, int) { return std::trunc(a[0]); }
double Anint(const double* a, int) { return std::round(a[0]); }
double Identity(const double* a, int) { return a[0]; }
double Atan2(const double* a, int) { return std::atan2(a[0], a[1]); }
// FORTRAN MOD: X1 - INT(X1/X2)*X2, the sign of X1 (std::fmod agrees).
double Mod(const double* a, int) { return std::fmod(a[0], a[1]); }
// FORTRAN SIGN: a zero second argument counts as positive.
double Sign(const double* a, int) { return a[1] >= 0.0 ? std::fabs(a[0]) : -std::fabs(a[0]); }
double Dim(const double* a, int) { return a[0] > a[1] ? a[0] - a[1] : 0.0; }

double Max(const double* a, int n) {
  double m = a[0];
  for (int i = 1; i < n; ++i) m = a[i] > m ? a[i] : m;
  return m;
}

double Min(const double* a, int n) {
  double m = a[0];
  for (int i = 1; i < n; ++i) m = a[i] < m ? a[i] : m;
  return m;
}

// MAX1 / MIN1: REAL arguments, an INTEGER result, INT(AMAX1(...)) and
// INT(AMIN1(...)). The result must be a whole number: the compiler treats it
// as an integer (integer division, FIXED stores without truncation).
double Max1(const double* a, int n) { return std::trunc(Max(a, n)); }
double Min1(const double* a, int n) { return std::trunc(Min(a, n)); }

double Limit(const double* a, int) { return a[2] < a[0] ? a[0] : (a[2] > a[1] ? a[1] : a[2]); }
double Fcnsw(const double* a, int) { return a[0] < 0.0 ? a[1] : (a[0] == 0.0 ? a[2] : a[3]); }
// INSW at X1 = 0 gives X3 (GD-PORT: "less than vs greater than or equal to zero").
double Insw(const double* a, int) { return a[0] < 0.0 ? a[1] : a[2]; }
// FST's TTUTIL library (the FST 2.0 manual, appendix of standard functions).
double Notnul(const double* a, int) { return a[0] != 0.0 ? a[0] : 1.0; }
double Reaand(const double* a, int) { return a[0] > 0.0 && a[1] > 0.0 ? 1.0 : 0.0; }
double Reanor(const double* a, int) { return a[0] <= 0.0 && a[1] <= 0.0 ? 1.0 : 0.0; }
// COMPAR at X1 = X2 gives 1 (recollection of the manual; csmp-language.md 11.9).
double Compar(const double* a, int) { return a[0] < a[1] ? 0.0 : 1.0; }
double Deadsp(const double* a, int) {
  if (a[2] > a[1]) return a[2] - a[1];
  if (a[2] < a[0]) return a[2] - a[0];
  return 0.0;
}
// Y = kP for (k-1/2)P < X <= (k+1/2)P: round half toward minus infinity.
double Qntzr(const double* a, int) { return a[0] * std::ceil(a[1] / a[0] - 0.5); }
double Truth(bool b) { return b ? 1.0 : 0.0; }
double And(const double* a, int) { return Truth(a[0] > 0.0 && a[1] > 0.0); }
double Ior(const double* a, int) { return Truth(a[0] > 0.0 || a[1] > 0.0); }
double Not(const double* a, int) { return Truth(a[0] <= 0.0); }
double Eor(const double* a, int) { return Truth((a[0] > 0.0) != (a[1] > 0.0)); }
double Nand(const double* a, int) { return Truth(!(a[0] > 0.0 && a[1] > 0.0)); }
double Nor(const double* a, int) { return Truth(a[0] <= 0.0 && a[1] <= 0.0); }
double Equiv(const double* a, int) { return Truth((a[0] > 0.0) == (a[1] > 0.0)); }

// Signal sources: the last argument is TIME.
double Step(const double* a, int) { return a[1] < a[0] ? 0.0 : 1.0; }
double Ramp(const double* a, int) { return a[1] < a[0] ? 0.0 : a[1] - a[0]; }
double Sine(const double* a, int) { return a[3] < a[0] ? 0.0 : std::sin(a[1] * (a[3] - a[0]) + a[2]); }

constexpr Intrinsic kIntrinsics[] = {
#define FN(name, lo, hi, type, impl, doc) {#name, lo, hi, ResultType::type, impl, doc, false},
#define TFN(name, lo, hi, type, impl, doc) {#name, lo, hi, ResultType::type, impl, doc, true},
#include "stdlib/functions.def"
#undef TFN
#undef FN
};

}  // namespace

const Intrinsic* FindIntrinsic(std::string_view name) {
  for (const Intrinsic& f : kIntrinsics) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::span<const Intrinsic> AllIntrinsics() { return kIntrinsics; }

double PowInteger(double base, long long exponent) {
  bool invert = exponent < 0;
  unsigned long long n = invert ? 0ULL - static_cast<unsigned long long>(exponent)
                                : static_cast<unsigned long long>(exponent);
  double result = 1.0;
  double factor = base;
  // Binary powering; for N <= 3 this is the plain product FORTRAN compiles.
  while (n != 0) {
    if (n & 1ULL) result *= factor;
    n >>= 1;
    if (n != 0) factor *= factor;
  }
  return invert ? 1.0 / result : result;
}

}  // namespace intgrl::stdlib
