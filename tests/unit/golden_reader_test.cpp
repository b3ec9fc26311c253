// The golden comparer's readers (runtime/golden/): FORTRAN output numbers,
// printouts in both PRINT layouts, expected CSV files, and the tolerance.
//
// The printouts below are transcriptions made for these tests: of the
// layouts csmp-language.md 6.1 quotes from Stenstrom's and PDV82's
// printouts (with and without carriage control), and of intgrl's own print
// tables. Each expected number is the one typed into the transcription.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "runtime/golden/csv_reader.h"
#include "runtime/golden/printed_number.h"
#include "runtime/golden/printout_reader.h"
#include "runtime/golden/tolerance.h"
#include "runtime/api/interpreter.h"
#include "runtime/output/print_plot.h"
#include "runtime/output/range_table.h"

namespace intgrl::golden {
namespace {

// Every row of run `run` (1-based), its tables one after the other.
std::vector<ExpectedRow> RowsOfRun(const Expected& e, int run) {
  std::vector<ExpectedRow> rows;
  for (const ExpectedTable& t : e.tables) {
    if (t.run == run) rows.insert(rows.end(), t.rows.begin(), t.rows.end());
  }
  return rows;
}

PrintedNumber Number(const char* text) {
  std::optional<PrintedNumber> n = ReadPrintedNumber(text);
  EXPECT_TRUE(n.has_value()) << text;
  return n.value_or(PrintedNumber{});
}

// Value and one unit of the last printed digit, worked by hand.
TEST(PrintedNumber, EveryFortranForm) {
  struct Case {
    const char* text;
    double value, unit;
  };
  const Case cases[] = {
      {".30000", 0.3, 1e-5},           {"-.99317", -0.99317, 1e-5},   {"10.000", 10.0, 1e-3},
      {"10436.", 10436.0, 1.0},         {"1.2780E-02", 1.278e-2, 1e-6}, {"6.6035E-05", 6.6035e-5, 1e-9},
      {"5.000000D+00", 5.0, 1e-6},      {"1.000000D+01", 10.0, 1e-5},  {"1.5625D-02", 1.5625e-2, 1e-6},
      {"1.2345-100", 1.2345e-100, 1e-104}, {"+2.5", 2.5, 0.1},        {"17", 17.0, 1.0},
      {"1.0000E+05", 1e5, 10.0},
  };
  for (const Case& c : cases) {
    PrintedNumber n = Number(c.text);
    EXPECT_DOUBLE_EQ(n.value, c.value) << c.text;
    EXPECT_NEAR(n.unit, c.unit, c.unit * 1e-12) << c.text;
    EXPECT_TRUE(n.comparable);
  }
}

TEST(PrintedNumber, ZerosAsksForZeroAndAsterisksForNothing) {
  for (const char* zero : {".0", "0.0", "0.000000D+00", "-.0"}) {
    EXPECT_EQ(Number(zero).value, 0.0) << zero;
    EXPECT_EQ(Number(zero).unit, 0.0) << zero;
  }
  EXPECT_FALSE(Number("**********").comparable);
  EXPECT_TRUE(std::isnan(Number("NaN").value));
  EXPECT_EQ(Number("-Inf").value, -INFINITY);
  for (const char* word : {"TIME", ".", "E-02", "1.0E", "1.0E+", "1.0X", "--1", "I", "*", "1.0-", "'+'=C1"}) {
    EXPECT_FALSE(ReadPrintedNumber(word).has_value()) << word;
  }
}

// One unit of the last printed digit: .73576 accepts 0.73575 to 0.73577.
TEST(Tolerance, ExactlyOneUnitPassesJustOverFails) {
  const PrintedNumber n = Number(".73576");
  const double allowed = Allowed(n, Tolerance{}, false);
  EXPECT_TRUE(Matches(n, 0.73577, allowed));
  EXPECT_TRUE(Matches(n, 0.73575, allowed));
  EXPECT_TRUE(Matches(n, 0.73576, allowed));
  EXPECT_FALSE(Matches(n, 0.7357701, allowed));
  EXPECT_FALSE(Matches(n, 0.7357499, allowed));
  // E format: 1.2780E-02 has a unit of 1E-06.
  const PrintedNumber e = Number("1.2780E-02");
  EXPECT_TRUE(Matches(e, 1.2781e-2, Allowed(e, Tolerance{}, false)));
  EXPECT_FALSE(Matches(e, 1.27811e-2, Allowed(e, Tolerance{}, false)));
  // A large one: 10436. accepts 10435 to 10437.
  const PrintedNumber big = Number("10436.");
  EXPECT_TRUE(Matches(big, 10437.0, Allowed(big, Tolerance{}, false)));
  EXPECT_FALSE(Matches(big, 10437.01, Allowed(big, Tolerance{}, false)));
}

TEST(Tolerance, AtolAndRtolWidenIt) {
  const PrintedNumber n = Number(".73576");
  // unit + atol: 1E-05 + 1E-04.
  Tolerance atol{std::nullopt, 1e-4};
  EXPECT_TRUE(Matches(n, 0.73587, Allowed(n, atol, false)));
  EXPECT_FALSE(Matches(n, 0.735871, Allowed(n, atol, false)));
  // unit + rtol*|expected|: 1E-05 + 0.01*0.73576 = 7.3676E-03.
  Tolerance rtol{0.01, 0.0};
  EXPECT_TRUE(Matches(n, 0.73576 + 7.3676e-3, Allowed(n, rtol, false)));
  EXPECT_FALSE(Matches(n, 0.73576 + 7.37e-3, Allowed(n, rtol, false)));
  // A printed zero needs --atol for noise around it.
  const PrintedNumber zero = Number(".0");
  EXPECT_TRUE(Matches(zero, 0.0, Allowed(zero, Tolerance{}, false)));
  EXPECT_FALSE(Matches(zero, 1e-17, Allowed(zero, Tolerance{}, false)));
  EXPECT_TRUE(Matches(zero, 1e-17, Allowed(zero, Tolerance{std::nullopt, 1e-12}, false)));
  // CSV: full precision, rtol 1e-12 unless given.
  PrintedNumber csv = Number("0.1234567890123");
  csv.unit = 0.0;
  EXPECT_TRUE(Matches(csv, 0.1234567890123 * (1 + 0.9e-12), Allowed(csv, Tolerance{}, true)));
  EXPECT_FALSE(Matches(csv, 0.1234567890123 * (1 + 1.1e-12), Allowed(csv, Tolerance{}, true)));
  EXPECT_TRUE(Matches(csv, 0.1234567890123 * (1 + 1e-9), Allowed(csv, Tolerance{1e-8, 0.0}, true)));
  // Not finite: only the same.
  EXPECT_TRUE(Matches(Number("NaN"), NAN, 0.0));
  EXPECT_FALSE(Matches(Number("NaN"), 1.0, 0.0));
  EXPECT_FALSE(Matches(n, NAN, 1.0));
}

// Layout A as csmp-language.md 6.1 quotes Stenstrom's ex. 2 run 1, no
// carriage control.
TEST(PrintoutReader, LayoutAAsSection61QuotesIt) {
  ExpectedRead r = ReadPrintout(
      "CSMP III VERSION V1M3 SIMULATION OUTPUT\n"
      "\n"
      "TIME          C             CDOT          CIN\n"
      ".0            10.000        -2.0000       .0\n"
      ".250000       9.5123        -1.9025       .0\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(static_cast<std::size_t>(r.expected.RunCount()), 1u);
  const std::vector<ExpectedRow>& rows = RowsOfRun(r.expected, 1);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].time.value, 0.25);
  EXPECT_EQ(rows[1].time.unit, 1e-6);
  EXPECT_EQ(rows[1].line, 5);
  ASSERT_EQ(rows[1].values.size(), 3u);
  EXPECT_EQ(rows[1].values[0].name, "C");
  EXPECT_DOUBLE_EQ(rows[1].values[0].number.value, 9.5123);
  EXPECT_EQ(rows[1].values[1].name, "CDOT");
  EXPECT_DOUBLE_EQ(rows[1].values[1].number.value, -1.9025);
  EXPECT_EQ(rows[1].values[2].number.text, ".0");
  EXPECT_EQ(r.expected.Names(), (std::vector<std::string>{"C", "CDOT", "CIN"}));
  EXPECT_FALSE(r.expected.full_precision);
}

// PDV82's style (csmp-language.md 6.1): FORTRAN carriage control in column
// 1 ('1' new page, '0' double space, '+' overprint), TIME as 1PD13.6, a
// table continued on a second page under a repeated header, then a second
// run starting again at TIME 0, and a title that is not a table.
TEST(PrintoutReader, CarriageControlDExponentsPagesAndRuns) {
  ExpectedRead r = ReadPrintout(
      "1 DRY MATTER PRODUCTION\n"
      "0$$$ CONTINUOUS SYSTEM MODELING PROGRAM III V1M3 EXECUTION OUTPUT $$$\n"
      "0 TIME          WSH           WRT\n"
      "+ ____\n"
      "  0.000000D+00  100.00        50.000\n"
      "  5.000000D+00  1500.0        10436.\n"
      "1 DRY MATTER PRODUCTION\n"
      "0 TIME          WSH           WRT\n"
      "  1.000000D+01  2.1614E-02    .0\n"
      "1 DRY MATTER PRODUCTION\n"
      " TIMER VARIABLES\n"
      "  1.0000D-04  1.0000D-07  1.0000      1.0000E-02\n"
      "0 TIME          WSH           WRT\n"
      "  0.000000D+00  101.00        51.000\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(static_cast<std::size_t>(r.expected.RunCount()), 2u);
  const std::vector<ExpectedRow>& first = RowsOfRun(r.expected, 1);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[1].time.value, 5.0);
  EXPECT_DOUBLE_EQ(first[1].time.unit, 1e-6);
  EXPECT_EQ(first[1].values[1].number.value, 10436.0);
  EXPECT_EQ(first[1].values[1].number.unit, 1.0);
  EXPECT_EQ(first[2].time.value, 10.0);
  EXPECT_DOUBLE_EQ(first[2].values[0].number.value, 2.1614e-2);
  ASSERT_EQ(RowsOfRun(r.expected, 2).size(), 1u);
  EXPECT_EQ(RowsOfRun(r.expected, 2)[0].values[0].number.value, 101.0);
}

// Column 1 of a file without carriage control is data: a row at TIME 1.0
// keeps its leading 1.
TEST(PrintoutReader, WithoutCarriageControlColumn1IsData) {
  ExpectedRead r = ReadPrintout("TIME  Y\n.0    1.0000\n1.00000  .36788\n");
  ASSERT_TRUE(r.errors.empty());
  ASSERT_EQ(RowsOfRun(r.expected, 1).size(), 2u);
  EXPECT_EQ(RowsOfRun(r.expected, 1)[1].time.value, 1.0);
}

// Layout B (10 or more variables): a TIME row of up to 9 times, then a row
// per variable; a second block; text between them (a page header).
TEST(PrintoutReader, LayoutBBlocks) {
  ExpectedRead r = ReadPrintout(
      "TIME      .0           .25000\n"
      "\n"
      "C1        .0           1.2780E-02\n"
      "C2        10.000       9.9000\n"
      "CSMP III VERSION V1M3 SIMULATION OUTPUT\n"
      "TIME      .50000\n"
      "\n"
      "C1        2.4690E-02\n"
      "C2        9.8000\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(static_cast<std::size_t>(r.expected.RunCount()), 1u);
  const std::vector<ExpectedRow>& rows = RowsOfRun(r.expected, 1);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].time.value, 0.25);
  EXPECT_EQ(rows[1].time.unit, 1e-5);
  ASSERT_EQ(rows[1].values.size(), 2u);
  EXPECT_EQ(rows[1].values[0].name, "C1");
  EXPECT_DOUBLE_EQ(rows[1].values[0].number.value, 1.278e-2);
  EXPECT_DOUBLE_EQ(rows[2].values[1].number.value, 9.8);
}

