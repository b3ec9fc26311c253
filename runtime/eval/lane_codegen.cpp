// DERIVATIVE over vectors (lane_codegen.h): W runs of one model at once,
// one per SIMD lane.
//
// Each instruction that computes a value becomes its scalar IR on <W x
// double> values, from the same code (InstrEmitter, jit_instr.h): the same
// IEEE operation on the same operands in the same order in every lane, with
// no fast-math flag, so each lane gets its scalar run's bits. Control flow becomes data flow: the stream is emitted as one
// straight-line block in which every instruction runs for all lanes (the
// only branches are around SIN's and COS's calls for large arguments,
// CallVector), and a lane mask says which lanes are at it. A jump adds the lanes that take it
// to its target's mask; a store is a select of the new value and the old
// one under the mask, so a lane that did not take a branch keeps its
// values, as CSMP's COMMON storage does (the friction sliders THS and XS).
// Only forward jumps have this form; a GO TO loop (a backward jump) has
// none, and neither have arrays (computed subscripts), blocks with memory
// and --ibm-float: the lane group runs such a model as scalar runs.
//
// SIN, COS, EXP, ALOG, ALOG10, ATAN, TANH, ATAN2 and X**Y are SLEEF's
// vector functions (vector_math.h), called for all lanes at once: within
// an ulp of glibc's, which the scalar run calls, and the same bits in every
// lane and for every W, so a lane's run is deterministic but equals its
// scalar run only within the rounding those differences grow to
// (docs/performance.md, "Lanes: vector math"). SQRT is the vector square
// root, exact as std::sqrt is. The other C++ functions (the other
// intrinsics, stdlib::PowInteger, and all of them on a CPU without AVX2 and
// FMA) are called once per lane, by the names the scalar code calls them
// (ExternalSymbols): there each lane's value is the scalar run's. When
// every lane's arguments are the same bits (lanes at one TIME), they are
// called once for all (EachLane), which gives each lane the same value.
#include "runtime/eval/lane_codegen.h"

#include <algorithm>

#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>

#include "runtime/eval/jit_instr.h"
#include "runtime/eval/vector_math.h"
#include "stdlib/functions.h"

namespace intgrl::runtime {
namespace {

// Which phase a LaneEmitter emits: its code, the function's name, the
// phase's name in the reasons it gives, and whether its intrinsics are
// SLEEF's vector functions (false: the scalar ones, per lane).
struct LanePhase {
  const Code& code;
  const char* symbol;
  const char* name;
  bool vector_math;
};

class LaneEmitter final : public InstrEmitter {
 public:
  LaneEmitter(llvm::Module& module, const Program& program, int width, const LanePhase& phase)
      : InstrEmitter(module, llvm::FixedVectorType::get(llvm::Type::getDoubleTy(module.getContext()),
                                                        static_cast<unsigned>(width))),
        program_(program),
        phase_(phase),
        code_(phase.code),
        stream_(code_.run.empty() ? code_.instrs : code_.run),
        width_(static_cast<unsigned>(width)),
        vector_calls_(phase.vector_math ? PlanVectorCalls(width, VectorMathWidths()) : VectorCalls{}) {}

  llvm::Function* Emit(LaneLayout& layout, std::string& why);

 private:
  bool Check(std::string& why) const;
  bool EmitControl(std::size_t i);

  llvm::Type* Vector() { return llvm::FixedVectorType::get(Double(), width_); }
  llvm::Value* Splat(double x) { return llvm::ConstantFP::get(Vector(), x); }
  // Slot s of every lane, as a pointer to W doubles.
  llvm::Value* SlotPtr(std::uint32_t s) {
    return b_.CreateBitCast(b_.CreateConstInBoundsGEP1_64(Double(), vs_, std::uint64_t{s} * width_),
                            Vector()->getPointerTo());
  }
  llvm::Value* Load(std::uint32_t s) override;
  void Store(std::uint32_t s, llvm::Value* x) override;
  llvm::Value* CallIntrinsic(std::uint32_t fn, std::uint32_t first, std::uint32_t count) override;
  llvm::Value* CallPow(llvm::Value* x, llvm::Value* y) override;
  llvm::Value* CallVector(const VectorFunction& f, const std::vector<llvm::Value*>& operands);
  llvm::Value* CallChunks(llvm::FunctionCallee callee, const std::vector<llvm::Value*>& operands);
  llvm::Value* Lanes(llvm::Value* x, unsigned first, unsigned count);
  llvm::Value* CallPowInteger(llvm::Value* base, llvm::Value* exponent) override;
  template <typename Call>
  llvm::Value* EachLane(const std::vector<llvm::Value*>& operands, Call call);
  llvm::Value* SameInEveryLane(const std::vector<llvm::Value*>& operands);
  void CompareAndJump(std::size_t i, llvm::Value* condition);
  void JumpIf(std::uint32_t target, llvm::Value* condition);

