// libFuzzer target: listing text through the whole front end and, when it
// loads, a short bounded run with the PRINT table and CSV written.
//
// Any crash, sanitizer report, leak or hang here is a bug: every input must
// end in diagnostics or a run. The run is bounded by step and evaluation
// counts (not by wall clock, so a finding reproduces exactly). Build with
// -DINTGRL_FUZZ=ON (clang); tests/fuzz/README.md says how to run it.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "runtime/intgrl.h"
#include "runtime/output.h"

namespace {

// Big enough to reach the interesting parts of a run (events, FINISH,
// method restarts, later runs), small enough to keep an input under a
// second with the sanitizers on.
constexpr long long kFuzzMaxSteps = 2000;
constexpr long long kFuzzMaxEvaluations = 20000;

void RunBounded(intgrl::Interpreter& in) {
  std::ostringstream table_text, csv_text;
  intgrl::runtime::ObserverList observers;
  intgrl::runtime::PrintTableWriter table(table_text);
  intgrl::runtime::CsvWriter csv(csv_text, in.listing().runs.size() > 1);
  observers.Add(&table);
  observers.Add(&csv);
  in.Run(observers);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  intgrl::Options options;
  options.limits.max_steps = kFuzzMaxSteps;
  options.limits.max_evaluations = kFuzzMaxEvaluations;
  intgrl::Interpreter in(options);
  std::string text(reinterpret_cast<const char*>(data), size);
  if (in.LoadString("fuzz.csmp", text)) {
    (void)in.DumpSorted();
    RunBounded(in);
  }
  // Rendering reads the source lines back through every span.
  (void)in.RenderDiagnostics();
  return 0;
}
