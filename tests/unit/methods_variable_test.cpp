// The variable-step methods RKS, MILNE, STIFF, CVODE and CVODEADAMS on
// problems with known solutions, with the accuracy asked for on RELERR and
// ABSERR cards.
//
// A variable-step method controls the error it makes in each step, |e_i| <=
// ABSERR_i + RELERR_i*|Y_i|; over a run those local errors add up. So the
// test is: at every output point the error is within the sum of the local
// bounds, steps * max_t(ABSERR + RELERR*|Y|) (the problems here do not
// amplify errors: the oscillator keeps them, the logistic equation damps
// them), and RKS and MILNE, whose estimates are conservative, keep it within
// one local bound. Tightening the tolerances must make the error smaller.
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Y' = R*Y*(1 - Y/K): Y = K / (1 + (K/Y0 - 1)*exp(-R*t)).
constexpr const char* kLogistic = R"(TITLE LOGISTIC GROWTH
Y = INTGRL(Y0, R*Y*(1.0-Y/K))
PARAM R=3.0, K=10.0
INCON Y0=0.5
TIMER FINTIM=4.0, PRDEL=0.1
RELERR {rel}
ABSERR {abs}
PRINT Y
END
STOP
)";

// X'' = -X: X = cos t, XDOT = -sin t.
constexpr const char* kOscillator = R"(TITLE LINEAR OSCILLATOR
XDOT = INTGRL(0.0, -X)
X = INTGRL(1.0, XDOT)
TIMER FINTIM=10.0, PRDEL=0.5
RELERR {rel}
ABSERR {abs}
PRINT X, XDOT
END
STOP
)";

std::string WithTolerances(std::string text, const std::string& rel, const std::string& abs) {
  text.replace(text.find("{rel}"), 5, rel);
  text.replace(text.find("{abs}"), 5, abs);
  return text;
}

struct Accuracy {
  double worst_error = 0.0;  // max over output points and states of |error|
  double worst_bound = 0.0;  // max over output points of ABSERR + RELERR*|exact|
  long long steps = 0;
};

using Exact = std::function<std::vector<double>(double)>;

Accuracy Measure(const char* listing, const std::string& method, double rel, double abs,
                 const std::vector<std::string>& names, const Exact& exact) {
  Options options;
  options.method = method;
  Interpreter in(options);
  std::string text = WithTolerances(listing, fmt::format("{:e}", rel), fmt::format("{:e}", abs));
  EXPECT_TRUE(in.LoadString("accuracy.csmp", text)) << in.RenderDiagnostics();
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  EXPECT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  Accuracy a;
  a.steps = stats.steps;
  if (recorder.runs().empty()) return a;
  const runtime::Series& s = recorder.runs().front();
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    std::vector<double> want = exact(s.times[k]);
    for (std::size_t j = 0; j < names.size(); ++j) {
      a.worst_error = std::max(a.worst_error, std::abs(s.rows[k][s.column(names[j])] - want[j]));
      a.worst_bound = std::max(a.worst_bound, abs + rel * std::abs(want[j]));
    }
  }
  return a;
}

std::vector<double> LogisticExact(double t) { return {10.0 / (1.0 + (10.0 / 0.5 - 1.0) * std::exp(-3.0 * t))}; }
std::vector<double> OscillatorExact(double t) { return {std::cos(t), -std::sin(t)}; }

class VariableStep : public ::testing::TestWithParam<std::string> {};

TEST_P(VariableStep, LogisticWithinTheRequestedAccuracy) {
  Accuracy a = Measure(kLogistic, GetParam(), 1e-7, 1e-9, {"Y"}, LogisticExact);
  EXPECT_GT(a.steps, 0);
  EXPECT_LE(a.worst_error, static_cast<double>(a.steps) * a.worst_bound)
      << a.steps << " steps, bound " << a.worst_bound;
  if (GetParam() == "RKS" || GetParam() == "MILNE") {
    EXPECT_LE(a.worst_error, a.worst_bound);
  }
}

TEST_P(VariableStep, OscillatorWithinTheRequestedAccuracy) {
  Accuracy a = Measure(kOscillator, GetParam(), 1e-7, 1e-9, {"X", "XDOT"}, OscillatorExact);
  EXPECT_LE(a.worst_error, static_cast<double>(a.steps) * a.worst_bound)
      << a.steps << " steps, bound " << a.worst_bound;
  if (GetParam() == "RKS" || GetParam() == "MILNE") {
    EXPECT_LE(a.worst_error, a.worst_bound);
  }
}

TEST_P(VariableStep, TighterTolerancesGiveSmallerErrorsWithMoreSteps) {
  Accuracy loose = Measure(kOscillator, GetParam(), 1e-4, 1e-6, {"X", "XDOT"}, OscillatorExact);
  Accuracy tight = Measure(kOscillator, GetParam(), 1e-8, 1e-10, {"X", "XDOT"}, OscillatorExact);
  EXPECT_LT(tight.worst_error, loose.worst_error / 30.0)
      << "loose " << loose.worst_error << ", tight " << tight.worst_error;
  EXPECT_GT(tight.steps, loose.steps);
}

