// Event times at run time and FINISH conditions: the discontinuities a run
// must land on (found by compile/time_events.h, evaluated into
// Program::time_events) and the conditions that end it.
//
// FINISH name=limit (csmp-language.md 5.2): at the first test (TIME 0) the
// side of the limit the variable is on is noted; the run stops as soon as
// the variable reaches the limit or crosses it from that side. The crossing
// is located in time: by CVODE's root finding, or for the other methods by a
// bracketed search on the step's cubic Hermite interpolant.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lang/source.h"
#include "runtime/solve/integrator.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

// The next event time after t (beyond the merge tolerance), or +infinity.
double NextEventTime(const Program& program, const double* slots, double t, double tolerance);
// An event time within the merge tolerance of t, or NaN.
double EventTimeAt(const Program& program, const double* slots, double t, double tolerance);

// ---- FINISH ----

struct FinishCondition {
  std::string text;          // "X=5.0" or FST's "DVS > 2.", for the message
  bool written = false;      // text is the condition as written, not NAME=limit
  lang::SourceSpan span;     // the condition on its FINISH card
  std::uint32_t variable = 0;
  std::uint32_t limit_slot = UINT32_MAX;  // when the limit is a variable
  double limit = 0.0;
  int side = 0;  // sign of variable - limit at the first test
};

class FinishSet : public RootFunctions {
 public:
  FinishSet() = default;
  // The conditions of the run's specification (run_specs.h ReadFinish).
  explicit FinishSet(std::vector<FinishCondition> conditions) : conditions_(std::move(conditions)) {}
  bool empty() const { return conditions_.empty(); }
  // The first test: notes the sides. Returns the index of a condition
  // already met (the variable exactly at its limit), or -1.
  int Begin(const double* slots);
  // The first condition met at these slots (reached or crossed), or -1.
  int Met(const double* slots) const;
  bool MetAt(int i, const double* slots) const;
  double Value(int i, const double* slots) const;
  const FinishCondition& at(int i) const { return conditions_[i]; }

  int count() const override { return static_cast<int>(conditions_.size()); }
  int direction(int i) const override { return -conditions_[i].side; }
  void Values(const double* slots, double* g) const override;

 private:
  std::vector<FinishCondition> conditions_;
};

// At most this many FINISH conditions (CSMP's limit, message 123).
constexpr int kMaxFinishConditions = 10;

}  // namespace intgrl::runtime
