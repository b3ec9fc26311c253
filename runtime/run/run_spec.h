// The checked specification of one run: everything the run loop needs, read
// from the cards in force when the listing is loaded, so that `intgrl check`
// refuses exactly what `intgrl run` refuses, and so that a run needs nothing
// of the AST.
//
// One RunSpec per planned run (run_plan.h): a deck's run, or one member of
// its family. A spec is immutable once made; overrides (--set, --method)
// make a changed copy (run_overrides.h) without recompiling the model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/source.h"
#include "runtime/run/observer.h"
#include "runtime/run/timer.h"
#include "runtime/solve/events.h"
#include "runtime/solve/integrator.h"
#include "stdlib/functions.h"

namespace intgrl::runtime {

// RELERR and ABSERR: --set names for the error bounds of every integrator.
inline constexpr const char* kErrorBoundNames[2] = {"RELERR", "ABSERR"};
inline bool IsErrorBoundName(const std::string& name) {
  return name == kErrorBoundNames[0] || name == kErrorBoundNames[1];
}

// A value a run stores in a slot before INITIAL.
struct SlotValue {
  std::uint32_t slot = 0;
  double value = 0.0;
};

struct RunSpec {
  // Which run.
  std::size_t deck = 0;         // the listing's deck (cards up to its END or CONTINUE)
  bool continues = false;       // goes on from where the run before stopped
  std::string family_name;      // a family member: the variable with the list ...
  double family_value = 0.0;    // ... and its value in this run
  std::size_t family_member = 0;  // which of the family's values (0: the first)
  lang::SourceSpan family_span;   // the family's item on its data card
  bool family_set = false;        // --set gave the family variable one value: its only run
  lang::SourceSpan end_span;    // the END or CONTINUE card: messages about defaults point here
  std::string title;

  // The method and its settings.
  const MethodInfo* method = nullptr;
  std::string method_name;
  lang::SourceSpan method_span;  // the METHOD card, or end_span for the default
  TimerValues timer;             // as given: cards, PRINT/SAVE intervals, then overrides
  double start_time = 0.0;       // TIME where a run that continues none starts: 0 (FST: STTIME)
  TimerPlan plan;                // after defaults and adjustments (a CONTINUE run: planned when it starts)
  Tolerances tolerances;         // RELERR and ABSERR per state
  std::vector<FinishCondition> finish;
  std::vector<stdlib::Table> tables;  // the FUNCTION tables in force, in Program::table_names order

  // Stored before INITIAL, in order: the deck's data cards (the first member
  // of a family only: later members keep what the runs before left), the
  // family's value, the --set values.
  std::vector<SlotValue> data;

  // The PRINT names in card order, and every PRINT, SAVE and OUTPUT name.
  std::vector<OutputVariable> print;
  std::vector<OutputVariable> all;
};

}  // namespace intgrl::runtime
