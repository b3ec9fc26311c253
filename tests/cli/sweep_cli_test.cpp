// `intgrl sweep` and `intgrl merge` as a user runs them: the results table,
// its byte-identity under -j, shards merged and --resume (after a SIGINT and
// after a file cut off mid-row), --keep-going and the usage errors.
//
// The listing is Y' = -K*Y, Y(0) = 1, so Y(1) = EXP(-K): final(Y) is known in
// closed form (RK5 at DELT 0.01 is within 1e-11 of it), and Y falls through
// 0.5 at TIME = LN(2)/K, which cross(Y, 0.5) finds between the 0.01-spaced
// output points to the accuracy of linear interpolation over one interval.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "runtime/eval/jit.h"
#include "runtime/eval/vector_math.h"
#include "tests/support/cpu_lanes.h"
#include "tests/support/process.h"

extern char** environ;

namespace intgrl::testing {
namespace {

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/intgrl-sweep-XXXXXX";
    path_ = mkdtemp(name);
  }
  ~TempDir() { std::system(("rm -rf " + path_).c_str()); }
  std::string operator/(const std::string& f) const { return path_ + "/" + f; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

constexpr const char* kDecay = R"(TITLE DECAY
Y = INTGRL(1.0, -K*Y)
Z = SQRT(K - 0.5)
PARAM K=1.0
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, OUTDEL=0.01, PRDEL=0.25
PRINT Y
SAVE Y
END
STOP
)";

std::string Write(const TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

TEST(SweepCli, TableHasRunSweptNamesAndMetricsWithClosedFormValues) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  ProcessResult r = RunIntgrl("sweep " + f + " --grid K=1:3:3 --metric 'YF=final(Y)' --metric 'TH=cross(Y,0.5)' "
                              "--metric 'NEVER=cross(Y,2)' --out " + (dir / "r.csv") + " --quiet -j 2");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::vector<std::string> lines = Lines(ReadFile(dir / "r.csv"));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "RUN,K,YF,TH,NEVER");
  for (int k = 1; k <= 3; ++k) {
    std::vector<std::string> f = Fields(lines[static_cast<std::size_t>(k)]);
    ASSERT_EQ(f.size(), 5u) << lines[static_cast<std::size_t>(k)];
    EXPECT_EQ(f[0], std::to_string(k));
    EXPECT_EQ(f[1], std::to_string(k));
    EXPECT_NEAR(std::stod(f[2]), std::exp(-k), 1e-10);
    // Linear interpolation of exp(-K t) over h = 0.01 errs by at most
    // K^2 h^2 / 8 relative to the slope: well under 1e-4 s.
    EXPECT_NEAR(std::stod(f[3]), std::log(2.0) / k, 1e-4);
    EXPECT_EQ(f[4], "");  // never crosses 2: empty
  }
}

TEST(SweepCli, WithoutOutTheTableGoesToStdoutWithItsHeader) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  ProcessResult r = RunIntgrl("sweep " + f + " --list K=1,2 --metric 'YF=final(Y)' --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[0], "RUN,K,YF");
  EXPECT_EQ(Fields(lines[2])[1], "2");
  EXPECT_NEAR(std::stod(Fields(lines[2])[2]), std::exp(-2.0), 1e-10);  // Y(1) = EXP(-K)
}

// --stats names the lane width the sweep runs with: without --lanes it
// follows the threads (the CPU's widest on one, at most 4 on two: AVX-512
// code on both cores at once is slower, docs/performance.md), --lanes N is
// N whatever -j is, and the threads are no more than the points. The CPU's
// widest lanes are read from its own feature flags (tests/support/cpu_lanes.h).
TEST(SweepCli, StatsNameTheLaneWidthChosenForTheThreads) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT: no lanes";
  const int widest = WidestLanes();
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  auto stats = [&](const std::string& options) {
    ProcessResult r = RunIntgrl("sweep " + f + " --grid K=1:3:6 --metric 'YF=final(Y)' --quiet --stats " + options);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return r.err;
  };
  auto line = [](int width, int threads) {
    return "intgrl sweep: lanes: " + std::to_string(width) + " runs per lane group (METHOD RK5), on " +
           std::to_string(threads) + (threads == 1 ? " thread\n" : " threads\n");
  };
  EXPECT_EQ(stats("-j 1"), line(widest, 1));
  EXPECT_EQ(stats("-j 2"), line(std::min(widest, 4), 2));
  EXPECT_EQ(stats("-j 2 --lanes 8"), line(8, 2));
  EXPECT_EQ(stats("-j 1 --lanes 2"), line(2, 1));
  EXPECT_EQ(stats("-j 8 --lanes auto"), line(std::min(widest, 4), 6));  // six points: six threads
  EXPECT_EQ(stats("-j 2 --lanes 1"), "intgrl sweep: lanes: not used: one lane asked for; runs are scalar, on 2 threads\n");
}

