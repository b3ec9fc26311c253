// No heap allocation per step: a run of 2N steps allocates exactly as often
// as a run of N steps (the allocations of setting a run up, and none
// after). Its own executable, because it replaces the global operator new
// with one that counts, which is global state no other test should share.
//
// Name lookups per step are ruled out by construction rather than here: the
// compiled code and the run loop name slots by index (runtime/compile/code.h);
// Program::find is used only while a run is set up.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "runtime/api/interpreter.h"

namespace {
std::atomic<long long> g_allocations{0};

void* Allocate(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return Allocate(size); }
void* operator new[](std::size_t size) { return Allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace intgrl {
namespace {

// Output goes nowhere.
class NoOpObserver : public runtime::Observer {
 public:
  void Sample(const runtime::RunHeader&, double, const double*, bool, bool) override {}
};

// Allocations made by Interpreter::Run of Appendix B to FINTIM.
long long AllocationsOfRun(const std::string& listing, double fintim, const std::string& method,
                           runtime::Tier tier = runtime::Tier::Auto) {
  Options options;
  options.overrides["FINTIM"] = fintim;
  options.method = method;
  options.tier = tier;
  Interpreter in(options);
  EXPECT_TRUE(in.LoadFile(std::string(INTGRL_SOURCE_DIR) + "/examples/thesis/" + listing))
      << in.RenderDiagnostics();
  NoOpObserver observer;
  runtime::RunStats stats;
  long long before = g_allocations.load();
  runtime::RunStatus status = in.Run(observer, &stats);
  long long count = g_allocations.load() - before;
  EXPECT_EQ(status, runtime::RunStatus::Ok) << in.RenderDiagnostics();
  EXPECT_GT(stats.steps, 0);
  return count;
}

class NoAllocationPerStep : public ::testing::TestWithParam<const char*> {};

// Each test runs once before it counts: the first run of a process also
// builds function-local statics (the method and tableau tables, ...).
TEST_P(NoAllocationPerStep, AppendixB) {
  // DELT = 0.0001: 500 steps, then 1000.
  AllocationsOfRun("appendix_b_sine.csmp", 0.05, GetParam());
  long long n = AllocationsOfRun("appendix_b_sine.csmp", 0.05, GetParam());
  long long two_n = AllocationsOfRun("appendix_b_sine.csmp", 0.1, GetParam());
  EXPECT_EQ(n, two_n);
}

TEST_P(NoAllocationPerStep, AppendixA) {
  AllocationsOfRun("appendix_a_pid_sine.csmp", 0.25, GetParam());
  long long n = AllocationsOfRun("appendix_a_pid_sine.csmp", 0.25, GetParam());
  long long two_n = AllocationsOfRun("appendix_a_pid_sine.csmp", 0.5, GetParam());
  EXPECT_EQ(n, two_n);
}

// Native code: LLVM allocates while it compiles the phases (before the run)
// and the method's step (at the first step), never per step after. LLVM's
// own count is not exactly repeatable (its hash tables keyed by pointers
// grow at addresses' whim: 18,731 and 18,730 in two compiles of the same
// code), so the test allows that much: one allocation per step would add
// 500 to the longer run.
TEST_P(NoAllocationPerStep, AppendixBNative) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  AllocationsOfRun("appendix_b_sine.csmp", 0.05, GetParam(), runtime::Tier::Jit);
  long long n = AllocationsOfRun("appendix_b_sine.csmp", 0.05, GetParam(), runtime::Tier::Jit);
  long long two_n = AllocationsOfRun("appendix_b_sine.csmp", 0.1, GetParam(), runtime::Tier::Jit);
  EXPECT_LE(std::llabs(two_n - n), 20) << n << " allocations for 500 steps, " << two_n << " for 1000";
}

INSTANTIATE_TEST_SUITE_P(Methods, NoAllocationPerStep, ::testing::Values("", "RECT", "RKSFX"),
                         [](const auto& info) {
                           return std::string(*info.param ? info.param : "ListingMethod");
                         });

}  // namespace
}  // namespace intgrl
