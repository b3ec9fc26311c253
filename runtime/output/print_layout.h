// The text layouts of CSMP III tables and print-plots (csmp-language.md 6.1,
// 6.2), as functions of recorded values, so that the PRINT table, the
// OUTPUT tables and the tests share them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace intgrl::runtime {

// Layout B (rows), used for 10 or more variables: blocks of up to
// kRowBlockTimes print times. Each block is a TIME row (TIME with 5
// significant digits), a blank line, then one row per variable; blocks are
// separated by a blank line. The name takes kRowNameWidth characters and
// every value kRowValueWidth; trailing blanks are dropped.
constexpr int kRowBlockTimes = 9;
constexpr int kRowNameWidth = 10;
constexpr int kRowValueWidth = 13;

// One block: `times` (at most kRowBlockTimes), values[k][j] = variable j at
// times[k]. `time_name` heads the TIME row (another name after RENAME).
std::string FormatRowBlock(const std::vector<std::string>& names, const std::vector<double>& times,
                           const std::vector<std::vector<double>>& values,
                           const std::string& time_name = "TIME");
// Every block of the run, separated by blank lines.
std::string FormatRowTable(const std::vector<std::string>& names, const std::vector<double>& times,
                           const std::vector<std::vector<double>>& values,
                           const std::string& time_name = "TIME");

// Layout A (columns), as the PRINT table prints it: a header of TIME and the
// names, one row per time, TIME with 6 significant digits, 14-character
// columns.
std::string FormatColumnTable(const std::vector<std::string>& names,
                              const std::vector<double>& times,
                              const std::vector<std::vector<double>>& values,
                              const std::string& time_name = "TIME");

// ---- Print-plots --------------------------------------------------------

struct PlotLimits {
  double low = 0.0;
  double high = 1.0;
};

// "Nice" limits around [min, max]: a step of 1, 2, 2.5 or 5 times a power of
// ten, about a tenth of the range, and the limits the multiples of it just
// outside (0..10 stays 0..10; 1520..2080 gives 1500..2100; 0...55 gives
// 0...6).
PlotLimits NiceLimits(double min, double max);

// The plot has kPlotColumns + 1 character positions, 0 to kPlotColumns:
// 'I' at both ends and '-' every 10. A value sits at
// round((v-lo)/(hi-lo)*kPlotColumns), clamped to the bar.
constexpr int kPlotColumns = 50;
int PlotColumn(double v, const PlotLimits& limits);

// The symbols of the curves, in order.
constexpr const char* kPlotSymbols = "+*X0#";

// One print-plot: `plotted[j][k]` is curve j at row k; `x[k]` the row's
// label value (TIME, or the first OUTPUT variable with PAGE XYPLOT);
// `limits[j]` curve j's limits; `beside[j][k]` values printed after the
// plotted ones (PRTPLT X(Y1,Y2)).
struct PrintPlot {
  std::string label;                   // a heading line, if not empty
  std::string x_name = "TIME";
  std::vector<std::string> names;      // plotted curves, 1 to 5
  std::vector<PlotLimits> limits;      // one per curve
  std::vector<std::string> beside_names;
  std::vector<double> x;
  std::vector<std::vector<double>> plotted;
  std::vector<std::vector<double>> beside;
};

// The layout: per curve a header line with the low limit, 'symbol'=NAME and
// the high limit over the bar; a line naming the columns; then per row: x
// (12 characters, 5 significant digits), the first curve's value (12), the
// bar (51, from column 24), two blanks, the symbols of the curves, and the values of the
// other curves and the beside variables (13 each).
std::string FormatPrintPlot(const PrintPlot& plot);

}  // namespace intgrl::runtime
