// Unit tests for the parser (lang/parser.*, expr_parser, statement_parser,
// control_cards): cards -> Listing.
//
// Covers expression precedence and associativity (FORTRAN rules, checked as
// fully parenthesised dumps of the AST), number values, source spans, the
// statements (assignment, logical IF, block IF / ELSE IF / ELSE / ENDIF, GO
// TO, labelled CONTINUE, statement numbers), the segment and section cards,
// every data and control card (TITLE, CONST/CONSTANT/PARAM/PARAMETER/INCON,
// TIMER/CONTRL, METHOD, PRINT/SAVE/OUTPUT, GRAPH, LABEL), END and the runs
// after it, STOP, and the parse errors by code and line:col.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/parser.h"
#include "lang/source.h"
#include "tests/support/test_listings.h"

namespace intgrl::lang {
namespace {

// ---- Helpers ---------------------------------------------------------------

struct Parsed {
  SourceManager sources;
  DiagnosticSink diags;
  Listing listing;
};

std::unique_ptr<Parsed> ParseText(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  std::uint32_t id = p->sources.add("t.csmp", testing::WithEndCard(text));
  p->listing = Parse(*p->sources.file(id), ParseOptions{}, p->diags);
  return p;
}

// "E1002@3:7 W0130@1:5": every diagnostic, for failure messages.
std::string Summary(const DiagnosticSink& diags) {
  std::string out;
  for (const Diagnostic& d : diags.all()) {
    out += fmt::format("{}{}@{}:{} ({})", out.empty() ? "" : " ", DiagCodeName(d.code),
                       d.span.loc.line, d.span.loc.col, d.message);
  }
  return out;
}

const Diagnostic* FirstOf(const DiagnosticSink& diags, DiagCode code) {
  for (const Diagnostic& d : diags.all()) {
    if (d.code == code) return &d;
  }
  return nullptr;
}

const char* OpText(TokenKind op) {
  switch (op) {
    case TokenKind::Plus: return "+";
    case TokenKind::Minus: return "-";
    case TokenKind::Star: return "*";
    case TokenKind::Slash: return "/";
    case TokenKind::Power: return "**";
    case TokenKind::Lt: return ".LT.";
    case TokenKind::Le: return ".LE.";
    case TokenKind::Eq: return ".EQ.";
    case TokenKind::Ne: return ".NE.";
    case TokenKind::Gt: return ".GT.";
    case TokenKind::Ge: return ".GE.";
    case TokenKind::And: return ".AND.";
    case TokenKind::Or: return ".OR.";
    case TokenKind::Not: return ".NOT.";
    default: return "?";
  }
}

// Fully parenthesised: (A ** (B ** C)), (- X), SQRT(X).
std::string DumpExpr(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Number: return fmt::format("{}", e.number);
    case ExprKind::Logical: return e.number != 0.0 ? ".TRUE." : ".FALSE.";
    case ExprKind::Name: return e.name;
    case ExprKind::Call: {
      std::vector<std::string> args;
      for (const ExprPtr& a : e.args) args.push_back(DumpExpr(*a));
      return fmt::format("{}({})", e.name, fmt::join(args, ","));
    }
    case ExprKind::Unary: return fmt::format("({} {})", OpText(e.op), DumpExpr(*e.args[0]));
    case ExprKind::Binary:
      return fmt::format("({} {} {})", DumpExpr(*e.args[0]), OpText(e.op), DumpExpr(*e.args[1]));
    default: return "?";
  }
}

std::string DumpBody(const std::vector<StmtPtr>& body);

std::string DumpStmt(const Stmt& s) {
  std::string out = s.label != 0 ? fmt::format("{}: ", s.label) : "";
  switch (s.kind) {
    case StmtKind::Assign: {
      std::vector<std::string> names;
      for (const Target& t : s.targets) names.push_back(t.name);
      return out + fmt::format("{}={}", fmt::join(names, ","), DumpExpr(*s.value));
    }
    case StmtKind::LogicalIf:
      return out + fmt::format("IF {} {}", DumpExpr(*s.condition), DumpBody(s.body));
    case StmtKind::BlockIf:
      for (std::size_t i = 0; i < s.branches.size(); ++i) {
        const IfBranch& b = s.branches[i];
        if (i > 0) out += " ELSE ";
        if (b.condition) out += fmt::format("IF {} THEN ", DumpExpr(*b.condition));
        out += fmt::format("{{{}}}", DumpBody(b.body));
      }
      return out + " ENDIF";
    case StmtKind::Goto: return out + fmt::format("GOTO {}", s.goto_target);
    case StmtKind::Continue: return out + "CONTINUE";
    default: return out + "?";
  }
}

std::string DumpBody(const std::vector<StmtPtr>& body) {
  std::vector<std::string> statements;
  for (const StmtPtr& s : body) statements.push_back(DumpStmt(*s));
  return fmt::format("{}", fmt::join(statements, "; "));
}

// Every statement of a segment, across its sections.
std::string DumpSegment(const Listing& listing, SegmentKind kind = SegmentKind::Dynamic) {
  std::vector<std::string> bodies;
  for (const Section& section : listing.segment(kind).sections) {
    if (!section.statements.empty()) bodies.push_back(DumpBody(section.statements));
  }
  return fmt::format("{}", fmt::join(bodies, "; "));
}

// The one statement of a one-statement listing.
const Stmt* OnlyStatement(const Listing& listing) {
  const Segment& seg = listing.segment(SegmentKind::Dynamic);
  if (seg.sections.size() != 1 || seg.sections[0].statements.size() != 1) return nullptr;
  return seg.sections[0].statements[0].get();
}

struct ErrorCase {
  const char* input;
  DiagCode code;
  std::uint32_t line, col;
};

void ExpectError(const ErrorCase& c) {
  SCOPED_TRACE(c.input);
  auto p = ParseText(c.input);
  const Diagnostic* d = FirstOf(p->diags, c.code);
  ASSERT_NE(d, nullptr) << "expected " << DiagCodeName(c.code) << ", got: " << Summary(p->diags);
  EXPECT_EQ(d->span.loc.line, c.line) << Summary(p->diags);
  EXPECT_EQ(d->span.loc.col, c.col) << Summary(p->diags);
  EXPECT_TRUE(p->diags.has_errors());
}

// ---- Expressions -----------------------------------------------------------

struct ExprCase {
  const char* rhs;
  const char* expected;
};

void ExpectExpressions(const std::vector<ExprCase>& cases) {
  for (const ExprCase& c : cases) {
    SCOPED_TRACE(c.rhs);
    auto p = ParseText(std::string("Y = ") + c.rhs + "\n");
    ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
    const Stmt* s = OnlyStatement(p->listing);
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->kind, StmtKind::Assign);
    EXPECT_EQ(DumpExpr(*s->value), c.expected);
  }
}

