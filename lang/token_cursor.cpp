// The token cursor used by the statement, card and expression parsers.
#include "lang/parser_internal.h"

#include "lang/limits.h"

namespace intgrl::lang {

TokenCursor::TokenCursor(LocatedText text, DiagnosticSink& diags)
    : text_(std::move(text)), diags_(diags) {
  tokens_ = Lex(text_.text);
}

const Token& TokenCursor::peek(std::size_t ahead) const {
  std::size_t i = pos_ + ahead;
  return i < tokens_.size() ? tokens_[i] : tokens_.back();
}

const Token& TokenCursor::next() {
  const Token& t = peek();
  if (pos_ + 1 < tokens_.size()) ++pos_;
  return t;
}

bool TokenCursor::accept(TokenKind kind) {
  if (!at(kind)) return false;
  next();
  return true;
}

bool TokenCursor::expect(TokenKind kind, const char* what) {
  if (accept(kind)) return true;
  std::string message = std::string("expected ") + what + ", found ";
  if (at_end()) {
    message += "end of statement";
  } else {
    message += '\'';
    message += peek().text;
    message += '\'';
  }
  error(DiagCode::Syntax, message);
  return false;
}

bool TokenCursor::Deeper() {
  if (++depth_ <= kMaxExpressionDepth) return true;
  error(DiagCode::NestingTooDeep, "the expression nests more than " +
                                      std::to_string(kMaxExpressionDepth) +
                                      " levels deep (parentheses, operators, calls); split it");
  return false;
}

SourceSpan TokenCursor::span(const Token& t) const { return text_.span(t.offset, t.end()); }

void TokenCursor::error(DiagCode code, const std::string& message) { error_at(code, peek(), message); }

void TokenCursor::error_at(DiagCode code, const Token& t, const std::string& message) {
  error_at_span(code, span(t), message);
}

void TokenCursor::error_at_span(DiagCode code, SourceSpan span, const std::string& message) {
  if (failed_) return;
  failed_ = true;
  diags_.report(code, span, message);
}

}  // namespace intgrl::lang
