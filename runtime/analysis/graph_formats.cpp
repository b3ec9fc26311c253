// DOT and JSON for the equation graph.
#include "runtime/analysis/graph_formats.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace intgrl::analysis {
namespace {

// A DOT double-quoted string's contents: quotes and backslashes escaped,
// `\l` ends a left-justified line.
std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string UnitLabel(const GraphNode& u) {
  if (u.kind == GraphNode::Kind::Statement) {
    const GraphStatement& s = u.statements.front();
    return fmt::format("{}: {}", s.line, Escape(s.text));
  }
  std::string label = Escape(u.label) + "\\l";
  for (const GraphStatement& s : u.statements) label += fmt::format("{}: {}\\l", s.line, Escape(s.text));
  return label;
}

std::string LoopStyle(bool in_loop) { return in_loop ? ", color=red, fontcolor=red, penwidth=2" : ""; }

std::string VariableShape(const GraphNode& v) {
  if (v.variable_kind == "state") return "doublecircle";
  if (v.variable_kind == "data") return "note";
  if (v.variable_kind == "system" || v.variable_kind == "predefined") return "plaintext";
  return "ellipse";
}

void WriteClusters(const EquationGraph& g, std::string& out) {
  for (const char* phase : {"INITIAL", "DYNAMIC", "DERIVATIVE", "TERMINAL"}) {
    std::string body;
    for (const GraphNode& n : g.nodes) {
      if (n.kind == GraphNode::Kind::Variable || n.phase != phase) continue;
      body += fmt::format("    \"{}\" [shape=box, label=\"{}\"{}{}];\n", n.id, UnitLabel(n),
                          n.sorted ? "" : ", style=filled, fillcolor=\"#eeeeee\"", LoopStyle(n.in_loop));
    }
    if (body.empty()) continue;
    out += fmt::format("  subgraph \"cluster_{0}\" {{\n    label=\"{0}\";\n{1}  }}\n", phase, body);
  }
}

}  // namespace

std::string GraphToDot(const EquationGraph& g) {
  std::string out = fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [fontname=\"monospace\", fontsize=10];\n",
                                Escape(g.listing));
  WriteClusters(g, out);
  for (const GraphNode& n : g.nodes) {
    if (n.kind != GraphNode::Kind::Variable) continue;
    out += fmt::format("  \"{}\" [shape={}, label=\"{}\"{}];\n", Escape(n.id), VariableShape(n), Escape(n.label),
                       LoopStyle(n.in_loop));
  }
  for (const GraphEdge& e : g.edges) {
    out += fmt::format("  \"{}\" -> \"{}\" [{}{}];\n", Escape(g.nodes[e.from].id), Escape(g.nodes[e.to].id),
                       e.kind == GraphEdge::Kind::Integrates ? "style=dashed, label=\"INTGRL\"" : "arrowsize=0.6",
                       LoopStyle(e.in_loop));
  }
  return out + "}\n";
}

std::string GraphToJson(const EquationGraph& g) {
  using nlohmann::json;
  auto statements = [](const std::vector<GraphStatement>& list) {
    json out = json::array();
    for (const GraphStatement& s : list) out.push_back({{"line", s.line}, {"column", s.column}, {"text", s.text}});
    return out;
  };
  json nodes = json::array();
  for (const GraphNode& n : g.nodes) {
    json node = {{"id", n.id}, {"kind", NodeKindName(n.kind)}, {"label", n.label}, {"in_loop", n.in_loop}};
    if (n.kind == GraphNode::Kind::Variable) {
      node["variable_kind"] = n.variable_kind;
    } else {
      node["phase"] = n.phase;
      node["sorted"] = n.sorted;
      node["statements"] = statements(n.statements);
    }
    nodes.push_back(node);
  }
  json edges = json::array();
  for (const GraphEdge& e : g.edges) {
    edges.push_back({{"from", g.nodes[e.from].id}, {"to", g.nodes[e.to].id}, {"kind", EdgeKindName(e.kind)},
                     {"in_loop", e.in_loop}});
  }
  json loops = json::array();
  for (const std::vector<std::size_t>& loop : g.loops) {
    json units = json::array();
    std::vector<GraphStatement> lines;
    for (std::size_t u : loop) {
      units.push_back(g.nodes[u].id);
      lines.insert(lines.end(), g.nodes[u].statements.begin(), g.nodes[u].statements.end());
    }
    loops.push_back({{"units", units}, {"statements", statements(lines)}});
  }
  json out = {{"listing", g.listing}, {"nodes", nodes}, {"edges", edges}, {"algebraic_loops", loops}};
  return out.dump(2) + "\n";
}

}  // namespace intgrl::analysis
