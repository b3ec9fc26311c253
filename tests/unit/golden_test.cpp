// Golden outputs: the full stdout of every thesis example, as `intgrl run`
// prints it, against tests/golden/thesis/<name>.out.
//
// The golden files were written by intgrl and checked in only after their
// numbers were verified independently: every PRINT row agrees with the
// hand-written simulation in tests/reference to 1e-12 (thesis_test.cpp,
// ThesisTrajectories), and the quantities the thesis quotes hold
// (ThesisPd/ThesisPid/ThesisModelReference). The comparison is numeric: one
// unit in the last printed digit (golden_compare.h).
#include <gtest/gtest.h>

#include "tests/support/golden_compare.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

class ThesisGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(ThesisGolden, StdoutMatches) {
  const std::string name = GetParam();
  ProcessResult r = RunIntgrl("run " + SourcePath("examples/thesis/" + name + ".csmp"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::string golden = ReadFile(SourcePath("tests/golden/thesis/" + name + ".out"));
  ASSERT_FALSE(golden.empty());
  EXPECT_EQ(CompareGolden(golden, r.out), "");
}

INSTANTIATE_TEST_SUITE_P(Examples, ThesisGolden,
                         ::testing::Values("appendix_a_pd_step", "appendix_a_pd_sine",
                                           "appendix_a_pid_step", "appendix_a_pid_sine",
                                           "appendix_b_step", "appendix_b_sine"));

TEST(GoldenCompare, ToleranceIsOneUnitInTheLastDigit) {
  EXPECT_EQ(CompareGolden(".48771 2.1614E-02", ".48772 2.1615E-02"), "");
  EXPECT_NE(CompareGolden(".48771", ".48773"), "");
  EXPECT_NE(CompareGolden("2.1614E-02", "2.1616E-02"), "");
  EXPECT_NE(CompareGolden("TIME TX", "TIME TY"), "");
  EXPECT_NE(CompareGolden("1.0 2.0", "1.0"), "");
  EXPECT_EQ(CompareGolden("6.4622E-16", "-3.1E-16"), "");  // rounding noise around zero
}

}  // namespace
}  // namespace intgrl::testing
