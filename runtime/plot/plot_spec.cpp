// Plot layout: GraphSpec + recorded values -> PlotSpec.
//
// The card's LO, SC and NI are kept exactly as given; whatever it leaves
// open is filled from the data with "nice" numbers, so that a plot with no
// options at all looks like one a person would draw by hand: ticks at
// 1, 2, 2.5 or 5 times a power of ten, the data inside the axis.
#include "runtime/plot/plot_spec.h"

#include <algorithm>
#include <cmath>

namespace intgrl::runtime {
namespace {

// Divisions used when neither NI nor a fixed scale gives them, and the most
// an axis chosen from the data may have.
constexpr int kDefaultDivisions = 5;
constexpr int kMaxDivisions = 20;
// Auto-axis curves share an axis when their largest magnitudes are within
// this factor of each other.
constexpr double kShareFactor = 5.0;

// The smallest of 1, 2, 2.5, 5 (times a power of ten) that is >= x > 0.
double NiceCeil(double x) {
  double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= x * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

// The divisions needed from `low` in steps of `step` to reach `max`.
int DivisionsToCover(double low, double step, double max) {
  double n = std::ceil((max - low) / step - 1e-9);
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxDivisions)));
}

struct Range {
  double min = INFINITY;
  double max = -INFINITY;
  void add(const std::vector<double>& values) {
    for (double v : values) {
      if (!std::isfinite(v)) continue;
      min = std::min(min, v);
      max = std::max(max, v);
    }
  }
  // Widens an empty or flat range so that it can be divided.
  void settle() {
    if (!(min <= max)) min = 0.0, max = 1.0;
    if (min == max) {
      double pad = min == 0.0 ? 1.0 : std::abs(min) * 0.1;
      min -= pad;
      max += pad;
    }
  }
};

double Magnitude(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  }
  return m;
}

// The axis index of an auto-axis curve: the first auto axis of a similar
// magnitude, or a new one (-1).
int SharedAutoAxis(const std::vector<double>& magnitudes, const std::vector<int>& auto_axes, double m) {
  for (std::size_t i = 0; i < auto_axes.size(); ++i) {
    double a = magnitudes[i];
    if (a == 0.0 || m == 0.0 || std::max(a, m) / std::min(a, m) <= kShareFactor) return auto_axes[i];
  }
  return -1;
}

// Gives every kAutoAxis curve an axis; returns the Y axis options, one per axis.
std::vector<YAxisSpec> ResolveAxes(GraphSpec& g, const PlotData& data) {
  std::vector<YAxisSpec> axes = g.y_axes;
  std::vector<double> magnitudes;
  std::vector<int> auto_axes;
  for (CurveSpec& c : g.curves) {
    if (c.axis != kAutoAxis) continue;
    const std::vector<double>* values = data.column(c.name);
    double m = values ? Magnitude(*values) : 0.0;
    c.axis = SharedAutoAxis(magnitudes, auto_axes, m);
    if (c.axis >= 0) continue;
    axes.push_back(YAxisSpec{c.name, {}});
    c.axis = static_cast<int>(axes.size()) - 1;
    magnitudes.push_back(m);
    auto_axes.push_back(c.axis);
  }
  return axes;
}

std::string AxisTitle(const std::vector<std::string>& names, const std::string& unit) {
  std::string t;
  for (const std::string& n : names) t += (t.empty() ? "" : ", ") + n;
  if (!unit.empty()) t += " (" + unit + ")";
  return t;
}

}  // namespace

const std::vector<double>* PlotData::column(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) return &columns[j];
  }
  return nullptr;
}

PlotAxis ChooseAxis(const AxisOptions& o, double min, double max, double default_length_in) {
  PlotAxis a;
  a.length_in = o.length_in.value_or(default_length_in);
  if (o.low && o.scale && o.divisions) {
    a.low = *o.low, a.step = *o.scale, a.divisions = *o.divisions;
    return a;
  }
  if (o.scale && *o.scale > 0) {
    a.step = *o.scale;
    a.low = o.low.value_or(std::floor(min / a.step + 1e-9) * a.step);
    a.divisions = o.divisions.value_or(DivisionsToCover(a.low, a.step, max));
    return a;
  }
  int n = o.divisions.value_or(kDefaultDivisions);
  if (o.low) {
    a.low = *o.low;
    a.step = NiceCeil(std::max(max - a.low, 1e-300) / n);
  } else {
    // The start snaps down to a tick; with NI fixed that may need the next
    // wider step to still reach `max`.
    a.step = NiceCeil((max - min) / n);
    a.low = std::floor(min / a.step + 1e-9) * a.step;
    while (o.divisions && a.low + a.step * n < max - 1e-9 * a.step) {
      a.step = NiceCeil(a.step * 1.0001);
      a.low = std::floor(min / a.step + 1e-9) * a.step;
    }
  }
  a.divisions = o.divisions ? n : DivisionsToCover(a.low, a.step, max);
  return a;
}

PlotSpec LayOutPlot(const GraphSpec& graph, const PlotData& data, const std::string& footer) {
  GraphSpec g = graph;
  std::vector<YAxisSpec> axes = ResolveAxes(g, data);
  PlotSpec p;
  p.id = g.id;
  p.caption = g.caption;
  p.footer = footer;
  const std::vector<double>* x = data.column(g.x_name);
  std::vector<Range> ranges(axes.size());
  std::vector<std::vector<std::string>> names(axes.size());
  for (const CurveSpec& c : g.curves) {
    const std::vector<double>* y = data.column(c.name);
    if (x == nullptr || y == nullptr) continue;
    PlotCurve curve{c.name, c.axis, c.line_style, static_cast<int>(p.curves.size()), *x, *y};
    ranges[c.axis].add(*y);
    names[c.axis].push_back(c.name);
    p.curves.push_back(std::move(curve));
  }
  Range xr;
  if (x != nullptr) xr.add(*x);
  xr.settle();
  p.x_axis = ChooseAxis(g.x_options, xr.min, xr.max, kDefaultXLengthIn);
  p.x_axis.title = AxisTitle({g.x_name}, g.x_options.unit);
  // Axes that ended up with no curve are dropped, and curves renumbered.
  std::vector<int> renumber(axes.size(), -1);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (names[i].empty()) continue;
    ranges[i].settle();
    PlotAxis a = ChooseAxis(axes[i].options, ranges[i].min, ranges[i].max, kDefaultYLengthIn);
    a.title = AxisTitle(names[i], axes[i].options.unit);
    renumber[i] = static_cast<int>(p.y_axes.size());
    p.y_axes.push_back(std::move(a));
  }
  for (PlotCurve& c : p.curves) c.axis = renumber[c.axis];
  return p;
}

}  // namespace intgrl::runtime
