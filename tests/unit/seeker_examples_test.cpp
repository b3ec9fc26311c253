// examples/seeker/: the unified single-axis listing is the thesis's
// Appendix A and B listings, bit for bit, for each choice of control law
// and command; the friction macros (macros/friction.csmp) against their
// laws worked by hand; the two-axis gimbal against two single axes, its
// invariants and the friction torque that body motion puts on it.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Every recorded value of every run of `a` equals `b`'s (exactly: the same
// operations in the same order give the same bits).
void ExpectSameSeries(const RunOutput& a, const RunOutput& b, const std::vector<std::string>& names) {
  ASSERT_EQ(a.status, runtime::RunStatus::Ok) << a.diagnostics;
  ASSERT_EQ(b.status, runtime::RunStatus::Ok) << b.diagnostics;
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t r = 0; r < a.runs.size(); ++r) {
    ASSERT_EQ(a.runs[r].times, b.runs[r].times);
    for (const std::string& n : names) {
      const int ca = a.runs[r].column(n), cb = b.runs[r].column(n);
      ASSERT_GE(ca, 0) << n;
      ASSERT_GE(cb, 0) << n;
      for (std::size_t k = 0; k < a.runs[r].rows.size(); ++k) {
        ASSERT_EQ(a.runs[r].rows[k][ca], b.runs[r].rows[k][cb]) << n << " at " << a.runs[r].times[k];
      }
    }
  }
}

const std::vector<std::string> kPlant = {"TH", "TX", "F", "THE", "THERR", "THCOM"};

TEST(SeekerExamples, SingleAxisPdStepIsAppendixA) {
  ExpectSameSeries(RunFile("examples/thesis/appendix_a_pd_step.csmp"), RunFile("examples/seeker/single_axis.csmp"),
                   kPlant);
}

TEST(SeekerExamples, SingleAxisPdSineIsAppendixA) {
  ExpectSameSeries(RunFile("examples/thesis/appendix_a_pd_sine.csmp", {{"K1", 30.0}}),
                   RunFile("examples/seeker/single_axis.csmp", {{"INPUT", 1.0}, {"K1", 30.0}}), kPlant);
}

TEST(SeekerExamples, SingleAxisPidStepIsAppendixA) {
  ExpectSameSeries(RunFile("examples/thesis/appendix_a_pid_step.csmp", {{"MU", 0.1}}),
                   RunFile("examples/seeker/single_axis.csmp", {{"CTRL", 2.0}, {"MU", 0.1}}), kPlant);
}

TEST(SeekerExamples, SingleAxisModelReferenceIsAppendixB) {
  std::vector<std::string> names = kPlant;
  names.push_back("TXPRED");
  ExpectSameSeries(RunFile("examples/thesis/appendix_b_sine.csmp", {{"K1", 30.0}}),
                   RunFile("examples/seeker/single_axis.csmp",
                           {{"CTRL", 3.0}, {"INPUT", 1.0}, {"DELT", 0.0001}, {"K1", 30.0}}),
                   names);
  ExpectSameSeries(RunFile("examples/thesis/appendix_b_step.csmp", {{"G1", 3000.0}}),
                   RunFile("examples/seeker/single_axis.csmp", {{"CTRL", 3.0}, {"DELT", 0.0001}, {"G1", 3000.0}}),
                   names);
}

TEST(SeekerExamples, SingleAxisPdSteadyStateErrorIsFrictionOverGain) {
  // PD, step: at rest the motor torque balances the slipping friction,
  // K1*THE = MU (THDOT = 0, |F| = MU), so THE = MU/K1 = 0.3/15 = 0.02 rad
  // (the thesis's 0.02; README's table).
  RunOutput run = RunFile("examples/seeker/single_axis.csmp");
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  EXPECT_NEAR(Last(run.runs[0], "THE"), 0.3 / 15.0, 1e-4);
}

