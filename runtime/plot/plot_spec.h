// A plot laid out and ready to draw: axes with their final ranges, curves
// with their points.
//
// GraphSpec (graph_spec.h) + the recorded values of one run -> PlotSpec ->
// plot_render.cpp. Everything PLplot is given is decided here, as plain data,
// so that tests can check the curves and points of a plot without decoding
// an image, and the renderer stays a thin translation to PLplot calls.
#pragma once

#include <string>
#include <vector>

#include "runtime/plot/graph_spec.h"

namespace intgrl::runtime {

struct PlotAxis {
  std::string title;      // "TH, THCOM (RAD)": the variables drawn against it and the unit
  double low = 0.0;       // the value at the start of the axis (LO)
  double step = 1.0;      // units per division (SC)
  int divisions = 1;      // number of divisions (NI)
  double length_in = 0.0; // drawn length in inches (LE)
  // The X axis only: logarithmic, with low, step and the curves' x in
  // log10 of the values (a Bode plot's frequency, decades: step 1).
  bool logarithmic = false;
  double high() const { return low + step * divisions; }
};

struct PlotCurve {
  std::string name;
  int axis = 0;        // index into PlotSpec::y_axes
  int line_style = 1;  // LI
  int colour = 0;      // index into the renderer's palette, in curve order
  std::vector<double> x;
  std::vector<double> y;
};

struct PlotSpec {
  std::string id;
  std::vector<std::string> caption;  // title lines (LABEL text)
  std::string footer;                // small print: listing, TITLE, run, method
  PlotAxis x_axis;
  std::vector<PlotAxis> y_axes;      // y_axes[0] on the left, [1] on the right, then alternating outward
  std::vector<PlotCurve> curves;
};

// The values a run recorded for its plots: columns[j][k] is names[j] at sample k.
struct PlotData {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;

  const std::vector<double>* column(const std::string& name) const;
};

// Default axis lengths, inches, when a card gives no LE.
constexpr double kDefaultXLengthIn = 8.0;
constexpr double kDefaultYLengthIn = 5.0;

// Lays `graph` out over `data`: options the card left open are chosen from
// the data ("nice" limits in steps of 1, 2, 2.5 or 5 times a power of ten),
// kAutoAxis curves are grouped by magnitude. A curve whose variable is not in
// `data` is left out.
PlotSpec LayOutPlot(const GraphSpec& graph, const PlotData& data, const std::string& footer);

// The axis for values in [min, max] under `options`; exposed for tests.
PlotAxis ChooseAxis(const AxisOptions& options, double min, double max, double default_length_in);

}  // namespace intgrl::runtime
