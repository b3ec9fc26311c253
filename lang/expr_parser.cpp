// The expression parser: FORTRAN precedence by recursive descent.
//
// Precedence, loosest first: .OR., .AND., .NOT., relations, + -, * /, **.
// `**` is right-associative and binds tighter than unary minus, so -A**2 is
// -(A**2) and A**B**C is A**(B**C). A sign directly after * / or ** (A*-B),
// which standard FORTRAN forbids, is accepted and applies to the factor.
#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "lang/limits.h"
#include "lang/parser_internal.h"

namespace intgrl::lang {
namespace {

ExprPtr ParseOr(TokenCursor& cur);

ExprPtr MakeBinary(TokenKind op, ExprPtr lhs, ExprPtr rhs) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Binary;
  e->op = op;
  e->span = lhs->span;
  if (rhs->span.loc.line == e->span.loc.line && rhs->span.loc.col >= e->span.loc.col) {
    e->span.length = rhs->span.loc.col + rhs->span.length - e->span.loc.col;
  }
  e->args.push_back(std::move(lhs));
  e->args.push_back(std::move(rhs));
  return e;
}

ExprPtr MakeUnary(TokenKind op, SourceSpan span, ExprPtr operand) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Unary;
  e->op = op;
  e->span = span;
  e->args.push_back(std::move(operand));
  return e;
}

// A placeholder after a syntax error, so callers never see null.
ExprPtr ErrorExpr(SourceSpan span) {
  auto e = std::make_unique<Expr>();
  e->span = span;
  return e;
}

// args -> expr { ',' expr }
void ParseArguments(TokenCursor& cur, Expr& call) {
  if (cur.accept(TokenKind::RParen)) return;
  do {
    call.args.push_back(ParseOr(cur));
  } while (cur.accept(TokenKind::Comma));
  cur.expect(TokenKind::RParen, "')' after the arguments");
}

// primary -> number | .TRUE. | .FALSE. | name [ '(' args ')' ] | '(' expr ')'
ExprPtr ParsePrimary(TokenCursor& cur) {
  const Token& t = cur.peek();
  auto e = std::make_unique<Expr>();
  e->span = cur.span(t);
  switch (t.kind) {
    case TokenKind::Integer:
    case TokenKind::Real:
      e->kind = ExprKind::Number;
      e->number = NumberValue(t.text);
      e->is_integer = t.kind == TokenKind::Integer;
      cur.next();
      return e;
    case TokenKind::True:
    case TokenKind::False:
      e->kind = ExprKind::Logical;
      e->number = t.kind == TokenKind::True ? 1.0 : 0.0;
      cur.next();
      return e;
    case TokenKind::Name:
      e->name = std::string(t.text);
      cur.next();
      e->kind = ExprKind::Name;
      if (cur.accept(TokenKind::LParen)) {
        e->kind = ExprKind::Call;
        ParseArguments(cur, *e);
      }
      return e;
    case TokenKind::LParen: {
      cur.next();
      ExprPtr inner = ParseOr(cur);
      cur.expect(TokenKind::RParen, "')'");
      return inner;
    }
    case TokenKind::Error:
      cur.error(DiagCode::IllegalCharacter, "illegal character '" + std::string(t.text) + "'");
      cur.next();
      return ErrorExpr(e->span);
    default:
      cur.error(DiagCode::Syntax, std::string("expected an operand, found ") +
                                      TokenKindName(t.kind));
      return ErrorExpr(e->span);
  }
}

ExprPtr ParseSignedFactor(TokenCursor& cur);

// power -> primary [ '**' signed-factor ]      (right-associative)
ExprPtr ParsePower(TokenCursor& cur) {
  ExprPtr base = ParsePrimary(cur);
  if (!cur.at(TokenKind::Power)) return base;
  DepthScope scope(cur);
  if (!scope.Deeper()) return base;
  cur.next();
  return MakeBinary(TokenKind::Power, std::move(base), ParseSignedFactor(cur));
}

// signed-factor -> ('+'|'-') signed-factor | power
ExprPtr ParseSignedFactor(TokenCursor& cur) {
  const Token& t = cur.peek();
  if (t.kind == TokenKind::Minus || t.kind == TokenKind::Plus) {
    TokenKind op = t.kind;
    SourceSpan span = cur.span(t);
    DepthScope scope(cur);
    if (!scope.Deeper()) return ErrorExpr(span);
    cur.next();
    return MakeUnary(op, span, ParseSignedFactor(cur));
  }
  return ParsePower(cur);
}

// term -> signed-factor { ('*'|'/') signed-factor }
ExprPtr ParseTerm(TokenCursor& cur) {
  ExprPtr lhs = ParsePower(cur);
  while (cur.at(TokenKind::Star) || cur.at(TokenKind::Slash)) {
    TokenKind op = cur.next().kind;
    lhs = MakeBinary(op, std::move(lhs), ParseSignedFactor(cur));
  }
  return lhs;
}

