// Discontinuities and FINISH: every method lands on a time event exactly,
// and a FINISH condition stops the run at the crossing.
//
// The expectations are worked out by hand: Y = INTGRL(0., STEP(0.37)) is 0
// up to 0.37 and TIME - 0.37 after, so Y(1) = 0.63; a method that stepped
// over 0.37 with DELT = 0.1 would be off by up to 0.1.
#include <cmath>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

const std::vector<std::string> kAllMethods = {"RECT", "TRAPZ", "ADAMS", "SIMP", "RKSFX", "RKSDP",
                                              "RK5",  "RKS",   "MILNE", "STIFF", "CVODE",
                                              "CVODEADAMS"};

runtime::Series RunOk(const std::string& text, const std::string& method,
                      std::map<std::string, double> overrides = {}) {
  RunOutput out = RunText(text, std::move(overrides), method);
  EXPECT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << method << "\n" << out.diagnostics;
  return out.runs.empty() ? runtime::Series{} : out.runs.front();
}

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, StepAtATimeOffTheGridChangesTheStateExactlyThere) {
  runtime::Series s = RunOk(R"(Y = INTGRL(0.0, STEP(0.37))
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1
PRINT Y
END
)", GetParam());
  EXPECT_NEAR(Last(s, "Y"), 0.63, 1e-12);
  EXPECT_EQ(ValueAt(s, "Y", 0.3), 0.0);
  EXPECT_NEAR(ValueAt(s, "Y", 0.4), 0.03, 1e-12);
}

TEST_P(EveryMethod, IfOnTimeInDerivativeIsAnEvent) {
  // CSMP III: DYNAMIC is evaluated at every stage; T0 is a PARAM.
  runtime::Series s = RunOk(R"(U = 0.0
IF (TIME.GT.T0) U = 1.0
Y = INTGRL(0.0, U)
PARAM T0=0.37
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1
PRINT Y
END
)", GetParam());
  EXPECT_NEAR(Last(s, "Y"), 0.63, 1e-12);
}

TEST_P(EveryMethod, DslVsDynamicIfOnTimeIsAnEvent) {
  // The thesis's form: the switch in DYNAMIC, held for each step; 4*TAU = 0.37.
  runtime::Series s = RunOk(R"(PARAM TAU=0.0925
INITIAL
U = 0.0
DYNAMIC
IF (TIME.GT.(4.0*TAU)) THEN
   U = 1.0
ENDIF
DERIVATIVE
Y = INTGRL(0.0, U)
CONTRL FINTIM=1.0, DELT=0.1
PRINT 0.1, Y
END
)", GetParam());
  EXPECT_NEAR(Last(s, "Y"), 1.0 - 4.0 * 0.0925, 1e-12);
}

TEST_P(EveryMethod, DslVsDynamicIsSampledEveryDeltWhateverTheMethod) {
  // U = TIME held for each DELT step: Y(1) = sum of 0.1*n*0.1 for n < 10 = 0.45
  // under every one-step method, variable-step ones included. The multistep
  // methods (ADAMS, MILNE) carry X(n-1) across DYNAMIC's changes, as a
  // fixed-step multistep method would, and so integrate the held input as
  // sampled data: their result is another discretisation, not checked here.
  if (GetParam() == "ADAMS" || GetParam() == "MILNE") GTEST_SKIP();
  runtime::Series s = RunOk(R"(DYNAMIC
U = TIME
DERIVATIVE
Y = INTGRL(0.0, U)
CONTRL FINTIM=1.0, DELT=0.1
PRINT 0.5, Y
END
)", GetParam());
  const bool cvode = GetParam().rfind("CVODE", 0) == 0;
  EXPECT_NEAR(Last(s, "Y"), 0.45, cvode ? 1e-6 : 1e-12);
}

TEST_P(EveryMethod, RampAtATimeOffTheGrid) {
  runtime::Series s = RunOk(R"(R = INTGRL(0.0, RAMP(0.37))
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1
PRINT R
END
)", GetParam());
  // (1 - 0.37)^2 / 2; exact for every method that integrates a linear
  // function exactly, i.e. all but RECT; CVODE to its (default) tolerance.
  const std::string& m = GetParam();
  double tolerance = m == "RECT" ? 0.1 * 0.63 : (m.rfind("CVODE", 0) == 0 ? 1e-3 : 1e-12);
  EXPECT_NEAR(Last(s, "R"), 0.63 * 0.63 / 2.0, tolerance);
}

