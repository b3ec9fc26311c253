// The equation graph of a listing: what its statements read and set.
//
// People inherit listings they did not write; the graph is how they read
// one. It is built from the checked model (lang/sema.h), the sorter's own
// units: a statement of a sorted section (a block IF with its branches), or
// a whole NOSORT section or PROCEDURE, which the sorter moves as one. Each
// unit is a node, each variable a node; an edge runs from a variable to the
// units that read it and from a unit to the variables it sets. An
// integrator's output is set by its INTGRL statement through an edge of its
// own kind, `integrates`: the state is known at the start of every
// evaluation, which is how INTGRL breaks the model's cycles, so the sorter
// does not follow that edge. A cycle that remains in a sorted section is an
// algebraic loop (CSMP message 136); its units and the edges between them
// are marked, with their source lines. The cycles are found here as the
// strongly connected components of the section's units (iterative Tarjan),
// leaving out the edges into memory-block units, as the sorter does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/sema.h"
#include "lang/source.h"

namespace intgrl::analysis {

struct GraphStatement {
  std::uint32_t line = 0, column = 0;
  std::string text;
};

struct GraphNode {
  enum class Kind { Statement, Block, Variable };
  Kind kind = Kind::Statement;
  std::string id;     // "u3", or "v:NAME"
  std::string label;  // the statement text, "NOSORT (lines 40-52)", or the name
  // Units: the phase (INITIAL, DYNAMIC, DERIVATIVE, TERMINAL), whether its
  // section is sorted, and its statements in written order.
  std::string phase;
  bool sorted = true;
  std::vector<GraphStatement> statements;
  // Variables: state, data, variable, system or predefined.
  std::string variable_kind;
  bool in_loop = false;
};

struct GraphEdge {
  enum class Kind { Reads, Sets, Integrates };
  std::size_t from = 0, to = 0;  // node indices
  Kind kind = Kind::Reads;
  bool in_loop = false;
};

struct EquationGraph {
  std::string listing;  // the file's name
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  std::vector<std::vector<std::size_t>> loops;  // node indices of each algebraic loop's units
};

EquationGraph BuildEquationGraph(const lang::CheckedModel& model, const lang::SourceManager& sources);

const char* EdgeKindName(GraphEdge::Kind kind);
const char* NodeKindName(GraphNode::Kind kind);

}  // namespace intgrl::analysis
