// Every input the fuzzer found a crash, hang or sanitizer report with
// (tests/fuzz/regressions/), replayed through the fuzz target's own harness.
// Under -DINTGRL_SANITIZE=ON this is the sanitizer check of each finding.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/paths.h"
#include "tests/fuzz/fuzz_harness.h"

namespace intgrl {
namespace {

TEST(FuzzRegressions, EveryFindingEndsInDiagnosticsOrARun) {
  std::filesystem::path dir = std::filesystem::path(intgrl::test::SourceDir()) / "tests/fuzz/regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    auto start = std::chrono::steady_clock::now();
    fuzz::CheckAndRun(text.str());
    std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    EXPECT_LT(took.count(), 30.0);  // a hang the fuzzer found must stay fixed
    ++count;
  }
  EXPECT_GT(count, 0);
}

// A fuzz input may declare a million-element array; its run must stay as
// cheap as a small model's 20,000 evaluations: evaluations x slots bounded.
TEST(FuzzHarness, BoundsTheWorkOfLargeModels) {
  const long long full_work = fuzz::kFuzzMaxEvaluations * fuzz::kFuzzFullBudgetSlots;
  for (long long slots : {100LL, 4096LL, 5000LL, 65536LL, 1000000LL, 3000000LL}) {
    SCOPED_TRACE(slots);
    Options options = fuzz::FuzzOptions(slots);
    long long evaluations = options.limits.max_evaluations;
    EXPECT_GE(evaluations, fuzz::kFuzzMinEvaluations);
    if (evaluations > fuzz::kFuzzMinEvaluations) {
      EXPECT_LE(evaluations * slots, full_work);
    }
    EXPECT_LE(options.limits.max_steps, fuzz::kFuzzMaxSteps);
  }
  EXPECT_EQ(fuzz::FuzzOptions(100).limits.max_evaluations, fuzz::kFuzzMaxEvaluations);

  // End to end: an array INTGRL of 100,000 cells (300,000 slots with its ICs
  // and derivatives) loads and makes its bounded run.
  const std::string listing =
      "FIXED I, N\nPARAM N=100000\nINITIAL\nNOSORT\n"
      "      DO 10 I=1,N\n      UIC(I) = 1.0\n   10 CONTINUE\n"
      "DYNAMIC\nSORT\n      U=INTGRL(UIC,UDOT,100000)\n"
      "PROCEDURE UDOT=DECAY(U)\n      DO 20 I=1,N\n      UDOT(I) = -U(I)\n   20 CONTINUE\nENDPRO\n"
      "      U1 = U(1)\nTIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5\nMETHOD RK5\nPRINT U1\nEND\nSTOP\n";
  EXPECT_TRUE(fuzz::CheckAndRun(listing));
}

}  // namespace
}  // namespace intgrl