TEST_P(EveryMethod, PulseWidthIsExact) {
  // IMPULS fires at the first accepted point at or after 0.37; PULSE is on
  // from there for exactly 0.25, ending off the DELT grid: Y = 10*0.25.
  runtime::Series s = RunOk(R"(T1 = IMPULS(0.37, 5.0)
P1 = PULSE(0.25, T1)
Y = INTGRL(0.0, 10.0*P1)
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1
PRINT P1, Y
END
)", GetParam());
  EXPECT_NEAR(Last(s, "Y"), 2.5, 1e-12);
  EXPECT_EQ(ValueAt(s, "Y", 0.3), 0.0);
  EXPECT_NEAR(ValueAt(s, "Y", 0.8), 2.5, 1e-12);
}

TEST_P(EveryMethod, EveryPulseOfAnImpulsTrainIsExact) {
  // Impulses at (the first accepted point after) 0.05 + k*0.3, each
  // starting a pulse of 0.1: four pulses of area 0.1.
  runtime::Series s = RunOk(R"(T1 = IMPULS(0.05, 0.3)
P1 = PULSE(0.1, T1)
Y = INTGRL(0.0, P1)
TIMER FINTIM=1.2, DELT=0.2, PRDEL=0.2
PRINT Y
END
)", GetParam());
  EXPECT_NEAR(Last(s, "Y"), 0.4, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::ValuesIn(kAllMethods));

TEST(Events, AnEventOnAnOutputPointShowsTheValueAtThatTime) {
  runtime::Series s = RunOk(R"(S = STEP(0.5)
Y = INTGRL(0.0, S)
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1
PRINT S, Y
END
)", "RKSFX");
  EXPECT_EQ(ValueAt(s, "S", 0.4), 0.0);
  EXPECT_EQ(ValueAt(s, "S", 0.5), 1.0);
  EXPECT_EQ(ValueAt(s, "Y", 0.5), 0.0);
  EXPECT_NEAR(ValueAt(s, "Y", 0.6), 0.1, 1e-15);
}

TEST(Events, AreCountedInTheStats) {
  Options options;
  options.method = "RKSFX";
  Interpreter in(options);
  ASSERT_TRUE(in.LoadString("e.csmp", "Y = INTGRL(0.0, STEP(0.37) + STEP(0.55))\n"
                                      "TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1\nPRINT Y\nEND\n"));
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  ASSERT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok);
  EXPECT_EQ(stats.events, 2);
  EXPECT_EQ(stats.steps, 12);  // 10 grid steps, two of them cut in two
  EXPECT_NEAR(recorder.runs().front().values("Y").back(), 0.63 + 0.45, 1e-12);
}

// ---- FINISH ----

constexpr const char* kDecayFinish = R"(Y = INTGRL(1.0, -Y)
FINISH Y=0.5
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1
RELERR 1.0E-11
ABSERR 1.0E-13
PRINT Y
END
)";

TEST(Finish, StopsWithinOneNanosecondOfTheCrossing) {
  // Y = exp(-t) reaches 0.5 at t = ln 2.
  for (const char* method : {"RK5", "RKSFX", "RKS", "MILNE", "CVODE"}) {
    RunOutput out = RunText(kDecayFinish, {}, method);
    ASSERT_EQ(out.status, runtime::RunStatus::Ok) << method << out.diagnostics;
    const runtime::Series& s = out.runs.front();
    EXPECT_NEAR(s.times.back(), std::log(2.0), 1e-9) << method;
    EXPECT_NEAR(s.values("Y").back(), 0.5, 1e-9) << method;
    EXPECT_TRUE(s.print_points.back());
    EXPECT_NE(out.diagnostics.find("SIMULATION HALTED FOR FINISH CONDITION Y=0.5"), std::string::npos)
        << out.diagnostics;
  }
}

