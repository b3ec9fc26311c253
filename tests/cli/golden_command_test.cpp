// `intgrl test` as a user runs it: cases found in a folder, the report, the
// exit status (0, 1, 65, 66), NAME.args, --update, --rtol/--atol, -j, and
// the JUnit file read back with expat.
//
// The expected numbers are analytic: Y' = -K*Y, Y(0) = 1 is EXP(-K*TIME),
// integrated by RKSFX with DELT = 0.01, whose error (about 3E-11) is far
// below the printed digits: EXP(-.5) = .60653, EXP(-1) = .36788, EXP(-2) =
// .13534.
#include <gtest/gtest.h>

#include <expat.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/intgrl-test-cmd-XXXXXX";
    path_ = mkdtemp(name) ? name : "/tmp";
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  void Write(const std::string& name, const std::string& text) const { std::ofstream(file(name)) << text; }

 private:
  std::string path_;
};

const char* kDecay =
    "TITLE DECAY\nPARAM K=1.0\nY = INTGRL(1.0, -K*Y)\nMETHOD RKSFX\n"
    "TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n";

// A transcription of the run's printout, TIME 0, .5 and 1 for K = 1.
const char* kDecayPrintout =
    "DECAY\n\nTIME          Y\n.0            1.0000\n.500000       .60653\n1.00000       .36788\n";

TEST(TestCommand, APassingCase) {
  TempDir dir;
  dir.Write("decay.csmp", kDecay);
  dir.Write("decay.out", kDecayPrintout);
  ProcessResult r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "PASS " + dir.file("decay") + "\n1 passed, 0 failed\n");
  EXPECT_EQ(r.err, "");
}

TEST(TestCommand, AValueOffByMoreThanOneUnitFails) {
  TempDir dir;
  dir.Write("decay.csmp", kDecay);
  // .36790 is two units above EXP(-1) = .367879.
  dir.Write("decay.out", "TIME  Y\n.0  1.0000\n.500000  .60654\n1.00000  .36790\n");
  ProcessResult r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 1) << r.out << r.err;
  EXPECT_EQ(r.out, "FAIL " + dir.file("decay") +
                       ": 1 of 3 values differ\n"
                       "  run 1, TIME 1.00000, Y: expected .36790, got 0.3678794412 (tolerance 1e-05)\n"
                       "0 passed, 1 failed\n");
  // --atol widens the tolerance past it (.36790 - .367879 = 2.1E-05).
  EXPECT_EQ(RunIntgrl("test --atol 2E-5 " + dir.path()).exit_status, 0);
  EXPECT_EQ(RunIntgrl("test --rtol 1E-4 " + dir.path()).exit_status, 0);
  EXPECT_EQ(RunIntgrl("test --rtol 1E-5 " + dir.path()).exit_status, 1);
}

TEST(TestCommand, OnlyTheRowsPresentAreComparedButEachMustBeInTheRun) {
  TempDir dir;
  dir.Write("decay.csmp", kDecay);
  dir.Write("decay.out", "TIME  Y\n.500000  .60653\n");  // a page cut short
  EXPECT_EQ(RunIntgrl("test " + dir.path()).exit_status, 0);
  dir.Write("decay.out", "TIME  Y\n.500000  .60653\n2.00000  .13534\n");
  ProcessResult r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_TRUE(Has(r.out, "1 of 2 values differ\n  run 1, TIME 2.00000: no output point at this time "
                         "(the run's last is at 1)\n"))
      << r.out;
  // A second run the listing does not make.
  dir.Write("decay.out", "TIME  Y\n.0  1.0000\nTIME  Y\n.0  1.0000\n");
  r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_TRUE(Has(r.out, "  run 2, TIME .0: the listing made 1 run\n")) << r.out;
  // A name the listing does not have.
  dir.Write("decay.out", "TIME  Y  YY\n.0  1.0000  1.0000\n");
  r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_TRUE(Has(r.out, "YY is not a variable of the listing")) << r.out;
}

