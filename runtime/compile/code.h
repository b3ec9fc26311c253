// The compiled form of a model: flat instruction streams over one slot array.
//
// Every name, constant and temporary of a model is a slot in one array of
// doubles, resolved once at compile time; instructions name slots by index,
// so a run performs no name lookups. The integrator states come first and
// their derivatives right after them, so an integrator works on the front of
// the array directly. The same instruction stream can later drive several
// parameter sets at once (one slot array per lane).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/source.h"
#include "stdlib/functions.h"

namespace intgrl::runtime {

enum class Op : std::uint16_t {
#define OP(name, effect) name,
#include "runtime/compile/opcodes.def"
#undef OP
};

const char* OpName(Op op);

// aux is as wide as a slot number: it holds an array's length (Load, Store),
// a function's index (Call, Block) or, in the optimizer's superinstructions,
// a third operand slot or a jump target, none of which fits 16 bits in a
// model of 100,000 cells.
struct Instr {
  Op op;
  std::uint32_t aux = 0;
  std::uint32_t d = 0;
  std::uint32_t a = 0;
  std::uint32_t b = 0;
};

// The slots `in` may write, [first, end): none for a jump, Halt and Fail;
// the whole array for Store (which writes one element of it); v[d] for the
// rest. The analyses of the code (memory variables, events) use it.
inline void WrittenSlots(const Instr& in, std::uint32_t& first, std::uint32_t& end) {
  first = end = 0;
  if (in.op == Op::Jump || in.op == Op::JumpIfZero || in.op == Op::Halt || in.op == Op::Fail) return;
  first = in.d;
  end = in.d + (in.op == Op::Store ? in.aux : 1u);
}

// A statement the code came from, for run-time messages.
struct StatementInfo {
  lang::SourceSpan span;
  std::string text;
  lang::SourceSpan expanded_at;  // the macro use whose expansion made it, if any
};

// One instruction stream with its line table.
struct Code {
  std::vector<Instr> instrs;
  std::vector<std::uint32_t> statement_of;  // parallel to instrs: index into statements
  // The stream Execute runs, made from instrs by runtime::Optimize
  // (optimize.h): superinstructions, dead temporaries dropped, values that
  // cannot change within a run or a step hoisted out of DERIVATIVE, a Halt
  // at the end. Empty until Optimize runs; Execute then runs instrs. instrs
  // stays the form every analysis of the code reads. run_origin[i] is the
  // index in instrs that run[i] came from (for faults and block messages).
  std::vector<Instr> run;
  std::vector<std::uint32_t> run_origin;

  std::size_t size() const { return instrs.size(); }
};

// Why an execution stopped early (Op::Fail's operand names one; the
// evaluator reports it, runtime/eval/eval.h).
enum class FaultKind : std::uint16_t { None, GotoLoop, Subscript, ImplIterations, Stop };

// IMPL's iterations before it gives up with message 109 (csmp-language.md 7.1).
constexpr int kImplMaxIterations = 100;

}  // namespace intgrl::runtime
