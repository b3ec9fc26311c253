// The fixed-step methods: RECT, TRAPZ, ADAMS, SIMP, RKSFX, RKSDP, RK5.
//
// Each method's order of convergence is measured on Y' = -Y (solution
// exp(-t)) and on the linear oscillator X'' = -X (cos t, -sin t; the error
// of the whole state is measured, so that one component passing near zero
// cannot hide it): as DELT halves, the error must shrink by 2^order. The
// orders are those of csmp-language.md 5.3 and docs/methods.md: 1 (RECT),
// 2 (TRAPZ, ADAMS, SIMP as defined there), 4 (RKSFX, RKSDP), 5 (RK5). Each
// method's first steps are also checked against the formula worked by hand,
// and its evaluation count per step against its stage count.
#include <cmath>

#include "tests/support/run_helpers.h"
#include "tests/support/test_listings.h"

namespace intgrl::testing {
namespace {

constexpr const char* kDecay = kDecayListing;
constexpr const char* kOscillator = kOscillatorListing;

// The last row of a run that must succeed.
std::vector<double> LastRow(const char* listing, const std::string& method, double delt,
                            const std::vector<std::string>& names) {
  RunOutput out = RunText(listing, {{"DELT", delt}}, method);
  EXPECT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  std::vector<double> row;
  if (out.runs.empty()) return row;
  const runtime::Series& s = out.runs.front();
  for (const std::string& n : names) row.push_back(s.rows.back()[s.column(n)]);
  return row;
}

double DecayError(const std::string& method, double delt) {
  return std::abs(LastRow(kDecay, method, delt, {"Y"}).at(0) - std::exp(-1.0));
}

double OscillatorError(const std::string& method, double delt) {
  std::vector<double> r = LastRow(kOscillator, method, delt, {"X", "XDOT"});
  return std::hypot(r.at(0) - std::cos(2.0), r.at(1) + std::sin(2.0));
}

struct OrderCase {
  std::string method;
  int order;
  double coarse;  // a DELT coarse enough that rounding does not hide the error
};

class FixedStepOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(FixedStepOrder, DecayErrorShrinksBy2ToTheOrder) {
  const OrderCase& c = GetParam();
  double e1 = DecayError(c.method, c.coarse);
  double e2 = DecayError(c.method, c.coarse / 2);
  double e3 = DecayError(c.method, c.coarse / 4);
  EXPECT_NEAR(std::log2(e2 / e3), c.order, 0.1) << "errors " << e1 << " " << e2 << " " << e3;
  EXPECT_NEAR(std::log2(e1 / e2), c.order, 0.25);
}

TEST_P(FixedStepOrder, OscillatorErrorShrinksBy2ToTheOrder) {
  const OrderCase& c = GetParam();
  double e1 = OscillatorError(c.method, c.coarse);
  double e2 = OscillatorError(c.method, c.coarse / 2);
  double e3 = OscillatorError(c.method, c.coarse / 4);
  EXPECT_NEAR(std::log2(e2 / e3), c.order, 0.15) << "errors " << e1 << " " << e2 << " " << e3;
}

INSTANTIATE_TEST_SUITE_P(
    Methods, FixedStepOrder,
    ::testing::Values(OrderCase{"RECT", 1, 0.01}, OrderCase{"TRAPZ", 2, 0.05},
                      OrderCase{"ADAMS", 2, 0.05}, OrderCase{"SIMP", 2, 0.05},
                      OrderCase{"RKSFX", 4, 0.1}, OrderCase{"RKSDP", 4, 0.1},
                      OrderCase{"RK5", 5, 0.1}),
    [](const auto& info) { return info.param.method; });

// ---- the formulas, step by step ----

// The Y values of Y' = -Y at every output point with DELT = PRDEL = 0.125.
std::vector<double> DecaySteps(const std::string& method) {
  RunOutput out = RunText(kDecay, {{"DELT", 0.125}, {"PRDEL", 0.125}}, method);
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  return out.runs.empty() ? std::vector<double>{} : out.runs.front().values("Y");
}

TEST(Trapz, IsHeunsMethod) {
  // Yp = Y + h*(-Y); Y1 = Y + h/2*(-Y - Yp).
  std::vector<double> got = DecaySteps("TRAPZ");
  ASSERT_EQ(got.size(), 9u);
  double y = 1.0, h = 0.125;
  for (std::size_t n = 1; n < got.size(); ++n) {
    double yp = y + h * (-y);
    y = y + h / 2.0 * (-y + -yp);
    EXPECT_DOUBLE_EQ(got[n], y) << "step " << n;
  }
}

TEST(Adams, IsAdamsBashforthStartedByHeun) {
  // Step 1 is Heun's; then Y(n+1) = Y(n) + h/2*(3X(n) - X(n-1)).
  std::vector<double> got = DecaySteps("ADAMS");
  ASSERT_EQ(got.size(), 9u);
  double h = 0.125;
  std::vector<double> y{1.0};
  double yp = 1.0 + h * (-1.0);
  y.push_back(1.0 + h / 2.0 * (-1.0 - yp));
  for (std::size_t n = 1; n + 1 < got.size(); ++n) {
    y.push_back(y[n] + h / 2.0 * (3.0 * (-y[n]) - (-y[n - 1])));
  }
  for (std::size_t n = 1; n < got.size(); ++n) EXPECT_DOUBLE_EQ(got[n], y[n]) << "step " << n;
}

TEST(Simp, IsSimpsonsRuleOnEulerHalfSteps) {
  // Ym = Y + h/2*X1, Ye = Ym + h/2*X2, Y1 = Y + h/6*(X1 + 4*X2 + X3).
  std::vector<double> got = DecaySteps("SIMP");
  ASSERT_EQ(got.size(), 9u);
  double y = 1.0, h = 0.125;
  for (std::size_t n = 1; n < got.size(); ++n) {
    double x1 = -y;
    double ym = y + h / 2.0 * x1;
    double x2 = -ym;
    double ye = ym + h / 2.0 * x2;
    double x3 = -ye;
    y = y + h / 6.0 * (x1 + 4.0 * x2 + x3);
    EXPECT_DOUBLE_EQ(got[n], y) << "step " << n;
  }
}

TEST(Rksdp, IsTheSameFormulaAsRksfx) {
  EXPECT_EQ(DecaySteps("RKSDP"), DecaySteps("RKSFX"));
}

// ---- evaluations per step ----

long long EvaluationsPerRun(const std::string& method) {
  Options options;
  options.method = method;
  options.overrides = {{"DELT", 0.125}, {"PRDEL", 0.125}};
  Interpreter in(options);
  EXPECT_TRUE(in.LoadString("decay.csmp", kDecay));
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  EXPECT_EQ(in.Run(recorder, &stats), runtime::RunStatus::Ok);
  EXPECT_EQ(stats.steps, 8);
  return stats.evaluations;
}

TEST(FixedStep, EvaluationsPerStepAreTheStagesPlusTheKeepPoint) {
  // 8 steps; the model is evaluated at every stage (8 per stage), and once
  // more at every accepted point (9 points, TIME 0 included), which in this
  // CSMP III deck are all output rows, so the row's evaluation is not the
  // next step's first stage (structure_test.cpp).
  EXPECT_EQ(EvaluationsPerRun("RECT"), 9 + 8);
  EXPECT_EQ(EvaluationsPerRun("TRAPZ"), 9 + 2 * 8);
  EXPECT_EQ(EvaluationsPerRun("SIMP"), 9 + 3 * 8);
  EXPECT_EQ(EvaluationsPerRun("RKSFX"), 9 + 4 * 8);
  EXPECT_EQ(EvaluationsPerRun("RK5"), 9 + 6 * 8);
  EXPECT_EQ(EvaluationsPerRun("ADAMS"), 9 + 8 + 1);  // only the Heun starter has a second stage
}

// ---- names ----

TEST(MethodNames, UnknownAndAmbiguousNamesAreRefused) {
  for (const char* name : {"CENTRL", "FROB", "RK", "CVOD"}) {
    RunOutput out = RunText(kDecay, {}, name);
    EXPECT_EQ(out.status, runtime::RunStatus::InputError) << name;
    EXPECT_NE(out.diagnostics.find("E1010"), std::string::npos) << name << out.diagnostics;
  }
}

}  // namespace
}  // namespace intgrl::testing
