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
#include "runtime/solve/events.h"
#include "runtime/eval/fault_check.h"
#include "runtime/solve/integrator.h"
#include "runtime/run/observer.h"
#include "runtime/run/run.h"

namespace intgrl::runtime {

// Where a run's time grid starts: TIME at its grid point n is
// (base_ticks + n)*DELT + offset. A run from 0 has both zero. A CONTINUE run
// with the same DELT as the run before, which stopped on its grid, goes on
// counting that run's steps, so that it is the same, bit for bit, as one
// longer run; otherwise offset is TLAST (csmp-language.md 5.1 rule 7:
// TIME = n*DELT + TLAST).
struct TimeBase {
  long long base_ticks = 0;
  double offset = 0.0;
};

// Where a run stopped: for the next run if it is a CONTINUE.
struct RunEnd {
  double time = 0.0;
  double delt = 0.0;
  bool on_grid = false;     // at a grid point (FINTIM), not a FINISH crossing
  TimeBase base;            // the run's time base ...
  long long ticks = 0;      // ... and the grid point it stopped at
};

struct RunSetup {
  const MethodInfo* method = nullptr;
  lang::SourceSpan method_span;  // the METHOD card, for run-time messages
  IntegratorSetup integrator;
  FinishSet* finish = nullptr;
  RunBudget* budget = nullptr;  // the limits of the whole RunListing call
  FaultCheck* faults = nullptr;  // the run's fault scan, shared with its TERMINAL
  TimeBase time_base;
  RunEnd* end = nullptr;  // if given, set to where the run stopped
  // CSMP III: one more evaluation (KEEP = 0) after each output row, for
  // the next step's first stage (run_loop.cpp, EvaluateAfterOutput).
  bool output_evaluation = false;
  // FST: FINISH stops at the first step point that meets it, not at the
  // crossing located inside the step.
  bool finish_at_steps = false;
};

// Runs one run from its start time (TIME 0 with INITIAL and the initial
// conditions done, or where a continued run stopped) to FINTIM or a FINISH
// condition: Ok, or why it stopped early (reported).
RunStatus RunSteps(ModelState& model, const RunSetup& setup, const RunHeader& header,
              Observer& observer, lang::DiagnosticSink& diags, RunStats& stats);

// Reports the messages blocks raised (AFGEN out of range) and clears them.
void ReportBlockEvents(ModelState& model, lang::DiagnosticSink& diags);
// Reports a model fault (a GO TO loop that did not end).
void ReportFault(const ModelState& model, int run, lang::DiagnosticSink& diags);

}  // namespace intgrl::runtime
