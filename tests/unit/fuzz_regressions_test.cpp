// Every input the fuzzer found a crash, hang or sanitizer report with
// (tests/fuzz/regressions/), replayed through the fuzz target's own harness.
// Under -DINTGRL_SANITIZE=ON this is the sanitizer check of each finding.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/paths.h"
#include "tests/fuzz/fuzz_harness.h"

namespace intgrl {
namespace {

TEST(FuzzRegressions, EveryFindingEndsInDiagnosticsOrARun) {
  std::filesystem::path dir = std::filesystem::path(intgrl::test::SourceDir()) / "tests/fuzz/regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    auto start = std::chrono::steady_clock::now();
    fuzz::CheckAndRun(text.str());
    std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    EXPECT_LT(took.count(), 30.0);  // a hang the fuzzer found must stay fixed
    ++count;
  }
  EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace intgrl