// The thesis's friction (SLIDER) under a prescribed angle
// TH = 0.2*SIN(2*PI*TIME), MU = 0.3, DELTA = 0.05, so MU/DELTA = 6:
// - first rise from rest: the spring stretches, F = 6*TH until TH = DELTA;
// - after the peak at t = 0.25 (TH = 0.2, the slider DELTA behind): the
//   spring unloads, F = 0.3 - 6*(0.2 - TH) until TH has come back 2*DELTA;
// - in slip F is MU, plus at most MU*(the travel of one DELT)/DELTA
//   = 0.3*(2*PI*0.2*1e-4)/0.05 = 7.5e-4 before the slider catches up;
// - the work of the friction torque over one cycle in the steady loop (the
//   parallelogram: the elastic branches cancel, each slip branch gives
//   MU*(2*AMP - 2*DELTA)) is 4*MU*(AMP - DELTA) = 0.18, to within that
//   relative lag (1e-3).
TEST(SeekerExamples, SliderFrictionIsTheThesisStickSlipLoop) {
  RunOutput run = RunFile("tests/seeker/slider_sine.csmp");
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  const int th = s.column("TH"), f = s.column("F");
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    const double t = s.times[k], angle = s.rows[k][th], torque = s.rows[k][f];
    if (t < 0.25 && angle < 0.0499) {
      EXPECT_NEAR(torque, 6.0 * angle, 1e-12) << t;
    }
    if (t > 0.25 && t < 0.5 && 0.2 - angle < 0.0999) {
      EXPECT_NEAR(torque, 0.3 - 6.0 * (0.2 - angle), 1e-6) << t;
    }
    EXPECT_LE(std::abs(torque), 0.3 + 7.5e-4) << t;
  }
  const double work = ValueAt(s, "W", 1.25) - ValueAt(s, "W", 0.25);
  EXPECT_NEAR(work, 4 * 0.3 * (0.2 - 0.05), 0.18 * 1e-3);
}

// DAHL in a steady slip at W = 1 from F = 0: dF/dt = SIGMA*(W - W*F/FC)
// gives F = FC*(1 - EXP(-SIGMA*W*t/FC)) = 0.3*(1 - EXP(-20 t)); RK5 at
// DELT = 0.001 (h*20 = 0.02) is far inside 1e-9 of it.
TEST(SeekerExamples, DahlFrictionRisesExponentiallyToTheCoulombLevel) {
  RunOutput run = RunFile("tests/seeker/dahl_slip.csmp");
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  ASSERT_GE(s.rows.size(), 50u);
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    EXPECT_NEAR(s.rows[k][s.column("F")], 0.3 * (1.0 - std::exp(-20.0 * s.times[k])), 1e-9) << s.times[k];
  }
}

// The thesis's inertia IM + SM*R**2 of one axis, computed as its listing
// does (R = SQRT(Y0**2 + Z0**2), X**2 a product): the two-axis listing's
// JA0 and JY for a comparison with the single axis to the last bit.
double ThesisInertia() {
  const double r = std::sqrt(0.1 * 0.1 + 0.2 * 0.2);
  return 0.0037 + 0.0003 * (r * r);
}

// Each axis of a run of the two-axis listing against a run of the single
// axis: `a` (A, AE, TXA, FA or E, EE, TXE, FE) equals TH, THE, TX, F.
void ExpectAxisIsSingleAxis(const RunOutput& two, const RunOutput& one, const std::string& axis) {
  ASSERT_EQ(two.status, runtime::RunStatus::Ok) << two.diagnostics;
  ASSERT_EQ(one.status, runtime::RunStatus::Ok) << one.diagnostics;
  const runtime::Series &a = two.runs[0], &b = one.runs[0];
  ASSERT_EQ(a.times, b.times);
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {axis, "TH"}, {axis + "E", "THE"}, {"TX" + axis, "TX"}, {"F" + axis, "F"}};
  for (const auto& [mine, theirs] : pairs) {
    const int ca = a.column(mine), cb = b.column(theirs);
    ASSERT_GE(ca, 0) << mine;
    ASSERT_GE(cb, 0) << theirs;
    for (std::size_t k = 0; k < a.rows.size(); ++k) {
      ASSERT_EQ(a.rows[k][ca], b.rows[k][cb]) << mine << " at " << a.times[k];
    }
  }
}