// DEBUG dumps (csmp-language.md 6.3's layout), print-plot rows (6.2) and a
// RANGE table between the rows are text; a table goes on after its header
// is printed again.
TEST(PrintoutReader, DumpsPlotsAndRangeTablesAreSkipped) {
  ExpectedRead r = ReadPrintout(
      "TIME          X1            FT1\n"
      ".0            1500.0        2.5000\n"
      "DEBUG    1   OUTPUT    1    KEEP 0    DELT  5.0000D-02    TIME 0.0\n"
      "   PARAMETERS\n"
      "      F      2.0000   FR     .50000   KD    5.0000E-03  KS    200.00\n"
      "   1    X1     1500.0       ZZ1000    492.50       ICX1    1500.0\n"
      "   12    7    45\n"
      "TIME          X1            FT1\n"
      ".500000       1501.0        2.5000\n"
      "           .0 '+'=X1 2000.\n"
      ".50000   1501.0  I         +         I\n"
      "VARIABLE    MINIMUM     TIME        MAXIMUM     TIME\n"
      "X1          1.5000E+03  0.0000E+00  1.5010E+03  5.0000E-01\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(static_cast<std::size_t>(r.expected.RunCount()), 1u);
  ASSERT_EQ(RowsOfRun(r.expected, 1).size(), 2u);
  EXPECT_EQ(RowsOfRun(r.expected, 1)[1].values[0].number.value, 1501.0);
}

// A row that does not fit its header is an error at its line, not a
// silently shifted column.
TEST(PrintoutReader, ARowShortOfAValueIsAnError) {
  ExpectedRead r = ReadPrintout("TIME  A  B\n.0  1.0  2.0\n.10000  1.0\n");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], "line 3: 2 numbers under a header of TIME and 2 names");
  EXPECT_FALSE(ReadPrintout("no table here\n1.0 2.0\n").errors.empty());
  ExpectedRead b = ReadPrintout("TIME  .0  .1\nA  1.0  2.0  3.0\n");
  ASSERT_EQ(b.errors.size(), 1u);
  EXPECT_EQ(b.errors[0], "line 2: A has 3 values for 2 times");
}

