// Drawing a laid-out plot (plot_spec.h) into a PNG, SVG or PDF file with PLplot.
//
// PLplot keeps its state per "stream"; every call here makes its own stream
// (plstream, i.e. plmkstrm + plsstrm before each call) and ends it before
// returning, so plots drawn one after another in one process share nothing.
#pragma once

#include "intgrl/writers.h"

#include <cstddef>
#include <string>
#include <vector>

#include "runtime/plot/plot_spec.h"

namespace intgrl::runtime {

using intgrl::PlotFormat;  // intgrl/writers.h

// "png", "svg", "pdf" -> the format; false for anything else.
bool ParsePlotFormat(const std::string& text, PlotFormat& out);
const char* PlotFormatExtension(PlotFormat format);

// What the renderer handed to PLplot, for tests: the page size in device
// units (pixels for PNG, points for SVG and PDF) and, for every curve, the
// point counts of the polylines it drew (a curve is split where a value is
// not finite).
struct RenderLog {
  int width = 0;
  int height = 0;
  std::vector<std::vector<std::size_t>> curve_segments;
  std::size_t points(std::size_t curve) const;
};

// Draws `plot` into `path`. False, with `error` set, if the file cannot be
// written: that is checked before PLplot starts, because PLplot's own answer
// to a file it cannot open is to end the process.
bool RenderPlot(const PlotSpec& plot, PlotFormat format, const std::string& path, std::string& error,
                RenderLog* log = nullptr);

}  // namespace intgrl::runtime
