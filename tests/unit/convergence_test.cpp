// Convergence order of the fixed-step methods on Y' = -Y, Y(0) = 1, whose
// solution is exp(-t): as DELT halves, the error at t = 1 must shrink by
// 2^order (RECT 1, RKSFX 4, RK5 5). Also checks a linear oscillator
// (X'' = -X), so that a method that is only right for one equation fails.
#include <cmath>

#include "tests/support/run_helpers.h"
#include "tests/support/test_listings.h"

namespace intgrl::testing {
namespace {

constexpr const char* kDecay = kDecayListing;
constexpr const char* kOscillator = kOscillatorListing;

double ErrorAtEnd(const char* listing, const std::string& method, double delt, double exact,
                  const std::string& var) {
  RunOutput out = RunText(listing, {{"DELT", delt}}, method);
  EXPECT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  if (out.runs.empty()) return NAN;
  const runtime::Series& s = out.runs.front();
  return std::abs(s.rows.back()[s.column(var)] - exact);
}

struct OrderCase {
  std::string method;
  int order;
  double coarse;  // a DELT coarse enough that rounding does not hide the error
};

class ConvergenceOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(ConvergenceOrder, DecayHalvingDeltShowsTheOrder) {
  const OrderCase& c = GetParam();
  double e1 = ErrorAtEnd(kDecay, c.method, c.coarse, std::exp(-1.0), "Y");
  double e2 = ErrorAtEnd(kDecay, c.method, c.coarse / 2, std::exp(-1.0), "Y");
  double e3 = ErrorAtEnd(kDecay, c.method, c.coarse / 4, std::exp(-1.0), "Y");
  double p1 = std::log2(e1 / e2);
  double p2 = std::log2(e2 / e3);
  EXPECT_NEAR(p2, c.order, 0.1) << "errors " << e1 << " " << e2 << " " << e3;
  EXPECT_NEAR(p1, c.order, 0.25);
}

// The error of the whole state (X, XDOT) against (cos t, -sin t) at t = 2:
// one component alone can pass near zero and hide the order.
double OscillatorError(const std::string& method, double delt) {
  double ex = ErrorAtEnd(kOscillator, method, delt, std::cos(2.0), "X");
  double ev = ErrorAtEnd(kOscillator, method, delt, -std::sin(2.0), "XDOT");
  return std::hypot(ex, ev);
}

TEST_P(ConvergenceOrder, OscillatorHalvingDeltShowsTheOrder) {
  const OrderCase& c = GetParam();
  double e1 = OscillatorError(c.method, c.coarse);
  double e2 = OscillatorError(c.method, c.coarse / 2);
  double e3 = OscillatorError(c.method, c.coarse / 4);
  EXPECT_NEAR(std::log2(e2 / e3), c.order, 0.15) << "errors " << e1 << " " << e2 << " " << e3;
}

INSTANTIATE_TEST_SUITE_P(FixedStep, ConvergenceOrder,
                         ::testing::Values(OrderCase{"RECT", 1, 0.01}, OrderCase{"RKSFX", 4, 0.1},
                                           OrderCase{"RK5", 5, 0.1}),
                         [](const auto& info) { return info.param.method; });

// Exactness: RECT on Y' = -Y gives Y_n = (1 - DELT)^n exactly as arithmetic says.
TEST(Rect, IsExplicitEuler) {
  RunOutput out = RunText(kDecay, {{"DELT", 0.125}}, "RECT");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  double y = 1.0;
  for (int n = 0; n < 8; ++n) y = y + 0.125 * (-y);
  EXPECT_EQ(s.rows.back()[s.column("Y")], y);
}

}  // namespace
}  // namespace intgrl::testing
