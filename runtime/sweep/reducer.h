// The reducers of the metric language: what a metric makes of one value per
// output point of a run, seen one point at a time, in time order, without
// keeping the series.
//
//   max, min          the largest / smallest value
//   mean, rms         the mean and the root mean square over the points
//   final             the value at the last point
//   at(T, e)          e at time T, interpolated linearly between the points
//                     around it; empty if T is outside the points
//   integral          the trapezoid rule over the points
//   argmax, argmin    the time of the first largest / smallest value
//   cross(e, level)   the first time e crosses level, interpolated linearly
//                     between the two points around the crossing; a point
//                     exactly at level counts when the point before was on
//                     one side; empty if e never crosses
//
// A NaN value makes max, min, mean, rms, integral and final NaN (a fault a
// metric should not hide); argmax, argmin and cross skip it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace intgrl::sweep {

enum class ReducerKind { Max, Min, Mean, Rms, Final, At, Integral, Argmax, Argmin, Cross };

struct ReducerInfo {
  ReducerKind kind;
  const char* name;        // as the user types it, lower case
  int expression_argument; // which argument is the expression (0 or 1)
  int arguments;           // 1 or 2
  const char* form;        // "at(T, e)"
};

// nullptr for a name that is no reducer (any case).
const ReducerInfo* FindReducer(const std::string& name);
std::vector<std::string> ReducerNames();

class Reducer {
 public:
  virtual ~Reducer() = default;
  virtual void Add(double time, double value) = 0;
  // The metric's value; empty when there is none (no points, never crossed).
  virtual std::optional<double> Result() const = 0;
};

// `constant` is at's T or cross's level; unused by the others.
std::unique_ptr<Reducer> MakeReducer(ReducerKind kind, double constant = 0.0);

}  // namespace intgrl::sweep