// A block with memory of its own keeps a sweep's runs scalar, and --stats
// names it: the executable's JIT is a module with a stdlib of its own, so
// the reason finds the block's name in the program (Program::block_names),
// not by its function's address.
TEST(SweepCli, StatsNameTheBlockThatKeepsRunsScalar) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT: no lanes";
  TempDir dir;
  std::string f = Write(dir, "delay.csmp", R"(TITLE A DELAY IN DYNAMIC
PARAM K=1.0
DYNAMIC
      X = INTGRL(0.0, K)
      Y = DELAY(10, 0.5, X)
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
METHOD RK5
PRINT X, Y
END
STOP
)");
  ProcessResult r = RunIntgrl("sweep " + f + " --list K=1,2 --metric 'YF=final(Y)' --quiet --stats -j 1");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err,
            "intgrl sweep: lanes: not used: DERIVATIVE calls DELAY, a block with memory of its own; runs are "
            "scalar, on 1 thread\n");
}

// The executable's lanes call SLEEF's vector functions (the JIT is a module
// there, intgrl_jit.so, with a copy of the stdlib of its own: the lane code
// finds SIN, COS and EXP by name, Program::function_names). S is computed
// from them at every output point, by the lanes' KEEP = 1 evaluation: its
// integral over the run differs from the scalar run's (--lanes 1, glibc) in
// the last bits for some of the eight runs, within 1e-12 (issue 16's
// bound); were the lanes calling glibc, every row would be the scalar bits.
// (A state integrates a derivative's last-bit difference away: h times it
// is below the state's own rounding, so the states here stay the same.)
TEST(SweepCli, TheExecutablesLanesCallSleefsVectorFunctions) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT: no lanes";
  if (runtime::VectorMathWidths().empty()) GTEST_SKIP() << "no AVX2 and FMA: the lanes call glibc";
  TempDir dir;
  std::string f = Write(dir, "pendulum.csmp", R"(TITLE PENDULUM
PARAM A=2.0
OM = INTGRL(0.0, -SIN(TH))
TH = INTGRL(A, OM)
S = SIN(7.0*TH) + COS(5.0*OM) + EXP(OM)
METHOD RK5
TIMER FINTIM=5.0, DELT=0.01, OUTDEL=0.01, PRDEL=0.5
PRINT TH
SAVE S
END
STOP
)");
  auto integrals = [&](const std::string& lanes) {
    ProcessResult r =
        RunIntgrl("sweep " + f + " --grid A=0.5:3:8 --metric 'SI=integral(S)' --quiet -j 1 --lanes " + lanes);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    std::vector<double> values;
    for (const std::string& line : Lines(r.out)) {
      const std::vector<std::string> fields = Fields(line);
      if (fields.size() == 3 && fields[0] != "RUN") values.push_back(std::stod(fields[2]));
    }
    return values;
  };
  const std::vector<double> scalar = integrals("1"), lanes = integrals("4");
  ASSERT_EQ(scalar.size(), 8u);
  ASSERT_EQ(lanes.size(), 8u);
  int differing = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    EXPECT_NEAR(lanes[i], scalar[i], 1e-12 * std::fabs(scalar[i])) << "A index " << i;
    differing += lanes[i] != scalar[i] ? 1 : 0;
  }
  EXPECT_GT(differing, 0);
}

