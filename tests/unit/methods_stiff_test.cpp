// Stiff problems: STIFF and CVODE solve them; RKS and MILNE cannot within
// DELMIN and stop with message 142, saying that the problem looks stiff.
// Also the chattering detector: a relay that switches at every evaluation
// is reported, with the name of the variable it sets, instead of stalling.
#include <cmath>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Y' = -LAMBDA*(Y - COS(TIME)) - SIN(TIME), Y(0) = 1 has the solution
// Y = COS(TIME) for any LAMBDA; with LAMBDA = 1E8 any deviation decays at
// 1E8 per unit time, so an explicit method needs steps below 2.8E-8 to stay
// stable, which is less than DELMIN = FINTIM*1E-7.
constexpr const char* kStiffLinear = R"(TITLE STIFF LINEAR EQUATION
Y = INTGRL(1.0, -LAMBDA*(Y - COS(TIME)) - SIN(TIME))
PARAM LAMBDA=1.0E8
TIMER FINTIM=1.0, PRDEL=0.1
RELERR 1.0E-6
ABSERR 1.0E-8
PRINT Y
END
STOP
)";

TEST(Stiff, ExplicitVariableStepMethodsStopAtDelminAndSayItLooksStiff) {
  for (const char* method : {"RKS", "MILNE"}) {
    RunOutput out = RunText(kStiffLinear, {}, method);
    EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError) << method;
    EXPECT_NE(out.diagnostics.find("E0142"), std::string::npos) << out.diagnostics;
    EXPECT_NE(out.diagnostics.find("DELT LESS THAN DELMIN"), std::string::npos) << out.diagnostics;
    EXPECT_NE(out.diagnostics.find("looks stiff"), std::string::npos) << out.diagnostics;
    EXPECT_NE(out.diagnostics.find("METHOD STIFF or METHOD CVODE"), std::string::npos);
  }
}

TEST(Stiff, StiffAndCvodeFollowTheSlowSolution) {
  for (const char* method : {"STIFF", "CVODE"}) {
    RunOutput out = RunText(kStiffLinear, {}, method);
    ASSERT_EQ(out.status, runtime::RunStatus::Ok) << method << out.diagnostics;
    const runtime::Series& s = out.runs.front();
    ASSERT_EQ(s.times.size(), 11u);
    for (std::size_t k = 0; k < s.times.size(); ++k) {
      EXPECT_NEAR(s.values("Y")[k], std::cos(s.times[k]), 1e-6) << method << " TIME " << s.times[k];
    }
  }
}

// Robertson's chemical kinetics (H.H. Robertson 1966), the classic stiff
// test; reference values at t = 40 from E. Hairer and G. Wanner, Solving
// Ordinary Differential Equations II (the test set's 'ROBER' solution):
// y1 = 0.7158270687, y2 = 9.185534764E-6, y3 = 0.2841637457.
constexpr const char* kRobertson = R"(TITLE ROBERTSON
Y1 = INTGRL(1.0, -0.04*Y1 + 1.0E4*Y2*Y3)
Y2 = INTGRL(0.0, 0.04*Y1 - 1.0E4*Y2*Y3 - 3.0E7*Y2*Y2)
Y3 = INTGRL(0.0, 3.0E7*Y2*Y2)
TIMER FINTIM=40.0, PRDEL=4.0, DELMIN=1.0E-12
RELERR 1.0E-8
ABSERR Y1=1.0E-10, Y2=1.0E-14, Y3=1.0E-10
PRINT Y1, Y2, Y3
END
STOP
)";

