// The inliner behind InlineCalls (inline_calls.h): copies of the FORTRAN
// subprograms put where the model and the subprograms call them.
//   inline_calls.cpp      CALL of a SUBROUTINE; the copy of a body (names,
//                         labels, DATA)
//   inline_functions.cpp  references to a FUNCTION in expressions: the
//                         function's copy runs before the statement that
//                         uses its value
//   fortran_arrays.cpp    elements of multi-dimensional arrays and arrays
//                         with lower bounds, column-major in one STORAGE array
//   fortran_characters.cpp  CHARACTER values: one STORAGE slot per character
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
  std::map<std::string, long> char_lengths;  // CHARACTER name -> the length of one value in this copy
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

// An actual argument of a CALL: a name (the caller's variable or array,
// renamed), or a quoted string (FST's STRING arguments).
struct Actual {
  std::string name;
  bool is_string = false;
  std::string text;       // the string
  long char_length = -1;  // a CHARACTER name's length (of one element); -1: not CHARACTER
  SourceSpan span;
};

// Characters stored in a STORAGE array: `length` slots from element `first`.
struct CharRun {
  std::string array;
  ExprPtr first;
  long length = 0;
};

// S(I:J) whose length is not known when the copy is made: positions
// `lower`..`upper` (INTEGER expressions) of the value `base`.
struct DynamicSubstring {
  CharRun base;
  ExprPtr lower, upper;
  SourceSpan span;
};

// A whole number (INTEGER) constant, and a op b (+, -, *) folded when both
// are whole numbers (fortran_arrays.cpp).
bool IsWhole(const Expr& e);
ExprPtr WholeNumber(double v, SourceSpan at);
ExprPtr FoldInteger(TokenKind op, ExprPtr a, ExprPtr b);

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
  std::vector<StmtPtr> Expand(const std::string& name, const std::vector<Actual>& actuals, SourceSpan at,
                              SourceSpan call, int depth);
  // A dummy argument's actual: the name, or (a string) a local holding it.
  void BindActual(Copy& c, const Target& dummy, const Actual& a, std::vector<StmtPtr>& out);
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

  // ---- fortran_characters.cpp ----
  bool IsCharacter(const Expr& e, const Copy& c) const;
  // ADJUSTL, LGE, ... : an error naming it, and true.
  bool RefusedCharacterFunction(const Expr& e, const Copy& c);
  // The length of one value of CHARACTER name `n` of the copy.
  long CharLength(const Copy& c, const std::string& n) const;
  // A local CHARACTER variable or array: its STORAGE array.
  void DeclareCharacter(Copy& c, const std::string& name);
  // A dummy CHARACTER argument: its length from the actual's.
  void BindCharacterDummy(Copy& c, const std::string& dummy, long actual_length, SourceSpan at);
  // A CHARACTER dummy given a value, not a variable (a quoted string, or
  // an expression passed to a FUNCTION): a local holds `codes`, set in `out`
  // before the copy's statements.
  void HoldCharacters(Copy& c, const std::string& dummy, std::vector<ExprPtr> codes, SourceSpan at,
                      std::vector<StmtPtr>& out);
  // `local` (a STORAGE array of `codes.size()` slots) set to `codes`.
  void StoreCodes(const std::string& local, const std::vector<ExprPtr>& codes, SourceSpan at, SourceSpan call,
                  const std::string& text, std::vector<StmtPtr>& out);
  // The character codes of CHARACTER expression `e`; `trimmed` (if given)
  // allows TRIM at the top and receives the length written, LEN_TRIM.
  std::vector<ExprPtr> Characters(const Expr& e, Copy& c, FunctionValues& needs, int depth, ExprPtr* trimmed = nullptr);
  // A CHARACTER variable, array element or substring of them. A substring
  // whose length is not known is an error, or (given `dynamic`) put there.
  std::optional<CharRun> RunOf(const Expr& e, Copy& c, FunctionValues& needs, int depth,
                               std::optional<DynamicSubstring>* dynamic = nullptr);
  // Its characters in the base's length, blanks past its end.
  std::vector<ExprPtr> DynamicCharacters(const DynamicSubstring& d);
  // S(I:J) = value: each position of the base between I and J, a statement.
  void AssignDynamic(const DynamicSubstring& d, std::vector<ExprPtr> value, const Stmt& s, Copy& c,
                     std::vector<StmtPtr>& statements);
  std::vector<ExprPtr> RunCharacters(const CharRun& run, SourceSpan at);
  // A relation between CHARACTER values, blank-padded.
  ExprPtr CompareCharacters(const Expr& e, Copy& c, FunctionValues& needs, int depth);
  // LEN, ICHAR, INDEX, LEN_TRIM of CHARACTER arguments; null if `e` is none of them.
  ExprPtr CharacterFunction(const Expr& e, Copy& c, FunctionValues& needs, int depth);
  // The arguments of a WRITE's FSTWRT call, its CHARACTER values expanded.
  ExprPtr CopyWriteCall(const Expr& e, Copy& c, FunctionValues& needs, int depth);
  // `S = ...` for a CHARACTER target: one assignment per character. False
  // if `s` is not one.
  bool CopyCharacterAssignment(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth);

  // ---- inline_functions.cpp ----
  // DEFINE_FUNCTION cards against the FUNCTIONs after STOP.
  void CheckFunctionInterfaces();
  // `e` with c's names; a reference to a user FUNCTION becomes the name of
  // its result, its copy appended to `needs`.
  ExprPtr CopyExpr(const Expr& e, Copy& c, FunctionValues& needs, int depth);
  // `char_length` is null where a number is expected; for a reference to a
  // CHARACTER FUNCTION it holds the length the caller declares for it (-1:
  // none) and receives the result's.
  ExprPtr ExpandFunction(const Subprogram& f, const Expr& call, Copy& c, FunctionValues& needs, int depth,
                         long* char_length = nullptr);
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
  int char_temps_ = 0;  // ZZCHn: the right sides of CHARACTER assignments that overlap their target
};

}  // namespace intgrl::lang::fst
