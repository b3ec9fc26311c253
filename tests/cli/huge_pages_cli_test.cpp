// runtime/cli/huge_pages.h: the command line's heap in transparent huge
// pages. Checked by what it is for, the page faults of a large model's
// setup: `intgrl check` of the heat equation at 100,000 cells writes about
// 100 MB (its symbols, slots and code), which in 4 KB pages is about 25,000
// minor faults (25,860 measured without huge pages); in 2 MB pages the heap
// takes about 50, and the binary's own mapping about 1,700 (the 10-cell
// listing's count). Skipped where the kernel gives no huge pages on advice
// (transparent_hugepage "never") and in a sanitizer's build, whose
// allocator is not glibc's and is left alone.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/paths.h"
#include "tests/support/process.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define INTGRL_TEST_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define INTGRL_TEST_SANITIZED 1
#endif

namespace intgrl::testing {
namespace {

bool KernelGivesHugePagesOnAdvice() {
  const std::string mode = ReadFile("/sys/kernel/mm/transparent_hugepage/enabled");
  return mode.find("[always]") != std::string::npos || mode.find("[madvise]") != std::string::npos;
}

// examples/heat/heat.csmp with `cells` cells, as tests/bench/heat_bench.sh
// writes it.
std::string HeatListing(int cells) {
  std::string text = ReadFile(std::string(intgrl::test::SourceDir()) + "/examples/heat/heat.csmp");
  auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("PARAM NC=100", "PARAM NC=" + std::to_string(cells));
  replace("INTGRL(UIC,UDOT,100)", "INTGRL(UIC,UDOT," + std::to_string(cells) + ")");
  return text;
}

// The minor page faults of `intgrl check path`, or -1 if it did not exit 0.
long CheckFaults(const std::string& path) {
  const pid_t child = fork();
  if (child == 0) {
    execl(intgrl::test::IntgrlBinary(), "intgrl", "check", "--quiet", path.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (child < 0 || wait4(child, &status, 0, &usage) != child) return -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_minflt;
}

TEST(HugePages, ALargeModelsSetupFaultsInHugePages) {
#if defined(INTGRL_TEST_SANITIZED)
  GTEST_SKIP() << "a sanitizer's allocator: the heap is left as it is";
#endif
  if (!KernelGivesHugePagesOnAdvice()) GTEST_SKIP() << "transparent huge pages are off";
  char name[] = "/tmp/intgrl-heat-XXXXXX";
  const int fd = mkstemp(name);
  ASSERT_GE(fd, 0);
  close(fd);
  const std::string path = name;
  std::ofstream(path) << HeatListing(100000);
  const long faults = CheckFaults(path);
  std::remove(path.c_str());
  ASSERT_GE(faults, 0) << "intgrl check failed";
  // Half the 4 KB pages' count: room for a kernel that has no free huge
  // page at hand for some of the heap.
  EXPECT_LT(faults, 12800);
}

}  // namespace
}  // namespace intgrl::testing
