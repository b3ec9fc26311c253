// WRITE and PRINT output in gfortran's layout (fortran_write.h). Every
// layout here was checked against gfortran 12 on small programs (the
// expected strings in tests/unit/fst_write_test.cpp are its output). The
// digits come from printf, which rounds the binary value correctly and a
// tie to even, as gfortran does.
#include "runtime/run/fortran_write.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "lang/fst/format_layout.h"

namespace intgrl::runtime {
namespace {

using lang::fst::Edit;
using lang::fst::OutputOp;
using lang::fst::ValueType;

std::string Stars(int width) { return std::string(static_cast<std::size_t>(std::max(width, 0)), '*'); }

std::string RightJustify(const std::string& s, int width) {
  const auto w = static_cast<std::size_t>(std::max(width, 0));
  if (s.size() > w) return Stars(width);
  return std::string(w - s.size(), ' ') + s;
}

// Infinity and NaN as gfortran writes them: Infinity, or Inf where that
// does not fit, or asterisks.
std::string NonFinite(double x, int width) {
  if (std::isnan(x)) return RightJustify("NaN", width);
  const std::string sign = x < 0 ? "-" : "";
  if (sign.size() + 8 <= static_cast<std::size_t>(std::max(width, 0))) return RightJustify(sign + "Infinity", width);
  return RightJustify(sign + "Inf", width);
}

std::string Printf(const char* format, int precision, double x) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, precision, x);
  return buf;
}

// The decimal exponent of |x| rounded to `digits` significant digits.
int RoundedExponent(double x, int digits) {
  std::string e = Printf("%.*e", std::max(digits - 1, 0), std::fabs(x));
  return std::atoi(std::strchr(e.c_str(), 'e') + 1);
}

double Single(double x) { return static_cast<double>(static_cast<float>(x)); }

// A CHARACTER value's length is at most a WRITE's values.
constexpr std::size_t kMaxCharacters = 250;

// `v` as a count in 0..limit (NaN: 0).
std::size_t Count(double v, std::size_t limit) {
  return v > 0.0 ? static_cast<std::size_t>(std::min(v, static_cast<double>(limit))) : 0;
}

// The byte of character code `v`: FORTRAN's CHAR(I) of I outside 0-255 is
// undefined; here it is taken modulo 256 (a NaN is '?').
char CodeChar(double v) {
  if (!(std::fabs(v) < 2147483648.0)) return '?';
  return static_cast<char>(static_cast<unsigned char>(static_cast<long>(v) & 0xFF));
}

// Where each value of the statement starts in `values`: a CHARACTER value
// takes its length L, the length written, then L codes
// (lang/fst/output_statement.h).
std::vector<std::size_t> ValueStarts(const lang::fst::OutputStatement& statement, const std::vector<double>& values) {
  std::vector<bool> character;
  for (const OutputOp& op : statement.ops) {
    if (op.kind != OutputOp::Kind::Value) continue;
    if (op.value >= character.size()) character.resize(op.value + 1, false);
    if (op.type == ValueType::Character) character[op.value] = true;
  }
  std::vector<std::size_t> starts;
  std::size_t at = 0;
  for (bool c : character) {
    starts.push_back(at);
    at += c && at < values.size() ? 2 + Count(values[at], kMaxCharacters) : 1;
  }
  return starts;
}

// The characters of the CHARACTER value that starts at `start`.
std::string Characters(const std::vector<double>& values, std::size_t start) {
  if (start + 1 >= values.size()) return "";
  const std::size_t length = Count(values[start], kMaxCharacters);
  const std::size_t written = Count(values[start + 1], length);
  std::string out;
  for (std::size_t k = 0; k < written && start + 2 + k < values.size(); ++k) out += CodeChar(values[start + 2 + k]);
  return out;
}

}  // namespace

std::string EditI(double v, int width, int min_digits) {
  if (!std::isfinite(v) || std::fabs(v) >= 9.2e18) return Stars(width);
  const long long n = static_cast<long long>(std::trunc(v));
  if (min_digits == 0 && n == 0) return std::string(static_cast<std::size_t>(std::max(width, 0)), ' ');
  std::string digits = std::to_string(n < 0 ? -n : n);
  if (min_digits > static_cast<int>(digits.size())) {
    digits = std::string(static_cast<std::size_t>(min_digits) - digits.size(), '0') + digits;
  }
  return RightJustify((n < 0 ? "-" : "") + digits, width);
}

std::string EditF(double x, int width, int decimals) {
  if (!std::isfinite(x)) return NonFinite(x, width);
  std::string s = Printf("%#.*f", decimals, x);
  // The zero before the point is optional: gfortran leaves it out where
  // the field would not hold it (F4.3 of 0.5 is .500).
  if (static_cast<int>(s.size()) > width) {
    if (s.starts_with("0.")) s.erase(0, 1);
    else if (s.starts_with("-0.")) s.erase(1, 1);
  }
  return RightJustify(s, width);
}

