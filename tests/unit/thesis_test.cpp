// The thesis's numbers (chapter IV), reproduced from the example listings.
//
// Two kinds of evidence:
//  * the values the thesis quotes, with the tolerances of the core issue;
//  * the whole PRINT-grid trajectory of every example against the
//    hand-written C++ simulation in tests/reference (an independent program
//    that codes the same equations and semantics by hand).
#include <cmath>

#include "gimbal_reference.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

namespace ref = intgrl::reference;

const char* kPdStep = "examples/thesis/appendix_a_pd_step.csmp";
const char* kPdSine = "examples/thesis/appendix_a_pd_sine.csmp";
const char* kPidStep = "examples/thesis/appendix_a_pid_step.csmp";
const char* kPidSine = "examples/thesis/appendix_a_pid_sine.csmp";
const char* kBStep = "examples/thesis/appendix_b_step.csmp";
const char* kBSine = "examples/thesis/appendix_b_sine.csmp";

runtime::Series RunExample(const char* file, std::map<std::string, double> overrides = {}) {
  RunOutput out = RunFile(file, std::move(overrides));
  EXPECT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_EQ(out.runs.size(), 1u);
  return out.runs.empty() ? runtime::Series{} : out.runs.front();
}

// max |THCOM - TH| over the PRINT points (every 0.01 s), as the thesis measures it.
double MaxPrintError(const runtime::Series& s) {
  double worst = 0.0;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    if (!s.print_points[k]) continue;
    worst = std::max(worst, std::abs(s.rows[k][s.column("THCOM")] - s.rows[k][s.column("TH")]));
  }
  return worst;
}

// The first time TH reaches 95 % of the 0.2 rad command, interpolated
// linearly between output points (the SAVE grid, every 0.001 s).
double RiseTime95(const runtime::Series& s) {
  const double level = 0.95 * 0.2;
  int th = s.column("TH");
  for (std::size_t k = 1; k < s.times.size(); ++k) {
    double a = s.rows[k - 1][th], b = s.rows[k][th];
    if (a < level && b >= level) return s.times[k - 1] + (level - a) / (b - a) * (s.times[k] - s.times[k - 1]);
  }
  return NAN;
}

double SteadyStateError(const runtime::Series& s) { return s.rows.back()[s.column("THE")]; }

// ---- the numbers the thesis quotes ----

TEST(ThesisPd, SteadyStateErrorIsMuOverK1) {
  // Section IV.B: 0.00667, 0.01333 and 0.02 rad for MU = 0.1, 0.2, 0.3 at K1 = 15.
  for (double mu : {0.1, 0.2, 0.3}) {
    runtime::Series s = RunExample(kPdStep, {{"MU", mu}});
    EXPECT_NEAR(SteadyStateError(s), mu / 15.0, 2e-5) << "MU=" << mu;
    EXPECT_DOUBLE_EQ(s.times.back(), 1.0);
  }
}

TEST(ThesisPd, IdealSystemRiseTime) {
  // Fig. 4.1, balanced system without friction: 95 % rise time 0.12 s.
  runtime::Series s = RunExample(kPdStep, {{"MU", 0.0}, {"SM", 0.0}});
  EXPECT_NEAR(RiseTime95(s), 0.12, 0.005);
  EXPECT_NEAR(SteadyStateError(s), 0.0, 1e-6);  // "no steady state error"
}

TEST(ThesisPid, SteadyStateErrorMu03) {
  // Section IV.B: the worst PID steady-state error, MU = 0.3, is 0.00424 rad.
  runtime::Series s = RunExample(kPidStep, {{"MU", 0.3}});
  EXPECT_NEAR(SteadyStateError(s), 0.00424, 0.00424 * 0.01);
}

TEST(ThesisPid, Mu01SettlesAt020104) {
  // Section IV.E (Fig. 4.5): TI = 1 "settled back to 0.20104 radians at the end of one second".
  runtime::Series s = RunExample(kPidStep, {{"MU", 0.1}});
  EXPECT_NEAR(s.rows.back()[s.column("TH")], 0.20104, 0.20104 * 2e-4);
}

