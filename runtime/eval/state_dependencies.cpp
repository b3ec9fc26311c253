// DERIVATIVE run once with a shadow of state ranges (state_dependencies.h).
//
// The values are computed as eval.cpp's reference loop computes them (they
// decide the jumps and the subscripts); the shadow of a result is the union
// of its operands' shadows. The values only steer the trace: nothing is
// written back.
#include "runtime/eval/state_dependencies.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "runtime/common/ibm_float.h"
#include "runtime/eval/eval.h"

namespace intgrl::runtime {
namespace {

// The states a value was computed from, [lo, hi] (empty when lo > hi), and
// whether it also depends on something that changes between evaluations
// other than the states.
struct Shadow {
  std::int64_t lo = std::numeric_limits<std::int64_t>::max();
  std::int64_t hi = -1;
  bool varying = false;
  bool steers_badly() const { return lo <= hi || varying; }
};

Shadow Union(const Shadow& x, const Shadow& y) {
  return Shadow{std::min(x.lo, y.lo), std::max(x.hi, y.hi), x.varying || y.varying};
}

// Instructions a trace may take before it is taken to be a GO TO loop: the
// interpreter's own limit on backward jumps, and then some.
constexpr long long kMaxTraceSteps = 4 * kMaxBackwardJumps;

class Tracer {
 public:
  Tracer(const Program& program, const double* slots)
      : p_(program), code_(program.derivative), v_(slots, slots + program.slot_count), shadow_(program.slot_count) {
    for (std::uint32_t q = 0; q < p_.state_count; ++q) shadow_[q] = Shadow{q, q, false};
    for (std::uint32_t s = p_.system_slot(SystemSlot::Time); s < p_.system_slot(SystemSlot::Count); ++s) {
      shadow_[s].varying = true;
    }
    for (const auto& [begin, end] : p_.block_state) {
      for (std::uint32_t s = begin; s < end; ++s) shadow_[s].varying = true;
    }
    // What DYNAMIC or DERIVATIVE writes changes between evaluations; read
    // before DERIVATIVE writes it, it is a value carried over.
    for (const Code* code : {&p_.step_start, &p_.derivative}) {
      for (const Instr& in : code->instrs) {
        std::uint32_t first = 0, end = 0;
        WrittenSlots(in, first, end);
        for (std::uint32_t s = first; s < end && s < p_.slot_count; ++s) {
          if (s >= 2 * p_.state_count) shadow_[s].varying = true;
        }
      }
    }
  }

  StateDependencies Run();

 private:
  bool Step(const Instr& in, std::size_t& pc);
  bool Element(const Instr& in, std::uint32_t length, long long& k);
  bool Fail(const std::string& why, std::size_t pc) {
    why_ = why;
    const std::uint32_t statement = code_.statement_of[pc];
    if (statement < p_.statements.size()) why_ += ": " + p_.statements[statement].text;
    return false;
  }
  void Set(std::uint32_t d, double value, const Shadow& shadow) {
    v_[d] = value;
    shadow_[d] = shadow;
  }

