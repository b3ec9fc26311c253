// The command line's part of issue 13: mistakes on it caught as usage
// errors with a suggestion, --werror, `check` as a gate, runs that must not
// be lost (--keep-going, JSON steps and parameters, --outdir, buffered CSV),
// a listing from standard input and as an executable script.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// A directory for the files of one test, removed at its end.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/intgrl-cli-XXXXXX";
    dir_ = mkdtemp(name);
  }
  ~TempDir() { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::string p = dir_ + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

 private:
  std::string dir_;
};

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Y' = -MU*Y, Y(0) = 1: Y(1) = EXP(-MU).
constexpr const char* kFamily = R"(TITLE FAMILY
PARAM MU=(0.0, 0.1, 0.3)
Y = INTGRL(1.0, -MU*Y)
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT Y
END
STOP
)";

TEST(CliMistakes, AnUnknownMethodOptionIsAUsageErrorWithASuggestion) {
  TempDir d;
  ProcessResult r = RunIntgrl("run " + d.Write("f.csmp", kFamily) + " --method RK4");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "--method RK4 is not an integration method intgrl knows")) << r.err;
  EXPECT_TRUE(Has(r.err, "RK5")) << r.err;
  EXPECT_TRUE(Has(r.err, "RKSFX?")) << r.err;
  EXPECT_FALSE(Has(r.err, ".csmp:")) << "not located in the listing: " << r.err;
  EXPECT_EQ(r.out, "");
}

// CLI11 says only "The following argument was not expected"; the user is
// told the option or subcommand they meant, and nothing runs.
TEST(CliMistakes, AMisspeltOptionIsNamedWithASuggestion) {
  TempDir d;
  const std::string file = d.Write("f.csmp", kFamily);
  ProcessResult r = RunIntgrl("run " + file + " --metod RK5");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "unknown option --metod; did you mean --method?")) << r.err;
  EXPECT_EQ(r.out, "");

  r = RunIntgrl("run " + file + " --tire=jit");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "unknown option --tire; did you mean --tier?")) << r.err;

  r = RunIntgrl("sweep " + file + " --lane 4");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "did you mean --lanes?")) << r.err;
}

// A count or limit out of range is named with what it must be, not with
// CLI11's range up to the largest double written out in 309 digits.
TEST(CliMistakes, ACountOutOfRangeSaysWhatItMustBe) {
  TempDir d;
  const std::string listing = d.Write("f.csmp", kFamily);
  ProcessResult steps = RunIntgrl("run " + listing + " --max-steps 0");
  EXPECT_EQ(steps.exit_status, 64);
  EXPECT_TRUE(Has(steps.err, "--max-steps: 0 is not a number above 0")) << steps.err;
  EXPECT_FALSE(Has(steps.err, "179769")) << steps.err;
  ProcessResult jobs = RunIntgrl("sweep " + listing + " --list MU=0.1,0.2 --metric 'M=max(Y)' -j 0");
  EXPECT_EQ(jobs.exit_status, 64);
  EXPECT_TRUE(Has(jobs.err, "is not a number above 0")) << jobs.err;
  EXPECT_EQ(steps.out, "");
}

// Two REAL arithmetics cannot both take: before, --ibm-float won silently.
TEST(CliMistakes, IbmFloatAndFloat32AreExclusive) {
  TempDir d;
  ProcessResult r = RunIntgrl("run " + d.Write("f.csmp", kFamily) + " --ibm-float --float32");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "--ibm-float excludes --float32")) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(CliMistakes, AMisspeltSubcommandIsNamedWithASuggestion) {
  TempDir d;
  ProcessResult r = RunIntgrl("rnu " + d.Write("f.csmp", kFamily));
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "unknown command rnu; did you mean run?")) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(CliMistakes, AnOptionFarFromEveryNameGetsNoGuess) {
  TempDir d;
  ProcessResult r = RunIntgrl("run " + d.Write("f.csmp", kFamily) + " --zzzzzzzz");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "--zzzzzzzz")) << r.err;
  EXPECT_FALSE(Has(r.err, "did you mean")) << r.err;
}

// --set takes one NAME=VALUE per use, so the listing may follow it: before
// that, `run --set MU=0.2 f.csmp` took f.csmp as a second setting and said
// "file is required".
TEST(CliMistakes, SetTakesOneValueSoTheFileMayFollowIt) {
  TempDir d;
  ProcessResult r = RunIntgrl("run --set MU=0.2 " + d.Write("f.csmp", kFamily));
  EXPECT_EQ(r.exit_status, 0) << r.err;
  // Y(1) = EXP(-0.2) = 0.81873 (RKSFX at DELT 0.01 to 5 digits).
  EXPECT_TRUE(Has(r.out, ".81873")) << r.out;
}

