// Time events: the discontinuities a run must land on, found in the model.

// Time events. A model switches at a time known in advance when it calls
// STEP(P), RAMP(P) or SINE(P1,...) with a delay that does not depend on
// TIME, or compares TIME with such an expression in DYNAMIC or DERIVATIVE
// (the thesis's `IF (TIME.GT.(4.0*TAU1))`), or uses IMPULS(P1,P2) (every P2
// from P1) or PULSE(P,X) (P after each trigger). FindTimeEvents lists those
// expressions; the compiler evaluates them into Program::time_events after
// INITIAL (so PARAM values and INITIAL's results are in force), and a memory
// block may add an event of its own that holds its next switching time. The
// run loop reads the slots before every step and makes every method land on
// every event time exactly; at the event the model is evaluated just after
// it (TIME is the next double up), and stages of the step that ends there
// just before it (EvalWindow).

#pragma once

#include <cstdint>
#include <vector>

#include "lang/sema.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

struct TimeEventSource {
  enum class Kind {
    At,        // at `time`
    Every,     // at `time` and every `period` after it (IMPULS(P1,P2))
    PulseEnd,  // `time` (the width P) after the trigger of the PULSE block in `stmt`
  };
  Kind kind = Kind::At;
  const lang::Expr* time = nullptr;    // independent of TIME
  const lang::Expr* period = nullptr;  // Every
  const lang::Stmt* stmt = nullptr;    // where it stands
};

// PULSE's hidden slots, in order (stdlib/blocks.cpp): on (nonzero while the
// pulse is on), the trigger time, the output.
constexpr std::uint32_t kPulseOnSlot = 0;
constexpr std::uint32_t kPulseTriggerSlot = 1;

// The time events of the DYNAMIC and DERIVATIVE statements; IMPULS's only
// when `impuls` (StepControl::impuls_times_are_events).
std::vector<TimeEventSource> FindTimeEvents(const lang::CheckedModel& model, bool impuls);

// Whether DYNAMIC (the DSL/VS statements outside DERIVATIVE, once per step)
// computes anything that changes during a run: it reads TIME, a state, a
// block, or a variable that DERIVATIVE or DYNAMIC itself changes. If not, a
// variable-step method need not stop at every DELT to run it.
bool StepStartVaries(const Program& program);

}  // namespace intgrl::runtime