TEST(Finish, TheLimitMayBeAVariableAndTheFirstConditionMetStops) {
  // X = TIME**2 reaches XL = 0.5 at sqrt(0.5) = 0.7071, before Y = exp(-t) reaches 0.4 (0.916).
  RunOutput out = RunText(R"(Y = INTGRL(1.0, -Y)
X = TIME*TIME
PARAM XL=0.5
FINISH Y=0.4, X=XL
METHOD RK5
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1
PRINT X, Y
END
)");
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  EXPECT_NEAR(s.times.back(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.values("X").back(), 0.5, 1e-12);
  EXPECT_NE(out.diagnostics.find("X=XL"), std::string::npos) << out.diagnostics;
}

// X = TIME and Y = 2 - X meet at TIME = 1, an output point. RKS sums its
// steps to X = 0.9999999999999998 there, so the crossing is located a few
// ulps after the row at 1.0; the run stops without a second row for 1.0
// (rows at 0, .5 and 1, as a CSMP run that tests FINISH at step points).
TEST(Finish, ACrossingAtAnOutputRowMakesNoSecondRow) {
  RunOutput out = RunText("X = INTGRL(0.0, 1.0)\nY = 2.0 - X\nFINISH X=Y\n"
                          "TIMER FINTIM=10.0, PRDEL=0.5\nPRINT X, Y\nEND\n");
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  ASSERT_EQ(s.times.size(), 3u);
  EXPECT_NEAR(s.times.back(), 1.0, 1e-14);
  EXPECT_NEAR(s.values("X").back(), 1.0, 1e-14);
  EXPECT_TRUE(Has(out.diagnostics, "SIMULATION HALTED FOR FINISH CONDITION X=Y")) << out.diagnostics;
}

TEST(Finish, ARisingVariableStopsWhenItReachesTheLimit) {
  RunOutput out = RunText("X = INTGRL(0.0, 2.0)\nFINISH X=0.25\nMETHOD RKSFX\n"
                          "TIMER FINTIM=1.0, DELT=0.1\nPRINT X\nEND\n");
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_NEAR(out.runs.front().times.back(), 0.125, 1e-14);
}

TEST(Finish, AVariableAlreadyAtItsLimitStopsTheRunAtOnce) {
  RunOutput out = RunText("X = INTGRL(1.0, 2.0)\nFINISH X=1.0\nMETHOD RKSFX\n"
                          "TIMER FINTIM=1.0, DELT=0.1\nPRINT X\nEND\n");
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_EQ(out.runs.front().times.size(), 1u);
  EXPECT_EQ(out.runs.front().times.back(), 0.0);
}

TEST(Finish, AConditionNeverMetLetsTheRunEndAtFintim) {
  RunOutput out = RunText("Y = INTGRL(1.0, -Y)\nFINISH Y=-1.0\nMETHOD RKSFX\n"
                          "TIMER FINTIM=1.0, DELT=0.1\nPRINT Y\nEND\n");
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_EQ(out.runs.front().times.back(), 1.0);
  EXPECT_EQ(out.diagnostics.find("HALTED"), std::string::npos);
}

TEST(Finish, UnknownNamesAndMoreThanTenConditionsAreRefused) {
  RunOutput unknown = RunText("Y = INTGRL(1.0, -Y)\nFINISH Z=0.5\nTIMER FINTIM=1.0\nPRINT Y\nEND\n");
  EXPECT_EQ(unknown.status, runtime::RunStatus::InputError);
  EXPECT_NE(unknown.diagnostics.find("E1051"), std::string::npos) << unknown.diagnostics;
  std::string many = "Y = INTGRL(1.0, -Y)\n";
  for (int i = 0; i < 11; ++i) many += "A" + std::to_string(i) + " = Y\n";
  many += "FINISH A0=0.1, A1=0.1, A2=0.1, A3=0.1, A4=0.1, A5=0.1\n";
  many += "FINISH A6=0.1, A7=0.1, A8=0.1, A9=0.1, A10=0.1\nTIMER FINTIM=1.0\nPRINT Y\nEND\n";
  RunOutput too_many = RunText(many);
  EXPECT_EQ(too_many.status, runtime::RunStatus::InputError);
  EXPECT_NE(too_many.diagnostics.find("E0123"), std::string::npos) << too_many.diagnostics;
}

TEST(Finish, MalformedCardsAreSyntaxErrors) {
  for (const char* card : {"FINISH", "FINISH X", "FINISH X=", "FINISH 5.0=X", "FINISH X=1.0 Y=2.0"}) {
    std::string text = std::string("X = INTGRL(1.0, -X)\nY = X\n") + card + "\nTIMER FINTIM=1.0\nEND\n";
    EXPECT_FALSE(RunText(text).loaded) << card;
  }
}

}  // namespace
}  // namespace intgrl::testing