std::string EditE(double x, int width, int digits, char letter, int scale) {
  if (!std::isfinite(x)) return NonFinite(x, width);
  // 0.d1d2...dd times 10**exponent; with 1P, d1.d2...d(d+1) times
  // 10**(exponent - 1): one more significant digit.
  const int significant = std::max(digits, 0) + scale;
  std::string mantissa(static_cast<std::size_t>(significant), '0');
  int exponent = 0;
  if (x != 0.0) {
    std::string e = Printf("%.*e", std::max(significant - 1, 0), std::fabs(x));
    std::string all;
    for (char c : e.substr(0, e.find('e'))) {
      if (c != '.') all += c;
    }
    mantissa = all.substr(0, static_cast<std::size_t>(significant));
    exponent = std::atoi(e.c_str() + e.find('e') + 1) + 1 - scale;
  }
  char exp[16];
  const int magnitude = std::abs(exponent);
  if (magnitude <= 99) {
    std::snprintf(exp, sizeof exp, "%c%c%02d", letter, exponent < 0 ? '-' : '+', magnitude);
  } else if (magnitude <= 999) {
    std::snprintf(exp, sizeof exp, "%c%03d", exponent < 0 ? '-' : '+', magnitude);
  } else {
    return Stars(width);
  }
  const std::string digits_written = scale == 0 ? "0." + mantissa : mantissa.substr(0, 1) + "." + mantissa.substr(1);
  std::string s = std::string(std::signbit(x) ? "-" : "") + digits_written + exp;
  if (static_cast<int>(s.size()) > width) {
    if (s.starts_with("0.")) s.erase(0, 1);
    else if (s.starts_with("-0.")) s.erase(1, 1);
  }
  return RightJustify(s, width);
}

std::string EditG(double x, int width, int digits, int scale) {
  if (!std::isfinite(x)) return NonFinite(x, width);
  // F editing when 0.1 <= |x| < 10**d after rounding to d digits (and for
  // zero), with the four blanks an exponent would take; E editing otherwise.
  int exponent = x == 0.0 ? 0 : RoundedExponent(x, digits);
  if (x == 0.0 || (exponent >= -1 && exponent < digits)) {
    int decimals = x == 0.0 ? digits - 1 : digits - 1 - exponent;
    std::string f = EditF(x, width - 4, std::max(decimals, 0));
    if (f.find('*') != std::string::npos) return Stars(width);
    return f + "    ";
  }
  return EditE(x, width, digits, 'E', scale);
}

std::string ListReal(double x) {
  // gfortran's list-directed REAL(4): 16 columns, nine significant digits.
  const double f = Single(x);
  if (!std::isfinite(f)) return NonFinite(f, 16);
  int exponent = f == 0.0 ? 0 : RoundedExponent(f, 9);
  if (f == 0.0 || (exponent >= -1 && exponent < 9)) {
    return Printf("%#12.*f", f == 0.0 ? 8 : 8 - exponent, f) + "    ";
  }
  return Printf("%16.*E", 8, f);
}

std::string ListInteger(double v) { return EditI(v, 11, -1); }

std::string RenderOutputStatement(const lang::fst::OutputStatement& statement, const std::vector<double>& values) {
  std::string out;
  const std::vector<std::size_t> starts = ValueStarts(statement, values);
  int skip = 0;  // nX blanks not yet written: only if something follows in the record
  auto put = [&](const std::string& s) {
    out.append(static_cast<std::size_t>(skip), ' ');
    skip = 0;
    out += s;
  };
  for (const OutputOp& op : statement.ops) {
    switch (op.kind) {
      case OutputOp::Kind::Text: put(op.text); break;
      case OutputOp::Kind::Skip: skip += op.width; break;
      case OutputOp::Kind::NewRecord:
        skip = 0;
        out += '\n';
        break;
      case OutputOp::Kind::Value: {
        const std::size_t start = op.value < starts.size() ? starts[op.value] : values.size();
        if (op.type == ValueType::Character) {
          put(lang::fst::EditA(Characters(values, start), op.edit == Edit::A ? op.width : 0));
          break;
        }
        const double v = start < values.size() ? values[start] : 0.0;
        if (op.type == ValueType::Logical) {
          put(op.edit == Edit::List ? (v != 0.0 ? "T" : "F") : RightJustify(v != 0.0 ? "T" : "F", op.width));
          break;
        }
        const double x = op.type == ValueType::Real ? Single(v) : v;
        switch (op.edit) {
          case Edit::List: put(op.type == ValueType::Integer ? ListInteger(v) : ListReal(v)); break;
          case Edit::I: put(EditI(x, op.width, op.digits)); break;
          case Edit::F: put(EditF(x, op.width, op.digits)); break;
          case Edit::E: put(EditE(x, op.width, op.digits, 'E')); break;
          case Edit::D: put(EditE(x, op.width, op.digits, 'D')); break;
          case Edit::G: put(EditG(x, op.width, op.digits)); break;
          case Edit::A: break;  // CHARACTER values only (above)
        }
        break;
      }
    }
  }
  return out + '\n';
}

}  // namespace intgrl::runtime
