// The rewrites of REALPL, LEDLAG, CMPXPL and OUTSW.
#include "lang/expand_blocks.h"

#include "stdlib/functions.h"

namespace intgrl::lang {
namespace {

using K = TokenKind;

struct Rewriter {
  NameGenerator& names;
  DiagnosticSink& diags;

  // Y = REALPL(IC,P,X)  ->  Y = INTGRL(IC, (X-Y)/P)
  void Realpl(Stmt& s, std::vector<StmtPtr>& out) {
    std::vector<ExprPtr>& a = s.value->args;
    const std::string& y = s.targets[0].name;
    SourceSpan at = s.value->span;
    ExprPtr rate = MakeBinary(K::Slash, MakeBinary(K::Minus, std::move(a[2]), MakeName(y, at)),
                              std::move(a[1]));
    out.push_back(Integrator(y, std::move(a[0]), std::move(rate), s));
  }

  // Y = LEDLAG(P1,P2,X)  ->  Z = INTGRL(0., (X-Z)/P2);  Y = P1/P2*X + (1.-P1/P2)*Z
  // (P1*s+1)/(P2*s+1) = P1/P2 + (1-P1/P2)/(P2*s+1); the lag starts at rest.
  void Ledlag(Stmt& s, std::vector<StmtPtr>& out) {
    std::vector<ExprPtr>& a = s.value->args;
    SourceSpan at = s.value->span;
    std::string z = names.Next();
    ExprPtr rate = MakeBinary(K::Slash, MakeBinary(K::Minus, CloneExpr(*a[2]), MakeName(z, at)),
                              CloneExpr(*a[1]));
    out.push_back(Integrator(z, MakeNumber(0.0, at), std::move(rate), s));
    // P1/P2 in REAL arithmetic even when both are written as integers
    // (1.0*P1 is P1 exactly, so real arguments give the same bits).
    ExprPtr ratio = MakeBinary(K::Slash, MakeBinary(K::Star, MakeNumber(1.0, at), CloneExpr(*a[0])),
                               CloneExpr(*a[1]));
    ExprPtr direct = MakeBinary(K::Star, std::move(ratio), std::move(a[2]));
    ExprPtr rest = MakeBinary(K::Minus, MakeNumber(1.0, at),
                              MakeBinary(K::Slash, MakeBinary(K::Star, MakeNumber(1.0, at), std::move(a[0])),
                                         std::move(a[1])));
    ExprPtr value = MakeBinary(K::Plus, std::move(direct), MakeBinary(K::Star, std::move(rest), MakeName(z, at)));
    out.push_back(Derived(s.targets[0].name, std::move(value), s));
  }

  // Y = CMPXPL(IC1,IC2,P1,P2,X)  ->  V = INTGRL(IC2, X-2.*P1*P2*V-P2*P2*Y);  Y = INTGRL(IC1, V)
  void Cmpxpl(Stmt& s, std::vector<StmtPtr>& out) {
    std::vector<ExprPtr>& a = s.value->args;
    const std::string& y = s.targets[0].name;
    SourceSpan at = s.value->span;
    std::string v = names.Next();
    ExprPtr damping = MakeBinary(K::Star, MakeBinary(K::Star, MakeBinary(K::Star, MakeNumber(2.0, at),
                                                                         CloneExpr(*a[2])),
                                                     CloneExpr(*a[3])),
                                 MakeName(v, at));
    ExprPtr omega = CloneExpr(*a[3]);  // cloned before a[3] is moved
    ExprPtr spring = MakeBinary(K::Star, MakeBinary(K::Star, std::move(omega), std::move(a[3])), MakeName(y, at));
    ExprPtr accel = MakeBinary(K::Minus, MakeBinary(K::Minus, std::move(a[4]), std::move(damping)), std::move(spring));
    out.push_back(Integrator(v, std::move(a[1]), std::move(accel), s));
    out.push_back(Integrator(y, std::move(a[0]), MakeName(v, at), s));
  }

