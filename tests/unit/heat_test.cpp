// examples/heat/heat.csmp, the 1-D heat equation of the large-model
// benchmark (docs/performance.md, "Large models"), against its analytic
// solution.
//
// u' = K u'' on 0 < x < XL with u = 0 at both ends, discretised on NC
// interior points x_i = i*dx, dx = XL/(NC+1), by the second difference. The
// start u_i = sin(pi x_i/XL) is an eigenvector of the second-difference
// matrix: its eigenvalue is -lambda with
//   lambda = 4K/dx^2 sin^2(pi dx/(2 XL))
// (the semi-discrete problem's mode 1, in closed form), so
//   u_i(t) = sin(pi x_i/XL) exp(-lambda t)
// exactly for the listing's ODE system. The continuous problem's mode
// decays as exp(-K (pi/XL)^2 t); lambda differs from K (pi/XL)^2 by
// K pi^4 dx^2/(12 XL^4) to first order, which the last test checks.
#include <cmath>
#include <string>

#include "tests/support/heat_listing.h"

namespace intgrl::testing {
namespace {

constexpr double kPi = 3.14159265358979;  // intgrl's PI, which the listing uses

// The listing with NC interior points, every U(i) printed.
std::string AllCellsListing(int n) {
  return HeatListing(n, "U1,U(1-" + std::to_string(n) + ")");
}

double Lambda(int n) {
  const double dx = 1.0 / (n + 1);
  const double s = std::sin(kPi * dx / 2.0);
  return 4.0 / (dx * dx) * s * s;
}

double Exact(int n, int i, double t) {
  const double dx = 1.0 / (n + 1);
  return std::sin(kPi * i * dx) * std::exp(-Lambda(n) * t);
}

// Every cell at every printed time against the closed form, within `tol`
// of the amplitude 1.
void ExpectModeDecay(const RunOutput& out, int n, double tol) {
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  ASSERT_EQ(s.times.size(), 3u);  // 0, 0.05, 0.1
  for (std::size_t r = 0; r < s.times.size(); ++r) {
    for (int i = 1; i <= n; ++i) {
      const std::string name = "U(" + std::to_string(i) + ")";
      EXPECT_NEAR(s.rows[r][s.column(name)], Exact(n, i, s.times[r]), tol) << name << " at " << s.times[r];
    }
  }
  EXPECT_DOUBLE_EQ(Last(s, "U1"), Last(s, "U(1)"));
}

// RK5 with DELT = 2E-5: lambda*DELT = 2E-4 and the largest eigenvalue
// 4K/dx^2 = 484 times DELT is 0.01, so the truncation error (about
// (lambda*DELT)^6/720 per step) is far below rounding; what is left is the
// rounding of 5,000 steps.
TEST(HeatEquation, Rk5FollowsTheSemiDiscreteModeAtTenCells) {
  ExpectModeDecay(RunText(AllCellsListing(10)), 10, 1e-12);
}

// CVODE's BDF to RELERR 1E-8, ABSERR 1E-12: its global error is a small
// multiple of the tolerance.
TEST(HeatEquation, CvodeFollowsTheSemiDiscreteModeAtTenCells) {
  ExpectModeDecay(RunText(AllCellsListing(10), {{"RELERR", 1e-8}, {"ABSERR", 1e-12}}, "CVODE"), 10, 1e-6);
}

// With more cells the semi-discrete rate approaches the continuous
// K*pi^2: at NC = 100 the mode at t = 0.1 is exp(-pi^2 * 0.1) times the
// start to within the rate's error 0.1*pi^4*dx^2/12 = 8.0E-5 (relative),
// and RK5 reproduces the discrete rate.
TEST(HeatEquation, ApproachesTheContinuousDecayAsCellsAreAdded) {
  const int n = 100;
  RunOutput out = RunText(AllCellsListing(n));
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  const double dx = 1.0 / (n + 1);
  const int mid = 50;
  const double start = std::sin(kPi * mid * dx);
  const double continuous = start * std::exp(-kPi * kPi * 0.1);
  const double relative_gap = 0.1 * std::pow(kPi, 4) * dx * dx / 12.0;
  const double got = Last(s, "U(50)");
  EXPECT_NEAR(got, Exact(n, mid, 0.1), 1e-12);
  EXPECT_NEAR(got / continuous - 1.0, relative_gap, 0.01 * relative_gap);
}

}  // namespace
}  // namespace intgrl::testing
