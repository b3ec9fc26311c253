// Macro expansion by renaming copies of the body.
#include "lang/macro.h"

#include <algorithm>
#include <unordered_map>

#include "lang/csmp_rules.h"

namespace intgrl::lang {
namespace {

// What one expansion puts in place of each name of the body.
struct Substitution {
  std::unordered_map<std::string, const Expr*> dummies;   // dummy -> actual argument
  std::unordered_map<std::string, std::string> renamed;   // output or local -> new name
};

void CollectAssigned(const std::vector<StmtPtr>& body, std::vector<std::string>& out) {
  for (const StmtPtr& s : body) {
    for (const Target& t : s->targets) {
      if (std::find(out.begin(), out.end(), t.name) == out.end()) out.push_back(t.name);
    }
    CollectAssigned(s->body, out);
    for (const IfBranch& br : s->branches) CollectAssigned(br.body, out);
  }
}

class Expander {
 public:
  Expander(Listing& listing, NameGenerator& names, DiagnosticSink& diags)
      : listing_(listing), names_(names), diags_(diags) {}

  void Run() {
    for (Segment& seg : listing_.segments) {
      for (Section& section : seg.sections) ExpandList(section.statements, 0);
    }
  }

 private:
  const MacroDef* Find(const std::string& name) const {
    for (const MacroDef& m : listing_.macros) {
      if (m.name == name) return &m;
    }
    return nullptr;
  }

  const MacroDef* CalledMacro(const Stmt& s) const {
    if (s.kind != StmtKind::Assign || !s.value || s.value->kind != ExprKind::Call) return nullptr;
    return Find(s.value->name);
  }

  // Expands the macro uses in a statement list, in place.
  void ExpandList(std::vector<StmtPtr>& list, int depth) {
    std::vector<StmtPtr> out;
    for (StmtPtr& s : list) {
      for (IfBranch& br : s->branches) ExpandList(br.body, depth);
      if (s->kind == StmtKind::Procedure) ExpandList(s->body, depth);
      const MacroDef* m = CalledMacro(*s);
      if (m == nullptr) {
        out.push_back(std::move(s));
        continue;
      }
      Expand(*m, *s, out, depth);
    }
    list = std::move(out);
  }

  // Message 121: a literal MACRO argument has at most 12 characters (its
  // span is the number's text).
  void CheckLiteralLength(const Expr& e, const char* what) {
    if (e.kind != ExprKind::Number || e.span.length <= kMaxLiteralLength) return;
    diags_.report(DiagCode::LongNumber, e.span,
                  std::string("the number has ") + std::to_string(e.span.length) + " characters; " + what +
                      " may have at most " + std::to_string(kMaxLiteralLength) + " (CSMP message 121)");
  }

  // Message 113: the numbers of outputs and arguments must agree.
  bool Matches(const MacroDef& m, const Stmt& call) {
    if (call.targets.size() == m.outputs.size() && call.value->args.size() == m.dummies.size()) return true;
    diags_.report(DiagCode::MacroArguments, call.value->span,
                  "MACRO " + m.name + " has " + std::to_string(m.outputs.size()) + " output(s) and " +
                      std::to_string(m.dummies.size()) + " argument(s); this use has " +
                      std::to_string(call.targets.size()) + " and " +
                      std::to_string(call.value->args.size()))
        .notes.push_back(DiagNote{m.span, "the MACRO definition"});
    return false;
  }

