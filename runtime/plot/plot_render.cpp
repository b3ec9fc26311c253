// Plot formats and RenderPlot's side of the PLplot renderer: the checks made
// before PLplot is asked, and where the renderer comes from. The drawing
// itself is plplot_render.cpp, in the module intgrl_plot.so, so that a
// process that draws no plot never maps PLplot and the dozen libraries it
// links (docs/performance.md, "Start-up").
#include "runtime/plot/plot_render.h"

#include <fstream>

#include "runtime/common/module_loader.h"
#include "runtime/plot/plplot_render.h"

// Defined when the program links plplot_render.cpp itself (the tests, the
// Python module); the intgrl executable does not, and loads the module.
#pragma weak intgrl_plot_render_v1

namespace intgrl::runtime {
namespace {

using RenderEntry = decltype(&intgrl_plot_render_v1);

struct Renderer {
  RenderEntry render = nullptr;
  std::string error;  // render == nullptr: why the module could not be loaded
};

Renderer LoadRenderer() {
  if (&intgrl_plot_render_v1 != nullptr) return {&intgrl_plot_render_v1, ""};
  ModuleSymbol entry = LoadModuleSymbol(kPlotModuleFile, kPlotModuleEntry);
  return {reinterpret_cast<RenderEntry>(entry.address), entry.error};
}

// The renderer, found once per process: the module, once loaded, stays for
// the process's life (as any library it links would), so the one handle to
// it is all the state there is; a function-local static is initialized
// once even when a sweep's threads draw their first plots together.
const Renderer& PlotRenderer() {
  static const Renderer renderer = LoadRenderer();
  return renderer;
}

}  // namespace

bool ParsePlotFormat(const std::string& text, PlotFormat& out) {
  if (text == "png") out = PlotFormat::Png;
  else if (text == "svg") out = PlotFormat::Svg;
  else if (text == "pdf") out = PlotFormat::Pdf;
  else return false;
  return true;
}

const char* PlotFormatExtension(PlotFormat format) {
  switch (format) {
    case PlotFormat::Png: return "png";
    case PlotFormat::Svg: return "svg";
    case PlotFormat::Pdf: return "pdf";
  }
  return "png";
}

std::size_t RenderLog::points(std::size_t curve) const {
  std::size_t n = 0;
  for (std::size_t s : curve_segments.at(curve)) n += s;
  return n;
}


bool RenderPlot(const PlotSpec& plot, PlotFormat format, const std::string& path, std::string& error,
                RenderLog* log) {
  const Renderer& renderer = PlotRenderer();
  if (renderer.render == nullptr) {
    error = "cannot draw " + path + ": " + renderer.error;
    return false;
  }
  if (!std::ofstream(path, std::ios::binary)) {
    error = "cannot write " + path;
    return false;
  }
  RenderLog local;
  renderer.render(plot, format, path, local);
  if (log != nullptr) *log = std::move(local);
  return true;
}

}  // namespace intgrl::runtime