TEST(ExprParser, ArithmeticPrecedenceAndAssociativity) {
  ExpectExpressions({
      {"A**B**C", "(A ** (B ** C))"},  // ** is right-associative
      {"-A**2", "(- (A ** 2))"},       // ** binds tighter than unary minus
      {"A-B-C", "((A - B) - C)"},
      {"A/B*C", "((A / B) * C)"},
      {"A/B/C", "((A / B) / C)"},
      {"A+B*C", "(A + (B * C))"},
      {"(A+B)*C", "((A + B) * C)"},
      {"-A*B", "(- (A * B))"},
      {"+A", "(+ A)"},
      {"A*-B", "(A * (- B))"},  // accepted, though standard FORTRAN refuses it
      {"A/-B", "(A / (- B))"},
      {"A**-B", "(A ** (- B))"},
      {"2.*A**2/B", "((2 * (A ** 2)) / B)"},
      {"A-B**C*D", "(A - ((B ** C) * D))"},
      {"((A))", "A"},
      {"SQRT(X**2+Y**2)", "SQRT(((X ** 2) + (Y ** 2)))"},
      {"AMAX1(A,B+1.,-C)", "AMAX1(A,(B + 1),(- C))"},
      {"F(G(X))", "F(G(X))"},
  });
}

TEST(ExprParser, RelationalAndLogicalPrecedence) {
  ExpectExpressions({
      {"A+B.GT.C*D", "((A + B) .GT. (C * D))"},  // relations are looser than arithmetic
      {"1.LT.2", "(1 .LT. 2)"},
      {"A.LT.B.AND.C.GE.D", "((A .LT. B) .AND. (C .GE. D))"},
      {"A.OR.B.AND.C", "(A .OR. (B .AND. C))"},      // .AND. binds tighter than .OR.
      {"A.AND.B.OR.C.AND.D", "((A .AND. B) .OR. (C .AND. D))"},
      {".NOT.A.AND.B", "((.NOT. A) .AND. B)"},       // .NOT. binds tighter than .AND.
      {".NOT.A.EQ.B", "(.NOT. (A .EQ. B))"},         // ...but looser than relations
      {".NOT..NOT.A", "(.NOT. (.NOT. A))"},
      {"A.OR.B.OR.C", "((A .OR. B) .OR. C)"},
      {"X.EQ..TRUE..OR..FALSE.", "((X .EQ. .TRUE.) .OR. .FALSE.)"},
      {"(ABS(F)).LT.MU", "(ABS(F) .LT. MU)"},
      {"TIME.GT.(4.0*TAU1)", "(TIME .GT. (4 * TAU1))"},
  });
}

TEST(ExprParser, NumberValues) {
  struct Case {
    const char* rhs;
    double value;
    bool is_integer;
  };
  const Case cases[] = {
      {"10.", 10.0, false},       {".5", 0.5, false},       {"0.05", 0.05, false},
      {"1.E-3", 1.0e-3, false},   {"1.5E+06", 1.5e6, false}, {"2D0", 2.0, false},
      {"2.5D-1", 0.25, false},    {"1.E5", 1.0e5, false},   {"1000", 1000.0, true},
      {"5", 5.0, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.rhs);
    auto p = ParseText(std::string("Y = ") + c.rhs);
    const Stmt* s = OnlyStatement(p->listing);
    ASSERT_NE(s, nullptr) << Summary(p->diags);
    ASSERT_EQ(s->value->kind, ExprKind::Number);
    EXPECT_DOUBLE_EQ(s->value->number, c.value);
    EXPECT_EQ(s->value->is_integer, c.is_integer);
  }
}

