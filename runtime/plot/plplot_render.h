// The PLplot renderer's entry point: the one function of the module
// intgrl_plot.so (plplot_render.cpp), which RenderPlot (plot_render.cpp)
// calls, loading the module at the first plot unless the program links
// plplot_render.cpp itself (module_loader.h).
//
// Only the core and the module include this; both are built from the same
// sources by the same compiler, so the C++ types cross the boundary as they
// are. The version suffix changes with the signature, so that a stale
// module is refused by name instead of called wrongly.
#pragma once

#include <string>

#include "runtime/plot/plot_render.h"

// Draws `plot` into `path` (which RenderPlot has checked it can write),
// recording what it handed to PLplot in `log`.
extern "C" __attribute__((visibility("default"))) void intgrl_plot_render_v1(const intgrl::runtime::PlotSpec& plot, intgrl::PlotFormat format,
                                      const std::string& path, intgrl::runtime::RenderLog& log);

namespace intgrl::runtime {

// The module's file name and its entry point's name.
inline constexpr const char* kPlotModuleFile = "intgrl_plot.so";
inline constexpr const char* kPlotModuleEntry = "intgrl_plot_render_v1";

}  // namespace intgrl::runtime
