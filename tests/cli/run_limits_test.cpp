// --max-steps, --max-evaluations, --timeout and SIGINT: each ends the run
// with its message and exit status, and the CSV written so far has only
// complete rows. Also the unreadable listing (E1037, exit 66).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace intgrl::testing {
namespace {

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    char name[] = "/tmp/intgrl-limits-XXXXXX";
    int fd = mkstemp(name);
    if (fd >= 0) close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~TempFile() {
    std::remove(path_.c_str());
    std::remove((path_ + ".csv").c_str());
  }
  const std::string& path() const { return path_; }
  std::string csv() const { return path_ + ".csv"; }

 private:
  std::string path_;
};

// Y' = 1 with RECT and DELT = 0.5: Y = TIME exactly at every step, so a
// run stopped after n steps has its last row at TIME = n*DELT.
constexpr const char* kRamp = R"(Y = INTGRL(0.0, 1.0)
METHOD RECT
TIMER FINTIM=1000.0, DELT=0.5, PRDEL=0.5
PRINT Y
END
STOP
)";

// Millions of steps: runs for minutes unless stopped. DELT = 2**-10, so
// the sum Y and TIME = n*DELT are both exact: Y = TIME in every row.
constexpr const char* kLong = R"(Y = INTGRL(0.0, 1.0)
METHOD RECT
TIMER FINTIM=1.0E9, DELT=0.0009765625, PRDEL=0.0009765625
PRINT Y
END
STOP
)";

std::vector<std::string> CsvRows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

bool HasCode(const std::string& err, const std::string& code) {
  return err.find("error[" + code + "]") != std::string::npos;
}

TEST(RunLimits, MaxStepsStopsAfterThatManyStepsWithExit75) {
  TempFile f(kRamp);
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --max-steps 10 --csv " + f.csv());
  EXPECT_EQ(r.exit_status, 75) << r.err;
  EXPECT_TRUE(HasCode(r.err, "E1033")) << r.err;
  std::vector<std::string> rows = CsvRows(f.csv());
  // Header, TIME 0 and the 10 steps; the last at TIME = 10 * 0.5.
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows.front(), "TIME,Y");
  EXPECT_EQ(rows.back(), "5,5");
  EXPECT_NE(r.err.find("TIME = 5 in run 1"), std::string::npos) << r.err;
}

TEST(RunLimits, MaxEvaluationsCountsDerivativeEvaluations) {
  TempFile f(kRamp);
  // RECT evaluates once per step plus once at TIME 0 (and once more per
  // accepted point): the limit is reached well before FINTIM.
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --max-evaluations 40");
  EXPECT_EQ(r.exit_status, 75) << r.err;
  EXPECT_TRUE(HasCode(r.err, "E1033")) << r.err;
  EXPECT_NE(r.err.find("--max-evaluations 40"), std::string::npos) << r.err;
}

TEST(RunLimits, TimeoutStopsAHopelesslyLongRunWithExit124) {
  TempFile f(kLong);
  auto start = std::chrono::steady_clock::now();
  ProcessResult r = RunIntgrl("run " + f.path() + " --quiet --timeout 0.5 --csv " + f.csv());
  std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.exit_status, 124) << r.err;
  EXPECT_TRUE(HasCode(r.err, "E1034")) << r.err;
  EXPECT_LT(took.count(), 20.0);
  std::vector<std::string> rows = CsvRows(f.csv());
  ASSERT_GT(rows.size(), 2u);
  // Every row complete: TIME and Y, equal (Y = TIME).
  const std::string& last = rows.back();
  std::size_t comma = last.find(',');
  ASSERT_NE(comma, std::string::npos) << last;
  EXPECT_EQ(last.substr(0, comma).size() > 0, true);
  EXPECT_EQ(std::stod(last.substr(0, comma)), std::stod(last.substr(comma + 1))) << last;
}

// Starts intgrl, sends SIGINT after `delay`, returns the exit status.
int InterruptAfter(const std::vector<std::string>& args, std::chrono::milliseconds delay,
                   std::string& err) {
  char err_name[] = "/tmp/intgrl-limits-err-XXXXXX";
  int err_fd = mkstemp(err_name);
  pid_t pid = fork();
  if (pid == 0) {
    dup2(err_fd, 2);
    int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    std::vector<char*> argv;
    std::string binary = intgrl::test::IntgrlBinary();
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  close(err_fd);
  err = ReadFile(err_name);
  std::remove(err_name);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RunLimits, SigintEndsTheRunCleanlyWithExit130AndCompleteRows) {
  TempFile f(kLong);
  std::string err;
  int status = InterruptAfter({"run", f.path(), "--csv", f.csv()}, std::chrono::milliseconds(700), err);
  EXPECT_EQ(status, 130) << err;
  EXPECT_NE(err.find("error[E1035]"), std::string::npos) << err;
  std::vector<std::string> rows = CsvRows(f.csv());
  ASSERT_GT(rows.size(), 2u) << err;
  EXPECT_EQ(rows.front(), "TIME,Y");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::size_t comma = rows[i].find(',');
    ASSERT_NE(comma, std::string::npos) << rows[i];
    EXPECT_EQ(std::stod(rows[i].substr(0, comma)), std::stod(rows[i].substr(comma + 1))) << rows[i];
  }
}

TEST(RunLimits, AnUnreadableListingIsE1037WithExit66) {
  ProcessResult r = RunIntgrl("run /nonexistent/intgrl/listing.csmp");
  EXPECT_EQ(r.exit_status, 66);
  EXPECT_TRUE(HasCode(r.err, "E1037")) << r.err;
}

TEST(RunLimits, BadLimitValuesAreUsageErrors) {
  TempFile f(kRamp);
  EXPECT_EQ(RunIntgrl("run " + f.path() + " --max-steps 0").exit_status, 64);
  EXPECT_EQ(RunIntgrl("run " + f.path() + " --timeout -1").exit_status, 64);
}

}  // namespace
}  // namespace intgrl::testing
