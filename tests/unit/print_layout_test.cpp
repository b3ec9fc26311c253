// PRINT layout B (rows, 10 or more variables), the shared table layouts and
// the translator report (csmp-language.md 6.1, 2.5).
#include <sstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "runtime/api/interpreter.h"
#include "runtime/common/number_format.h"
#include "runtime/output/print_layout.h"
#include "runtime/compile/report.h"

namespace intgrl::testing {
namespace {

// The PRINT table of a listing, from the first line that starts with TIME.
std::string PrintTable(const std::string& listing) {
  Interpreter in;
  EXPECT_TRUE(in.LoadString("t.csmp", listing)) << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  in.Run(table);
  std::string text = out.str();
  std::size_t at = text.find("\nTIME ");
  return at == std::string::npos ? text : text.substr(at + 1);
}

const char* kTenConstants =
    "X1 = 1.0\nX2 = 2.0\nX3 = 3.0\nX4 = 4.0\nX5 = 5.0\nX6 = 6.0\nX7 = 7.0\nX8 = 8.0\n"
    "X9 = 9.0\nX10 = 10.0\n";

// Stenstrom's ex. 2 run 1 (csmp-language.md 5.1 and 6.1), character for
// character: the banner (DELT = H/16 = .25/16 = 1.5625D-02, DELMIN =
// 15*1E-7, FINTIM, PRDEL, OUTDEL and DELMAX starting under their names) and
// the first rows of layout A. C = 10 exp(-0.2 t): C(.25) = 9.51229,
// CDOT = -0.2 C = -1.90246.
TEST(PrintLayoutA, StenstromsBannerAndFirstRows) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("t.csmp", "C=INTGRL(10.0,CDOT)\nCDOT=CIN-0.2*C\nCIN=0.0\n"
                                      "TIMER FINTIM=15.0,PRDEL=0.25\nPRINT C,CDOT,CIN\nEND\n"))
      << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  in.Run(table);
  const std::string text = out.str();
  const std::size_t end = text.find("\n.500000");
  ASSERT_NE(end, std::string::npos) << text;
  EXPECT_EQ(std::string_view(text).substr(0, end),
            "TIMER VARIABLES      RKS       INTEGRATION      START TIME =  .0\n"
            "   DELT        DELMIN       FINTIM      PRDEL       OUTDEL      DELMAX\n"
            " 1.5625D-02  1.5000D-06    15.000      .25000      .25000      .25000\n"
            "\n"
            "TIME          C             CDOT          CIN\n"
            ".0            10.000        -2.0000       .0\n"
            ".250000       9.5123        -1.9025       .0");
}

// The CSMP III V1M3 number format (csmp-language.md 6.1): every value
// quoted from Stenstrom's printouts, then the borders, worked by hand.
TEST(NumberFormat, StenstromsPrintedValues) {
  const std::pair<double, const char*> values[] = {
      {0.48771, ".48771"}, {-0.99317, "-.99317"}, {1.9025, "1.9025"}, {10.0, "10.000"},
      {1500.0, "1500.0"},  {10000.0, "10000."},   {2.1614e-2, "2.1614E-02"},
      {6.6035e-5, "6.6035E-05"}, {0.0, ".0"}};
  for (const auto& [v, text] : values) EXPECT_EQ(runtime::FormatCsmp(v), text) << v;
  // TIME: 6 digits in layout A, 5 in layout B and the plots.
  EXPECT_EQ(runtime::FormatCsmp(0.25, 6), ".250000");
  EXPECT_EQ(runtime::FormatCsmp(1.0, 6), "1.00000");
  EXPECT_EQ(runtime::FormatCsmp(10.0, 6), "10.0000");
  EXPECT_EQ(runtime::FormatCsmp(0.25), ".25000");
}

