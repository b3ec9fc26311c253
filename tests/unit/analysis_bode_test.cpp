// The frequency response, its margins and bandwidth against closed forms.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "runtime/analysis/frequency_response.h"
#include "runtime/analysis/loop_margins.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

constexpr double kPi = std::numbers::pi;

analysis::LinearModel LinearModelOf(const std::string& file, const std::string& input, const std::string& output,
                                    std::map<std::string, double> overrides = {}) {
  Options options;
  options.overrides = std::move(overrides);
  Interpreter in(options);
  EXPECT_TRUE(in.LoadFile(SourcePath(file))) << in.RenderDiagnostics();
  lang::DiagnosticSink diags;
  analysis::OperatingPoint point;
  analysis::LinearModel m;
  EXPECT_TRUE(analysis::FindOperatingPoint(in, {}, point, diags));
  EXPECT_TRUE(analysis::Linearize(in, point, analysis::LinearizeRequest{{input}, {output}}, m, diags));
  return m;
}

// G(jw) = 1/(K - M w^2 + j C w) from F to X.
TEST(AnalysisBode, MassSpringDamperMagnitudeAndPhase) {
  const double m = 2.0, c = 0.8, k = 8.0;
  analysis::LinearModel model = LinearModelOf("tests/analysis/mass_spring_damper.csmp", "F", "X");
  std::vector<analysis::FrequencyPoint> r = analysis::FrequencyResponse(model, 0, 0, 0.01, 10.0, 200);
  ASSERT_EQ(r.size(), 200u);
  EXPECT_DOUBLE_EQ(r.front().hz, 0.01);
  EXPECT_DOUBLE_EQ(r.back().hz, 10.0);
  for (const analysis::FrequencyPoint& p : r) {
    const double w = 2.0 * kPi * p.hz;
    const double re = k - m * w * w, im = c * w;
    const double db = -10.0 * std::log10(re * re + im * im);
    const double phase = -std::atan2(im, re) * 180.0 / kPi;  // 0 to -180, continuous
    EXPECT_NEAR(p.magnitude_db, db, 0.01) << p.hz;
    EXPECT_NEAR(p.phase_deg, phase, 0.1) << p.hz;
  }
}

TEST(AnalysisBode, MassSpringDamperBandwidth) {
  // |G| = |G(0)|/10^(3/20): with q = w^2,
  // M^2 q^2 + (C^2 - 2 K M) q + K^2 (1 - 10^(3/10)) = 0.
  const double m = 2.0, c = 0.8, k = 8.0;
  analysis::LinearModel model = LinearModelOf("tests/analysis/mass_spring_damper.csmp", "F", "X");
  std::vector<analysis::FrequencyPoint> r = analysis::FrequencyResponse(model, 0, 0, 0.01, 10.0, 200);
  analysis::LoopMargins margins = analysis::FindMargins(model, 0, 0, r);
  const double a = m * m, b = c * c - 2.0 * k * m, cc = k * k * (1.0 - std::pow(10.0, 0.3));
  const double q = (-b + std::sqrt(b * b - 4.0 * a * cc)) / (2.0 * a);
  ASSERT_TRUE(margins.bandwidth_hz.has_value());
  EXPECT_NEAR(*margins.bandwidth_hz, std::sqrt(q) / (2.0 * kPi), 1e-9);
  ASSERT_TRUE(margins.dc_gain_db.has_value());
  EXPECT_NEAR(*margins.dc_gain_db, 20.0 * std::log10(1.0 / k), 1e-9);
  // |G| < 1 everywhere (its peak is about 0.63) and the phase never reaches -180.
  EXPECT_FALSE(margins.phase.has_value());
  EXPECT_FALSE(margins.gain.has_value());
}

TEST(AnalysisBode, ThirdOrderLoopMargins) {
  // L = KL/(s (s+1) (s+2)), KL = 2. Phase crossover where
  // atan(w) + atan(w/2) = 90 deg, i.e. w^2/2 = 1: w = sqrt(2), |L| = KL/6, GM =
  // 20 log10 3. Gain crossover: KL = w sqrt(1+w^2) sqrt(4+w^2), solved here by
  // bisection; PM = 90 - atan(w) - atan(w/2).
  analysis::LinearModel model = LinearModelOf("tests/analysis/third_order_loop.csmp", "U", "X1");
  std::vector<analysis::FrequencyPoint> r = analysis::FrequencyResponse(model, 0, 0, 0.001, 10.0, 200);
  // The phase -90 - atan(w) - atan(w/2): near -90 at 0.001 Hz, near -270 at
  // 10 Hz, unwrapped (not +90) in between; |L| = KL/(w sqrt(1+w^2) sqrt(4+w^2)).
  for (const analysis::FrequencyPoint& p : r) {
    const double w = 2.0 * kPi * p.hz;
    EXPECT_NEAR(p.phase_deg, -90.0 - (std::atan(w) + std::atan(w / 2.0)) * 180.0 / kPi, 0.1) << p.hz;
    EXPECT_NEAR(p.magnitude_db, 20.0 * std::log10(2.0 / (w * std::sqrt(1 + w * w) * std::sqrt(4 + w * w))), 0.01);
  }
  analysis::LoopMargins margins = analysis::FindMargins(model, 0, 0, r);
  ASSERT_TRUE(margins.gain.has_value());
  EXPECT_NEAR(margins.gain->value, 20.0 * std::log10(3.0), 1e-6);
  EXPECT_NEAR(margins.gain->hz, std::sqrt(2.0) / (2.0 * kPi), 1e-8);
  double lo = 0.01, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double w = 0.5 * (lo + hi);
    (w * std::sqrt(1 + w * w) * std::sqrt(4 + w * w) < 2.0 ? lo : hi) = w;
  }
  const double wc = 0.5 * (lo + hi);
  ASSERT_TRUE(margins.phase.has_value());
  EXPECT_NEAR(margins.phase->hz, wc / (2.0 * kPi), 1e-8);
  EXPECT_NEAR(margins.phase->value, 90.0 - (std::atan(wc) + std::atan(wc / 2.0)) * 180.0 / kPi, 1e-6);
  // No finite DC gain (the integrator): no bandwidth.
  EXPECT_FALSE(margins.dc_gain_db.has_value());
  EXPECT_FALSE(margins.bandwidth_hz.has_value());
}

TEST(AnalysisBode, DampedPendulumTorqueToAngle) {
  // TH/T = (1/(M L^2)) / (s^2 + (B/(M L^2)) s + G/L), M = 1, L = 2, B = 0.8.
  analysis::LinearModel model = LinearModelOf("tests/analysis/pendulum.csmp", "T", "TH", {{"B", 0.8}});
  std::vector<analysis::FrequencyPoint> r = analysis::FrequencyResponse(model, 0, 0, 0.05, 5.0, 60);
  for (const analysis::FrequencyPoint& p : r) {
    const double w = 2.0 * kPi * p.hz;
    const double re = 9.81 / 2.0 - w * w, im = 0.8 / 4.0 * w;
    EXPECT_NEAR(p.magnitude_db, 20.0 * std::log10(0.25) - 10.0 * std::log10(re * re + im * im), 0.01);
    EXPECT_NEAR(p.phase_deg, -std::atan2(im, re) * 180.0 / kPi, 0.1);
  }
}

}  // namespace
}  // namespace intgrl::testing
