// The dispatch loops of the compiled evaluator.
//
// Two loops over the same slot array. ExecuteInstrs runs the compiler's own
// stream (Code::instrs) with one switch over the opcodes, as Lua's
// luaV_execute does: it is the reference tier, and the one that runs a Code
// that was never optimized. ExecuteRun runs the stream runtime::Optimize
// makes (Code::run): direct threading with computed goto (a GCC and Clang
// extension), one indirect jump per instruction replicated at the end of
// every handler so the branch predictor sees each transition, no bounds
// test (the stream ends with Halt), and the superinstructions of
// opcodes.def. Arithmetic is plain IEEE double in the written order; the
// build uses -ffp-contract=off so no multiply-add is fused, and both loops
// give the same bits on every x86-64 and ARM machine.
#include "runtime/eval/eval.h"

#include <cmath>

#include "runtime/common/ibm_float.h"

namespace intgrl::runtime {
namespace {

stdlib::BlockContext ContextOf(const Program& program, const double* v, const ExecEnv& env) {
  return stdlib::BlockContext{v[program.system_slot(SystemSlot::Time)],
                              v[program.system_slot(SystemSlot::Keep)] != 0.0, env.tables,
                              env.events, v, env.slot_count, env.dumps};
}

// Element k of an array of `length` elements, or -1 (the fault recorded)
// if k = trunc(subscript) is outside 1..length.
inline long long Element(double subscript, std::uint32_t length, const ExecEnv& env) {
  double k = std::trunc(subscript);
  if (k >= 1.0 && k <= static_cast<double>(length)) return static_cast<long long>(k) - 1;
  if (env.fault != nullptr) *env.fault = ExecFault{ExecFault::Kind::Subscript, subscript};
  return -1;
}

inline long long Stop(ExecFault::Kind kind, double value, const ExecEnv& env, long long at) {
  if (env.fault != nullptr) *env.fault = ExecFault{kind, value};
  return at;
}

long long ExecuteInstrs(const Code& code, const Program& program, double* v, const ExecEnv& env) {
  long long backward_jumps = 0;
  const Instr* instrs = code.instrs.data();
  const std::size_t n = code.instrs.size();
  const stdlib::IntrinsicFn* fns = program.functions.data();
  const stdlib::BlockFn* blocks = program.blocks.data();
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
      case Op::HexRound: v[in.d] = HexFloatTruncate(v[in.a]); break;
      case Op::F32Round: v[in.d] = Ieee32Round(v[in.a]); break;
      case Op::Call: v[in.d] = fns[in.aux](&v[in.a], static_cast<int>(in.b)); break;
      case Op::Block: {
        std::size_t events = env.events->size();
        v[in.d] = blocks[in.aux](&v[in.a], &v[in.b], ContextOf(program, v, env));
        if (env.events->size() != events) env.events->back().statement = code.statement_of[pc - 1];
        break;
      }
      case Op::Load: {
        long long k = Element(v[in.b], in.aux, env);
        if (k < 0) return static_cast<long long>(pc - 1);
        v[in.d] = v[in.a + k];
        break;
      }
      case Op::Store: {
        long long k = Element(v[in.b], in.aux, env);
        if (k < 0) return static_cast<long long>(pc - 1);
        v[in.d + k] = v[in.a];
        break;
      }
      case Op::Fail:
        return Stop(static_cast<ExecFault::Kind>(in.aux), v[in.a], env, static_cast<long long>(pc - 1));
      case Op::Jump:
        // Only a backward GO TO can loop; count those.
        if (in.a < pc && ++backward_jumps > kMaxBackwardJumps) {
          return Stop(ExecFault::Kind::GotoLoop, 0.0, env, static_cast<long long>(pc - 1));
        }
        pc = in.a;
        break;
      case Op::JumpIfZero:
        if (v[in.a] == 0.0) pc = in.b;
        break;
      default:
        // The optimizer's instructions never appear in instrs.
        return static_cast<long long>(pc - 1);
    }
  }
  return -1;
}

// Every handler ends by jumping to the next instruction's handler.
#define DISPATCH() goto* kHandlers[static_cast<std::size_t>(ip->op)]
#define NEXT() \
  ++ip;        \
  DISPATCH()

