#include "runtime/sweep/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "runtime/common/number_format.h"
#include "runtime/plot/plot_render.h"

namespace intgrl::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The numeric fields of a row (the ERROR field, last, is not needed).
std::vector<double> Numbers(const std::string& line, std::size_t count) {
  std::vector<double> out;
  std::size_t begin = 0;
  while (out.size() < count) {
    std::size_t comma = line.find(',', begin);
    std::string field = line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    char* end = nullptr;
    double v = std::strtod(field.c_str(), &end);
    out.push_back(field.empty() || *end != '\0' ? kNaN : v);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  out.resize(count, kNaN);
  return out;
}

struct Columns {
  std::size_t listing_run = 0;  // 0: none
  std::size_t first_swept = 1;
  std::size_t metric = 0;
  std::size_t count = 0;
};

Columns Locate(const TableLayout& layout, std::size_t metric) {
  Columns c;
  c.listing_run = layout.listing_run ? 1 : 0;
  c.first_swept = layout.listing_run ? 2 : 1;
  c.metric = c.first_swept + layout.swept.size() + metric;
  c.count = c.metric + 1;
  return c;
}

runtime::PlotAxis Axis(const std::string& title, double low, double high, double length) {
  if (!(low <= high)) low = high = 0.0;
  runtime::PlotAxis a = runtime::ChooseAxis(runtime::AxisOptions{}, low, high, length);
  a.title = title;
  return a;
}

void Range(const std::vector<runtime::PlotCurve>& curves, bool x, double& low, double& high) {
  low = std::numeric_limits<double>::infinity();
  high = -low;
  for (const runtime::PlotCurve& c : curves) {
    for (double v : x ? c.x : c.y) {
      if (std::isfinite(v)) {
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
  }
  if (low > high) low = high = 0.0;
}

// Lines: x from the swept column `x_axis`, one curve per value of
// `group_axis` (-1: one curve) and per run of the listing.
std::vector<runtime::PlotCurve> Lines(const TableLayout& layout, const ResultsFile& rows, const Columns& c,
                                      std::size_t x_axis, int group_axis) {
  std::map<std::pair<double, int>, runtime::PlotCurve> curves;
  for (const auto& [run, line] : rows.rows) {
    std::vector<double> f = Numbers(line, c.count);
    double group = group_axis < 0 ? 0.0 : f[c.first_swept + static_cast<std::size_t>(group_axis)];
    int lr = c.listing_run ? static_cast<int>(f[c.listing_run]) : 1;
    runtime::PlotCurve& curve = curves[{group, lr}];
    curve.x.push_back(f[c.first_swept + x_axis]);
    curve.y.push_back(f[c.metric]);
    std::string name = group_axis < 0 ? layout.metrics[c.metric - c.first_swept - layout.swept.size()]
                                      : layout.swept[static_cast<std::size_t>(group_axis)] + "=" +
                                            runtime::FormatRoundTrip(group);
    if (c.listing_run) name += " (run " + std::to_string(lr) + ")";
    curve.name = name;
  }
  std::vector<runtime::PlotCurve> out;
  int k = 0;
  for (auto& [key, curve] : curves) {
    curve.colour = k;
    curve.line_style = 1;
    ++k;
    out.push_back(std::move(curve));
  }
  return out;
}

// A histogram as a step line: sqrt(N) bins (5 to 50) between the smallest
// and the largest value.
runtime::PlotCurve Histogram(const ResultsFile& rows, const Columns& c, const std::string& name) {
  std::vector<double> values;
  for (const auto& [run, line] : rows.rows) {
    double v = Numbers(line, c.count)[c.metric];
    if (std::isfinite(v)) values.push_back(v);
  }
  runtime::PlotCurve curve;
  curve.name = name + " (runs per bin)";
  if (values.empty()) return curve;
  auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  double lo = *lo_it, hi = *hi_it;
  if (hi == lo) hi = lo + 1.0;
  int bins = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(values.size()))), 5, 50);
  std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
  for (double v : values) {
    int b = std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins));
    counts[static_cast<std::size_t>(b)] += 1;
  }
  double width = (hi - lo) / bins;
  curve.x.push_back(lo);
  curve.y.push_back(0.0);
  for (int b = 0; b < bins; ++b) {
    curve.x.push_back(lo + b * width);
    curve.y.push_back(counts[static_cast<std::size_t>(b)]);
    curve.x.push_back(lo + (b + 1) * width);
    curve.y.push_back(counts[static_cast<std::size_t>(b)]);
  }
  curve.x.push_back(hi);
  curve.y.push_back(0.0);
  return curve;
}

}  // namespace

bool LayOutSweepPlot(const std::vector<SweepAxis>& axes, const TableLayout& layout, const ResultsFile& rows,
                     const std::string& metric, const std::string& footer, runtime::PlotSpec& out,
                     std::string& error) {
  auto m = std::find(layout.metrics.begin(), layout.metrics.end(), metric);
  if (m == layout.metrics.end()) {
    std::string names;
    for (const std::string& n : layout.metrics) names += (names.empty() ? "" : ", ") + n;
    error = "--plot " + metric + ": no --metric of that name (the metrics are " + (names.empty() ? "none" : names) + ")";
    return false;
  }
  Columns c = Locate(layout, static_cast<std::size_t>(m - layout.metrics.begin()));
  bool random = std::any_of(axes.begin(), axes.end(), [](const SweepAxis& a) { return a.kind == SweepAxis::Kind::Random; });
  out = runtime::PlotSpec{};
  out.id = metric;
  out.footer = footer;
  if (random) {
    out.curves.push_back(Histogram(rows, c, metric));
    out.caption = {"Distribution of " + metric + " over " + std::to_string(rows.rows.size()) + " runs"};
    double lo, hi;
    Range(out.curves, true, lo, hi);
    out.x_axis = Axis(metric, lo, hi, runtime::kDefaultXLengthIn);
    Range(out.curves, false, lo, hi);
    out.y_axes.push_back(Axis("RUNS", 0.0, hi, runtime::kDefaultYLengthIn));
    return true;
  }
  if (axes.empty() || axes.size() > 2) {
    error = "--plot draws a metric against one or two swept names (or the distribution of a --random sweep); "
            "this sweep has " + std::to_string(axes.size());
    return false;
  }
  std::size_t x_axis = axes.size() == 1 ? 0 : 1;
  int group = axes.size() == 1 ? -1 : 0;
  out.curves = Lines(layout, rows, c, x_axis, group);
  out.caption = {metric + " against " + axes[x_axis].name +
                 (group < 0 ? "" : ", one line per value of " + axes[0].name)};
  double lo, hi;
  Range(out.curves, true, lo, hi);
  out.x_axis = Axis(axes[x_axis].name, lo, hi, runtime::kDefaultXLengthIn);
  Range(out.curves, false, lo, hi);
  out.y_axes.push_back(Axis(metric, lo, hi, runtime::kDefaultYLengthIn));
  return true;
}

bool DrawSweepPlot(const std::vector<SweepAxis>& axes, const TableLayout& layout, const ResultsFile& rows,
                   const std::string& metric, const std::string& footer, const std::string& format,
                   const std::string& path, std::string& error) {
  runtime::PlotSpec spec;
  if (!LayOutSweepPlot(axes, layout, rows, metric, footer, spec, error)) return false;
  runtime::PlotFormat f = runtime::PlotFormat::Png;
  runtime::ParsePlotFormat(format, f);
  return runtime::RenderPlot(spec, f, path, error);
}

}  // namespace intgrl::sweep