TEST(SweepCli, ThreadsShardsAndResumeGiveTheSameBytes) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  std::string sweep = "sweep " + f + " --list K=0.5,1,2 --grid FINTIM=0.5:1:6 --metric 'M=max(Y)' "
                      "--metric 'I=integral(Y)' --metric 'A=at(0.25,Y)' --quiet ";
  ASSERT_EQ(RunIntgrl(sweep + "-j 1 --out " + (dir / "j1.csv")).exit_status, 0);
  ASSERT_EQ(RunIntgrl(sweep + "-j 2 --out " + (dir / "j2.csv")).exit_status, 0);
  for (int k = 1; k <= 3; ++k) {
    std::string s = std::to_string(k);
    ASSERT_EQ(RunIntgrl(sweep + "-j 2 --shard " + s + "/3 --out " + (dir / ("s" + s + ".csv"))).exit_status, 0);
  }
  ProcessResult m = RunIntgrl("merge --out " + (dir / "merged.csv") + " " + (dir / "s3.csv") + " " +
                              (dir / "s1.csv") + " " + (dir / "s2.csv"));
  ASSERT_EQ(m.exit_status, 0) << m.err;
  std::string whole = ReadFile(dir / "j1.csv");
  EXPECT_EQ(Lines(whole).size(), 19u);  // header + 3 x 6
  EXPECT_EQ(ReadFile(dir / "j2.csv"), whole);
  EXPECT_EQ(ReadFile(dir / "merged.csv"), whole);
  EXPECT_NE(ReadFile(dir / "s1.csv"), whole);
  // A file cut off in the middle of a row (a process killed while writing)
  // and resumed: the whole file again.
  std::string cut = whole.substr(0, whole.find('\n', whole.size() / 2) + 7);
  std::ofstream(dir / "cut.csv") << cut;
  ProcessResult res = RunIntgrl(sweep + "-j 2 --resume --out " + (dir / "cut.csv"));
  ASSERT_EQ(res.exit_status, 0) << res.err;
  EXPECT_EQ(ReadFile(dir / "cut.csv"), whole);
  // A shard's file resumed as the whole sweep fills in the other shards' rows.
  ASSERT_EQ(RunIntgrl(sweep + "--resume --out " + (dir / "s2.csv")).exit_status, 0);
  EXPECT_EQ(ReadFile(dir / "s2.csv"), whole);
  // Resuming with other options is refused, not mixed.
  ProcessResult other = RunIntgrl("sweep " + f + " --list K=0.5,1,3 --grid FINTIM=0.5:1:6 --metric 'M=max(Y)' "
                                  "--metric 'I=integral(Y)' --metric 'A=at(0.25,Y)' --quiet --resume --out " +
                                  (dir / "cut.csv"));
  EXPECT_EQ(other.exit_status, 65);
  EXPECT_NE(other.err.find("other swept values"), std::string::npos) << other.err;
}

