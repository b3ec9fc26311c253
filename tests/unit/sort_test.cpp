// Unit tests for the sorter (lang/sort.*), driven through Interpreter.
//
// Covers the computational order of parallel sections (Stenstrom's
// `B=A/2.; A=10.0; C=2.*A`), stability (statements already in a valid order
// keep it), INTGRL outputs counting as known so they break cycles, NOSORT
// blocks that the sort never crosses, which segments each dialect sorts,
// a block IF moving as one unit, algebraic loops (message 136, every loop
// reported with the cycle named and a note per statement) and a name set
// twice in a sorted section (message 129, a warning).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/api/interpreter.h"
#include "tests/support/test_listings.h"

namespace intgrl {
namespace {

using lang::DiagCode;
using lang::Phase;

std::unique_ptr<Interpreter> Load(const std::string& text, bool expect_ok = true) {
  auto in = std::make_unique<Interpreter>();
  bool ok = in->LoadString("t.csmp", testing::WithEndCard(text));
  EXPECT_EQ(ok, expect_ok) << in->RenderDiagnostics();
  return in;
}

std::vector<const lang::Diagnostic*> AllOf(const Interpreter& in, DiagCode code) {
  std::vector<const lang::Diagnostic*> out;
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == code) out.push_back(&d);
  }
  return out;
}

// The statement texts of each section of a phase, in sorted order.
std::vector<std::vector<std::string>> Sections(const Interpreter& in, Phase phase) {
  std::vector<std::vector<std::string>> out;
  for (const lang::CheckedSection& section : in.model().phase(phase)) {
    out.emplace_back();
    for (const lang::SortUnit& unit : section.units) {
      for (const lang::Stmt* s : unit.statements) out.back().push_back(s->text);
    }
  }
  return out;
}

std::vector<bool> SortedFlags(const Interpreter& in, Phase phase) {
  std::vector<bool> out;
  for (const lang::CheckedSection& section : in.model().phase(phase)) out.push_back(section.sorted);
  return out;
}

// The statement lines of DumpSorted(): {"2:1", "A=10.0"}.
std::vector<std::pair<std::string, std::string>> DumpedStatements(const std::string& dump) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream lines(dump);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string where, text;
    words >> where >> text;
    if (where.find(':') != std::string::npos) out.emplace_back(where, text);
  }
  return out;
}

// The names of the first `A -> B -> A` chain in a message.
std::vector<std::string> Chain(const std::string& message) {
  std::smatch m;
  static const std::regex kChain("[A-Z][A-Z0-9]*( -> [A-Z][A-Z0-9]*)+");
  if (!std::regex_search(message, m, kChain)) return {};
  std::vector<std::string> names;
  std::string chain = m.str();
  for (std::size_t at = 0;;) {
    std::size_t arrow = chain.find(" -> ", at);
    names.push_back(chain.substr(at, arrow - at));
    if (arrow == std::string::npos) break;
    at = arrow + 4;
  }
  return names;
}

// Checks that `chain` closes on itself, visits each of `reads`' names once,
// and follows the data flow one way round: for every `X -> Y` either Y's
// statement reads X (every arrow) or X's statement reads Y (every arrow).
void ExpectCycle(const std::vector<std::string>& chain,
                 const std::map<std::string, std::string>& reads) {
  ASSERT_EQ(chain.size(), reads.size() + 1) << fmt::format("{}", fmt::join(chain, " -> "));
  EXPECT_EQ(chain.front(), chain.back());
  std::set<std::string> names(chain.begin(), chain.end() - 1);
  std::set<std::string> expected;
  for (const auto& [name, input] : reads) expected.insert(name);
  EXPECT_EQ(names, expected);
  bool forward = true, backward = true;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const std::string& x = chain[k];
    const std::string& y = chain[k + 1];
    forward = forward && reads.count(y) && reads.at(y) == x;
    backward = backward && reads.count(x) && reads.at(x) == y;
  }
  EXPECT_TRUE(forward || backward) << fmt::format("{}", fmt::join(chain, " -> "));
}

// ---- Computational order -----------------------------------------------------