TEST(ExprParser, BlanksDoNotChangeTheTree) {
  auto spaced = ParseText("X = A + B * C\n");
  auto tight = ParseText("X=A+B*C\n");
  const Stmt* a = OnlyStatement(spaced->listing);
  const Stmt* b = OnlyStatement(tight->listing);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(DumpStmt(*a), DumpStmt(*b));
  EXPECT_EQ(a->text, "X=A+B*C");
  EXPECT_EQ(a->text, b->text);
}

TEST(ExprParser, SpansPointAtTheSource) {
  auto p = ParseText("      Y = ALPHA + ...\n      BETA\n");
  const Stmt* s = OnlyStatement(p->listing);
  ASSERT_NE(s, nullptr) << Summary(p->diags);
  EXPECT_EQ(s->span.loc.line, 1u);
  EXPECT_EQ(s->span.loc.col, 7u);
  ASSERT_EQ(s->targets.size(), 1u);
  EXPECT_EQ(s->targets[0].span.loc.col, 7u);
  const Expr& sum = *s->value;
  ASSERT_EQ(sum.kind, ExprKind::Binary);
  EXPECT_EQ(sum.args[0]->span.loc.line, 1u);
  EXPECT_EQ(sum.args[0]->span.loc.col, 11u);
  EXPECT_EQ(sum.args[0]->span.length, 5u);
  // A token on the continuation card reports that card's line and column.
  EXPECT_EQ(sum.args[1]->span.loc.line, 2u);
  EXPECT_EQ(sum.args[1]->span.loc.col, 7u);
  EXPECT_EQ(sum.args[1]->span.length, 4u);
}

TEST(ExprParser, Errors) {
  const ErrorCase cases[] = {
      {"Y = A + * B", DiagCode::Syntax, 1, 9},
      {"Y = A +", DiagCode::Syntax, 1, 8},       // at the end of the card
      {"Y = (A + B", DiagCode::Syntax, 1, 11},
      {"Y = SQRT(A", DiagCode::Syntax, 1, 11},
      {"Y = A)", DiagCode::Syntax, 1, 6},
      {"Y = A +- B", DiagCode::Syntax, 1, 8},    // a sign only after * / **
      {"Y = $A", DiagCode::IllegalCharacter, 1, 5},
      {"Y = A $ B", DiagCode::IllegalCharacter, 1, 7},
      {"Y = A.XY.B", DiagCode::IllegalCharacter, 1, 6},  // there is no .XY. operator
      {"Y = A + ...\n   * (B", DiagCode::Syntax, 2, 4},  // `*` card continues: A+*(B
      {"Y = A + ...\n   (B", DiagCode::Syntax, 2, 6},     // error on the continuation card
  };
  for (const ErrorCase& c : cases) ExpectError(c);
}

// ---- Statements ------------------------------------------------------------

struct StmtCase {
  const char* input;
  const char* expected;  // DumpSegment(DYNAMIC)
};

void ExpectStatements(const std::vector<StmtCase>& cases) {
  for (const StmtCase& c : cases) {
    SCOPED_TRACE(c.input);
    auto p = ParseText(c.input);
    EXPECT_TRUE(p->diags.all().empty()) << Summary(p->diags);
    EXPECT_EQ(DumpSegment(p->listing), c.expected);
  }
}

TEST(StatementParser, AssignmentsAndLogicalIf) {
  ExpectStatements({
      {"Y = A + B", "Y=(A + B)"},
      {"y = a", "Y=A"},
      {"Y1, Y2 = OUTSW(A, B)", "Y1,Y2=OUTSW(A,B)"},
      {"IF (X.GT.0.) Y = 1.", "IF (X .GT. 0) Y=1"},
      {"IF ((ABS(F)).GT.MU) THS = TH-DELTA*F/ABS(F)",
       "IF (ABS(F) .GT. MU) THS=(TH - ((DELTA * F) / ABS(F)))"},
      {"IF (TIME.GE.TCOUNT) GO TO 20", "IF (TIME .GE. TCOUNT) GOTO 20"},
      // Keywords are only keywords as the first word of a card.
      {"TITLE = 1.", "TITLE=1"},
      {"PRINTX = 2.", "PRINTX=2"},
      {"ENDX = 3.", "ENDX=3"},
  });
}

TEST(StatementParser, GotoContinueAndStatementNumbers) {
  ExpectStatements({
      {"GO TO 10", "GOTO 10"},
      {"GOTO10", "GOTO 10"},
      {"  go to 1000", "GOTO 1000"},
      {"10 CONTINUE", "10: CONTINUE"},
      {"1000    CONTINUE", "1000: CONTINUE"},
      {"20 Y = 1.", "20: Y=1"},
      {"20 IF (A.LT.B) Y = A", "20: IF (A .LT. B) Y=A"},
      {"NOSORT\nIF (A) GO TO 10\nY = 1.\n10 CONTINUE", "IF A GOTO 10; Y=1; 10: CONTINUE"},
  });
  auto p = ParseText("1000 CONTINUE\n");
  const Stmt* s = OnlyStatement(p->listing);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->label, 1000);
  EXPECT_EQ(s->kind, StmtKind::Continue);
  // The statement's span starts after its number.
  EXPECT_EQ(s->span.loc.col, 6u);
}

