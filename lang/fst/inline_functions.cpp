// References to user FUNCTION subprograms (inliner.h, docs/fst.md).
//
// FORTRAN evaluates F(X) where the expression stands; intgrl's register code
// has no calls, so the function's copy runs just before the statement that
// references it, and the reference becomes the copy's result, the local
// F.F (F#2.F for the second reference ...). In a subprogram the copy is
// spliced in before the statement; in a sorted section of the model it is a
// PROCEDURE of its own whose output is the result, so the sort places it
// before the statement (X = INTGRL(XI, F(X)) works). Arguments pass by
// reference: a name is the actual variable or array; any other expression
// is computed into the dummy's local (F.X) first.
#include <algorithm>

#include "lang/fst/fortran_character_syntax.h"

#include "lang/ast_util.h"
#include "lang/fst/inliner.h"

namespace intgrl::lang::fst {
namespace {

std::string KindName(ArgKind k) {
  switch (k) {
    case ArgKind::Input: return "INPUT";
    case ArgKind::Output: return "OUTPUT";
    case ArgKind::InputArray: return "INPUT_ARRAY";
    case ArgKind::IntegerInput: return "INTEGER_INPUT";
    case ArgKind::String: return "STRING";
  }
  return "";
}

bool IsRelation(TokenKind op) {
  return op == TokenKind::Lt || op == TokenKind::Le || op == TokenKind::Eq || op == TokenKind::Ne ||
         op == TokenKind::Gt || op == TokenKind::Ge;
}

// Branches from the last ELSE IF whose condition references a FUNCTION
// back to the first: each such branch and those after it become an IF
// inside an ELSE, after the statements its condition needs, so that a
// function is evaluated only when its ELSE IF is reached.
void NestElseIfs(Stmt& s, std::vector<FunctionValues>& needs) {
  for (std::size_t i = s.branches.size(); i-- > 1;) {
    if (needs[i].statements.empty()) continue;
    auto inner = std::make_unique<Stmt>();
    inner->kind = StmtKind::BlockIf;
    inner->span = s.branches[i].span;
    inner->text = s.text;
    inner->expanded_at = s.expanded_at;
    for (std::size_t k = i; k < s.branches.size(); ++k) inner->branches.push_back(std::move(s.branches[k]));
    s.branches.resize(i);
    IfBranch otherwise{nullptr, inner->span, std::move(needs[i].statements)};
    otherwise.body.push_back(std::move(inner));
    s.branches.push_back(std::move(otherwise));
  }
}

}  // namespace

void Inliner::CheckFunctionInterfaces() {
  for (const CallDef& def : setup_.functions) {
    const Subprogram* f = setup_.find_subprogram(def.name);
    if (f == nullptr || !f->is_function) {
      diags_.report(DiagCode::FstCall, def.span,
                    "DEFINE_FUNCTION " + def.name + ": no FUNCTION " + def.name + " follows STOP");
      continue;
    }
    if (def.kinds.size() != f->dummies.size()) {
      diags_.report(DiagCode::FstCall, def.span,
                    "DEFINE_FUNCTION " + def.name + " gives " + std::to_string(def.kinds.size()) +
                        " arguments; FUNCTION " + def.name + " has " + std::to_string(f->dummies.size()))
          .notes.push_back(DiagNote{f->span, "the FUNCTION"});
    }
  }
}

// A reference from the model against the DEFINE_FUNCTION card, if there is
// one (the card is optional: the FUNCTION after STOP defines the interface).
void Inliner::CheckAgainstDefinition(const Subprogram& f, const Expr& call) {
  const CallDef* def = setup_.find_function(f.name);
  if (def == nullptr || def->kinds.size() != f.dummies.size()) return;
  for (std::size_t i = 0; i < call.args.size() && i < def->kinds.size(); ++i) {
    const Expr& a = *call.args[i];
    ArgKind kind = def->kinds[i];
    bool array = a.kind == ExprKind::Name && IsArrayName(Copy{}, a.name);
    std::string problem;
    if (kind == ArgKind::InputArray && !array) problem = "is not an ARRAY of the model";
    if ((kind == ArgKind::Input || kind == ArgKind::IntegerInput) && array) problem = "is a whole array";
    if (kind == ArgKind::Output) problem = "is declared OUTPUT; a function's arguments are inputs";
    if (kind == ArgKind::String) {
      problem = "is declared STRING; a FUNCTION referenced in the model takes numbers and arrays (STRING arguments "
                "are supported for DEFINE_CALL)";
    }
    if (problem.empty()) continue;
    diags_.report(DiagCode::FstCall, a.span,
                  "argument " + std::to_string(i + 1) + " of " + f.name + " " + problem + " (DEFINE_FUNCTION says " +
                      KindName(kind) + ")")
        .notes.push_back(DiagNote{def->span, "the DEFINE_FUNCTION"});
  }
}

ExprPtr Inliner::ExpandFunction(const Subprogram& f, const Expr& call, Copy& c, FunctionValues& needs, int depth,
                                long* char_length) {
  // The model's reference is where every statement of the copy was expanded.
  SourceSpan site = c.sub != nullptr ? c.call : call.span;
  if (TooDeep(depth, call.span)) return MakeNumber(0.0, call.span);
  if (call.args.size() != f.dummies.size()) {
    diags_.report(DiagCode::ArgumentCount, call.span,
                  f.name + " is given " + std::to_string(call.args.size()) + " arguments; FUNCTION " + f.name +
                      " has " + std::to_string(f.dummies.size()))
        .notes.push_back(DiagNote{f.span, "the FUNCTION"});
    return MakeNumber(0.0, call.span);
  }
  if (c.sub == nullptr) CheckAgainstDefinition(f, call);
  const bool character = f.TypeOf(f.name) == FortranType::Character;
  if (character != (char_length != nullptr)) {
    diags_.report(DiagCode::FstCall, call.span,
                  character ? f.name + " is a CHARACTER FUNCTION: reference it where a CHARACTER value stands, in a "
                              "subprogram that declares it CHARACTER"
                            : f.name + " is not a CHARACTER FUNCTION; its value is a number")
        .notes.push_back(DiagNote{f.span, "the FUNCTION"});
    return MakeNumber(0.0, call.span);
  }
  Copy copy = StartCopy(f, site);
  if (character) {
    // CHARACTER*(*) FUNCTION F: the length the caller declares.
    std::optional<long> own = f.CharLength(f.name);
    if (!own && *char_length < 1) {
      diags_.report(DiagCode::FortranUnsupported, call.span,
                    "CHARACTER*(*) FUNCTION " + f.name + " takes its length from the caller's declaration, which "
                    "must be a constant length here");
      return MakeNumber(0.0, call.span);
    }
    copy.char_lengths[f.name] = own.value_or(*char_length);
    *char_length = copy.char_lengths[f.name];
  }
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    const std::string& dummy = f.dummies[i].name;
    const Expr& a = *call.args[i];
    const bool character = f.TypeOf(dummy) == FortranType::Character;
    if (a.kind == ExprKind::Name) {
      copy.names[dummy] = Rename(c, a.name);
      if (c.sub == nullptr) needs.references.push_back(Target{a.name, a.span});
      BindCharacterDummy(copy, dummy, IsCharacter(a, c) ? CharLength(c, a.name) : -1, a.span);
      continue;
    }
    if (character || IsCharacter(a, c)) {
      // A CHARACTER expression: computed into the dummy's local, as a number is.
      if (!character || !IsCharacter(a, c)) {
        BindCharacterDummy(copy, dummy, IsCharacter(a, c) ? 0 : -1, a.span);  // the mismatch, reported
        continue;
      }
      HoldCharacters(copy, dummy, Characters(a, c, needs, depth), a.span, needs.statements);
      continue;
    }
    if (f.arrays.contains(dummy)) {
      diags_.report(DiagCode::FstCall, a.span,
                    "FUNCTION " + f.name + " takes an array " + dummy + " here; pass it an array's name")
          .notes.push_back(DiagNote{f.dummies[i].span, "the array argument"});
      continue;
    }
    ExprPtr value = CopyExpr(a, c, needs, depth);
    std::string local = copy.prefix + dummy;
    copy.names[dummy] = local;
    if (f.TypeOf(dummy) == FortranType::Integer) MarkInteger(local, f.dummies[i].span);
    StmtPtr s = MakeAssignment(local, std::move(value), a.span, f.name + " argument " + dummy);
    s->expanded_at = site;
    needs.statements.push_back(std::move(s));
  }
  DeclareLocals(copy);
  AssignData(copy, needs.statements);
  for (const StmtPtr& s : f.body) CopyStmt(*s, copy, needs.statements, depth + 1);
  std::string result = Rename(copy, f.name);
  needs.results.push_back(Target{result, call.span});
  return MakeName(result, call.span);
}

