// The compiler: sorted CheckedModel -> Program.
//
// Lays out the slot array (states, derivatives, system variables, model
// variables, constants, temporaries), folds constant subexpressions with
// FORTRAN's integer rules, and emits one instruction stream per phase with a
// line table back to the source statements.
#pragma once

#include "lang/diagnostic.h"
#include "lang/sema.h"
#include "runtime/program.h"

namespace intgrl::runtime {

Program Compile(const lang::CheckedModel& model, lang::DiagnosticSink& diags);

}  // namespace intgrl::runtime