TEST(StatementParser, BlockIf) {
  ExpectStatements({
      {"IF (X.GT.0.) THEN\n  Y = 1.\nENDIF", "IF (X .GT. 0) THEN {Y=1} ENDIF"},
      {"IF (X.GT.0.) THEN\n  Y = 1.\nEND IF", "IF (X .GT. 0) THEN {Y=1} ENDIF"},
      {"IF (A) THEN\nENDIF", "IF A THEN {} ENDIF"},
      {"IF (A) THEN\n Y = 1.\nELSE\n Y = 2.\nENDIF", "IF A THEN {Y=1} ELSE {Y=2} ENDIF"},
      {"IF (A) THEN\n Y = 1.\nELSE IF (B) THEN\n Y = 2.\nELSEIF (C) THEN\n Y = 3.\n"
       "ELSE\n Y = 4.\n Z = 5.\nEND IF",
       "IF A THEN {Y=1} ELSE IF B THEN {Y=2} ELSE IF C THEN {Y=3} ELSE {Y=4; Z=5} ENDIF"},
      {"IF (A) THEN\n IF (B) THEN\n  Y = 1.\n ENDIF\n Z = 2.\nENDIF\nW = 3.",
       "IF A THEN {IF B THEN {Y=1} ENDIF; Z=2} ENDIF; W=3"},
      // The thesis's DSL/VS block IF.
      {"      IF (TIME.GT.(4.0*TAU1)) THEN\n         Z2DOT = ZM*EXP(-T1/TAU2)\n      ENDIF",
       "IF (TIME .GT. (4 * TAU1)) THEN {Z2DOT=(ZM * EXP((- (T1 / TAU2))))} ENDIF"},
  });
}

TEST(StatementParser, Errors) {
  const ErrorCase cases[] = {
      // Unbalanced block IF, at the card that is out of place.
      {"      ELSE", DiagCode::UnbalancedIf, 1, 7},
      {"ENDIF", DiagCode::UnbalancedIf, 1, 1},
      {"   END IF", DiagCode::UnbalancedIf, 1, 4},
      {"ELSE IF (A) THEN", DiagCode::UnbalancedIf, 1, 1},
      {"IF (A) THEN\nELSE\n Y = 1.\nELSE\nENDIF", DiagCode::UnbalancedIf, 4, 1},
      {"IF (A) THEN\nELSE\nELSE IF (B) THEN\nENDIF", DiagCode::UnbalancedIf, 3, 1},
      // An IF without ENDIF is reported at the IF, when the block is cut off.
      {"X = 1.\n  IF (A) THEN\n  Y = 1.\n", DiagCode::UnbalancedIf, 2, 3},
      {"IF (A) THEN\nY = 1.\nEND\n", DiagCode::UnbalancedIf, 1, 1},
      {"IF (A) THEN\nNOSORT\nENDIF\n", DiagCode::UnbalancedIf, 1, 1},
      {"ELSE IF (A) Y = 1.", DiagCode::Syntax, 1, 13},
      {"IF (A) THEN\nELSE IF (B) THEN + 1\nENDIF", DiagCode::Syntax, 2, 18},
      {"IF (A) IF (B) Y = 1.", DiagCode::Syntax, 1, 8},
      {"IF (A Y = 1.", DiagCode::Syntax, 1, 9},
      // Unknown statements.
      {"      FOO BAR", DiagCode::UnknownStatement, 1, 7},
      {"X + 1.", DiagCode::UnknownStatement, 1, 1},
      // Parts of FORTRAN and CSMP that are not supported yet.
      // CONTINUE without a statement number is the run card: the first run
      // has nothing to continue.
      {"      CONTINUE", DiagCode::MisplacedStatement, 1, 7},
      {"      CALL OUTPUT(X+1)", DiagCode::Unsupported, 1, 19},
      {"      CALL RERUN(1)", DiagCode::Syntax, 1, 17},
      {"      A(1 = 2.", DiagCode::UnknownStatement, 1, 7},
  };
  for (const ErrorCase& c : cases) ExpectError(c);
}

// FORTRAN ignores blanks, so `DO10I=1.5` is an assignment: only a comma
// after the `=` makes a DO statement.
TEST(StatementParser, DoWithoutACommaIsAnAssignment) {
  ExpectStatements({{"DO 10 I = 1.5", "DO10I=1.5"}, {"DOX = F(A,B)", "DOX=F(A,B)"}});
}

// `DO 10 I=1,5` squeezes to DO10I=1,5, but it is a DO statement, not an
// assignment to DO10I followed by a stray comma.
TEST(StatementParser, DoWithACommaIsNotAnAssignment) {
  for (const char* input : {"NOSORT\n DO 10 I=1,5\n10 CONTINUE\n",
                            "NOSORT\n DO 10 I=1,N,2\n10 CONTINUE\n"}) {
    SCOPED_TRACE(input);
    auto p = ParseText(input);
    EXPECT_EQ(FirstOf(p->diags, DiagCode::Syntax), nullptr) << Summary(p->diags);
    for (const Section& section : p->listing.segment(SegmentKind::Dynamic).sections) {
      for (const StmtPtr& st : section.statements) {
        EXPECT_FALSE(st->kind == StmtKind::Assign && st->targets[0].name == "DO10I") << st->text;
      }
    }
  }
}

// ---- Structure: segments, sections, END, STOP --------------------------------

