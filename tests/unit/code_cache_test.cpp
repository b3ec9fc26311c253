// The JIT's code cache (runtime/eval/code_cache.h, jit_object_cache.h): the
// second run of a listing loads the objects the first compiled, with the
// same bits; a damaged entry is ignored and rebuilt; another method or
// another listing does not hit. Every test has its own XDG_CACHE_HOME.
//
// The expected numbers are the interpreter's (the reference the tier tests
// of optimize_test.cpp hold every tier to), and the counts of objects are
// what the design gives: one object for the six phases, one per native step.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "runtime/eval/code_cache.h"
#include "runtime/eval/jit.h"
#include "runtime/methods/method_table.h"
#include "runtime/methods/tableau.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

namespace fs = std::filesystem;

// A fresh XDG_CACHE_HOME for one test, removed after it.
class CacheHome {
 public:
  CacheHome() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    home_ = fs::temp_directory_path() /
            ("intgrl-cache-test-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(home_);
    fs::create_directories(home_);
    const char* old = std::getenv("XDG_CACHE_HOME");
    had_old_ = old != nullptr;
    if (had_old_) old_ = old;
    ::setenv("XDG_CACHE_HOME", home_.c_str(), 1);
    ::unsetenv("INTGRL_NO_CACHE");
  }
  ~CacheHome() {
    if (had_old_) {
      ::setenv("XDG_CACHE_HOME", old_.c_str(), 1);
    } else {
      ::unsetenv("XDG_CACHE_HOME");
    }
    std::error_code ignored;
    fs::remove_all(home_, ignored);
  }
  fs::path directory() const { return home_ / "intgrl"; }
  const fs::path& home() const { return home_; }

  std::vector<fs::path> Entries() const {
    std::vector<fs::path> out;
    std::error_code e;
    for (const auto& entry : fs::directory_iterator(directory(), e)) {
      if (entry.path().extension() == ".obj") out.push_back(entry.path());
    }
    return out;
  }

 private:
  fs::path home_;
  std::string old_;
  bool had_old_ = false;
};

struct JitRun {
  runtime::RunStatus status = runtime::RunStatus::InputError;
  std::vector<runtime::Series> runs;
  runtime::RunStats stats;
};

JitRun RunListing(const std::string& listing, runtime::Tier tier, const std::string& method = "",
               bool code_cache = true, std::map<std::string, double> overrides = {}) {
  Options options;
  options.tier = tier;
  options.code_cache = code_cache;
  options.method = method;
  options.overrides = std::move(overrides);
  Interpreter in(options);
  JitRun out;
  if (!in.LoadFile(SourcePath(listing))) {
    ADD_FAILURE() << in.RenderDiagnostics();
    return out;
  }
  runtime::SeriesRecorder recorder;
  out.status = in.Run(recorder, &out.stats);
  out.runs = std::move(recorder.runs());
  return out;
}

bool SameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

void ExpectSameBits(const JitRun& a, const JitRun& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.evaluations, b.stats.evaluations);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t r = 0; r < a.runs.size(); ++r) {
    ASSERT_EQ(a.runs[r].times.size(), b.runs[r].times.size());
    ASSERT_FALSE(a.runs[r].times.empty());
    for (std::size_t k = 0; k < a.runs[r].times.size(); ++k) {
      ASSERT_TRUE(SameBits(a.runs[r].times[k], b.runs[r].times[k]));
      for (std::size_t j = 0; j < a.runs[r].rows[k].size(); ++j) {
        ASSERT_TRUE(SameBits(a.runs[r].rows[k][j], b.runs[r].rows[k][j]))
            << a.runs[r].names[j] << " at TIME " << a.runs[r].times[k];
      }
    }
  }
}

const char* const kSine = "examples/thesis/appendix_b_sine.csmp";  // METHOD RK5 (jit_step: native step)

