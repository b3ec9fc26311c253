// Finding a model's time events (time_events.h).
#include "runtime/compile/time_events.h"

#include <cmath>
#include <limits>

#include "stdlib/functions.h"

namespace intgrl::runtime {
namespace {

using lang::Expr;
using lang::ExprKind;
using lang::Stmt;
using lang::TokenKind;

bool IsRelational(TokenKind op) {
  return op == TokenKind::Lt || op == TokenKind::Le || op == TokenKind::Eq ||
         op == TokenKind::Ne || op == TokenKind::Gt || op == TokenKind::Ge;
}

class EventFinder {
 public:
  EventFinder(const lang::CheckedModel& model, bool impuls) : model_(model), impuls_(impuls) {
    // A variable set while the run goes on changes with time.
    changing_.assign(model.symbols.size(), false);
    for (lang::Phase p : {lang::Phase::StepStart, lang::Phase::Derivative}) {
      for (const lang::CheckedSection& section : model.phase(p)) {
        for (const lang::SortUnit& unit : section.units) {
          for (int d : unit.defs) changing_[d] = true;
        }
      }
    }
  }

  std::vector<TimeEventSource> Run() {
    for (lang::Phase p : {lang::Phase::StepStart, lang::Phase::Derivative}) {
      for (const lang::CheckedSection& section : model_.phase(p)) {
        for (const lang::SortUnit& unit : section.units) {
          for (const Stmt* s : unit.statements) VisitStmt(*s);
        }
      }
    }
    return std::move(found_);
  }

 private:
  bool IsTime(const Expr& e) const {
    return e.kind == ExprKind::Name && e.name == model_.system_name(lang::SystemName::Time);
  }

  // An expression whose value cannot change during a run once INITIAL is done.
  bool Fixed(const Expr& e) const {
    switch (e.kind) {
      case ExprKind::Number:
      case ExprKind::Logical: return true;
      case ExprKind::Name: {
        int id = model_.find(e.name);
        if (id < 0) return true;  // never set anywhere: zero (message 130)
        const lang::Symbol& s = model_.symbols[id];
        if (s.kind == lang::SymbolKind::State) return false;
        if (s.kind == lang::SymbolKind::System) {
          return !IsTime(e) && e.name != model_.system_name(lang::SystemName::Keep);
        }
        return !changing_[id];
      }
      case ExprKind::Call: {
        const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name);
        if (f == nullptr || f->reads_time) return false;
        for (const auto& a : e.args) {
          if (!Fixed(*a)) return false;
        }
        return true;
      }
      case ExprKind::Unary:
      case ExprKind::Binary:
        for (const auto& a : e.args) {
          if (!Fixed(*a)) return false;
        }
        return true;
    }
    return false;
  }

  void Add(TimeEventSource::Kind kind, const Expr* time, const Expr* period = nullptr) {
    found_.push_back(TimeEventSource{kind, time, period, stmt_});
  }

  void VisitExpr(const Expr& e) {
    if (e.kind == ExprKind::Call) VisitCall(e);
    if (e.kind == ExprKind::Binary && IsRelational(e.op)) {
      const Expr& l = *e.args[0];
      const Expr& r = *e.args[1];
      if (IsTime(l) && Fixed(r)) Add(TimeEventSource::Kind::At, &r);
      if (IsTime(r) && Fixed(l)) Add(TimeEventSource::Kind::At, &l);
    }
    for (const auto& a : e.args) VisitExpr(*a);
  }

