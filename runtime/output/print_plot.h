// OUTPUT and PRTPLT as text after each run (csmp-language.md 6.2).
//
// The values are stored every OUTDEL (the SAVE points of the run loop) and
// written when the run ends: an OUTPUT card with 1-5 variables makes a
// print-plot (runtime/output/print_layout.h), 6-9 a column table, 10-55 a row
// table. A PAGE card after an OUTPUT card sets its options: XYPLOT plots the
// other variables against the first (the rows stay in time order; the first
// column holds the first variable instead of TIME), GROUP gives every curve
// the same limits; HEIGHT and WIDTH are read but the text plot has a fixed
// size. Each PRTPLT item is one print-plot of one variable, between its
// fixed limits if it has them, with its beside variables printed on each
// row. PREPAR is accepted: its variables are stored every OUTDEL by the CSV
// (--csv with --vars) and JSON writers, which hold the data a PREPAR data set
// would.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "runtime/output/output.h"
#include "runtime/output/print_layout.h"

namespace intgrl::runtime {

struct Program;

// What one OUTPUT card or PRTPLT item makes after a run.
struct OutputRequest {
  enum class Kind { Plot, Columns, Rows };
  Kind kind = Kind::Plot;
  std::vector<std::string> names;  // all of them: for XYPLOT names[0] is X
  bool xyplot = false;
  bool group = false;
  std::vector<std::optional<PlotLimits>> fixed;  // per plotted curve (PRTPLT)
  std::vector<std::string> beside;               // PRTPLT X(Y1,Y2)
  std::string label;
  std::string time_name = "TIME";  // heads the TIME column (another name after RENAME)
};

// The options PAGE cards give OUTPUT card `index` of `deck`: a PAGE card
// belongs to the last OUTPUT card read before it (csmp-language.md 6.2).
struct PageOptions {
  bool xyplot = false;  // plot the other variables against the first
  bool group = false;   // one scale for every curve
};
PageOptions PageOptionsFor(const lang::RunDeck& deck, std::size_t index);

// The OUTPUT cards and PRTPLT items in force for a run: those of `decks`,
// with their PAGE options; `time_name` is what the listing calls TIME.
std::vector<OutputRequest> OutputRequests(const std::vector<const lang::RunDeck*>& decks,
                                          const std::string& time_name = "TIME");

// The text of one request from stored values: times[k], values[k][j] for
// variable j of `names` (every name of the request, then the beside names).
std::string FormatOutput(const OutputRequest& request, const std::vector<double>& times,
                         const std::vector<std::vector<double>>& values);

class PrintPlotWriter : public Observer {
 public:
  // `requests[i]`: what the OUTPUT cards and PRTPLT items in force for the
  // model's run specification i ask for (OutputRequests of its cards).
  PrintPlotWriter(std::vector<std::vector<OutputRequest>> requests, const Program& program,
                  std::ostream& out)
      : requests_(std::move(requests)), program_(program), out_(out) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;

 private:
  struct Stored {
    OutputRequest request;
    std::vector<std::uint32_t> slots;  // kTimeSlot for TIME
    std::vector<double> times;
    std::vector<std::vector<double>> values;
  };
  std::vector<std::vector<OutputRequest>> requests_;
  const Program& program_;
  std::ostream& out_;
  std::vector<Stored> stored_;
};

}  // namespace intgrl::runtime
