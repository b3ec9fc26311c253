// Known differences from published printouts, pinned: `intgrl test` on a
// case whose expected file holds the published numbers, and the exact
// differences it reports. A change that closes a gap (or widens it) fails
// here and must update docs/methods.md ("Fidelity against Stenstrom's
// printouts").
#include <gtest/gtest.h>

#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Stenstrom's ex. 2 run 3: 60 values quoted by csmp-language.md; intgrl
// differs in the row at the pulse's end (6.0), where it prints the pulse
// off, and in C(6.25), where it has the exact 6.32121*EXP(-.05) = 6.01292
// of a pulse that ends at 6.0 and the printout 6.0135.
TEST(Fidelity, StenstromEx2Run3PulseEnd) {
  ProcessResult r = RunIntgrl("test " + SourcePath("tests/fidelity/ex2_run3.csmp"));
  EXPECT_EQ(r.exit_status, 1) << r.out << r.err;
  const std::string name = SourcePath("tests/fidelity/ex2_run3");
  EXPECT_EQ(r.out, "FAIL " + name +
                       ": 3 of 60 values differ\n"
                       "  run 1, TIME 6.00000, CDOT: expected .73576, got -1.264241078 (tolerance 1e-05)\n"
                       "  run 1, TIME 6.00000, CIN: expected 10.000, got 0 (tolerance 0.001)\n"
                       "  run 1, TIME 6.25000, C: expected 6.0135, got 6.01291658 (tolerance 0.0001)\n"
                       "0 passed, 1 failed\n");
}

}  // namespace
}  // namespace intgrl::testing
