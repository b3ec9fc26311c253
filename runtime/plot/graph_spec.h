// GRAPH and LABEL cards -> graph specifications (what to draw, before any data).
//
// The parser keeps a GRAPH card as its raw options (lang/ast.h GraphCard);
// this stage gives every option its meaning, warns about the ones it does
// not know (W1018, at the option), attaches the LABEL text as the caption and
// says which variables a run must record. The result, a GraphSpec, knows
// nothing of the run's values; plot_spec.h lays it out over the recorded
// data, and plot_render.cpp hands that to PLplot.
//
//   GRAPH (A,DE=TEK618) TIME(LE=8,UNIT='SEC') TH(LO=-.3,SC=.1,NI=6,UN='RAD') ...
//         THCOM(AX=OMIT,LI=4) TX(LI=3)
//   LABEL (A) MU=0.3, K1=15
//
// docs/plotting.md lists every option and what it maps to.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"

namespace intgrl::runtime {

// The scale options of one variable on a GRAPH card; unset ones are chosen
// from the data when the plot is laid out.
struct AxisOptions {
  std::optional<double> low;        // LO: the value at the start of the axis
  std::optional<double> scale;      // SC: units per division
  std::optional<int> divisions;     // NI: number of divisions
  std::optional<double> length_in;  // LE: axis length in inches
  std::string unit;                 // UN / UNIT: the unit shown after the name
};

// Curves whose axis is kAutoAxis share an axis with the first curve of a
// similar magnitude, or get a new one; the layout decides from the data.
constexpr int kAutoAxis = -1;

struct CurveSpec {
  std::string name;      // the Y variable
  lang::SourceSpan span; // where the card names it
  int line_style = 1;    // LI: 1 solid, 2 long dashes, 3 medium dashes, 4 short dashes, ...
  // The index of the Y axis the curve is drawn against (GraphSpec::y_axes),
  // or kAutoAxis.
  int axis = 0;
};

struct YAxisSpec {
  std::string name;   // the variable that opened the axis
  AxisOptions options;
};

struct GraphSpec {
  std::string id;          // A, B, ... ("PLOT" for --plot, "OUTPUTn" for OUTPUT cards)
  lang::SourceSpan span;   // the GRAPH card (invalid for graphs made on the command line)
  std::vector<std::string> caption;  // LABEL text, one entry per LABEL card
  std::string x_name;      // TIME (by the listing's name for it) or any recorded variable
  AxisOptions x_options;
  std::vector<YAxisSpec> y_axes;
  std::vector<CurveSpec> curves;
};

// The graphs in force for run `run_index` (0-based): every GRAPH card of the
// decks up to it, a later card with the same id replacing an earlier one,
// each with the LABEL cards that name it (or name no graph). Unknown options
// warn with their location.
std::vector<GraphSpec> ReadGraphSpecs(const lang::Listing& listing, std::size_t run_index,
                                      lang::DiagnosticSink& diags);
// The same from the cards in force for a run (RunHeader::cards, RESET applied).
std::vector<GraphSpec> ReadGraphSpecs(const std::vector<lang::RunDeck>& decks,
                                      lang::DiagnosticSink& diags);

// A graph of `names` against TIME with scales from the data, as drawn for
// `--plot` and `intgrl plot`; variables of a similar magnitude share an axis.
// `time_name` is what the listing calls TIME (RENAME).
GraphSpec VariablesGraph(const std::string& id, const std::vector<std::string>& names,
                         const std::vector<std::string>& caption, const std::string& time_name = "TIME");

// The OUTPUT cards of the run as graphs against TIME (`--plots images`):
// OUTPUT<n>, numbered from 1 in card order, with the LABEL cards that come
// before the first OUTPUT card or right after card n as its caption.
std::vector<GraphSpec> OutputCardGraphs(const std::vector<lang::RunDeck>& decks,
                                        const std::string& time_name = "TIME");

// Every variable the graphs need, X variables first, each once.
std::vector<std::string> GraphVariables(const std::vector<GraphSpec>& graphs);

// `graphs` without what names a variable `known` does not accept: a graph
// whose X variable is unknown is dropped, a curve of an unknown variable is
// left out, each with a warning (W1018) at the name.
std::vector<GraphSpec> KnownVariablesOnly(std::vector<GraphSpec> graphs,
                                          const std::function<bool(const std::string&)>& known,
                                          lang::DiagnosticSink& diags);

}  // namespace intgrl::runtime
