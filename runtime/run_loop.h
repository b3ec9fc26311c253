// Internal to runtime/: the step loop of one run.
//
// run.cpp prepares a run (cards, timer, method, tolerances, FINISH) and
// hands it here. The loop walks the run's breakpoints and asks the method
// for steps between them:
//   * the DELT grid: every point for a fixed-step method; for a variable-step
//     method the output points (PRDEL/OUTDEL), plus every DELT point when the
//     DSL/VS DYNAMIC section computes something that changes with time (it
//     runs once per DELT, as it does under a fixed step);
//   * the time events of the model (events.h), landed on exactly;
//   * FINTIM.
// At every breakpoint DYNAMIC (DSL/VS: the statements outside DERIVATIVE)
// runs and the model is evaluated with KEEP = 1; at the output points that
// evaluation is the row. A variable-step method's own accepted points in
// between are evaluated with KEEP = 1 too, without DYNAMIC. FINISH is tested
// at every accepted point.
#pragma once

#include "lang/diagnostic.h"
#include "runtime/events.h"
#include "runtime/integrator.h"
#include "runtime/output.h"
#include "runtime/run.h"

namespace intgrl::runtime {

struct RunSetup {
  const MethodInfo* method = nullptr;
  lang::SourceSpan method_span;  // the METHOD card, for run-time messages
  IntegratorSetup integrator;
  FinishSet* finish = nullptr;
  RunBudget* budget = nullptr;  // the limits of the whole RunListing call
};

// Runs one run from TIME 0 (INITIAL and the initial conditions done) to
// FINTIM or a FINISH condition: Ok, or why it stopped early (reported).
RunStatus RunSteps(ModelState& model, const RunSetup& setup, const RunHeader& header,
              Observer& observer, lang::DiagnosticSink& diags, RunStats& stats);

// Reports the messages blocks raised (AFGEN out of range) and clears them.
void ReportBlockEvents(ModelState& model, lang::DiagnosticSink& diags);
// Reports a model fault (a GO TO loop that did not end).
void ReportFault(const ModelState& model, int run, lang::DiagnosticSink& diags);

}  // namespace intgrl::runtime