TEST(TestCommand, ArgsFileHoldsRunOptions) {
  TempDir dir;
  dir.Write("fast.csmp", kDecay);
  dir.Write("fast.args", "--set K=2 --tier interp\n");
  dir.Write("fast.out", "TIME  Y\n.500000  .36788\n1.00000  .13534\n");
  ProcessResult r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 0) << r.out;
  dir.Write("fast.args", "--set K\n");
  r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 65) << r.out;
  EXPECT_TRUE(Has(r.out, "fast.args: --set wants NAME=VALUE with a number, not 'K'")) << r.out;
  // Output options and --help have no place in a case.
  for (const char* option : {"--csv x.csv", "--quiet", "--help"}) {
    dir.Write("fast.args", std::string(option) + "\n");
    r = RunIntgrl("test " + dir.path());
    EXPECT_EQ(r.exit_status, 65) << option << r.out;
    EXPECT_TRUE(Has(r.out, "fast.args: The following argument")) << r.out;
  }
}

TEST(TestCommand, ExitStatusForListingErrorsAndUnreadableFiles) {
  TempDir dir;
  dir.Write("bad.csmp", "Y = INTGRL(1.0, -Y)\nTIMR FINTIM=1.0\nPRINT Y\nEND\n");
  dir.Write("bad.out", kDecayPrintout);
  ProcessResult r = RunIntgrl("test " + dir.file("bad.csmp"));
  EXPECT_EQ(r.exit_status, 65) << r.out;
  EXPECT_TRUE(Has(r.out, "FAIL " + dir.file("bad") + ": the listing has errors\n  " + dir.file("bad.csmp") + ":2:"))
      << r.out;
  // An expected file with no table in it cannot be read: 66, and 66 wins
  // over 65 and 1 when the cases differ.
  dir.Write("empty.csmp", kDecay);
  dir.Write("empty.out", "nothing transcribed yet\n");
  r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 66) << r.out;
  EXPECT_TRUE(Has(r.out, "FAIL " + dir.file("empty") + ": cannot read the values of " + dir.file("empty.out") +
                             "\n  " + dir.file("empty.out") + ": no PRINT table"))
      << r.out;
  EXPECT_TRUE(Has(r.out, "0 passed, 2 failed\n")) << r.out;
  // A PATH that is not there, a listing without an expected file, no cases.
  r = RunIntgrl("test " + dir.file("missing.csmp"));
  EXPECT_EQ(r.exit_status, 66);
  EXPECT_EQ(r.err, "intgrl test: cannot read " + dir.file("missing.csmp") + "\n");
  dir.Write("alone.csmp", kDecay);
  r = RunIntgrl("test " + dir.file("alone.csmp"));
  EXPECT_EQ(r.exit_status, 66);
  EXPECT_TRUE(Has(r.out, "no expected file " + dir.file("alone") + ".out, " + dir.file("alone") + ".res or")) << r.out;
  TempDir empty;
  r = RunIntgrl("test " + empty.path());
  EXPECT_EQ(r.exit_status, 66);
  EXPECT_TRUE(Has(r.err, "no test cases")) << r.err;
  EXPECT_EQ(RunIntgrl("test").exit_status, 64);
  EXPECT_EQ(RunIntgrl("test -j 0 " + dir.path()).exit_status, 64);
}

TEST(TestCommand, UpdateWritesCsvWhenThereIsNoExpectedFileAndSaysSo) {
  TempDir dir;
  dir.Write("decay.csmp", kDecay);
  ProcessResult none = RunIntgrl("test " + dir.path());
  EXPECT_EQ(none.exit_status, 66);  // no case without --update
  ProcessResult r = RunIntgrl("test --update " + dir.path());
  EXPECT_EQ(r.exit_status, 0) << r.out;
  EXPECT_EQ(r.out, "UPDATED " + dir.file("decay.csv") + "\n0 passed, 0 failed, 1 files updated, 0 unchanged\n");
  ProcessResult run = RunIntgrl("run --quiet --csv " + dir.file("run.csv") + " " + dir.file("decay.csmp"));
  ASSERT_EQ(run.exit_status, 0);
  EXPECT_EQ(ReadFile(dir.file("decay.csv")), ReadFile(dir.file("run.csv")));
  std::remove(dir.file("run.csv").c_str());
  r = RunIntgrl("test --update " + dir.path());
  EXPECT_EQ(r.out, "UNCHANGED " + dir.file("decay") + "\n0 passed, 0 failed, 0 files updated, 1 unchanged\n");
  r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 0) << r.out;
  // A CSV value changed in its 13th digit fails at the default rtol 1e-12.
  std::string csv = ReadFile(dir.file("decay.csv"));
  std::size_t at = csv.find("0.36787944");
  ASSERT_NE(at, std::string::npos) << csv;
  csv.replace(at, 10, "0.36787945");
  dir.Write("decay.csv", csv);
  r = RunIntgrl("test " + dir.path());
  EXPECT_EQ(r.exit_status, 1) << r.out;
  EXPECT_TRUE(Has(r.out, "run 1, TIME 1, Y: expected 0.36787945")) << r.out;
}