TEST(CliMistakes, SetOfAFamilyVariableMakesOneRunWithThatValue) {
  TempDir d;
  ProcessResult r = RunIntgrl("run " + d.Write("f.csmp", kFamily) + " --set MU=0.2");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(Count(r.out, "RUN 1    MU = .20000 (--set)\n"), 1) << r.out;
  EXPECT_EQ(Count(r.out, "RUN 2"), 0) << r.out;
  EXPECT_EQ(Count(r.out, "TIMER VARIABLES"), 1) << r.out;
  // EXP(-0.2) = .818731; RK4 with DELT 0.01 agrees to 1e-10.
  EXPECT_TRUE(Has(r.out, "\n1.00000       .81873\n")) << r.out;
  EXPECT_TRUE(Has(r.err, ":2:7: note[W1086]: --set MU=0.2 replaces the family of 3 values of MU")) << r.err;
}

// Y' = -Y with RKS: the error bounds from the command line.
constexpr const char* kDecay = R"(TITLE DECAY
Y = INTGRL(1.0, -Y)
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.5
PRINT Y
END
STOP
)";

nlohmann::json Json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(CliMistakes, SetRelerrAndAbserrBoundEveryIntegrator) {
  TempDir d;
  std::string f = d.Write("d.csmp", kDecay);
  ProcessResult loose = RunIntgrl("run " + f + " --quiet --set RELERR=1e-2 --set ABSERR=1e-2 --json " + d.path("l.json"));
  ProcessResult tight = RunIntgrl("run " + f + " --quiet --set RELERR=1e-10 --set ABSERR=1e-12 --json " + d.path("t.json"));
  ASSERT_EQ(loose.exit_status, 0) << loose.err;
  ASSERT_EQ(tight.exit_status, 0) << tight.err;
  nlohmann::json l = Json(d.path("l.json")), t = Json(d.path("t.json"));
  EXPECT_GT(t["runs"][0]["timer"]["steps"].get<long long>(), l["runs"][0]["timer"]["steps"].get<long long>());
  double y = t["runs"][0]["series"]["Y"].back().get<double>();
  EXPECT_NEAR(y, std::exp(-1.0), 1e-9);
  ProcessResult delmax = RunIntgrl("run " + f + " --quiet --set DELMAX=0.01 --json " + d.path("m.json"));
  ASSERT_EQ(delmax.exit_status, 0) << delmax.err;
  EXPECT_EQ(Json(d.path("m.json"))["runs"][0]["timer"]["DELMAX"].get<double>(), 0.01);
  EXPECT_GE(Json(d.path("m.json"))["runs"][0]["timer"]["steps"].get<long long>(), 100);
}

TEST(CliMistakes, AMisspeltSetNameIsSuggested) {
  TempDir d;
  ProcessResult r = RunIntgrl("run " + d.Write("f.csmp", kFamily) + " --set MUU=0.2");
  EXPECT_EQ(r.exit_status, 65);
  EXPECT_TRUE(Has(r.err, "--set MUU: the listing has no variable of that name; did you mean MU?")) << r.err;
}

// PRINT names Z, which nothing sets: W0130.
constexpr const char* kWarned = "Y = INTGRL(1.0, -Y)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y, Z\nEND\n";

TEST(CliMistakes, WerrorMakesWarningsErrorsAndRunsNothing) {
  TempDir d;
  std::string f = d.Write("w.csmp", kWarned);
  ProcessResult plain = RunIntgrl("run " + f);
  EXPECT_EQ(plain.exit_status, 0) << plain.err;
  ProcessResult r = RunIntgrl("run " + f + " --werror");
  EXPECT_EQ(r.exit_status, 65);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(Has(r.err, "w.csmp:3:10: error[W0130]")) << r.err;
  ProcessResult c = RunIntgrl("check " + f + " --werror");
  EXPECT_EQ(c.exit_status, 65);
  EXPECT_EQ(c.out, "");
}

TEST(CliMistakes, CheckSaysOkTakesSetAndIsQuietOnRequest) {
  TempDir d;
  std::string f = d.Write("f.csmp", kFamily);
  ProcessResult ok = RunIntgrl("check " + f);
  EXPECT_EQ(ok.exit_status, 0) << ok.err;
  EXPECT_EQ(ok.out, "ok\n");
  ProcessResult quiet = RunIntgrl("check --quiet " + f);
  EXPECT_EQ(quiet.exit_status, 0);
  EXPECT_EQ(quiet.out, "");
  ProcessResult set = RunIntgrl("check " + f + " --set MU=0.5 --set FINTIM=2");
  EXPECT_EQ(set.exit_status, 0) << set.err;
  ProcessResult bad = RunIntgrl("check " + f + " --set Q=1");
  EXPECT_EQ(bad.exit_status, 65);
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(RunIntgrl("check " + f + " --method RK4").exit_status, 64);
}

// A family whose second member divides by zero at TIME 0 (DELTA = 0): F is
// MU*Y/DELTA. Y' = -F: with DELTA = 0.5, Y(1) = EXP(-0.6); DELTA = 1, EXP(-0.3).
constexpr const char* kFailing = R"(TITLE KEEP GOING
PARAM MU=0.3
PARAM DELTA=(0.5, 0.0, 1.0)
F = MU*Y/DELTA
Y = INTGRL(1.0, -F)
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT Y, F
END
STOP
)";

