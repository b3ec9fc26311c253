// GRAPH and LABEL cards -> GraphSpec: the meaning of every GRAPH option.
//
// The options are a table (kGraphOptions, kAxisOptions) so that the list in
// docs/plotting.md, the warnings and the code cannot drift apart. DSL/VS's
// manual is lost; the meanings are csmp-language.md section 9's reading of
// the thesis's cards, and options whose meaning is unknown (PO, DRAW) are
// accepted and ignored rather than guessed at.
#include "runtime/plot/graph_spec.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>

#include "runtime/output/print_plot.h"

namespace intgrl::runtime {
namespace {

enum class OptionKind { Number, Integer, Text, Device, Axis, Ignored };

struct OptionInfo {
  const char* key;
  OptionKind kind;
  bool y_only;  // meaningful on a Y variable only
};

// Options inside the graph's own parentheses, after the id.
constexpr OptionInfo kGraphOptions[] = {
    {"DE", OptionKind::Device, false},  // device (TEK618): selects nothing, --plot-format does
};

// Options after a variable.
constexpr OptionInfo kAxisOptions[] = {
    {"LO", OptionKind::Number, false},    // low value of the axis
    {"SC", OptionKind::Number, false},    // scale: units per division
    {"NI", OptionKind::Integer, false},   // number of divisions
    {"LE", OptionKind::Number, false},    // axis length, inches
    {"UN", OptionKind::Text, false},      // unit text
    {"UNIT", OptionKind::Text, false},    // the same
    {"LI", OptionKind::Integer, true},    // line style of the curve
    {"AX", OptionKind::Axis, false},      // OMIT: share the previous axis; LIN: linear
    {"PO", OptionKind::Ignored, false},   // position on the Tektronix screen: ignored
    {"DRAW", OptionKind::Ignored, false}, // a flag of unknown meaning: ignored
};

template <std::size_t N>
const OptionInfo* Find(const OptionInfo (&table)[N], const std::string& key) {
  for (const OptionInfo& o : table) {
    if (key == o.key) return &o;
  }
  return nullptr;
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// A FORTRAN number (`-.3`, `8`, `1.E-3`, `2D0`); false if the text is not one.
bool ReadNumber(std::string text, double& out) {
  for (char& c : text) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0';
}

void Warn(lang::DiagnosticSink& diags, const lang::GraphOption& o, const std::string& message) {
  diags.report(lang::DiagCode::GraphOption, o.span, message);
}

// The option's single value as a number; warns and returns false otherwise.
bool NumberValue(const lang::GraphOption& o, const std::string& var, bool integer, double& out,
                 lang::DiagnosticSink& diags) {
  bool ok = o.values.size() == 1 && ReadNumber(o.values.front(), out);
  if (ok && integer) ok = out == static_cast<double>(static_cast<long long>(out)) && out > 0;
  if (!ok) {
    Warn(diags, o, o.key + " on " + var + " wants " + (integer ? "a positive whole number" : "a number") +
                       "; it is ignored");
  }
  return ok;
}

// What one variable's options ask for.
struct VariableOptions {
  AxisOptions axis;
  int line_style = 0;  // 0: not given
  bool omit_axis = false;
};

void ApplyNumber(const std::string& key, double v, VariableOptions& out) {
  if (key == "LO") out.axis.low = v;
  if (key == "SC") out.axis.scale = v;
  if (key == "NI") out.axis.divisions = static_cast<int>(v);
  if (key == "LE") out.axis.length_in = v;
  if (key == "LI") out.line_style = static_cast<int>(v);
}

void ApplyAxisKind(const lang::GraphOption& o, const std::string& var, bool is_x,
                   VariableOptions& out, lang::DiagnosticSink& diags) {
  std::string v = o.values.empty() ? "" : Upper(o.values.front());
  if (v == "OMIT" && is_x) {
    Warn(diags, o, "AX=OMIT on the X variable " + var + " has no axis to share; it is ignored");
  } else if (v == "OMIT") {
    out.omit_axis = true;
  } else if (v != "LIN") {
    Warn(diags, o, "AX=" + v + " on " + var + " is not known (OMIT shares the previous axis, "
                   "LIN is linear); it is ignored");
  }
}

VariableOptions ReadVariableOptions(const lang::GraphAxis& axis, bool is_x,
                                    lang::DiagnosticSink& diags) {
  VariableOptions out;
  const std::string& var = axis.variable.name;
  for (const lang::GraphOption& o : axis.options) {
    std::string key = Upper(o.key);
    const OptionInfo* info = Find(kAxisOptions, key);
    if (key.empty()) info = Find(kAxisOptions, Upper(o.values.front()));  // a bare flag: DRAW
    if (info == nullptr) {
      Warn(diags, o, "unknown option " + (key.empty() ? o.values.front() : key) + " on " + var +
                         " (known: LO, SC, NI, LE, UN, UNIT, LI, AX, PO, DRAW); it is ignored");
      continue;
    }
    if (info->y_only && is_x) {
      Warn(diags, o, key + " applies to a Y variable, not to the X variable " + var + "; it is ignored");
      continue;
    }
    double v = 0.0;
    switch (info->kind) {
      case OptionKind::Number:
      case OptionKind::Integer:
        if (NumberValue(o, var, info->kind == OptionKind::Integer, v, diags)) ApplyNumber(key, v, out);
        break;
      case OptionKind::Text: out.axis.unit = o.values.empty() ? "" : o.values.front(); break;
      case OptionKind::Axis: ApplyAxisKind(o, var, is_x, out, diags); break;
      case OptionKind::Device:
      case OptionKind::Ignored: break;
    }
  }
  return out;
}

void ReadGraphOptions(const lang::GraphCard& card, lang::DiagnosticSink& diags) {
  for (const lang::GraphOption& o : card.options) {
    std::string key = Upper(o.key);
    if (Find(kGraphOptions, key) != nullptr) continue;
    Warn(diags, o, "unknown GRAPH option " + (key.empty() ? o.values.front() : key) +
                       " (known: the graph id, then DE=device); it is ignored");
  }
}

GraphSpec SpecFromCard(const lang::GraphCard& card, std::size_t ordinal, lang::DiagnosticSink& diags) {
  GraphSpec g;
  g.id = card.id.empty() ? "G" + std::to_string(ordinal) : Upper(card.id);
  g.span = card.span;
  ReadGraphOptions(card, diags);
  if (card.axes.empty()) return g;
  g.x_name = card.axes.front().variable.name;
  g.x_options = ReadVariableOptions(card.axes.front(), true, diags).axis;
  for (std::size_t i = 1; i < card.axes.size(); ++i) {
    const lang::GraphAxis& a = card.axes[i];
    VariableOptions v = ReadVariableOptions(a, false, diags);
    CurveSpec c{a.variable.name, a.variable.span, v.line_style > 0 ? v.line_style : 1, 0};
    if (v.omit_axis && !g.y_axes.empty()) {
      c.axis = g.curves.back().axis;
    } else {
      g.y_axes.push_back(YAxisSpec{a.variable.name, v.axis});
      c.axis = static_cast<int>(g.y_axes.size()) - 1;
    }
    g.curves.push_back(std::move(c));
  }
  return g;
}

bool Names(const lang::LabelCard& label, const std::string& id) {
  return label.ids.empty() || std::find(label.ids.begin(), label.ids.end(), id) != label.ids.end();
}

}  // namespace

std::vector<GraphSpec> ReadGraphSpecs(const lang::Listing& listing, std::size_t run_index,
                                      lang::DiagnosticSink& diags) {
  std::size_t end = std::min(run_index + 1, listing.runs.size());
  return ReadGraphSpecs(std::vector<lang::RunDeck>(listing.runs.begin(), listing.runs.begin() + static_cast<long>(end)),
                        diags);
}

std::vector<GraphSpec> ReadGraphSpecs(const std::vector<lang::RunDeck>& decks,
                                      lang::DiagnosticSink& diags) {
  std::vector<GraphSpec> graphs;
  std::vector<const lang::LabelCard*> labels;
  for (const lang::RunDeck& deck : decks) {
    for (const lang::GraphCard& card : deck.graphs) {
      GraphSpec g = SpecFromCard(card, graphs.size() + 1, diags);
      auto same = std::find_if(graphs.begin(), graphs.end(),
                               [&](const GraphSpec& o) { return o.id == g.id; });
      if (same != graphs.end()) {
        *same = std::move(g);
      } else {
        graphs.push_back(std::move(g));
      }
    }
    for (const lang::LabelCard& l : deck.labels) labels.push_back(&l);
  }
  for (GraphSpec& g : graphs) {
    for (const lang::LabelCard* l : labels) {
      if (Names(*l, g.id)) g.caption.push_back(l->text);
    }
  }
  return graphs;
}

GraphSpec VariablesGraph(const std::string& id, const std::vector<std::string>& names,
                         const std::vector<std::string>& caption, const std::string& time_name) {
  GraphSpec g;
  g.id = id;
  g.caption = caption;
  g.x_name = time_name;
  for (const std::string& n : names) g.curves.push_back(CurveSpec{n, {}, 1, kAutoAxis});
  return g;
}

namespace {

// One OUTPUT card as a graph: its variables against TIME or, after PAGE
// XYPLOT, the others against the first; after PAGE GROUP on one Y axis.
GraphSpec OutputCardGraph(const std::string& id, const lang::OutputCard& card, PageOptions page,
                          const std::string& time_name) {
  std::vector<std::string> names;
  for (const lang::NameRef& n : card.names) names.push_back(n.name);
  std::string x_name = time_name;
  if (page.xyplot && names.size() > 1) {
    x_name = names.front();
    names.erase(names.begin());
  }
  std::erase(names, x_name);
  GraphSpec g = VariablesGraph(id, names, {});
  g.x_name = x_name;
  g.span = card.span;
  if (page.group && !names.empty()) {
    g.y_axes.push_back(YAxisSpec{names.front(), {}});
    for (CurveSpec& c : g.curves) c.axis = 0;
  }
  return g;
}

}  // namespace

std::vector<GraphSpec> OutputCardGraphs(const std::vector<lang::RunDeck>& decks,
                                        const std::string& time_name) {
  std::vector<const lang::OutputCard*> cards;
  std::vector<PageOptions> pages;
  std::vector<const lang::LabelCard*> labels;
  for (const lang::RunDeck& deck : decks) {
    for (std::size_t i = 0; i < deck.outputs.size(); ++i) {
      if (deck.outputs[i].kind != lang::OutputKind::Output || deck.outputs[i].names.empty()) continue;
      cards.push_back(&deck.outputs[i]);
      pages.push_back(PageOptionsFor(deck, i));
    }
    for (const lang::LabelCard& l : deck.labels) labels.push_back(&l);
  }
  std::vector<GraphSpec> graphs;
  for (std::size_t i = 0; i < cards.size(); ++i) {
    GraphSpec g = OutputCardGraph("OUTPUT" + std::to_string(i + 1), *cards[i], pages[i], time_name);
    // A LABEL before the first OUTPUT card heads them all; one after card i
    // (and before card i+1) heads card i.
    std::uint32_t line = cards[i]->span.loc.line;
    std::uint32_t next = i + 1 < cards.size() ? cards[i + 1]->span.loc.line : UINT32_MAX;
    for (const lang::LabelCard* l : labels) {
      std::uint32_t at = l->span.loc.line;
      if (at < cards.front()->span.loc.line || (at > line && at < next)) g.caption.push_back(l->text);
    }
    graphs.push_back(std::move(g));
  }
  return graphs;
}

std::vector<std::string> GraphVariables(const std::vector<GraphSpec>& graphs) {
  std::vector<std::string> names;
  auto add = [&](const std::string& n) {
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const GraphSpec& g : graphs) add(g.x_name);
  for (const GraphSpec& g : graphs) {
    for (const CurveSpec& c : g.curves) add(c.name);
  }
  return names;
}

std::vector<GraphSpec> KnownVariablesOnly(std::vector<GraphSpec> graphs,
                                          const std::function<bool(const std::string&)>& known,
                                          lang::DiagnosticSink& diags) {
  std::vector<GraphSpec> out;
  for (GraphSpec& g : graphs) {
    if (!known(g.x_name)) {
      diags.report(lang::DiagCode::GraphOption, g.span,
                   "graph " + g.id + ": the X variable " + g.x_name +
                       " is not a variable of the listing; the graph is not drawn");
      continue;
    }
    auto unknown = [&](const CurveSpec& curve) {
      if (known(curve.name)) return false;
      diags.report(lang::DiagCode::GraphOption, curve.span,
                   "graph " + g.id + ": " + curve.name + " is not a variable of the listing; its curve is left out");
      return true;
    };
    g.curves.erase(std::remove_if(g.curves.begin(), g.curves.end(), unknown), g.curves.end());
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace intgrl::runtime
