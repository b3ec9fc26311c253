#include "runtime/sweep/sweep_axis.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace intgrl::sweep {
namespace {

bool SplitNameValue(const std::string& text, const std::string& option, const std::string& form,
                    SweepAxis& out, std::string& rest, std::string& error) {
  std::size_t eq = text.find('=');
  out.option = option + " " + text;
  if (eq == std::string::npos || eq == 0) {
    error = option + " wants " + form + ", not '" + text + "'";
    return false;
  }
  out.name.clear();
  for (char c : text.substr(0, eq)) {
    if (c != ' ') out.name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  rest = text.substr(eq + 1);
  return true;
}

bool ParseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(value);
}

}  // namespace

std::vector<double> Linspace(double from, double to, int count) {
  if (count == 1) return {from};
  std::vector<double> values;
  const double n = count - 1;
  for (int i = 0; i < count; ++i) values.push_back((from * (n - i) + to * i) / n);
  values.front() = from;
  values.back() = to;
  return values;
}

bool ParseGrid(const std::string& text, SweepAxis& out, std::string& error, const std::string& option) {
  const std::string form = "NAME=FROM:TO:COUNT";
  std::string rest;
  if (!SplitNameValue(text, option, form, out, rest, error)) return false;
  std::size_t c1 = rest.find(':');
  std::size_t c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  double from = 0, to = 0, count = 0;
  if (c2 == std::string::npos || !ParseNumber(rest.substr(0, c1), from) ||
      !ParseNumber(rest.substr(c1 + 1, c2 - c1 - 1), to) || !ParseNumber(rest.substr(c2 + 1), count)) {
    error = option + " wants " + form + " (three numbers), not '" + text + "'";
    return false;
  }
  if (count < 1 || count != std::floor(count) || count > 1e9) {
    error = option + " " + text + ": COUNT must be a whole number from 1 up";
    return false;
  }
  if (count == 1 && from != to) {
    std::string one = option == "--grid" ? "--list " + out.name + "=" + rest.substr(0, c1)
                                         : "the value " + rest.substr(0, c1) + " alone";
    error = option + " " + text + ": one value cannot include both FROM and TO; use " + one +
            " or a COUNT of 2 or more";
    return false;
  }
  out.kind = SweepAxis::Kind::Grid;
  out.values = Linspace(from, to, static_cast<int>(count));
  return true;
}

bool ParseList(const std::string& text, SweepAxis& out, std::string& error, const std::string& option) {
  const std::string form = "NAME=V1,V2,...";
  std::string rest;
  if (!SplitNameValue(text, option, form, out, rest, error)) return false;
  out.kind = SweepAxis::Kind::List;
  out.values.clear();
  std::size_t begin = 0;
  while (true) {
    std::size_t comma = rest.find(',', begin);
    std::string item = rest.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    double v = 0;
    if (!ParseNumber(item, v)) {
      error = option + " " + text + ": '" + item + "' is not a number (" + form + ")";
      return false;
    }
    out.values.push_back(v);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return true;
}

bool ParseRandom(const std::string& text, SweepAxis& out, std::string& error, const std::string& option) {
  std::string rest;
  if (!SplitNameValue(text, option, "NAME=DIST", out, rest, error)) return false;
  out.kind = SweepAxis::Kind::Random;
  std::string why;
  if (!ParseDistribution(rest, out.distribution, why)) {
    error = option + " " + text + ": " + why;
    return false;
  }
  return true;
}

}  // namespace intgrl::sweep
