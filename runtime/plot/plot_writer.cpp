// The plot observer: SAVE-grid samples -> laid-out plots -> image files.
#include "runtime/plot/plot_writer.h"

#include <algorithm>

#include <fmt/format.h>

#include "runtime/common/number_format.h"

namespace intgrl::runtime {

PlotWriter::PlotWriter(const lang::Listing& listing, const Program& program, PlotRequest request,
                       lang::DiagnosticSink& diags)
    : listing_(listing), program_(program), request_(std::move(request)), diags_(diags) {}

// The graphs of this run whose variables exist; a curve or graph naming a
// variable the listing does not have is left out with a warning.
std::vector<GraphSpec> PlotWriter::GraphsFor(const RunHeader& run) {
  const std::vector<lang::RunDeck> decks =
      run.cards != nullptr ? *run.cards
                           : std::vector<lang::RunDeck>(listing_.runs.begin(),
                                                        listing_.runs.begin() + static_cast<long>(std::min(run.deck + 1, listing_.runs.size())));
  std::vector<GraphSpec> all;
  if (request_.graph_cards) all = ReadGraphSpecs(decks, diags_);
  if (request_.output_cards) {
    for (GraphSpec& g : OutputCardGraphs(decks, run.time_name())) all.push_back(std::move(g));
  }
  if (!request_.variables.empty()) {
    all.push_back(VariablesGraph("PLOT", request_.variables, request_.caption, run.time_name()));
  }
  auto known = [&](const std::string& n) {
    return n == run.time_name() || program_.find(n) < program_.slot_count;
  };
  std::vector<GraphSpec> out;
  for (GraphSpec& g : all) {
    if (!known(g.x_name)) {
      diags_.report(lang::DiagCode::GraphOption, g.span,
                    "graph " + g.id + ": the X variable " + g.x_name + " is not a variable of the listing; the graph is not drawn");
      continue;
    }
    auto unknown = [&](const CurveSpec& c) {
      if (known(c.name)) return false;
      diags_.report(lang::DiagCode::GraphOption, c.span,
                    "graph " + g.id + ": " + c.name + " is not a variable of the listing; its curve is left out");
      return true;
    };
    g.curves.erase(std::remove_if(g.curves.begin(), g.curves.end(), unknown), g.curves.end());
    out.push_back(std::move(g));
  }
  return out;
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