TEST(DeckParser, SegmentsAndSections) {
  auto p = ParseText(
      "INITIAL\n A = 1.\nDYNAMIC\n B = A\nDERIVATIVE\n X = INTGRL(0., B)\nNOSORT\n"
      " Y = X\nSORT\n Z = Y\nTERMINAL\n C = X\n");
  ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
  const Listing& l = p->listing;
  EXPECT_TRUE(l.has_derivative);
  for (SegmentKind k : {SegmentKind::Initial, SegmentKind::Dynamic, SegmentKind::Derivative,
                        SegmentKind::Terminal}) {
    EXPECT_TRUE(l.segment(k).present) << SegmentName(k);
  }
  EXPECT_EQ(DumpSegment(l, SegmentKind::Initial), "A=1");
  EXPECT_EQ(DumpSegment(l, SegmentKind::Dynamic), "B=A");
  EXPECT_EQ(DumpSegment(l, SegmentKind::Derivative), "X=INTGRL(0,B); Y=X; Z=Y");
  EXPECT_EQ(DumpSegment(l, SegmentKind::Terminal), "C=X");
  const Segment& der = l.segment(SegmentKind::Derivative);
  ASSERT_EQ(der.sections.size(), 3u);
  EXPECT_TRUE(der.sections[0].sorted);
  EXPECT_FALSE(der.sections[1].sorted);
  EXPECT_TRUE(der.sections[2].sorted);
  EXPECT_EQ(der.span.loc.line, 5u);
}

TEST(DeckParser, WithoutSegmentCardsEverythingIsDynamic) {
  auto p = ParseText("X = 1.\nPARAM A=2.\nY = A\nNOSORT\nZ = Y\n");
  ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
  const Listing& l = p->listing;
  EXPECT_FALSE(l.has_derivative);
  EXPECT_FALSE(l.segment(SegmentKind::Initial).present);
  const Segment& dyn = l.segment(SegmentKind::Dynamic);
  ASSERT_EQ(dyn.sections.size(), 2u);
  // A data card between statements does not split the section.
  EXPECT_EQ(DumpBody(dyn.sections[0].statements), "X=1; Y=A");
  EXPECT_TRUE(dyn.sections[0].sorted);
  EXPECT_EQ(DumpBody(dyn.sections[1].statements), "Z=Y");
  EXPECT_FALSE(dyn.sections[1].sorted);
}

TEST(DeckParser, EndStartsTheNextRunsDeck) {
  auto p = ParseText(
      "TITLE FIRST\nPARAM K=1.\nX = K\nTIMER FINTIM=1.\nEND\nPARAM K=2.\nEND\nSTOP\n");
  ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
  const Listing& l = p->listing;
  ASSERT_EQ(l.runs.size(), 2u);
  EXPECT_EQ(l.runs[0].title, "FIRST");
  ASSERT_EQ(l.runs[0].data.size(), 1u);
  EXPECT_EQ(l.runs[0].data[0].items[0].values, std::vector<double>{1.0});
  EXPECT_EQ(l.runs[0].timers.size(), 1u);
  EXPECT_EQ(l.runs[0].end_span.loc.line, 5u);
  ASSERT_EQ(l.runs[1].data.size(), 1u);
  EXPECT_EQ(l.runs[1].data[0].items[0].values, std::vector<double>{2.0});
  EXPECT_FALSE(l.runs[1].title.has_value());
  EXPECT_TRUE(l.runs[1].timers.empty());
  EXPECT_EQ(l.runs[1].end_span.loc.line, 7u);

  // The empty deck after the last END is dropped; the END card is optional.
  EXPECT_EQ(ParseText("X = 1.\nEND\nSTOP\n")->listing.runs.size(), 1u);
  EXPECT_EQ(ParseText("X = 1.\n")->listing.runs.size(), 1u);
}

TEST(DeckParser, SequenceErrors) {
  const ErrorCase cases[] = {
      // Program structure cannot change after END.
      {"X = 1.\nEND\n      Y = 2.\n", DiagCode::OutOfSequence, 3, 7},
      {"X = 1.\nEND\nNOSORT\n", DiagCode::OutOfSequence, 3, 1},
      {"X = 1.\nEND\nINITIAL\n", DiagCode::OutOfSequence, 3, 1},
      // INITIAL, DYNAMIC, TERMINAL in that order, each once.
      {"DYNAMIC\nX = 1.\nINITIAL\n", DiagCode::OutOfSequence, 3, 1},
      {"X = 1.\n  INITIAL\n", DiagCode::OutOfSequence, 2, 3},  // X opened DYNAMIC
      {"TERMINAL\nDYNAMIC\n", DiagCode::OutOfSequence, 2, 1},
      {"DYNAMIC\n  DYNAMIC\n", DiagCode::OutOfSequence, 2, 3},
      {"DYNAMIC X\n", DiagCode::Syntax, 1, 9},
  };
  for (const ErrorCase& c : cases) ExpectError(c);
  // Data and control cards may follow END.
  auto p = ParseText("X = K\nEND\nPARAM K=2.\nPRINT X\nTIMER FINTIM=2.\nMETHOD RECT\nEND\n");
  EXPECT_TRUE(p->diags.all().empty()) << Summary(p->diags);
}

