// The methods as the command line shows them: --method, --stats, exit
// status 70 when a variable-step method falls below DELMIN.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/process.h"

namespace intgrl::testing {
namespace {

// A listing in a file of its own, removed afterwards.
class Listing {
 public:
  explicit Listing(const std::string& text) {
    char name[] = "/tmp/intgrl-methods-cli-XXXXXX";
    int fd = mkstemp(name);
    if (fd >= 0) close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~Listing() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

constexpr const char* kDecay = "Y = INTGRL(1.0, -Y)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y\nEND\n";

TEST(MethodsCli, StatsCountStepsRejectionsEvaluationsAndEvents) {
  Listing f("Y = INTGRL(0.0, STEP(0.37))\nTIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1\nPRINT Y\nEND\n");
  ProcessResult r = RunIntgrl("run " + f.path() + " --method RKSFX --stats --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  // The 12 accepted points (TIME 0, the event at 0.37, 0.1 ... 1.0), 3 more
  // stages in each of the 11 steps, the evaluation just after the event,
  // and the first stage evaluated again after each of the 10 output rows
  // before FINTIM (CSMP III, structure_test.cpp): 12 + 33 + 1 + 10 = 56.
  EXPECT_NE(r.err.find("runs 1, steps 11, rejected 0, derivative evaluations 56, events 1"),
            std::string::npos)
      << r.err;
}

TEST(MethodsCli, StatsShowCvodesOwnCounters) {
  Listing f(kDecay);
  ProcessResult r = RunIntgrl("run " + f.path() + " --method cvode --stats --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("Jacobians"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CVODE: steps"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error test failures"), std::string::npos) << r.err;
}

TEST(MethodsCli, HelpListsTheMethods) {
  ProcessResult r = RunIntgrl("run --help");
  EXPECT_EQ(r.exit_status, 0);
  for (const char* m : {"RKS", "TRAPZ", "ADAMS", "SIMP", "RKSDP", "MILNE", "STIFF", "CVODEADAMS"}) {
    EXPECT_NE(r.out.find(m), std::string::npos) << m;
  }
}

TEST(MethodsCli, FallingBelowDelminIsARuntimeFailureWithTheRowsSoFar) {
  Listing f("Y = INTGRL(1.0, -1.0E8*(Y - COS(TIME)) - SIN(TIME))\n"
            "TIMER FINTIM=1.0, PRDEL=0.1\nPRINT Y\nEND\n");
  ProcessResult r = RunIntgrl("run " + f.path());
  EXPECT_EQ(r.exit_status, 70);
  EXPECT_NE(r.err.find("error[E0142]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at TIME = "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("RKS       INTEGRATION"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n.0 "), std::string::npos) << r.out;  // the TIME 0 row
}

TEST(MethodsCli, FinishPrintsItsMessageAndEndsNormally) {
  Listing f("Y = INTGRL(1.0, -Y)\nFINISH Y=0.5\nMETHOD RK5\nTIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1\n"
            "PRINT Y\nEND\n");
  ProcessResult r = RunIntgrl("run " + f.path());
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("SIMULATION HALTED FOR FINISH CONDITION Y=0.5 at TIME = 0.69314718"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("\n.693147 "), std::string::npos) << r.out;  // the last row
}

// ---- names ----

TEST(MethodNames, AbbreviationsNameTheMethodAndTheBannerSaysWhich) {
  std::string path = "/tmp/intgrl-methods-trap.csmp";
  {
    std::ofstream f(path);
    f << "Y = INTGRL(1.0, -Y)\nMETHOD TRAP\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n";
  }
  ProcessResult r = RunIntgrl("run " + path);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("TRAPZ     INTEGRATION"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

TEST(MethodNames, ADeckWithoutMethodRunsRks) {
  std::string path = "/tmp/intgrl-methods-default.csmp";
  {
    std::ofstream f(path);
    f << "Y = INTGRL(1.0, -Y)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n";
  }
  ProcessResult r = RunIntgrl("run " + path);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("RKS       INTEGRATION"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace intgrl::testing
