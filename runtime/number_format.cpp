// CSMP-style and round-trip number formatting.
#include "runtime/number_format.h"

#include <cmath>

#include <fmt/format.h>

namespace intgrl::runtime {
namespace {

std::string Exponential(double v, int digits) { return fmt::format("{:.{}E}", v, digits - 1); }

// Fixed notation with `digits` significant digits, or "" if rounding carries
// the value out of the fixed range.
std::string Fixed(double v, int digits) {
  double a = std::fabs(v);
  int int_digits = static_cast<int>(std::floor(std::log10(a))) + 1;  // 0 for [0.1, 1)
  int decimals = digits - std::max(int_digits, 0);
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
    s = fmt::format("{:.{}f}", a, decimals - 1);
  }
  if (s.size() > 1 && s[0] == '0' && s[1] == '.') s.erase(0, 1);  // .48771, not 0.48771
  if (s.find('.') == std::string::npos) s += '.';                  // 10000.
  return v < 0 ? "-" + s : s;
}

}  // namespace

std::string FormatCsmp(double v, int digits) {
  if (v == 0.0) return ".0";
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  double a = std::fabs(v);
  if (a >= 0.1 && a < std::pow(10.0, digits)) {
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
