// `intgrl run --tier`: the evaluator chosen on the command line. Each tier
// prints the same table; --stats says what the JIT compiled.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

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
  ProcessResult jit = RunIntgrl("run " + kListing + " --tier jit --stats --quiet --no-cache");
  ASSERT_EQ(jit.exit_status, 0) << jit.err;
  if (runtime::JitAvailable()) {
    EXPECT_NE(jit.err.find("JIT: 3 of 6 phases native, compiled in "), std::string::npos) << jit.err;
    EXPECT_NE(jit.err.find("JIT: interpreted: INITIAL, initial conditions and TERMINAL (they run once a run)\n"),
              std::string::npos)
        << jit.err;
    EXPECT_NE(jit.err.find("JIT: code cache off\n"), std::string::npos) << jit.err;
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

// The second process loads what the first compiled (docs/performance.md,
// "The code cache"), and prints the same table.
TEST(TierCli, TheSecondRunLoadsFromTheCodeCache) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  const std::filesystem::path home =
      std::filesystem::temp_directory_path() / ("intgrl-cli-cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(home);
  const std::string run = "run " + kListing + " --tier jit --stats";
  // The child inherits the variables.
  ::setenv("XDG_CACHE_HOME", home.c_str(), 1);
  ::unsetenv("INTGRL_NO_CACHE");
  ProcessResult first = RunIntgrl(run);
  ProcessResult second = RunIntgrl(run);
  ::setenv("INTGRL_NO_CACHE", "1", 1);
  ProcessResult off = RunIntgrl(run);
  ::unsetenv("INTGRL_NO_CACHE");
  ::unsetenv("XDG_CACHE_HOME");
  std::filesystem::remove_all(home);
  ASSERT_EQ(first.exit_status, 0) << first.err;
  ASSERT_EQ(second.exit_status, 0) << second.err;
  ASSERT_EQ(off.exit_status, 0) << off.err;
  const std::string directory = (home / "intgrl").string();
  EXPECT_NE(first.err.find("compiled in "), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("JIT: code cache " + directory + ": 0 objects loaded, 2 compiled"), std::string::npos)
      << first.err;
  EXPECT_NE(second.err.find("JIT: 3 of 6 phases native, cache hit, loaded in "), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("JIT: code cache " + directory + ": 2 objects loaded, 0 compiled"), std::string::npos)
      << second.err;
  EXPECT_NE(off.err.find("JIT: code cache off"), std::string::npos) << off.err;
  EXPECT_EQ(second.out, first.out);
  EXPECT_EQ(off.out, first.out);
}

TEST(TierCli, AnUnknownTierIsAUsageError) {
  ProcessResult r = RunIntgrl("run " + kListing + " --tier fast");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_NE(r.err.find("--tier"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace intgrl::testing
