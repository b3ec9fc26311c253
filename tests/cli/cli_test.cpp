// The command line as a user meets it: subcommands, --set, --method, --csv,
// exit statuses and located diagnostics.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "runtime/common/ibm_float.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// A listing written to a temporary file for the duration of a test.
class TempListing {
 public:
  explicit TempListing(const std::string& text) {
    char name[] = "/tmp/intgrl-test-XXXXXX";
    int fd = mkstemp(name);
    if (fd >= 0) close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~TempListing() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

constexpr const char* kDecay = R"(TITLE DECAY
Y = INTGRL(1.0, -K*Y)
PARAM K=1.0
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.25
PRINT Y
END
STOP
)";

TEST(Cli, RunPrintsTheTableFromZeroToFintim) {
  TempListing f(kDecay);
  ProcessResult r = RunIntgrl("run " + f.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("DECAY"), std::string::npos);
  EXPECT_NE(r.out.find("TIME          Y"), std::string::npos);
  EXPECT_NE(r.out.find("\n.0            1.0000\n"), std::string::npos) << r.out;
  // exp(-0.25) = .77880, exp(-1) = .36788
  EXPECT_NE(r.out.find("\n.250000       .77880\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n1.00000       .36788\n"), std::string::npos) << r.out;
}

TEST(Cli, CsvHasEveryRowInRoundTripForm) {
  TempListing f(kDecay);
  std::string csv = f.path() + ".csv";
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --csv " + csv);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "TIME,Y");
  int rows = 0;
  double last_t = 0, last_y = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::sscanf(line.c_str(), "%lf,%lf", &last_t, &last_y);
  }
  EXPECT_EQ(rows, 5);  // 0, .25, .5, .75, 1
  EXPECT_EQ(last_t, 1.0);
  EXPECT_NEAR(last_y, std::exp(-1.0), 1e-12);
  std::remove(csv.c_str());
}

TEST(Cli, SetOverridesAParamAndTheTimer) {
  TempListing f(kDecay);
  std::string csv = f.path() + ".csv";
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --set K=2 --set FINTIM=0.5 --csv " + csv);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::string text = ReadFile(csv);
  std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  double t = 0, y = 0;
  std::sscanf(last.c_str(), "%lf,%lf", &t, &y);
  EXPECT_EQ(t, 0.5);
  EXPECT_NEAR(y, std::exp(-1.0), 1e-10);  // exp(-K*t) with K=2, t=0.5
  std::remove(csv.c_str());
}

TEST(Cli, SetOfAnUnknownNameIsAnError) {
  TempListing f(kDecay);
  ProcessResult r = RunIntgrl("run " + f.path() + " --set NOSUCH=1");
  EXPECT_EQ(r.exit_status, 65);
  EXPECT_NE(r.err.find("E1013"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("NOSUCH"), std::string::npos);
}

TEST(Cli, SetOfAComputedNameIsAnErrorThatSaysWhere) {
  TempListing f("Y = INTGRL(1.0, -Y)\nZ = 2*Y\nMETHOD RK5\nTIMER FINTIM=1\nPRINT Z\nEND\n");
  ProcessResult r = RunIntgrl("run " + f.path() + " --set Z=1");
  EXPECT_EQ(r.exit_status, 65);
  EXPECT_NE(r.err.find(f.path() + ":2:1: note"), std::string::npos) << r.err;
}

TEST(Cli, MalformedSetIsAUsageError) {
  TempListing f(kDecay);
  EXPECT_EQ(RunIntgrl("run " + f.path() + " --set K").exit_status, 64);
  EXPECT_EQ(RunIntgrl("run " + f.path() + " --set K=abc").exit_status, 64);
  EXPECT_EQ(RunIntgrl("frobnicate").exit_status, 64);
}

TEST(Cli, MethodOptionReplacesTheMethodCard) {
  TempListing f(kDecay);
  ProcessResult r = RunIntgrl("run " + f.path() + " --method rect");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("RECT"), std::string::npos);
  // Euler with DELT=0.01: (1-0.01)^100 = .36603
  EXPECT_NE(r.out.find("\n1.00000       .36603\n"), std::string::npos) << r.out;
}

