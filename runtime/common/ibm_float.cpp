// S/360 short hexadecimal truncation (ibm_float.h).
#include "runtime/common/ibm_float.h"

#include <cmath>
#include <limits>

namespace intgrl::runtime {
namespace {

// The S/360 characteristic is 7 bits, excess 64: exponents -64 ... 63.
constexpr int kMinHexExponent = -64;
constexpr int kMaxHexExponent = 63;
constexpr int kFractionBits = 24;

// ceil(p / 4) for any sign of p.
int HexExponentOf(int binary_exponent) {
  return binary_exponent >= 0 ? (binary_exponent + 3) / 4 : -((-binary_exponent) / 4);
}

}  // namespace

double HexFloatTruncate(double v) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  int p = 0;
  double m = std::frexp(std::fabs(v), &p);  // |v| = m * 2^p, m in [1/2, 1)
  int e = HexExponentOf(p);                 // |v| = f * 16^e, f = m * 2^(p - 4e) in [1/16, 1)
  if (e < kMinHexExponent) return std::copysign(0.0, v);
  if (e > kMaxHexExponent) return std::copysign(std::numeric_limits<double>::infinity(), v);
  // f's leading hexadecimal digit has 4e - p leading zero bits; the 24 bits
  // of the fraction keep 24 - (4e - p) bits of m.
  int kept = kFractionBits - (4 * e - p);
  double truncated = std::floor(std::ldexp(m, kept));
  return std::copysign(std::ldexp(truncated, p - kept), v);
}

}  // namespace intgrl::runtime