ExprPtr Inliner::CopyExpr(const Expr& e, Copy& c, FunctionValues& needs, int depth) {
  bool element = e.kind == ExprKind::Call && (IsArrayName(c, e.name) || c.names.contains(e.name));
  if (c.sub != nullptr) {  // CHARACTER values (fortran_characters.cpp)
    if (e.kind == ExprKind::Call && e.name == kWriteBlock) return CopyWriteCall(e, c, needs, depth);
    if (RefusedCharacterFunction(e, c)) return MakeNumber(0.0, e.span);
    if (e.kind == ExprKind::Binary && IsRelation(e.op) && (IsCharacter(*e.args[0], c) || IsCharacter(*e.args[1], c))) {
      return CompareCharacters(e, c, needs, depth);
    }
    if (e.kind == ExprKind::Call && !element && setup_.find_subprogram(e.name) == nullptr) {
      if (ExprPtr value = CharacterFunction(e, c, needs, depth)) return value;
    }
    if (IsCharacter(e, c)) {
      diags_.report(DiagCode::FortranSyntax, e.span, "a CHARACTER value stands where a number is expected");
      return MakeNumber(0.0, e.span);
    }
  }
  if (e.kind == ExprKind::Call && !element) {
    // A FUNCTION of the file wins over an intrinsic of the same name.
    if (const Subprogram* f = setup_.find_subprogram(e.name)) {
      if (f->is_function) return ExpandFunction(*f, e, c, needs, depth);
      diags_.report(DiagCode::FortranUnsupported, e.span, e.name + " is a SUBROUTINE; use CALL " + e.name);
    }
  }
  if (element) return CopyElement(e, c, needs, depth);
  ExprPtr out = CloneExpr(e);
  out->args.clear();
  if (e.kind == ExprKind::Name) out->name = Rename(c, e.name);
  for (const ExprPtr& a : e.args) out->args.push_back(CopyExpr(*a, c, needs, depth));
  return out;
}

