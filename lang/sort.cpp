// The stable topological sort and the algebraic-loop report.
#include "lang/sort.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>

namespace intgrl::lang {
namespace {

struct Graph {
  std::vector<std::vector<int>> successors;
  std::vector<int> in_degree;
};

// The name unit `from` sets that unit `to` reads: what the edge stands for.
int LinkingSymbol(const SortUnit& from, const SortUnit& to) {
  for (int d : from.defs) {
    if (to.uses.contains(d)) return d;
  }
  return from.defs.empty() ? -1 : from.defs.front();
}

void AddEdge(Graph& g, int from, int to) {
  std::vector<int>& succ = g.successors[from];
  if (std::find(succ.begin(), succ.end(), to) != succ.end()) return;
  succ.push_back(to);
  ++g.in_degree[to];
}

// `cut_memory`: leave out the edges into memory-block units, whose output
// is known from their history, to break the section's cycles.
Graph BuildGraph(const std::vector<SortUnit>& units, const CheckedModel& model,
                 DiagnosticSink& diags, bool cut_memory) {
  int n = static_cast<int>(units.size());
  Graph g{std::vector<std::vector<int>>(n), std::vector<int>(n, 0)};
  // The unit that sets each symbol first, by symbol id; the symbols more
  // than one unit sets, with all of them in order, apart (they are rare,
  // and a map of every definer took a node and a vector for each of a large
  // model's 100,000 elements).
  std::vector<int> first(model.symbols.size(), -1);
  std::unordered_map<int, std::vector<int>> shared;
  for (int i = 0; i < n; ++i) {
    for (int d : units[i].defs) {
      if (first[d] < 0) {
        first[d] = i;
        continue;
      }
      std::vector<int>& who = shared[d];
      if (who.empty()) who.push_back(first[d]);
      who.push_back(i);
    }
  }
  std::vector<int> twice;
  for (const auto& entry : shared) twice.push_back(entry.first);
  std::sort(twice.begin(), twice.end());
  for (int symbol : twice) {
    // Message 129: a second definition is a warning; the definitions keep
    // their written order and readers wait for all of them.
    const std::vector<int>& who = shared[symbol];
    for (std::size_t k = 1; k < who.size(); ++k) {
      diags.report(DiagCode::DuplicateOutput, units[who[k]].span,
                   model.symbol_name(symbol) + " is set by more than one statement of a sorted section")
          .notes.push_back(DiagNote{units[who[0]].span, "it is first set here"});
      AddEdge(g, who[k - 1], who[k]);
    }
  }
  for (int j = 0; j < n; ++j) {
    if (cut_memory && units[j].breaks_cycles) continue;
    for (int u : units[j].uses) {
      if (first[u] < 0) continue;
      auto it = shared.empty() ? shared.end() : shared.find(u);
      if (it == shared.end()) {
        if (first[u] != j) AddEdge(g, first[u], j);
        continue;
      }
      for (int i : it->second) {
        if (i != j) AddEdge(g, i, j);
      }
    }
  }
  return g;
}

// Kahn's algorithm taking the earliest written ready unit first: stable.
std::vector<int> StableOrder(Graph g) {
  int n = static_cast<int>(g.in_degree.size());
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int i = 0; i < n; ++i) {
    if (g.in_degree[i] == 0) ready.push(i);
  }
  std::vector<int> order;
  while (!ready.empty()) {
    int i = ready.top();
    ready.pop();
    order.push_back(i);
    for (int j : g.successors[i]) {
      if (--g.in_degree[j] == 0) ready.push(j);
    }
  }
  return order;
}

// Finds a cycle through unit `start` among the unplaced units (depth-first,
// with an explicit stack: a loop through thousands of statements must not
// overflow the call stack). On success `path` holds the cycle from `start`.
bool FindCycle(const Graph& g, const std::vector<bool>& placed, int start, int at,
               std::vector<bool>& seen, std::vector<int>& path) {
  std::vector<std::size_t> next_edge;  // parallel to path: the successor to try next
  path.push_back(at);
  next_edge.push_back(0);
  seen[at] = true;
  while (!path.empty()) {
    const std::vector<int>& successors = g.successors[path.back()];
    std::size_t& k = next_edge.back();
    if (k == successors.size()) {
      path.pop_back();
      next_edge.pop_back();
      continue;
    }
    int next = successors[k++];
    if (placed[next]) continue;
    if (next == start) return true;
    if (seen[next]) continue;
    seen[next] = true;
    path.push_back(next);
    next_edge.push_back(0);
  }
  return false;
}

void ReportCycle(const std::vector<int>& cycle, const std::vector<SortUnit>& units,
                 const CheckedModel& model, DiagnosticSink& diags) {
  std::string chain;
  for (std::size_t k = 0; k < cycle.size(); ++k) {
    const SortUnit& from = units[cycle[k]];
    const SortUnit& to = units[cycle[(k + 1) % cycle.size()]];
    int symbol = LinkingSymbol(from, to);
    if (k == 0) {
      chain = symbol >= 0 ? model.symbol_name(symbol) : from.label;
    }
    int next_symbol = LinkingSymbol(to, units[cycle[(k + 2) % cycle.size()]]);
    chain += " -> " + (next_symbol >= 0 ? model.symbol_name(next_symbol) : to.label);
  }
  Diagnostic& d = diags.report(DiagCode::AlgebraicLoop, units[cycle.front()].span,
                               "algebraic loop: " + chain +
                                   " (no integrator or memory block breaks it)");
  for (int u : cycle) d.notes.push_back(DiagNote{units[u].span, "in the loop: " + units[u].label});
}

bool SortSection(CheckedSection& section, const CheckedModel& model, DiagnosticSink& diags) {
  Graph g = BuildGraph(section.units, model, diags, false);
  std::vector<int> order = StableOrder(g);
  int n = static_cast<int>(section.units.size());
  bool ok = static_cast<int>(order.size()) == n;
  bool has_memory = std::any_of(section.units.begin(), section.units.end(),
                                [](const SortUnit& u) { return u.breaks_cycles; });
  if (!ok && has_memory) {
    DiagnosticSink quiet;  // message 129 was already reported by the first pass
    g = BuildGraph(section.units, model, quiet, true);
    order = StableOrder(g);
    ok = static_cast<int>(order.size()) == n;
  }
  if (!ok) {
    std::vector<bool> placed(n, false);
    for (int i : order) placed[i] = true;
    std::vector<bool> in_reported_cycle(n, false);
    for (int start = 0; start < n; ++start) {
      if (placed[start] || in_reported_cycle[start]) continue;
      std::vector<bool> seen(n, false);
      std::vector<int> path;
      if (!FindCycle(g, placed, start, start, seen, path)) continue;
      ReportCycle(path, section.units, model, diags);
      for (int u : path) in_reported_cycle[u] = true;
    }
    return false;
  }
  std::vector<SortUnit> sorted;
  sorted.reserve(n);
  for (int i : order) sorted.push_back(std::move(section.units[i]));
  section.units = std::move(sorted);
  return true;
}

}  // namespace

bool SortModel(CheckedModel& model, DiagnosticSink& diags) {
  bool ok = true;
  for (auto& phase : model.phases) {
    for (CheckedSection& section : phase) {
      if (section.sorted && !SortSection(section, model, diags)) ok = false;
    }
  }
  return ok;
}

}  // namespace intgrl::lang
