// The Bode plot laid out as a PlotSpec.
#include "runtime/analysis/bode_plot.h"

#include <algorithm>
#include <cmath>

namespace intgrl::analysis {
namespace {

// The frequency axis: whole decades around [f0, f1].
runtime::PlotAxis FrequencyAxis(const std::vector<FrequencyPoint>& r) {
  runtime::PlotAxis axis;
  axis.title = "FREQUENCY (HZ)";
  axis.logarithmic = true;
  axis.low = std::floor(std::log10(r.front().hz) + 1e-9);
  axis.step = 1.0;
  axis.divisions = std::max(1, static_cast<int>(std::ceil(std::log10(r.back().hz) - 1e-9) - axis.low));
  axis.length_in = runtime::kDefaultXLengthIn;
  return axis;
}

// An axis over the finite values of one column (an infinite magnitude at an
// undamped resonance is left out of the range, and of the curve).
runtime::PlotAxis ValueAxis(const std::vector<double>& values, const std::string& title) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  runtime::PlotAxis axis = runtime::ChooseAxis(runtime::AxisOptions{}, lo, hi, runtime::kDefaultYLengthIn);
  axis.title = title;
  return axis;
}

}  // namespace

runtime::PlotSpec LayOutBodePlot(const std::vector<FrequencyPoint>& r, const BodePlotRequest& request) {
  runtime::PlotSpec plot;
  plot.id = "BODE";
  plot.caption = request.caption;
  plot.footer = request.footer;
  runtime::PlotCurve magnitude{"MAGNITUDE (DB)", 0, 1, 0, {}, {}};
  runtime::PlotCurve phase{"PHASE (DEG)", 1, 2, 1, {}, {}};
  for (const FrequencyPoint& p : r) {
    magnitude.x.push_back(std::log10(p.hz));
    phase.x.push_back(std::log10(p.hz));
    magnitude.y.push_back(p.magnitude_db);
    phase.y.push_back(p.phase_deg);
  }
  plot.x_axis = FrequencyAxis(r);
  plot.y_axes = {ValueAxis(magnitude.y, "MAGNITUDE (DB)"), ValueAxis(phase.y, "PHASE (DEG)")};
  plot.curves = {magnitude, phase};
  return plot;
}

}  // namespace intgrl::analysis