// The storage alone: what is stored loads, anything else does not.
TEST(CodeCache, StoresAndLoadsWholeEntriesOnly) {
  CacheHome home;
  std::optional<runtime::CodeCache> cache = runtime::CodeCache::FromEnvironment();
  ASSERT_TRUE(cache.has_value());
  EXPECT_EQ(cache->directory(), home.directory());
  EXPECT_FALSE(cache->Load("phases-abc").has_value());
  const std::string bytes("an object\0with a zero byte", 26);
  ASSERT_TRUE(cache->Store("phases-abc", bytes));
  EXPECT_EQ(cache->Load("phases-abc"), bytes);
  // A key that is not a file name is refused, not written outside the directory.
  EXPECT_FALSE(cache->Store("../escape", bytes));
  EXPECT_FALSE(fs::exists(home.home() / "escape.obj"));
  // Truncated by one byte, or one byte changed: not an entry.
  const fs::path path = cache->PathOf("phases-abc");
  const std::uintmax_t size = fs::file_size(path);
  fs::resize_file(path, size - 1);
  EXPECT_FALSE(cache->Load("phases-abc").has_value());
  ASSERT_TRUE(cache->Store("phases-abc", bytes));
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size - 3));
    f.put('X');
  }
  EXPECT_FALSE(cache->Load("phases-abc").has_value());
  // An entry renamed to another key is not that key's.
  ASSERT_TRUE(cache->Store("phases-abc", bytes));
  fs::copy_file(path, cache->PathOf("phases-def"));
  EXPECT_FALSE(cache->Load("phases-def").has_value());
  // No temporary file is left behind.
  for (const auto& entry : fs::directory_iterator(home.directory())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST(CodeCache, IsOffWhenTheEnvironmentSaysSoOrTheDirectoryCannotBeMade) {
  CacheHome home;
  ::setenv("INTGRL_NO_CACHE", "1", 1);
  EXPECT_FALSE(runtime::CodeCache::FromEnvironment().has_value());
  ::setenv("INTGRL_NO_CACHE", "0", 1);
  EXPECT_TRUE(runtime::CodeCache::FromEnvironment().has_value());
  ::unsetenv("INTGRL_NO_CACHE");
  // A regular file where the directory would be: no cache, no error (the
  // tests run as root, so a directory without write permission would not do).
  const fs::path file = home.home() / "a-file";
  std::ofstream(file) << "x";
  ::setenv("XDG_CACHE_HOME", file.c_str(), 1);
  EXPECT_FALSE(runtime::CodeCache::FromEnvironment().has_value());
  // A relative XDG_CACHE_HOME is ignored (XDG base directory specification): HOME's is used.
  ::setenv("XDG_CACHE_HOME", "relative/dir", 1);
  const char* home_variable = std::getenv("HOME");
  if (home_variable != nullptr && home_variable[0] != '\0') {
    std::optional<runtime::CodeCache> cache = runtime::CodeCache::FromEnvironment();
    ASSERT_TRUE(cache.has_value());
    EXPECT_EQ(cache->directory(), fs::path(home_variable) / ".cache" / "intgrl");
  }
}

// Over the limit, the least recently used entries go first.
TEST(CodeCache, KeepsUnderItsLimitByRemovingTheOldest) {
  CacheHome home;
  std::optional<runtime::CodeCache> cache = runtime::CodeCache::At(home.directory(), 2500);
  ASSERT_TRUE(cache.has_value());
  const std::string kilobyte(1000, 'x');
  const auto now = fs::file_time_type::clock::now();
  ASSERT_TRUE(cache->Store("a", kilobyte));
  fs::last_write_time(cache->PathOf("a"), now - std::chrono::hours(3));
  ASSERT_TRUE(cache->Store("b", kilobyte));
  fs::last_write_time(cache->PathOf("b"), now - std::chrono::hours(2));
  // A hit makes "a" the most recently used.
  ASSERT_TRUE(cache->Load("a").has_value());
  ASSERT_TRUE(cache->Store("c", kilobyte));  // three entries of about 1,050 bytes: over 2,500
  EXPECT_TRUE(cache->Load("a").has_value());
  EXPECT_FALSE(cache->Load("b").has_value());
  EXPECT_TRUE(cache->Load("c").has_value());
}

TEST(JitCodeCache, TheSecondRunLoadsWhatTheFirstCompiledWithTheSameBits) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  const JitRun interp = RunListing(kSine, runtime::Tier::Interp);
  const JitRun first = RunListing(kSine, runtime::Tier::Jit);
  EXPECT_EQ(first.stats.jit_cache_directory, home.directory().string());
  EXPECT_EQ(first.stats.jit_objects_loaded, 0);
  EXPECT_EQ(first.stats.jit_objects_compiled, 2);  // the phases and the RK5 step
  EXPECT_EQ(home.Entries().size(), 2u);
  const JitRun second = RunListing(kSine, runtime::Tier::Jit);
  EXPECT_EQ(second.stats.jit_objects_loaded, 2);
  EXPECT_EQ(second.stats.jit_objects_compiled, 0);
  EXPECT_EQ(second.stats.native_phases, 3);  // INITIAL, the ICs and TERMINAL are interpreted
  EXPECT_EQ(second.stats.native_steps, std::vector<std::string>{"RK5"});
  EXPECT_EQ(second.stats.jit_fallbacks, std::vector<std::string>{});
  ExpectSameBits(interp, first);
  ExpectSameBits(first, second);
}

