// Unit tests for the checker's diagnostics (lang/sema.*) and for diagnostic
// rendering (lang/diagnostic.*), driven through Interpreter::LoadString.
//
// Covers message 130 (undefined names are zero, a warning at the first use,
// and the model still loads), PI being predefined, misplaced and misused
// functional blocks, argument counts, unknown functions, assigning system
// variables, GO TO targets and statement numbers, procedural statements in a
// sorted section, message 115 (`X = X + 1` in a sorted section), the stable
// code names, the sink's de-duplication, and the rendered form:
// `file:line:col: error[E1002]: message`, the source line and a caret.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/paths.h"
#include "runtime/api/interpreter.h"
#include "tests/support/test_listings.h"

namespace intgrl {
namespace {

using lang::DiagCode;
using lang::Severity;

std::unique_ptr<Interpreter> Load(const std::string& text, Options options = {}) {
  auto in = std::make_unique<Interpreter>(std::move(options));
  in->LoadString("model.csmp", testing::WithEndCard(text));
  return in;
}

bool Loads(const std::string& text) {
  Interpreter in;
  bool ok = in.LoadString("model.csmp", testing::WithEndCard(text));
  EXPECT_TRUE(ok) << in.RenderDiagnostics();
  return ok;
}

const lang::Diagnostic* FirstOf(const Interpreter& in, DiagCode code) {
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == code) return &d;
  }
  return nullptr;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

struct CheckCase {
  const char* listing;
  DiagCode code;
  Severity severity;
  std::uint32_t line, col;
};

void ExpectDiagnostic(const CheckCase& c, Options options = {}) {
  SCOPED_TRACE(c.listing);
  Interpreter in(std::move(options));
  bool ok = in.LoadString("model.csmp", c.listing);
  const lang::Diagnostic* d = FirstOf(in, c.code);
  ASSERT_NE(d, nullptr) << "expected " << lang::DiagCodeName(c.code) << ", got:\n"
                        << in.RenderDiagnostics();
  EXPECT_EQ(d->severity, c.severity);
  EXPECT_EQ(d->span.loc.line, c.line) << in.RenderDiagnostics();
  EXPECT_EQ(d->span.loc.col, c.col) << in.RenderDiagnostics();
  // Warnings alone never stop a model from loading; errors always do.
  EXPECT_EQ(ok, !in.diagnostics().has_errors()) << in.RenderDiagnostics();
  if (c.severity == Severity::Error) {
    EXPECT_FALSE(ok);
  }
}

// ---- Message 130: undefined names -------------------------------------------

TEST(Sema, UndefinedNameIsAWarningAtItsFirstUse) {
  const CheckCase cases[] = {
      {"Y = A + 1.\n", DiagCode::UndefinedName, Severity::Warning, 1, 5},
      {"X = 1.\n  Y = X*RATE\n", DiagCode::UndefinedName, Severity::Warning, 2, 9},
      {"X = 1.\nPRINT X, Z\n", DiagCode::UndefinedName, Severity::Warning, 2, 10},
      {"X = INTGRL(0., V)\n", DiagCode::UndefinedName, Severity::Warning, 1, 16},
  };
  for (const CheckCase& c : cases) ExpectDiagnostic(c);

  // Each name once, at its first use; the model loads and can be inspected.
  auto in = Load("Y = B\nZ = A + B + A\n");
  std::set<std::pair<std::uint32_t, std::uint32_t>> where;
  for (const lang::Diagnostic& d : in->diagnostics().all()) {
    EXPECT_EQ(d.code, DiagCode::UndefinedName);
    where.emplace(d.span.loc.line, d.span.loc.col);
  }
  EXPECT_EQ(in->diagnostics().all().size(), 2u) << in->RenderDiagnostics();
  EXPECT_EQ(where, (std::set<std::pair<std::uint32_t, std::uint32_t>>{{1, 5}, {2, 5}}));
  EXPECT_FALSE(in->diagnostics().has_errors());
  EXPECT_GE(in->model().find("A"), 0);
}

TEST(Sema, NamesThatNeedNoDefinition) {
  const char* listings[] = {
      "Y = 2.*PI*TIME\n",                          // PI is predefined, TIME a system name
      "Y = DELT + FINTIM\n",
      "PARAM K=1.\nY = K\n",                       // data-card names are defined
      "INCON Y0=1.\nY = INTGRL(Y0, -Y)\n",
      "Y = X\nX = 1.\n",                           // set later in the section
      "TITLE T\nY = 1.\nPRINT Y\nTIMER FINTIM=1.\nEND\nSTOP\n",
  };
  for (const char* listing : listings) {
    SCOPED_TRACE(listing);
    auto in = Load(listing);
    EXPECT_TRUE(in->diagnostics().all().empty()) << in->RenderDiagnostics();
  }
}

// ---- Functions and functional blocks ------------------------------------------

TEST(Sema, FunctionsAndBlocks) {
  const CheckCase cases[] = {
      // INTGRL must be the whole right-hand side.
      {"Y = 1. + INTGRL(0., Y)", DiagCode::BlockInExpression, Severity::Error, 1, 10},
      {"Y = SIN(INTGRL(0., 1.))", DiagCode::BlockInExpression, Severity::Error, 1, 9},
      // INTGRL only where the derivatives are evaluated.
      {"INITIAL\n  X = INTGRL(0., 1.)\nDYNAMIC\nY = 1.", DiagCode::BlockMisplaced, Severity::Error,
       2, 7},
      {"Y = 1.\nTERMINAL\n X = INTGRL(0., 1.)", DiagCode::BlockMisplaced, Severity::Error, 3, 6},
      {"DYNAMIC\n X = INTGRL(0., 1.)\nDERIVATIVE\n Y = INTGRL(0., X)", DiagCode::BlockMisplaced,
       Severity::Error, 2, 6},
      {"PARAM A=1.\nIF (A.GT.0.) X = INTGRL(0., 1.)", DiagCode::BlockMisplaced, Severity::Error, 2,
       18},
      // One integrator output, one statement.
      {"X = INTGRL(0., 1.)\nX = INTGRL(1., 2.)", DiagCode::StateRedefined, Severity::Error, 2, 1},
      {"X = INTGRL(0., 1.)\nX = 2.", DiagCode::StateRedefined, Severity::Error, 2, 1},
      {"X = 2.\nX = INTGRL(0., 1.)", DiagCode::StateRedefined, Severity::Error, 1, 1},
      // Argument counts.
      {"Y = SQRT(1., 2.)", DiagCode::ArgumentCount, Severity::Error, 1, 5},
      {"Y = AMAX1(1.)", DiagCode::ArgumentCount, Severity::Error, 1, 5},
      {"Y = 1. + SIN()", DiagCode::ArgumentCount, Severity::Error, 1, 10},
      {"X = INTGRL(0.)", DiagCode::ArgumentCount, Severity::Error, 1, 5},
      {"X = INTGRL(0., 1., 2.)", DiagCode::ArrayUse, Severity::Error, 1, 16},
      // Unknown functions.
      {"Y = FOO(1.)", DiagCode::UnknownFunction, Severity::Error, 1, 5},
      {"Y = 1. + ...\n   BAR(1.)", DiagCode::UnknownFunction, Severity::Error, 2, 4},
  };
  for (const CheckCase& c : cases) ExpectDiagnostic(c);
  EXPECT_TRUE(Loads("Y = AMAX1(1., 2., 3., 4., 5.)\nZ = AMIN1(Y, 2.)\nW = ATAN2(Y, Z)\n"));
}

// ---- Assignments and statements ----------------------------------------------

TEST(Sema, AssignmentsAndProceduralStatements) {
  const CheckCase cases[] = {
      // System variables cannot be assigned.
      {"TIME = 1.", DiagCode::MisplacedStatement, Severity::Error, 1, 1},
      {"Y = 1.\n  DELT = 0.1", DiagCode::MisplacedStatement, Severity::Error, 2, 3},
      {"PARAM TIME=1.\nY = TIME", DiagCode::MisplacedStatement, Severity::Error, 1, 7},
      // GO TO targets must exist in the same procedural section.
      {"NOSORT\nGO TO 20\n10 CONTINUE", DiagCode::BadLabel, Severity::Error, 2, 1},
      {"NOSORT\nIF (TIME.GT.1.) GO TO 30\n10 CONTINUE", DiagCode::BadLabel, Severity::Error, 2,
       17},
      {"NOSORT\n10 CONTINUE\nNOSORT\nGO TO 10", DiagCode::BadLabel, Severity::Error, 4, 1},
      {"NOSORT\n10 CONTINUE\n   10 CONTINUE", DiagCode::DuplicateLabel, Severity::Error, 3, 7},
      // GO TO and statement numbers belong in NOSORT.
      {"X = 1.\nGO TO 10\n10 CONTINUE", DiagCode::ProceduralInSorted, Severity::Error, 2, 1},
      {"IF (TIME.GT.1.) GO TO 10\nY = 1.", DiagCode::ProceduralInSorted, Severity::Error, 1, 1},
      {"10 Y = 1.", DiagCode::ProceduralInSorted, Severity::Error, 1, 4},
      // Message 115: set and read by one statement of a sorted section; at
      // the input that is also the output.
      {"X = X + 1.", DiagCode::InputSameAsOutput, Severity::Error, 1, 5},
      {"Y = 1.\n  X = 2.*X + Y", DiagCode::InputSameAsOutput, Severity::Error, 2, 10},
      {"IF (B.GT.0.) B = 0.", DiagCode::InputSameAsOutput, Severity::Error, 1, 5},
  };
  for (const CheckCase& c : cases) ExpectDiagnostic(c);
}

TEST(Sema, ProceduralCodeIsFineOutsideSortedSections) {
  const char* listings[] = {
      "NOSORT\nX = X + 1.\n",
      "NOSORT\n IF (TIME.GT.1.) GO TO 10\n X = X + 1.\n10 CONTINUE\n",
      "NOSORT\n GO TO 20\n10 X = 1.\n20 CONTINUE\n",
      // DSL/VS runs DYNAMIC in written order; only DERIVATIVE is sorted.
      "DYNAMIC\n X = X + 1.\nDERIVATIVE\n Y = INTGRL(0., X)\n",
      // INITIAL may set an integrator output (its starting value).
      "INITIAL\n X = 1.\nDYNAMIC\nDERIVATIVE\n X = INTGRL(0., V)\n V = -X\n",
      "Y = 1.\nTERMINAL\n Z = Z + Y\n",
  };
  for (const char* listing : listings) {
    SCOPED_TRACE(listing);
    auto in = Load(listing);
    EXPECT_FALSE(in->diagnostics().has_errors()) << in->RenderDiagnostics();
  }
}

TEST(Sema, DerivativeIsRefusedWhenCsmp3IsAskedFor) {
  Options options;
  options.dialect = lang::Dialect::Csmp3;
  ExpectDiagnostic({"DYNAMIC\nDERIVATIVE\n Y = INTGRL(0., 1.)\n", DiagCode::MisplacedStatement,
                    Severity::Error, 2, 1},
                   options);
}

// The transcribed thesis listings are the project's acceptance decks.
TEST(Sema, ThesisListingsLoadWithoutErrors) {
  const char* files[] = {"appendix_a_pd_sine", "appendix_a_pd_step", "appendix_a_pid_sine",
                         "appendix_a_pid_step", "appendix_b_sine",   "appendix_b_step"};
  for (const char* name : files) {
    SCOPED_TRACE(name);
    Interpreter in;
    EXPECT_TRUE(in.LoadFile(fmt::format("{}/examples/thesis/{}.csmp", intgrl::test::SourceDir(), name)))
        << in.RenderDiagnostics();
    EXPECT_TRUE(in.listing().has_derivative);
  }
}

// ---- Codes and the sink --------------------------------------------------------

TEST(Diagnostics, CodeNamesAreStable) {
  struct Case {
    DiagCode code;
    const char* name;
  };
  const Case cases[] = {
      {DiagCode::OutOfSequence, "E0102"},      {DiagCode::IllegalCharacter, "E0111"},
      {DiagCode::InputSameAsOutput, "E0115"},  {DiagCode::DuplicateOutput, "W0129"},
      {DiagCode::UndefinedName, "W0130"},      {DiagCode::AlgebraicLoop, "E0136"},
      {DiagCode::UnknownStatement, "E1001"},   {DiagCode::Syntax, "E1002"},
      {DiagCode::UnbalancedIf, "E1006"},       {DiagCode::Unsupported, "E1009"},
  };
  for (const Case& c : cases) EXPECT_EQ(lang::DiagCodeName(c.code), c.name);
}

TEST(Diagnostics, SinkCountsErrorsAndKeepsAWarningOnce) {
  lang::DiagnosticSink sink;
  lang::SourceSpan here{{1, 2, 3}, 1};
  sink.report(DiagCode::UndefinedName, here, "X is zero");
  sink.report(DiagCode::UndefinedName, here, "X is zero");
  sink.report(DiagCode::UndefinedName, lang::SourceSpan{{1, 2, 9}, 1}, "X is zero");
  EXPECT_EQ(sink.all().size(), 2u);
  EXPECT_FALSE(sink.has_errors());
  sink.report(DiagCode::Syntax, here, "bad");
  sink.report(DiagCode::Syntax, here, "bad");
  EXPECT_EQ(sink.error_count(), 2u);
  EXPECT_EQ(sink.all().size(), 4u);
  // A severity can be given instead of the catalogue's.
  sink.report(Severity::Warning, DiagCode::MisplacedStatement, here, "ignored");
  EXPECT_EQ(sink.all().back().severity, Severity::Warning);
  EXPECT_EQ(sink.error_count(), 2u);
}

// ---- Rendering ---------------------------------------------------------------

// The column of the caret in a rendered caret line ("      | ...^~~").
std::size_t CaretColumn(const std::string& caret_line) {
  const std::string gutter = "      | ";
  EXPECT_EQ(caret_line.substr(0, gutter.size()), gutter);
  return caret_line.find('^') - gutter.size() + 1;
}

TEST(Render, HeaderSourceLineAndCaret) {
  auto in = Load("X = 1.\nY = A + * B\n");
  ASSERT_EQ(in->diagnostics().all().size(), 1u) << in->RenderDiagnostics();
  const lang::Diagnostic& d = in->diagnostics().all()[0];
  std::vector<std::string> lines = Lines(lang::Render(d, in->sources()));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("model.csmp:2:9: error[E1002]: ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1], "    2 | Y = A + * B");
  EXPECT_EQ(CaretColumn(lines[2]), 9u);
  EXPECT_EQ(lines[2], "      |         ^");
  // RenderDiagnostics is every diagnostic rendered the same way.
  EXPECT_EQ(in->RenderDiagnostics(), lang::Render(d, in->sources()));
}

TEST(Render, CaretPositionAndWidth) {
  struct Case {
    const char* listing;
    const char* header;     // the start of the first line
    const char* caret;      // the caret line
  };
  const Case cases[] = {
      {"Y = ALPHA\n", "model.csmp:1:5: warning[W0130]: ", "      |     ^~~~~"},
      {"Y = FOO(1.)\n", "model.csmp:1:5: error[E1003]: ", "      |     ^~~"},
      {"      ELSE\n", "model.csmp:1:7: error[E1006]: ", "      |       ^~~~"},
      // The caret keeps the tabs of the source line, so it lines up.
      {"\tY = A + * B\n", "model.csmp:1:10: error[E1002]: ", "      | \t        ^"},
      // An error on a continuation card shows that card.
      {"Y = A + ...\n   * (B\n", "model.csmp:2:4: error[E1002]: ", "      |    ^"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.listing);
    auto in = Load(c.listing);
    ASSERT_FALSE(in->diagnostics().all().empty());
    std::vector<std::string> lines = Lines(lang::Render(in->diagnostics().all()[0], in->sources()));
    ASSERT_GE(lines.size(), 3u);
    EXPECT_EQ(lines[0].rfind(c.header, 0), 0u) << lines[0];
    EXPECT_EQ(lines[2], c.caret);
  }
}

TEST(Render, NotesFollowWithTheirOwnSourceLines) {
  auto in = Load("A=B+1.\nB=A\n");
  const lang::Diagnostic* loop = FirstOf(*in, DiagCode::AlgebraicLoop);
  ASSERT_NE(loop, nullptr) << in->RenderDiagnostics();
  std::vector<std::string> lines = Lines(lang::Render(*loop, in->sources()));
  // The diagnostic, then each note: a header, the source line, a caret.
  ASSERT_EQ(lines.size(), 3u * (1 + loop->notes.size()));
  EXPECT_EQ(lines[0].rfind("model.csmp:1:1: error[E0136]: ", 0), 0u) << lines[0];
  std::set<std::string> note_headers, note_sources;
  for (std::size_t k = 3; k < lines.size(); k += 3) {
    note_headers.insert(lines[k].substr(0, lines[k].find(": note: ") + 8));
    note_sources.insert(lines[k + 1]);
    EXPECT_EQ(CaretColumn(lines[k + 2]), 1u);
  }
  EXPECT_EQ(note_headers, (std::set<std::string>{"model.csmp:1:1: note: ", "model.csmp:2:1: note: "}));
  EXPECT_EQ(note_sources, (std::set<std::string>{"    1 | A=B+1.", "    2 | B=A"}));
}

TEST(Render, WithoutALocation) {
  lang::SourceManager sources;
  lang::Diagnostic d{Severity::Error, DiagCode::UnknownOverride, {}, "--set Q: no such name", {}};
  EXPECT_EQ(lang::Render(d, sources), "intgrl: error[E1013]: --set Q: no such name\n");
}

}  // namespace
}  // namespace intgrl
