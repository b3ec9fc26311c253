// Internal to runtime/jit*.cpp: the DO loops of an instruction stream whose
// iterations the JIT may run without checking their subscripts.
//
// The compiler writes DO n I=start,end,step as FORTRAN IV runs it: the body,
// then I = I + step and, while (end - I) * step >= 0, a jump back to the
// body (compile.cpp, CloseLoops; the optimizer fuses the test into Add,
// SubMulL, JumpIfNotGe, Jump). Every Load and Store of the body checks its
// subscript, and the trip test is done in doubles. When the body is
// straight-line code, does not write the loop's variable, limits or step,
// and each subscript is I, I + M or I - M with M a slot the body does not
// write, the generator (jit_codegen.cpp) checks once before the loop that
// start, step and M are whole numbers (below 2^31) and that every subscript
// stays inside its array for every value I takes; then it runs every
// iteration as a counted loop over an integer I with unchecked elements,
// which LLVM may vectorize, and the DO's own increment and test after it,
// which leave every slot as the interpreter does. Otherwise the checked
// loop runs, and stops where the interpreter stops.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "runtime/compile/code.h"

namespace intgrl::runtime {

// A Load or Store of a DO loop's body, its subscript I + sign * v[offset]
// (I alone when offset is kNoOffset).
struct DoLoopAccess {
  static constexpr std::uint32_t kNoOffset = 0xffffffffu;
  std::size_t instr = 0;
  std::uint32_t offset = kNoOffset;
  int sign = 1;
};

struct DoLoop {
  // The body is stream[body, close); stream[close, close + 4) is the DO's
  // increment, test and backward jump.
  std::size_t body = 0, close = 0;
  std::uint32_t var = 0, end = 0, step = 0, zero = 0;
  std::vector<DoLoopAccess> accesses;
  bool found() const { return close > body; }
};

// The DO loop whose backward jump is stream[jump], or one not found();
// starts_block[j] tells whether instruction j starts a basic block.
DoLoop FindDoLoop(const std::vector<Instr>& stream, std::size_t jump, const std::vector<bool>& starts_block);

}  // namespace intgrl::runtime
