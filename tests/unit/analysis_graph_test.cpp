// The equation graph: nodes, edges, INTGRL's cycle-breaking edges, NOSORT
// blocks as units, and an algebraic loop marked with its source lines.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lang/suggest.h"
#include "runtime/analysis/equation_graph.h"
#include "runtime/analysis/graph_formats.h"
#include "runtime/analysis/graph_svg.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using analysis::EquationGraph;
using analysis::GraphEdge;
using analysis::GraphNode;

const GraphNode* Unit(const EquationGraph& g, const std::string& text) {
  for (const GraphNode& n : g.nodes) {
    if (n.kind != GraphNode::Kind::Variable && n.label == text) return &n;
  }
  return nullptr;
}

std::size_t NodeIndex(const EquationGraph& g, const std::string& id) {
  for (std::size_t k = 0; k < g.nodes.size(); ++k) {
    if (g.nodes[k].id == id) return k;
  }
  ADD_FAILURE() << "no node " << id;
  return 0;
}

const GraphEdge* Edge(const EquationGraph& g, const std::string& from, const std::string& to) {
  const std::size_t f = NodeIndex(g, from), t = NodeIndex(g, to);
  for (const GraphEdge& e : g.edges) {
    if (e.from == f && e.to == t) return &e;
  }
  return nullptr;
}

TEST(AnalysisGraph, AlgebraicLoopIsMarkedWithItsLines) {
  Interpreter in;
  EXPECT_FALSE(in.LoadFile(SourcePath("tests/analysis/algebraic_loop.csmp")));
  ASSERT_TRUE(in.has_model());  // checked; only the sort failed (E0136)
  EXPECT_TRUE(Has(in.RenderDiagnostics(), "E0136"));
  EquationGraph g = analysis::BuildEquationGraph(in.model(), in.sources());
  const GraphNode* a = Unit(g, "A=B+K");
  const GraphNode* b = Unit(g, "B=0.5*A");
  const GraphNode* y = Unit(g, "Y=INTGRL(0.0,A)");
  ASSERT_TRUE(a && b && y);
  EXPECT_TRUE(a->in_loop);
  EXPECT_TRUE(b->in_loop);
  EXPECT_FALSE(y->in_loop);
  EXPECT_EQ(a->statements.front().line, 3u);
  EXPECT_EQ(b->statements.front().line, 4u);
  ASSERT_EQ(g.loops.size(), 1u);
  EXPECT_EQ(g.loops[0].size(), 2u);
  // A=B+K sets A, which B=0.5*A reads: both edges in the loop; K is data.
  const GraphEdge* sets_a = Edge(g, a->id, "v:A");
  const GraphEdge* reads_a = Edge(g, "v:A", b->id);
  const GraphEdge* reads_k = Edge(g, "v:K", a->id);
  ASSERT_TRUE(sets_a && reads_a && reads_k);
  EXPECT_TRUE(sets_a->in_loop && reads_a->in_loop);
  EXPECT_FALSE(reads_k->in_loop);
  EXPECT_EQ(g.nodes[NodeIndex(g, "v:K")].variable_kind, "data");
  // Y is the integrator's state: an `integrates` edge, outside the loop.
  const GraphEdge* integrates = Edge(g, y->id, "v:Y");
  ASSERT_TRUE(integrates);
  EXPECT_EQ(integrates->kind, GraphEdge::Kind::Integrates);
  EXPECT_EQ(g.nodes[NodeIndex(g, "v:Y")].variable_kind, "state");
}

TEST(AnalysisGraph, JsonAndDotCarryTheLoop) {
  Interpreter in;
  in.LoadFile(SourcePath("tests/analysis/algebraic_loop.csmp"));
  ASSERT_TRUE(in.has_model());
  EquationGraph g = analysis::BuildEquationGraph(in.model(), in.sources());
  nlohmann::json j = nlohmann::json::parse(analysis::GraphToJson(g));
  ASSERT_EQ(j["algebraic_loops"].size(), 1u);
  const nlohmann::json& lines = j["algebraic_loops"][0]["statements"];
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["line"], 3);
  EXPECT_EQ(lines[0]["text"], "A=B+K");
  EXPECT_EQ(lines[1]["line"], 4);
  EXPECT_EQ(j["nodes"].size(), g.nodes.size());
  EXPECT_EQ(j["edges"].size(), g.edges.size());
  const std::string dot = analysis::GraphToDot(g);
  EXPECT_TRUE(Has(dot, "digraph")) << dot;
  EXPECT_TRUE(Has(dot, "3: A=B+K")) << dot;
  EXPECT_TRUE(Has(dot, "color=red")) << dot;
  EXPECT_TRUE(Has(dot, "style=dashed, label=\"INTGRL\"")) << dot;
}

TEST(AnalysisGraph, ThesisNosortSectionIsOneUnit) {
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_step.csmp"))) << in.RenderDiagnostics();
  EquationGraph g = analysis::BuildEquationGraph(in.model(), in.sources());
  const GraphNode* block = nullptr;
  for (const GraphNode& n : g.nodes) {
    if (n.kind == GraphNode::Kind::Block && n.phase == "DERIVATIVE") block = &n;
  }
  ASSERT_NE(block, nullptr);
  EXPECT_FALSE(block->sorted);
  // U, X2DOT, FM, two IFs, TXPRED, THERR, F, two IFs, THE, TX, its IF,
  // TH2DOT and the four integrators: 18 statements of the NOSORT section.
  EXPECT_EQ(block->statements.size(), 18u);
  EXPECT_TRUE(g.loops.empty());
  // The four states, each set by the block through an `integrates` edge.
  int integrates = 0;
  for (const GraphEdge& e : g.edges) integrates += e.kind == GraphEdge::Kind::Integrates ? 1 : 0;
  EXPECT_EQ(integrates, 4);
}

TEST(AnalysisGraph, SvgIsSkippedWithoutGraphviz) {
  // No `dot` on the PATH: the outcome says so and no file is written.
  const char* saved = std::getenv("PATH");
  const std::string path = saved != nullptr ? saved : "";
  setenv("PATH", "/nonexistent-intgrl-test", 1);
  std::string error;
  const std::string svg = "/tmp/intgrl-analysis-no-graphviz.svg";
  const analysis::SvgOutcome outcome = analysis::DrawSvg("digraph g { a -> b; }\n", svg, error);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(outcome, analysis::SvgOutcome::NoGraphviz);
  EXPECT_FALSE(std::filesystem::exists(svg));
}

// The analysis commands name a misspelt --input, --output, --free or target
// with lang/suggest.h, the one did-you-mean of intgrl: THDTO is one swap of
// THDOT; K9 is one change from K1 and from K2, both offered.
TEST(AnalysisGraph, SuggestionsForMisspeltNames) {
  EXPECT_EQ(lang::EditDistance("THDTO", "THDOT"), 1);  // a transposition
  EXPECT_EQ(lang::NearestNames("THDTO", {"TH", "THDOT", "THS"}), std::vector<std::string>{"THDOT"});
  EXPECT_EQ(lang::DidYouMean("K9", {"K1", "K2", "MU"}), "; did you mean K1 or K2?");
  EXPECT_EQ(lang::DidYouMean("QQQQQ", {"K1", "K2", "MU"}), "");
}

}  // namespace
}  // namespace intgrl::testing