// DJ = JX - JZ = 0 (an inner gimbal symmetric about its elevation axis)
// and a still body: the coupling torques are 0, the azimuth inertia JA0,
// the relative angles the angles, and each axis is the single-axis gimbal
// with its own gains and command, bit for bit (x + 0 and x - 0 are x).
TEST(SeekerExamples, TwoAxesWithoutCouplingAreTwoSingleAxes) {
  const double j = ThesisInertia();
  for (double ctrl : {1.0, 2.0}) {
    RunOutput two = RunFile("examples/seeker/two_axis.csmp", {{"DJ", 0.0}, {"JA0", j}, {"JY", j}, {"CTRL", ctrl},
                                                              {"INPUTE", 1.0}, {"K1E", 30.0}, {"MUE", 0.1}});
    ExpectAxisIsSingleAxis(two, RunFile("examples/seeker/single_axis.csmp", {{"CTRL", ctrl}}), "A");
    ExpectAxisIsSingleAxis(two,
                           RunFile("examples/seeker/single_axis.csmp",
                                   {{"CTRL", ctrl}, {"INPUT", 1.0}, {"K1", 30.0}, {"MU", 0.1}, {"THMAX", 0.1}}),
                           "E");
  }
}

// The unforced, frictionless coupled gimbal (K1 = 0 so K2 = 0, MU = 0,
// DJ = 0.0012, started turning at A' = 2, E' = 1 from E = 0.3): its
// Lagrangian does not depend on TIME or A, so the kinetic energy
// KE = JA(E)*A'**2/2 + JY*E'**2/2 and the azimuth momentum HA = JA(E)*A'
// are constant (d KE/dt = 0 needs both coupling torques with the signs
// and factors Lagrange gives). RK5 at DELT = 0.001 keeps both to 1e-12;
// the motion is not trivial: E moves by more than 1 rad.
TEST(SeekerExamples, UnforcedCoupledGimbalKeepsItsEnergyAndMomentum) {
  RunOutput run = RunFile("examples/seeker/two_axis.csmp", {{"K1A", 0.0}, {"K1E", 0.0}, {"MUA", 0.0}, {"MUE", 0.0},
                                                            {"ADOT0", 2.0}, {"EDOT0", 1.0}, {"E0", 0.3}});
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  const double ke0 = s.rows[0][s.column("KE")], ha0 = s.rows[0][s.column("HA")];
  // KE(0) = (0.003715 + 0.0012*SIN(0.3)**2)*4/2 + 0.003715/2, about 0.00950.
  EXPECT_NEAR(ke0, (ThesisInertia() + 0.0012 * std::pow(std::sin(0.3), 2)) * 2.0 + ThesisInertia() / 2.0, 1e-15);
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    EXPECT_NEAR(s.rows[k][s.column("KE")], ke0, 1e-12 * ke0) << s.times[k];
    EXPECT_NEAR(s.rows[k][s.column("HA")], ha0, 1e-12 * ha0) << s.times[k];
  }
  EXPECT_GT(Last(s, "E") - 0.3, 1.0);
}

