// Unit tests for the lexer (lang/lexer.*): squeezed statement text -> tokens.
//
// Covers every FORTRAN number form (10., .5, 1.E-3, 1.5E+06, 2D0, integers),
// the dot rule (`1.LT.2` is 1 .LT. 2 but `1.E5` is a number), the dotted
// logical operators and constants, `**` against `*`, strings, and illegal
// characters, which become Error tokens without stopping the lexer. The
// lexer's input is already blank-free and upper case (card_reader.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lang/lexer.h"

namespace intgrl::lang {
namespace {

// "kind:text" for literals and names, the bare text for operators.
std::string Describe(const Token& t) {
  std::string text(t.text);
  switch (t.kind) {
    case TokenKind::Name: return "name:" + text;
    case TokenKind::Integer: return "int:" + text;
    case TokenKind::Real: return "real:" + text;
    case TokenKind::String: return "str:" + text;
    case TokenKind::Error: return "error:" + text;
    default: return text;
  }
}

// All tokens but the final End, which is checked separately.
std::vector<std::string> LexAll(std::string_view text) {
  std::vector<Token> tokens = Lex(text);
  EXPECT_FALSE(tokens.empty());
  EXPECT_EQ(tokens.back().kind, TokenKind::End);
  EXPECT_EQ(tokens.back().offset, text.size());
  std::vector<std::string> out;
  for (std::size_t i = 0; i + 1 < tokens.size(); ++i) out.push_back(Describe(tokens[i]));
  return out;
}

struct LexCase {
  const char* input;
  std::vector<std::string> expected;
};

TEST(Lexer, Numbers) {
  const LexCase cases[] = {
      {"10.", {"real:10."}},
      {".5", {"real:.5"}},
      {"0.05", {"real:0.05"}},
      {"1.E-3", {"real:1.E-3"}},
      {"1.E-11", {"real:1.E-11"}},
      {"2.E+04", {"real:2.E+04"}},
      {"1.5E+06", {"real:1.5E+06"}},
      {"1E5", {"real:1E5"}},
      {"1.E5", {"real:1.E5"}},
      {"2D0", {"real:2D0"}},
      {"1.5D-3", {"real:1.5D-3"}},
      {"5", {"int:5"}},
      {"1000", {"int:1000"}},
      // An exponent letter without digits is not part of the number.
      {"2*E", {"int:2", "*", "name:E"}},
      {"3.*DELT", {"real:3.", "*", "name:DELT"}},
  };
  for (const LexCase& c : cases) {
    SCOPED_TRACE(c.input);
    EXPECT_EQ(LexAll(c.input), c.expected);
  }
}

TEST(Lexer, DotAfterDigitsIsAFractionUnlessItStartsAnOperator) {
  const LexCase cases[] = {
      {"1.LT.2", {"int:1", ".LT.", "int:2"}},
      {"1.EQ.2", {"int:1", ".EQ.", "int:2"}},
      {"1..LT.2.", {"real:1.", ".LT.", "real:2."}},
      {"1.E5.GT.X", {"real:1.E5", ".GT.", "name:X"}},
      {"TIME.GE.TCOUNT", {"name:TIME", ".GE.", "name:TCOUNT"}},
      {"X.NE.0.5", {"name:X", ".NE.", "real:0.5"}},
      {"A.LE.B.AND.C.GT.D", {"name:A", ".LE.", "name:B", ".AND.", "name:C", ".GT.", "name:D"}},
  };
  for (const LexCase& c : cases) {
    SCOPED_TRACE(c.input);
    EXPECT_EQ(LexAll(c.input), c.expected);
  }
}

TEST(Lexer, LogicalOperatorsAndConstants) {
  const LexCase cases[] = {
      {".AND.", {".AND."}},
      {".OR.", {".OR."}},
      {".NOT.", {".NOT."}},
      {".TRUE.", {".TRUE."}},
      {".FALSE.", {".FALSE."}},
      {"A.AND..NOT.B.OR..TRUE.", {"name:A", ".AND.", ".NOT.", "name:B", ".OR.", ".TRUE."}},
  };
  for (const LexCase& c : cases) {
    SCOPED_TRACE(c.input);
    EXPECT_EQ(LexAll(c.input), c.expected);
  }
  // The kinds, not only the text.
  std::vector<Token> t = Lex(".AND..OR..NOT..TRUE..FALSE..LT..LE..EQ..NE..GT..GE.");
  const TokenKind kinds[] = {TokenKind::And, TokenKind::Or, TokenKind::Not, TokenKind::True,
                             TokenKind::False, TokenKind::Lt, TokenKind::Le, TokenKind::Eq,
                             TokenKind::Ne, TokenKind::Gt, TokenKind::Ge, TokenKind::End};
  ASSERT_EQ(t.size(), std::size(kinds));
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i].kind, kinds[i]) << i;
}

