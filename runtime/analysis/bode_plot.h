// The Bode plot: magnitude and phase of a frequency response over a
// logarithmic frequency axis, drawn with the GRAPH cards' PLplot renderer
// (runtime/plot/plot_render.h).
//
// One frame: frequency in Hz across (decades), the magnitude in dB on the
// left axis (solid) and the unwrapped phase in degrees on the right axis
// (dashed), the axes' ranges chosen as for a GRAPH card without options
// (runtime/plot/plot_spec.h's "nice" limits), a caption naming the input, the
// output and the operating point, and the margins when they exist.
#pragma once

#include <string>
#include <vector>

#include "runtime/analysis/frequency_response.h"
#include "runtime/analysis/loop_margins.h"
#include "runtime/plot/plot_render.h"

namespace intgrl::analysis {

struct BodePlotRequest {
  std::vector<std::string> caption;  // title lines
  std::string footer;                // small print: the listing
};

runtime::PlotSpec LayOutBodePlot(const std::vector<FrequencyPoint>& response, const BodePlotRequest& request);

}  // namespace intgrl::analysis