TEST(TestCommand, UpdateRewritesAPrintoutAsIntgrlRunPrintsIt) {
  TempDir dir;
  dir.Write("decay.csmp", kDecay);
  dir.Write("decay.out", "TIME  Y\n.0  2.0000\n");
  EXPECT_EQ(RunIntgrl("test " + dir.path()).exit_status, 1);
  ProcessResult r = RunIntgrl("test --update " + dir.path());
  EXPECT_EQ(r.out, "UPDATED " + dir.file("decay.out") + "\n0 passed, 0 failed, 1 files updated, 0 unchanged\n");
  EXPECT_EQ(ReadFile(dir.file("decay.out")), RunIntgrl("run " + dir.file("decay.csmp")).out);
  EXPECT_EQ(RunIntgrl("test " + dir.path()).exit_status, 0);
}

// An FST listing without an expected file gets its RES.DAT table, NAME.res,
// as `intgrl run` prints it. EUDRIV is Euler: X(1) = 1 - K = 0.9 and X(2) =
// 0.81 exactly, so the table's values can be checked by eye.
TEST(TestCommand, UpdateWritesResDatForAnFstListingWithoutExpectedFile) {
  TempDir dir;
  dir.Write("decay.fst", "TITLE DECAY\nINCON XI=1.\nPARAM K=0.1\nDYNAMIC\nX = INTGRL(XI, RX)\nRX = -K*X\n"
                         "TIMER STTIME=0.; FINTIM=2.; DELT=1.; PRDEL=1.\nPRINT X\nEND\n");
  ProcessResult r = RunIntgrl("test --update " + dir.path());
  EXPECT_EQ(r.exit_status, 0) << r.out;
  EXPECT_EQ(r.out, "UPDATED " + dir.file("decay.res") + "\n0 passed, 0 failed, 1 files updated, 0 unchanged\n");
  const std::string res = ReadFile(dir.file("decay.res"));
  EXPECT_EQ(res, RunIntgrl("run " + dir.file("decay.fst")).out);
  EXPECT_TRUE(Has(res, "0.90000")) << res;
  EXPECT_TRUE(Has(res, "0.81000")) << res;
  EXPECT_EQ(RunIntgrl("test " + dir.path()).exit_status, 0);
}

// Parallel cases report in case order, as one at a time does.
TEST(TestCommand, JobsKeepTheOrder) {
  TempDir dir;
  for (const char* name : {"a", "b", "c", "d"}) {
    dir.Write(std::string(name) + ".csmp", kDecay);
    dir.Write(std::string(name) + ".out", kDecayPrintout);
  }
  ProcessResult one = RunIntgrl("test " + dir.path());
  ProcessResult four = RunIntgrl("test -j 4 " + dir.path());
  EXPECT_EQ(one.exit_status, 0);
  EXPECT_EQ(four.exit_status, 0);
  EXPECT_EQ(one.out, four.out);
  EXPECT_EQ(RunIntgrl("test --quiet " + dir.path()).out, "4 passed, 0 failed\n");
}

// SIGINT: the running case stops at its next step, the others are not run,
// the report is whole, and the exit status is 130.
TEST(TestCommand, SigintStopsTheCasesWithExit130) {
  TempDir dir;
  // 1E8 steps of RKSFX: minutes, far longer than the test waits.
  for (const char* name : {"a", "b", "c"}) {
    dir.Write(std::string(name) + ".csmp",
              "Y = INTGRL(1.0, -Y)\nMETHOD RKSFX\nTIMER FINTIM=100.0, DELT=1.0E-6, PRDEL=1.0\nPRINT Y\nEND\nSTOP\n");
    dir.Write(std::string(name) + ".out", "TIME  Y\n.0  1.0000\n");
  }
  const std::string out_path = dir.file("report.txt");
  pid_t pid = fork();
  if (pid == 0) {
    int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out_fd, 1);
    int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 2);
    std::string binary = intgrl::test::IntgrlBinary();
    std::string command = "test", folder = dir.path();
    char* argv[] = {binary.data(), command.data(), folder.data(), nullptr};
    execv(binary.c_str(), argv);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string report = ReadFile(out_path);
  EXPECT_TRUE(Has(report, "FAIL " + dir.file("a") + ": the run failed part-way\n")) << report;
  EXPECT_TRUE(Has(report, "FAIL " + dir.file("b") + ": not run: interrupted\n")) << report;
  EXPECT_TRUE(Has(report, "FAIL " + dir.file("c") + ": not run: interrupted\n")) << report;
  EXPECT_TRUE(Has(report, "0 passed, 3 failed\n")) << report;
}