long long ExecuteRun(const Code& code, const Program& program, double* v, const ExecEnv& env) {
  static const void* const kHandlers[] = {
#define OP(name, effect) &&op_##name,
#include "runtime/compile/opcodes.def"
#undef OP
  };
  long long backward_jumps = 0;
  const Instr* const base = code.run.data();
  const Instr* ip = base;
  const stdlib::IntrinsicFn* fns = program.functions.data();
  const stdlib::BlockFn* blocks = program.blocks.data();
  DISPATCH();

op_Mov: v[ip->d] = v[ip->a]; NEXT();
op_Add: v[ip->d] = v[ip->a] + v[ip->b]; NEXT();
op_Sub: v[ip->d] = v[ip->a] - v[ip->b]; NEXT();
op_Mul: v[ip->d] = v[ip->a] * v[ip->b]; NEXT();
op_Div: v[ip->d] = v[ip->a] / v[ip->b]; NEXT();
op_IDiv: v[ip->d] = std::trunc(v[ip->a] / v[ip->b]); NEXT();
op_Neg: v[ip->d] = -v[ip->a]; NEXT();
op_Pow: v[ip->d] = std::pow(v[ip->a], v[ip->b]); NEXT();
op_PowK: v[ip->d] = stdlib::PowInteger(v[ip->a], static_cast<std::int32_t>(ip->b)); NEXT();
op_PowI: v[ip->d] = stdlib::PowInteger(v[ip->a], static_cast<long long>(v[ip->b])); NEXT();
op_Lt: v[ip->d] = v[ip->a] < v[ip->b] ? 1.0 : 0.0; NEXT();
op_Le: v[ip->d] = v[ip->a] <= v[ip->b] ? 1.0 : 0.0; NEXT();
op_Eq: v[ip->d] = v[ip->a] == v[ip->b] ? 1.0 : 0.0; NEXT();
op_Ne: v[ip->d] = v[ip->a] != v[ip->b] ? 1.0 : 0.0; NEXT();
op_Gt: v[ip->d] = v[ip->a] > v[ip->b] ? 1.0 : 0.0; NEXT();
op_Ge: v[ip->d] = v[ip->a] >= v[ip->b] ? 1.0 : 0.0; NEXT();
op_And: v[ip->d] = (v[ip->a] != 0.0 && v[ip->b] != 0.0) ? 1.0 : 0.0; NEXT();
op_Or: v[ip->d] = (v[ip->a] != 0.0 || v[ip->b] != 0.0) ? 1.0 : 0.0; NEXT();
op_Not: v[ip->d] = v[ip->a] == 0.0 ? 1.0 : 0.0; NEXT();
op_Trunc: v[ip->d] = std::trunc(v[ip->a]); NEXT();
op_HexRound: v[ip->d] = HexFloatTruncate(v[ip->a]); NEXT();
op_F32Round: v[ip->d] = Ieee32Round(v[ip->a]); NEXT();
op_Call: v[ip->d] = fns[ip->aux](&v[ip->a], static_cast<int>(ip->b)); NEXT();
op_Block: {
  std::size_t events = env.events->size();
  v[ip->d] = blocks[ip->aux](&v[ip->a], &v[ip->b], ContextOf(program, v, env));
  if (env.events->size() != events) {
    env.events->back().statement = code.statement_of[code.run_origin[ip - base]];
  }
  NEXT();
}
op_Load: {
  long long k = Element(v[ip->b], ip->aux, env);
  if (k < 0) return code.run_origin[ip - base];
  v[ip->d] = v[ip->a + k];
  NEXT();
}
op_Store: {
  long long k = Element(v[ip->b], ip->aux, env);
  if (k < 0) return code.run_origin[ip - base];
  v[ip->d + k] = v[ip->a];
  NEXT();
}
op_Fail:
  return Stop(static_cast<ExecFault::Kind>(ip->aux), v[ip->a], env, code.run_origin[ip - base]);
op_Jump: {
  // Only a backward GO TO can loop; count those.
  const Instr* target = base + ip->a;
  if (target <= ip && ++backward_jumps > kMaxBackwardJumps) {
    return Stop(ExecFault::Kind::GotoLoop, 0.0, env, code.run_origin[ip - base]);
  }
  ip = target;
  DISPATCH();
}
op_JumpIfZero:
  if (v[ip->a] == 0.0) {
    ip = base + ip->b;
    DISPATCH();
  }
  NEXT();
op_Halt: return -1;
op_Abs: v[ip->d] = std::fabs(v[ip->a]); NEXT();
op_Sqrt: v[ip->d] = std::sqrt(v[ip->a]); NEXT();
op_Call1: v[ip->d] = fns[ip->aux](&v[ip->a], 1); NEXT();
op_Mov2:
  v[ip->d] = v[ip->a];
  v[ip->b] = v[ip->aux];
  NEXT();
op_AbsLt: v[ip->d] = std::fabs(v[ip->a]) < v[ip->b] ? 1.0 : 0.0; NEXT();
op_AbsGt: v[ip->d] = std::fabs(v[ip->a]) > v[ip->b] ? 1.0 : 0.0; NEXT();
op_DivAbs: v[ip->d] = v[ip->b] / std::fabs(v[ip->a]); NEXT();

#define COMPARE_AND_JUMP(name, op)   \
  op_##name: {                       \
    bool c = v[ip->a] op v[ip->b];   \
    v[ip->d] = c ? 1.0 : 0.0;        \
    if (!c) {                        \
      ip = base + ip->aux;           \
      DISPATCH();                    \
    }                                \
    NEXT();                          \
  }
  COMPARE_AND_JUMP(JumpIfNotLt, <)
  COMPARE_AND_JUMP(JumpIfNotLe, <=)
  COMPARE_AND_JUMP(JumpIfNotEq, ==)
  COMPARE_AND_JUMP(JumpIfNotNe, !=)
  COMPARE_AND_JUMP(JumpIfNotGt, >)
  COMPARE_AND_JUMP(JumpIfNotGe, >=)
