// --plot METRIC --outdir DIR: a metric drawn against the swept values,
// through the GRAPH cards' renderer (runtime/plot/).
//
//   one --grid/--list name        the metric against it, one line
//   two                           the metric against the second name, one
//                                 line per value of the first (the outer
//                                 loop): --list MU=0.1,0.2,0.3 --grid K1=...
//                                 draws one line per MU over K1
//   --random names                the distribution of the metric: a
//                                 histogram of the runs' values
// A listing that makes several runs per point gets a line per run of the
// listing. Failed runs and empty metrics leave gaps.
#pragma once

#include <string>
#include <vector>

#include "runtime/plot/plot_spec.h"
#include "runtime/sweep/results_table.h"
#include "runtime/sweep/sweep_axis.h"

namespace intgrl::sweep {

// The plot of `metric` over `rows`; false, with `error` set, if the sweep's
// axes are not a form listed above.
bool LayOutSweepPlot(const std::vector<SweepAxis>& axes, const TableLayout& layout, const ResultsFile& rows,
                     const std::string& metric, const std::string& footer, runtime::PlotSpec& out,
                     std::string& error);

// Lays out the plot and draws it into `path` in `format` (png, svg, pdf).
bool DrawSweepPlot(const std::vector<SweepAxis>& axes, const TableLayout& layout, const ResultsFile& rows,
                   const std::string& metric, const std::string& footer, const std::string& format,
                   const std::string& path, std::string& error);

}  // namespace intgrl::sweep