  void Expand(const MacroDef& m, const Stmt& call, std::vector<StmtPtr>& out, int depth) {
    if (depth >= kMaxMacroDepth) {
      // Once: a macro that uses itself twice would report 2^16 times.
      if (too_deep_) return;
      too_deep_ = true;
      diags_.report(DiagCode::MacroDepth, call.value->span,
                    "macros nest more than " + std::to_string(kMaxMacroDepth) +
                        " deep here; a macro that uses itself never ends")
          .notes.push_back(DiagNote{m.span, "MACRO " + m.name});
      return;
    }
    if (!Matches(m, call)) return;
    // Checked before copying, so a macro that uses another many times over
    // stops at the limit instead of first building every copy.
    if (expanded_ + m.body.size() > kMaxExpandedStatements) {
      if (!too_many_) {
        diags_.report(DiagCode::MacroDepth, call.value->span,
                      "macro expansion makes more than " + std::to_string(kMaxExpandedStatements) +
                          " statements")
            .notes.push_back(DiagNote{m.span, "MACRO " + m.name});
      }
      too_many_ = true;
      return;
    }
    expanded_ += m.body.size();
    for (const ExprPtr& a : call.value->args) CheckLiteralLength(*a, "a MACRO argument");
    Substitution sub;
    for (std::size_t i = 0; i < m.dummies.size(); ++i) sub.dummies[m.dummies[i].name] = call.value->args[i].get();
    for (std::size_t i = 0; i < m.outputs.size(); ++i) sub.renamed[m.outputs[i].name] = call.targets[i].name;
    std::vector<std::string> assigned;
    CollectAssigned(m.body, assigned);
    for (const std::string& name : assigned) {
      if (!sub.renamed.contains(name) && !sub.dummies.contains(name)) sub.renamed[name] = names_.Next();
    }
    SourceSpan at = call.expanded_at.loc.valid() ? call.expanded_at : call.span;
    std::vector<StmtPtr> copy;
    for (const StmtPtr& s : m.body) copy.push_back(Copy(*s, sub, at));
    ExpandList(copy, depth + 1);
    if (too_many_) return;
    for (StmtPtr& s : copy) out.push_back(std::move(s));
  }

  ExprPtr CopyExpr(const Expr& e, const Substitution& sub) {
    if (e.kind == ExprKind::Name) {
      if (auto d = sub.dummies.find(e.name); d != sub.dummies.end()) return CloneExpr(*d->second);
      if (auto r = sub.renamed.find(e.name); r != sub.renamed.end()) return MakeName(r->second, e.span);
    }
    ExprPtr out = CloneExpr(e);
    out->args.clear();
    for (const ExprPtr& a : e.args) out->args.push_back(CopyExpr(*a, sub));
    return out;
  }

  // A target of the body: an output, a local, or a dummy whose actual is a name.
  Target CopyTarget(const Target& t, const Substitution& sub) {
    if (auto r = sub.renamed.find(t.name); r != sub.renamed.end()) return Target{r->second, t.span};
    if (auto d = sub.dummies.find(t.name); d != sub.dummies.end()) {
      if (d->second->kind == ExprKind::Name) return Target{d->second->name, t.span};
      diags_.report(DiagCode::MacroArguments, d->second->span,
                    "the macro assigns its argument " + t.name + ", so the actual argument must be a name");
    }
    return t;
  }

  StmtPtr Copy(const Stmt& s, const Substitution& sub, SourceSpan at) {
    StmtPtr out = CloneStmt(s);
    out->expanded_at = at;
    for (Target& t : out->targets) t = CopyTarget(t, sub);
    for (Target& t : out->inputs) {
      if (auto d = sub.dummies.find(t.name); d != sub.dummies.end() && d->second->kind == ExprKind::Name) {
        t.name = d->second->name;
      } else if (auto r = sub.renamed.find(t.name); r != sub.renamed.end()) {
        t.name = r->second;
      }
    }
    if (s.value) out->value = CopyExpr(*s.value, sub);
    if (s.index) out->index = CopyExpr(*s.index, sub);
    if (s.condition) out->condition = CopyExpr(*s.condition, sub);
    out->body.clear();
    for (const StmtPtr& b : s.body) out->body.push_back(Copy(*b, sub, at));
    for (std::size_t i = 0; i < s.branches.size(); ++i) {
      IfBranch& br = out->branches[i];
      if (s.branches[i].condition) br.condition = CopyExpr(*s.branches[i].condition, sub);
      br.body.clear();
      for (const StmtPtr& b : s.branches[i].body) br.body.push_back(Copy(*b, sub, at));
    }
    return out;
  }

  Listing& listing_;
  NameGenerator& names_;
  DiagnosticSink& diags_;
  std::size_t expanded_ = 0;
  bool too_many_ = false;  // kMaxExpandedStatements reached (reported)
  bool too_deep_ = false;  // kMaxMacroDepth reached (reported)
};

}  // namespace

void ExpandMacros(Listing& listing, NameGenerator& names, DiagnosticSink& diags) {
  Expander(listing, names, diags).Run();
}

}  // namespace intgrl::lang
