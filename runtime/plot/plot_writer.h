// The plot observer: records a run's SAVE-grid samples and draws its graphs
// when the run ends.
//
// For every run it takes the graphs in force (GRAPH cards, and on request
// the OUTPUT cards and a graph of chosen variables), records the variables
// they name at every SAVE point, and at the end of the run lays each graph
// out (plot_spec.h) and renders it (plot_render.h) to
// <outdir>/<stem>_<id>.<ext>, or <stem>_<id>_run<n>.<ext> when the listing
// makes more than one run. A run that fails part-way is drawn up to where it
// stopped.
#pragma once

#include <string>
#include <vector>

#include "runtime/plot/graph_spec.h"
#include "runtime/output/output.h"
#include "runtime/plot/plot_render.h"
#include "runtime/plot/plot_spec.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

struct PlotRequest {
  bool graph_cards = true;                // draw the GRAPH cards
  bool output_cards = false;              // --plots images: draw the OUTPUT cards too
  std::vector<std::string> variables;     // --plot: a graph of these against TIME
  std::vector<std::string> caption;       // the caption of that graph
  std::string outdir = ".";
  std::string stem = "plot";              // the listing's file name without directory and extension
  std::string listing_name;               // for the footer
  PlotFormat format = PlotFormat::Png;
};

// The graphs of each of a model's run specifications (index:
// RunInfo::spec_index), read from the cards in force when the listing was
// loaded, their variables checked (KnownVariablesOnly).
struct GraphsBySpec {
  std::vector<std::vector<GraphSpec>> graph_cards;   // GRAPH and LABEL cards
  std::vector<std::vector<GraphSpec>> output_cards;  // OUTPUT cards as graphs (--plots images)
};

class PlotWriter : public Observer {
 public:
  PlotWriter(GraphsBySpec graphs, const Program& program, PlotRequest request);

  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;

  // The files written so far, and the plots drawn into them (same order).
  const std::vector<std::string>& files() const { return files_; }
  const std::vector<PlotSpec>& plots() const { return plots_; }
  // Files that could not be written.
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<GraphSpec> GraphsFor(const RunHeader& run);
  std::string PathFor(const GraphSpec& graph, const RunHeader& run) const;
  std::string Footer(const RunHeader& run) const;

  GraphsBySpec by_spec_;
  const Program& program_;
  PlotRequest request_;

  std::vector<GraphSpec> graphs_;        // this run's
  std::vector<std::uint32_t> slots_;     // of data_.names after TIME
  PlotData data_;                        // data_.names[0] is TIME
  std::vector<std::string> files_;
  std::vector<PlotSpec> plots_;
  std::vector<std::string> errors_;
};

}  // namespace intgrl::runtime
