// The golden comparer of tests/support/golden_compare.h: numbers within one
// unit of their last printed digit (or 1e-12), words exactly. The thesis
// golden files themselves, as whole text: tests/cli/golden_stdout_test.cpp.
#include <gtest/gtest.h>

#include "tests/support/golden_compare.h"

namespace intgrl::testing {
namespace {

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