// A frictionless gimbal stabilized by its rate gyro is isolated from the
// body: with MU = 0 the bearings pass no torque, and the gimbal's angles
// in space are the same, bit for bit, whether the body turns or not.
TEST(SeekerExamples, FrictionlessGimbalIgnoresBodyMotion) {
  const std::map<std::string, double> still = {{"MUA", 0.0}, {"MUE", 0.0}, {"INPUTA", 1.0}};
  std::map<std::string, double> shaken = still;
  for (const char* name : {"BA1", "BA2", "BA3", "BE1", "BE2", "BE3"}) shaken[name] = 0.5;
  RunOutput a = RunFile("examples/seeker/two_axis.csmp", still), b = RunFile("examples/seeker/two_axis.csmp", shaken);
  ASSERT_EQ(a.status, runtime::RunStatus::Ok) << a.diagnostics;
  ASSERT_EQ(b.status, runtime::RunStatus::Ok) << b.diagnostics;
  // The body does turn (at whole seconds every term of PSIA is back at 0).
  EXPECT_GT(ValueAt(b.runs[0], "PSIA", 0.25), 0.05);
  for (const char* name : {"A", "E", "AE", "EE"}) {
    const int c = a.runs[0].column(name);
    for (std::size_t k = 0; k < a.runs[0].rows.size(); ++k) {
      ASSERT_EQ(a.runs[0].rows[k][c], b.runs[0].rows[k][c]) << name << " at " << a.runs[0].times[k];
    }
  }
}

// With friction, a slowly turning body (azimuth rate 1 rad/s at 0.5 Hz,
// no command) drags the bearing through slip: the friction torque is +-MU,
// which the PD loop balances at rest by K1*AE = +-MU, so the pointing
// error swings between +MU/K1 and -MU/K1 = +-0.02 rad (the loop, about
// 26 rad/s, follows a 3 rad/s disturbance quasi-statically and is
// overdamped). The slider's one-DELT lag lets F exceed MU by at most
// MU*(1 rad/s*0.001)/0.05, 2 %: the tolerance.
TEST(SeekerExamples, BodyMotionThroughFrictionGivesAnErrorOfMuOverK1) {
  RunOutput run = RunFile("examples/seeker/two_axis.csmp",
                          {{"THMAXA", 0.0}, {"BA1", 1.0}, {"FB1", 0.5}, {"FINTIM", 3.0}});
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  double high = -1, low = 1;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    if (s.times[k] < 1.0) continue;
    high = std::max(high, s.rows[k][s.column("AE")]);
    low = std::min(low, s.rows[k][s.column("AE")]);
  }
  EXPECT_NEAR(high, 0.3 / 15.0, 0.02 * 0.02);
  EXPECT_NEAR(low, -0.3 / 15.0, 0.02 * 0.02);
}

// The largest |NAME| at the recorded points with FROM <= TIME <= TO.
double MaxAbs(const runtime::Series& s, const std::string& name, double from, double to) {
  double m = 0;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    if (s.times[k] >= from && s.times[k] <= to) m = std::max(m, std::abs(s.rows[k][s.column(name)]));
  }
  return m;
}