// Stenstrom's example (pages 6-7): A=10.0 must come first; B stays before C.
TEST(Sort, StenstromExampleThroughDumpSorted) {
  auto in = Load("B=A/2.\nA=10.0\nC=2.*A\n");
  std::vector<std::pair<std::string, std::string>> expected = {
      {"2:1", "A=10.0"}, {"1:1", "B=A/2."}, {"3:1", "C=2.*A"}};
  EXPECT_EQ(DumpedStatements(in->DumpSorted()), expected) << in->DumpSorted();
}

// A CSMP III deck's DYNAMIC is headed DYNAMIC (it has no DERIVATIVE card).
// Each copy of a macro body line says which use made it and what it sets:
// the two uses of LAG make A and B, in their written order.
TEST(Sort, DumpSortedNamesDynamicAndTheMacroUseOfEachCopy) {
  auto in = Load("MACRO Y=LAG(X)\nY=INTGRL(0.,D)\nD=X-Y\nENDMAC\nA=LAG(1.)\nB=LAG(A)\n");
  const std::string dump = in->DumpSorted();
  EXPECT_EQ(dump.rfind("DYNAMIC\n", 0), 0u) << dump;
  EXPECT_NE(dump.find("Y=INTGRL(0.,D)    (expanded at 5:1; sets A)\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("Y=INTGRL(0.,D)    (expanded at 6:1; sets B)\n"), std::string::npos) << dump;
  EXPECT_LT(dump.find("sets A)"), dump.find("sets B)")) << dump;
}

struct OrderCase {
  const char* listing;
  std::vector<std::string> expected;  // the one sorted section of DYNAMIC
};

TEST(Sort, ComputationalOrderIsStable) {
  const OrderCase cases[] = {
      {"B=A/2.\nA=10.0\nC=2.*A", {"A=10.0", "B=A/2.", "C=2.*A"}},
      // Already in order, or independent: written order is kept.
      {"A=1.\nB=A\nC=B", {"A=1.", "B=A", "C=B"}},
      {"Z=1.\nY=2.\nX=3.", {"Z=1.", "Y=2.", "X=3."}},
      {"C=B\nB=A\nA=1.", {"A=1.", "B=A", "C=B"}},
      // Of the statements that are ready, the earliest written goes first.
      {"D=B+C\nC=A\nB=A\nA=1.", {"A=1.", "C=A", "B=A", "D=B+C"}},
      // A block IF or a logical IF is one unit with all its inputs and outputs.
      {"IF (A.GT.0.) THEN\n B=1.\nELSE\n B=2.\nENDIF\nA=1.\nC=B",
       {"A=1.", "IF(A.GT.0.)THEN", "C=B"}},
      {"IF (A.GT.0.) B=1.\nA=1.", {"A=1.", "IF(A.GT.0.)B=1."}},
      // Data-card names are known before the section starts.
      {"PARAM K=2.\nY=K*X\nX=K", {"X=K", "Y=K*X"}},
  };
  for (const OrderCase& c : cases) {
    SCOPED_TRACE(c.listing);
    auto in = Load(c.listing);
    EXPECT_TRUE(in->diagnostics().all().empty()) << in->RenderDiagnostics();
    EXPECT_EQ(Sections(*in, Phase::Derivative), std::vector<std::vector<std::string>>{c.expected});
  }
}

// INTGRL outputs are known at the start of a section: the integrator waits
// for its derivative input, but nothing waits for the integrator.
TEST(Sort, IntegratorOutputsBreakCycles) {
  const OrderCase cases[] = {
      {"X=INTGRL(0.,V)\nV=-X", {"V=-X", "X=INTGRL(0.,V)"}},
      {"V=-X\nX=INTGRL(0.,V)", {"V=-X", "X=INTGRL(0.,V)"}},
      {"PARAM K=4.\nX=INTGRL(1.,V)\nV=INTGRL(0.,A)\nA=-K*X",
       {"X=INTGRL(1.,V)", "A=-K*X", "V=INTGRL(0.,A)"}},
      // PDV82: TWT uses integrator outputs before the INTGRL statements.
      {"TWT=WSH+WRT\nWSH=INTGRL(0.,GSH)\nWRT=INTGRL(0.,GRT)\nGSH=0.7*GTW\nGRT=0.3*GTW\nGTW=1.",
       {"TWT=WSH+WRT", "GTW=1.", "GSH=0.7*GTW", "WSH=INTGRL(0.,GSH)", "GRT=0.3*GTW",
        "WRT=INTGRL(0.,GRT)"}},
      {"A=B+1.\nB=INTGRL(0.,A)", {"A=B+1.", "B=INTGRL(0.,A)"}},
  };
  for (const OrderCase& c : cases) {
    SCOPED_TRACE(c.listing);
    auto in = Load(c.listing);
    EXPECT_TRUE(AllOf(*in, DiagCode::AlgebraicLoop).empty());
    EXPECT_EQ(Sections(*in, Phase::Derivative), std::vector<std::vector<std::string>>{c.expected});
  }
}

// NOSORT splits a segment into sections sorted apart; nothing moves across.
TEST(Sort, NosortBlocksAreNeverCrossed) {
  auto in = Load("B=A+1.\nNOSORT\nY=X\nX=1.\nSORT\nA=3.\nD=C\nC=2.\n");
  EXPECT_EQ(Sections(*in, Phase::Derivative),
            (std::vector<std::vector<std::string>>{{"B=A+1."}, {"Y=X", "X=1."}, {"A=3.", "C=2.", "D=C"}}));
  EXPECT_EQ(SortedFlags(*in, Phase::Derivative), (std::vector<bool>{true, false, true}));
  // The NOSORT block is one unit for the sort.
  EXPECT_EQ(in->model().phase(Phase::Derivative)[1].units.size(), 1u);
}

// CSMP III sorts INITIAL and DYNAMIC; DSL/VS sorts only DERIVATIVE and runs
// INITIAL and DYNAMIC in written order.
TEST(Sort, WhichSegmentsAreSorted) {
  auto csmp = Load("INITIAL\nB=A\nA=1.\nDYNAMIC\nD=C\nC=B\nTERMINAL\nF=E\nE=D\n");
  EXPECT_EQ(Sections(*csmp, Phase::Initial), (std::vector<std::vector<std::string>>{{"A=1.", "B=A"}}));
  EXPECT_EQ(Sections(*csmp, Phase::Derivative),
            (std::vector<std::vector<std::string>>{{"C=B", "D=C"}}));
  EXPECT_EQ(Sections(*csmp, Phase::Terminal), (std::vector<std::vector<std::string>>{{"F=E", "E=D"}}));
  EXPECT_EQ(SortedFlags(*csmp, Phase::Terminal), std::vector<bool>{false});

  auto dsl = Load(
      "INITIAL\nB=A\nA=1.\nDYNAMIC\nD=C\nC=1.\nDERIVATIVE\nY=Z*X\nX=INTGRL(0.,Z)\nZ=D\n");
  EXPECT_EQ(Sections(*dsl, Phase::Initial), (std::vector<std::vector<std::string>>{{"B=A", "A=1."}}));
  EXPECT_EQ(Sections(*dsl, Phase::StepStart),
            (std::vector<std::vector<std::string>>{{"D=C", "C=1."}}));
  EXPECT_EQ(Sections(*dsl, Phase::Derivative),
            (std::vector<std::vector<std::string>>{{"Z=D", "Y=Z*X", "X=INTGRL(0.,Z)"}}));
}

// ---- Algebraic loops (message 136) -------------------------------------------

TEST(Sort, AlgebraicLoopNamesTheCycle) {
  auto in = Load("A=B+1.\nB=C*2.\nC=A-3.\n", /*expect_ok=*/false);
  std::vector<const lang::Diagnostic*> loops = AllOf(*in, DiagCode::AlgebraicLoop);
  ASSERT_EQ(loops.size(), 1u) << in->RenderDiagnostics();
  const lang::Diagnostic& d = *loops[0];
  EXPECT_EQ(d.severity, lang::Severity::Error);
  EXPECT_EQ(d.span.loc.line, 1u);
  EXPECT_EQ(d.span.loc.col, 1u);
  // A reads B, B reads C, C reads A.
  ExpectCycle(Chain(d.message), {{"A", "B"}, {"B", "C"}, {"C", "A"}});
  // One note per statement in the loop.
  std::set<std::uint32_t> lines;
  for (const lang::DiagNote& n : d.notes) lines.insert(n.span.loc.line);
  EXPECT_EQ(d.notes.size(), 3u);
  EXPECT_EQ(lines, (std::set<std::uint32_t>{1, 2, 3}));
}

TEST(Sort, AlgebraicLoopLeavesOutStatementsNotInIt) {
  auto in = Load("D=1.\nA=B+D\nB=A\nE=A\n", /*expect_ok=*/false);
  std::vector<const lang::Diagnostic*> loops = AllOf(*in, DiagCode::AlgebraicLoop);
  ASSERT_EQ(loops.size(), 1u) << in->RenderDiagnostics();
  ExpectCycle(Chain(loops[0]->message), {{"A", "B"}, {"B", "A"}});
  std::set<std::uint32_t> lines;
  for (const lang::DiagNote& n : loops[0]->notes) lines.insert(n.span.loc.line);
  EXPECT_EQ(lines, (std::set<std::uint32_t>{2, 3}));
}

TEST(Sort, AlgebraicLoopThroughABlockIf) {
  auto in = Load("IF (B.GT.0.) THEN\n A=1.\nELSE\n A=2.\nENDIF\nB=A\n", /*expect_ok=*/false);
  std::vector<const lang::Diagnostic*> loops = AllOf(*in, DiagCode::AlgebraicLoop);
  ASSERT_EQ(loops.size(), 1u) << in->RenderDiagnostics();
  ExpectCycle(Chain(loops[0]->message), {{"A", "B"}, {"B", "A"}});
  EXPECT_EQ(loops[0]->notes.size(), 2u);
}

// Every loop is reported, not only the first.
TEST(Sort, EveryAlgebraicLoopIsReported) {
  struct Case {
    const char* listing;
    std::vector<std::uint32_t> lines;  // where each loop is reported
  };
  const Case cases[] = {
      {"A=B\nB=A\nC=D\nD=C\n", {1, 3}},
      {"A=B\nB=A\nNOSORT\nX=1.\nSORT\nC=D\nD=C\n", {1, 6}},
      {"INITIAL\nP=Q\nQ=P\nDYNAMIC\nA=B\nB=A\n", {2, 5}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.listing);
    auto in = Load(c.listing, /*expect_ok=*/false);
    std::vector<std::uint32_t> lines;
    for (const lang::Diagnostic* d : AllOf(*in, DiagCode::AlgebraicLoop)) {
      lines.push_back(d->span.loc.line);
      EXPECT_EQ(Chain(d->message).size(), 3u) << d->message;
    }
    EXPECT_EQ(lines, c.lines);
  }
}

// ---- A name set twice (message 129) ------------------------------------------

TEST(Sort, NameSetTwiceIsAWarningAndKeepsWrittenOrder) {
  auto in = Load("X=1.\nY=X\nX=2.\n");
  std::vector<const lang::Diagnostic*> dups = AllOf(*in, DiagCode::DuplicateOutput);
  ASSERT_EQ(dups.size(), 1u) << in->RenderDiagnostics();
  EXPECT_EQ(dups[0]->severity, lang::Severity::Warning);
  EXPECT_EQ(dups[0]->span.loc.line, 3u);
  EXPECT_EQ(dups[0]->span.loc.col, 1u);
  ASSERT_EQ(dups[0]->notes.size(), 1u);
  EXPECT_EQ(dups[0]->notes[0].span.loc.line, 1u);
  // Both definitions in written order, and the reader after both.
  EXPECT_EQ(Sections(*in, Phase::Derivative),
            (std::vector<std::vector<std::string>>{{"X=1.", "X=2.", "Y=X"}}));
}

// Two names each set twice: a warning for each second definition, in the
// order of the names' first appearance (X before Z), and every pair of
// definitions in written order before their reader. Kahn's algorithm by
// hand: X=1. and Z=1. are ready; X=1. first frees X=2.; then Z=1. frees
// Z=2., which comes before X=2. (written earlier); Y last.
TEST(Sort, TwoNamesSetTwiceWarnInTheOrderOfTheNames) {
  auto in = Load("X=1.\nZ=1.\nY=X+Z\nZ=2.\nX=2.\n");
  std::vector<const lang::Diagnostic*> dups = AllOf(*in, DiagCode::DuplicateOutput);
  ASSERT_EQ(dups.size(), 2u) << in->RenderDiagnostics();
  EXPECT_EQ(dups[0]->span.loc.line, 5u);
  EXPECT_EQ(dups[1]->span.loc.line, 4u);
  EXPECT_EQ(Sections(*in, Phase::Derivative),
            (std::vector<std::vector<std::string>>{{"X=1.", "Z=1.", "Z=2.", "X=2.", "Y=X+Z"}}));
}

}  // namespace
}  // namespace intgrl
