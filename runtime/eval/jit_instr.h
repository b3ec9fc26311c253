// Internal to runtime/eval/jit_codegen.cpp and lane_codegen.cpp: what the
// two code generators share about one instruction.
//
// The native phases (jit_codegen.cpp) compute on doubles, the lane step's
// DERIVATIVE (lane_codegen.cpp) on <W x double>, one run per lane; an
// instruction that computes a value from slots becomes the same IR in both,
// only on the other type: the same IEEE operation on the same operands in
// the same order, with no fast-math flag (so each lane gets its scalar
// run's bits). InstrEmitter emits those instructions once for both; each
// generator supplies how a slot is read and written (a load or a local; a
// vector kept in a register and a masked select) and how a C++ function is
// called (once, or SLEEF's vector function or once per lane), and keeps its
// own control flow (branches; lane masks), arrays and blocks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/Module.h>

#include "runtime/compile/code.h"

namespace intgrl::runtime {

// The instruction a jump may go to, or kNoTarget.
constexpr std::uint32_t kNoTarget = 0xffffffffu;
std::uint32_t JumpTarget(const Instr& in);

// Whether `in` calls one of Program::functions (index in.aux): Call, Call1
// and the superinstructions Call1AddL ... Call1DivR.
bool CallsFunction(const Instr& in);

// The most arguments a Call of `stream` passes, at least 1: the size of the
// stack copy an intrinsic's arguments are passed in.
std::uint32_t MaxCallArguments(const std::vector<Instr>& stream);

// The names the IR calls C++ functions by (ExternalSymbols, jit_codegen.h).
inline constexpr const char* kPowSymbol = "intgrl_pow";
inline constexpr const char* kPowIntegerSymbol = "intgrl_pow_integer";
std::string FunctionSymbol(std::size_t i);

// Verifies `fn`; if it is invalid, erases it and says why in `why`.
bool VerifyOrErase(llvm::Function& fn, std::string& why);

class InstrEmitter {
 public:
  virtual ~InstrEmitter() = default;
  InstrEmitter(const InstrEmitter&) = delete;
  InstrEmitter& operator=(const InstrEmitter&) = delete;

 protected:
  // `value`: the type of a slot's value, double or a vector of doubles.
  InstrEmitter(llvm::Module& module, llvm::Type* value);

  // The IR of `in` if it computes a value from slots into a slot (the
  // arithmetic, comparisons, intrinsics and superinstructions of
  // opcodes.def and fused_ops.def); false, emitting nothing, for the others
  // (jumps, Halt, array elements, Fail, blocks, HexRound).
  bool EmitValue(const Instr& in);
  // For JumpIfNotLt ... JumpIfNotAbsGt: the condition under which the code
  // goes on to the next instruction (else it jumps to in.aux); null for any
  // other opcode.
  llvm::Value* GoOnCondition(const Instr& in);

  // Slot s's value, and its new value x.
  virtual llvm::Value* Load(std::uint32_t s) = 0;
  virtual void Store(std::uint32_t s, llvm::Value* x) = 0;
  // Program::functions[fn] of the `count` slots from `first`.
  virtual llvm::Value* CallIntrinsic(std::uint32_t fn, std::uint32_t first, std::uint32_t count) = 0;
  // x**y (std::pow), and base**exponent with whole exponents (i64s of the
  // value's shape, stdlib::PowInteger).
  virtual llvm::Value* CallPow(llvm::Value* x, llvm::Value* y) = 0;
  virtual llvm::Value* CallPowInteger(llvm::Value* base, llvm::Value* exponent) = 0;

  llvm::Type* Double() { return b_.getDoubleTy(); }
  llvm::Value* Constant(double x) { return llvm::ConstantFP::get(value_, x); }
  llvm::Value* Zero() { return Constant(0.0); }
  // 1.0 where c holds, else 0.0: CSMP's logical values.
  llvm::Value* Bool(llvm::Value* c) { return b_.CreateSelect(c, Constant(1.0), Constant(0.0)); }
  llvm::Value* Unary(llvm::Intrinsic::ID id, llvm::Value* x) { return b_.CreateUnaryIntrinsic(id, x); }
  // x op y for op '+', '-', '*' or '/'.
  llvm::Value* Arith(char op, llvm::Value* x, llvm::Value* y);

  llvm::Module& module_;
  llvm::IRBuilder<> b_;

 private:
  // The value's shape with i64 or float elements.
  llvm::Type* Like(llvm::Type* element);
  bool EmitFused(const Instr& in);

  llvm::Type* const value_;
};

}  // namespace intgrl::runtime
