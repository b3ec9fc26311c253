// The equation graph: units, variables, reads, sets, integrates, loops.
#include "runtime/analysis/equation_graph.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

namespace intgrl::analysis {
namespace {

const char* VariableKind(lang::SymbolKind k) {
  switch (k) {
    case lang::SymbolKind::State: return "state";
    case lang::SymbolKind::Data: return "data";
    case lang::SymbolKind::System: return "system";
    case lang::SymbolKind::Predefined: return "predefined";
    case lang::SymbolKind::Variable: break;
  }
  return "variable";
}

// The statements of a unit, nested ones (IF branches, PROCEDURE bodies) as
// the unit lists them: those the sorter keeps.
std::vector<GraphStatement> StatementsOf(const lang::SortUnit& unit) {
  std::vector<GraphStatement> out;
  for (const lang::Stmt* s : unit.statements) out.push_back(GraphStatement{s->span.loc.line, s->span.loc.col, s->text});
  return out;
}

std::string UnitLabel(const lang::SortUnit& unit, bool sorted) {
  if (unit.statements.size() == 1 && unit.statements.front()->kind != lang::StmtKind::Procedure) {
    return unit.statements.front()->text;
  }
  const std::uint32_t first = unit.statements.empty() ? 0 : unit.statements.front()->span.loc.line;
  const std::uint32_t last = unit.statements.empty() ? 0 : unit.statements.back()->span.loc.line;
  const bool procedure = !unit.statements.empty() && unit.statements.front()->kind == lang::StmtKind::Procedure;
  return fmt::format("{} (lines {}-{})", procedure ? "PROCEDURE " + unit.statements.front()->text
                                         : sorted ? std::string("block") : std::string("NOSORT"),
                     first, last);
}

// Strongly connected components of a small directed graph, iteratively
// (Tarjan): the components with more than one vertex.
std::vector<std::vector<int>> Cycles(const std::vector<std::vector<int>>& successors) {
  const int n = static_cast<int>(successors.size());
  std::vector<int> index(n, -1), low(n, 0), stack;
  std::vector<bool> on_stack(n, false);
  std::vector<std::vector<int>> out;
  int counter = 0;
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    std::vector<std::pair<int, std::size_t>> work{{root, 0}};
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!work.empty()) {
      auto& [v, next] = work.back();
      if (next < successors[v].size()) {
        const int w = successors[v][next++];
        if (index[w] < 0) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          work.emplace_back(w, 0);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const int done = v;
      work.pop_back();
      if (!work.empty()) low[work.back().first] = std::min(low[work.back().first], low[done]);
      if (low[done] != index[done]) continue;
      std::vector<int> component;
      int w = -1;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = false;
        component.push_back(w);
      } while (w != done);
      if (component.size() > 1) {
        std::sort(component.begin(), component.end());
        out.push_back(component);
      }
    }
  }
  return out;
}

class Builder {
 public:
  Builder(const lang::CheckedModel& model, EquationGraph& graph) : model_(model), graph_(graph) {}

  void Build() {
    for (int p = 0; p < lang::kPhaseCount; ++p) {
      const auto phase = static_cast<lang::Phase>(p);
      const bool dynamic = phase == lang::Phase::Derivative && !model_.listing->has_derivative;
      for (const lang::CheckedSection& section : model_.phase(phase)) {
        AddSection(section, dynamic ? "DYNAMIC" : lang::PhaseName(phase));
      }
    }
  }

 private:
  std::size_t Variable(int symbol) {
    auto [it, added] = variables_.try_emplace(symbol, graph_.nodes.size());
    if (added) {
      GraphNode v;
      v.kind = GraphNode::Kind::Variable;
      v.label = model_.symbol_name(symbol);
      v.id = "v:" + v.label;
      v.variable_kind = VariableKind(model_.symbols[symbol].kind);
      graph_.nodes.push_back(v);
    }
    return it->second;
  }

