// Inlining the FORTRAN subroutines into the model's CALLs (inline_calls.h).
#include "lang/fst/inline_calls.h"

#include "lang/ast_util.h"
#include "lang/fst/fortran.h"
#include "lang/fst/fortran_character_syntax.h"
#include "lang/fst/inliner.h"
#include "lang/limits.h"
#include "lang/statement_parser.h"

namespace intgrl::lang::fst {
namespace {

constexpr int kLabelStride = 1000000;  // per copy; a subprogram's labels stay below it

// Whether the checker sorts the sections of `kind` (lang/sema.cpp): TERMINAL
// never; in a DSL/VS listing only DERIVATIVE (DYNAMIC when there is none).
bool SegmentSorts(const Listing& listing, SegmentKind kind) {
  if (kind == SegmentKind::Terminal) return false;
  if (!listing.has_derivative && !listing.has_dslvs_cards) return true;
  return kind == (listing.has_derivative ? SegmentKind::Derivative : SegmentKind::Dynamic);
}

}  // namespace

void Inliner::Run() {
  CheckFunctionInterfaces();
  for (Segment& seg : listing_.segments) {
    bool sorts = SegmentSorts(listing_, seg.kind);
    for (Section& section : seg.sections) VisitModel(section.statements, section.sorted && sorts);
  }
}

// The model's statements: each CALL gets its subroutine's copy; references
// to FUNCTIONs are taken out (inline_functions.cpp).
void Inliner::VisitModel(std::vector<StmtPtr>& list, bool sorted) {
  std::vector<StmtPtr> out;
  for (StmtPtr& s : list) {
    if (IsUserCall(*s)) {
      UserCall(*s, sorted, out);
      continue;
    }
    const CallSite* site = s->kind == StmtKind::Procedure ? SiteAt(s->span.loc) : nullptr;
    if (site == nullptr) {
      ModelStatement(std::move(s), sorted, out);
      continue;
    }
    s->text = "CALL " + site->name;
    std::vector<Actual> actuals;
    for (const Target& a : site->args) {
      // A STRING argument stands quoted (fst_cards.cpp).
      bool quoted = !a.name.empty() && a.name[0] == '\'';
      actuals.push_back(Actual{quoted ? "" : a.name, quoted, quoted ? a.name.substr(1) : "", -1, a.span});
    }
    s->body = Expand(site->name, actuals, site->span, site->span, 0);
    out.push_back(std::move(s));
  }
  list = std::move(out);
}

// CALL SUB(A, B) written in the model (CSMP III, or FST inside an IF): in
// place in a PROCEDURE or a NOSORT section; a sorted section cannot place
// it (nothing says which arguments it sets).
void Inliner::UserCall(const Stmt& s, bool sorted, std::vector<StmtPtr>& out) {
  if (sorted) {
    diags_.report(DiagCode::FstCall, s.span,
                  "CALL " + s.block_name + " stands in a sorted section, where nothing says which of its "
                  "arguments it sets: put it in a PROCEDURE whose header names them (PROCEDURE Y = BLK(X)) "
                  "or in a NOSORT section");
    return;
  }
  Copy model;
  model.call = s.span;
  CopyCall(s, model, out, -1);
}

const CallSite* Inliner::SiteAt(SourceLoc loc) const {
  for (const CallSite& c : calls_) {
    if (c.at == loc) return &c;
  }
  return nullptr;
}

Copy Inliner::StartCopy(const Subprogram& sub, SourceSpan call) {
  Copy copy;
  copy.sub = &sub;
  copy.call = call;
  int instance = ++instances_[sub.name];
  copy.prefix = instance == 1 ? sub.name + "." : sub.name + "#" + std::to_string(instance) + ".";
  copy.label_offset = ++copies_ * kLabelStride;
  return copy;
}

bool Inliner::TooDeep(int depth, SourceSpan at) {
  if (depth < kMaxCallDepth) return false;
  diags_.report(DiagCode::FstCall, at, "subprogram calls nest more than " + std::to_string(kMaxCallDepth) +
                                           " deep here; FORTRAN 77 subprograms cannot call themselves");
  return true;
}

std::vector<StmtPtr> Inliner::Expand(const std::string& name, const std::vector<Actual>& actuals, SourceSpan at,
                                     SourceSpan call, int depth) {
  std::vector<StmtPtr> out;
  const Subprogram* sub = setup_.find_subprogram(name);
  if (sub == nullptr || sub->is_function) {
    diags_.report(DiagCode::FstCall, at,
                  sub ? name + " is a FUNCTION; CALL needs a SUBROUTINE"
                      : "CALL " + name + ": no SUBROUTINE " + name + " follows STOP");
    return out;
  }
  if (TooDeep(depth, at)) return out;
  if (actuals.size() != sub->dummies.size()) {
    diags_.report(DiagCode::FstCall, at,
                  "CALL " + name + " passes " + std::to_string(actuals.size()) + " arguments; SUBROUTINE " +
                      name + " has " + std::to_string(sub->dummies.size()))
        .notes.push_back(DiagNote{sub->span, "the SUBROUTINE"});
    return out;
  }
  Copy copy = StartCopy(*sub, call);
  for (std::size_t i = 0; i < actuals.size(); ++i) BindActual(copy, sub->dummies[i], actuals[i], out);
  DeclareLocals(copy);
  AssignData(copy, out);
  for (const StmtPtr& s : sub->body) CopyStmt(*s, copy, out, depth);
  return out;
}

void Inliner::BindActual(Copy& c, const Target& dummy, const Actual& a, std::vector<StmtPtr>& out) {
  if (!a.is_string) {
    c.names[dummy.name] = a.name;
    BindCharacterDummy(c, dummy.name, a.char_length, a.span);
    return;
  }
  std::vector<ExprPtr> codes;
  for (unsigned char ch : a.text) codes.push_back(MakeNumber(static_cast<double>(ch), a.span));
  HoldCharacters(c, dummy.name, std::move(codes), a.span, out);
}

bool Inliner::IsDummy(const Copy& c, const std::string& n) const {
  for (const Target& d : c.sub->dummies) {
    if (d.name == n) return true;
  }
  return false;
}

// Local arrays become STORAGE arrays; INTEGER locals FIXED variables;
// CHARACTER locals STORAGE arrays of their characters.
void Inliner::DeclareLocals(Copy& c) {
  for (const auto& [name, array] : c.sub->arrays) {
    if (IsDummy(c, name)) {
      CheckActualArray(c, name, array);
      continue;
    }
    if (c.sub->TypeOf(name) == FortranType::Character) continue;  // below
    std::optional<long> size = c.sub->ConstantSize(array);
    if (!size) {
      diags_.report(DiagCode::FortranUnsupported, array.span,
                    "a local array needs constant bounds (numbers or PARAMETERs, upper >= lower); " + name +
                        "'s are not");
      continue;
    }
    if (*size > static_cast<long>(kMaxArrayElements)) {
      diags_.report(DiagCode::ArrayTooLarge, array.span,
                    name + " has " + std::to_string(*size) + " elements; an array holds at most " +
                        std::to_string(kMaxArrayElements));
      continue;
    }
    std::string local = c.prefix + name;
    c.names[name] = local;
    listing_.storage.push_back(ArrayDecl{local, static_cast<int>(*size), array.span});
  }
  for (const auto& [name, length] : c.sub->char_lengths) {
    const Subprogram* f = setup_.find_subprogram(name);
    if (f != nullptr && f->is_function && name != c.sub->name) continue;  // CHARACTER*8 F: a FUNCTION's type
    if (!IsDummy(c, name)) DeclareCharacter(c, name);
  }
}

void Inliner::CheckActualArray(const Copy& c, const std::string& dummy, const FortranArray& array) {
  auto actual = c.names.find(dummy);
  if (actual == c.names.end()) return;  // refused where the argument was read
  for (const ArrayDecl& a : listing_.storage) {
    if (a.name == actual->second) return;
  }
  diags_.report(DiagCode::FstCall, c.call,
                std::string(c.sub->is_function ? "FUNCTION " : "SUBROUTINE ") + c.sub->name + " takes an array " +
                    dummy + ", but " + actual->second + " is not an ARRAY of the model")
      .notes.push_back(DiagNote{array.span, "the array argument"});
}

void Inliner::MarkInteger(const std::string& local, SourceSpan span) {
  if (integers_.insert(local).second) listing_.fixed.push_back(NameRef{local, span});
}

std::string Inliner::Rename(const Copy& c, const std::string& n) {
  if (c.sub == nullptr) return n;
  if (auto it = c.names.find(n); it != c.names.end()) return it->second;
  std::string local = c.prefix + n;
  if (c.sub->implicit_none && !c.sub->declared.contains(n) && !undeclared_.contains(local)) {
    undeclared_.insert(local);
    diags_.report(DiagCode::FortranSyntax, c.sub->span,
                  n + " is used in " + c.sub->name + " but not declared, and " + c.sub->name +
                      " has IMPLICIT NONE");
  }
  if (c.sub->TypeOf(n) == FortranType::Integer) MarkInteger(local, c.sub->span);
  return local;
}

bool Inliner::IsArrayName(const Copy& c, const std::string& n) const {
  if (c.sub != nullptr) return c.sub->arrays.contains(n);
  for (const ArrayDecl& a : listing_.storage) {
    if (a.name == n) return true;
  }
  return false;
}

void Inliner::AssignData(Copy& c, std::vector<StmtPtr>& out) {
  for (const DataInit& d : c.sub->data) {
    std::string target = Rename(c, d.name);
    if (IsArrayName(c, d.name) || c.sub->TypeOf(d.name) == FortranType::Character) {
      for (std::size_t k = 0; k < d.values.size(); ++k) {
        StmtPtr s = MakeAssignment(target, MakeNumber(d.values[k], d.span), d.span, "DATA " + d.name);
        s->index = MakeNumber(static_cast<double>(k + 1), d.span);
        s->expanded_at = c.call;
        out.push_back(std::move(s));
      }
    } else {
      StmtPtr s = MakeAssignment(target, MakeNumber(d.values[0], d.span), d.span, "DATA " + d.name);
      s->expanded_at = c.call;
      out.push_back(std::move(s));
    }
  }
}

int Inliner::MoveLabel(int label, const Copy& c) const { return label == 0 ? 0 : label + c.label_offset; }

void Inliner::CheckNotData(const Copy& c, const Target& t) {
  for (const DataInit& d : c.sub->data) {
    if (d.name == t.name) {
      diags_.report(DiagCode::FortranUnsupported, t.span,
                    t.name + " has a DATA or PARAMETER value and is assigned: intgrl sets DATA values at "
                             "every call, so a subprogram may not change them");
    }
  }
}

void Inliner::CopyStmt(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth) {
  if (s.kind == StmtKind::Procedure) return CopyCall(s, c, out, depth);
  if (CopyCharacterAssignment(s, c, out, depth)) return;
  StmtPtr o = CloneStmt(s);
  o->expanded_at = c.call;
  o->label = MoveLabel(s.label, c);
  if (s.kind == StmtKind::Goto || s.kind == StmtKind::Do) o->goto_target = MoveLabel(s.goto_target, c);
  for (int& l : o->labels) l = MoveLabel(l, c);
  o->body.clear();
  for (const StmtPtr& b : s.body) CopyStmt(*b, c, o->body, depth);
  for (std::size_t i = 0; i < s.branches.size(); ++i) {
    o->branches[i].body.clear();
    for (const StmtPtr& b : s.branches[i].body) CopyStmt(*b, c, o->branches[i].body, depth);
  }
  FunctionValues needs = TakeOutReferences(*o, c, depth);
  for (Target& t : o->targets) {
    if (t.name == kStopFlag || t.name == kWriteFlag) continue;  // STOP, WRITE: the translator's flags, not locals
    CheckNotData(c, t);
    t.name = Rename(c, t.name);
  }
  Place(std::move(needs.statements), std::move(o), out);
}

// CALL inside a subprogram: the callee's copy, spliced in; a statement
// number on the CALL stays on a CONTINUE before it.
void Inliner::CopyCall(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth) {
  if (s.label != 0) {
    auto l = std::make_unique<Stmt>();
    l->kind = StmtKind::Continue;
    l->label = MoveLabel(s.label, c);
    l->span = s.span;
    l->text = "CONTINUE";
    out.push_back(std::move(l));
  }
  std::vector<Actual> actuals;
  for (const Target& a : s.inputs) {
    if (!a.name.empty() && (a.name[0] == '\'' || a.name[0] == '"')) {  // a quoted string (fortran.cpp)
      std::string text;
      for (double code : StringCodes(a.name)) text += static_cast<char>(static_cast<unsigned char>(code));
      actuals.push_back(Actual{"", true, text, -1, a.span});
      continue;
    }
    const bool character = c.sub != nullptr && c.sub->TypeOf(a.name) == FortranType::Character;
    actuals.push_back(Actual{Rename(c, a.name), false, "", character ? CharLength(c, a.name) : -1, a.span});
  }
  for (StmtPtr& b : Expand(s.block_name, actuals, s.span, c.call, depth + 1)) out.push_back(std::move(b));
}

void InlineCalls(Listing& listing, const FstSetup& setup, const std::vector<CallSite>& calls,
                 DiagnosticSink& diags) {
  Inliner(listing, setup, calls, diags).Run();
}

}  // namespace intgrl::lang::fst