TEST(Lexer, OperatorsAndPunctuation) {
  const LexCase cases[] = {
      {"A**B", {"name:A", "**", "name:B"}},
      {"A*B", {"name:A", "*", "name:B"}},
      {"A***B", {"name:A", "**", "*", "name:B"}},
      {"A**-2", {"name:A", "**", "-", "int:2"}},
      {"Y=SIN(X1),Z/2+W", {"name:Y", "=", "name:SIN", "(", "name:X1", ")", ",", "name:Z", "/",
                           "int:2", "+", "name:W"}},
  };
  for (const LexCase& c : cases) {
    SCOPED_TRACE(c.input);
    EXPECT_EQ(LexAll(c.input), c.expected);
  }
  std::vector<Token> t = Lex("A**B*C");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[1].kind, TokenKind::Power);
  EXPECT_EQ(t[3].kind, TokenKind::Star);
}

TEST(Lexer, Strings) {
  const LexCase cases[] = {
      {"'SEC'", {"str:'SEC'"}},
      {"UNIT='S E C'", {"name:UNIT", "=", "str:'S E C'"}},
      {"\"RAD\"", {"str:\"RAD\""}},
      {"'A','B'", {"str:'A'", ",", "str:'B'"}},
  };
  for (const LexCase& c : cases) {
    SCOPED_TRACE(c.input);
    EXPECT_EQ(LexAll(c.input), c.expected);
  }
}

TEST(Lexer, IllegalCharactersBecomeErrorTokensAndLexingGoesOn) {
  const LexCase cases[] = {
      {"X$Y", {"name:X", "error:$", "name:Y"}},
      {"A@1", {"name:A", "error:@", "int:1"}},
      {"A.XY.B", {"name:A", "error:.", "name:XY", "error:.", "name:B"}},  // no .XY. operator
      {"'OPEN", {"error:'OPEN"}},                                          // unterminated string
  };
  for (const LexCase& c : cases) {
    SCOPED_TRACE(c.input);
    EXPECT_EQ(LexAll(c.input), c.expected);
  }
}

TEST(Lexer, OffsetsPointIntoTheText) {
  std::vector<Token> t = Lex("Y=A+1.5E+06");
  struct Expect {
    std::size_t offset;
    const char* text;
  };
  const Expect expected[] = {{0, "Y"}, {1, "="}, {2, "A"}, {3, "+"}, {4, "1.5E+06"}, {11, ""}};
  ASSERT_EQ(t.size(), std::size(expected));
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].offset, expected[i].offset) << i;
    EXPECT_EQ(t[i].text, expected[i].text) << i;
    EXPECT_EQ(t[i].end(), expected[i].offset + t[i].text.size());
  }
}

TEST(Lexer, EmptyTextIsJustEnd) {
  std::vector<Token> t = Lex("");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].kind, TokenKind::End);
}

}  // namespace
}  // namespace intgrl::lang
