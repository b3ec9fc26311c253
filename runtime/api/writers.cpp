// The public writers (intgrl/writers.h) over the runtime's observers.
#include "intgrl/writers.h"

#include "lang/fst/fst_front_end.h"
#include "runtime/api/model_impl.h"
#include "runtime/output/output.h"
#include "runtime/output/print_plot.h"
#include "runtime/output/range_table.h"
#include "runtime/output/res_dat_writer.h"
#include "runtime/plot/plot_writer.h"
#include "runtime/run/run.h"

namespace intgrl {
namespace {

const Interpreter& In(const Model& model) { return model.impl().in; }

// Hands every call to the writer it holds.
template <typename Base, typename Writer>
class Forwarding : public Base {
 public:
  template <typename... Args>
  explicit Forwarding(Args&&... args) : writer_(std::forward<Args>(args)...) {}
  void BeginRun(const RunInfo& run) override { writer_.BeginRun(run); }
  void Sample(const RunInfo& run, double time, const double* slots, bool print_point, bool save_point) override {
    writer_.Sample(run, time, slots, print_point, save_point);
  }
  void EndRun(const RunInfo& run) override { writer_.EndRun(run); }
  void Text(const RunInfo& run, const std::string& text) override { writer_.Text(run, text); }

 protected:
  Writer writer_;
};

class Json : public Forwarding<JsonOutput, runtime::JsonWriter> {
 public:
  using Forwarding::Forwarding;
  void Write(std::ostream& out, const JsonSummary& summary) const override { writer_.Write(out, summary); }
};

class Plots : public Forwarding<PlotOutput, runtime::PlotWriter> {
 public:
  using Forwarding::Forwarding;
  const std::vector<std::string>& files() const override { return writer_.files(); }
  const std::vector<std::string>& errors() const override { return writer_.errors(); }
};

class TextWriter : public Observer {
 public:
  explicit TextWriter(std::ostream& out) : out_(out) {}
  void Sample(const RunInfo&, double, const double*, bool, bool) override {}
  void Text(const RunInfo&, const std::string& text) override { out_ << text; }

 private:
  std::ostream& out_;
};

runtime::PlotRequest Request(const PlotOptions& o) {
  runtime::PlotRequest r;
  r.graph_cards = o.graph_cards;
  r.output_cards = o.output_cards;
  r.variables = o.variables;
  r.caption = o.caption;
  r.outdir = o.outdir;
  r.stem = o.stem;
  r.listing_name = o.listing_name;
  r.format = o.format;
  return r;
}

}  // namespace

std::unique_ptr<Observer> MakePrintTable(std::ostream& out) {
  return std::make_unique<runtime::PrintTableWriter>(out);
}

std::unique_ptr<Observer> MakeResDatWriter(const Model& model, std::ostream& out) {
  const lang::fst::FstSetup* fst = In(model).fst();
  if (fst == nullptr) return nullptr;
  return std::make_unique<runtime::ResDatWriter>(out, fst->ipform, lang::fst::InitiallyKnown(In(model).listing(), *fst));
}

std::unique_ptr<Observer> MakeTextWriter(std::ostream& out) { return std::make_unique<TextWriter>(out); }

std::unique_ptr<Observer> MakePrintPlots(const Model& model, std::ostream& out) {
  return std::make_unique<runtime::PrintPlotWriter>(In(model).print_plots(), In(model).program(), out);
}

std::unique_ptr<Observer> MakeRangeTables(const Model& model, std::ostream& out) {
  return std::make_unique<runtime::RangeTable>(In(model).ranges(), In(model).program(), out);
}

std::unique_ptr<Observer> MakeCsvWriter(std::ostream& out, bool run_column, std::vector<OutputVariable> columns) {
  return std::make_unique<runtime::CsvWriter>(out, run_column, std::move(columns));
}

std::unique_ptr<JsonOutput> MakeJsonWriter(const Model& model, std::vector<OutputVariable> columns) {
  return std::make_unique<Json>(In(model).parameters(), std::move(columns));
}

std::unique_ptr<PlotOutput> MakePlotWriter(const Model& model, PlotOptions options) {
  return std::make_unique<Plots>(In(model).graphs(), In(model).program(), Request(options));
}

std::string FormatStats(const RunStats& stats) { return runtime::FormatStats(stats); }

}  // namespace intgrl