TEST(SweepCli, SigintLeavesAValidFileThatResumesToTheSameBytes) {
  TempDir dir;
  // 400 runs of about 2 ms each on one thread: the signal comes while it runs.
  std::string f = Write(dir, "decay.csmp", kDecay);
  std::vector<std::string> args = {test::IntgrlBinary(), "sweep", f, "--grid", "K=1:2:400", "--metric", "M=final(Y)",
                                   "--set", "DELT=0.0005", "-j", "1", "--quiet", "--out", dir / "int.csv"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (Lines(ReadFile(dir / "int.csv")).size() < 20 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  std::string part = ReadFile(dir / "int.csv");
  std::size_t rows = Lines(part).size() - 1;
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the sweep finished before the signal";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_GE(rows, 19u);
  EXPECT_LT(rows, 400u);
  EXPECT_EQ(part.back(), '\n');
  std::string rest = "sweep " + f + " --grid K=1:2:400 --metric M=final\\(Y\\) --set DELT=0.0005 --quiet ";
  ASSERT_EQ(RunIntgrl(rest + "-j 2 --resume --out " + (dir / "int.csv")).exit_status, 0);
  ASSERT_EQ(RunIntgrl(rest + "-j 2 --out " + (dir / "all.csv")).exit_status, 0);
  EXPECT_EQ(ReadFile(dir / "int.csv"), ReadFile(dir / "all.csv"));
}

TEST(SweepCli, KeepGoingRecordsAFailedRunAndGoesOn) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  // Z = SQRT(K - 0.5) faults for K = 0 and 0.25.
  std::string sweep = "sweep " + f + " --list K=0,0.25,1,2 --metric 'YF=final(Y)' --quiet ";
  ProcessResult kept = RunIntgrl(sweep + "--keep-going --out " + (dir / "k.csv"));
  EXPECT_EQ(kept.exit_status, 0) << kept.err;
  EXPECT_NE(kept.err.find("2 points had a failed run"), std::string::npos) << kept.err;
  std::vector<std::string> lines = Lines(ReadFile(dir / "k.csv"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "RUN,K,YF,ERROR");
  EXPECT_EQ(lines[1].rfind("1,0,,", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("SQRT"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("2,0.25,,", 0), 0u) << lines[2];
  EXPECT_EQ(Fields(lines[3])[3], "");
  EXPECT_NEAR(std::stod(Fields(lines[4])[2]), std::exp(-2.0), 1e-10);
  // Without --keep-going the first failure stops the sweep with the run's
  // status; the rows of the failed point are not written, so --resume runs it.
  ProcessResult stopped = RunIntgrl(sweep + "-j 1 --out " + (dir / "s.csv"));
  EXPECT_EQ(stopped.exit_status, 70);
  EXPECT_NE(stopped.err.find("RUN 1 (K=0)"), std::string::npos) << stopped.err;
  EXPECT_EQ(Lines(ReadFile(dir / "s.csv")).size(), 1u);
}

TEST(SweepCli, PerRunTimeoutIsAFailureOfThatRunOnly) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  // FINTIM = 1e6 at DELT 0.01 is 1e8 steps: far beyond 0.2 s; FINTIM = 1 is not.
  ProcessResult r = RunIntgrl("sweep " + f + " --list FINTIM=1,1e6 --metric 'YF=final(Y)' --timeout 0.2 "
                              "--keep-going --quiet --out " + (dir / "t.csv"));
  EXPECT_EQ(r.exit_status, 0) << r.err;
  std::vector<std::string> lines = Lines(ReadFile(dir / "t.csv"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(Fields(lines[1])[3], "");
  EXPECT_NE(lines[2].find("1000000,,"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("E"), std::string::npos);
}

TEST(SweepCli, MistakesAreUsageErrorsThatSayWhat) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  ProcessResult unknown = RunIntgrl("sweep " + f + " --grid KK=1:2:3 --metric 'M=max(Y)'");
  EXPECT_EQ(unknown.exit_status, 65);
  EXPECT_NE(unknown.err.find("KK"), std::string::npos) << unknown.err;
  ProcessResult computed = RunIntgrl("sweep " + f + " --grid Z=1:2:3 --metric 'M=max(Y)'");
  EXPECT_EQ(computed.exit_status, 65);
  EXPECT_NE(computed.err.find("computed by the listing"), std::string::npos) << computed.err;
  ProcessResult grid = RunIntgrl("sweep " + f + " --grid K=1:2 --metric 'M=max(Y)'");
  EXPECT_EQ(grid.exit_status, 64);
  EXPECT_NE(grid.err.find("NAME=FROM:TO:COUNT"), std::string::npos) << grid.err;
  ProcessResult metric = RunIntgrl("sweep " + f + " --grid K=1:2:3 --metric 'M=mx(Y)'");
  EXPECT_EQ(metric.exit_status, 64);
  EXPECT_NE(metric.err.find("did you mean max?"), std::string::npos) << metric.err;
  ProcessResult twice = RunIntgrl("sweep " + f + " --grid K=1:2:3 --list K=1,2");
  EXPECT_EQ(twice.exit_status, 64);
  EXPECT_NE(twice.err.find("K is swept twice"), std::string::npos) << twice.err;
  EXPECT_EQ(RunIntgrl("sweep " + f + " --random 'K=uniform(1,2)'").exit_status, 64);  // no --samples
  EXPECT_EQ(RunIntgrl("sweep " + f + " --grid K=1:2:3 --shard 4/3").exit_status, 64);
  EXPECT_EQ(RunIntgrl("sweep " + f).exit_status, 64);
  ProcessResult merge = RunIntgrl("merge --out " + (dir / "m.csv") + " " + (dir / "none.csv"));
  EXPECT_EQ(merge.exit_status, 66);
}

TEST(SweepCli, RandomSweepIsTheSameForAnyJobsAndShards) {
  TempDir dir;
  std::string f = Write(dir, "decay.csmp", kDecay);
  std::string sweep = "sweep " + f + " --random 'K=lognormal(0.5,0.2)' --samples 30 --seed 11 --lhs "
                      "--metric 'YF=final(Y)' --quiet ";
  ASSERT_EQ(RunIntgrl(sweep + "-j 1 --out " + (dir / "a.csv")).exit_status, 0);
  ASSERT_EQ(RunIntgrl(sweep + "-j 2 --shard 1/2 --out " + (dir / "b1.csv")).exit_status, 0);
  ASSERT_EQ(RunIntgrl(sweep + "-j 1 --shard 2/2 --out " + (dir / "b2.csv")).exit_status, 0);
  ASSERT_EQ(RunIntgrl("merge --out " + (dir / "b.csv") + " " + (dir / "b1.csv") + " " + (dir / "b2.csv")).exit_status, 0);
  EXPECT_EQ(ReadFile(dir / "a.csv"), ReadFile(dir / "b.csv"));
  // Each row: YF = EXP(-K) for its own K.
  std::vector<std::string> lines = Lines(ReadFile(dir / "a.csv"));
  ASSERT_EQ(lines.size(), 31u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> f = Fields(lines[i]);
    EXPECT_NEAR(std::stod(f[2]), std::exp(-std::stod(f[1])), 1e-10);
  }
}

}  // namespace
}  // namespace intgrl::testing
