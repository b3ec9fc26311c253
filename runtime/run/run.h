// Run control: data cards, the timer, the step loop, output points.
//
// One call runs every run of a listing in order, each from its checked
// specification (run_spec.h): run 1 from the cards before the first END,
// each later run with the data and control cards that follow an END (values
// not changed carry over, as CSMP's FORTRAN COMMON storage does); a family
// of runs for a list of values; a run that goes on from the last one's end
// for CONTINUE; the run again for CALL RERUN in TERMINAL
// (csmp-language.md 2.7). Nothing here reads the AST.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "lang/diagnostic.h"
#include "lang/fst/output_statement.h"
#include "runtime/eval/jit.h"
#include "runtime/run/observer.h"
#include "runtime/compile/program.h"
#include "runtime/run/run_budget.h"
#include "runtime/run/run_status.h"
#include "runtime/run/run_spec.h"
#include "runtime/solve/stats.h"
#include "runtime/solve/step_control.h"

namespace intgrl::runtime {

struct DebugLayout;
class LaneHook;

struct RunRequest {
  // --tier: the evaluator (jit.h).
  Tier tier = Tier::Auto;
  JitOptions jit;
  // Native code compiled once for every run of a sweep (used instead of
  // `tier`), and the lane group whose lane this run is (lane_group.h).
  std::shared_ptr<NativeCode> native;
  LaneHook* lanes = nullptr;
  // --max-steps, --max-evaluations, --timeout, SIGINT.
  RunLimits limits;
  // CSMP III: DYNAMIC once more at each output time (run_loop.h).
  bool output_evaluation = false;
  // FST: FINISH is tested at the step points only (run_loop.h).
  bool finish_at_steps = false;
  // What CALL DEBUG's dumps list (debug_dump.h); null if the model has none.
  const DebugLayout* debug = nullptr;
  // FST: the layouts of the WRITE and PRINT statements of its FORTRAN
  // subprograms (lang/fst/output_statement.h); their text goes to the
  // observers as CALL DEBUG's dumps do (Observer::Text). Null: none.
  const std::vector<lang::fst::OutputStatement>* writes = nullptr;
  // --keep-going: a run that fails part-way is reported and the next runs
  // still made; the status is then RuntimeError if any failed.
  bool keep_going = false;
  // A DSL/VS DYNAMIC statement (outside DERIVATIVE) whose output DERIVATIVE
  // reads, if any, and how many such statements there are: under a
  // variable-step method the run says once that they are held per DELT.
  lang::SourceSpan held_per_delt;
  int held_count = 0;
  // The methods' constants (step_control.h); null: DefaultStepControl().
  // Tests change one to compare two choices (CVODE's dense and band solvers).
  const StepControl* step_control = nullptr;
};


using intgrl::RunStats;

// The --stats report: one line, and a second one for CVODE's own counters
// when CVODE ran.
std::string FormatStats(const RunStats& stats);

// Runs `specs` in order (one per planned run, run_specs.h), each with its
// own data and timer on the one slot array, as CSMP's FORTRAN COMMON.
RunStatus RunSpecs(const Program& program, const std::vector<RunSpec>& specs, const RunRequest& request,
                   Observer& observer, lang::DiagnosticSink& diags, RunStats* stats = nullptr);

}  // namespace intgrl::runtime
