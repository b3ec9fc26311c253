// AST copying and construction.
#include "lang/ast_util.h"

namespace intgrl::lang {

ExprPtr CloneExpr(const Expr& e) {
  auto out = std::make_unique<Expr>();
  out->kind = e.kind;
  out->span = e.span;
  out->number = e.number;
  out->is_integer = e.is_integer;
  out->name = e.name;
  out->op = e.op;
  for (const ExprPtr& a : e.args) out->args.push_back(CloneExpr(*a));
  return out;
}

StmtPtr CloneStmt(const Stmt& s) {
  auto out = std::make_unique<Stmt>();
  out->kind = s.kind;
  out->span = s.span;
  out->label = s.label;
  out->text = s.text;
  out->targets = s.targets;
  if (s.value) out->value = CloneExpr(*s.value);
  if (s.index) out->index = CloneExpr(*s.index);
  if (s.condition) out->condition = CloneExpr(*s.condition);
  for (const StmtPtr& b : s.body) out->body.push_back(CloneStmt(*b));
  for (const IfBranch& br : s.branches) {
    IfBranch copy{br.condition ? CloneExpr(*br.condition) : nullptr, br.span, {}};
    for (const StmtPtr& b : br.body) copy.body.push_back(CloneStmt(*b));
    out->branches.push_back(std::move(copy));
  }
  out->goto_target = s.goto_target;
  out->target_span = s.target_span;
  out->expanded_at = s.expanded_at;
  out->block_name = s.block_name;
  for (const ExprPtr& a : s.args) out->args.push_back(CloneExpr(*a));
  out->labels = s.labels;
  out->inputs = s.inputs;
  return out;
}

ExprPtr MakeNumber(double value, SourceSpan span) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Number;
  e->number = value;
  e->span = span;
  return e;
}

ExprPtr MakeName(const std::string& name, SourceSpan span) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Name;
  e->name = name;
  e->span = span;
  return e;
}

ExprPtr MakeBinary(TokenKind op, ExprPtr lhs, ExprPtr rhs) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Binary;
  e->op = op;
  e->span = lhs->span;
  e->args.push_back(std::move(lhs));
  e->args.push_back(std::move(rhs));
  return e;
}

ExprPtr MakeCall(const std::string& name, std::vector<ExprPtr> args, SourceSpan span) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Call;
  e->name = name;
  e->span = span;
  e->args = std::move(args);
  return e;
}

StmtPtr MakeAssignment(const std::string& target, ExprPtr value, SourceSpan span,
                       const std::string& text) {
  auto s = std::make_unique<Stmt>();
  s->kind = StmtKind::Assign;
  s->span = span;
  s->text = text;
  s->targets.push_back(Target{target, span});
  s->value = std::move(value);
  return s;
}

}  // namespace intgrl::lang