FunctionValues Inliner::TakeOutReferences(Stmt& s, Copy& c, int depth) {
  FunctionValues needs;
  // The index first, while the target still has the subprogram's name.
  if (s.index) s.index = CopyElementIndex(s.targets[0].name, *s.index, c, needs, depth);
  for (ExprPtr* e : {&s.value, &s.condition}) {
    if (*e) *e = CopyExpr(**e, c, needs, depth);
  }
  for (ExprPtr& a : s.args) a = CopyExpr(*a, c, needs, depth);
  std::vector<FunctionValues> branch_needs(s.branches.size());
  for (std::size_t i = 0; i < s.branches.size(); ++i) {
    IfBranch& br = s.branches[i];
    if (br.condition) br.condition = CopyExpr(*br.condition, c, i == 0 ? needs : branch_needs[i], depth);
  }
  NestElseIfs(s, branch_needs);
  return needs;
}

void Inliner::Place(std::vector<StmtPtr> before, StmtPtr s, std::vector<StmtPtr>& out) {
  if (before.empty() || s->label == 0) {
    for (StmtPtr& b : before) out.push_back(std::move(b));
    out.push_back(std::move(s));
    return;
  }
  // The statement number stays on the function copies and the statement
  // together (an IF with only an ELSE branch groups them): a GO TO to it
  // evaluates the functions again, and a DO ending at it ends after it.
  auto group = std::make_unique<Stmt>();
  group->kind = StmtKind::BlockIf;
  group->label = s->label;
  group->span = s->span;
  group->text = s->text;
  group->expanded_at = s->expanded_at;
  s->label = 0;
  IfBranch all{nullptr, s->span, std::move(before)};
  all.body.push_back(std::move(s));
  group->branches.push_back(std::move(all));
  out.push_back(std::move(group));
}

void Inliner::ModelStatement(StmtPtr s, bool sorted, std::vector<StmtPtr>& out) {
  VisitModel(s->body, false);
  for (IfBranch& br : s->branches) VisitModel(br.body, false);
  if (s->kind == StmtKind::Procedure) {
    out.push_back(std::move(s));
    return;
  }
  Copy model;
  FunctionValues needs = TakeOutReferences(*s, model, 0);
  if (needs.statements.empty() || !sorted) {
    Place(std::move(needs.statements), std::move(s), out);
    return;
  }
  // A sorted section: the copies are a PROCEDURE whose outputs are the
  // results, sorted like an assignment of them.
  auto procedure = std::make_unique<Stmt>();
  procedure->kind = StmtKind::Procedure;
  procedure->span = needs.results.back().span;
  procedure->block_name = needs.results.back().name.substr(0, needs.results.back().name.find_first_of(".#"));
  procedure->text = "PROCEDURE for the FUNCTION references of " + s->text;
  procedure->targets = std::move(needs.results);
  procedure->inputs = std::move(needs.references);
  procedure->body = std::move(needs.statements);
  out.push_back(std::move(procedure));
  out.push_back(std::move(s));
}

}  // namespace intgrl::lang::fst