// additive -> ['+'|'-'] term { ('+'|'-') term }     (-A*B is -(A*B))
ExprPtr ParseAdditive(TokenCursor& cur) {
  ExprPtr lhs;
  const Token& first = cur.peek();
  if (first.kind == TokenKind::Minus || first.kind == TokenKind::Plus) {
    TokenKind op = first.kind;
    SourceSpan span = cur.span(first);
    cur.next();
    lhs = MakeUnary(op, span, ParseTerm(cur));
  } else {
    lhs = ParseTerm(cur);
  }
  while (cur.at(TokenKind::Plus) || cur.at(TokenKind::Minus)) {
    TokenKind op = cur.next().kind;
    lhs = MakeBinary(op, std::move(lhs), ParseTerm(cur));
  }
  return lhs;
}

bool IsRelational(TokenKind k) {
  return k == TokenKind::Lt || k == TokenKind::Le || k == TokenKind::Eq ||
         k == TokenKind::Ne || k == TokenKind::Gt || k == TokenKind::Ge;
}

// relation -> additive [ relop additive ]
ExprPtr ParseRelation(TokenCursor& cur) {
  ExprPtr lhs = ParseAdditive(cur);
  if (!IsRelational(cur.peek().kind)) return lhs;
  TokenKind op = cur.next().kind;
  return MakeBinary(op, std::move(lhs), ParseAdditive(cur));
}

// not -> '.NOT.' not | relation
ExprPtr ParseNot(TokenCursor& cur) {
  if (!cur.at(TokenKind::Not)) return ParseRelation(cur);
  DepthScope scope(cur);
  if (!scope.Deeper()) return ErrorExpr(cur.span(cur.peek()));
  SourceSpan span = cur.span(cur.next());
  return MakeUnary(TokenKind::Not, span, ParseNot(cur));
}

// and -> not { '.AND.' not }
ExprPtr ParseAnd(TokenCursor& cur) {
  ExprPtr lhs = ParseNot(cur);
  while (cur.accept(TokenKind::And)) lhs = MakeBinary(TokenKind::And, std::move(lhs), ParseNot(cur));
  return lhs;
}

// or -> and { '.OR.' and }
ExprPtr ParseOr(TokenCursor& cur) {
  DepthScope scope(cur);
  if (!scope.Deeper()) return ErrorExpr(cur.span(cur.peek()));
  ExprPtr lhs = ParseAnd(cur);
  while (cur.accept(TokenKind::Or)) lhs = MakeBinary(TokenKind::Or, std::move(lhs), ParseAnd(cur));
  return lhs;
}

// The depth of a tree, without recursion (it may be too deep to recurse).
int TreeDepth(const Expr& root) {
  int deepest = 0;
  std::vector<std::pair<const Expr*, int>> work{{&root, 1}};
  while (!work.empty()) {
    auto [e, depth] = work.back();
    work.pop_back();
    deepest = std::max(deepest, depth);
    for (const ExprPtr& a : e->args) work.emplace_back(a.get(), depth + 1);
  }
  return deepest;
}

// Frees a tree node by node: the recursive destructor could overflow the
// stack on a tree that is too deep.
void Dismantle(ExprPtr root) {
  std::vector<ExprPtr> work;
  work.push_back(std::move(root));
  while (!work.empty()) {
    ExprPtr e = std::move(work.back());
    work.pop_back();
    for (ExprPtr& a : e->args) work.push_back(std::move(a));
  }
}

}  // namespace

double NumberValue(std::string_view text) {
  std::string s(text);
  for (char& c : s) {
    if (c == 'D') c = 'E';  // 2D0: FORTRAN double-precision exponent
  }
  return std::strtod(s.c_str(), nullptr);
}

// Operator chains (A+B+C... is as deep as it is long) are checked here, on
// the finished tree, so every later pass that walks it recursively stays
// within kMaxExpressionDepth levels.
ExprPtr ParseExpression(TokenCursor& cur) {
  ExprPtr e = ParseOr(cur);
  if (TreeDepth(*e) <= kMaxExpressionDepth) return e;
  SourceSpan span = e->span;
  cur.error_at_span(DiagCode::NestingTooDeep, span,
                    "the expression nests more than " + std::to_string(kMaxExpressionDepth) +
                        " levels deep (parentheses, operators, calls); split it");
  Dismantle(std::move(e));
  return ErrorExpr(span);
}

bool ParseSignedNumber(TokenCursor& cur, double& value, bool& is_integer) {
  double sign = 1.0;
  if (cur.accept(TokenKind::Minus)) {
    sign = -1.0;
  } else {
    cur.accept(TokenKind::Plus);
  }
  const Token& t = cur.peek();
  if (t.kind != TokenKind::Integer && t.kind != TokenKind::Real) {
    cur.error(DiagCode::BadNumber, std::string("expected a number, found ") + TokenKindName(t.kind));
    return false;
  }
  value = sign * NumberValue(t.text);
  is_integer = t.kind == TokenKind::Integer;
  cur.next();
  return true;
}

}  // namespace intgrl::lang
