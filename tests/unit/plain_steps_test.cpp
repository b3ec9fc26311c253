// The steps between output points (run_loop.cpp, RunPlainSteps): an
// explicit Runge-Kutta method's steps from one PRINT or SAVE row to the
// next are made in a tight loop without the general step's bookkeeping.
//
// Each test runs a DSL/VS listing twice: with SAVE rows at the PRINT rows,
// so that most steps are made by that loop, and with a SAVE row at every
// DELT, so that every step is a general one (the loop makes a step only
// when no row falls at its end). The two runs must print the same rows,
// bit for bit, count the same steps and evaluations, and report the same
// messages: an event, a FINISH crossing, a fault or a step limit inside
// what would be one batch of plain steps ends it where the general step
// would. Each test also checks its expected values against a hand
// calculation, so that the two runs do not merely agree with each other.
#include <cmath>
#include <tuple>

#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

struct Outcome {
  RunOutput out;
  runtime::RunStats stats;
};

struct Setting {
  runtime::Tier tier;
  std::string method;  // "": the listing's own
};

// Runs `text` with the tier, method and limits given, SAVE rows every `outdel`.
Outcome Run(const std::string& text, const Setting& setting, double outdel, RunLimits limits = {}) {
  Options options;
  options.tier = setting.tier;
  options.method = setting.method;
  options.limits = limits;
  options.overrides = {{"OUTDEL", outdel}};
  Interpreter in(options);
  Outcome o;
  const bool loaded = in.LoadString("test.csmp", text);
  o.out = RunInterpreter(in, loaded, &o.stats);
  return o;
}

// The PRINT rows of a run: (time, values).
std::vector<std::pair<double, std::vector<double>>> PrintRows(const runtime::Series& s) {
  std::vector<std::pair<double, std::vector<double>>> rows;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    if (s.print_points[k]) rows.emplace_back(s.times[k], s.rows[k]);
  }
  return rows;
}

// Runs `text` both ways under `tier` and expects the same rows, counts and
// messages; returns the batched run.
Outcome ExpectSameBothWays(const std::string& text, const Setting& setting, double delt, double prdel,
                           RunLimits limits = {}) {
  Outcome batched = Run(text, setting, prdel, limits);
  Outcome general = Run(text, setting, delt, limits);
  EXPECT_TRUE(batched.out.loaded) << batched.out.diagnostics;
  EXPECT_EQ(batched.out.status, general.out.status);
  EXPECT_EQ(batched.out.diagnostics, general.out.diagnostics);
  EXPECT_EQ(batched.stats.steps, general.stats.steps);
  EXPECT_EQ(batched.stats.evaluations, general.stats.evaluations);
  EXPECT_EQ(batched.stats.events, general.stats.events);
  EXPECT_EQ(batched.stats.finish_stops, general.stats.finish_stops);
  EXPECT_EQ(batched.out.runs.size(), general.out.runs.size());
  if (batched.out.runs.empty() || general.out.runs.empty()) return batched;
  const auto a = PrintRows(batched.out.runs.front()), b = PrintRows(general.out.runs.front());
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    EXPECT_EQ(a[k].first, b[k].first) << "row " << k;
    EXPECT_EQ(a[k].second, b[k].second) << "row " << k << " at TIME = " << a[k].first;
  }
  return batched;
}

// Every tier; for the small listings also every explicit Runge-Kutta method.
class EveryTier : public ::testing::TestWithParam<runtime::Tier> {};
class EveryTierAndMethod : public ::testing::TestWithParam<std::tuple<runtime::Tier, std::string>> {
 protected:
  Setting setting() const { return {std::get<0>(GetParam()), std::get<1>(GetParam())}; }
};

TEST_P(EveryTier, AppendixBPrintsTheSameRowsAcrossItsTimeEvent) {
  // The thesis's listing to FINTIM = 2.5 with rows every 0.5 (5,000 plain
  // steps between two rows): IF (TIME.GT.(4.0*TAU1)) is an event at TIME =
  // 2.0, a grid point, which the general step lands on. THCOM at a row is
  // THMAX*SIN(2*PI*TIME/PERIOD), THMAX = 0.2, PERIOD = 0.4.
  std::string text = ReadFile(SourcePath("examples/thesis/appendix_b_sine.csmp"));
  std::size_t at = text.find("CONTRL FINTIM=1.00");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "CONTRL FINTIM=2.50");
  at = text.find("PRINT 0.010");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "PRINT 0.500");
  Outcome o = ExpectSameBothWays(text, {GetParam(), ""}, 1e-4, 0.5);
  EXPECT_EQ(o.out.status, runtime::RunStatus::Ok) << o.out.diagnostics;
  EXPECT_EQ(o.stats.steps, 25'000);
  EXPECT_EQ(o.stats.events, 1);
  ASSERT_FALSE(o.out.runs.empty());
  const runtime::Series& s = o.out.runs.front();
  ASSERT_EQ(s.times.size(), 6u);
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    EXPECT_EQ(s.times[k], 0.5 * static_cast<double>(k));
    EXPECT_NEAR(s.values("THCOM")[k], 0.2 * std::sin(2.0 * 3.14159265358979 * s.times[k] / 0.4), 1e-12);
  }
}

