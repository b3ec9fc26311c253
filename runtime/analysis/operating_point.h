// The operating point of an analysis: the model's slots at one TIME of a run.
//
// Linearization, the frequency response and trim all start from the model
// as a run has it at some TIME T: after INITIAL and the initial conditions
// (T = 0), or after integrating to T. Rather than repeat what the run
// control does to get there (the cards in force, --set, the timer, INITIAL,
// the ICs, DYNAMIC, the KEEP = 1 evaluation), the first run of the listing is
// made by the run control itself (runtime/run.h) and the slots of its output
// point at T are copied: that is the evaluation at (T, y(T)), memory
// variables and block histories included. Nothing of the run is changed
// (not FINTIM, which the timer's defaults depend on), so the point is the
// state an ordinary run has at T.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lang/diagnostic.h"
#include "runtime/api/interpreter.h"

namespace intgrl::analysis {

struct OperatingPoint {
  double time = 0.0;
  std::vector<double> slots;               // every slot of the evaluation at (time, y(time))
  std::vector<stdlib::Table> tables;       // the FUNCTION tables of the run
};

struct PointRequest {
  // TIME to run to; 0 (the default) is the initial point. A later TIME
  // must be an output point of the run (its PRINT/SAVE grid): the state
  // there is then the run's own, bit for bit, and the run is stopped there.
  double at = 0.0;
  // Values set on top of the interpreter's --set (trim's free names).
  std::map<std::string, double> overrides;
};

// Runs the first run of `in`'s listing to request.at and copies its slots
// there. False, with diagnostics in `diags`, if the run cannot start, fails
// before, or stops before (a FINISH condition: E1090); `status`, if given,
// then says how the run ended (InputError: it could not start).
bool FindOperatingPoint(const Interpreter& in, const PointRequest& request, OperatingPoint& point,
                        lang::DiagnosticSink& diags, runtime::RunStatus* status = nullptr);

}  // namespace intgrl::analysis