TEST(JitCodeCache, ATruncatedEntryIsIgnoredAndRebuilt) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  const JitRun interp = RunListing(kSine, runtime::Tier::Interp);
  RunListing(kSine, runtime::Tier::Jit);
  ASSERT_EQ(home.Entries().size(), 2u);
  for (const fs::path& entry : home.Entries()) fs::resize_file(entry, fs::file_size(entry) / 2);
  const JitRun damaged = RunListing(kSine, runtime::Tier::Jit);
  EXPECT_EQ(damaged.stats.jit_objects_loaded, 0);
  EXPECT_EQ(damaged.stats.jit_objects_compiled, 2);
  ExpectSameBits(interp, damaged);
  // Rebuilt: the next run hits.
  const JitRun after = RunListing(kSine, runtime::Tier::Jit);
  EXPECT_EQ(after.stats.jit_objects_loaded, 2);
  ExpectSameBits(interp, after);
}

// An entry that is whole but is no object (what a bug in an older intgrl
// could have stored under the same key): LLVM refuses it, the phases and
// the step are compiled, and the entry is replaced.
TEST(JitCodeCache, AWholeEntryLlvmCannotLinkIsReplaced) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  const JitRun interp = RunListing(kSine, runtime::Tier::Jit);
  std::optional<runtime::CodeCache> cache = runtime::CodeCache::FromEnvironment();
  ASSERT_TRUE(cache.has_value());
  for (const fs::path& entry : home.Entries()) {
    ASSERT_TRUE(cache->Store(entry.stem().string(), "not an ELF object"));
  }
  const JitRun broken = RunListing(kSine, runtime::Tier::Jit);
  // The phases are compiled again; the step, compiling on its own thread,
  // may have been stored again before the phases failed to link, and then
  // loads in the second attempt.
  EXPECT_GE(broken.stats.jit_objects_compiled, 1);
  EXPECT_EQ(broken.stats.jit_objects_loaded + broken.stats.jit_objects_compiled, 2);
  EXPECT_EQ(broken.stats.native_phases, 3);
  EXPECT_EQ(broken.stats.native_steps, std::vector<std::string>{"RK5"});
  ExpectSameBits(interp, broken);
  const JitRun after = RunListing(kSine, runtime::Tier::Jit);
  EXPECT_EQ(after.stats.jit_objects_loaded, 2);
  ExpectSameBits(interp, after);
}

