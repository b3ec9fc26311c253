// Print-plots (OUTPUT, PAGE, PRTPLT) and RANGE tables (csmp-language.md 6.2).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/api/interpreter.h"
#include "runtime/common/number_format.h"
#include "runtime/output/print_plot.h"
#include "runtime/output/range_table.h"

namespace intgrl::testing {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  std::string line;
  while (std::getline(s, line)) out.push_back(line);
  return out;
}

std::vector<const lang::RunDeck*> Decks(const Interpreter& in) {
  std::vector<const lang::RunDeck*> decks;
  for (const lang::RunDeck& d : in.listing().runs) decks.push_back(&d);
  return decks;
}

TEST(PrintPlot, NiceLimits) {
  runtime::PlotLimits l = runtime::NiceLimits(0.0, 10.0);
  EXPECT_DOUBLE_EQ(l.low, 0.0);
  EXPECT_DOUBLE_EQ(l.high, 10.0);
  l = runtime::NiceLimits(1520.0, 2080.0);
  EXPECT_DOUBLE_EQ(l.low, 1500.0);
  EXPECT_DOUBLE_EQ(l.high, 2100.0);
  l = runtime::NiceLimits(0.0, 0.55);
  EXPECT_DOUBLE_EQ(l.low, 0.0);
  EXPECT_DOUBLE_EQ(l.high, 0.6);
  l = runtime::NiceLimits(-0.98, 0.99);
  EXPECT_DOUBLE_EQ(l.low, -1.0);
  EXPECT_DOUBLE_EQ(l.high, 1.0);
}

TEST(PrintPlot, RampPointsSitAtTheirColumns) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("t.csmp",
                            "X = INTGRL(0.0, 10.0)\nTIMER FINTIM=1.0, PRDEL=0.1, OUTDEL=0.1\n"
                            "OUTPUT X\nEND\n"))
      << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintPlotWriter plots(in.print_plots(), in.program(), out);
  ASSERT_EQ(in.Run(plots), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  std::vector<std::string> lines = Lines(out.str());
  ASSERT_GE(lines.size(), 14u) << out.str();
  // lines[0] is blank; the header: low limit over the bar's left end, the
  // symbol, the high limit ending over its right end.
  EXPECT_EQ(lines[1], std::string(24, ' ') + ".0             '+'=X                          10.00");
  EXPECT_EQ(lines[2], "TIME        X");
  for (int k = 0; k <= 10; ++k) {
    const std::string& row = lines[3 + k];
    SCOPED_TRACE(row);
    double v = static_cast<double>(k);  // X = 10*TIME
    ASSERT_GE(row.size(), 75u);
    EXPECT_EQ(row.substr(12, 12).find(runtime::FormatCsmp(v)), 0u);
    std::string bar = row.substr(24, 51);
    int column = static_cast<int>(std::lround((v - 0.0) / (10.0 - 0.0) * 50));
    EXPECT_EQ(runtime::PlotColumn(v, {0.0, 10.0}), column);
    EXPECT_EQ(bar[column], '+');
    EXPECT_EQ(bar.find('+'), static_cast<std::size_t>(column));
    if (column != 0) {
      EXPECT_EQ(bar[0], 'I');
    }
    if (column != 50) {
      EXPECT_EQ(bar[50], 'I');
    }
    if (column != 20) {
      EXPECT_EQ(bar[20], '-');
    }
    EXPECT_EQ(row.substr(75), "  +");
  }
}

TEST(PrintPlot, TwoCurvesHaveTheirOwnLimitsAndValues) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("t.csmp",
                            "X = INTGRL(0.0, 10.0)\nY = 2000.0 - 50.0*X\n"
                            "TIMER FINTIM=1.0, OUTDEL=0.5, PRDEL=0.1\nOUTPUT X,Y\nEND\n"))
      << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintPlotWriter plots(in.print_plots(), in.program(), out);
  ASSERT_EQ(in.Run(plots), runtime::RunStatus::Ok);
  std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 7u) << out.str();  // stored every OUTDEL: 3 rows
  EXPECT_EQ(lines[2], std::string(24, ' ') + "1500.          '*'=Y                          2000.");
  EXPECT_EQ(lines[3].substr(0, 24), "TIME        X           ");
  // TIME .5: X=5 at column 25, Y=1750 at (1750-1500)/500*50 = 25 too: '+' wins.
  EXPECT_EQ(lines[5].substr(24 + 25, 1), "+");
  EXPECT_EQ(lines[5].substr(75), "  +*  1750.0");
  EXPECT_EQ(lines[6].substr(24, 1), "*");  // Y=1500 at the low end
}

