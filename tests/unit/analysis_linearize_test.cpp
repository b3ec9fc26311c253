// Linearization and modes against closed forms: a mass-spring-damper, a
// pendulum at rest (hanging and inverted), the thesis gimbal without
// friction (A and B by hand from its equations), and a nonlinear system of
// two inputs and two outputs for B, C and D.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "runtime/analysis/linear_model.h"
#include "runtime/analysis/modes.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using analysis::LinearModel;

struct Linearized {
  bool ok = false;
  LinearModel model;
  std::string diagnostics;
  lang::DiagnosticSink diags;
};

Linearized LinearizeFile(const std::string& file, const std::vector<std::string>& inputs,
                         const std::vector<std::string>& outputs, double at = 0.0,
                         std::map<std::string, double> overrides = {}) {
  Linearized out;
  Options options;
  options.overrides = std::move(overrides);
  Interpreter in(options);
  if (!in.LoadFile(SourcePath(file))) {
    out.diagnostics = in.RenderDiagnostics();
    return out;
  }
  analysis::OperatingPoint point;
  analysis::PointRequest request;
  request.at = at;
  out.ok = analysis::FindOperatingPoint(in, request, point, out.diags) &&
           analysis::Linearize(in, point, analysis::LinearizeRequest{inputs, outputs}, out.model, out.diags);
  for (const lang::Diagnostic& d : out.diags.all()) out.diagnostics += lang::Render(d, in.sources());
  return out;
}

int Index(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return static_cast<int>(k);
  }
  ADD_FAILURE() << name << " is not among the names";
  return 0;
}

// A(d/dt of row, column) by state names.
double AAt(const LinearModel& m, const std::string& row, const std::string& col) {
  return m.a(Index(m.states, row), Index(m.states, col));
}