TEST(JitCodeCache, AnotherMethodOrAnotherListingDoesNotHit) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  RunListing(kSine, runtime::Tier::Jit);
  // The same phases, another fixed-step method: the phases hit, the step is compiled.
  const JitRun rksfx = RunListing(kSine, runtime::Tier::Jit, "RKSFX");
  EXPECT_EQ(rksfx.stats.jit_objects_loaded, 1);
  EXPECT_EQ(rksfx.stats.jit_objects_compiled, 1);
  EXPECT_EQ(rksfx.stats.native_steps, std::vector<std::string>{"RKSFX"});
  ExpectSameBits(RunListing(kSine, runtime::Tier::Interp, "RKSFX"), rksfx);
  // Another listing: its phases are compiled. (Its RK5 step may hit: the
  // step's code depends only on the number of states, the slots of TIME
  // and KEEP and the method, and calls whatever DERIVATIVE the JIT has.)
  const char* const step = "examples/thesis/appendix_b_step.csmp";
  const JitRun other = RunListing(step, runtime::Tier::Jit);
  EXPECT_GE(other.stats.jit_objects_compiled, 1);
  EXPECT_EQ(other.stats.jit_objects_loaded + other.stats.jit_objects_compiled, 2);
  ExpectSameBits(RunListing(step, runtime::Tier::Interp), other);
}

// Tier::Auto asks the cache before it interprets: Appendix B to FINTIM = 10
// (600,000 evaluations, past kJitAfterEvaluations, so auto compiles from
// the start) first compiles in the background; the second run loads both
// objects and is native from its first accepted point, the evaluation at
// TIME 0, with the interpreter's bits.
TEST(JitCodeCache, AutoLoadsAHitBeforeItInterprets) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  const std::map<std::string, double> long_run{{"FINTIM", 10.0}};
  const JitRun interp = RunListing(kSine, runtime::Tier::Interp, "", true, long_run);
  ASSERT_GT(interp.stats.evaluations, runtime::kJitAfterEvaluations);
  const JitRun first = RunListing(kSine, runtime::Tier::Auto, "", true, long_run);
  EXPECT_EQ(first.stats.jit_objects_compiled, 2);
  EXPECT_GE(first.stats.jit_native_from, 1);
  const JitRun second = RunListing(kSine, runtime::Tier::Auto, "", true, long_run);
  EXPECT_EQ(second.stats.jit_objects_loaded, 2);
  EXPECT_EQ(second.stats.jit_objects_compiled, 0);
  EXPECT_EQ(second.stats.jit_native_from, 1);
  EXPECT_EQ(second.stats.native_steps, std::vector<std::string>{"RK5"});
  ExpectSameBits(interp, first);
  ExpectSameBits(interp, second);
}

