#include "runtime/sweep/metric_expr.h"

#include <algorithm>
#include <cmath>

#include "lang/array_cards.h"
#include "lang/suggest.h"

namespace intgrl::sweep {
namespace {

// AMAX1(...) and the like in a metric: more arguments than this is refused.
constexpr std::size_t kMaxCallArguments = 64;

// The names a metric may read: the listing's variables, not the compiler's
// generated ZZnnnn ones.
std::vector<std::string> VariableNames(const runtime::Program& program) {
  std::vector<std::string> names;
  // The slots' names, not the slot table's, which leaves most array
  // elements out (Program::find).
  for (std::uint32_t slot = 0; slot < program.slots.size(); ++slot) {
    if (!program.named(slot)) continue;
    std::string name = program.slot_name(slot);
    if (name.rfind("ZZ", 0) != 0) names.push_back(std::move(name));
  }
  std::sort(names.begin(), names.end());
  return names;
}

double IntegerPower(double base, double exponent) {
  if (exponent >= 0) return stdlib::PowInteger(base, static_cast<long long>(exponent));
  if (base == 1.0) return 1.0;
  if (base == -1.0) return std::fmod(exponent, 2.0) == 0.0 ? 1.0 : -1.0;
  return 0.0;
}

double Binary(lang::TokenKind op, double a, double b, bool ints, bool integer_exponent) {
  using lang::TokenKind;
  switch (op) {
    case TokenKind::Plus: return a + b;
    case TokenKind::Minus: return a - b;
    case TokenKind::Star: return a * b;
    case TokenKind::Slash: return ints ? std::trunc(a / b) : a / b;
    case TokenKind::Power:
      if (ints) return IntegerPower(a, b);
      return integer_exponent ? stdlib::PowInteger(a, static_cast<long long>(b)) : std::pow(a, b);
    case TokenKind::Lt: return a < b ? 1.0 : 0.0;
    case TokenKind::Le: return a <= b ? 1.0 : 0.0;
    case TokenKind::Eq: return a == b ? 1.0 : 0.0;
    case TokenKind::Ne: return a != b ? 1.0 : 0.0;
    case TokenKind::Gt: return a > b ? 1.0 : 0.0;
    case TokenKind::Ge: return a >= b ? 1.0 : 0.0;
    case TokenKind::And: return (a != 0.0 && b != 0.0) ? 1.0 : 0.0;
    case TokenKind::Or: return (a != 0.0 || b != 0.0) ? 1.0 : 0.0;
    default: return 0.0;
  }
}

bool Arithmetic(lang::TokenKind op) {
  using lang::TokenKind;
  return op == TokenKind::Plus || op == TokenKind::Minus || op == TokenKind::Star || op == TokenKind::Slash ||
         op == TokenKind::Power;
}

}  // namespace

std::optional<MetricExpr> MetricExpr::Compile(const lang::Expr& e, const runtime::Program& program,
                                              lang::DiagnosticSink& diags) {
  MetricExpr m;
  std::size_t before = diags.error_count();
  m.root_ = m.Add(e, program, diags);
  if (diags.error_count() > before) return std::nullopt;
  return m;
}

int MetricExpr::Add(const lang::Expr& e, const runtime::Program& program, lang::DiagnosticSink& diags) {
  Node n;
  switch (e.kind) {
    case lang::ExprKind::Number:
      n.number = e.number;
      n.integer = e.is_integer;
      break;
    case lang::ExprKind::Logical:
      n.number = e.number;
      break;
    case lang::ExprKind::Name: {
      std::uint32_t slot = program.find(e.name);
      if (slot >= program.slot_count) {
        diags.report(lang::DiagCode::MetricUnknownName, e.span,
                     e.name + " is not a variable of the listing" + lang::DidYouMean(e.name, VariableNames(program)));
        break;
      }
      n.kind = NodeKind::Slot;
      n.slot = slot;
      n.integer = program.slots[slot].integer;
      constant_ = false;
      break;
    }
    case lang::ExprKind::Unary: {
      int a = Add(*e.args[0], program, diags);
      if (e.op == lang::TokenKind::Plus) return a;
      n.kind = e.op == lang::TokenKind::Not ? NodeKind::Not : NodeKind::Negate;
      n.integer = e.op != lang::TokenKind::Not && nodes_[static_cast<std::size_t>(a)].integer;
      n.args = {a};
      break;
    }
    case lang::ExprKind::Binary: {
      int a = Add(*e.args[0], program, diags);
      int b = Add(*e.args[1], program, diags);
      n.kind = NodeKind::Binary;
      n.op = e.op;
      n.integer = Arithmetic(e.op) && nodes_[static_cast<std::size_t>(a)].integer &&
                  nodes_[static_cast<std::size_t>(b)].integer;
      n.args = {a, b};
      break;
    }
    case lang::ExprKind::Call: {
      // An array element with a constant subscript: A(3).
      if (e.args.size() == 1 && e.args[0]->kind == lang::ExprKind::Number && e.args[0]->is_integer) {
        std::uint32_t slot = program.find(lang::ElementName(e.name, static_cast<long>(e.args[0]->number)));
        if (slot < program.slot_count) {
          n.kind = NodeKind::Slot;
          n.slot = slot;
          n.integer = program.slots[slot].integer;
          constant_ = false;
          break;
        }
      }
      const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name);
      if (f == nullptr) {
        std::string why = stdlib::FindBlock(e.name) != nullptr
                              ? e.name + " keeps state between points and cannot be used in a metric; "
                                         "compute it in the listing and name its output"
                              : e.name + " is neither a FORTRAN function nor an array element of the listing";
        diags.report(lang::DiagCode::MetricUnknownName, e.span, why);
        break;
      }
      auto count = static_cast<int>(e.args.size());
      if (count < f->min_args || (f->max_args >= 0 && count > f->max_args) ||
          e.args.size() > kMaxCallArguments) {
        diags.report(lang::DiagCode::MetricForm, e.span,
                     e.name + " takes " + std::to_string(f->min_args) +
                         (f->max_args == f->min_args ? "" : " or more") + " arguments, not " + std::to_string(count));
        break;
      }
      n.kind = NodeKind::Intrinsic;
      n.intrinsic = f;
      bool all_int = true;
      for (const lang::ExprPtr& arg : e.args) {
        int a = Add(*arg, program, diags);
        n.args.push_back(a);
        all_int = all_int && nodes_[static_cast<std::size_t>(a)].integer;
      }
      n.integer = f->result == stdlib::ResultType::Integer || (f->result == stdlib::ResultType::Generic && all_int);
      if (f->reads_time) constant_ = false;
      break;
    }
  }
  nodes_.push_back(std::move(n));
  return static_cast<int>(nodes_.size() - 1);
}

