// The plot observer: SAVE-grid samples -> laid-out plots -> image files.
#include "runtime/plot/plot_writer.h"

#include <algorithm>

#include <fmt/format.h>

#include "runtime/common/number_format.h"

namespace intgrl::runtime {

PlotWriter::PlotWriter(GraphsBySpec graphs, const Program& program, PlotRequest request)
    : by_spec_(std::move(graphs)), program_(program), request_(std::move(request)) {}

// The graphs of this run: those of its specification asked for, and the
// graph of chosen variables (--plot), whose names the caller has checked.
std::vector<GraphSpec> PlotWriter::GraphsFor(const RunHeader& run) {
  std::vector<GraphSpec> all;
  const std::size_t i = run.spec_index;
  if (request_.graph_cards && i < by_spec_.graph_cards.size()) all = by_spec_.graph_cards[i];
  if (request_.output_cards && i < by_spec_.output_cards.size()) {
    for (const GraphSpec& g : by_spec_.output_cards[i]) all.push_back(g);
  }
  if (!request_.variables.empty()) {
    all.push_back(VariablesGraph("PLOT", request_.variables, request_.caption, run.time_name()));
  }
  return all;
}

void PlotWriter::BeginRun(const RunHeader& run) {
  graphs_ = GraphsFor(run);
  data_ = PlotData{};
  slots_.clear();
  data_.names.push_back(run.time_name());
  for (const std::string& n : GraphVariables(graphs_)) {
    if (n == run.time_name()) continue;
    data_.names.push_back(n);
    slots_.push_back(program_.find(n));
  }
  data_.columns.assign(data_.names.size(), {});
}

void PlotWriter::Sample(const RunHeader&, double time, const double* slots, bool, bool save_point) {
  if (!save_point || graphs_.empty()) return;
  data_.columns[0].push_back(time);
  for (std::size_t j = 0; j < slots_.size(); ++j) data_.columns[j + 1].push_back(slots[slots_[j]]);
}

std::string PlotWriter::PathFor(const GraphSpec& graph, const RunHeader& run) const {
  std::string name = request_.stem + "_" + graph.id;
  if (run.run_count != 1) name += "_run" + std::to_string(run.run_number);
  std::string dir = request_.outdir.empty() ? "." : request_.outdir;
  if (dir.back() != '/') dir += '/';
  return dir + name + "." + PlotFormatExtension(request_.format);
}

std::string PlotWriter::Footer(const RunHeader& run) const {
  std::string f = "intgrl " + request_.listing_name;
  if (!run.title.empty()) f += ", " + run.title;
  if (run.run_count > 1) f += fmt::format(", run {} of {}", run.run_number, run.run_count);
  if (run.run_count == 0) f += fmt::format(", run {}", run.run_number);
  if (!run.family_name.empty()) f += ", " + run.family_name + " = " + FormatRoundTrip(run.family_value);
  f += ", METHOD " + run.method + ", DELT = " + FormatRoundTrip(run.timer.values.delt);
  return f;
}

void PlotWriter::EndRun(const RunHeader& run) {
  for (const GraphSpec& g : graphs_) {
    PlotSpec plot = LayOutPlot(g, data_, Footer(run));
    std::string path = PathFor(g, run);
    std::string error;
    if (!RenderPlot(plot, request_.format, path, error)) {
      errors_.push_back(error);
      continue;
    }
    files_.push_back(path);
    plots_.push_back(std::move(plot));
  }
  graphs_.clear();
}

}  // namespace intgrl::runtime
