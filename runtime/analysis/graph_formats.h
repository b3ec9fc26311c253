// The equation graph written out: Graphviz DOT and JSON.
//
// DOT: one cluster per phase (INITIAL, DYNAMIC, DERIVATIVE, TERMINAL) with
// the units as boxes, each listing its statements with their line numbers
// (a NOSORT section or PROCEDURE as one box); variables as ellipses outside
// the clusters, states doubled, data values as notes; `integrates` edges
// dashed; an algebraic loop's units, variables and edges in red and bold.
// JSON: {"listing", "nodes": [{"id", "kind", "label", ...}], "edges":
// [{"from", "to", "kind", "in_loop"}], "algebraic_loops": [{"units",
// "statements"}]}, the same data as the EquationGraph (docs/analysis.md).
#pragma once

#include <string>

#include "runtime/analysis/equation_graph.h"

namespace intgrl::analysis {

std::string GraphToDot(const EquationGraph& graph);
std::string GraphToJson(const EquationGraph& graph);

}  // namespace intgrl::analysis
