// Time events and FINISH conditions: the discontinuities a run must land on
// and the conditions that end it.
//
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
//
// FINISH name=limit (csmp-language.md 5.2): at the first test (TIME 0) the
// side of the limit the variable is on is noted; the run stops as soon as
// the variable reaches the limit or crosses it from that side. The crossing
// is located in time: by CVODE's root finding, or for the other methods by a
// bracketed search on the step's cubic Hermite interpolant.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/sema.h"
#include "runtime/solve/integrator.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

// ---- static time events (used by the compiler) ----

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

// The next event time after t (beyond the merge tolerance), or +infinity.
double NextEventTime(const Program& program, const double* slots, double t, double tolerance);
// An event time within the merge tolerance of t, or NaN.
double EventTimeAt(const Program& program, const double* slots, double t, double tolerance);

// ---- FINISH ----

struct FinishCondition {
  std::string text;          // "X=5.0", for the message
  lang::SourceSpan span;     // the condition on its FINISH card
  std::uint32_t variable = 0;
  std::uint32_t limit_slot = UINT32_MAX;  // when the limit is a variable
  double limit = 0.0;
  int side = 0;  // sign of variable - limit at the first test
};

class FinishSet : public RootFunctions {
 public:
  // Reads the FINISH cards in force (a later condition on the same variable
  // replaces an earlier one). Reports unknown names and more than 10
  // conditions (message 123); false if the run cannot start.
  bool Read(const std::vector<const lang::RunDeck*>& decks, const Program& program,
            lang::DiagnosticSink& diags);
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
