#include "runtime/sweep/distribution.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace intgrl::sweep {
namespace {

struct KindName {
  const char* name;
  Distribution::Kind kind;
  std::size_t parameters;
  const char* form;
};

constexpr KindName kKinds[] = {
    {"UNIFORM", Distribution::Kind::Uniform, 2, "uniform(a,b)"},
    {"NORMAL", Distribution::Kind::Normal, 2, "normal(m,s)"},
    {"LOGNORMAL", Distribution::Kind::Lognormal, 2, "lognormal(m,s)"},
    {"TRIANGULAR", Distribution::Kind::Triangular, 3, "triangular(a,c,b)"},
};

std::string Squeeze(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c != ' ') out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return out;
}

bool ParseNumbers(const std::string& list, std::vector<double>& out) {
  std::size_t begin = 0;
  while (begin <= list.size()) {
    std::size_t comma = list.find(',', begin);
    std::string item = list.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    char* end = nullptr;
    double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) return false;
    out.push_back(v);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return true;
}

std::string CheckParameters(Distribution::Kind kind, const std::vector<double>& p) {
  switch (kind) {
    case Distribution::Kind::Uniform:
      return p[0] < p[1] ? "" : "uniform(a,b) needs a < b";
    case Distribution::Kind::Normal:
    case Distribution::Kind::Lognormal:
      return p[1] > 0 ? "" : "the standard deviation s must be positive";
    case Distribution::Kind::Triangular:
      return p[0] <= p[1] && p[1] <= p[2] && p[0] < p[2] ? "" : "triangular(a,c,b) needs a <= c <= b and a < b";
  }
  return "";
}

}  // namespace

double NormalQuantile(double u) {
  // Acklam's coefficients (relative error 1.15e-9 before refinement).
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double low = 0.02425;
  double x;
  if (u < low) {
    double q = std::sqrt(-2 * std::log(u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (u <= 1 - low) {
    double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    double q = std::sqrt(-2 * std::log(1 - u));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  // One Halley step on Phi(x) - u, Phi from erfc (accurate in both tails).
  double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - u;
  double g = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
  return x - g / (1 + x * g / 2);
}

double Distribution::Quantile(double u) const {
  const std::vector<double>& p = parameters;
  switch (kind) {
    case Kind::Uniform: return p[0] + (p[1] - p[0]) * u;
    case Kind::Normal: return p[0] + p[1] * NormalQuantile(u);
    case Kind::Lognormal: return std::exp(p[0] + p[1] * NormalQuantile(u));
    case Kind::Triangular: {
      double a = p[0], c = p[1], b = p[2];
      double split = (c - a) / (b - a);
      if (u < split) return a + std::sqrt(u * (b - a) * (c - a));
      return b - std::sqrt((1 - u) * (b - a) * (b - c));
    }
  }
  return 0.0;
}

bool ParseDistribution(const std::string& text, Distribution& out, std::string& error) {
  std::string s = Squeeze(text);
  std::size_t open = s.find('(');
  std::string forms = "uniform(a,b), normal(m,s), lognormal(m,s) or triangular(a,c,b)";
  if (open == std::string::npos || s.back() != ')') {
    error = "expected " + forms + ", not '" + text + "'";
    return false;
  }
  std::string name = s.substr(0, open);
  for (const KindName& k : kKinds) {
    if (name != k.name) continue;
    std::vector<double> p;
    if (!ParseNumbers(s.substr(open + 1, s.size() - open - 2), p) || p.size() != k.parameters) {
      error = std::string("expected ") + k.form + " with " + std::to_string(k.parameters) +
              " numbers, not '" + text + "'";
      return false;
    }
    error = CheckParameters(k.kind, p);
    if (!error.empty()) return false;
    out = Distribution{k.kind, p};
    return true;
  }
  error = "unknown distribution '" + s.substr(0, open) + "': expected " + forms;
  return false;
}

}  // namespace intgrl::sweep
