// The native step's DERIVATIVE made for one run's values of the FIXED
// variables it reads and no phase of the step writes (fixed_constants.h's
// RunConstantSlots, jit_codegen.h's RunConstants): in the heat equation NC
// and NM1, which INITIAL sets, and which subscript U and UDOT and end the
// DO loop. It must give the interpreter's bits, for the run it was made for
// and, through its check, for a later run with other values.
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/eval/fixed_constants.h"
#include "runtime/eval/jit.h"
#include "tests/support/heat_listing.h"

namespace intgrl::testing {
namespace {

std::vector<std::string> RunConstantNames(const std::string& listing) {
  Interpreter in;
  EXPECT_TRUE(in.LoadString("test.csmp", listing)) << in.RenderDiagnostics();
  std::vector<std::string> names;
  for (std::uint32_t s : runtime::RunConstantSlots(in.program())) names.push_back(in.program().slot_name(s));
  return names;
}

struct TierRun {
  RunOutput out;
  runtime::RunStats stats;
};

TierRun RunWithTier(const std::string& listing, runtime::Tier tier) {
  Options options;
  options.tier = tier;
  options.method = "RK5";
  Interpreter in(options);
  TierRun run;
  const bool loaded = in.LoadString("test.csmp", listing);
  run.out = RunInterpreter(in, loaded, &run.stats);
  return run;
}

// Every value of every run, bit for bit (-0 and 0 differ, NaNs compare).
void ExpectSameBits(const RunOutput& native, const RunOutput& interpreted) {
  ASSERT_EQ(native.status, runtime::RunStatus::Ok) << native.diagnostics;
  ASSERT_EQ(interpreted.status, runtime::RunStatus::Ok) << interpreted.diagnostics;
  ASSERT_EQ(native.runs.size(), interpreted.runs.size());
  for (std::size_t r = 0; r < native.runs.size(); ++r) {
    const runtime::Series& a = native.runs[r];
    const runtime::Series& b = interpreted.runs[r];
    ASSERT_EQ(a.rows.size(), b.rows.size()) << "run " << r + 1;
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
      ASSERT_EQ(a.rows[i].size(), b.rows[i].size());
      for (std::size_t c = 0; c < a.rows[i].size(); ++c) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.rows[i][c]), std::bit_cast<std::uint64_t>(b.rows[i][c]))
            << "run " << r + 1 << " row " << i << " column " << c << ": " << a.rows[i][c] << " against "
            << b.rows[i][c];
      }
    }
  }
}

// Ten cells, every U(i) printed, to FINTIM = 0.02 (1,000 RK5 steps).
std::string TenCells() {
  std::string listing = HeatListing(10, "U(1-10)");
  const std::string timer = "TIMER FINTIM=0.1,";
  listing.replace(listing.find(timer), timer.size(), "TIMER FINTIM=0.02,");
  return listing;
}

// I is FIXED too, but the DO loop in DERIVATIVE writes it; R is not FIXED.
TEST(RunConstants, AreTheFixedVariablesDerivativeReadsAndTheStepDoesNotWrite) {
  EXPECT_EQ(RunConstantNames(TenCells()), (std::vector<std::string>{"NC", "NM1"}));
  // J is set in DERIVATIVE: a value of the step, not of the run.
  std::string listing = TenCells();
  const std::string card = "FIXED I, NC, NM1";
  listing.replace(listing.find(card), card.size(), "FIXED I, J, NC, NM1");
  const std::string last = "      UDOT(NC) = R*(U(NM1) - 2.0*U(NC))\n";
  listing.replace(listing.find(last), last.size(), "      J = NM1\n      UDOT(NC) = R*(U(J) - 2.0*U(NC))\n");
  EXPECT_EQ(RunConstantNames(listing), (std::vector<std::string>{"NC", "NM1"}));
}

// The run's own DERIVATIVE is a module of its own: the phases, it and the
// step are three objects compiled.
TEST(RunConstants, TheStepsDerivativeForTheRunGivesTheInterpretersBits) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  const TierRun native = RunWithTier(TenCells(), runtime::Tier::Jit);
  const TierRun interpreted = RunWithTier(TenCells(), runtime::Tier::Interp);
  ExpectSameBits(native.out, interpreted.out);
  EXPECT_EQ(native.stats.jit_objects_compiled, 3);
  EXPECT_EQ(native.stats.jit_fallbacks, std::vector<std::string>{});
  EXPECT_EQ(native.stats.jit_step_made_for, "NC = 10, NM1 = 9");
}

// The default tier on a run planned long (60,000 steps, 360,000
// evaluations): the phases compile before the run or beside it, the step
// at its first use after INITIAL, for NC = 10 and NM1 = 9.
TEST(RunConstants, TheDefaultTierMakesTheStepsDerivativeForTheRun) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  std::string listing = TenCells();
  const std::string timer = "TIMER FINTIM=0.02,";
  listing.replace(listing.find(timer), timer.size(), "TIMER FINTIM=1.2,");
  const TierRun automatic = RunWithTier(listing, runtime::Tier::Auto);
  ExpectSameBits(automatic.out, RunWithTier(listing, runtime::Tier::Interp).out);
  ASSERT_GT(automatic.stats.evaluations, runtime::kJitAfterEvaluations);
  EXPECT_TRUE(automatic.stats.jit_compiled);
  // Unless the job ended before a compile in the background was ready.
  if (!automatic.stats.native_steps.empty()) {
    EXPECT_EQ(automatic.stats.jit_step_made_for, "NC = 10, NM1 = 9");
  }
}

// Two runs (PARAM NC=(10, 8)): the step is made in the first for NC = 10,
// NM1 = 9; the second run, with 8 and 7, is stepped by the same code, whose
// check hands each call to the DERIVATIVE made for any values. Without the
// check the second run's UDOT(8) would be the stencil's, not the end
// cell's R*(U(7) - 2*U(8)), and no value after its first row would match.
TEST(RunConstants, ARunWithOtherValuesGetsTheDerivativeMadeForAnyValues) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  std::string listing = TenCells();
  const std::string param = "PARAM NC=10";
  listing.replace(listing.find(param), param.size(), "PARAM NC=(10,8)");
  const TierRun native = RunWithTier(listing, runtime::Tier::Jit);
  const TierRun interpreted = RunWithTier(listing, runtime::Tier::Interp);
  ExpectSameBits(native.out, interpreted.out);
  ASSERT_EQ(native.out.runs.size(), 2u);
  EXPECT_EQ(native.stats.jit_objects_compiled, 3);  // nothing compiled for the second run
}

}  // namespace
}  // namespace intgrl::testing
