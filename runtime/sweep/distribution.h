// The distributions of --random NAME=DIST: uniform(a,b), normal(m,s),
// lognormal(m,s) (m and s of the logarithm), triangular(a,c,b) (lower,
// mode, upper).
//
// Values are drawn by inverse transform, value = Quantile(u) for a uniform u
// (counter_random.h), so that Latin hypercube sampling is only a choice of
// u: one in each of N equal strata of (0, 1).
#pragma once

#include <string>
#include <vector>

namespace intgrl::sweep {

struct Distribution {
  enum class Kind { Uniform, Normal, Lognormal, Triangular };
  Kind kind = Kind::Uniform;
  std::vector<double> parameters;  // in the order the text gives them

  // The value below which a fraction u of the distribution lies, 0 < u < 1.
  double Quantile(double u) const;
};

// Parses "uniform(0.1,0.3)" etc. (any case, blanks allowed); false, with
// `error` set, if the text is not a distribution or its parameters are not
// valid (b <= a, s <= 0, not a <= c <= b).
bool ParseDistribution(const std::string& text, Distribution& out, std::string& error);

// The standard normal quantile, accurate to a few units in the last place
// (Acklam's rational approximation refined by one Halley step on erfc).
double NormalQuantile(double u);

}  // namespace intgrl::sweep
