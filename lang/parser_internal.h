// Internal to lang/: the token cursor shared by the parser's files.
// Not part of intgrl's interface; include only from lang/*parser*.cpp.
#pragma once

#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/diagnostic.h"
#include "lang/lexer.h"

namespace intgrl::lang {

// Tokens of one card's squeezed text, with diagnostics located in it.
class TokenCursor {
 public:
  TokenCursor(LocatedText text, DiagnosticSink& diags);

  const Token& peek(std::size_t ahead = 0) const;
  const Token& next();
  bool at(TokenKind kind) const { return peek().kind == kind; }
  bool at_end() const { return at(TokenKind::End); }
  bool accept(TokenKind kind);
  // Consumes a token of `kind` or reports "expected <what>" and returns false.
  bool expect(TokenKind kind, const char* what);

  SourceSpan span(const Token& t) const;
  SourceSpan span(std::size_t begin, std::size_t end) const { return text_.span(begin, end); }
  const LocatedText& text() const { return text_; }
  DiagnosticSink& diags() { return diags_; }

  // Reports an error at the current token, once per card (later errors on a
  // card are usually consequences of the first).
  void error(DiagCode code, const std::string& message);
  void error_at(DiagCode code, const Token& t, const std::string& message);
  void error_at_span(DiagCode code, SourceSpan span, const std::string& message);
  bool failed() const { return failed_; }

  // Expression depth (lang/limits.h): one level more, false (and E1024,
  // once) beyond kMaxExpressionDepth. DepthScope puts the depth back.
  bool Deeper();
  int depth() const { return depth_; }
  void set_depth(int depth) { depth_ = depth; }

 private:
  LocatedText text_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  DiagnosticSink& diags_;
  bool failed_ = false;
  int depth_ = 0;
};

// One level of the expression parser's recursion (a parenthesis, an
// argument list, a sign, .NOT.), so that deep nesting is E1024 and not a
// stack overflow. Chains (A+B+C...) are built by loops; their depth is
// checked on the finished tree (ParseExpression).
class DepthScope {
 public:
  explicit DepthScope(TokenCursor& cur) : cur_(cur), saved_(cur.depth()) {}
  ~DepthScope() { cur_.set_depth(saved_); }
  DepthScope(const DepthScope&) = delete;
  DepthScope& operator=(const DepthScope&) = delete;
  bool Deeper() { return cur_.Deeper(); }

 private:
  TokenCursor& cur_;
  int saved_;
};

// expr_parser.cpp
ExprPtr ParseExpression(TokenCursor& cur);

// Reads a signed numeric literal; false (and an error) if there is none.
bool ParseSignedNumber(TokenCursor& cur, double& value, bool& is_integer);

// Converts FORTRAN number text (1.E-3, 2D0, .5) to a double.
double NumberValue(std::string_view text);

}  // namespace intgrl::lang
