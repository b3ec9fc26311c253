// A metric's expression, ready to evaluate on the slots of an output point.
//
// The expression is parsed by the listing's parser (lang/expression_text.h)
// and evaluated with the listing's arithmetic: integer constants and FIXED
// variables are INTEGERs (1/2 is 0), X**2 is a multiplication, a relation
// or .AND. is 1 or 0, and a call is one of the FORTRAN intrinsics the
// listing may call (stdlib/functions.def) or an element of one of its
// arrays, A(3). Names are the listing's variables, TIME (by its RENAME name)
// among them. Functional blocks (INTGRL, DELAY, ...) keep state and are not
// allowed.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "runtime/compile/program.h"
#include "stdlib/functions.h"

namespace intgrl::sweep {

class MetricExpr {
 public:
  // Resolves `e` against `program`; empty, with errors reported, if it names
  // something the listing does not have.
  static std::optional<MetricExpr> Compile(const lang::Expr& e, const runtime::Program& program,
                                           lang::DiagnosticSink& diags);

  // The value at one output point.
  double Evaluate(double time, const double* slots) const;
  // A value that needs no run: the expression reads no variable.
  bool constant() const { return constant_; }

 private:
  enum class NodeKind { Number, Slot, Negate, Not, Binary, Intrinsic };
  struct Node {
    NodeKind kind = NodeKind::Number;
    double number = 0.0;
    std::uint32_t slot = 0;
    lang::TokenKind op = lang::TokenKind::End;
    bool integer = false;
    const stdlib::Intrinsic* intrinsic = nullptr;
    std::vector<int> args;  // node indices
  };
  int Add(const lang::Expr& e, const runtime::Program& program, lang::DiagnosticSink& diags);
  double Eval(int node, double time, const double* slots) const;

  std::vector<Node> nodes_;
  int root_ = -1;
  bool constant_ = true;
};

}  // namespace intgrl::sweep
