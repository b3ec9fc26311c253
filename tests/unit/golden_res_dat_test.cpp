// `intgrl test` with FST RES.DAT tables as expected files (NAME.res;
// runtime/golden/res_dat_reader.h): the reader on small tables written
// here, a case whose values are worked out by hand, and LINGRA against the
// four excerpts of FST's own res.dat (../shared/fst-reference; skipped when
// absent).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "runtime/golden/case_runner.h"
#include "runtime/golden/res_dat_reader.h"
#include "tests/support/paths.h"

namespace intgrl::golden {
namespace {

namespace fs = std::filesystem;

// Two rerun sets in IPFORM 5 (tabs), as FST writes them: the header
// block, the column line, the first row of initially known values, rows
// with `-` in those columns.
// FST's header block for a run (`which` is its second line) and the column line.
std::string Header(const std::string& which) {
  return "*----------------------------------------------------------------------------\n" + which +
         "\n* Output table format  : Spreadsheet output\n* Simulation results\n* decay\n \nTIME\tK\tX\n \n";
}

const std::string kTwoSets = Header("* Output table number  :  0 (=first output table)") +
                             "   0.00000    \t 0.50000    \t       -    \n"
                             "   0.00000    \t       -    \t  1.0000    \n"
                             "   1.00000    \t       -    \t 0.50000    \n"
                             "\n\n\n\n" +
                             Header("* Output from rerun set:    1") + "   2.00000    \t       -    \t 2.50000E-03\n";

TEST(ResDatReader, HeaderBlocksColumnsRowsAndDashes) {
  ExpectedRead r = ReadResDat(kTwoSets);
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  const Expected& e = r.expected;
  ASSERT_EQ(e.tables.size(), 2u);
  EXPECT_EQ(e.tables[0].run, 1);  // output table 0
  EXPECT_EQ(e.tables[1].run, 2);  // rerun set 1
  ASSERT_EQ(e.tables[0].rows.size(), 3u);
  // The first row holds K only, the second X only: `-` is not a value.
  ASSERT_EQ(e.tables[0].rows[0].values.size(), 1u);
  EXPECT_EQ(e.tables[0].rows[0].values[0].name, "K");
  EXPECT_EQ(e.tables[0].rows[0].values[0].number.value, 0.5);
  EXPECT_EQ(e.tables[0].rows[1].values[0].name, "X");
  EXPECT_EQ(e.tables[0].rows[0].line, 9);
  // Five significant digits: one unit of the last is 1E-05 for 0.50000 and
  // 1E-07 for 2.50000E-03.
  EXPECT_NEAR(e.tables[0].rows[2].values[0].number.unit, 1e-5, 1e-12);
  EXPECT_NEAR(e.tables[1].rows[0].values[0].number.unit, 1e-8, 1e-15);
  EXPECT_EQ(e.ValueCount(), 4u);  // K, then X three times
}

TEST(ResDatReader, BlankSeparatedAndExcerpts) {
  // IPFORM 4: blanks instead of tabs; a table without the header block is
  // run 1; rows far apart (an excerpt) are all kept.
  ExpectedRead r = ReadResDat("TIME K X\n  1.0000  -  0.50000\n  133.00  -  7.0000E-40\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(r.expected.tables.size(), 1u);
  EXPECT_EQ(r.expected.tables[0].run, 1);
  EXPECT_EQ(r.expected.tables[0].rows[1].time.value, 133.0);
  EXPECT_EQ(r.expected.tables[0].rows[1].values[0].number.value, 7.0e-40);
}

TEST(ResDatReader, MistakesNameTheirLine) {
  ExpectedRead a = ReadResDat("   1.00000    \t 0.5\n");
  ASSERT_EQ(a.errors.size(), 1u);
  EXPECT_EQ(a.errors[0], "line 1: a row before the column line (TIME and the names)");
  ExpectedRead b = ReadResDat("TIME\tX\n 1.0\t 2.0\t 3.0\n 2.0\tabc\n");
  ASSERT_EQ(b.errors.size(), 2u);
  EXPECT_EQ(b.errors[0], "line 2: 3 cells under 2 column names");
  EXPECT_EQ(b.errors[1], "line 3: 'abc' under X is not a number or -");
  EXPECT_EQ(ReadResDat("* only a header\n").errors, std::vector<std::string>{"no rows"});
}

// A case in a folder of its own: decay.fst and decay.res.
class ResDatCase : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("intgrl_res_case_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  // `float32`: --float32, as a NAME.args holding it gives it (the command
  // line reads NAME.args, test_command.cpp).
  CaseResult Run(const std::string& stem, Tolerance tolerance = {}, bool float32 = false) {
    CaseSearch found = FindCases({(dir_ / (stem + ".fst")).string()}, false);
    EXPECT_EQ(found.cases.size(), 1u);
    CaseInput input;
    input.test = found.cases.at(0);
    input.load.float32 = float32;
    return RunCase(input, CaseSettings{tolerance, false});
  }
  fs::path dir_;
};

// EUDRIV is Euler: X(t) = (1 - K DELT)^t = 0.5^t from X(0) = 1, K = 0.5, and
// the rerun set with K = 0.9 gives 0.1^t: X(2) = 0.01. The file is what FST
// prints for that (five significant digits, 1PG12.5), written by hand.
constexpr const char* kDecay = R"(TITLE decay
INCON XI = 1.
PARAMETER K = 0.5
TIMER STTIME = 0.; FINTIM = 2.; DELT = 1.; PRDEL = 1.; IPFORM = 5
TRANSLATION_GENERAL DRIVER='EUDRIV'
PRINT K, X
DYNAMIC
   X = INTGRL(XI, -K * X)
END
PARAMETER K = 0.9
END
STOP
)";

std::string DecayTable(const std::string& x2_of_rerun) {
  std::string t = kTwoSets;
  const std::string row1 = "   1.00000    \t       -    \t 0.50000    \n";
  t.replace(t.find(row1), row1.size(), row1 + "   2.00000    \t       -    \t 0.25000    \n");
  t.replace(t.find(" 2.50000E-03"), 12, x2_of_rerun);
  return t;
}

TEST_F(ResDatCase, AListingAgainstItsResDat) {
  Write("decay.fst", kDecay);
  Write("decay.res", DecayTable(" 1.00000E-02"));
  CaseResult r = Run("decay");
  EXPECT_EQ(r.outcome, Outcome::Passed) << r.summary << (r.details.empty() ? "" : "\n" + r.details[0]);
  EXPECT_EQ(r.compared, 5u);  // run 1: K at 0, X at 0, 1, 2; run 2: X at 2 (the `-` cells are not values)
}

TEST_F(ResDatCase, ADifferenceIsReportedWithItsRunAndTime) {
  Write("decay.fst", kDecay);
  Write("decay.res", DecayTable(" 1.00010E-02"));  // 10 units of the last digit off
  CaseResult r = Run("decay");
  EXPECT_EQ(r.outcome, Outcome::Failed);
  EXPECT_EQ(r.summary, "1 of 5 values differ");
  ASSERT_FALSE(r.details.empty());
  EXPECT_NE(r.details[0].find("run 2, TIME 2.00000, X: expected 1.00010E-02, got 0.01"), std::string::npos)
      << r.details[0];
  // The difference is 1e-6; --rtol 1e-3 allows 1e-5 more than the unit (1e-8).
  EXPECT_EQ(Run("decay", Tolerance{1e-3, 0.0}).outcome, Outcome::Passed);
}

// LINGRA's four excerpts of FST 3.00's res.dat, put together in order,
// are a RES.DAT file with gaps: run 0 days 1-28, 133-140, 364-365, the
// header of rerun set 1, its days 1-5, then its days 358-365.
TEST_F(ResDatCase, LingraAgainstTheExcerptsOfFstsResDat) {
  const fs::path ref = fs::path(intgrl::test::SourceDir()) / ".." / "shared" / "fst-reference" / "lingra-grass";
  if (!fs::exists(ref)) GTEST_SKIP() << ref << " is absent";
  // The listing and its weather, copied to the case folder (not into the project).
  fs::copy_file(ref / "LINGRATW-new-JRC.fst", dir_ / "lingra.fst");
  fs::copy_file(ref / "NL1.989", dir_ / "NL1.989");
  std::string all;
  for (const char* name : {"res_dat_excerpt_run0_days1-28.dat", "res_dat_excerpt_run0_days133-140.dat",
                           "res_dat_excerpt_run0_end_run1_start.dat", "res_dat_excerpt_run1_days358-365.dat"}) {
    std::ifstream in(ref / name);
    std::ostringstream s;
    s << in.rdbuf();
    all += s.str();
  }
  Write("lingra.res", all);
  // fst_reference_test.cpp's measurement: 1989 cells beyond the first rows
  // (two more: SLA of each run's initially known row), the largest relative
  // difference 2.6e-4, 1957 cells the same five digits. A cell with the
  // same digits is within half a unit, so at most 32 can differ by a unit
  // (8 do, measured). DAVTMP on day 361 of run 1 is FST's 0.0000, a sum
  // that cancels to -2.2e-16 in double: a printed zero has no unit, so it
  // needs --atol.
  CaseResult strict = Run("lingra");
  EXPECT_EQ(strict.compared, 1991u);
  EXPECT_LE(strict.differing, 32u);
  CaseResult r = Run("lingra", Tolerance{3e-4, 1e-12});
  EXPECT_EQ(r.outcome, Outcome::Passed) << r.summary << (r.details.empty() ? "" : "\n" + r.details[0]);
  EXPECT_EQ(r.compared, 1991u);
  // With --float32 (fst_reference: worst 1.7e-4) the zero is exact.
  CaseResult single = Run("lingra", Tolerance{1.8e-4, 0.0}, true);
  EXPECT_EQ(single.outcome, Outcome::Passed) << single.summary << (single.details.empty() ? "" : "\n" + single.details[0]);
}

}  // namespace
}  // namespace intgrl::golden
