// Inlining the FORTRAN subroutines into the model's CALLs (inline_calls.h).
#include "lang/fst/inline_calls.h"

#include <map>
#include <set>

#include "lang/ast_util.h"
#include "lang/fst/fortran.h"

namespace intgrl::lang::fst {
namespace {

constexpr int kLabelStride = 1000000;  // per copy; a subprogram's labels stay below it
constexpr int kMaxCallDepth = 32;

// What one copy of a subprogram puts in place of each name.
struct Copy {
  const Subprogram* sub = nullptr;
  std::map<std::string, std::string> names;  // dummy -> actual, local -> SUB.LOCAL
  std::string prefix;                        // "SUB." or "SUB#2."
  int label_offset = 0;
  SourceSpan call;                           // the CALL in the model
};

class Inliner {
 public:
  Inliner(Listing& listing, const FstSetup& setup, const std::vector<CallSite>& calls, DiagnosticSink& diags)
      : listing_(listing), setup_(setup), calls_(calls), diags_(diags) {}

  void Run() {
    for (Segment& seg : listing_.segments) {
      for (Section& section : seg.sections) Visit(section.statements);
    }
  }

 private:
  void Visit(std::vector<StmtPtr>& list) {
    for (StmtPtr& s : list) {
      for (IfBranch& br : s->branches) Visit(br.body);
      if (s->kind != StmtKind::Procedure) continue;
      const CallSite* site = SiteAt(s->span.loc);
      if (site == nullptr) {
        Visit(s->body);
        continue;
      }
      s->text = "CALL " + site->name;
      std::vector<std::string> actuals;
      for (const Target& a : site->args) actuals.push_back(a.name);
      s->body = Expand(site->name, actuals, site->span, site->span, 0);
    }
  }

  const CallSite* SiteAt(SourceLoc loc) const {
    for (const CallSite& c : calls_) {
      if (c.at == loc) return &c;
    }
    return nullptr;
  }

  std::vector<StmtPtr> Expand(const std::string& name, const std::vector<std::string>& actuals, SourceSpan at,
                              SourceSpan call, int depth) {
    std::vector<StmtPtr> out;
    const Subprogram* sub = setup_.find_subprogram(name);
    if (sub == nullptr || sub->is_function) {
      diags_.report(DiagCode::FstCall, at,
                    sub ? name + " is a FUNCTION; CALL needs a SUBROUTINE"
                        : "CALL " + name + ": no SUBROUTINE " + name + " follows STOP");
      return out;
    }
    if (depth >= kMaxCallDepth) {
      diags_.report(DiagCode::FstCall, at, "subroutine calls nest more than " + std::to_string(kMaxCallDepth) +
                                               " deep here; FORTRAN 77 subprograms cannot call themselves");
      return out;
    }
    if (actuals.size() != sub->dummies.size()) {
      diags_.report(DiagCode::FstCall, at,
                    "CALL " + name + " passes " + std::to_string(actuals.size()) + " arguments; SUBROUTINE " +
                        name + " has " + std::to_string(sub->dummies.size()))
          .notes.push_back(DiagNote{sub->span, "the SUBROUTINE"});
      return out;
    }
    Copy copy;
    copy.sub = sub;
    copy.call = call;
    int instance = ++instances_[name];
    copy.prefix = instance == 1 ? name + "." : name + "#" + std::to_string(instance) + ".";
    copy.label_offset = ++copies_ * kLabelStride;
    for (std::size_t i = 0; i < actuals.size(); ++i) copy.names[sub->dummies[i].name] = actuals[i];
    DeclareLocals(copy);
    AssignData(copy, out);
    for (const StmtPtr& s : sub->body) CopyStmt(*s, copy, out, depth);
    return out;
  }

  bool IsDummy(const Copy& c, const std::string& n) const {
    for (const Target& d : c.sub->dummies) {
      if (d.name == n) return true;
    }
    return false;
  }

  // Local arrays become STORAGE arrays; INTEGER locals FIXED variables.
  void DeclareLocals(Copy& c) {
    for (const auto& [name, array] : c.sub->arrays) {
      if (IsDummy(c, name)) {
        CheckActualArray(c, name, array);
        continue;
      }
      const Expr& d = *array.dims[0];
      if (d.kind != ExprKind::Number || d.number < 1) {
        diags_.report(DiagCode::FortranUnsupported, array.span,
                      "a local array needs a constant size; " + name + "'s is not");
        continue;
      }
      std::string local = c.prefix + name;
      c.names[name] = local;
      listing_.storage.push_back(ArrayDecl{local, static_cast<int>(d.number), array.span});
    }
    for (const auto& [name, type] : c.sub->declared) {
      if (type == FortranType::Character) {
        diags_.report(DiagCode::FortranUnsupported, c.sub->span, "CHARACTER variables (" + name + ") are not supported");
      }
    }
  }

  void CheckActualArray(const Copy& c, const std::string& dummy, const FortranArray& array) {
    const std::string& actual = c.names.at(dummy);
    for (const ArrayDecl& a : listing_.storage) {
      if (a.name == actual) return;
    }
    diags_.report(DiagCode::FstCall, c.call,
                  "SUBROUTINE " + c.sub->name + " takes an array " + dummy + ", but " + actual +
                      " is not an ARRAY of the model")
        .notes.push_back(DiagNote{array.span, "the array argument"});
  }