TEST(PrintPlot, CardsMakePlotsAndTables) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString(
      "t.csmp",
      "X1 = 1.0\nX2 = 2.0\nX3 = 3.0\nX4 = 4.0\nX5 = 5.0\nX6 = 6.0\nX7 = 7.0\nX8 = 8.0\n"
      "X9 = 9.0\nX10 = 10.0\nTIMER FINTIM=1.0\n"
      "OUTPUT TIME,X1,X2\nPAGE XYPLOT, HEIGHT=4.0, WIDTH=7.0\n"
      "OUTPUT X1,X2,X3,X4,X5,X6\nOUTPUT X1,X2,X3,X4,X5,X6,X7,X8,X9,X10\n"
      "OUTPUT X1,X2\nPAGE GROUP\n"
      "PRTPLT X1(X2,X3), X4(3.0,4.0,X5), X6\nRANGE X1\nPREPAR X1,X2\nEND\n"))
      << in.RenderDiagnostics();
  const lang::RunDeck& deck = in.listing().runs.front();
  ASSERT_EQ(deck.pages.size(), 2u);
  EXPECT_TRUE(deck.pages[0].xyplot);
  EXPECT_EQ(deck.pages[0].height, 4.0);
  EXPECT_EQ(deck.pages[0].width, 7.0);
  EXPECT_TRUE(deck.pages[1].group);
  ASSERT_EQ(deck.ranges.size(), 1u);
  ASSERT_EQ(deck.prepares.size(), 1u);
  EXPECT_EQ(deck.prepares[0].names.size(), 2u);
  ASSERT_EQ(deck.prtplts.size(), 1u);
  ASSERT_EQ(deck.prtplts[0].items.size(), 3u);
  const lang::PrtpltItem& z = deck.prtplts[0].items[1];
  EXPECT_EQ(z.variable.name, "X4");
  EXPECT_EQ(z.low, 3.0);
  EXPECT_EQ(z.high, 4.0);
  ASSERT_EQ(z.beside.size(), 1u);
  EXPECT_EQ(z.beside[0].name, "X5");
  EXPECT_EQ(deck.prtplts[0].items[0].beside.size(), 2u);

  std::vector<runtime::OutputRequest> r = runtime::OutputRequests(Decks(in));
  ASSERT_EQ(r.size(), 7u);
  using Kind = runtime::OutputRequest::Kind;
  EXPECT_EQ(r[0].kind, Kind::Plot);
  EXPECT_TRUE(r[0].xyplot);
  EXPECT_FALSE(r[0].group);
  EXPECT_EQ(r[1].kind, Kind::Columns);
  EXPECT_EQ(r[2].kind, Kind::Rows);
  EXPECT_EQ(r[3].kind, Kind::Plot);
  EXPECT_TRUE(r[3].group);
  EXPECT_FALSE(r[3].xyplot);
  EXPECT_EQ(r[5].names, std::vector<std::string>{"X4"});
  ASSERT_TRUE(r[5].fixed[0].has_value());
  EXPECT_EQ(r[5].fixed[0]->low, 3.0);

  std::ostringstream out;
  runtime::PrintPlotWriter plots(in.print_plots(), in.program(), out);
  ASSERT_EQ(in.Run(plots), runtime::RunStatus::Ok);
  std::string text = out.str();
  EXPECT_NE(text.find("\nTIME        X1          "), std::string::npos) << text;  // XYPLOT: X1 against TIME
  EXPECT_NE(text.find("\nTIME          X1            X2            X3            X4            X5"
                      "            X6\n"),
            std::string::npos);
  EXPECT_NE(text.find("\nTIME      .0           "), std::string::npos);  // the row table
  EXPECT_NE(text.find("3.000          '+'=X4                         4.000"), std::string::npos);
}

TEST(PrintPlot, UnknownPageOptionIsAWarning) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("t.csmp", "X = 1.0\nTIMER FINTIM=1.0\nOUTPUT X\nPAGE SHADE\nEND\n"));
  bool warned = false;
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    warned = warned || d.message.find("SHADE") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(RangeTable, SineMinimumAndMaximum) {
  // X = sin(pi/2 t) on [0, 4]: maximum 1 at t=1, minimum -1 at t=3, both on
  // the PRDEL grid.
  Interpreter in;
  ASSERT_TRUE(in.LoadString("t.csmp",
                            "PARAM W=1.5707963267948966\nX = SIN(W*TIME)\nY = 2.0*X + 1.0\n"
                            "TIMER FINTIM=4.0, PRDEL=0.1\nRANGE X, Y\nEND\n"))
      << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::RangeTable range(in.ranges(), in.program(), out);
  ASSERT_EQ(in.Run(range), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  ASSERT_EQ(range.entries().size(), 2u);
  const runtime::RangeEntry& x = range.entries()[0];
  EXPECT_NEAR(x.max, 1.0, 1e-12);
  EXPECT_NEAR(x.max_time, 1.0, 1e-9);
  EXPECT_NEAR(x.min, -1.0, 1e-12);
  EXPECT_NEAR(x.min_time, 3.0, 1e-9);
  const runtime::RangeEntry& y = range.entries()[1];
  EXPECT_NEAR(y.max, 3.0, 1e-12);
  EXPECT_NEAR(y.min, -1.0, 1e-12);
  std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 5u) << out.str();
  EXPECT_EQ(lines[1], "PROBLEM DURATION  0.0000E+00 TO  4.0000E+00");
  EXPECT_EQ(lines[2], "VARIABLE        MINIMUM         TIME      MAXIMUM         TIME");
  EXPECT_EQ(lines[3], "X           -1.0000E+00   3.0000E+00   1.0000E+00   1.0000E+00");
  EXPECT_EQ(lines[4], "Y           -1.0000E+00   3.0000E+00   3.0000E+00   1.0000E+00");
}

}  // namespace
}  // namespace intgrl::testing