  void VisitCall(const Expr& e) {
    const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name);
    // STEP(P), RAMP(P), SINE(P1,P2,P3): the first argument is the delay.
    if (f != nullptr && f->reads_time && !e.args.empty() && Fixed(*e.args[0])) {
      Add(TimeEventSource::Kind::At, e.args[0].get());
    }
    // The blocks with time events of their own (blocks.def's column):
    // IMPULS(P1,P2) at P1 and every P2 after it, PULSE(P,X) P after each
    // trigger.
    const stdlib::Block* b = stdlib::FindBlock(e.name);
    if (b == nullptr || e.args.size() != 2 || !Fixed(*e.args[0])) return;
    if (impuls_ && b->time_event == stdlib::BlockTimeEvent::Periodic && Fixed(*e.args[1])) {
      Add(TimeEventSource::Kind::Every, e.args[0].get(), e.args[1].get());
    }
    if (b->time_event == stdlib::BlockTimeEvent::PulseEnd) {
      Add(TimeEventSource::Kind::PulseEnd, e.args[0].get());
    }
  }

  void VisitStmt(const Stmt& s) {
    const Stmt* outer = stmt_;
    stmt_ = &s;
    if (s.value) VisitExpr(*s.value);
    if (s.condition) VisitExpr(*s.condition);
    for (const auto& b : s.body) VisitStmt(*b);
    for (const lang::IfBranch& br : s.branches) {
      stmt_ = &s;
      if (br.condition) VisitExpr(*br.condition);
      for (const auto& b : br.body) VisitStmt(*b);
    }
    stmt_ = outer;
  }

  const lang::CheckedModel& model_;
  bool impuls_;
  std::vector<bool> changing_;
  std::vector<TimeEventSource> found_;
  const Stmt* stmt_ = nullptr;
};

}  // namespace

std::vector<TimeEventSource> FindTimeEvents(const lang::CheckedModel& model, bool impuls) {
  return EventFinder(model, impuls).Run();
}

bool StepStartVaries(const Program& p) {
  const Code& code = p.step_start;
  if (code.instrs.empty()) return false;
  std::vector<bool> changing(p.slot_count, false);
  for (std::uint32_t i = 0; i < p.state_count; ++i) changing[i] = true;
  changing[p.system_slot(SystemSlot::Time)] = true;
  changing[p.system_slot(SystemSlot::Keep)] = true;
  auto mark = [&](const Instr& in, std::vector<bool>& flags) {
    std::uint32_t first = 0, end = 0;
    WrittenSlots(in, first, end);
    for (std::uint32_t s = first; s < end && s < p.slot_count; ++s) flags[s] = true;
  };
  for (const Instr& in : p.derivative.instrs) mark(in, changing);
  // A slot DYNAMIC reads before it writes it keeps a value from the last
  // step: it changes too. Temporaries are always written first.
  std::vector<bool> sets(p.slot_count, false), written(p.slot_count, false);
  for (const Instr& in : code.instrs) mark(in, sets);
  auto reads_changing = [&](std::uint32_t s) {
    return s < p.slot_count && (changing[s] || (sets[s] && !written[s]));
  };
  for (const Instr& in : code.instrs) {
    switch (in.op) {
      case Op::Block: return true;
      case Op::Jump: break;
      case Op::Call:
        for (std::uint32_t k = 0; k < in.b; ++k) {
          if (reads_changing(in.a + k)) return true;
        }
        break;
      case Op::JumpIfZero: case Op::Fail:
      case Op::Neg: case Op::Not: case Op::Trunc: case Op::HexRound: case Op::F32Round: case Op::Mov: case Op::PowK:
        if (reads_changing(in.a)) return true;
        break;
      case Op::Load:
        for (std::uint32_t k = 0; k < in.aux; ++k) {
          if (reads_changing(in.a + k)) return true;
        }
        if (reads_changing(in.b)) return true;
        break;
      default:
        if (reads_changing(in.a) || reads_changing(in.b)) return true;
        break;
    }
    // One element of a Store's array is written: the others keep what they had.
    if (in.op != Op::Store && in.op != Op::Fail && in.op != Op::Jump && in.op != Op::JumpIfZero &&
        in.d < p.slot_count) {
      written[in.d] = true;
    }
  }
  return false;
}

}  // namespace intgrl::runtime
