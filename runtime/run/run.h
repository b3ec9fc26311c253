// Run control: data cards, the timer, the step loop, output points.
//
// One call runs every run of a listing in order: run 1 from the cards before
// the first END, each later run after applying the data and control cards
// that follow an END (values not changed carry over, as CSMP's FORTRAN
// COMMON storage does); a family of runs for a list of values; a run that
// goes on from the last one's end for CONTINUE; the run again for CALL
// RERUN in TERMINAL (csmp-language.md 2.7).
#pragma once

#include <map>
#include <string>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "runtime/eval/jit.h"
#include "runtime/output/output.h"
#include "runtime/compile/program.h"
#include "runtime/run/run_budget.h"
#include "runtime/run/run_status.h"
#include "runtime/run/run_plan.h"
#include "runtime/solve/stats.h"

namespace intgrl::runtime {

struct DebugLayout;

struct RunRequest {
  // --set NAME=VALUE: data values and timer values, applied after the cards.
  std::map<std::string, double> overrides;
  // --method NAME: replaces the METHOD card.
  std::string method;
  // --tier: the evaluator (jit.h).
  Tier tier = Tier::Auto;
  JitOptions jit;
  // --max-steps, --max-evaluations, --timeout, SIGINT.
  RunLimits limits;
  // The runs to make (runtime/run/run_plan.h); empty: planned from the listing.
  std::vector<PlannedRun> plan;
  // CSMP III: DYNAMIC once more at each output time (run_loop.h).
  bool output_evaluation = false;
  // What CALL DEBUG's dumps list (debug_dump.h); null if the model has none.
  const DebugLayout* debug = nullptr;
};


struct RunStats {
  int runs = 0;
  long long steps = 0;        // accepted steps
  long long evaluations = 0;  // evaluations of the DERIVATIVE code, of every kind
  long long events = 0;       // time events landed on
  long long finish_stops = 0; // runs ended by a FINISH condition
  IntegratorStats method;     // the methods' own counters, summed over the runs
  // The JIT tier, if it compiled: phases compiled, time taken, what it left
  // to the interpreter.
  bool jit_compiled = false;
  int native_phases = 0;
  std::vector<std::string> native_steps;  // the fixed-step methods stepped natively
  double jit_seconds = 0.0;
  std::vector<std::string> jit_fallbacks;
};

// The --stats report: one line, and a second one for CVODE's own counters
// when CVODE ran.
std::string FormatStats(const RunStats& stats);

RunStatus RunListing(const lang::Listing& listing, const Program& program,
                     const RunRequest& request, Observer& observer, lang::DiagnosticSink& diags,
                     RunStats* stats = nullptr);

}  // namespace intgrl::runtime