// A listing whose last run has no END (a deck cut short) is run as if END
// stood at its last card, with W1019 there; run-time messages about that
// run point at the same card. Without any card at all it is E1021.
TEST(DeckParser, MissingEndAndEmptyListing) {
  struct Case {
    const char* text;
    DiagCode code;
    std::uint32_t line, col;
  };
  const Case cases[] = {
      {"X = INTGRL(1., -X)\nTIMER FINTIM=1.\n  PRINT X\n", DiagCode::MissingEnd, 3, 3},
      {"X = 1.\nEND\nPARAM K=2.\nSTOP\n", DiagCode::MissingEnd, 4, 1},
      {"* only a comment\n\n", DiagCode::EmptyModel, 1, 1},
      {"", DiagCode::EmptyModel, 1, 1},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    SourceManager sources;
    DiagnosticSink diags;
    std::uint32_t id = sources.add("t.csmp", c.text);
    Listing listing = Parse(*sources.file(id), ParseOptions{}, diags);
    ASSERT_EQ(diags.all().size(), 1u) << Summary(diags);
    const Diagnostic& d = diags.all()[0];
    EXPECT_EQ(d.code, c.code);
    EXPECT_EQ(d.span.loc.line, c.line);
    EXPECT_EQ(d.span.loc.col, c.col);
    if (c.code == DiagCode::MissingEnd) {
      EXPECT_EQ(d.severity, Severity::Warning);
      EXPECT_EQ(listing.runs.back().end_span.loc.line, c.line);
    } else {
      EXPECT_EQ(d.severity, Severity::Error);
    }
  }
  // A last END closes the last run: no warning.
  SourceManager sources;
  DiagnosticSink diags;
  Parse(*sources.file(sources.add("t.csmp", "X = 1.\nEND\nSTOP\n")), ParseOptions{}, diags);
  EXPECT_TRUE(diags.all().empty()) << Summary(diags);
}

// What follows ENDJOB is not the job's: ignored with a warning.
TEST(DeckParser, CardsAfterEndjobAreIgnoredWithAWarning) {
  auto p = ParseText("X = 1.\nEND\nENDJOB\n      SUBROUTINE F(A)\n      A = 1.\n      RETURN\n");
  EXPECT_FALSE(p->diags.has_errors()) << Summary(p->diags);
  ASSERT_EQ(p->diags.all().size(), 1u) << Summary(p->diags);
  const Diagnostic& d = p->diags.all()[0];
  EXPECT_EQ(d.code, DiagCode::MisplacedStatement);
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.span.loc.line, 4u);
  EXPECT_EQ(d.span.loc.col, 7u);
  EXPECT_EQ(DumpSegment(p->listing), "X=1");
}

// What follows STOP is FORTRAN subprograms, which the deck parser leaves to
// lang/fst/csmp_subprograms.h (tests/unit/csmp_fortran_subprograms_test.cpp).
TEST(DeckParser, FortranAfterStopIsNotTheDeckParsers) {
  auto p = ParseText("X = 1.\nEND\nSTOP\n      SUBROUTINE F(A)\n      A = 1.\n      RETURN\n");
  EXPECT_TRUE(p->diags.all().empty()) << Summary(p->diags);
  EXPECT_EQ(DumpSegment(p->listing), "X=1");
}

// ---- Data and control cards --------------------------------------------------

TEST(ControlCards, TitleKeepsItsBlanks) {
  auto p = ParseText("TITLE   GIMBAL   DYNAMICS  \nX = 1.\n");
  ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
  EXPECT_EQ(p->listing.runs[0].title, "GIMBAL   DYNAMICS");
  EXPECT_EQ(ParseText("title A   B")->listing.runs[0].title, "A   B");
}

struct DataCase {
  const char* input;
  DataKind kind;
  std::vector<std::pair<std::string, std::vector<double>>> items;
};

TEST(ControlCards, DataCards) {
  const DataCase cases[] = {
      {"CONST A=1., B=-2.5, C=+3,", DataKind::Const, {{"A", {1}}, {"B", {-2.5}}, {"C", {3}}}},
      {"CONSTANT BM=0.00290, IM=0.00370", DataKind::Const, {{"BM", {0.0029}}, {"IM", {0.0037}}}},
      {"PARAM K1=15.000, MU=0.3, DELTA=0.05,", DataKind::Param,
       {{"K1", {15}}, {"MU", {0.3}}, {"DELTA", {0.05}}}},
      {"PARAMETER  Z=0. , VTOTAL = 20.", DataKind::Param, {{"Z", {0}}, {"VTOTAL", {20}}}},
      {"param k=1.E-3", DataKind::Param, {{"K", {1e-3}}}},
      {"INCON Y0=-.5, V0=1.5E+06", DataKind::Incon, {{"Y0", {-0.5}}, {"V0", {1.5e6}}}},
      {"PARAM X=(1.,2.,3.)", DataKind::Param, {{"X", {1, 2, 3}}}},
      {"PARAM X=(1., -2.), Y=5.", DataKind::Param, {{"X", {1, -2}}, {"Y", {5}}}},
      {"PARAM A=1.15,B=11.0,...\nC=1.3", DataKind::Param,
       {{"A", {1.15}}, {"B", {11.0}}, {"C", {1.3}}}},
  };
  for (const DataCase& c : cases) {
    SCOPED_TRACE(c.input);
    auto p = ParseText(c.input);
    ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
    ASSERT_EQ(p->listing.runs[0].data.size(), 1u);
    const DataCard& card = p->listing.runs[0].data[0];
    EXPECT_EQ(card.kind, c.kind);
    ASSERT_EQ(card.items.size(), c.items.size());
    for (std::size_t i = 0; i < c.items.size(); ++i) {
      EXPECT_EQ(card.items[i].name, c.items[i].first);
      EXPECT_EQ(card.items[i].values, c.items[i].second);
    }
  }
  // An item's span is its name.
  auto p = ParseText("PARAM  A=1., BETA=2.");
  const DataItem& beta = p->listing.runs[0].data[0].items[1];
  EXPECT_EQ(beta.span.loc.col, 14u);
  EXPECT_EQ(beta.span.length, 4u);
  EXPECT_TRUE(ParseText("PARAM N=5")->listing.runs[0].data[0].items[0].is_integer);
  EXPECT_FALSE(ParseText("PARAM N=5.")->listing.runs[0].data[0].items[0].is_integer);
}

