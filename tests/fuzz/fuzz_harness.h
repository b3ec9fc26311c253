// What the fuzz target does with one input, shared with the regression test
// (tests/unit/fuzz_regressions_test.cpp) that replays every input the fuzzer
// ever found a problem with.
#pragma once

#include <memory>
#include <sstream>
#include <string>

#include "runtime/api/interpreter.h"
#include "runtime/output/output.h"

namespace intgrl::fuzz {

// Big enough to reach the interesting parts of a run (events, FINISH,
// method restarts, later runs), small enough to keep an input under a
// second with the sanitizers on. Counts, not wall clock, so that a finding
// reproduces exactly.
constexpr long long kFuzzMaxSteps = 2000;
constexpr long long kFuzzMaxEvaluations = 20000;
// Arrays may hold a million elements, so one evaluation of a fuzz input can
// touch a million slots: a model of more than kFuzzFullBudgetSlots slots gets
// proportionally fewer evaluations (at least kFuzzMinEvaluations), which
// bounds the work of an input, not only its count of evaluations.
constexpr long long kFuzzFullBudgetSlots = 4096;
constexpr long long kFuzzMinEvaluations = 20;

// The bounds of a run of a model of `slots` slots.
inline Options FuzzOptions(long long slots) {
  Options options;
  options.limits.max_steps = kFuzzMaxSteps;
  options.limits.max_evaluations = kFuzzMaxEvaluations;
  if (slots > kFuzzFullBudgetSlots) {
    long long scaled = kFuzzMaxEvaluations * kFuzzFullBudgetSlots / slots;
    options.limits.max_evaluations = scaled > kFuzzMinEvaluations ? scaled : kFuzzMinEvaluations;
    if (options.limits.max_evaluations < kFuzzMaxSteps) options.limits.max_steps = options.limits.max_evaluations;
  }
  return options;
}

// Runs a loaded listing with its PRINT table and CSV written to memory;
// returns the two, one after the other, and sets `status`.
inline std::string RunToText(Interpreter& in, runtime::RunStatus& status) {
  std::ostringstream table_text, csv_text;
  runtime::ObserverList observers;
  runtime::PrintTableWriter table(table_text);
  runtime::CsvWriter csv(csv_text, in.listing().runs.size() > 1);
  observers.Add(&table);
  observers.Add(&csv);
  status = in.Run(observers);
  return table_text.str() + csv_text.str();
}

// The whole front end and, when the listing loads, a bounded run with the
// PRINT table and CSV written to memory. Returns whether it loaded.
// A model too large for the full budget is loaded again with its own
// (the limits are fixed when an Interpreter is made).
inline bool CheckAndRun(const std::string& text) {
  auto in = std::make_unique<Interpreter>(FuzzOptions(0));
  bool loaded = in->LoadString("fuzz.csmp", text);
  if (loaded && in->program().slot_count > kFuzzFullBudgetSlots) {
    in = std::make_unique<Interpreter>(FuzzOptions(in->program().slot_count));
    loaded = in->LoadString("fuzz.csmp", text);
  }
  if (loaded) {
    (void)in->DumpSorted();
    runtime::RunStatus status;
    (void)RunToText(*in, status);
  }
  // Rendering reads the source lines back through every span.
  (void)in->RenderDiagnostics();
  return loaded;
}

}  // namespace intgrl::fuzz