// Adaptive model-reference control (adaptive.csmp), the sine command of
// Figs. 4.26 (MU = 0.1) and 4.29 (MU = 0.5), guess MUH0 = 0.3:
// - Lyapunov: V = J*EM'**2/2 + K1*EM**2/2 + (MUHAT-MU)**2/(2*GAMMA) has
//   V' = -K2*EM'**2, so V never rises (to rounding: 1e-15 against
//   V(0) = 0.2**2/4000 = 1e-5) and the level learns: MUHAT ends within
//   1e-3 of MU;
// - with GAMMA = 0 (the fixed guess) the error equation
//   J*EM'' + K2*EM' + K1*EM = (MU-MUH0)*PHI, |PHI| <= 1, is overdamped
//   (damping ratio about SQRT(2)), its impulse response positive, so
//   |EM| <= |MU-MUH0|/K1 = 0.2/15; it comes within 10 % of that, and the
//   friction-prediction error F - FHAT is (MU-MUH0)*PHI, 0.2 in slip;
// - after adapting (the last period, 1.6-2 s) the prediction error is
//   below 0.01, EM below a hundredth of the fixed guess's, and the
//   pointing error THCOM-TH below the fixed guess's.
TEST(SeekerExamples, AdaptiveControlLearnsTheFrictionAndBeatsTheFixedGuess) {
  for (double mu : {0.1, 0.5}) {
    RunOutput adaptive = RunFile("examples/seeker/adaptive.csmp", {{"MU", mu}});
    RunOutput fixed = RunFile("examples/seeker/adaptive.csmp", {{"MU", mu}, {"GAMMA", 0.0}});
    ASSERT_EQ(adaptive.status, runtime::RunStatus::Ok) << adaptive.diagnostics;
    ASSERT_EQ(fixed.status, runtime::RunStatus::Ok) << fixed.diagnostics;
    const runtime::Series &a = adaptive.runs[0], &f = fixed.runs[0];
    const int v = a.column("V");
    EXPECT_NEAR(a.rows[0][v], 0.2 * 0.2 / 4000.0, 1e-18);
    for (std::size_t k = 1; k < a.rows.size(); ++k) ASSERT_LE(a.rows[k][v], a.rows[k - 1][v] + 1e-15) << a.times[k];
    EXPECT_NEAR(Last(a, "MUHAT"), mu, 1e-3);

    const double bound = std::abs(mu - 0.3) / 15.0;
    EXPECT_LE(MaxAbs(f, "EM", 0, 2), bound);
    EXPECT_GE(MaxAbs(f, "EM", 0, 2), 0.9 * bound);
    EXPECT_NEAR(MaxAbs(f, "FERR", 1.6, 2.0), 0.2, 1e-6);

    EXPECT_LT(MaxAbs(a, "FERR", 1.6, 2.0), 0.01);
    EXPECT_LT(MaxAbs(a, "EM", 1.6, 2.0), MaxAbs(f, "EM", 1.6, 2.0) / 100);
    EXPECT_LT(MaxAbs(a, "THE", 1.6, 2.0), MaxAbs(f, "THE", 1.6, 2.0));
  }
}

// actuator.csmp: torque limit, current loop and rate gyro.
// - Every part has unit gain at rest, so the PD step settles where the
//   thesis's does: K1*THE = MU, THE = 0.3/15 = 0.02 (the gyro reads 0).
// - Saturated start (MU = 0, TXMAX = 0.5 against a first command of
//   K1*0.2 = 3): the limited command is 0.5, the current loop makes
//   TX = 0.5*(1 - EXP(-t/TAUI)), and the gimbal from rest follows
//   TH = (0.5/J)*(t**2/2 - TAUI*t + TAUI**2*(1 - EXP(-t/TAUI))) while
//   the command stays above the limit (to t = 0.02: there TXC is about
//   3 - 15*0.027 - K2*2.7, still 0.8). RK5 with DELT/TAUI = 0.1: 1e-9.
TEST(SeekerExamples, ActuatorSettlesAtMuOverK1AndSaturatesAsWorkedOut) {
  RunOutput settled = RunFile("examples/seeker/actuator.csmp");
  ASSERT_EQ(settled.status, runtime::RunStatus::Ok) << settled.diagnostics;
  EXPECT_NEAR(Last(settled.runs[0], "THE"), 0.3 / 15.0, 1e-4);
  EXPECT_LE(MaxAbs(settled.runs[0], "TX", 0, 1), 2.0);

  RunOutput run = RunFile("examples/seeker/actuator.csmp", {{"MU", 0.0}, {"TXMAX", 0.5}, {"FINTIM", 0.02}});
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  const double j = ThesisInertia(), tau = 0.001;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    const double t = s.times[k];
    EXPECT_GT(s.rows[k][s.column("TXC")], 0.5) << t;
    EXPECT_NEAR(s.rows[k][s.column("TX")], 0.5 * (1 - std::exp(-t / tau)), 1e-9) << t;
    const double th = 0.5 / j * (t * t / 2 - tau * t + tau * tau * (1 - std::exp(-t / tau)));
    EXPECT_NEAR(s.rows[k][s.column("TH")], th, 1e-9) << t;
  }
}