TEST(ControlCards, DataCardErrors) {
  const ErrorCase cases[] = {
      {"PARAM X=A", DiagCode::BadNumber, 1, 9},
      {"PARAM X=", DiagCode::BadNumber, 1, 9},
      {"PARAM X=1. Y=2.", DiagCode::Syntax, 1, 12},
      {"PARAM X=(1.,2.", DiagCode::Syntax, 1, 15},
      {"PARAM 1.=X", DiagCode::Syntax, 1, 7},
      {"PARAM", DiagCode::Syntax, 1, 6},
      // Stenstrom's n*v adds v to the value before it; here there is none.
      {"INCON X=(3*1.)", DiagCode::BadDataValue, 1, 10},
      {"PARAM X=(1.,0*1.)", DiagCode::BadDataValue, 1, 13},
      {"TIMER FINTIM=(1.,2.)", DiagCode::BadDataValue, 1, 14},
  };
  for (const ErrorCase& c : cases) ExpectError(c);
}

TEST(ControlCards, TimerAndMethod) {
  auto p = ParseText(
      "TIMER FINTIM=1.0, DELT=0.001, PRDEL=0.01, OUTDEL=0.01\nCONTRL FINTIM=1.00, DELT=0.001\n"
      "METHOD RK5\nmethod rect\n");
  ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
  const RunDeck& deck = p->listing.runs[0];
  ASSERT_EQ(deck.timers.size(), 2u);
  std::vector<std::pair<std::string, double>> items;
  for (const TimerCard& t : deck.timers) {
    for (const DataItem& i : t.items) items.emplace_back(i.name, i.values.at(0));
  }
  EXPECT_EQ(items, (std::vector<std::pair<std::string, double>>{{"FINTIM", 1.0},
                                                                 {"DELT", 0.001},
                                                                 {"PRDEL", 0.01},
                                                                 {"OUTDEL", 0.01},
                                                                 {"FINTIM", 1.0},
                                                                 {"DELT", 0.001}}));
  ASSERT_EQ(deck.methods.size(), 2u);
  EXPECT_EQ(deck.methods[0].name, "RK5");
  EXPECT_EQ(deck.methods[0].span.loc.line, 3u);
  EXPECT_EQ(deck.methods[0].span.loc.col, 8u);
  EXPECT_EQ(deck.methods[1].name, "RECT");

  const ErrorCase cases[] = {
      {"METHOD", DiagCode::Syntax, 1, 7},
      {"METHOD 5", DiagCode::Syntax, 1, 8},
      {"METHOD RKS, X", DiagCode::Syntax, 1, 11},
      {"TIMER FINTIM=1.0 DELT=0.1", DiagCode::Syntax, 1, 18},
  };
  for (const ErrorCase& c : cases) ExpectError(c);
}

