// Building and copying AST nodes, for the stages that rewrite statements
// (macro expansion, block expansion).
#pragma once

#include <string>

#include "lang/ast.h"

namespace intgrl::lang {

ExprPtr CloneExpr(const Expr& e);
StmtPtr CloneStmt(const Stmt& s);

ExprPtr MakeNumber(double value, SourceSpan span);
ExprPtr MakeName(const std::string& name, SourceSpan span);
ExprPtr MakeBinary(TokenKind op, ExprPtr lhs, ExprPtr rhs);
ExprPtr MakeCall(const std::string& name, std::vector<ExprPtr> args, SourceSpan span);
// target = value, as a new assignment with the given span and text.
StmtPtr MakeAssignment(const std::string& target, ExprPtr value, SourceSpan span,
                       const std::string& text);

// Generated names, ZZ1000, ZZ1001, ... counted across the program as CSMP
// III's translator does.
class NameGenerator {
 public:
  std::string Next() { return "ZZ" + std::to_string(next_++); }

 private:
  int next_ = 1000;
};

}  // namespace intgrl::lang
