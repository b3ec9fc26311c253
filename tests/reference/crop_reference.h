// crop_reference.h: what the hand-written FST crop models (sucros1_reference.h,
// maize_reference.h) share: FST's functions, written from their definitions
// in ../shared/fst-reference/README.md and FST's manual as a modeller reads
// them, and the rows of values the models produce. Like the models, this does
// not use intgrl.
//
// Both models follow FST's EUDRIV driver: at each time point every rate is
// computed from the states (and the day's weather), the point is recorded
// and the FINISH conditions tested, then every state advances by DELT times
// its rate. Expressions keep the listing's written order and association,
// so that intgrl (double precision, the default) should agree to rounding.

#ifndef INTGRL_TESTS_REFERENCE_CROP_REFERENCE_H_
#define INTGRL_TESTS_REFERENCE_CROP_REFERENCE_H_

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace intgrl::reference {

// A FUNCTION table, (x, y) pairs in increasing x.
using Table = std::vector<std::pair<double, double>>;

// Linear interpolation; outside the table the end value (FST warns then).
inline double Afgen(const Table& t, double x) {
  if (x <= t.front().first) return t.front().second;
  if (x >= t.back().first) return t.back().second;
  std::size_t i = 1;
  while (t[i].first < x) ++i;
  const auto& [x0, y0] = t[i - 1];
  const auto& [x1, y1] = t[i];
  return y0 + (x - x0) / (x1 - x0) * (y1 - y0);
}

// INSW(X, A, B): A when X < 0, else B.
inline double Insw(double x, double a, double b) { return x < 0.0 ? a : b; }

// NOTNUL(X): X, or 1 when X is 0 (a safe divisor).
inline double Notnul(double x) { return x != 0.0 ? x : 1.0; }

// LIMIT(L, H, X): X clamped to [L, H].
inline double Limit(double lo, double hi, double x) { return std::min(std::max(x, lo), hi); }

// The values of one time point, by the listing's (upper-case) names.
struct CropRow {
  double time = 0.0;
  std::map<std::string, double> values;
};

}  // namespace intgrl::reference

#endif  // INTGRL_TESTS_REFERENCE_CROP_REFERENCE_H_