INSTANTIATE_TEST_SUITE_P(Methods, VariableStep,
                         ::testing::Values("RKS", "MILNE", "STIFF", "CVODE", "CVODEADAMS"));

// ---- DELMAX, first step, tolerance cards ----

constexpr const char* kRamp = R"(TITLE A STRAIGHT LINE
Y = INTGRL(0.0, 1.0)
TIMER FINTIM=1.0, PRDEL=0.5, DELMAX=0.01
PRINT Y
END
STOP
)";

TEST(VariableStep, NoStepIsLongerThanDelmax) {
  // Y' = 1 has no error at all: only DELMAX keeps the steps short.
  for (const char* method : {"RKS", "MILNE", "STIFF", "CVODE"}) {
    Options options;
    options.method = method;
    Interpreter in(options);
    ASSERT_TRUE(in.LoadString("ramp.csmp", kRamp));
    runtime::SeriesRecorder recorder;
    runtime::RunStats stats;
    ASSERT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
    EXPECT_GE(stats.steps, 100) << method;
    EXPECT_NEAR(recorder.runs().front().values("Y").back(), 1.0, 1e-12) << method;
  }
}

TEST(VariableStep, RksStartsWithTheOutputIntervalAndLandsOnEveryOutputPoint) {
  // Y' = 1 has no error: RKS's first trial step is min(PRDEL, OUTDEL) = 0.3,
  // it is never halved, and each step ends on an output point.
  Options options;
  options.method = "RKS";
  Interpreter in(options);
  ASSERT_TRUE(in.LoadString("line.csmp", "Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=0.9, PRDEL=0.3\nPRINT Y\nEND\n"));
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  ASSERT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  EXPECT_EQ(stats.steps, 3);
  EXPECT_EQ(stats.method.rejected, 0);
  const runtime::Series& s = recorder.runs().front();
  ASSERT_EQ(s.times.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(s.values("Y")[k], 0.3 * static_cast<double>(k), 1e-15);
}

TEST(ToleranceCards, NamesMustBeIntegratorOutputs) {
  RunOutput out = RunText("Y = INTGRL(1.0, -Y)\nZ = 2.0*Y\nRELERR Z=1.0E-5\nTIMER FINTIM=1.0\nPRINT Y\nEND\n");
  EXPECT_EQ(out.status, runtime::RunStatus::InputError);
  EXPECT_NE(out.diagnostics.find("E1050"), std::string::npos) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("test.csmp:3:8: "), std::string::npos) << out.diagnostics;
}

struct TwoRuns {
  long long steps = 0;
  double error1 = 0.0, error2 = 0.0;  // |Y1(1) - exp(-1)|, |Y2(1) - exp(-1)|
};

TwoRuns TwoDecays(const std::string& cards) {
  std::string text = "Y1 = INTGRL(1.0, -Y1)\nY2 = INTGRL(1.0, -Y2)\n" + cards +
                     "TIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y1, Y2\nEND\n";
  Options options;
  options.method = "RKS";
  Interpreter in(options);
  EXPECT_TRUE(in.LoadString("two.csmp", text)) << in.RenderDiagnostics();
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  EXPECT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  const runtime::Series& s = recorder.runs().front();
  return TwoRuns{stats.steps, std::abs(s.values("Y1").back() - std::exp(-1.0)),
             std::abs(s.values("Y2").back() - std::exp(-1.0))};
}

TEST(ToleranceCards, ANamelessValueIsTheDefaultAndANamedOneBindsOneIntegrator) {
  TwoRuns defaults = TwoDecays("");
  TwoRuns loose = TwoDecays("RELERR 1.0E-2\nABSERR 1.0E-2\n");
  TwoRuns tight_y2 = TwoDecays("RELERR 1.0E-2\nABSERR 1.0E-2, Y2=1.0E-12\nRELERR Y2=1.0E-12\n");
  // Looser defaults than RELERR 1E-4, ABSERR 1E-3: fewer steps.
  EXPECT_LT(loose.steps, defaults.steps);
  // One integrator's tight bound controls the (shared) step.
  EXPECT_GT(tight_y2.steps, 10 * loose.steps);
  EXPECT_LT(tight_y2.error2, 1e-12);
  EXPECT_GT(loose.error2, 1e-6);
}

TEST(ToleranceCards, MalformedCardsAreSyntaxErrors) {
  for (const char* card : {"RELERR", "RELERR X=", "ABSERR X 1.0", "RELERR X=-1.0"}) {
    std::string text = std::string("X = INTGRL(1.0, -X)\n") + card + "\nTIMER FINTIM=1.0\nEND\n";
    RunOutput out = RunText(text);
    EXPECT_FALSE(out.loaded) << card;
  }
}

}  // namespace
}  // namespace intgrl::testing