  // Y1,Y2 = OUTSW(X1,X2)  ->  Y1 = INSW(X1,X2,0.);  Y2 = INSW(X1,0.,X2)
  void Outsw(Stmt& s, std::vector<StmtPtr>& out) {
    std::vector<ExprPtr>& a = s.value->args;
    SourceSpan at = s.value->span;
    std::vector<ExprPtr> first, second;
    first.push_back(CloneExpr(*a[0]));
    first.push_back(CloneExpr(*a[1]));
    first.push_back(MakeNumber(0.0, at));
    second.push_back(std::move(a[0]));
    second.push_back(MakeNumber(0.0, at));
    second.push_back(std::move(a[1]));
    out.push_back(Derived(s.targets[0].name, MakeCall("INSW", std::move(first), at), s));
    out.push_back(Derived(s.targets[1].name, MakeCall("INSW", std::move(second), at), s));
  }

  StmtPtr Integrator(const std::string& y, ExprPtr ic, ExprPtr rate, const Stmt& from) {
    std::vector<ExprPtr> args;
    args.push_back(std::move(ic));
    args.push_back(std::move(rate));
    return Derived(y, MakeCall("INTGRL", std::move(args), from.value->span), from);
  }

  StmtPtr Derived(const std::string& target, ExprPtr value, const Stmt& from) {
    StmtPtr s = MakeAssignment(target, std::move(value), from.span, from.text);
    s->targets[0].span = from.targets.front().span;
    s->expanded_at = from.expanded_at.loc.valid() ? from.expanded_at : from.span;
    s->label = from.label;
    return s;
  }

  // True if `s` was rewritten into `out`.
  bool Rewrite(Stmt& s, std::vector<StmtPtr>& out);
};

// The rewrite of each of blocks.def's Expansion rows, by the row's name
// (tests/unit/blocks_test.cpp checks that every such row has one).
struct Expansion {
  std::string_view block;
  void (Rewriter::*rewrite)(Stmt& s, std::vector<StmtPtr>& out);
};

constexpr Expansion kExpansions[] = {
    {"REALPL", &Rewriter::Realpl},
    {"LEDLAG", &Rewriter::Ledlag},
    {"CMPXPL", &Rewriter::Cmpxpl},
    {"OUTSW", &Rewriter::Outsw},
};

const Expansion* FindExpansion(std::string_view block) {
  for (const Expansion& e : kExpansions) {
    if (e.block == block) return &e;
  }
  return nullptr;
}

bool Rewriter::Rewrite(Stmt& s, std::vector<StmtPtr>& out) {
  if (s.kind != StmtKind::Assign || !s.value || s.value->kind != ExprKind::Call) return false;
  const stdlib::Block* b = stdlib::FindBlock(s.value->name);
  if (b == nullptr || b->kind != stdlib::BlockKind::Expansion) return false;
  const Expansion* expansion = FindExpansion(b->name);
  if (expansion == nullptr) return false;  // left to the checker, which refuses it
  auto n = static_cast<int>(s.value->args.size());
  if (n < b->min_args || n > b->max_args || s.targets.size() != static_cast<std::size_t>(b->outputs)) {
    diags.report(DiagCode::ArgumentCount, s.value->span,
                 std::string(b->name) + " is used as " + std::string(b->signature));
    return true;
  }
  (this->*expansion->rewrite)(s, out);
  return true;
}

}  // namespace

bool HasExpansion(std::string_view block) { return FindExpansion(block) != nullptr; }

void ExpandBlocks(Listing& listing, NameGenerator& names, DiagnosticSink& diags) {
  Rewriter rewriter{names, diags};
  for (Segment& seg : listing.segments) {
    for (Section& section : seg.sections) {
      std::vector<StmtPtr> out;
      for (StmtPtr& s : section.statements) {
        if (!rewriter.Rewrite(*s, out)) out.push_back(std::move(s));
      }
      section.statements = std::move(out);
    }
  }
}

}  // namespace intgrl::lang
