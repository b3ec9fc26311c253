// The inliner behind InlineCalls (inline_calls.h): copies of the FORTRAN
// subprograms put where the model and the subprograms call them.
//   inline_calls.cpp      CALL of a SUBROUTINE; the copy of a body (names,
//                         labels, DATA)
//   inline_functions.cpp  references to a FUNCTION in expressions: the
//                         function's copy runs before the statement that
//                         uses its value
//   fortran_arrays.cpp    elements of multi-dimensional arrays and arrays
//                         with lower bounds, column-major in one STORAGE array
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/fst/fst_cards.h"
#include "lang/fst/fst_setup.h"

namespace intgrl::lang::fst {

// What one copy of a subprogram puts in place of each name. A copy without
// a subprogram stands for the model's own statements: names stay.
struct Copy {
  const Subprogram* sub = nullptr;
  std::map<std::string, std::string> names;  // dummy -> actual, local -> SUB.LOCAL
  std::string prefix;                        // "SUB." or "SUB#2."
  int label_offset = 0;
  SourceSpan call;                           // the CALL or reference in the model
};

// What the statement that references FUNCTIONs needs first: the copies of
// the functions, their results (FUNCTION.NAME), and the model's variables
// passed to them by reference.
struct FunctionValues {
  std::vector<StmtPtr> statements;
  std::vector<Target> results;
  std::vector<Target> references;
};

// FORTRAN 77 subprograms cannot call themselves; copies nest at most so deep.
inline constexpr int kMaxCallDepth = 32;

class Inliner {
 public:
  Inliner(Listing& listing, const FstSetup& setup, const std::vector<CallSite>& calls, DiagnosticSink& diags)
      : listing_(listing), setup_(setup), calls_(calls), diags_(diags) {}

  void Run();

 private:
  // ---- inline_calls.cpp ----
  void VisitModel(std::vector<StmtPtr>& list, bool sorted);
  void UserCall(const Stmt& s, bool sorted, std::vector<StmtPtr>& out);
  const CallSite* SiteAt(SourceLoc loc) const;
  // A fresh copy of `sub`: its prefix (SUB. or SUB#n.) and label offset.
  Copy StartCopy(const Subprogram& sub, SourceSpan call);
  bool TooDeep(int depth, SourceSpan at);
  std::vector<StmtPtr> Expand(const std::string& name, const std::vector<std::string>& actuals, SourceSpan at,
                              SourceSpan call, int depth);
  bool IsDummy(const Copy& c, const std::string& n) const;
  void DeclareLocals(Copy& c);
  void CheckActualArray(const Copy& c, const std::string& dummy, const FortranArray& array);
  void MarkInteger(const std::string& local, SourceSpan span);
  std::string Rename(const Copy& c, const std::string& n);
  bool IsArrayName(const Copy& c, const std::string& n) const;
  void AssignData(Copy& c, std::vector<StmtPtr>& out);
  int MoveLabel(int label, const Copy& c) const;
  void CheckNotData(const Copy& c, const Target& t);
  void CopyStmt(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth);
  void CopyCall(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth);

  // ---- fortran_arrays.cpp ----
  // A(I, J) read in a subprogram: the STORAGE element its bounds give.
  ExprPtr CopyElement(const Expr& e, Copy& c, FunctionValues& needs, int depth);
  // The subscript of `array(index) = ...` (index the element reference
  // itself when there are several subscripts) as the STORAGE element.
  ExprPtr CopyElementIndex(const std::string& array, const Expr& index, Copy& c, FunctionValues& needs, int depth);
  ExprPtr ElementNumber(const std::string& array, const FortranArray& a, const std::vector<const Expr*>& subscripts,
                        SourceSpan at, Copy& c, FunctionValues& needs, int depth);

  // ---- inline_functions.cpp ----
  // DEFINE_FUNCTION cards against the FUNCTIONs after STOP.
  void CheckFunctionInterfaces();
  // `e` with c's names; a reference to a user FUNCTION becomes the name of
  // its result, its copy appended to `needs`.
  ExprPtr CopyExpr(const Expr& e, Copy& c, FunctionValues& needs, int depth);
  ExprPtr ExpandFunction(const Subprogram& f, const Expr& call, Copy& c, FunctionValues& needs, int depth);
  void CheckAgainstDefinition(const Subprogram& f, const Expr& call);
  // The expressions of `s` (its names still the subprogram's) given c's
  // names, its FUNCTION references taken out: what must run before it is
  // returned; what an ELSE IF condition needs runs only when it is reached.
  FunctionValues TakeOutReferences(Stmt& s, Copy& c, int depth);
  // `before`, then `s`, appended to `out`.
  void Place(std::vector<StmtPtr> before, StmtPtr s, std::vector<StmtPtr>& out);
  // A statement of the model itself (no subprogram's names).
  void ModelStatement(StmtPtr s, bool sorted, std::vector<StmtPtr>& out);

  Listing& listing_;
  const FstSetup& setup_;
  const std::vector<CallSite>& calls_;
  DiagnosticSink& diags_;
  std::map<std::string, int> instances_;
  std::set<std::string> integers_;
  std::set<std::string> undeclared_;  // reported once per copy
  int copies_ = 0;
};

}  // namespace intgrl::lang::fst