// The JUnit file, parsed back with expat: elements, counts, messages.
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
};

struct XmlDocument {
  std::vector<XmlElement> elements;
  std::vector<std::size_t> open;
  bool ok = false;
};

XmlDocument ParseXml(const std::string& text) {
  XmlDocument doc;
  XML_Parser parser = XML_ParserCreate("UTF-8");
  XML_SetUserData(parser, &doc);
  XML_SetElementHandler(
      parser,
      [](void* data, const XML_Char* name, const XML_Char** attributes) {
        auto* d = static_cast<XmlDocument*>(data);
        XmlElement e{name, {}, ""};
        for (int k = 0; attributes[k] != nullptr; k += 2) e.attributes[attributes[k]] = attributes[k + 1];
        d->open.push_back(d->elements.size());
        d->elements.push_back(e);
      },
      [](void* data, const XML_Char*) { static_cast<XmlDocument*>(data)->open.pop_back(); });
  XML_SetCharacterDataHandler(parser, [](void* data, const XML_Char* s, int length) {
    auto* d = static_cast<XmlDocument*>(data);
    if (!d->open.empty()) d->elements[d->open.back()].text.append(s, static_cast<std::size_t>(length));
  });
  doc.ok = XML_Parse(parser, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_OK;
  XML_ParserFree(parser);
  return doc;
}

TEST(TestCommand, JUnitReportReadsBack) {
  TempDir dir;
  dir.Write("good.csmp", kDecay);
  dir.Write("good.out", kDecayPrintout);
  dir.Write("off.csmp", kDecay);
  dir.Write("off.out", "TIME  Y\n1.00000  .36790\n");
  dir.Write("wrong.csmp", "Y = INTGRL(1.0, -Y)\nTIMR FINTIM=1.0 & <x>\nPRINT Y\nEND\n");
  dir.Write("wrong.out", kDecayPrintout);
  const std::string report = dir.file("report.xml");
  ProcessResult r = RunIntgrl("test --junit " + report + " " + dir.path());
  EXPECT_EQ(r.exit_status, 65) << r.out;
  XmlDocument doc = ParseXml(ReadFile(report));
  ASSERT_TRUE(doc.ok) << ReadFile(report);
  ASSERT_GE(doc.elements.size(), 2u);
  EXPECT_EQ(doc.elements[0].name, "testsuites");
  const XmlElement& suite = doc.elements[1];
  EXPECT_EQ(suite.name, "testsuite");
  EXPECT_EQ(suite.attributes.at("tests"), "3");
  EXPECT_EQ(suite.attributes.at("failures"), "1");
  EXPECT_EQ(suite.attributes.at("errors"), "1");
  std::vector<const XmlElement*> cases, failures, errors;
  for (const XmlElement& e : doc.elements) {
    if (e.name == "testcase") cases.push_back(&e);
    if (e.name == "failure") failures.push_back(&e);
    if (e.name == "error") errors.push_back(&e);
  }
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0]->attributes.at("name"), "good");
  EXPECT_EQ(cases[1]->attributes.at("name"), "off");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0]->attributes.at("message"),
            "1 of 1 values differ: run 1, TIME 1.00000, Y: expected .36790, got 0.3678794412 (tolerance 1e-05)");
  EXPECT_TRUE(Has(failures[0]->text, "run 1, TIME 1.00000, Y: expected .36790, got 0.3678794412"))
      << failures[0]->text;
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->attributes.at("message"), "the listing has errors");
  EXPECT_TRUE(Has(errors[0]->text, "TIMR FINTIM=1.0 & <x>")) << errors[0]->text;  // escaped, read back
  EXPECT_EQ(RunIntgrl("test --junit /nonexistent/dir/r.xml " + dir.file("good.csmp")).exit_status, 74);
}

}  // namespace
}  // namespace intgrl::testing