  std::string Rename(const Copy& c, const std::string& n) {
    if (auto it = c.names.find(n); it != c.names.end()) return it->second;
    std::string local = c.prefix + n;
    if (c.sub->implicit_none && !c.sub->declared.contains(n) && !undeclared_.contains(local)) {
      undeclared_.insert(local);
      diags_.report(DiagCode::FortranSyntax, c.sub->span,
                    n + " is used in " + c.sub->name + " but not declared, and " + c.sub->name +
                        " has IMPLICIT NONE");
    }
    if (c.sub->TypeOf(n) == FortranType::Integer && !integers_.contains(local)) {
      integers_.insert(local);
      listing_.fixed.push_back(NameRef{local, c.sub->span});
    }
    return local;
  }

  bool IsArrayName(const Copy& c, const std::string& n) const { return c.sub->arrays.contains(n); }

  void AssignData(Copy& c, std::vector<StmtPtr>& out) {
    for (const DataInit& d : c.sub->data) {
      std::string target = Rename(c, d.name);
      if (IsArrayName(c, d.name)) {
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

  ExprPtr CopyExpr(const Expr& e, Copy& c) {
    ExprPtr out = CloneExpr(e);
    out->args.clear();
    if (e.kind == ExprKind::Name && e.name != "PI") out->name = Rename(c, e.name);
    if (e.kind == ExprKind::Call && (IsArrayName(c, e.name) || c.names.contains(e.name))) {
      out->name = Rename(c, e.name);
    } else if (e.kind == ExprKind::Call) {
      if (const Subprogram* f = setup_.find_subprogram(e.name)) {
        diags_.report(DiagCode::FortranUnsupported, e.span,
                      f->is_function ? "calls of user FUNCTION subprograms (" + e.name + ") are not supported yet"
                                     : e.name + " is a SUBROUTINE; use CALL " + e.name);
      }
    }
    for (const ExprPtr& a : e.args) out->args.push_back(CopyExpr(*a, c));
    return out;
  }

  int MoveLabel(int label, const Copy& c) const { return label == 0 ? 0 : label + c.label_offset; }

  void CheckNotData(const Copy& c, const Target& t) {
    for (const DataInit& d : c.sub->data) {
      if (d.name == t.name) {
        diags_.report(DiagCode::FortranUnsupported, t.span,
                      t.name + " has a DATA or PARAMETER value and is assigned: intgrl sets DATA values at "
                               "every call, so a subprogram may not change them");
      }
    }
  }

  void CopyStmt(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth) {
    if (s.kind == StmtKind::Procedure) return CopyCall(s, c, out, depth);
    if (s.kind == StmtKind::Assign && s.value && s.value->kind == ExprKind::Call &&
        s.value->name == kStopFunction) {
      diags_.report(Severity::Warning, DiagCode::FortranStop, s.span,
                    "STOP is not yet checked while the model runs: where FST would end the run with '" +
                        s.text.substr(5) + "', intgrl goes on");
      auto cont = std::make_unique<Stmt>();
      cont->kind = StmtKind::Continue;
      cont->span = s.span;
      cont->text = s.text;
      cont->label = MoveLabel(s.label, c);
      cont->expanded_at = c.call;
      out.push_back(std::move(cont));
      return;
    }
    StmtPtr o = CloneStmt(s);
    o->expanded_at = c.call;
    o->label = MoveLabel(s.label, c);
    if (s.kind == StmtKind::Goto || s.kind == StmtKind::Do) o->goto_target = MoveLabel(s.goto_target, c);
    for (int& l : o->labels) l = MoveLabel(l, c);
    for (Target& t : o->targets) {
      CheckNotData(c, t);
      t.name = Rename(c, t.name);
    }
    if (s.value) o->value = CopyExpr(*s.value, c);
    if (s.index) o->index = CopyExpr(*s.index, c);
    if (s.condition) o->condition = CopyExpr(*s.condition, c);
    o->args.clear();
    for (const ExprPtr& a : s.args) o->args.push_back(CopyExpr(*a, c));
    o->body.clear();
    for (const StmtPtr& b : s.body) CopyStmt(*b, c, o->body, depth);
    for (std::size_t i = 0; i < s.branches.size(); ++i) {
      IfBranch& br = o->branches[i];
      if (s.branches[i].condition) br.condition = CopyExpr(*s.branches[i].condition, c);
      br.body.clear();
      for (const StmtPtr& b : s.branches[i].body) CopyStmt(*b, c, br.body, depth);
    }
    out.push_back(std::move(o));
  }

  // CALL inside a subprogram: the callee's copy, spliced in; a statement
  // number on the CALL stays on a CONTINUE before it.
  void CopyCall(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth) {
    if (s.label != 0) {
      auto l = std::make_unique<Stmt>();
      l->kind = StmtKind::Continue;
      l->label = MoveLabel(s.label, c);
      l->span = s.span;
      l->text = "CONTINUE";
      out.push_back(std::move(l));
    }
    std::vector<std::string> actuals;
    for (const Target& a : s.inputs) actuals.push_back(Rename(c, a.name));
    for (StmtPtr& b : Expand(s.block_name, actuals, s.span, c.call, depth + 1)) out.push_back(std::move(b));
  }

  Listing& listing_;
  const FstSetup& setup_;
  const std::vector<CallSite>& calls_;
  DiagnosticSink& diags_;
  std::map<std::string, int> instances_;
  std::set<std::string> integers_;
  std::set<std::string> undeclared_;  // reported once per copy
  int copies_ = 0;
};

}  // namespace

void InlineCalls(Listing& listing, const FstSetup& setup, const std::vector<CallSite>& calls,
                 DiagnosticSink& diags) {
  Inliner(listing, setup, calls, diags).Run();
}

}  // namespace intgrl::lang::fst