double MetricExpr::Evaluate(double time, const double* slots) const {
  return Eval(root_, time, slots);
}

double MetricExpr::Eval(int index, double time, const double* slots) const {
  const Node& n = nodes_[static_cast<std::size_t>(index)];
  switch (n.kind) {
    case NodeKind::Number: return n.number;
    case NodeKind::Slot: return slots[n.slot];
    case NodeKind::Negate: return -Eval(n.args[0], time, slots);
    case NodeKind::Not: return Eval(n.args[0], time, slots) == 0.0 ? 1.0 : 0.0;
    case NodeKind::Binary: {
      double a = Eval(n.args[0], time, slots);
      double b = Eval(n.args[1], time, slots);
      const Node& right = nodes_[static_cast<std::size_t>(n.args[1])];
      return Binary(n.op, a, b, n.integer, right.integer);
    }
    case NodeKind::Intrinsic: {
      // The arguments go into a buffer of this call's own, and the function
      // is called as the compiled code calls it: TIME last for STEP, RAMP
      // and SINE.
      double args[kMaxCallArguments + 1];
      std::size_t k = 0;
      for (int a : n.args) args[k++] = Eval(a, time, slots);
      if (n.intrinsic->reads_time) args[k++] = time;
      return n.intrinsic->fn(args, static_cast<int>(k));
    }
  }
  return 0.0;
}

}  // namespace intgrl::sweep