// JitOptions::step: the method's step compiles on a second thread beside
// the phases, so Compile returns with both objects made and StepFor finds
// the step without compiling it; from the cache both objects load at once
// (two found entries held together); garbage under both keys is refused,
// removed and compiled again, the step waiting for the recompiled phases.
TEST(JitCodeCache, TheStepCompilesBesideThePhases) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath(kSine))) << in.RenderDiagnostics();
  const runtime::MethodInfo* rk5 = runtime::FindMethod("RK5");
  ASSERT_NE(rk5, nullptr);
  ASSERT_NE(rk5->tableau, nullptr);
  runtime::JitOptions options;
  options.code_cache = true;
  options.step = rk5->tableau;
  auto expect_whole = [&](const runtime::NativeCode& native) {
    EXPECT_EQ(native.native_phases(), 3);
    EXPECT_EQ(native.native_steps(), std::vector<std::string>{"RK5"});
    EXPECT_EQ(native.fallbacks(), std::vector<std::string>{});
  };
  auto first = runtime::NativeCode::Compile(in.program(), options);
  expect_whole(*first);
  EXPECT_EQ(first->objects_compiled(), 2);
  EXPECT_EQ(first->objects_loaded(), 0);
  EXPECT_NE(first->StepFor(*rk5->tableau, nullptr), nullptr);
  EXPECT_EQ(first->objects_compiled(), 2);  // found, not compiled again
  ASSERT_EQ(home.Entries().size(), 2u);

  auto second = runtime::NativeCode::Compile(in.program(), options);
  expect_whole(*second);
  EXPECT_EQ(second->objects_loaded(), 2);
  EXPECT_EQ(second->objects_compiled(), 0);

  std::optional<runtime::CodeCache> cache = runtime::CodeCache::FromEnvironment();
  ASSERT_TRUE(cache.has_value());
  for (const fs::path& entry : home.Entries()) ASSERT_TRUE(cache->Store(entry.stem().string(), "not an ELF object"));
  auto broken = runtime::NativeCode::Compile(in.program(), options);
  expect_whole(*broken);
  // The phases are compiled again; the step too, or loaded if its own
  // thread stored it again before the phases failed to link.
  EXPECT_GE(broken->objects_compiled(), 1);
  EXPECT_EQ(broken->objects_loaded() + broken->objects_compiled(), 2);
  auto after = runtime::NativeCode::Compile(in.program(), options);
  EXPECT_EQ(after->objects_loaded(), 2);
}

TEST(JitCodeCache, OffNeitherReadsNorWrites) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  const JitRun off = RunListing(kSine, runtime::Tier::Jit, "", false);
  EXPECT_EQ(off.stats.jit_cache_directory, "");
  EXPECT_EQ(off.stats.jit_objects_compiled, 2);
  EXPECT_TRUE(home.Entries().empty());
  ::setenv("INTGRL_NO_CACHE", "1", 1);
  const JitRun env_off = RunListing(kSine, runtime::Tier::Jit);
  EXPECT_EQ(env_off.stats.jit_cache_directory, "");
  EXPECT_TRUE(home.Entries().empty());
  ::unsetenv("INTGRL_NO_CACHE");
  ExpectSameBits(off, env_off);
}

// The step's DERIVATIVE made for a run's values (run_constants_test.cpp) is
// an object of its own, keyed by the values it was made for: the heat
// listing run again with another NC loads the phases and the step and
// compiles only that DERIVATIVE, and gives the bits of a run without the
// cache; a third run with that NC loads all three.
TEST(JitCodeCache, TheStepsDerivativeIsKeptPerRunValues) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  CacheHome home;
  const std::string heat = "examples/heat/heat.csmp";
  const std::map<std::string, double> short_run = {{"FINTIM", 0.002}, {"PRDEL", 0.001}};
  std::map<std::string, double> ninety = short_run;
  ninety["NC"] = 90;
  const JitRun first = RunListing(heat, runtime::Tier::Jit, "RK5", true, short_run);
  ASSERT_EQ(first.status, runtime::RunStatus::Ok);
  EXPECT_EQ(first.stats.jit_objects_compiled, 3);
  EXPECT_EQ(first.stats.jit_objects_loaded, 0);
  const JitRun other = RunListing(heat, runtime::Tier::Jit, "RK5", true, ninety);
  EXPECT_EQ(other.stats.jit_objects_loaded, 2);
  EXPECT_EQ(other.stats.jit_objects_compiled, 1);
  EXPECT_EQ(home.Entries().size(), 4u);
  ExpectSameBits(other, RunListing(heat, runtime::Tier::Jit, "RK5", false, ninety));
  const JitRun again = RunListing(heat, runtime::Tier::Jit, "RK5", true, ninety);
  EXPECT_EQ(again.stats.jit_objects_loaded, 3);
  EXPECT_EQ(again.stats.jit_objects_compiled, 0);
  ExpectSameBits(again, other);
}

}  // namespace
}  // namespace intgrl::testing