// RENAME TIME=DISP: the header is DISP's.
TEST(PrintoutReader, TheListingsNameForTime) {
  ExpectedRead r = ReadPrintout("DISP  Y\n.0  1.0000\n", "DISP");
  ASSERT_TRUE(r.errors.empty());
  EXPECT_EQ(RowsOfRun(r.expected, 1).size(), 1u);
  EXPECT_FALSE(ReadPrintout("TIME  Y\n.0  1.0000\n", "DISP").errors.empty());
}

// intgrl's own print output, as `intgrl run` prints it (the PRINT table,
// then OUTPUT's tables and plots and RANGE's after each run).
std::string PrintTable(const std::string& listing) {
  Interpreter in;
  EXPECT_TRUE(in.LoadString("t.csmp", listing)) << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  runtime::PrintPlotWriter plots(in.print_plots(), in.program(), out);
  runtime::RangeTable ranges(in.ranges(), in.program(), out);
  runtime::ObserverList observers;
  observers.Add(&table);
  observers.Add(&plots);
  observers.Add(&ranges);
  in.Run(observers);
  return out.str();
}

// Both layouts and two runs (a PARAM family), read back: every row and
// value the writer printed.

TEST(PrintoutReader, IntgrlsOwnTablesBothLayoutsTwoRuns) {
  // Y = K*TIME: exact at every print time.
  std::string columns = PrintTable("TITLE LINE\nPARAM K=(1.0,2.0)\nY = K*TIME\nZ = 2.0*Y\n"
                                   "TIMER FINTIM=1.0, PRDEL=0.25\nPRINT Y, Z\nEND\nSTOP\n");
  ExpectedRead a = ReadPrintout(columns);
  ASSERT_TRUE(a.errors.empty()) << a.errors[0] << columns;
  ASSERT_EQ(static_cast<std::size_t>(a.expected.RunCount()), 2u) << columns;
  ASSERT_EQ(RowsOfRun(a.expected, 2).size(), 5u);
  EXPECT_EQ(RowsOfRun(a.expected, 2)[4].time.value, 1.0);
  EXPECT_EQ(RowsOfRun(a.expected, 2)[4].values[1].number.value, 4.0);  // Z = 2*2*1

  std::string rows = PrintTable("PARAM K=(1.0,2.0)\nX1 = K\nX2 = 2.0*K\nX3 = 3.0\nX4 = 4.0\nX5 = 5.0\n"
                                "X6 = 6.0\nX7 = 7.0\nX8 = 8.0\nX9 = 9.0\nX10 = K*TIME\n"
                                "TIMER FINTIM=1.0, PRDEL=0.1\n"
                                "PRINT X1,X2,X3,X4,X5,X6,X7,X8,X9,X10\nEND\nSTOP\n");
  ExpectedRead b = ReadPrintout(rows);
  ASSERT_TRUE(b.errors.empty()) << b.errors[0] << rows;
  ASSERT_EQ(static_cast<std::size_t>(b.expected.RunCount()), 2u) << rows;
  ASSERT_EQ(RowsOfRun(b.expected, 1).size(), 11u);  // blocks of 9 and 2 times
  const std::vector<ExpectedRow> second = RowsOfRun(b.expected, 2);
  const ExpectedRow& last = second[10];
  EXPECT_EQ(last.time.value, 1.0);
  ASSERT_EQ(last.values.size(), 10u);
  EXPECT_EQ(last.values[9].name, "X10");
  EXPECT_EQ(last.values[9].number.value, 2.0);
}