// noise.csmp without noise or vibration is single_axis.csmp, bit for bit,
// for each control law (TH + 0*GAUSS(...) is TH).
TEST(SeekerExamples, NoiseListingWithoutNoiseIsTheSingleAxis) {
  std::vector<std::string> names = kPlant;
  names.push_back("TXPRED");
  for (double ctrl : {1.0, 2.0, 3.0}) {
    const std::map<std::string, double> set = {{"CTRL", ctrl}, {"INPUT", 1.0}, {"DELT", 0.0001}};
    ExpectSameSeries(RunFile("examples/seeker/noise.csmp", set), RunFile("examples/seeker/single_axis.csmp", set),
                     names);
  }
}

// Position noise through the frictionless PD loop (MU = 0, step): the
// measured angle's noise, NP = 0.01 held for each DELT = 0.001, is close
// to white noise of two-sided density NP**2*DELT, and reaches TH through
// the same closed loop as the command, K1/(J*s**2 + K2*s + K1), whose
// integral of |H|**2 over frequency/(2*PI) is WN/(4*ZETA). So the error's
// standard deviation in the steady state is
//   NP*SQRT(DELT*WN/(4*ZETA)),  WN = SQRT(K1/J) = 63.5, ZETA = 1.41,
// 0.00106 rad. Over 19.5 s (about 1,700 correlation times of the loop)
// the sample's own scatter is about 2 %, and holding the noise for a
// step (WN*DELT = 0.06) changes the density by a few %: 6 %. The mean is
// zero (GAUSS's mean parameter) to within a fifth of the spread.
TEST(SeekerExamples, PositionNoiseSpreadIsTheClosedLoopsNoiseBandwidth) {
  RunOutput run = RunFile("examples/seeker/noise.csmp", {{"NP", 0.01}, {"MU", 0.0}, {"FINTIM", 20.0}});
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    if (s.times[k] <= 0.5) continue;
    const double e = s.rows[k][s.column("THE")];
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_GT(n, 19000);
  const double mean = sum / n, spread = std::sqrt(sum2 / n - mean * mean);
  const double j = ThesisInertia(), k1 = 15.0, k2 = std::sqrt(8 * 0.0037 * 15.0);
  const double wn = std::sqrt(k1 / j), zeta = k2 / (2 * std::sqrt(k1 * j));
  const double expected = 0.01 * std::sqrt(0.001 * wn / (4 * zeta));
  EXPECT_NEAR(spread, expected, 0.06 * expected);
  EXPECT_LT(std::abs(mean), 0.2 * expected);
}

// Vibration VP*SIN(2*PI*FV*TIME) on the measured angle of the settled,
// frictionless PD loop (MU = 0, step): the loop acts on TH + vibration, so
// TH moves by the vibration through K1/(J*s**2 + K2*s + K1), and the true
// error's steady amplitude is VP*|H(j*2*PI*FV)|. FV = 47 Hz lets the
// 0.001 s points fall at every phase over the second from 1 to 2 s, so
// their largest |THE| is the amplitude (to 1e-5); 0.5 %.
TEST(SeekerExamples, PositionVibrationPassesThroughTheClosedLoop) {
  RunOutput run = RunFile("examples/seeker/noise.csmp", {{"VP", 0.01}, {"FV", 47.0}, {"MU", 0.0}, {"FINTIM", 2.0}});
  ASSERT_EQ(run.status, runtime::RunStatus::Ok) << run.diagnostics;
  const runtime::Series& s = run.runs[0];
  const double j = ThesisInertia(), k1 = 15.0, k2 = std::sqrt(8 * 0.0037 * 15.0), w = 2 * std::numbers::pi * 47.0;
  const double gain = k1 / std::hypot(k1 - j * w * w, k2 * w);
  double amplitude = 0;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    if (s.times[k] >= 1.0) amplitude = std::max(amplitude, std::abs(s.rows[k][s.column("THE")]));
  }
  EXPECT_NEAR(amplitude, 0.01 * gain, 0.005 * 0.01 * gain);
}

}  // namespace
}  // namespace intgrl::testing
