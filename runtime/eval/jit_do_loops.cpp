// The DO loops the JIT runs unchecked when it may (jit_do_loops.h).
#include "runtime/eval/jit_do_loops.h"

#include <algorithm>
#include <unordered_map>

namespace intgrl::runtime {
namespace {

// Whether a body may hold the instruction: it neither jumps, stops nor
// calls a block (which reaches the slots by pointer).
bool StraightLine(const Instr& in) {
  switch (in.op) {
    case Op::Jump: case Op::JumpIfZero: case Op::Halt: case Op::Fail: case Op::Block:
    case Op::JumpIfNotLt: case Op::JumpIfNotLe: case Op::JumpIfNotEq:
    case Op::JumpIfNotNe: case Op::JumpIfNotGt: case Op::JumpIfNotGe:
    case Op::JumpIfNotAbsLt: case Op::JumpIfNotAbsGt:
      return false;
    default: return true;
  }
}

// The slots a straight-line instruction writes (a Store writes an element).
int Writes(const Instr& in, std::uint32_t (&slots)[2]) {
  if (in.op == Op::Store) return 0;
  slots[0] = in.d;
  if (in.op != Op::Mov2) return 1;
  slots[1] = in.b;
  return 2;
}

// Whether stream[close, close + 4) is the DO's I = I + step, the fused
// t = (end - I) * step, the jump out unless t >= zero, and the jump back
// to `body`; fills the loop's slots.
bool IsDoTest(const std::vector<Instr>& stream, std::size_t body, std::size_t close, DoLoop& loop) {
  const Instr& add = stream[close];
  const Instr& test = stream[close + 1];
  const Instr& jump_out = stream[close + 2];
  const Instr& jump_back = stream[close + 3];
  if (add.op != Op::Add || add.d != add.a || test.op != Op::SubMulL || test.b != add.d ||
      test.aux != add.b || jump_out.op != Op::JumpIfNotGe || jump_out.a != test.d ||
      jump_out.aux != close + 4 || jump_back.op != Op::Jump || jump_back.a != body) {
    return false;
  }
  loop.var = add.d;
  loop.step = add.b;
  loop.end = test.a;
  loop.zero = jump_out.b;
  const std::uint32_t t = test.d;
  std::uint32_t distinct[] = {loop.var, loop.step, loop.end, loop.zero, t};
  std::sort(std::begin(distinct), std::end(distinct));
  return std::adjacent_find(std::begin(distinct), std::end(distinct)) == std::end(distinct);
}

}  // namespace

DoLoop FindDoLoop(const std::vector<Instr>& stream, std::size_t jump, const std::vector<bool>& starts_block) {
  DoLoop loop;
  if (stream[jump].op != Op::Jump || jump < 3 || stream[jump].a >= jump - 3) return DoLoop{};
  const std::size_t body = stream[jump].a, close = jump - 3;
  if (!IsDoTest(stream, body, close, loop)) return DoLoop{};
  for (std::size_t j = body; j < close; ++j) {
    if (!StraightLine(stream[j]) || (j > body && starts_block[j])) return DoLoop{};
  }
  for (std::size_t j = close; j <= close + 2; ++j) {
    if (starts_block[j]) return DoLoop{};
  }
  // What the body writes may be neither the loop's slots nor an offset.
  std::vector<std::uint32_t> written;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stored;  // the arrays' [first, end) it stores into
  std::uint32_t w[2];
  for (std::size_t j = body; j < close; ++j) {
    const int n = Writes(stream[j], w);
    written.insert(written.end(), w, w + n);
    if (stream[j].op == Op::Store) stored.emplace_back(stream[j].d, stream[j].d + stream[j].aux);
  }
  std::sort(written.begin(), written.end());
  auto writes = [&](std::uint32_t s) {
    return std::binary_search(written.begin(), written.end(), s) ||
           std::any_of(stored.begin(), stored.end(), [s](const auto& r) { return s >= r.first && s < r.second; });
  };
  if (writes(loop.var) || writes(loop.end) || writes(loop.step) || writes(loop.zero)) return DoLoop{};
  // The subscripts each slot holds as I + sign * v[offset], as the body
  // computes them in order.
  std::unordered_map<std::uint32_t, DoLoopAccess> affine;
  affine.emplace(loop.var, DoLoopAccess{});
  for (std::size_t j = body; j < close; ++j) {
    const Instr& in = stream[j];
    if (in.op == Op::Load || in.op == Op::Store) {
      auto it = affine.find(in.b);
      if (it == affine.end()) return DoLoop{};
      loop.accesses.push_back(DoLoopAccess{j, it->second.offset, it->second.sign});
    }
    const int n = Writes(in, w);
    for (int k = 0; k < n; ++k) affine.erase(w[k]);
    const bool var_left = in.a == loop.var && in.b != loop.var && !writes(in.b);
    const bool var_right = in.b == loop.var && in.a != loop.var && !writes(in.a);
    if (in.op == Op::Add && (var_left || var_right)) {
      affine[in.d] = DoLoopAccess{0, var_left ? in.b : in.a, 1};
    } else if (in.op == Op::Sub && var_left) {
      affine[in.d] = DoLoopAccess{0, in.b, -1};
    }
  }
  loop.body = body;
  loop.close = close;
  return loop;
}

}  // namespace intgrl::runtime
