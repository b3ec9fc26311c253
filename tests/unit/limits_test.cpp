// The input limits of lang/limits.h: each exceeded limit is a located
// diagnostic with its own code, never a stack overflow, a hang or a crash.
#include <gtest/gtest.h>

#include <string>

#include "lang/limits.h"
#include "runtime/api/interpreter.h"

namespace intgrl {
namespace {

using lang::DiagCode;

const lang::Diagnostic* FirstOf(const Interpreter& in, DiagCode code) {
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == code) return &d;
  }
  return nullptr;
}

// Loads `text`, expects it to fail with `code` at line:col.
void ExpectLimit(const std::string& text, DiagCode code, std::uint32_t line, std::uint32_t col) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp", text));
  const lang::Diagnostic* d = FirstOf(in, code);
  ASSERT_NE(d, nullptr) << in.RenderDiagnostics().substr(0, 2000);
  EXPECT_EQ(d->severity, lang::Severity::Error);
  EXPECT_EQ(d->span.loc.line, line);
  EXPECT_EQ(d->span.loc.col, col);
}

std::string Repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

TEST(Limits, ALineLongerThanTheLimitIsReportedWhereItOverflows) {
  std::string line = "Y = 1.0" + std::string(lang::kMaxLineLength, ' ') + "+ 2.0";
  ExpectLimit("X = 1.0\n" + line + "\nEND\n", DiagCode::LineTooLong, 2,
              static_cast<std::uint32_t>(lang::kMaxLineLength + 1));
}

TEST(Limits, AStatementLongerThanTheLimitAcrossContinuationsIsReportedAtItsStart) {
  // 80-character continuation cards, more of them than the limit allows.
  std::string card = "A + " + std::string(70, ' ') + "...\n";
  std::string text = "X = 1.0\n  Y = " + card +
                     Repeat(card, lang::kMaxStatementLength / 70 + 2) + "A\nEND\n";
  ExpectLimit(text, DiagCode::LineTooLong, 2, 3);
}

TEST(Limits, DeepParenthesesAreADiagnosticNotAStackOverflow) {
  // 100000 parentheses across continuation cards: far beyond any stack the
  // recursive parser could use, and beyond the statement length too.
  std::string text = "Y = ";
  for (int i = 0; i < 1000; ++i) text += std::string(100, '(') + "...\n";
  text += "1.0\nEND\n";
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp", text));
  EXPECT_NE(FirstOf(in, DiagCode::NestingTooDeep), nullptr);
  // Within one line: nesting just over the limit.
  std::size_t k = lang::kMaxExpressionDepth + 1;
  ExpectLimit("Y = " + std::string(k, '(') + "1.0" + std::string(k, ')') + "\nEND\n",
              DiagCode::NestingTooDeep, 1, 5 + static_cast<std::uint32_t>(lang::kMaxExpressionDepth));
}

TEST(Limits, NestingUpToTheLimitIsFine) {
  std::size_t k = lang::kMaxExpressionDepth / 2;
  Interpreter in;
  EXPECT_TRUE(in.LoadString("model.csmp", "Y = " + std::string(k, '(') + "1.0" + std::string(k, ')') +
                                              "\nTIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\n"))
      << in.RenderDiagnostics();
}

TEST(Limits, ALongOperatorChainIsAsDeepAsItIsLong) {
  // Y = A+A+...: each '+' is one level of the tree, so 5000 terms exceed the
  // limit; the statement is cut into cards by continuation.
  std::string text = "A = 1.0\nY = A";
  for (int i = 0; i < 5000; ++i) text += (i % 100 == 99) ? "+A...\n" : "+A";
  text += "\nEND\n";
  ExpectLimit(text, DiagCode::NestingTooDeep, 2, 5);
}