TEST_P(EveryTierAndMethod, AnEventOffTheGridInsideABatchIsLandedOn) {
  // Y = INTGRL(0, STEP(0.37)): 0 up to 0.37, TIME - 0.37 after (Y(1) =
  // 0.63), the event between two grid points of DELT = 0.01, inside the
  // batch from the row at 0 to the row at 0.5. Landing on it is one step
  // more than the 100 of the grid.
  Outcome o = ExpectSameBothWays(R"(DERIVATIVE
Y = INTGRL(0.0, STEP(0.375))
CONTRL FINTIM=1.0, DELT=0.01
PRINT 0.5, Y
END
)", setting(), 0.01, 0.5);
  EXPECT_EQ(o.out.status, runtime::RunStatus::Ok) << o.out.diagnostics;
  EXPECT_EQ(o.stats.steps, 101);
  EXPECT_EQ(o.stats.events, 1);
  ASSERT_FALSE(o.out.runs.empty());
  EXPECT_NEAR(Last(o.out.runs.front(), "Y"), 0.625, 1e-12);
  EXPECT_NEAR(ValueAt(o.out.runs.front(), "Y", 0.5), 0.125, 1e-12);
}

TEST_P(EveryTierAndMethod, APulseEndingInsideABatchIsLandedOn) {
  // A trigger on from 0.375 to 0.4 starts a PULSE of width 0.25 (on while
  // TIME - 0.375 < 0.25 or the trigger is on), whose end (0.625, an event
  // whose time the block sets during the run) falls inside the batch from
  // the row at 0.5 to the row at 1: Y = 10*0.25 = 2.5 at the end, 10*(0.5 -
  // 0.375) = 1.25 at 0.5. Three events (0.4 on the grid), two steps more
  // than the grid's 100.
  Outcome o = ExpectSameBothWays(R"(DERIVATIVE
S = STEP(0.375) - STEP(0.4)
P1 = PULSE(0.25, S)
Y = INTGRL(0.0, 10.0*P1)
CONTRL FINTIM=1.0, DELT=0.01
PRINT 0.5, Y
END
)", setting(), 0.01, 0.5);
  EXPECT_EQ(o.out.status, runtime::RunStatus::Ok) << o.out.diagnostics;
  EXPECT_EQ(o.stats.events, 3);
  EXPECT_EQ(o.stats.steps, 102);
  ASSERT_FALSE(o.out.runs.empty());
  EXPECT_NEAR(ValueAt(o.out.runs.front(), "Y", 0.5), 1.25, 1e-12);
  EXPECT_NEAR(Last(o.out.runs.front(), "Y"), 2.5, 1e-12);
}

TEST_P(EveryTierAndMethod, AnImpulseTrainInsideABatchIsLandedOn) {
  // Impulses at 0.055 + k*0.3 (a repeating event), each starting a pulse
  // of 0.1: four pulses of area 0.1 by FINTIM = 1.2, all inside the two
  // batches between the rows at 0, 0.6 and 1.2.
  Outcome o = ExpectSameBothWays(R"(DERIVATIVE
T1 = IMPULS(0.055, 0.3)
P1 = PULSE(0.1, T1)
Y = INTGRL(0.0, P1)
CONTRL FINTIM=1.2, DELT=0.01
PRINT 0.6, Y
END
)", setting(), 0.01, 0.6);
  EXPECT_EQ(o.out.status, runtime::RunStatus::Ok) << o.out.diagnostics;
  ASSERT_FALSE(o.out.runs.empty());
  EXPECT_NEAR(ValueAt(o.out.runs.front(), "Y", 0.6), 0.2, 1e-12);
  EXPECT_NEAR(Last(o.out.runs.front(), "Y"), 0.4, 1e-12);
}

