// The compiler: sorted CheckedModel -> Program.
//
// Lays out the slot array (states, derivatives, system variables, model
// variables, constants, temporaries), folds constant subexpressions with
// FORTRAN's integer rules, and emits one instruction stream per phase with a
// line table back to the source statements.
#pragma once

#include "lang/diagnostic.h"
#include "lang/sema.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

struct CompileOptions {
  // --ibm-float: every REAL arithmetic result, function value, block output
  // and constant is truncated to an S/360 short float (ibm_float.h), as
  // CSMP III's REAL*4 arithmetic did. The code is then left unoptimized:
  // the superinstructions would skip the truncation between their parts.
  bool hex_float = false;
  // Whether IMPULS's impulse times are time events the run lands on
  // (StepControl::impuls_times_are_events, runtime/solve/step_control.h).
  bool impuls_times_are_events = false;
  // --float32: the same with IEEE single rounding (FST's REAL on a PC).
  bool float32 = false;
  // Time events (IF (TIME.GT.T0), STEP, ...): steps land on them. FST has
  // none: its drivers step on their own grid, so an FST model is compiled
  // without them (an event at a step point would add an evaluation there,
  // and a subroutine that counts its calls would see it).
  bool time_events = true;
};

Program Compile(const lang::CheckedModel& model, lang::DiagnosticSink& diags,
                const CompileOptions& options = {});

}  // namespace intgrl::runtime
