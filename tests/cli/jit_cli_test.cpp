// `intgrl run --tier`: the evaluator chosen on the command line. Each tier
// prints the same table; --stats says what the JIT compiled.
#include <gtest/gtest.h>

#include "runtime/eval/jit.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

const std::string kListing = SourcePath("examples/thesis/appendix_b_sine.csmp");

TEST(TierCli, EveryTierPrintsTheSameTable) {
  ProcessResult interp = RunIntgrl("run " + kListing + " --tier interp");
  ASSERT_EQ(interp.exit_status, 0) << interp.err;
  for (const char* tier : {"jit", "auto"}) {
    ProcessResult r = RunIntgrl("run " + kListing + " --tier " + tier);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(r.out, interp.out) << tier;
  }
}

TEST(TierCli, StatsSayWhatTheJitCompiled) {
  ProcessResult jit = RunIntgrl("run " + kListing + " --tier jit --stats --quiet");
  ASSERT_EQ(jit.exit_status, 0) << jit.err;
  if (runtime::JitAvailable()) {
    EXPECT_NE(jit.err.find("JIT: 6 of 6 phases native, compiled in "), std::string::npos) << jit.err;
  } else {
    EXPECT_NE(jit.err.find("this build has no JIT"), std::string::npos) << jit.err;
  }
  // Appendix B to FINTIM = 1 makes 60,001 evaluations: auto does not compile.
  for (const char* tier : {"interp", "auto"}) {
    ProcessResult r = RunIntgrl("run " + kListing + " --tier " + tier + " --stats --quiet");
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(r.err.find("JIT:"), std::string::npos) << tier << ": " << r.err;
  }
}

TEST(TierCli, AnUnknownTierIsAUsageError) {
  ProcessResult r = RunIntgrl("run " + kListing + " --tier fast");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_NE(r.err.find("--tier"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace intgrl::testing
