// Reading FORTRAN output numbers (runtime/golden/printed_number.h).
#include "runtime/golden/printed_number.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace intgrl::golden {
namespace {

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Consumes digits from text[at]; returns how many.
int Digits(std::string_view text, std::size_t& at) {
  std::size_t start = at;
  while (at < text.size() && IsDigit(text[at])) ++at;
  return static_cast<int>(at - start);
}

// NaN, Inf and -Inf, as FormatCsmp writes a value that is not finite.
std::optional<PrintedNumber> ReadNotFinite(std::string_view token) {
  PrintedNumber n;
  n.text = std::string(token);
  if (token == "NaN" || token == "nan") {
    n.value = std::numeric_limits<double>::quiet_NaN();
  } else if (token == "Inf" || token == "+Inf" || token == "inf") {
    n.value = INFINITY;
  } else if (token == "-Inf" || token == "-inf") {
    n.value = -INFINITY;
  } else {
    return std::nullopt;
  }
  return n;
}

// A field FORTRAN filled with asterisks: the value did not fit.
bool IsOverflowField(std::string_view token) {
  if (token.size() < 2) return false;
  for (char c : token) {
    if (c != '*') return false;
  }
  return true;
}

}  // namespace

std::optional<PrintedNumber> ReadPrintedNumber(std::string_view token) {
  if (IsOverflowField(token)) return PrintedNumber{0.0, 0.0, std::string(token), false};
  if (auto n = ReadNotFinite(token)) return n;
  std::size_t at = 0;
  if (at < token.size() && (token[at] == '+' || token[at] == '-')) ++at;
  int integer_digits = Digits(token, at);
  int decimals = 0;
  if (at < token.size() && token[at] == '.') {
    ++at;
    decimals = Digits(token, at);
  }
  if (integer_digits + decimals == 0) return std::nullopt;
  std::string mantissa(token.substr(0, at));
  int exponent = 0;
  if (at < token.size()) {
    // E, D (double precision) or Q, or FORTRAN's bare sign when the exponent
    // needs three digits (1.2345-100).
    char c = static_cast<char>(std::toupper(static_cast<unsigned char>(token[at])));
    if (c == 'E' || c == 'D' || c == 'Q') ++at;
    else if (c != '+' && c != '-') return std::nullopt;
    std::size_t sign_at = at;
    if (at < token.size() && (token[at] == '+' || token[at] == '-')) ++at;
    if (Digits(token, at) == 0 || at != token.size()) return std::nullopt;
    exponent = std::atoi(std::string(token.substr(sign_at)).c_str());
  }
  PrintedNumber n;
  n.text = std::string(token);
  n.value = std::strtod((mantissa + "E" + std::to_string(exponent)).c_str(), nullptr);
  n.unit = n.value == 0.0 ? 0.0 : std::pow(10.0, exponent - decimals);
  return n;
}

}  // namespace intgrl::golden