#undef COMPARE_AND_JUMP

op_JumpIfNotAbsLt: {
  bool c = std::fabs(v[ip->a]) < v[ip->b];
  v[ip->d] = c ? 1.0 : 0.0;
  if (!c) {
    ip = base + ip->aux;
    DISPATCH();
  }
  NEXT();
}
op_JumpIfNotAbsGt: {
  bool c = std::fabs(v[ip->a]) > v[ip->b];
  v[ip->d] = c ? 1.0 : 0.0;
  if (!c) {
    ip = base + ip->aux;
    DISPATCH();
  }
  NEXT();
}

#define CALL1_THEN(second, op)                     \
  op_Call1##second##L: {                           \
    double t = fns[ip->aux](&v[ip->a], 1);         \
    v[ip->d] = t op v[ip->b];                      \
    NEXT();                                        \
  }                                                \
  op_Call1##second##R: {                           \
    double t = fns[ip->aux](&v[ip->a], 1);         \
    v[ip->d] = v[ip->b] op t;                      \
    NEXT();                                        \
  }
  CALL1_THEN(Add, +)
  CALL1_THEN(Sub, -)
  CALL1_THEN(Mul, *)
  CALL1_THEN(Div, /)
#undef CALL1_THEN

#define FUSE(name, first, second, op1, op2)  \
  op_##name##L: {                            \
    double t = v[ip->a] op1 v[ip->b];        \
    v[ip->d] = t op2 v[ip->aux];             \
    NEXT();                                  \
  }                                          \
  op_##name##R: {                            \
    double t = v[ip->a] op1 v[ip->b];        \
    v[ip->d] = v[ip->aux] op2 t;             \
    NEXT();                                  \
  }
#include "runtime/compile/fused_ops.def"
#undef FUSE
}

#undef NEXT
#undef DISPATCH

}  // namespace

long long Execute(const Code& code, const Program& program, double* v, const ExecEnv& env) {
  if (code.run.empty()) return ExecuteInstrs(code, program, v, env);
  return ExecuteRun(code, program, v, env);
}

}  // namespace intgrl::runtime
