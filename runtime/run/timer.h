// The timer: FINTIM, DELT, PRDEL, OUTDEL, DELMIN, DELMAX for one run.
//
// Collects the TIMER/CONTRL cards and the intervals on PRINT and SAVE cards,
// fills in the CSMP defaults and makes the intervals fit each other
// (csmp-language.md section 5.1), and turns them into whole step counts so
// that TIME is always n*DELT and never drifts.
#pragma once

#include <map>
#include <string>

#include "lang/ast.h"
#include "lang/csmp_rules.h"
#include "lang/diagnostic.h"

namespace intgrl::runtime {

struct TimerValues {
  double fintim = 0.0;
  double delt = 0.0;     // 0: not given
  double delmin = 0.0;
  double delmax = 0.0;
  double prdel = 0.0;
  double outdel = 0.0;
  // Where FINTIM, DELT, PRDEL and OUTDEL were given (the item on the TIMER or
  // CONTRL card, or the interval on a PRINT or SAVE card); invalid for a
  // default or a --set value. A message about a value points here.
  lang::SourceSpan fintim_at, delt_at, prdel_at, outdel_at;
};

struct TimerPlan {
  TimerValues values;       // after defaults and adjustment
  double start_time = 0.0;  // TLAST: 0, or where a continued run stopped
  long long steps = 0;      // (FINTIM - TLAST) / DELT
  long long print_every = 0;  // PRDEL / DELT
  long long save_every = 0;   // OUTDEL / DELT
};

// Reads the timer values of one run deck, with command-line overrides
// (FINTIM, DELT, ...) applied last. The TIMER cards and the overrides name
// the timer values by the listing's `names`: after RENAME FINTIM=FTIME the
// value is FTIME, and FINTIM is an ordinary name. Unknown timer names warn
// (message 114).
TimerValues ReadTimer(const std::vector<const lang::RunDeck*>& decks,
                      const std::map<std::string, double>& overrides,
                      const lang::SystemNames& names, lang::DiagnosticSink& diags);

// Sets the timer values `overrides` names (--set FINTIM=2): a value set
// there was given on no card, so messages about it point at no card.
void ApplyTimerOverrides(TimerValues& t, const std::map<std::string, double>& overrides,
                         const lang::SystemNames& names);

// Applies the defaults and adjustments; false (with a diagnostic) if the run
// cannot be made, e.g. FINTIM missing or zero (message 110). Messages point
// at the card that gave the value concerned, else at `where` (the card that
// closes the run's deck). A CONTINUE run
// starts at `tlast`, where the run before stopped; its FINTIM is an absolute
// time, rounded to a whole number of output intervals after tlast. The
// messages call the values by the listing's `names`.
bool PlanTimer(const TimerValues& in, lang::SourceSpan where, TimerPlan& plan,
               lang::DiagnosticSink& diags, const lang::SystemNames& names, double tlast = 0.0);

// Whether `name` is, under the listing's `names`, one of FINTIM, DELT,
// DELMIN, DELMAX, PRDEL and OUTDEL.
bool IsTimerName(const std::string& name, const lang::SystemNames& names);

}  // namespace intgrl::runtime
