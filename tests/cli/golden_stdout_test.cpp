// The thesis golden files as whole text: tests/golden/thesis/NAME.out is the
// full stdout of `intgrl run NAME.csmp` (the listing there is a link to
// examples/thesis/NAME.csmp).
//
// Their numbers are checked by `intgrl test tests/golden/thesis`, which ctest
// runs (tests/CMakeLists.txt): every PRINT value within one unit of its
// last printed digit (or 1e-12). This test keeps what that does not read,
// the words around the table: title, banner, header. Words must match
// exactly; numbers as before, within one unit of the last digit or 1e-12
// (golden_compare.h).
//
// The golden files were written by intgrl and checked in only after their
// numbers were verified independently: every PRINT row agrees with the
// hand-written simulation in tests/reference to 1e-12 (thesis_test.cpp,
// ThesisTrajectories), and the quantities the thesis quotes hold
// (ThesisPd/ThesisPid/ThesisModelReference).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/golden_compare.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// The stems of the folder's .out files, in name order.
std::vector<std::string> GoldenCases(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath(folder))) {
    if (entry.path().extension() == ".out") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ThesisGolden, StdoutMatchesEveryOutFile) {
  const std::vector<std::string> names = GoldenCases("tests/golden/thesis");
  ASSERT_EQ(names.size(), 6u);  // the six thesis examples
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    ProcessResult r = RunIntgrl("run " + SourcePath("tests/golden/thesis/" + name + ".csmp"));
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::string golden = ReadFile(SourcePath("tests/golden/thesis/" + name + ".out"));
    ASSERT_FALSE(golden.empty());
    EXPECT_EQ(CompareGolden(golden, r.out), "");
  }
}

}  // namespace
}  // namespace intgrl::testing