TEST(ThesisPd, IdealSineMaxError) {
  // Fig. 4.18: the balanced system without friction, sine input: max error 0.12092 rad.
  runtime::Series s = RunExample(kPdSine, {{"MU", 0.0}, {"SM", 0.0}});
  EXPECT_NEAR(MaxPrintError(s), 0.12092, 0.12092 * 0.005);
}

TEST(ThesisModelReference, SineMaxErrorFig423) {
  // Fig. 4.23: K1 = G1 = 30, max error 0.09086 rad.
  runtime::Series s = RunExample(kBSine, {{"K1", 30.0}, {"G1", 30.0}});
  EXPECT_NEAR(MaxPrintError(s), 0.09086, 0.09086 * 0.005);
}

TEST(ThesisModelReference, SineMaxErrorFig424) {
  // Fig. 4.24: K1 = 30, G1 = 500, max error 0.02417 rad.
  runtime::Series s = RunExample(kBSine, {{"K1", 30.0}, {"G1", 500.0}});
  EXPECT_NEAR(MaxPrintError(s), 0.02417, 0.02417 * 0.005);
}

// ---- whole trajectories against the hand-written simulation ----

struct Trajectory {
  const char* file;
  bool appendix_b;
  ref::Control control;
  ref::Input input;
  std::map<std::string, double> overrides;
};

void ExpectSameTrajectory(const Trajectory& c, const ref::GimbalParams& params) {
  runtime::Series s = RunExample(c.file, c.overrides);
  std::vector<ref::Sample> want = c.appendix_b ? ref::SimulateAppendixB(params, c.input)
                                               : ref::SimulateAppendixA(params, c.control, c.input);
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    if (s.print_points[k]) rows.push_back(k);
  }
  ASSERT_EQ(rows.size(), want.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto& row = s.rows[rows[i]];
    EXPECT_EQ(s.times[rows[i]], want[i].time);
    const std::pair<const char*, double> values[] = {
        {"TX", want[i].tx}, {"F", want[i].f}, {"THCOM", want[i].thcom},
        {"TH", want[i].th}, {"THE", want[i].the}, {"THERR", want[i].therr}};
    for (const auto& [name, expected] : values) {
      double got = row[s.column(name)];
      worst = std::max(worst, std::abs(got - expected));
      EXPECT_NEAR(got, expected, 1e-12 + 1e-12 * std::abs(expected))
          << c.file << " " << name << " at TIME " << want[i].time;
    }
  }
  ::testing::Test::RecordProperty("max_abs_difference", std::to_string(worst));
}

TEST(ThesisTrajectories, MatchTheHandWrittenSimulation) {
  ref::GimbalParams p;  // the listings' own CONST and PARAM values
  const Trajectory cases[] = {
      {kPdStep, false, ref::Control::kPD, ref::Input::kStep, {}},
      {kPdSine, false, ref::Control::kPD, ref::Input::kSine, {}},
      {kPidStep, false, ref::Control::kPID, ref::Input::kStep, {}},
      {kPidSine, false, ref::Control::kPID, ref::Input::kSine, {}},
      {kBStep, true, ref::Control::kPD, ref::Input::kStep, {}},
      {kBSine, true, ref::Control::kPD, ref::Input::kSine, {}},
  };
  for (const Trajectory& c : cases) ExpectSameTrajectory(c, p);
}

TEST(ThesisTrajectories, MatchWithOverrides) {
  ref::GimbalParams p;
  p.k1 = 30.0;
  p.g1 = 30.0;
  ExpectSameTrajectory({kBSine, true, ref::Control::kPD, ref::Input::kSine, {{"K1", 30.0}, {"G1", 30.0}}}, p);
  ref::GimbalParams q;
  q.mu = 0.1;
  ExpectSameTrajectory({kPdStep, false, ref::Control::kPD, ref::Input::kStep, {{"MU", 0.1}}}, q);
}

}  // namespace
}  // namespace intgrl::testing
