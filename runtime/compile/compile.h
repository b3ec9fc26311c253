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
};

Program Compile(const lang::CheckedModel& model, lang::DiagnosticSink& diags,
                const CompileOptions& options = {});

}  // namespace intgrl::runtime
