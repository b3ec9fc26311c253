// Trim: the values of free data names that make target expressions zero.
//
// An operating point is often asked for as conditions rather than values:
// the INCON that puts the gimbal at rest, the PARAM that makes a steady
// error vanish. With the free names p (PARAM, CONST or INCON) and the
// targets r(p) (expressions compiled into the model as probes,
// lang/probe_parser.h), evaluated at the initial point of the first run
// (after INITIAL and the initial conditions, operating_point.h), trim solves
// r(p) = 0 by Newton's method with Eigen:
//   J = dr/dp by central differences (difference_jacobian.h);
//   the step d solves J d = -r (full-pivoting LU);
//   damped: the step is halved (down to 1/1024 of it) until |r| falls by at
//   least 1e-4 of the fraction of the step taken (Armijo's rule), which
//   keeps a bad first guess from throwing the iteration away.
// Converged when every |r_i| <= 1e-14 * max(1, |r_i(p0)|); or, since
// rounding in the model can keep r from getting that small, when every
// |r_i| <= 1e-8 * max(1, |r_i(p0)|) and the last step moved no p_j by more
// than 1e-12 * max(1, |p_j|) or no damped step reduces |r| any more.
// Otherwise E1093 says why: the Jacobian is singular (which free name the
// targets do not change with), no damped step reduces |r| (a minimum of |r|
// that is not a zero), the model cannot be evaluated, or 50 iterations were
// not enough.
#pragma once

#include <string>
#include <vector>

#include "runtime/analysis/operating_point.h"

namespace intgrl::analysis {

constexpr int kTrimMaxIterations = 50;

struct TrimRequest {
  std::vector<std::string> free;     // data names, checked by the caller (names.h)
  std::vector<std::string> targets;  // the target texts as typed, for messages
  // Target k is probe k minus values[k] (EXPR=VALUE); empty: all 0.
  std::vector<double> values;
};

struct TrimResult {
  std::vector<double> start;      // the free names' values in the listing
  std::vector<double> values;     // ... that make the targets zero
  std::vector<double> residuals;  // the targets' values there
  int iterations = 0;
  OperatingPoint point;           // the initial point with the trimmed values
};

// `in` must have been loaded with the targets as its probes (Options::probes),
// as many as there are free names.
bool Trim(const Interpreter& in, const TrimRequest& request, TrimResult& result, lang::DiagnosticSink& diags);

}  // namespace intgrl::analysis
