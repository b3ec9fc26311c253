// examples/seeker/: the unified single-axis listing is the thesis's
// Appendix A and B listings, bit for bit, for each choice of control law
// and command.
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

}  // namespace
}  // namespace intgrl::testing
