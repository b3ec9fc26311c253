// The next time event after a time, for a run loop that asks before every
// step (runtime/run/run_loop.cpp): NextEventTime (events.h), remembered
// while it cannot change.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "runtime/compile/program.h"

namespace intgrl::runtime {

// Where NextEventTime(..., t, tolerance) starts looking: an event counts
// when its time is after this (t and the merge tolerance beyond it).
inline double EventSearchStart(double t, double tolerance) { return t + tolerance * std::max(1.0, std::fabs(t)); }

// NextEventTime of a run's later and later times, searched again only when
// the answer may differ. An event that does not repeat has, after a search
// start `after`, its time if that is later than `after` and none otherwise
// (or none while it is inactive). So while the slots the events read hold
// the same bits as at the last search, a search from a later start that is
// still before the time found gives that time again: every event's time is
// either at or past the time found, so later than the new start, or not
// later than the old start, so not later than the new one. A repeating
// event (IMPULS's train) computes its next time from the search start, with
// rounding, so a model with one is searched every time.
class NextEventCache {
 public:
  explicit NextEventCache(const Program& program);

  // NextEventTime(program, slots, t, tolerance), the same value.
  double Next(const double* slots, double t, double tolerance) {
    const double after = EventSearchStart(t, tolerance);
    if (valid_ && after >= after_ && after < next_ && SameSlots(slots)) return next_;
    return Search(slots, t, tolerance, after);
  }

 private:
  bool SameSlots(const double* slots) const {
    for (std::size_t i = 0; i < read_.size(); ++i) {
      if (std::memcmp(&slots[read_[i]], &values_[i], sizeof(double)) != 0) return false;
    }
    return true;
  }
  double Search(const double* slots, double t, double tolerance, double after);

  const Program& program_;
  bool repeats_ = false;             // a repeating event: search every time
  std::vector<std::uint32_t> read_;  // the slots the events read
  std::vector<double> values_;       // their values at the last search
  bool valid_ = false;
  double after_ = 0.0;  // the last search's start ...
  double next_ = 0.0;   // ... and what it found
};

}  // namespace intgrl::runtime