TEST(Limits, SignsAndNotsNestToo) {
  std::string minus = "A = 1.0\nY = A" + Repeat("**-A", lang::kMaxExpressionDepth + 5) + "\nEND\n";
  Interpreter a;
  EXPECT_FALSE(a.LoadString("model.csmp", minus));
  EXPECT_NE(FirstOf(a, DiagCode::NestingTooDeep), nullptr) << a.RenderDiagnostics();
  std::string nots = "IF (" + Repeat(".NOT.", lang::kMaxExpressionDepth + 5) + "(X .GT. 1.0)) Y = 1.0\nEND\n";
  Interpreter b;
  EXPECT_FALSE(b.LoadString("model.csmp", "NOSORT\n" + nots));
  EXPECT_NE(FirstOf(b, DiagCode::NestingTooDeep), nullptr) << b.RenderDiagnostics();
}

TEST(Limits, TooManyCardsStopsReadingAtTheFirstCardBeyondTheLimit) {
  std::string text;
  text.reserve(lang::kMaxStatements * 10);
  for (std::size_t i = 0; i <= lang::kMaxStatements; ++i) text += "X = 1.0\n";
  ExpectLimit(text, DiagCode::TooManyStatements, static_cast<std::uint32_t>(lang::kMaxStatements + 1), 1);
}

TEST(Limits, NestedIfBlocksBeyondTheLimit) {
  std::string text = "NOSORT\n";
  for (int i = 0; i <= lang::kMaxBlockNesting; ++i) text += "IF (X .GT. 0.0) THEN\n";
  text += "Y = 1.0\n";
  for (int i = 0; i <= lang::kMaxBlockNesting; ++i) text += "ENDIF\n";
  text += "END\n";
  ExpectLimit(text, DiagCode::NestingTooDeep, static_cast<std::uint32_t>(lang::kMaxBlockNesting + 2), 1);
}

TEST(Limits, MacroExpansionThatGrowsExponentiallyStopsAtTheStatementLimit) {
  // Each macro uses the one below it ten times: 10^6 statements if expanded.
  std::string text;
  text += "MACRO Y = M0(X)\n Y = X\nENDMAC\n";
  for (int m = 1; m <= 6; ++m) {
    text += "MACRO Y = M" + std::to_string(m) + "(X)\n";
    for (int k = 0; k < 10; ++k) text += " Z" + std::to_string(k) + " = M" + std::to_string(m - 1) + "(X)\n";
    text += " Y = Z0\nENDMAC\n";
  }
  text += "A = M6(1.0)\nEND\n";
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp", text));
  const lang::Diagnostic* d = FirstOf(in, DiagCode::MacroDepth);
  ASSERT_NE(d, nullptr) << in.RenderDiagnostics();
  EXPECT_TRUE(d->span.loc.valid());
}

TEST(Limits, ALongAlgebraicLoopIsReportedWithoutDeepRecursion) {
  // X1 = X2, X2 = X3, ..., Xn = X1: the cycle search walks all n units.
  const int n = 20000;
  std::string text;
  for (int i = 1; i <= n; ++i) {
    text += "X" + std::to_string(i) + " = X" + std::to_string(i % n + 1) + "\n";
  }
  text += "END\n";
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp", text));
  EXPECT_NE(FirstOf(in, DiagCode::AlgebraicLoop), nullptr);
}

// E1022, the first way: a macro that uses itself. The expansion stops at
// kMaxMacroDepth, at the use inside the body (line 2, column 6: F(X)),
// with a note at the MACRO.
TEST(Limits, AMacroThatUsesItselfIsE1022AtTheUseInItsBody) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp", "MACRO Y = F(X)\n Y = F(X)\nENDMAC\nA = F(1.0)\nEND\n"));
  const lang::Diagnostic* d = FirstOf(in, DiagCode::MacroDepth);
  ASSERT_NE(d, nullptr) << in.RenderDiagnostics();
  EXPECT_EQ(d->severity, lang::Severity::Error);
  EXPECT_EQ(d->span.loc.line, 2u);
  EXPECT_EQ(d->span.loc.col, 6u);
  ASSERT_FALSE(d->notes.empty());
  EXPECT_EQ(d->notes.front().span.loc.line, 1u);
  int reports = 0;
  for (const lang::Diagnostic& x : in.diagnostics().all()) reports += x.code == DiagCode::MacroDepth ? 1 : 0;
  EXPECT_EQ(reports, 1);
}