// A table printed after the run (OUTPUT with 6 names, in intgrl's layout)
// starts again at TIME 0 with names of its own: it belongs to the run it
// follows; the next run's PRINT table, with names the run printed before,
// starts run 2.
TEST(PrintoutReader, AnOutputTableAfterTheRunBelongsToIt) {
  std::string text = PrintTable("PARAM K=(1.0,2.0)\nY = K*TIME\nA=1.0\nB=2.0\nC=3.0\nD=4.0\nE=5.0\n"
                                "TIMER FINTIM=1.0, PRDEL=0.5, OUTDEL=0.25\nPRINT Y\nOUTPUT Y,A,B,C,D,E\n"
                                "END\nSTOP\n");
  ExpectedRead r = ReadPrintout(text);
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(r.expected.RunCount(), 2) << text;
  ASSERT_EQ(r.expected.tables.size(), 4u) << text;
  EXPECT_EQ(r.expected.tables[1].run, 1);
  EXPECT_EQ(r.expected.tables[1].rows.size(), 5u);  // OUTDEL .25 over [0, 1]
  EXPECT_EQ(r.expected.tables[2].run, 2);
  EXPECT_EQ(r.expected.tables[3].rows.back().values[0].number.value, 2.0);  // Y = 2*1
  // Without the RUN headings (a transcription of one page of each run) the
  // same holds; with a RUN heading a table always starts a run.
  ExpectedRead plain = ReadPrintout("TIME  Y\n.0  .0\n1.0  1.0\nTIME  Y  A\n.0  .0  1.0\nTIME  Y\n.0  .0\n");
  EXPECT_EQ(plain.expected.RunCount(), 2);
  ExpectedRead headed = ReadPrintout("TIME  Y\n.0  .0\nRUN 2 OF 2\nTIME  Y  A\n.0  .0  1.0\n");
  EXPECT_EQ(headed.expected.RunCount(), 2);
  // A title that reads like a header (no rows under it) neither makes a
  // table nor swallows the heading before it.
  ExpectedRead titled =
      ReadPrintout("TIME  Y\n.0  .0\nRUN 2 OF 2\nTIME RESPONSE OF A TANK\n\nTIME  Y  A\n.0  .0  1.0\n");
  EXPECT_EQ(titled.expected.RunCount(), 2);
  EXPECT_EQ(titled.expected.tables.size(), 2u);
}