TEST(CliMistakes, WithoutKeepGoingTheJobStopsAtTheFailedRun) {
  TempDir d;
  ProcessResult r = RunIntgrl("run " + d.Write("k.csmp", kFailing));
  EXPECT_EQ(r.exit_status, 70);
  EXPECT_EQ(Count(r.out, "RUN 3 OF 3"), 0) << r.out;
}

TEST(CliMistakes, KeepGoingReportsTheFailedRunAndMakesTheRest) {
  TempDir d;
  std::string f = d.Write("k.csmp", kFailing);
  ProcessResult r = RunIntgrl("run " + f + " --keep-going --csv " + d.path("k.csv") + " --json " + d.path("k.json"));
  EXPECT_EQ(r.exit_status, 70);
  EXPECT_EQ(Count(r.out, "RUN 3 OF 3"), 1) << r.out;
  EXPECT_TRUE(Has(r.err, "E1027")) << r.err;
  EXPECT_TRUE(Has(r.err, "note[W1087]: run 2 (DELTA = 0) failed; its rows so far are kept and the runs after it are still made")) << r.err;
  // Run 3: EXP(-0.3) = .740818.
  EXPECT_TRUE(Has(r.out, "\n1.00000       .74082")) << r.out;
  nlohmann::json j = Json(d.path("k.json"));
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["runs"][1]["failed"], true);
  EXPECT_EQ(j["runs"][1]["parameters"]["DELTA"].get<double>(), 0.0);
  EXPECT_EQ(j["runs"][1]["parameters"]["MU"].get<double>(), 0.3);
  EXPECT_EQ(j["runs"][2]["parameters"]["DELTA"].get<double>(), 1.0);
  // The CSV holds runs 1 and 3 whole (3 rows each: TIME 0, 0.5, 1) and is
  // complete: every line has the header's columns.
  std::string csv = ReadFile(d.path("k.csv"));
  EXPECT_EQ(Count(csv, "\n1,"), 3) << csv;
  EXPECT_EQ(Count(csv, "\n3,"), 3) << csv;
  EXPECT_EQ(csv.back(), '\n');
}

TEST(CliMistakes, JsonTimerStepsAreTheStepsTaken) {
  TempDir d;
  std::string f = d.Write("d.csmp", kDecay);
  ProcessResult fixed = RunIntgrl("run " + f + " --quiet --method RKSFX --json " + d.path("f.json"));
  ASSERT_EQ(fixed.exit_status, 0) << fixed.err;
  EXPECT_EQ(Json(d.path("f.json"))["runs"][0]["timer"]["steps"], 10);  // FINTIM/DELT = 1/0.1
  ProcessResult cvode = RunIntgrl("run " + f + " --quiet --method CVODE --stats --json " + d.path("c.json"));
  ASSERT_EQ(cvode.exit_status, 0) << cvode.err;
  nlohmann::json c = Json(d.path("c.json"));
  // One run: its steps are the job's, which --stats counts too.
  EXPECT_EQ(c["runs"][0]["timer"]["steps"], c["statistics"]["steps"]);
  EXPECT_NE(c["runs"][0]["timer"]["steps"], 10);
}

TEST(CliMistakes, OutdirIsMadeWithItsParents) {
  TempDir d;
  std::string f = d.Write("d.csmp", kDecay);
  std::string out = d.path("plots/a/b");
  ProcessResult r = RunIntgrl("run " + f + " --quiet --plot Y --outdir " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  bool found = false;
  for (const auto& e : std::filesystem::directory_iterator(out)) found = found || e.path().extension() == ".png";
  EXPECT_TRUE(found);
}

TEST(CliMistakes, DashReadsTheListingFromStandardInput) {
  TempDir d;
  std::string f = d.Write("d.csmp", kDecay);
  ProcessResult r = RunIntgrl("run - < " + f);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  // EXP(-1) = .367879, RKS to its default bounds.
  EXPECT_TRUE(Has(r.out, "1.00000       .3678")) << r.out;
  ProcessResult bad = RunIntgrl("check - < " + d.Write("bad.csmp", "Y = 2*(Z\nEND\n"));
  EXPECT_EQ(bad.exit_status, 65);
  EXPECT_TRUE(Has(bad.err, "<stdin>:1:")) << bad.err;
}

TEST(CliMistakes, AListingRunsAsAnExecutableScript) {
  TempDir d;
  std::string f = d.Write("decay", std::string("#!/usr/bin/env -S intgrl run\n") + kDecay);
  ASSERT_EQ(chmod(f.c_str(), 0755), 0);
  std::string bin_dir = std::filesystem::path(intgrl::test::IntgrlBinary()).parent_path().string();
  std::string command = "PATH=" + bin_dir + ":$PATH " + f + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  EXPECT_TRUE(Has(out, "DECAY")) << out;
  EXPECT_TRUE(Has(out, "1.00000       .3678")) << out;
}

}  // namespace
}  // namespace intgrl::testing