TEST(AnalysisLinearize, MassSpringDamperMatrices) {
  // dX/dt = V, dV/dt = (F - C V - K X)/M with M = 2, C = 0.8, K = 8.
  Linearized r = LinearizeFile("tests/analysis/mass_spring_damper.csmp", {"F"}, {"X", "A"});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  const LinearModel& m = r.model;
  EXPECT_NEAR(AAt(m, "X", "X"), 0.0, 1e-9);
  EXPECT_NEAR(AAt(m, "X", "V"), 1.0, 1e-9);
  EXPECT_NEAR(AAt(m, "V", "X"), -8.0 / 2.0, 1e-9);
  EXPECT_NEAR(AAt(m, "V", "V"), -0.8 / 2.0, 1e-9);
  EXPECT_NEAR(m.b(Index(m.states, "V"), 0), 1.0 / 2.0, 1e-9);
  EXPECT_NEAR(m.b(Index(m.states, "X"), 0), 0.0, 1e-9);
  // Outputs: X itself, and the acceleration A = dV/dt.
  EXPECT_NEAR(m.c(0, Index(m.states, "X")), 1.0, 1e-9);
  EXPECT_NEAR(m.c(1, Index(m.states, "X")), -4.0, 1e-9);
  EXPECT_NEAR(m.c(1, Index(m.states, "V")), -0.4, 1e-9);
  EXPECT_NEAR(m.d(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(m.d(1, 0), 0.5, 1e-9);
  // A smooth model without IFs or memory: nothing makes it local.
  EXPECT_TRUE(r.diags.all().empty()) << r.diagnostics;
}

TEST(AnalysisLinearize, MassSpringDamperModes) {
  // s^2 + (C/M) s + K/M: wn = sqrt(K/M) = 2, zeta = C/(2 sqrt(K M)) = 0.1,
  // lambda = -zeta wn +- j wn sqrt(1 - zeta^2) = -0.2 +- j 1.98997487...
  Linearized r = LinearizeFile("tests/analysis/mass_spring_damper.csmp", {}, {});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  std::vector<analysis::Mode> modes = analysis::Modes(r.model.a);
  ASSERT_EQ(modes.size(), 2u);
  const double wd = 2.0 * std::sqrt(1.0 - 0.01);
  EXPECT_NEAR(modes[0].eigenvalue.real(), -0.2, 1e-6);
  EXPECT_NEAR(modes[0].eigenvalue.imag(), wd, 1e-6);
  EXPECT_NEAR(modes[1].eigenvalue.imag(), -wd, 1e-6);
  for (const analysis::Mode& mode : modes) {
    EXPECT_NEAR(mode.natural_frequency, 2.0, 1e-6);
    EXPECT_NEAR(mode.damping, 0.1, 1e-6);
  }
}

TEST(AnalysisLinearize, PendulumHangingAtRest) {
  // TH = 0: dW/dt = -(G/L) TH - (B/(M L^2)) W: undamped (B = 0),
  // lambda = +- j sqrt(G/L) = +- j 2.21472346..., zeta = 0.
  Linearized r = LinearizeFile("tests/analysis/pendulum.csmp", {"T"}, {"TH"});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_NEAR(AAt(r.model, "W", "TH"), -9.81 / 2.0, 1e-9);
  EXPECT_NEAR(r.model.b(Index(r.model.states, "W"), 0), 1.0 / 4.0, 1e-9);
  std::vector<analysis::Mode> modes = analysis::Modes(r.model.a);
  ASSERT_EQ(modes.size(), 2u);
  const double w = std::sqrt(9.81 / 2.0);
  EXPECT_NEAR(modes[0].eigenvalue.real(), 0.0, 1e-6);
  EXPECT_NEAR(modes[0].eigenvalue.imag(), w, 1e-6);
  EXPECT_NEAR(modes[1].eigenvalue.imag(), -w, 1e-6);
  EXPECT_NEAR(modes[0].natural_frequency, w, 1e-6);
  EXPECT_NEAR(modes[0].damping, 0.0, 1e-6);
}

TEST(AnalysisLinearize, PendulumInvertedAtRest) {
  // TH = PI: SIN's slope is COS(PI) = -1, so dW/dt = +(G/L) TH': a saddle,
  // lambda = +- sqrt(G/L), the unstable one with zeta = -1.
  Linearized r = LinearizeFile("tests/analysis/pendulum.csmp", {}, {}, 0.0, {{"TH0", std::numbers::pi}});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_NEAR(AAt(r.model, "W", "TH"), 9.81 / 2.0, 1e-8);
  std::vector<analysis::Mode> modes = analysis::Modes(r.model.a);
  ASSERT_EQ(modes.size(), 2u);
  const double w = std::sqrt(9.81 / 2.0);
  double lo = std::min(modes[0].eigenvalue.real(), modes[1].eigenvalue.real());
  double hi = std::max(modes[0].eigenvalue.real(), modes[1].eigenvalue.real());
  EXPECT_NEAR(lo, -w, 1e-6);
  EXPECT_NEAR(hi, w, 1e-6);
  EXPECT_NEAR(modes[0].eigenvalue.imag(), 0.0, 1e-6);
  for (const analysis::Mode& mode : modes) EXPECT_NEAR(std::fabs(mode.damping), 1.0, 1e-6);
}

TEST(AnalysisLinearize, TwoInputsTwoOutputsBCD) {
  // The values derived by hand in the listing's header comment.
  Linearized r = LinearizeFile("tests/analysis/two_by_two.csmp", {"U1", "U2"}, {"Y1", "Y2"});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  const LinearModel& m = r.model;
  const int x1 = Index(m.states, "X1"), x2 = Index(m.states, "X2");
  EXPECT_NEAR(m.a(x1, x1), -1.2, 1e-8);
  EXPECT_NEAR(m.a(x1, x2), 2.1, 1e-8);
  EXPECT_NEAR(m.a(x2, x1), 0.0, 1e-8);
  EXPECT_NEAR(m.a(x2, x2), -4.0, 1e-8);
  EXPECT_NEAR(m.b(x1, 0), 3.0, 1e-8);
  EXPECT_NEAR(m.b(x1, 1), 0.0, 1e-8);
  EXPECT_NEAR(m.b(x2, 0), -0.5, 1e-8);
  EXPECT_NEAR(m.b(x2, 1), 5.0, 1e-8);
  EXPECT_NEAR(m.c(0, x1), 1.0, 1e-8);
  EXPECT_NEAR(m.c(0, x2), 0.0, 1e-8);
  EXPECT_NEAR(m.c(1, x1), 2.0, 1e-8);
  EXPECT_NEAR(m.c(1, x2), -1.0, 1e-8);
  EXPECT_NEAR(m.d(0, 0), 0.0, 1e-8);
  EXPECT_NEAR(m.d(0, 1), 7.0, 1e-8);
  EXPECT_NEAR(m.d(1, 0), 3.0, 1e-8);
  EXPECT_NEAR(m.d(1, 1), 1.0, 1e-8);
}

// The thesis gimbal (Appendix A, PD, step) without friction (MU = 0) and
// balanced loads aside (ZM = 0 makes Z2DOT = 0): with J = IM + SM*R**2,
// R**2 = Y0**2 + Z0**2 = 0.05 and K2 = SQRT(8*IM*K1) from INITIAL,
//   THDOT' = (K1*(THCOM - TH) - K2*THDOT)/J,  TH' = THDOT,  Y' = THCOM - TH,
// THCOM = THMAX set in DYNAMIC.
constexpr double kIm = 0.0037, kSm = 0.0003, kK1 = 15.0;
const double kJ = kIm + kSm * 0.05;
const double kK2 = std::sqrt(8.0 * kIm * kK1);

TEST(AnalysisLinearize, ThesisGimbalWithoutFriction) {
  Linearized r = LinearizeFile("examples/thesis/appendix_a_pd_step.csmp", {"THMAX", "K1"}, {"THE"}, 0.0,
                               {{"MU", 0.0}});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  const LinearModel& m = r.model;
  const int w = Index(m.states, "THDOT"), th = Index(m.states, "TH"), y = Index(m.states, "Y");
  EXPECT_NEAR(m.a(w, w), -kK2 / kJ, 1e-6);
  EXPECT_NEAR(m.a(w, th), -kK1 / kJ, 1e-5);
  EXPECT_NEAR(m.a(w, y), 0.0, 1e-9);
  EXPECT_NEAR(m.a(th, w), 1.0, 1e-9);
  EXPECT_NEAR(m.a(th, th), 0.0, 1e-9);
  EXPECT_NEAR(m.a(y, th), -1.0, 1e-9);
  EXPECT_NEAR(m.a(y, w), 0.0, 1e-9);
  // THMAX enters through DYNAMIC's THCOM = THMAX.
  EXPECT_NEAR(m.b(w, 0), kK1 / kJ, 1e-5);
  EXPECT_NEAR(m.b(y, 0), 1.0, 1e-9);
  // K1 at TIME 0: THE = THMAX = 0.2 and THDOT = 0, so dTHDOT'/dK1 = THE/J.
  EXPECT_NEAR(m.b(w, 1), 0.2 / kJ, 1e-6);
  EXPECT_NEAR(m.c(0, th), -1.0, 1e-9);
  EXPECT_NEAR(m.d(0, 0), 1.0, 1e-9);
  // The friction IFs are still there: the result is local, and said so.
  EXPECT_TRUE(Has(r.diagnostics, "W1091")) << r.diagnostics;
  EXPECT_TRUE(Has(r.diagnostics, "THS")) << r.diagnostics;
  // J s^2 + K2 s + K1 and Y's integrator (eigenvalue 0): zeta = K2/(2 sqrt(K1 J)).
  std::vector<analysis::Mode> modes = analysis::Modes(m.a);
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_NEAR(std::abs(modes[0].eigenvalue), 0.0, 1e-9);
  const double disc = std::sqrt(kK2 * kK2 - 4.0 * kJ * kK1);
  const double slow = (-kK2 + disc) / (2.0 * kJ), fast = (-kK2 - disc) / (2.0 * kJ);
  EXPECT_NEAR(modes[1].eigenvalue.real(), slow, 1e-6 * std::fabs(slow));
  EXPECT_NEAR(modes[2].eigenvalue.real(), fast, 1e-6 * std::fabs(fast));
  EXPECT_NEAR(modes[1].damping, 1.0, 1e-9);  // real and stable
}

// examples/seeker/actuator.csmp without friction or saturation: the gimbal
// J*s**2*TH = TX, the current loop (TAUI*s + 1)*TX = K1*(THCOM-TH) - K2*WGY
// and the rate gyro (s**2 + 2*ZG*WG*s + WG**2)*WGY = WG**2*s*TH close to
//   J*s**2*(TAUI*s+1)*(s**2+2*ZG*WG*s+WG**2) + K1*(s**2+2*ZG*WG*s+WG**2)
//     + K2*WG**2*s = 0,
// a quintic; its roots (Eigen, the companion matrix) are the linearized
// listing's eigenvalues, to 1e-6 of their size.
TEST(AnalysisLinearize, SeekerActuatorPolesAreTheClosedLoopPolynomials) {
  Linearized r = LinearizeFile("examples/seeker/actuator.csmp", {"THMAX"}, {"THE"}, 0.0,
                               {{"MU", 0.0}, {"TXMAX", 1000.0}});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  const double j = 0.0037 + 0.0003 * 0.05, k1 = 15.0, k2 = std::sqrt(8 * 0.0037 * 15.0);
  const double tau = 0.001, wg = 1256.6, zg = 0.7;
  // Coefficients of s**5 ... s**0.
  const double b1 = 2 * zg * wg, b0 = wg * wg;
  const std::vector<double> p = {j * tau, j * (1 + tau * b1), j * (b1 + tau * b0), j * b0 + k1, k1 * b1 + k2 * b0,
                                 k1 * b0};
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(5, 5);
  for (int k = 0; k < 5; ++k) companion(0, k) = -p[k + 1] / p[0];
  for (int k = 1; k < 5; ++k) companion(k, k - 1) = 1.0;
  std::vector<std::complex<double>> roots;
  for (const auto& e : Eigen::VectorXcd(companion.eigenvalues())) roots.push_back(e);
  std::vector<analysis::Mode> modes = analysis::Modes(r.model.a);
  ASSERT_EQ(modes.size(), 5u);
  for (const analysis::Mode& m : modes) {
    double nearest = 1e300;
    for (const auto& root : roots) nearest = std::min(nearest, std::abs(root - m.eigenvalue));
    EXPECT_LT(nearest, 1e-6 * std::abs(m.eigenvalue)) << m.eigenvalue;
  }
}

TEST(AnalysisLinearize, ThesisGimbalAtLaterTimeSeesInitialThroughK1) {
  // At TIME 0.05 THDOT is not zero, and K2 = SQRT(8*IM*K1) depends on K1
  // (INITIAL): dTHDOT'/dK1 = (THE - dK2/dK1 * THDOT)/J, dK2/dK1 = 4*IM/K2.
  // THE and THDOT are the run's values at the point.
  Options options;
  options.overrides = {{"MU", 0.0}};
  Interpreter in(options);
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_a_pd_step.csmp")));
  lang::DiagnosticSink diags;
  analysis::OperatingPoint point;
  analysis::PointRequest request;
  request.at = 0.05;
  ASSERT_TRUE(analysis::FindOperatingPoint(in, request, point, diags));
  EXPECT_DOUBLE_EQ(point.time, 0.05);
  LinearModel m;
  ASSERT_TRUE(analysis::Linearize(in, point, analysis::LinearizeRequest{{"K1"}, {}}, m, diags));
  const double the = point.slots[in.program().find("THE")];
  const double thdot = point.slots[in.program().find("THDOT")];
  EXPECT_GT(std::fabs(thdot), 0.1);
  const double expected = (the - 4.0 * kIm / kK2 * thdot) / kJ;
  EXPECT_NEAR(m.b(Index(m.states, "THDOT"), 0), expected, 1e-6 * std::fabs(expected));
}

TEST(AnalysisLinearize, AtTimeMatchesTheRunsState) {
  // The point at --at 0.5 is the run's own state there: with a fixed step
  // (RK5, DELT = 0.01) the run to FINTIM = 0.5 takes the same steps as the
  // first half of the run to 1.0, so X is the same, bit for bit, as in that
  // run's row at 0.5.
  RunOutput run = RunFile("tests/analysis/mass_spring_damper.csmp", {{"X0", 1.0}}, "RK5");
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  Options options;
  options.overrides = {{"X0", 1.0}};
  options.method = "RK5";
  Interpreter in(options);
  ASSERT_TRUE(in.LoadFile(SourcePath("tests/analysis/mass_spring_damper.csmp")));
  lang::DiagnosticSink diags;
  analysis::OperatingPoint point;
  analysis::PointRequest request;
  request.at = 0.5;
  ASSERT_TRUE(analysis::FindOperatingPoint(in, request, point, diags));
  EXPECT_EQ(point.time, 0.5);
  EXPECT_EQ(point.slots[in.program().find("X")], ValueAt(run.runs[0], "X", 0.5));
  EXPECT_LT(point.slots[in.program().find("X")], 1.0);  // it has moved
}

TEST(AnalysisLinearize, SwitchAtACornerIsReported) {
  // LIMIT at its corner: the slopes on either side of X = 1 are 1 and 0.
  const char* text = R"(TITLE CORNER
PARAM P=1.0
      Z = LIMIT(-1.0, P, X)
      X = INTGRL(1.0, -Z)
TIMER FINTIM=1.0, DELT=0.1
PRINT X
END
STOP
)";
  Interpreter in;
  ASSERT_TRUE(in.LoadString("corner.csmp", text)) << in.RenderDiagnostics();
  lang::DiagnosticSink diags;
  analysis::OperatingPoint point;
  ASSERT_TRUE(analysis::FindOperatingPoint(in, {}, point, diags));
  LinearModel m;
  ASSERT_TRUE(analysis::Linearize(in, point, {}, m, diags));
  EXPECT_NEAR(m.a(0, 0), -0.5, 1e-9);  // the average of -1 and 0
  bool reported = false;
  for (const lang::Diagnostic& d : diags.all()) {
    reported = reported || (d.code == lang::DiagCode::LocalLinearization && Has(d.message, "not smooth in X"));
  }
  EXPECT_TRUE(reported);
}

}  // namespace
}  // namespace intgrl::testing
