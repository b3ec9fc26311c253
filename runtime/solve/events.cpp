// Event times at run time; FINISH conditions.
#include "runtime/solve/events.h"

#include <cmath>
#include <limits>

#include "runtime/solve/next_event.h"

namespace intgrl::runtime {

namespace {

// The first time of event e after `after`, or +infinity.
double NextTimeOf(const Program::TimeEvent& e, const double* slots, double after) {
  constexpr std::uint32_t kNone = Program::TimeEvent::kNone;
  const double inf = std::numeric_limits<double>::infinity();
  if (e.active != kNone && slots[e.active] == 0.0) return inf;
  double first = slots[e.time];
  if (e.base != kNone) first = slots[e.base] + first;
  if (!std::isfinite(first)) return inf;
  if (first > after) return first;
  const double period = e.period != kNone ? slots[e.period] : 0.0;
  if (!(period > 0.0) || !std::isfinite(period)) return inf;
  // first + k*period, computed as IMPULS computes its impulse times.
  double k = std::floor((after - first) / period) + 1.0;
  double next = first + k * period;
  while (!(next > after)) next = first + (k += 1.0) * period;
  return next;
}

}  // namespace

double NextEventTime(const Program& program, const double* slots, double t, double tolerance) {
  double next = std::numeric_limits<double>::infinity();
  const double beyond = EventSearchStart(t, tolerance);
  for (const Program::TimeEvent& e : program.time_events) next = std::min(next, NextTimeOf(e, slots, beyond));
  return next;
}

double EventTimeAt(const Program& program, const double* slots, double t, double tolerance) {
  const double margin = tolerance * std::max(1.0, std::fabs(t));
  double e = NextEventTime(program, slots, t - 2.0 * margin, 0.0);
  return std::fabs(e - t) <= margin ? e : std::numeric_limits<double>::quiet_NaN();
}

// ---- FINISH ----

double FinishSet::Value(int i, const double* slots) const {
  const FinishCondition& c = conditions_[i];
  double limit = c.limit_slot == UINT32_MAX ? c.limit : slots[c.limit_slot];
  return slots[c.variable] - limit;
}

int FinishSet::Begin(const double* slots) {
  int met = -1;
  for (int i = 0; i < count(); ++i) {
    double g = Value(i, slots);
    conditions_[i].side = g > 0.0 ? 1 : (g < 0.0 ? -1 : 0);
    if (conditions_[i].side == 0 && met < 0) met = i;
  }
  return met;
}

bool FinishSet::MetAt(int i, const double* slots) const {
  double g = Value(i, slots);
  int side = conditions_[i].side;
  return g == 0.0 || (side > 0 && g < 0.0) || (side < 0 && g > 0.0);
}

int FinishSet::Met(const double* slots) const {
  for (int i = 0; i < count(); ++i) {
    if (MetAt(i, slots)) return i;
  }
  return -1;
}

void FinishSet::Values(const double* slots, double* g) const {
  for (int i = 0; i < count(); ++i) g[i] = Value(i, slots);
}

}  // namespace intgrl::runtime
