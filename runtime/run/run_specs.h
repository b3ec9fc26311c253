// Reading the run specifications (run_spec.h) from a listing's cards, and
// making changed copies of them for overrides.
//
// ReadRunSpecs reads what the cards say; FinishRunSpecs applies the
// overrides of one invocation (--set, --method) and settles what depends on
// them: the METHOD, the timer plan, the error bounds. Both report into the
// sink everything that would stop a run from starting, at its card, so that
// a listing that loads is a listing whose runs can start (a CONTINUE run's
// timer excepted: it depends on where the run before stops).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "runtime/compile/program.h"
#include "runtime/run/run_plan.h"
#include "runtime/run/run_spec.h"

namespace intgrl::runtime {

// What one invocation changes: --set NAME=VALUE (data, family and timer
// values) and --method NAME (replaces every METHOD card).
struct RunOverrides {
  std::map<std::string, double> values;
  std::string method;
};

// Where a dialect reads its run cards otherwise than CSMP III (docs/fst.md).
struct CardReading {
  // FST's TIMER STTIME: TIME at the start of every run that continues none.
  double start_time = 0.0;
  // FST reads every parameter again at the start of a rerun set: each run
  // applies the data cards of every deck up to its own, so what a
  // subroutine did to a parameter in the run before (LINGRA's MOWING counts
  // its cuts in the PARAM INCUT) is undone.
  bool data_of_every_deck = false;
};

// One spec per planned run, from the cards alone. False-free: problems are
// reported into `diags`; the caller checks has_errors().
std::vector<RunSpec> ReadRunSpecs(const lang::Listing& listing, const Program& program,
                                  const std::vector<PlannedRun>& plan, lang::DiagnosticSink& diags,
                                  const CardReading& reading = {});

// Copies of `specs` with `overrides` applied, the METHOD chosen and the
// timer planned. A --set of a family's variable is a value like any other
// (the lead of issue 13 may make it replace the family).
std::vector<RunSpec> FinishRunSpecs(const std::vector<RunSpec>& specs, const RunOverrides& overrides,
                                    const Program& program, lang::DiagnosticSink& diags);

// A value as the variable holds it: a FIXED variable is an INTEGER, and
// FORTRAN converts a REAL to it by truncation (PARAM M=5.7 for a FIXED M
// gives 5; csmp-language.md 3, "every value is converted to the variable's
// type").
double DataValue(const Program& program, std::uint32_t slot, double v);

}  // namespace intgrl::runtime