TEST(NumberFormat, TiesRoundAwayFromZeroAndTheRangeIsDecidedAfterRounding) {
  // 1.28125 (exact in binary) lies halfway between 1.2812 and 1.2813; the
  // printout shows 1.2813 (FORTRAN rounds half away from zero).
  EXPECT_EQ(runtime::FormatCsmp(1.28125), "1.2813");
  EXPECT_EQ(runtime::FormatCsmp(-1.28125), "-1.2813");
  EXPECT_EQ(runtime::FormatCsmp(0.5, 1), ".5");     // one digit: no tie to break
  EXPECT_EQ(runtime::FormatCsmp(2.5, 1), "3.");     // 2.5 -> 3, not the even 2
  EXPECT_EQ(runtime::FormatCsmp(3.90625e-3), "3.9063E-03");  // 2**-8 = .00390625
  // Not ties: the nearest value wins.
  EXPECT_EQ(runtime::FormatCsmp(1.28124), "1.2812");
  EXPECT_EQ(runtime::FormatCsmp(0.1), ".10000");
  // Rounding that carries into another digit or out of the fixed range.
  EXPECT_EQ(runtime::FormatCsmp(9.99996), "10.000");
  EXPECT_EQ(runtime::FormatCsmp(99999.4), "99999.");
  EXPECT_EQ(runtime::FormatCsmp(99999.6), "1.0000E+05");
  EXPECT_EQ(runtime::FormatCsmp(0.0999996), ".10000");   // rounds to .1: fixed form
  EXPECT_EQ(runtime::FormatCsmp(0.0999994), "9.9999E-02");
  EXPECT_EQ(runtime::FormatCsmp(-1.0e-20), "-1.0000E-20");
  // The banner's D values and RANGE's 1PE11.4 round ties the same way:
  // 1.28125E-03 is not exact in binary (no tie), 2**-8 = 3.90625E-03 is.
  EXPECT_EQ(runtime::FormatFortranE(3.90625e-3, 4), "3.9063E-03");
  EXPECT_EQ(runtime::FormatFortranE(-3.90625e-3, 4), "-3.9063E-03");
  EXPECT_EQ(runtime::FormatFortranE(1.5625e-2, 4), "1.5625E-02");
  EXPECT_EQ(runtime::FormatFortranE(0.0, 4), "0.0000E+00");
}

TEST(PrintLayoutB, RowBlockByHand) {
  // TIME in 10 columns, each value in 13, TIME with 5 digits.
  std::string got = runtime::FormatRowBlock({"A", "B"}, {0.0, 0.25}, {{1.0, 2.0}, {1.5, -2.0}});
  EXPECT_EQ(got,
            "TIME      .0           .25000\n"
            "\n"
            "A         1.0000       1.5000\n"
            "B         2.0000       -2.0000\n");
}

TEST(PrintLayoutB, TenVariablesPrintInRows) {
  std::string got = PrintTable(std::string(kTenConstants) +
                               "TIMER FINTIM=0.1, PRDEL=0.1\n"
                               "PRINT X1,X2,X3,X4,X5,X6,X7,X8,X9,X10\nEND\n");
  EXPECT_EQ(got,
            "TIME      .0           .10000\n"
            "\n"
            "X1        1.0000       1.0000\n"
            "X2        2.0000       2.0000\n"
            "X3        3.0000       3.0000\n"
            "X4        4.0000       4.0000\n"
            "X5        5.0000       5.0000\n"
            "X6        6.0000       6.0000\n"
            "X7        7.0000       7.0000\n"
            "X8        8.0000       8.0000\n"
            "X9        9.0000       9.0000\n"
            "X10       10.000       10.000\n");
}

TEST(PrintLayoutB, NinePrintTimesABlock) {
  std::string got = PrintTable(std::string(kTenConstants) +
                               "TIMER FINTIM=1.0, PRDEL=0.1\n"
                               "PRINT X1,X2,X3,X4,X5,X6,X7,X8,X9,X10\nEND\n");
  // 11 print times: a block of 9 and a block of 2, a blank line between.
  EXPECT_EQ(got.find("TIME      .0           .10000       .20000       .30000       .40000       "
                     ".50000       .60000       .70000       .80000\n\nX1        1.0000"),
            0u)
      << got;
  EXPECT_NE(got.find("X10       10.000       10.000       10.000       10.000       10.000       "
                     "10.000       10.000       10.000       10.000\n\nTIME      .90000       1.0000\n\n"
                     "X1        1.0000       1.0000\n"),
            std::string::npos)
      << got;
}

TEST(PrintLayoutA, NineVariablesStayInColumns) {
  std::string got = PrintTable("X1 = 1.0\nX2 = 2.0\nX3 = 3.0\nX4 = 4.0\nX5 = 5.0\nX6 = 6.0\n"
                               "X7 = 7.0\nX8 = 8.0\nX9 = 9.0\nTIMER FINTIM=0.1, PRDEL=0.1\n"
                               "PRINT X1,X2,X3,X4,X5,X6,X7,X8,X9\nEND\n");
  EXPECT_EQ(got.substr(0, got.find('\n')),
            "TIME          X1            X2            X3            X4            X5            "
            "X6            X7            X8            X9");
}

TEST(TranslatorReport, StenstromSortExample) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("t.csmp", "B = A/2.\nA = 10.0\nC = 2.*A\nTIMER FINTIM=1.0\nEND\n"))
      << in.RenderDiagnostics();
  EXPECT_EQ(runtime::OutputVariableSequence(in.model()), (std::vector<std::string>{"A", "B", "C"}));
  std::string report = runtime::TranslatorReport(in.model());
  EXPECT_NE(report.find("OUTPUT VARIABLE SEQUENCE\nA B C\n"), std::string::npos) << report;
}

}  // namespace
}  // namespace intgrl::testing
