// What the scalar and lane code generators share about one instruction
// (jit_instr.h).
#include "runtime/eval/jit_instr.h"

#include <algorithm>

#include <llvm/IR/Verifier.h>

namespace intgrl::runtime {

std::uint32_t JumpTarget(const Instr& in) {
  switch (in.op) {
    case Op::Jump: return in.a;
    case Op::JumpIfZero: return in.b;
    case Op::JumpIfNotLt: case Op::JumpIfNotLe: case Op::JumpIfNotEq:
    case Op::JumpIfNotNe: case Op::JumpIfNotGt: case Op::JumpIfNotGe:
    case Op::JumpIfNotAbsLt: case Op::JumpIfNotAbsGt:
      return in.aux;
    default: return kNoTarget;
  }
}

bool CallsFunction(const Instr& in) {
  return in.op == Op::Call || in.op == Op::Call1 || (in.op >= Op::Call1AddL && in.op <= Op::Call1DivR);
}

std::uint32_t MaxCallArguments(const std::vector<Instr>& stream) {
  std::uint32_t most = 1;
  for (const Instr& in : stream) {
    if (in.op == Op::Call) most = std::max(most, in.b);
  }
  return most;
}

std::string FunctionSymbol(std::size_t i) { return "intgrl_function_" + std::to_string(i); }

bool VerifyOrErase(llvm::Function& fn, std::string& why) {
  std::string errors;
  llvm::raw_string_ostream out(errors);
  if (!llvm::verifyFunction(fn, &out)) return true;
  why = "invalid IR: " + out.str();
  fn.eraseFromParent();
  return false;
}

InstrEmitter::InstrEmitter(llvm::Module& module, llvm::Type* value)
    : module_(module), b_(module.getContext()), value_(value) {}

llvm::Type* InstrEmitter::Like(llvm::Type* element) {
  if (auto* vector = llvm::dyn_cast<llvm::FixedVectorType>(value_)) {
    return llvm::FixedVectorType::get(element, vector->getNumElements());
  }
  return element;
}

llvm::Value* InstrEmitter::Arith(char op, llvm::Value* x, llvm::Value* y) {
  switch (op) {
    case '+': return b_.CreateFAdd(x, y);
    case '-': return b_.CreateFSub(x, y);
    case '*': return b_.CreateFMul(x, y);
    default: return b_.CreateFDiv(x, y);
  }
}

// Each case is eval.cpp's handler of the opcode, as IR.
bool InstrEmitter::EmitValue(const Instr& in) {
  switch (in.op) {
    case Op::Mov: Store(in.d, Load(in.a)); return true;
    case Op::Add: Store(in.d, Arith('+', Load(in.a), Load(in.b))); return true;
    case Op::Sub: Store(in.d, Arith('-', Load(in.a), Load(in.b))); return true;
    case Op::Mul: Store(in.d, Arith('*', Load(in.a), Load(in.b))); return true;
    case Op::Div: Store(in.d, Arith('/', Load(in.a), Load(in.b))); return true;
    case Op::IDiv: Store(in.d, Unary(llvm::Intrinsic::trunc, Arith('/', Load(in.a), Load(in.b)))); return true;
    case Op::Neg: Store(in.d, b_.CreateFNeg(Load(in.a))); return true;
    case Op::Pow: Store(in.d, CallPow(Load(in.a), Load(in.b))); return true;
    case Op::PowK:
      Store(in.d, CallPowInteger(Load(in.a), llvm::ConstantInt::get(Like(b_.getInt64Ty()),
                                                                    static_cast<std::uint64_t>(static_cast<std::int64_t>(
                                                                        static_cast<std::int32_t>(in.b))))));
      return true;
    case Op::PowI: Store(in.d, CallPowInteger(Load(in.a), b_.CreateFPToSI(Load(in.b), Like(b_.getInt64Ty())))); return true;
    case Op::Lt: Store(in.d, Bool(b_.CreateFCmpOLT(Load(in.a), Load(in.b)))); return true;
    case Op::Le: Store(in.d, Bool(b_.CreateFCmpOLE(Load(in.a), Load(in.b)))); return true;
    case Op::Eq: Store(in.d, Bool(b_.CreateFCmpOEQ(Load(in.a), Load(in.b)))); return true;
    case Op::Ne: Store(in.d, Bool(b_.CreateFCmpUNE(Load(in.a), Load(in.b)))); return true;
    case Op::Gt: Store(in.d, Bool(b_.CreateFCmpOGT(Load(in.a), Load(in.b)))); return true;
    case Op::Ge: Store(in.d, Bool(b_.CreateFCmpOGE(Load(in.a), Load(in.b)))); return true;
    case Op::And:
      Store(in.d, Bool(b_.CreateAnd(b_.CreateFCmpUNE(Load(in.a), Zero()), b_.CreateFCmpUNE(Load(in.b), Zero()))));
      return true;
    case Op::Or:
      Store(in.d, Bool(b_.CreateOr(b_.CreateFCmpUNE(Load(in.a), Zero()), b_.CreateFCmpUNE(Load(in.b), Zero()))));
      return true;
    case Op::Not: Store(in.d, Bool(b_.CreateFCmpOEQ(Load(in.a), Zero()))); return true;
    case Op::Trunc: Store(in.d, Unary(llvm::Intrinsic::trunc, Load(in.a))); return true;
    case Op::F32Round:
      Store(in.d, b_.CreateFPExt(b_.CreateFPTrunc(Load(in.a), Like(b_.getFloatTy())), value_));
      return true;
    case Op::Call: Store(in.d, CallIntrinsic(in.aux, in.a, in.b)); return true;
    case Op::Call1: Store(in.d, CallIntrinsic(in.aux, in.a, 1)); return true;
    case Op::Abs: Store(in.d, Unary(llvm::Intrinsic::fabs, Load(in.a))); return true;
    case Op::Sqrt: Store(in.d, Unary(llvm::Intrinsic::sqrt, Load(in.a))); return true;
    case Op::Mov2:
      Store(in.d, Load(in.a));
      Store(in.b, Load(in.aux));
      return true;
    case Op::AbsLt: Store(in.d, Bool(b_.CreateFCmpOLT(Unary(llvm::Intrinsic::fabs, Load(in.a)), Load(in.b)))); return true;
    case Op::AbsGt: Store(in.d, Bool(b_.CreateFCmpOGT(Unary(llvm::Intrinsic::fabs, Load(in.a)), Load(in.b)))); return true;
    case Op::DivAbs: Store(in.d, Arith('/', Load(in.b), Unary(llvm::Intrinsic::fabs, Load(in.a)))); return true;
    default: return EmitFused(in);
  }
}

// The superinstructions of opcodes.def: an intrinsic then an operation on
// its value, and two arithmetic operations (fused_ops.def).
bool InstrEmitter::EmitFused(const Instr& in) {
  switch (in.op) {
#define CALL1_THEN(second, op)                                              \
  case Op::Call1##second##L:                                                \
    Store(in.d, Arith(#op[0], CallIntrinsic(in.aux, in.a, 1), Load(in.b))); \
    return true;                                                            \
  case Op::Call1##second##R:                                                \
    Store(in.d, Arith(#op[0], Load(in.b), CallIntrinsic(in.aux, in.a, 1))); \
    return true;
    CALL1_THEN(Add, +)
    CALL1_THEN(Sub, -)
    CALL1_THEN(Mul, *)
    CALL1_THEN(Div, /)
#undef CALL1_THEN
#define FUSE(name, first, second, op1, op2)                                             \
  case Op::name##L:                                                                     \
    Store(in.d, Arith(#op2[0], Arith(#op1[0], Load(in.a), Load(in.b)), Load(in.aux)));  \
    return true;                                                                        \
  case Op::name##R:                                                                     \
    Store(in.d, Arith(#op2[0], Load(in.aux), Arith(#op1[0], Load(in.a), Load(in.b))));  \
    return true;
#include "runtime/compile/fused_ops.def"
#undef FUSE
    default: return false;
  }
}

llvm::Value* InstrEmitter::GoOnCondition(const Instr& in) {
  switch (in.op) {
    case Op::JumpIfNotLt: return b_.CreateFCmpOLT(Load(in.a), Load(in.b));
    case Op::JumpIfNotLe: return b_.CreateFCmpOLE(Load(in.a), Load(in.b));
    case Op::JumpIfNotEq: return b_.CreateFCmpOEQ(Load(in.a), Load(in.b));
    case Op::JumpIfNotNe: return b_.CreateFCmpUNE(Load(in.a), Load(in.b));
    case Op::JumpIfNotGt: return b_.CreateFCmpOGT(Load(in.a), Load(in.b));
    case Op::JumpIfNotGe: return b_.CreateFCmpOGE(Load(in.a), Load(in.b));
    case Op::JumpIfNotAbsLt: return b_.CreateFCmpOLT(Unary(llvm::Intrinsic::fabs, Load(in.a)), Load(in.b));
    case Op::JumpIfNotAbsGt: return b_.CreateFCmpOGT(Unary(llvm::Intrinsic::fabs, Load(in.a)), Load(in.b));
    default: return nullptr;
  }
}

}  // namespace intgrl::runtime