  static bool AllTrue(llvm::Value* m) {
    auto* c = llvm::dyn_cast_or_null<llvm::Constant>(m);
    return c != nullptr && c->isAllOnesValue();
  }
  llvm::Value* And(llvm::Value* m, llvm::Value* c) { return AllTrue(m) ? c : b_.CreateAnd(m, c); }
  llvm::Value* Or(llvm::Value* a, llvm::Value* b);

  const Program& program_;
  const LanePhase phase_;
  const Code& code_;
  const std::vector<Instr>& stream_;
  const unsigned width_;
  const VectorCalls vector_calls_;  // how SLEEF's functions take the lanes
  llvm::Function* fn_ = nullptr;
  llvm::Value* vs_ = nullptr;
  llvm::Value* args_ = nullptr;
  std::vector<llvm::Value*> current_;  // each slot's value now, or null: not read yet
  std::vector<char> written_;
  std::vector<char> loaded_;  // read before this call writes it: the value must be copied in
  std::vector<llvm::Value*> incoming_;  // the lanes that jump to instruction i, or null
  llvm::Value* live_ = nullptr;         // the lanes at this instruction; null: none
};

// Refuses what the vector form cannot express.
bool LaneEmitter::Check(std::string& why) const {
  for (std::size_t i = 0; i < stream_.size(); ++i) {
    const Instr& in = stream_[i];
    const std::uint32_t t = JumpTarget(in);
    if (t != kNoTarget && (t <= i || t > stream_.size())) {
      why = std::string(phase_.name) + " has a GO TO loop (a jump back)";
      return false;
    }
    switch (in.op) {
      case Op::Load: case Op::Store: case Op::Fail:
        why = std::string(phase_.name) + " uses an array element with a computed subscript";
        return false;
      case Op::Block:
        why = std::string(phase_.name) + " calls " +
              (in.aux < program_.block_names.size() ? program_.block_names[in.aux] : std::string("a block")) +
              ", a block with memory of its own";
        return false;
      case Op::HexRound:
        why = "--ibm-float truncates every value to a System/360 float";
        return false;
      default: break;
    }
    if (CallsFunction(in) && in.aux >= program_.functions.size()) {
      why = "a function the program does not have";
      return false;
    }
  }
  return true;
}

llvm::Function* LaneEmitter::Emit(LaneLayout& layout, std::string& why) {
  if (!Check(why)) return nullptr;
  llvm::LLVMContext& ctx = module_.getContext();
  auto* type = llvm::FunctionType::get(b_.getVoidTy(), {llvm::Type::getDoublePtrTy(ctx)}, false);
  fn_ = llvm::Function::Create(type, llvm::Function::InternalLinkage, phase_.symbol, module_);
  fn_->addFnAttr(llvm::Attribute::NoUnwind);
  // Called at every stage: one copy, as the scalar step calls its DERIVATIVE.
  fn_->addFnAttr(llvm::Attribute::NoInline);
  fn_->addParamAttr(0, llvm::Attribute::NoAlias);
  vs_ = fn_->getArg(0);
  b_.SetInsertPoint(llvm::BasicBlock::Create(ctx, "entry", fn_));
  args_ = b_.CreateAlloca(Double(), b_.getInt32(MaxCallArguments(stream_)));
  current_.assign(program_.slot_count, nullptr);
  written_.assign(program_.slot_count, 0);
  loaded_.assign(program_.slot_count, 0);
  incoming_.assign(stream_.size() + 1, nullptr);
  live_ = llvm::Constant::getAllOnesValue(llvm::FixedVectorType::get(b_.getInt1Ty(), width_));
  for (std::size_t i = 0; i < stream_.size(); ++i) {
    live_ = Or(live_, incoming_[i]);
    if (live_ == nullptr) continue;  // no lane reaches it
    if (!EmitValue(stream_[i]) && !EmitControl(i)) {
      why = std::string(phase_.name) + " has opcode " + OpName(stream_[i].op) + ", which lanes do not know";
      fn_->eraseFromParent();
      return nullptr;
    }
  }
  for (std::uint32_t s = 0; s < program_.slot_count; ++s) {
    if (!written_[s]) continue;
    b_.CreateAlignedStore(current_[s], SlotPtr(s), llvm::Align(8));
  }
  b_.CreateRetVoid();
  if (!VerifyOrErase(*fn_, why)) return nullptr;
  for (std::uint32_t s = 0; s < program_.slot_count; ++s) {
    if (loaded_[s]) layout.slots.push_back(s);
    if (written_[s]) layout.written.push_back(s);
  }
  return fn_;
}

llvm::Value* LaneEmitter::Or(llvm::Value* a, llvm::Value* b) {
  if (a == nullptr) return b;
  if (b == nullptr) return a;
  if (AllTrue(a)) return a;
  if (AllTrue(b)) return b;
  return b_.CreateOr(a, b);
}

llvm::Value* LaneEmitter::Load(std::uint32_t s) {
  if (current_[s] == nullptr) {
    loaded_[s] = 1;
    current_[s] = b_.CreateAlignedLoad(Vector(), SlotPtr(s), llvm::Align(8));
  }
  return current_[s];
}

// The store of a lane at this instruction; the other lanes keep the value.
void LaneEmitter::Store(std::uint32_t s, llvm::Value* x) {
  current_[s] = AllTrue(live_) ? x : b_.CreateSelect(live_, x, Load(s));
  written_[s] = 1;
}

// `count` lanes of `x` from lane `first` on, as a vector (a double when
// count is 1); past the last lane, copies of lane 0 (a valid argument).
llvm::Value* LaneEmitter::Lanes(llvm::Value* x, unsigned first, unsigned count) {
  if (count == 1) return b_.CreateExtractElement(x, first);
  if (first == 0 && count == width_) return x;
  std::vector<int> mask;
  for (unsigned j = 0; j < count; ++j) mask.push_back(first + j < width_ ? static_cast<int>(first + j) : 0);
  return b_.CreateShuffleVector(x, mask);
}

// `operands` (W lanes each) through SLEEF's function `f` of
// vector_calls_.width values, vector_calls_.calls times; null where there
// is no such function (the caller then calls the scalar one per lane). A
// function with argument classes (SIN, COS) is called once per class some
// lane is in (vector_math.h): the first class always, the others behind a
// branch that only a lane beyond the first class takes.
llvm::Value* LaneEmitter::CallVector(const VectorFunction& f, const std::vector<llvm::Value*>& operands) {
  if (f.symbol.empty() || f.arguments != static_cast<int>(operands.size())) return nullptr;
  const unsigned w = static_cast<unsigned>(vector_calls_.width);
  llvm::Type* chunk = w == 1 ? Double() : llvm::FixedVectorType::get(Double(), w);
  auto* type = llvm::FunctionType::get(chunk, std::vector<llvm::Type*>(operands.size(), chunk), false);
  llvm::FunctionCallee callee = module_.getOrInsertFunction(f.symbol, type);
  // SLEEF's functions are pure: LLVM may share or move their calls.
  if (auto* decl = llvm::dyn_cast<llvm::Function>(callee.getCallee())) {
    decl->addFnAttr(llvm::Attribute::NoUnwind);
    decl->addFnAttr(llvm::Attribute::ReadNone);
  }
  if (f.classes.empty() || operands.size() != 1) return CallChunks(callee, operands);
  llvm::Value* x = operands[0];
  llvm::Value* magnitude = Unary(llvm::Intrinsic::fabs, x);
  llvm::Value* earlier = nullptr;  // the lanes of the classes before this one
  llvm::Value* result = nullptr;
  for (std::size_t k = 0; k <= f.classes.size(); ++k) {
    // |x| below the class's upper bound (the last class: any, NaN
    // included), and in no earlier class.
    llvm::Value* in = k < f.classes.size()
                          ? b_.CreateFCmpOLT(magnitude, Splat(f.classes[k]))
                          : llvm::Constant::getAllOnesValue(llvm::FixedVectorType::get(b_.getInt1Ty(), width_));
    if (earlier != nullptr) in = b_.CreateAnd(in, b_.CreateNot(earlier));
    earlier = earlier == nullptr ? in : b_.CreateOr(earlier, in);
    llvm::Value* argument = b_.CreateSelect(in, x, Splat(k == 0 ? 0.0 : f.classes[k - 1]));
    if (k == 0) {
      result = CallChunks(callee, {argument});
      continue;
    }
    llvm::Value* any = b_.CreateICmpNE(b_.CreateBitCast(in, b_.getIntNTy(width_)), b_.getIntN(width_, 0));
    llvm::LLVMContext& ctx = module_.getContext();
    llvm::BasicBlock* before = b_.GetInsertBlock();
    llvm::BasicBlock* call = llvm::BasicBlock::Create(ctx, "argument_class", fn_);
    llvm::BasicBlock* joined = llvm::BasicBlock::Create(ctx, "argument_class_done", fn_);
    b_.CreateCondBr(any, call, joined);
    b_.SetInsertPoint(call);
    llvm::Value* merged = b_.CreateSelect(in, CallChunks(callee, {argument}), result);
    llvm::BasicBlock* after = b_.GetInsertBlock();
    b_.CreateBr(joined);
    b_.SetInsertPoint(joined);
    llvm::PHINode* phi = b_.CreatePHI(Vector(), 2);
    phi->addIncoming(result, before);
    phi->addIncoming(merged, after);
    result = phi;
  }
  return result;
}

// One class's calls: the lanes in chunks of vector_calls_.width.
llvm::Value* LaneEmitter::CallChunks(llvm::FunctionCallee callee, const std::vector<llvm::Value*>& operands) {
  const unsigned w = static_cast<unsigned>(vector_calls_.width);
  llvm::Value* result = llvm::UndefValue::get(Vector());
  for (unsigned c = 0; c < static_cast<unsigned>(vector_calls_.calls); ++c) {
    std::vector<llvm::Value*> args;
    for (llvm::Value* x : operands) args.push_back(Lanes(x, c * w, w));
    llvm::Value* r = b_.CreateCall(callee, args);
    for (unsigned j = 0; j < w && c * w + j < width_; ++j) {
      result = b_.CreateInsertElement(result, w == 1 ? r : b_.CreateExtractElement(r, j), c * w + j);
    }
  }
  return result;
}

// `call(l)`, a scalar function's call with lane l's operands, for every
// lane; or one call for all, when every lane's `operands` hold the same
// bits (lanes stepping together, at one TIME and with the same PARAMs:
// DYNAMIC's SIN(2*PI*TIME/PERIOD), a constant's R**2), whose value is then
// each lane's: the same function of the same arguments.
template <typename Call>
llvm::Value* LaneEmitter::EachLane(const std::vector<llvm::Value*>& operands, Call call) {
  llvm::Value* each = llvm::UndefValue::get(Vector());
  if (width_ == 1) return b_.CreateInsertElement(each, call(0u), std::uint64_t{0});
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::BasicBlock* once_block = llvm::BasicBlock::Create(ctx, "same_arguments", fn_);
  llvm::BasicBlock* each_block = llvm::BasicBlock::Create(ctx, "each_lane", fn_);
  llvm::BasicBlock* joined = llvm::BasicBlock::Create(ctx, "lanes_called", fn_);
  b_.CreateCondBr(SameInEveryLane(operands), once_block, each_block);
  b_.SetInsertPoint(once_block);
  llvm::Value* once = b_.CreateVectorSplat(width_, call(0u));
  once_block = b_.GetInsertBlock();
  b_.CreateBr(joined);
  b_.SetInsertPoint(each_block);
  for (unsigned l = 0; l < width_; ++l) each = b_.CreateInsertElement(each, call(l), std::uint64_t{l});
  each_block = b_.GetInsertBlock();
  b_.CreateBr(joined);
  b_.SetInsertPoint(joined);
  llvm::PHINode* result = b_.CreatePHI(Vector(), 2);
  result->addIncoming(once, once_block);
  result->addIncoming(each, each_block);
  return result;
}

// An i1: every lane of each of `operands` (vectors of W doubles or
// integers) holds lane 0's bits.
llvm::Value* LaneEmitter::SameInEveryLane(const std::vector<llvm::Value*>& operands) {
  llvm::Value* same = b_.getTrue();
  llvm::Type* mask = b_.getIntNTy(width_);
  for (llvm::Value* x : operands) {
    llvm::Type* bits = llvm::FixedVectorType::get(b_.getIntNTy(x->getType()->getScalarSizeInBits()), width_);
    llvm::Value* lanes = b_.CreateBitCast(x, bits);
    llvm::Value* first = b_.CreateShuffleVector(lanes, std::vector<int>(width_, 0));
    llvm::Value* equal = b_.CreateBitCast(b_.CreateICmpEQ(lanes, first), mask);
    same = b_.CreateAnd(same, b_.CreateICmpEQ(equal, llvm::Constant::getAllOnesValue(mask)));
  }
  return same;
}

// The intrinsic of each lane, with that lane's arguments: SLEEF's vector
// function where there is one, else the scalar function once per lane
// (EachLane).
llvm::Value* LaneEmitter::CallIntrinsic(std::uint32_t fn, std::uint32_t first, std::uint32_t count) {
  std::vector<llvm::Value*> operands;
  for (std::uint32_t k = 0; k < count; ++k) operands.push_back(Load(first + k));
  // By name: the functions' addresses are the executable's, not this
  // module's (Program::function_names).
  // Both arms string_views: with a std::string and "" the conditional would
  // be a temporary std::string, gone before `name` is read.
  const std::string_view name =
      fn < program_.function_names.size() ? std::string_view(program_.function_names[fn]) : std::string_view();
  if (name == "SQRT") return Unary(llvm::Intrinsic::sqrt, operands[0]);
  if (llvm::Value* v = CallVector(VectorMathFunction(name, vector_calls_.width), operands)) return v;
  auto* type = llvm::FunctionType::get(Double(), {llvm::Type::getDoublePtrTy(module_.getContext()), b_.getInt32Ty()},
                                       false);
  llvm::FunctionCallee callee = module_.getOrInsertFunction(FunctionSymbol(fn), type);
  return EachLane(operands, [&](unsigned l) {
    for (std::uint32_t k = 0; k < count; ++k) {
      b_.CreateStore(b_.CreateExtractElement(operands[k], l), b_.CreateConstInBoundsGEP1_64(Double(), args_, k));
    }
    return b_.CreateCall(callee, {args_, b_.getInt32(count)});
  });
}

llvm::Value* LaneEmitter::CallPow(llvm::Value* x, llvm::Value* y) {
  if (llvm::Value* v = CallVector(VectorPowFunction(vector_calls_.width), {x, y})) return v;
  auto* type = llvm::FunctionType::get(Double(), {Double(), Double()}, false);
  llvm::FunctionCallee callee = module_.getOrInsertFunction(kPowSymbol, type);
  return EachLane({x, y}, [&](unsigned l) {
    return b_.CreateCall(callee, {b_.CreateExtractElement(x, l), b_.CreateExtractElement(y, l)});
  });
}

// `exponent`: W i64 values.
llvm::Value* LaneEmitter::CallPowInteger(llvm::Value* base, llvm::Value* exponent) {
  auto* type = llvm::FunctionType::get(Double(), {Double(), b_.getInt64Ty()}, false);
  llvm::FunctionCallee callee = module_.getOrInsertFunction(kPowIntegerSymbol, type);
  return EachLane({base, exponent}, [&](unsigned l) {
    return b_.CreateCall(callee, {b_.CreateExtractElement(base, l), b_.CreateExtractElement(exponent, l)});
  });
}


// The lanes at this instruction for which `condition` holds go to `target`;
// the others go on.
void LaneEmitter::JumpIf(std::uint32_t target, llvm::Value* condition) {
  incoming_[target] = Or(incoming_[target], And(live_, condition));
  live_ = And(live_, b_.CreateNot(condition));
}

// Jumps, Halt and the comparisons with their IF jump, as lane masks.
bool LaneEmitter::EmitControl(std::size_t i) {
  const Instr& in = stream_[i];
  if (llvm::Value* go_on = GoOnCondition(in)) {
    CompareAndJump(i, go_on);
    return true;
  }
  switch (in.op) {
    case Op::Jump:
      incoming_[in.a] = Or(incoming_[in.a], live_);
      live_ = nullptr;
      return true;
    case Op::JumpIfZero: JumpIf(in.b, b_.CreateFCmpOEQ(Load(in.a), Zero())); return true;
    case Op::Halt: live_ = nullptr; return true;
    default: return false;
  }
}

// v[d] = the condition; on to the next instruction where it holds, else to aux.
void LaneEmitter::CompareAndJump(std::size_t i, llvm::Value* condition) {
  const Instr& in = stream_[i];
  Store(in.d, Bool(condition));
  JumpIf(in.aux, b_.CreateNot(condition));
}

}  // namespace

llvm::Function* EmitLaneDerivative(llvm::Module& module, const Program& program, int width, LaneLayout& layout,
                                   std::string& why) {
  LaneEmitter emitter(module, program, width, {program.derivative, "intgrl_lane_derivative", "DERIVATIVE", true});
  return emitter.Emit(layout, why);
}

llvm::Function* EmitLaneDynamic(llvm::Module& module, const Program& program, int width, LaneLayout& layout,
                                std::string& why) {
  LaneEmitter emitter(module, program, width, {program.step_start, "intgrl_lane_dynamic", "DYNAMIC", false});
  return emitter.Emit(layout, why);
}

}  // namespace intgrl::runtime
