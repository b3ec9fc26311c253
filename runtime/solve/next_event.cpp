// The next time event, remembered between steps (next_event.h).
#include "runtime/solve/next_event.h"

#include "runtime/solve/events.h"

namespace intgrl::runtime {

NextEventCache::NextEventCache(const Program& program) : program_(program) {
  constexpr std::uint32_t kNone = Program::TimeEvent::kNone;
  for (const Program::TimeEvent& e : program.time_events) {
    repeats_ = repeats_ || e.period != kNone;
    for (std::uint32_t slot : {e.time, e.base, e.active}) {
      if (slot != kNone) read_.push_back(slot);
    }
  }
  values_.resize(read_.size());
}

double NextEventCache::Search(const double* slots, double t, double tolerance, double after) {
  next_ = NextEventTime(program_, slots, t, tolerance);
  after_ = after;
  for (std::size_t i = 0; i < read_.size(); ++i) values_[i] = slots[read_[i]];
  valid_ = !repeats_;
  return next_;
}

}  // namespace intgrl::runtime