  const Program& p_;
  const Code& code_;
  std::vector<double> v_;
  std::vector<Shadow> shadow_;
  std::string why_;
  std::size_t pc_ = 0;
};

StateDependencies Tracer::Run() {
  StateDependencies out;
  long long steps = 0;
  for (std::size_t pc = 0; pc < code_.instrs.size();) {
    if (++steps > kMaxTraceSteps) {
      Fail("DERIVATIVE did not finish", pc);
      out.why_unknown = why_;
      return out;
    }
    std::size_t at = pc;
    if (!Step(code_.instrs[pc], pc)) {
      if (why_.empty()) Fail("DERIVATIVE stopped", at);
      out.why_unknown = why_;
      return out;
    }
  }
  out.known = true;
  for (std::uint32_t q = 0; q < p_.state_count; ++q) {
    const Shadow& s = shadow_[p_.derivative_slot(q)];
    if (s.lo > s.hi) continue;
    if (s.lo < q) out.lower = std::max(out.lower, static_cast<std::uint32_t>(q - s.lo));
    if (s.hi > q) out.upper = std::max(out.upper, static_cast<std::uint32_t>(s.hi - q));
  }
  return out;
}

// k = trunc(v[b]) - 1 for Load and Store, as eval.cpp's Element.
bool Tracer::Element(const Instr& in, std::uint32_t length, long long& k) {
  const double index = std::trunc(v_[in.b]);
  if (!(index >= 1.0 && index <= static_cast<double>(length))) return Fail("a subscript is out of range", pc_);
  if (shadow_[in.b].steers_badly()) {
    return Fail("a computed subscript depends on the states, TIME or an earlier evaluation", pc_);
  }
  k = static_cast<long long>(index) - 1;
  return true;
}

// One instruction; false when the trace cannot go on.
bool Tracer::Step(const Instr& in, std::size_t& pc) {
  pc_ = pc++;
  const double a = in.a < v_.size() ? v_[in.a] : 0.0;
  const double b = in.b < v_.size() ? v_[in.b] : 0.0;
  auto unary = [&](double value) { Set(in.d, value, shadow_[in.a]); };
  auto binary = [&](double value) { Set(in.d, value, Union(shadow_[in.a], shadow_[in.b])); };
  switch (in.op) {
    case Op::Mov: unary(a); return true;
    case Op::Neg: unary(-a); return true;
    case Op::Not: unary(a == 0.0 ? 1.0 : 0.0); return true;
    case Op::Trunc: unary(std::trunc(a)); return true;
    case Op::HexRound: unary(HexFloatTruncate(a)); return true;
    case Op::F32Round: unary(Ieee32Round(a)); return true;
    case Op::PowK: unary(stdlib::PowInteger(a, static_cast<std::int32_t>(in.b))); return true;
    case Op::Add: binary(a + b); return true;
    case Op::Sub: binary(a - b); return true;
    case Op::Mul: binary(a * b); return true;
    case Op::Div: binary(a / b); return true;
    case Op::IDiv: binary(std::trunc(a / b)); return true;
    case Op::Pow: binary(std::pow(a, b)); return true;
    case Op::PowI: binary(stdlib::PowInteger(a, static_cast<long long>(b))); return true;
    case Op::Lt: binary(a < b ? 1.0 : 0.0); return true;
    case Op::Le: binary(a <= b ? 1.0 : 0.0); return true;
    case Op::Eq: binary(a == b ? 1.0 : 0.0); return true;
    case Op::Ne: binary(a != b ? 1.0 : 0.0); return true;
    case Op::Gt: binary(a > b ? 1.0 : 0.0); return true;
    case Op::Ge: binary(a >= b ? 1.0 : 0.0); return true;
    case Op::And: binary((a != 0.0 && b != 0.0) ? 1.0 : 0.0); return true;
    case Op::Or: binary((a != 0.0 || b != 0.0) ? 1.0 : 0.0); return true;
    case Op::Call: {
      Shadow s;
      for (std::uint32_t k = 0; k < in.b; ++k) s = Union(s, shadow_[in.a + k]);
      Set(in.d, p_.functions[in.aux](&v_[in.a], static_cast<int>(in.b)), s);
      return true;
    }
    case Op::Load: {
      long long k = 0;
      if (!Element(in, in.aux, k)) return false;
      const std::uint32_t from = in.a + static_cast<std::uint32_t>(k);
      Set(in.d, v_[from], Union(shadow_[from], shadow_[in.b]));
      return true;
    }
    case Op::Store: {
      long long k = 0;
      if (!Element(in, in.aux, k)) return false;
      Set(in.d + static_cast<std::uint32_t>(k), a, Union(shadow_[in.a], shadow_[in.b]));
      return true;
    }
    case Op::Jump: pc = in.a; return true;
    case Op::JumpIfZero:
      if (shadow_[in.a].steers_badly()) {
        return Fail("a jump condition depends on the states, TIME or an earlier evaluation", pc_);
      }
      if (a == 0.0) pc = in.b;
      return true;
    case Op::Block: return Fail("DERIVATIVE calls a block", pc_);
    case Op::Fail: return Fail("DERIVATIVE stops", pc_);
    default: return Fail("an instruction the trace does not know", pc_);
  }
}

}  // namespace

StateDependencies TraceStateDependencies(const Program& program, const double* slots) {
  return Tracer(program, slots).Run();
}

}  // namespace intgrl::runtime