TEST(ControlCards, OutputCards) {
  struct Case {
    const char* input;
    OutputKind kind;
    std::optional<double> interval;
    std::vector<std::string> names;
  };
  const Case cases[] = {
      {"PRINT 0.010, TX, F", OutputKind::Print, 0.01, {"TX", "F"}},
      {"PRINT TX, F", OutputKind::Print, std::nullopt, {"TX", "F"}},
      {"PRINT 1, X", OutputKind::Print, 1.0, {"X"}},
      {"print x,  y ,z", OutputKind::Print, std::nullopt, {"X", "Y", "Z"}},
      {"SAVE 0.001, TX, F, THCOM", OutputKind::Save, 0.001, {"TX", "F", "THCOM"}},
      {"SAVE X", OutputKind::Save, std::nullopt, {"X"}},
      {"OUTPUT X, Y", OutputKind::Output, std::nullopt, {"X", "Y"}},
      {"PRINT 0.1, A, ...\n      B", OutputKind::Print, 0.1, {"A", "B"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.input);
    auto p = ParseText(c.input);
    ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
    ASSERT_EQ(p->listing.runs[0].outputs.size(), 1u);
    const OutputCard& card = p->listing.runs[0].outputs[0];
    EXPECT_EQ(card.kind, c.kind);
    EXPECT_EQ(card.interval, c.interval);
    std::vector<std::string> names;
    for (const NameRef& n : card.names) names.push_back(n.name);
    EXPECT_EQ(names, c.names);
  }
  auto p = ParseText("PRINT 0.1, A, ...\n      B");
  EXPECT_EQ(p->listing.runs[0].outputs[0].names[1].span.loc.line, 2u);
  EXPECT_EQ(p->listing.runs[0].outputs[0].names[1].span.loc.col, 7u);

  const ErrorCase errors[] = {
      {"PRINT", DiagCode::Syntax, 1, 6},
      {"PRINT X, 2.", DiagCode::Syntax, 1, 10},
      {"PRINT 0.01 X", DiagCode::Syntax, 1, 12},
      {"PRINT X(0)", DiagCode::SubscriptRange, 1, 7},
      {"SAVE 0.1,", DiagCode::Syntax, 1, 10},
  };
  for (const ErrorCase& c : errors) ExpectError(c);
}

// "A [DE=TEK618] TIME(LE=8 UNIT=SEC) TH(...)": the id, the card's options,
// then every axis with its options. Several values of one key join with ','.
std::string DumpOptions(const std::vector<GraphOption>& options) {
  std::string out;
  for (const GraphOption& o : options) {
    if (!out.empty()) out += " ";
    if (!o.key.empty()) out += o.key + "=";
    out += fmt::format("{}", fmt::join(o.values, ","));
  }
  return out;
}

std::string DumpGraph(const GraphCard& g) {
  std::string out = g.id + " [" + DumpOptions(g.options) + "]";
  for (const GraphAxis& a : g.axes) out += " " + a.variable.name + "(" + DumpOptions(a.options) + ")";
  return out;
}

TEST(ControlCards, Graph) {
  const StmtCase cases[] = {
      // Appendix B's first GRAPH card, with its two continuation cards.
      {"GRAPH (A,DE=TEK618) TIME(LE=8,UNIT='SEC') TH(LO=0.0,SC=.04,NI=8, ...\n"
       "      UN='RAD') THCOM(AX=OMIT,LO=0.0,SC=0.04,NI=8,LI=4,UN='RAD') ...\n"
       "      TX(LI=3)\n",
       "A [DE=TEK618] TIME(LE=8 UNIT=SEC) TH(LO=0.0 SC=.04 NI=8 UN=RAD) "
       "THCOM(AX=OMIT LO=0.0 SC=0.04 NI=8 LI=4 UN=RAD) TX(LI=3)"},
      // The hysteresis plot: PO=2,4 takes two values; DRAW is a bare flag.
      {"GRAPH (B,DE=TEK618) TH(LE=8,PO=2,4,AX=LIN,DRAW,UN=RAD) F(UN='LB')",
       "B [DE=TEK618] TH(LE=8 PO=2,4 AX=LIN DRAW UN=RAD) F(UN=LB)"},
      // Negative values, and a comma between axes.
      {"GRAPH (C,DE=TEK618) TIME(LE=8,UN='SEC') TH(LO=-.3,SC=.1,NI=6, ...\n"
       " LI=1,UN='RAD'), F(LO=-0.3,LI=4)",
       "C [DE=TEK618] TIME(LE=8 UN=SEC) TH(LO=-.3 SC=.1 NI=6 LI=1 UN=RAD) F(LO=-0.3 LI=4)"},
      // Blanks and case are kept inside quotes.
      {"GRAPH (D) TIME(UNIT='Time s') X", "D [] TIME(UNIT=Time s) X()"},
      {"GRAPH TIME, X, Y", " [] TIME() X() Y()"},
  };
  for (const StmtCase& c : cases) {
    SCOPED_TRACE(c.input);
    auto p = ParseText(c.input);
    ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
    ASSERT_EQ(p->listing.runs[0].graphs.size(), 1u);
    EXPECT_EQ(DumpGraph(p->listing.runs[0].graphs[0]), c.expected);
  }
  // An axis on a continuation card reports that card's position.
  auto p = ParseText(cases[0].input);
  const GraphAxis& thcom = p->listing.runs[0].graphs[0].axes[2];
  EXPECT_EQ(thcom.variable.span.loc.line, 2u);
  EXPECT_EQ(thcom.variable.span.loc.col, 17u);

  const ErrorCase errors[] = {
      {"GRAPH (A) TIME", DiagCode::Syntax, 1, 15},  // needs an X and a Y
      {"GRAPH (A) TIME(LE=) X", DiagCode::Syntax, 1, 19},
      {"GRAPH (A) TIME(LE=8 X", DiagCode::Syntax, 1, 21},
  };
  for (const ErrorCase& c : errors) ExpectError(c);
}

TEST(ControlCards, Label) {
  struct Case {
    const char* input;
    std::vector<std::string> ids;
    const char* text;
  };
  const Case cases[] = {
      {"LABEL (A) MU=0.3, K1=1000, DELTA=0.05", {"A"}, "MU=0.3, K1=1000, DELTA=0.05"},
      {"LABEL (A,B) MU=0.25, K1=2.00", {"A", "B"}, "MU=0.25, K1=2.00"},
      {"LABEL (C) TIME HISTORY", {"C"}, "TIME HISTORY"},
      {"LABEL SOME  TEXT ", {}, "SOME  TEXT"},
      {"label ( a , b )  x  y", {"A", "B"}, "x  y"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.input);
    auto p = ParseText(c.input);
    ASSERT_TRUE(p->diags.all().empty()) << Summary(p->diags);
    ASSERT_EQ(p->listing.runs[0].labels.size(), 1u);
    const LabelCard& label = p->listing.runs[0].labels[0];
    EXPECT_EQ(label.ids, c.ids);
    EXPECT_EQ(label.text, c.text);
  }
}

}  // namespace
}  // namespace intgrl::lang