TEST(Cli, UnknownMethodIsAnError) {
  TempListing f(kDecay);
  ProcessResult r = RunIntgrl("run " + f.path() + " --method centrl");
  EXPECT_EQ(r.exit_status, 65);
  EXPECT_NE(r.err.find("E1010"), std::string::npos) << r.err;
}

TEST(Cli, ErrorsAreLocatedWithCaret) {
  TempListing f("Y = INTGRL(1.0, -Y)\nZ = 2*(Y\nW = Y $ 2\nMETHOD RK5\nTIMER FINTIM=1\nEND\n");
  ProcessResult r = RunIntgrl("check " + f.path());
  EXPECT_EQ(r.exit_status, 65);
  // Both errors in one pass, each with file:line:col, the line and a caret.
  EXPECT_NE(r.err.find(f.path() + ":2:9: error[E1002]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(f.path() + ":3:7: error[E0111]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("    3 | W = Y $ 2\n      |       ^"), std::string::npos) << r.err;
}

TEST(Cli, MissingFileIsNoInput) {
  ProcessResult r = RunIntgrl("run /nonexistent/deck.csmp");
  EXPECT_EQ(r.exit_status, 66);
  EXPECT_NE(r.err.find("cannot read"), std::string::npos);
}

TEST(Cli, RuntimeFailureKeepsTheRowsWrittenAndExits70) {
  // Y' = Y*Y from Y(0)=1 blows up at t = 1; the run stops there.
  TempListing f("Y = INTGRL(1.0, Y*Y)\nMETHOD RK5\nTIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1\nPRINT Y\nEND\n");
  std::string csv = f.path() + ".csv";
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --csv " + csv);
  EXPECT_EQ(r.exit_status, 70) << r.err;
  EXPECT_NE(r.err.find("E1014"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(f.path() + ":1:1: "), std::string::npos) << r.err;  // the INTGRL statement
  std::string text = ReadFile(csv);
  EXPECT_EQ(text.substr(0, 7), "TIME,Y\n");
  EXPECT_EQ(text.back(), '\n');  // complete rows only
  EXPECT_GE(std::count(text.begin(), text.end(), '\n'), 10);
  std::remove(csv.c_str());
}

TEST(Cli, AGoToLoopThatNeverEndsStopsTheRun) {
  TempListing f("INITIAL\nNOSORT\n10 X = X + 1.0\n   GO TO 10\nDYNAMIC\nY = INTGRL(0.0, X)\n"
                "METHOD RK5\nTIMER FINTIM=1\nEND\n");
  ProcessResult r = RunIntgrl("run " + f.path());
  EXPECT_EQ(r.exit_status, 70) << r.err;
  EXPECT_NE(r.err.find(f.path() + ":4:4: error[E1032]"), std::string::npos) << r.err;
}

TEST(Cli, DumpSortedShowsTheOrder) {
  TempListing f("B = A/2.\nA = 10.0\nC = 2.*A\nY = INTGRL(0.0, C)\nMETHOD RK5\nTIMER FINTIM=1\nEND\n");
  ProcessResult r = RunIntgrl("dump --sorted " + f.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::size_t a = r.out.find("A=10.0"), b = r.out.find("B=A/2."), c = r.out.find("C=2.*A");
  ASSERT_NE(a, std::string::npos) << r.out;
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"run", "check", "dump"}) {
    ProcessResult r = RunIntgrl(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

// --ibm-float: every value the run writes is an S/360 short float (the
// CSV's round-trip form shows all its bits). Each of the 100 steps stores
// a state truncated by less than 16^-5 of its value, so Y stays within
// 100 * 2^-20 of exp(-t).
TEST(Cli, IbmFloatWritesShortFloats) {
  TempListing f(kDecay);
  std::string csv = f.path() + ".csv";
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --ibm-float --csv " + csv);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    double t = 0, y = 0;
    std::sscanf(line.c_str(), "%lf,%lf", &t, &y);
    EXPECT_EQ(runtime::HexFloatTruncate(y), y) << line;
    EXPECT_NEAR(y, std::exp(-t), 100 * std::ldexp(1.0, -20)) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5);
  std::remove(csv.c_str());
}

}  // namespace
}  // namespace intgrl::testing