TEST(Stiff, RobertsonAgreesWithTheReferenceSolution) {
  for (const char* method : {"STIFF", "CVODE"}) {
    Options options;
    options.method = method;
    Interpreter in(options);
    ASSERT_TRUE(in.LoadString("robertson.csmp", kRobertson)) << in.RenderDiagnostics();
    runtime::SeriesRecorder recorder;
    runtime::RunStats stats;
    ASSERT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
    const runtime::Series& s = recorder.runs().front();
    double y1 = s.values("Y1").back(), y2 = s.values("Y2").back(), y3 = s.values("Y3").back();
    EXPECT_NEAR(y1, 0.7158270687, 0.7158270687 * 1e-5) << method;
    EXPECT_NEAR(y2, 9.185534764e-6, 9.185534764e-6 * 1e-4) << method;
    EXPECT_NEAR(y3, 0.2841637457, 0.2841637457 * 1e-5) << method;
    EXPECT_NEAR(y1 + y2 + y3, 1.0, 1e-7) << method;  // mass is conserved
    // A stiff method gets through with far fewer steps than stability would
    // allow an explicit one (|lambda| up to about 1E4 here: over 1E5 steps).
    EXPECT_LT(stats.steps, 20000) << method;
  }
}

TEST(Stiff, CvodeStatsCountCvodesOwnWork) {
  Options options;
  options.method = "CVODE";
  Interpreter in(options);
  ASSERT_TRUE(in.LoadString("stiff.csmp", kStiffLinear));
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  ASSERT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok);
  EXPECT_EQ(stats.method.cvode_steps, stats.steps);  // one-step mode: each internal step is a step
  EXPECT_GT(stats.method.cvode_rhs_evaluations, 0);
  EXPECT_GT(stats.method.jacobians, 0);
  EXPECT_GT(stats.method.newton_iterations, 0);
  std::string text = runtime::FormatStats(stats);
  EXPECT_NE(text.find("CVODE: steps"), std::string::npos) << text;
}

// ---- chattering ----

// X' = -1 while X > 0, +1 otherwise: X reaches 0 at TIME 0.5 and would
// have to stay there by switching at every evaluation.
constexpr const char* kRelay = R"(TITLE RELAY
U = 1.0
IF (X.GT.0.0) U = -1.0
X = INTGRL(0.5, U)
TIMER FINTIM=1.0, PRDEL=0.1
RELERR 1.0E-10
ABSERR 1.0E-10
PRINT X, U
END
STOP
)";

TEST(Chattering, IsReportedWithTheSwitchedVariableInsteadOfStalling) {
  for (const char* method : {"RKS", "MILNE", "STIFF", "CVODE", "CVODEADAMS"}) {
    RunOutput out = RunText(kRelay, {}, method);
    EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError) << method;
    EXPECT_NE(out.diagnostics.find("E1052"), std::string::npos) << method << out.diagnostics;
    EXPECT_NE(out.diagnostics.find("setting U"), std::string::npos) << out.diagnostics;
    EXPECT_NE(out.diagnostics.find("test.csmp:3:1: "), std::string::npos) << out.diagnostics;
    // It stopped where the switching starts (TIME 0.5), the rows before it kept.
    ASSERT_FALSE(out.runs.empty());
    EXPECT_GE(out.runs.front().times.back(), 0.4 - 1e-12) << method;
    EXPECT_LE(out.runs.front().times.back(), 0.5 + 1e-12) << method;
  }
}

TEST(Chattering, AtLooseTolerancesTheRelayIsSteppedThroughNearZero) {
  // With the default RELERR/ABSERR the error test accepts steps across the
  // switch: the variable-step methods hold X within ABSERR of 0.
  for (const char* method : {"RKS", "MILNE", "CVODE"}) {
    std::string text = kRelay;
    text.replace(text.find("RELERR 1.0E-10\nABSERR 1.0E-10\n"), 30, "");
    RunOutput out = RunText(text, {}, method);
    ASSERT_EQ(out.status, runtime::RunStatus::Ok) << method << out.diagnostics;
    EXPECT_LT(std::abs(out.runs.front().values("X").back()), 1e-3) << method;
  }
}

}  // namespace
}  // namespace intgrl::testing
