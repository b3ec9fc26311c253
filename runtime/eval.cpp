// The dispatch loop of the compiled evaluator.
//
// One switch over the opcodes, as in Lua's luaV_execute. Arithmetic is plain
// IEEE double; the build uses -ffp-contract=off so no multiply-add is fused
// and results are the same on every x86-64 and ARM machine.
#include "runtime/eval.h"

#include <cmath>

namespace intgrl::runtime {

long long Execute(const Code& code, const Program& program, double* v, const ExecEnv& env) {
  long long backward_jumps = 0;
  const Instr* instrs = code.instrs.data();
  const std::size_t n = code.instrs.size();
  const stdlib::IntrinsicFn* fns = program.functions.data();
  const stdlib::BlockFn* blocks = program.blocks.data();
  const std::uint32_t time_slot = program.system_slot(SystemSlot::Time);
  const std::uint32_t keep_slot = program.system_slot(SystemSlot::Keep);
  for (std::size_t pc = 0; pc < n;) {
    const Instr& in = instrs[pc++];
    switch (in.op) {
      case Op::Mov: v[in.d] = v[in.a]; break;
      case Op::Add: v[in.d] = v[in.a] + v[in.b]; break;
      case Op::Sub: v[in.d] = v[in.a] - v[in.b]; break;
      case Op::Mul: v[in.d] = v[in.a] * v[in.b]; break;
      case Op::Div: v[in.d] = v[in.a] / v[in.b]; break;
      case Op::IDiv: v[in.d] = std::trunc(v[in.a] / v[in.b]); break;
      case Op::Neg: v[in.d] = -v[in.a]; break;
      case Op::Pow: v[in.d] = std::pow(v[in.a], v[in.b]); break;
      case Op::PowK:
        v[in.d] = stdlib::PowInteger(v[in.a], static_cast<std::int32_t>(in.b));
        break;
      case Op::PowI: v[in.d] = stdlib::PowInteger(v[in.a], static_cast<long long>(v[in.b])); break;
      case Op::Lt: v[in.d] = v[in.a] < v[in.b] ? 1.0 : 0.0; break;
      case Op::Le: v[in.d] = v[in.a] <= v[in.b] ? 1.0 : 0.0; break;
      case Op::Eq: v[in.d] = v[in.a] == v[in.b] ? 1.0 : 0.0; break;
      case Op::Ne: v[in.d] = v[in.a] != v[in.b] ? 1.0 : 0.0; break;
      case Op::Gt: v[in.d] = v[in.a] > v[in.b] ? 1.0 : 0.0; break;
      case Op::Ge: v[in.d] = v[in.a] >= v[in.b] ? 1.0 : 0.0; break;
      case Op::And: v[in.d] = (v[in.a] != 0.0 && v[in.b] != 0.0) ? 1.0 : 0.0; break;
      case Op::Or: v[in.d] = (v[in.a] != 0.0 || v[in.b] != 0.0) ? 1.0 : 0.0; break;
      case Op::Not: v[in.d] = v[in.a] == 0.0 ? 1.0 : 0.0; break;
      case Op::Trunc: v[in.d] = std::trunc(v[in.a]); break;
      case Op::Call: v[in.d] = fns[in.aux](&v[in.a], static_cast<int>(in.b)); break;
      case Op::Block: {
        stdlib::BlockContext context{v[time_slot], v[keep_slot] != 0.0, env.tables, env.events};
        std::size_t events = env.events->size();
        v[in.d] = blocks[in.aux](&v[in.a], &v[in.b], context);
        if (env.events->size() != events) env.events->back().statement = code.statement_of[pc - 1];
        break;
      }
      case Op::Jump:
        // Only a backward GO TO can loop; count those.
        if (in.a < pc && ++backward_jumps > kMaxBackwardJumps) return static_cast<long long>(pc - 1);
        pc = in.a;
        break;
      case Op::JumpIfZero:
        if (v[in.a] == 0.0) pc = in.b;
        break;
    }
  }
  return -1;
}

}  // namespace intgrl::runtime