// E1022, the second way: expansion beyond kMaxExpandedStatements. The
// macro has 10 statements, so uses 1 to 10000 make exactly the limit and
// use 10001 (line 12 + 10001, M at column 5) is the one reported.
TEST(Limits, MacroExpansionBeyondTheStatementLimitIsE1022AtTheUseThatCrossesIt) {
  const std::size_t body = 10;
  const std::size_t uses = lang::kMaxExpandedStatements / body + 1;
  std::string text = "MACRO Y = M(X)\n" + Repeat(" Y = X\n", body) + "ENDMAC\n" +
                     Repeat("A = M(1.0)\n", uses) + "END\n";
  ExpectLimit(text, DiagCode::MacroDepth, static_cast<std::uint32_t>(2 + body + uses), 5);
}

// E1026: one array beyond kMaxArrayElements, at the array's name.
TEST(Limits, AnArrayLargerThanTheLimitIsE1026AtItsName) {
  std::string size = std::to_string(lang::kMaxArrayElements + 1);
  ExpectLimit("STORAGE B(3), A(" + size + ")\nY = A(1)\nEND\n", DiagCode::ArrayTooLarge, 1, 15);
}

TEST(Limits, AnArrayOfExactlyTheLimitIsAccepted) {
  Interpreter in;
  std::string size = std::to_string(lang::kMaxArrayElements);
  in.LoadString("model.csmp", "STORAGE A(" + size + ")\nY = A(1)\nEND\n");
  EXPECT_EQ(FirstOf(in, DiagCode::ArrayTooLarge), nullptr) << in.RenderDiagnostics();
}

// E1026: all the arrays of a listing together, at the declaration that
// passes kMaxTotalArrayElements.
TEST(Limits, ArraysTogetherBeyondTheTotalAreE1026AtTheOneThatPassesIt) {
  const std::size_t per_array = lang::kMaxArrayElements;
  const std::size_t fit = lang::kMaxTotalArrayElements / per_array;  // arrays that fit
  std::string text;
  for (std::size_t i = 0; i <= fit; ++i) {
    text += "STORAGE A" + std::to_string(100 + i) + "(" + std::to_string(per_array) + ")\n";
  }
  text += "Y = A100(1)\nEND\n";
  ExpectLimit(text, DiagCode::ArrayTooLarge, static_cast<std::uint32_t>(fit + 1), 9);
}

// E1026: element ranges on one card, at the range that passes the limit.
TEST(Limits, ElementRangesOnOneCardBeyondTheLimitAreE1026AtTheRange) {
  const std::string half = std::to_string(lang::kMaxArrayElements / 2 + 1);
  ExpectLimit("STORAGE A(65535), B(65535)\nY = A(1) + B(1)\nPRINT A(1-" + half + "), B(1-" + half +
                  ")\nEND\n",
              DiagCode::ArrayTooLarge, 3, 14 + static_cast<std::uint32_t>(half.size()));
}

// E1026: what all the data and output cards name together, at the first
// card past kMaxTotalArrayElements; the cards after it are not read.
TEST(Limits, NamesOnAllCardsBeyondTheTotalAreE1026AtTheCardThatPassesIt) {
  const std::size_t per_card = lang::kMaxArrayElements;
  const std::size_t fit = lang::kMaxTotalArrayElements / per_card;
  const std::string size = std::to_string(per_card);
  std::string text = "STORAGE A(" + size + ")\nY = A(1)\n";
  text += Repeat("PRINT A(1-" + size + ")\n", fit + 3);
  text += "END\n";
  ExpectLimit(text, DiagCode::ArrayTooLarge, static_cast<std::uint32_t>(3 + fit), 1);
}

// A repeat count on a data card is bounded too: 70000*1. would be 70000
// values (E1011, at the count).
TEST(Limits, ARepeatCountBeyondTheLimitIsE1011AtTheCount) {
  ExpectLimit("PARAM K=(1.0, 70000*1.0)\nY = K\nEND\n", DiagCode::BadDataValue, 1, 15);
  // A count too long for any integer type is the same error, not an exception.
  ExpectLimit("PARAM K=(1.0, 99999999999999999999*1.0)\nY = K\nEND\n", DiagCode::BadDataValue, 1, 15);
}

}  // namespace
}  // namespace intgrl