  // The integrator a unit's statements hold, as edges to their states.
  void AddIntegrations(const lang::SortUnit& unit, std::size_t node) {
    for (const lang::Integrator& integrator : model_.integrators) {
      if (std::find(unit.statements.begin(), unit.statements.end(), integrator.stmt) == unit.statements.end()) continue;
      graph_.edges.push_back(GraphEdge{node, Variable(integrator.state), GraphEdge::Kind::Integrates, false});
    }
  }

  void AddSection(const lang::CheckedSection& section, const char* phase) {
    std::vector<std::size_t> nodes;
    for (const lang::SortUnit& unit : section.units) {
      GraphNode u;
      u.kind = unit.statements.size() == 1 && unit.statements.front()->kind != lang::StmtKind::Procedure
                   ? GraphNode::Kind::Statement
                   : GraphNode::Kind::Block;
      u.id = fmt::format("u{}", graph_.nodes.size());
      u.label = UnitLabel(unit, section.sorted);
      u.phase = phase;
      u.sorted = section.sorted;
      u.statements = StatementsOf(unit);
      nodes.push_back(graph_.nodes.size());
      graph_.nodes.push_back(u);
      for (int s : unit.uses) graph_.edges.push_back(GraphEdge{Variable(s), nodes.back(), GraphEdge::Kind::Reads, false});
      for (int s : unit.defs) graph_.edges.push_back(GraphEdge{nodes.back(), Variable(s), GraphEdge::Kind::Sets, false});
      AddIntegrations(unit, nodes.back());
    }
    if (section.sorted) MarkLoops(section, nodes);
  }

  void MarkLoops(const lang::CheckedSection& section, const std::vector<std::size_t>& nodes) {
    const int n = static_cast<int>(section.units.size());
    std::vector<std::vector<int>> successors(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i != j && !section.units[j].breaks_cycles && Links(section.units[i], section.units[j]) >= 0) {
          successors[i].push_back(j);
        }
      }
    }
    for (const std::vector<int>& cycle : Cycles(successors)) {
      std::vector<std::size_t> loop;
      for (int u : cycle) {
        graph_.nodes[nodes[u]].in_loop = true;
        loop.push_back(nodes[u]);
      }
      graph_.loops.push_back(loop);
      MarkLoopEdges(section, nodes, cycle);
    }
  }

  // The edges unit -> variable -> unit within one loop.
  void MarkLoopEdges(const lang::CheckedSection& section, const std::vector<std::size_t>& nodes,
                     const std::vector<int>& cycle) {
    for (int i : cycle) {
      for (int j : cycle) {
        const int symbol = i == j ? -1 : Links(section.units[i], section.units[j]);
        if (symbol < 0) continue;
        const std::size_t v = Variable(symbol);
        graph_.nodes[v].in_loop = true;
        for (GraphEdge& e : graph_.edges) {
          if ((e.from == nodes[i] && e.to == v) || (e.from == v && e.to == nodes[j])) e.in_loop = true;
        }
      }
    }
  }

  // A symbol `from` sets and `to` reads, or -1.
  static int Links(const lang::SortUnit& from, const lang::SortUnit& to) {
    for (int d : from.defs) {
      if (to.uses.contains(d)) return d;
    }
    return -1;
  }

  const lang::CheckedModel& model_;
  EquationGraph& graph_;
  std::map<int, std::size_t> variables_;
};

}  // namespace

const char* EdgeKindName(GraphEdge::Kind kind) {
  switch (kind) {
    case GraphEdge::Kind::Reads: return "reads";
    case GraphEdge::Kind::Sets: return "sets";
    case GraphEdge::Kind::Integrates: return "integrates";
  }
  return "reads";
}

const char* NodeKindName(GraphNode::Kind kind) {
  switch (kind) {
    case GraphNode::Kind::Statement: return "statement";
    case GraphNode::Kind::Block: return "block";
    case GraphNode::Kind::Variable: return "variable";
  }
  return "statement";
}

EquationGraph BuildEquationGraph(const lang::CheckedModel& model, const lang::SourceManager& sources) {
  EquationGraph graph;
  if (const lang::SourceFile* f = sources.file(model.listing->file_id)) graph.listing = f->name();
  Builder(model, graph).Build();
  return graph;
}

}  // namespace intgrl::analysis
