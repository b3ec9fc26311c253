// CSMP-style and round-trip number formatting.
#include "runtime/common/number_format.h"

#include <cmath>

#include <fmt/format.h>

namespace intgrl::runtime {
namespace {

// FORTRAN's formatted output rounds a value that lies exactly halfway away
// from zero: Stenstrom's printouts show 1.28125 as 1.2813 (csmp-language.md
// 6.1), where fmt's exact rounding gives the even 1.2812. A tie is a decimal
// expansion that is 5 and then only zeros past the last printed decimal; the
// 40 digits looked at settle it, because anything past them can only make the
// value larger than the tie, and then rounding up is right too. The magnitude
// is then moved up by one ulp, so that fmt rounds it up.
double AwayFromTie(double a, int decimals, bool exponential) {
  constexpr int kExtra = 40;
  std::string s = exponential ? fmt::format("{:.{}E}", a, decimals + kExtra)
                              : fmt::format("{:.{}f}", a, decimals + kExtra);
  std::size_t point = s.find('.');
  if (point == std::string::npos) return a;
  std::size_t end = exponential ? s.find('E') : s.size();
  std::size_t cut = point + 1 + static_cast<std::size_t>(decimals);
  if (cut >= end || s[cut] != '5') return a;
  for (std::size_t i = cut + 1; i < end; ++i) {
    if (s[i] != '0') return a;
  }
  return std::nextafter(a, HUGE_VAL);
}

std::string Exponential(double v, int digits) { return FormatFortranE(v, digits - 1); }

// Fixed notation with `digits` significant digits, or "" if rounding carries
// the value out of the fixed range.
std::string Fixed(double v, int digits) {
  double a = std::fabs(v);
  int int_digits = static_cast<int>(std::floor(std::log10(a))) + 1;  // 0 for [0.1, 1)
  int decimals = digits - std::max(int_digits, 0);
  a = AwayFromTie(a, decimals, false);
  std::string s = fmt::format("{:.{}f}", a, decimals);
  // 9.99996 rounds to 10.0000: one digit too many; redo with one decimal less.
  std::size_t significant = 0;
  bool leading = true;
  for (char c : s) {
    if (c == '.') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++significant;
  }
  if (significant > static_cast<std::size_t>(digits)) {
    if (decimals == 0) return "";
    s = fmt::format("{:.{}f}", AwayFromTie(a, decimals - 1, false), decimals - 1);
  }
  if (s.size() > 1 && s[0] == '0' && s[1] == '.') s.erase(0, 1);  // .48771, not 0.48771
  if (s.find('.') == std::string::npos) s += '.';                  // 10000.
  return v < 0 ? "-" + s : s;
}

}  // namespace

std::string FormatFortranE(double v, int decimals) {
  if (!std::isfinite(v)) return fmt::format("{:.{}E}", v, decimals);
  double a = AwayFromTie(std::fabs(v), decimals, true);
  return fmt::format("{:.{}E}", std::signbit(v) ? -a : a, decimals);
}

std::string FormatCsmp(double v, int digits) {
  if (v == 0.0) return ".0";
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  double a = std::fabs(v);
  // The fixed range is decided on the rounded value, as FORTRAN's G editing
  // does (F form for 0.1 - 0.5E-(digits+1) <= |v| < 10**digits - 0.5):
  // 0.0999996 prints as .10000, not 1.0000E-01; 99999.6, which rounds to
  // 100000, prints as 1.0000E+05.
  if (a >= 0.1 - 0.5 * std::pow(10.0, -digits - 1) && a < std::pow(10.0, digits)) {
    std::string s = Fixed(v, digits);
    if (!s.empty()) return s;
  }
  return Exponential(v, digits);
}

std::string FormatRoundTrip(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

}  // namespace intgrl::runtime