TEST_P(EveryTierAndMethod, AFinishCrossingInsideABatchStopsAtTheSameTime) {
  // Y = TIME (exact under every method) reaches 0.445 at TIME = 0.445,
  // inside the step from 0.44 to 0.45, between the rows at 0 and 1: the
  // crossing is located in that step (the 45th), and a last row printed there.
  Outcome o = ExpectSameBothWays(R"(DERIVATIVE
Y = INTGRL(0.0, 1.0)
CONTRL FINTIM=2.0, DELT=0.01
PRINT 1.0, Y
FINISH Y=0.445
END
)", setting(), 0.01, 1.0);
  EXPECT_EQ(o.out.status, runtime::RunStatus::Ok) << o.out.diagnostics;
  EXPECT_EQ(o.stats.finish_stops, 1);
  EXPECT_EQ(o.stats.steps, 45);
  ASSERT_FALSE(o.out.runs.empty());
  const runtime::Series& s = o.out.runs.front();
  ASSERT_FALSE(s.times.empty());
  EXPECT_NEAR(s.times.back(), 0.445, 1e-9);
  EXPECT_NEAR(Last(s, "Y"), 0.445, 1e-9);
  EXPECT_TRUE(Has(o.out.diagnostics, "SIMULATION HALTED FOR FINISH CONDITION")) << o.out.diagnostics;
}

TEST_P(EveryTierAndMethod, ANaNInDynamicInsideABatchIsReportedAtTheSameTime) {
  // SQRT(0.455 - TIME) is first taken of a negative number at the grid
  // point TIME = 0.46 (46*0.01), inside the batch from the row at 0 to the
  // row at 1; the run stops there with the statement named.
  Outcome o = ExpectSameBothWays(R"(DYNAMIC
Z = SQRT(0.455 - TIME)
DERIVATIVE
Y = INTGRL(0.0, Z)
CONTRL FINTIM=2.0, DELT=0.01
PRINT 1.0, Y
END
)", setting(), 0.01, 1.0);
  EXPECT_EQ(o.out.status, runtime::RunStatus::RuntimeError);
  EXPECT_EQ(o.stats.steps, 46);
  EXPECT_TRUE(Has(o.out.diagnostics, "Z is not finite at TIME = 0.46 in run 1: SQRT(-0.005")) << o.out.diagnostics;
}

TEST_P(EveryTierAndMethod, AStateOverflowingInsideABatchIsReportedAtTheSameTime) {
  // Y' = Y**2 from Y(0) = 1 is 1/(1 - TIME): past TIME = 1 the stages
  // overflow within a few steps, inside the batch from 0 to 10.
  Outcome o = ExpectSameBothWays(R"(DERIVATIVE
Y = INTGRL(1.0, Y*Y)
CONTRL FINTIM=20.0, DELT=0.01
PRINT 10.0, Y
END
)", setting(), 0.01, 10.0);
  EXPECT_EQ(o.out.status, runtime::RunStatus::RuntimeError);
  EXPECT_GT(o.stats.steps, 95);
  EXPECT_LT(o.stats.steps, 1000);
  EXPECT_TRUE(Has(o.out.diagnostics, "is not finite at TIME =") || Has(o.out.diagnostics, "became"))
      << o.out.diagnostics;
}

TEST_P(EveryTierAndMethod, AStepLimitInsideABatchStopsAtTheSameStep) {
  // --max-steps 37: the 38th step is not taken, so the run stops at TIME =
  // 0.37 (37 steps of 0.01), inside the batch from 0 to 1.
  RunLimits limits;
  limits.max_steps = 37;
  Outcome o = ExpectSameBothWays(R"(DERIVATIVE
Y = INTGRL(0.0, 1.0)
CONTRL FINTIM=2.0, DELT=0.01
PRINT 1.0, Y
END
)", setting(), 0.01, 1.0, limits);
  EXPECT_EQ(o.out.status, runtime::RunStatus::StepLimit);
  EXPECT_EQ(o.stats.steps, 37);
  EXPECT_TRUE(Has(o.out.diagnostics, "at TIME = 0.37")) << o.out.diagnostics;
}

INSTANTIATE_TEST_SUITE_P(PlainSteps, EveryTier,
                         ::testing::Values(runtime::Tier::Interp, runtime::Tier::Jit, runtime::Tier::Auto),
                         [](const ::testing::TestParamInfo<runtime::Tier>& info) {
                           return std::string(runtime::TierName(info.param));
                         });
INSTANTIATE_TEST_SUITE_P(PlainSteps, EveryTierAndMethod,
                         ::testing::Combine(::testing::Values(runtime::Tier::Interp, runtime::Tier::Jit),
                                            ::testing::Values("RECT", "TRAPZ", "SIMP", "RKSFX", "RKSDP", "RK5")),
                         [](const auto& info) {
                           return std::string(runtime::TierName(std::get<0>(info.param))) + "_" +
                                  std::get<1>(info.param);
                         });

}  // namespace
}  // namespace intgrl::testing