// A printout cut short: a scanned page that stops at TIME 56 has the rows
// up to 56 and no error.
TEST(PrintoutReader, ACutOffPageHasTheRowsItHas) {
  ExpectedRead r = ReadPrintout(
      "TIME          X1\n"
      "50.0000       58.000\n"
      "52.0000       58.050\n"
      "54.0000       58.090\n"
      "56.0000       58.126\n");
  ASSERT_TRUE(r.errors.empty());
  ASSERT_EQ(RowsOfRun(r.expected, 1).size(), 4u);
  EXPECT_EQ(RowsOfRun(r.expected, 1).back().time.value, 56.0);
}

TEST(CsvReader, OneRunAndSeveral) {
  ExpectedRead one = ReadExpectedCsv("TIME,Y\n0,1\n0.5,0.6065306597126334\n");
  ASSERT_TRUE(one.errors.empty()) << one.errors[0];
  EXPECT_TRUE(one.expected.full_precision);
  ASSERT_EQ(static_cast<std::size_t>(one.expected.RunCount()), 1u);
  EXPECT_EQ(RowsOfRun(one.expected, 1)[1].values[0].number.value, 0.6065306597126334);
  EXPECT_EQ(RowsOfRun(one.expected, 1)[1].values[0].number.unit, 0.0);
  ExpectedRead two = ReadExpectedCsv("RUN,TIME,Y\n1,0,1\n1,1,2\n2,0,1\n2,1,3\n");
  ASSERT_TRUE(two.errors.empty());
  ASSERT_EQ(static_cast<std::size_t>(two.expected.RunCount()), 2u);
  EXPECT_EQ(RowsOfRun(two.expected, 2)[1].values[0].number.value, 3.0);
  ExpectedRead bad = ReadExpectedCsv("TIME,Y\n0,1\n0.5\n1,x\n");
  ASSERT_EQ(bad.errors.size(), 2u);
  EXPECT_EQ(bad.errors[0], "line 3: 1 fields under a header of 2");
  EXPECT_EQ(bad.errors[1], "line 4: 'x' is not a number");
  EXPECT_FALSE(ReadExpectedCsv("T,Y\n0,1\n").errors.empty());
}

}  // namespace
}  // namespace intgrl::golden
