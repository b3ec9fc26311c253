// Arrays of FORTRAN subprograms (inliner.h): up to 7 dimensions with
// lower:upper bounds, stored as FORTRAN stores them, column-major (the first
// subscript varies fastest), in one STORAGE array of the model (a local) or
// in the actual argument's array (a dummy: adjustable bounds are the copied
// dummy arguments, so the same storage is seen through the dummy's shape, as
// FORTRAN's sequence association has it). A(s1, ..., sn) is element
//   1 + (s1 - l1) + e1 * ((s2 - l2) + e2 * (... + e(n-1) * (sn - ln)))
// with ek = uk - lk + 1. Subscripts are checked against the whole array (at
// run time, E1060), not dimension by dimension.
#include "lang/ast_util.h"
#include "lang/fst/inliner.h"

namespace intgrl::lang::fst {
namespace {

// The declaration of a subprogram's array, or null (the model's arrays are
// one-dimensional STORAGE arrays).
const FortranArray* DeclaredArray(const Copy& c, const std::string& name) {
  if (c.sub == nullptr) return nullptr;
  auto it = c.sub->arrays.find(name);
  return it == c.sub->arrays.end() ? nullptr : &it->second;
}

}  // namespace

bool IsWhole(const Expr& e) { return e.kind == ExprKind::Number && e.is_integer; }

ExprPtr WholeNumber(double v, SourceSpan at) {
  ExprPtr n = MakeNumber(v, at);
  n->is_integer = true;
  return n;
}

// a op b, folded when both are whole numbers.
ExprPtr FoldInteger(TokenKind op, ExprPtr a, ExprPtr b) {
  if (IsWhole(*a) && IsWhole(*b)) {
    double x = a->number, y = b->number;
    double v = op == TokenKind::Plus ? x + y : op == TokenKind::Minus ? x - y : x * y;
    return WholeNumber(v, a->span);
  }
  if ((op == TokenKind::Minus || op == TokenKind::Plus) && IsWhole(*b) && b->number == 0) return a;
  if (op == TokenKind::Star && IsWhole(*a) && a->number == 1) return b;
  return MakeBinary(op, std::move(a), std::move(b));
}

ExprPtr Inliner::ElementNumber(const std::string& array, const FortranArray& a,
                               const std::vector<const Expr*>& subscripts, SourceSpan at, Copy& c,
                               FunctionValues& needs, int depth) {
  if (subscripts.size() != a.dims.size()) {
    diags_.report(DiagCode::FortranSyntax, at,
                  array + " has " + std::to_string(a.dims.size()) + " dimension" + (a.dims.size() == 1 ? "" : "s") +
                      "; " + std::to_string(subscripts.size()) + " subscripts are given")
        .notes.push_back(DiagNote{a.span, "its declaration"});
    return WholeNumber(1, at);
  }
  if (a.is_plain()) return CopyExpr(*subscripts[0], c, needs, depth);
  auto lower = [&](std::size_t k) {
    return a.dims[k].lower ? CopyExpr(*a.dims[k].lower, c, needs, depth) : WholeNumber(1, at);
  };
  ExprPtr offset;  // of subscripts k.. within their dimensions, from the last inwards
  for (std::size_t k = a.dims.size(); k-- > 0;) {
    const Expr& s = *subscripts[k];
    // FORTRAN converts each subscript to INTEGER before it is combined.
    bool integer = IsWhole(s) || (s.kind == ExprKind::Name && c.sub->TypeOf(s.name) == FortranType::Integer);
    ExprPtr value = CopyExpr(s, c, needs, depth);
    if (!integer) {
      std::vector<ExprPtr> args;
      args.push_back(std::move(value));
      value = MakeCall("INT", std::move(args), s.span);
    }
    ExprPtr term = FoldInteger(TokenKind::Minus, std::move(value), lower(k));
    if (offset) {
      ExprPtr extent = FoldInteger(TokenKind::Plus, FoldInteger(TokenKind::Minus, CopyExpr(*a.dims[k].upper, c, needs, depth), lower(k)),
                            WholeNumber(1, at));
      term = FoldInteger(TokenKind::Plus, std::move(term), FoldInteger(TokenKind::Star, std::move(extent), std::move(offset)));
    }
    offset = std::move(term);
  }
  return FoldInteger(TokenKind::Plus, std::move(offset), WholeNumber(1, at));
}

ExprPtr Inliner::CopyElement(const Expr& e, Copy& c, FunctionValues& needs, int depth) {
  ExprPtr out = CloneExpr(e);
  out->args.clear();
  out->name = Rename(c, e.name);
  const FortranArray* declared = DeclaredArray(c, e.name);
  if (declared == nullptr) {
    for (const ExprPtr& a : e.args) out->args.push_back(CopyExpr(*a, c, needs, depth));
    return out;
  }
  std::vector<const Expr*> subscripts;
  for (const ExprPtr& a : e.args) subscripts.push_back(a.get());
  out->args.push_back(ElementNumber(e.name, *declared, subscripts, e.span, c, needs, depth));
  return out;
}

ExprPtr Inliner::CopyElementIndex(const std::string& array, const Expr& index, Copy& c, FunctionValues& needs,
                                  int depth) {
  const FortranArray* declared = DeclaredArray(c, array);
  if (declared == nullptr) return CopyExpr(index, c, needs, depth);
  std::vector<const Expr*> subscripts;
  if (index.kind == ExprKind::Call && index.name == array && index.args.size() > 1) {
    for (const ExprPtr& a : index.args) subscripts.push_back(a.get());
  } else {
    subscripts.push_back(&index);
  }
  return ElementNumber(array, *declared, subscripts, index.span, c, needs, depth);
}

}  // namespace intgrl::lang::fst
