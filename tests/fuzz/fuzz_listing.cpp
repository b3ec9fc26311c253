// libFuzzer target: listing text through the whole front end and, when it
// loads, a short bounded run (fuzz_harness.h).
//
// Any crash, sanitizer report, leak or hang here is a bug: every input must
// end in diagnostics or a run. Build with -DINTGRL_FUZZ=ON (clang);
// docs/diagnostics.md says how to run it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  intgrl::fuzz::CheckAndRun(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
