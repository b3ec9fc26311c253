// The writers of a run's output as library functions, each an Observer to
// hand Model::Run (an ObserverList hands several): the PRINT table in the
// CSMP III layout, the print-plots of OUTPUT/PRTPLT cards, RANGE tables, CSV,
// JSON and plot files. They are what `intgrl run` uses.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "intgrl/model.h"
#include "intgrl/observer.h"

namespace intgrl {

// The PRINT table: title, timer banner, TIME and the PRINT names.
std::unique_ptr<Observer> MakePrintTable(std::ostream& out);
// An FST listing's RES.DAT table (Model::fst(); docs/fst.md): a header
// block per run and rerun set, TIME and the PRINT names at STTIME and every
// PRDEL, in FST's IPFORM layout. Null for a listing that is not FST.
std::unique_ptr<Observer> MakeResDatWriter(const Model& model, std::ostream& out);
// The text the model writes while it runs (Observer::Text: the WRITE and
// PRINT statements of an FST listing's FORTRAN subprograms, CALL DEBUG's
// dumps), each piece as it comes; nothing else. `intgrl run` writes an FST
// listing's to stdout (docs/fst.md); the PRINT table writes its own.
std::unique_ptr<Observer> MakeTextWriter(std::ostream& out);
// OUTPUT and PRTPLT print-plots and tables after each run.
std::unique_ptr<Observer> MakePrintPlots(const Model& model, std::ostream& out);
// RANGE tables after each run.
std::unique_ptr<Observer> MakeRangeTables(const Model& model, std::ostream& out);

// CSV: TIME and every output variable (or `columns`) at every output point,
// shortest round-trip numbers; a RUN column first when `run_column`.
std::unique_ptr<Observer> MakeCsvWriter(std::ostream& out, bool run_column,
                                        std::vector<OutputVariable> columns = {});

// What the JSON file says about the whole invocation, known once the runs
// are over.
struct JsonSummary {
  std::string listing;
  std::string status;  // "ok", "input-error", "runtime-error", ...
  int runs = 0;
  long long steps = 0;
  long long evaluations = 0;
  std::vector<std::string> errors;  // the run-time diagnostics' messages
};

// JSON: per run its title, number, method, timer, parameters and series;
// kept in memory and written whole by Write() after the runs.
class JsonOutput : public Observer {
 public:
  virtual void Write(std::ostream& out, const JsonSummary& summary) const = 0;
};
std::unique_ptr<JsonOutput> MakeJsonWriter(const Model& model, std::vector<OutputVariable> columns = {});

enum class PlotFormat { Png, Svg, Pdf };

struct PlotOptions {
  bool graph_cards = true;             // draw the GRAPH cards
  bool output_cards = false;           // draw the OUTPUT cards as images too
  std::vector<std::string> variables;  // a graph of these against TIME
  std::vector<std::string> caption;    // that graph's caption lines
  std::string outdir = ".";
  std::string stem = "plot";           // file names: <stem>_<graph>.<ext>
  std::string listing_name;            // for the footer
  PlotFormat format = PlotFormat::Png;
};

// Plot files, drawn at the end of each run.
class PlotOutput : public Observer {
 public:
  virtual const std::vector<std::string>& files() const = 0;
  virtual const std::vector<std::string>& errors() const = 0;  // files that could not be written
};
std::unique_ptr<PlotOutput> MakePlotWriter(const Model& model, PlotOptions options);

// The --stats report of a run's counters.
std::string FormatStats(const RunStats& stats);

}  // namespace intgrl
