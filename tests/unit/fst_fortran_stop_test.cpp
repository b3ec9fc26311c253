// STOP in a FORTRAN subprogram of an FST listing: a run-time error (E1106)
// that ends the run where it stands, located at the FORTRAN statement, with
// the output written before it kept; the JIT stops as the interpreter does.
//
// The model: X' = X from X = 1 with Euler steps of 1, so X(t) = 2^t; GROW
// sets Y = 2 X + 1 and stops when X > 5, that is in the evaluation at
// TIME 3 (X = 8). The rows of TIME 0, 1 and 2 (Y = 3, 5, 9) are printed.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "runtime/eval/jit.h"
#include "tests/support/process.h"
#include "tests/support/fst_run.h"

namespace intgrl::testing {
namespace {

constexpr const char* kStop = R"(DEFINE_CALL GROW(INPUT, OUTPUT)
TITLE stop
TIMER STTIME = 0.; FINTIM = 5.; DELT = 1.; PRDEL = 1.
TRANSLATION_GENERAL DRIVER='EUDRIV'
INCON XI = 1.
PRINT X, Y
DYNAMIC
   X = INTGRL(XI, X)
   CALL GROW(X, Y)
END
STOP
      SUBROUTINE GROW(X, Y)
      Y = 2. * X + 1.
      IF (X .GT. 5.) STOP 'X is too large'
      Y = Y + 0.
      END
)";

FstRun RunStop(const std::string& text, runtime::Tier tier) { return RunFst(text, "model.fst", tier); }

TEST(FstStop, EndsTheRunWithTheMessageAndTheFortranLocation) {
  FstRun r = RunStop(kStop, runtime::Tier::Interp);
  EXPECT_EQ(r.status, runtime::RunStatus::RuntimeError) << r.diagnostics;
  EXPECT_TRUE(Has(r.diagnostics, "model.fst:14:22")) << r.diagnostics;
  EXPECT_TRUE(Has(r.diagnostics, "E1106")) << r.diagnostics;
  EXPECT_TRUE(Has(r.diagnostics, "STOP 'X is too large' at TIME = 3 in run 1: the run ends here")) << r.diagnostics;
  // The FORTRAN line and a caret under STOP, and the CALL it came from.
  EXPECT_TRUE(Has(r.diagnostics, "IF (X .GT. 5.) STOP 'X is too large'")) << r.diagnostics;
  EXPECT_TRUE(Has(r.diagnostics, "model.fst:9:4")) << r.diagnostics;
  ASSERT_EQ(r.runs.size(), 1u);
  const runtime::Series& s = r.runs[0];
  ASSERT_EQ(s.times.size(), 3u);
  const std::vector<double> y = s.values("Y");
  EXPECT_DOUBLE_EQ(y[0], 3.0);
  EXPECT_DOUBLE_EQ(y[1], 5.0);
  EXPECT_DOUBLE_EQ(y[2], 9.0);
}

TEST(FstStop, PlainStopToo) {
  std::string text = kStop;
  text.replace(text.find(" 'X is too large'"), 17, "");
  FstRun r = RunStop(text, runtime::Tier::Interp);
  EXPECT_EQ(r.status, runtime::RunStatus::RuntimeError) << r.diagnostics;
  EXPECT_TRUE(Has(r.diagnostics, "STOP at TIME = 3 in run 1: the run ends here")) << r.diagnostics;
}

TEST(FstStop, NotReachedIsNoError) {
  std::string text = kStop;
  text.replace(text.find("X .GT. 5."), 9, "X .GT. 50");
  FstRun r = RunStop(text, runtime::Tier::Interp);
  EXPECT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  EXPECT_FALSE(Has(r.diagnostics, "E1106")) << r.diagnostics;
  EXPECT_EQ(r.runs.at(0).times.size(), 6u);
}

TEST(FstStop, TheJitStopsAsInterpreted) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  FstRun ref = RunStop(kStop, runtime::Tier::Interp);
  FstRun jit = RunStop(kStop, runtime::Tier::Jit);
  EXPECT_GT(jit.stats.native_phases, 0);
  EXPECT_EQ(ref.status, jit.status);
  EXPECT_EQ(ref.diagnostics, jit.diagnostics);
  ASSERT_EQ(ref.runs.size(), jit.runs.size());
  EXPECT_EQ(ref.runs[0].times, jit.runs[0].times);
  EXPECT_EQ(ref.runs[0].rows, jit.runs[0].rows);
}

// From the command line: exit status 70, and the RES.DAT and CSV rows
// written before the STOP are kept.
TEST(FstStop, CommandLineKeepsTheOutput) {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("intgrl_fst_stop_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "model.fst") << kStop;
  ProcessResult r = RunIntgrl("run " + (dir / "model.fst").string() + " --res " + (dir / "res.dat").string() + " --csv " +
                (dir / "out.csv").string());
  EXPECT_EQ(r.exit_status, 70) << r.err;
  EXPECT_TRUE(Has(r.err, "model.fst:14:22")) << r.err;
  EXPECT_TRUE(Has(r.err, "^")) << r.err;
  std::string res = ReadFile((dir / "res.dat").string());
  std::string csv = ReadFile((dir / "out.csv").string());
  std::filesystem::remove_all(dir);
  // RES.DAT: TIME 2 (Y = 9) is the last row.
  EXPECT_TRUE(Has(res, "9.0000")) << res;
  EXPECT_FALSE(Has(res, "17.000")) << res;
  // CSV: the header and three rows.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
}

}  // namespace
}  // namespace intgrl::testing
