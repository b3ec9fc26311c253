// LLVM IR for one fixed step of an explicit Runge-Kutta method (jit_codegen.h).
//
// The function does what ExplicitRungeKutta::Advance (rk.cpp) does with the
// derivative evaluations ModelState::Evaluate makes, operation for
// operation: each stage's state is y0 + h * (0 + a_i0*k_0 + a_i1*k_1 + ...)
// summed in j order, TIME is the window's clamp of t + c_i*h, KEEP is 0,
// the evaluation count goes up before each call of the native DERIVATIVE.
// No instruction has fast-math flags, so LLVM keeps every product by a zero
// coefficient and every addition of zero: the values are the C++ stepper's,
// bit for bit. What it gains is what the C++ loop cannot know: the number
// of states and the coefficients are constants, and there is no call per stage but
// the derivative's. Up to kStraightLineStepStates states each state's
// operations are written out; beyond, each pass over the states is a loop
// doing the same operations per state, so the code's size and its compile
// time do not grow with the model. In the straight-line form a stage's
// derivatives are read from the slots DERIVATIVE computed them in
// (StageDerivativeSlots) and kept in registers for the next stage's sums,
// besides being stored in k: the same values, with two store-to-load round
// trips fewer between one stage's derivatives and the next stage's states.
#include <llvm/IR/IRBuilder.h>

#include "runtime/eval/jit_codegen.h"
#include "runtime/eval/jit_instr.h"
#include "runtime/eval/jit_loops.h"

namespace intgrl::runtime {
namespace {

// Whether `in` writes slot s (Mov2 two slots, Store its array).
bool Writes(const Instr& in, std::uint32_t s) {
  std::uint32_t first = 0, end = 0;
  WrittenSlots(in, first, end);
  return (s >= first && s < end) || (in.op == Op::Mov2 && in.b == s);
}

// The slot `in`, a copy into `slot`, copies from, or UINT32_MAX: Mov, or
// either copy of Mov2 (its first only if its second leaves the source).
std::uint32_t CopySource(const Instr& in, std::uint32_t slot) {
  if (in.op == Op::Mov && in.d == slot) return in.a;
  if (in.op != Op::Mov2) return UINT32_MAX;
  if (in.b == slot) return in.aux;
  return in.d == slot && in.b != in.a ? in.a : UINT32_MAX;
}

// Whether instruction p of `stream` runs at every call that returns
// without a fault: no Halt before it, no jump over it, no loop around it.
bool RunsEveryCall(const std::vector<Instr>& stream, std::size_t p) {
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (i < p && stream[i].op == Op::Halt) return false;
    const std::uint32_t t = JumpTarget(stream[i]);
    if (t == kNoTarget) continue;
    if ((i < p && t > p) || (i > p && t <= p)) return false;
  }
  return true;
}

bool WrittenAfter(const std::vector<Instr>& stream, std::size_t p, std::uint32_t s) {
  for (std::size_t i = p + 1; i < stream.size(); ++i) {
    if (Writes(stream[i], s)) return true;
  }
  return false;
}

// The states one pass of a state loop does, as one vector: an AVX-512
// register, two AVX2 ones. The loops are written over vectors here rather
// than vectorized by LLVM, whose loop vectorizer and the O1 pipeline it
// needs made the step's compile 151 M instructions at 1,000 cells against
// 65 M (callgrind).
constexpr unsigned kStateVector = 8;

class StepEmitter {
 public:
  StepEmitter(llvm::Module& module, const Tableau& tableau, const Program& program, llvm::Function* derivative)
      : module_(module), b_(module.getContext()), tableau_(tableau), program_(program), derivative_(derivative),
        n_(program.state_count) {}

  bool Emit(const std::string& name);

 private:
  llvm::Type* Double() { return b_.getDoubleTy(); }
  // What the state loops' bodies compute with: a double, or kStateVector
  // of them while a loop does that many states a pass.
  llvm::Type* Value() { return width_ == 1 ? Double() : llvm::FixedVectorType::get(Double(), width_); }
  llvm::Value* Constant(double x) {
    llvm::Constant* c = llvm::ConstantFP::get(Double(), x);
    return width_ == 1 ? c : llvm::ConstantVector::getSplat(llvm::ElementCount::getFixed(width_), c);
  }
  llvm::Value* Step() { return width_ == 1 ? h_ : b_.CreateVectorSplat(width_, h_); }
  llvm::Value* At(llvm::Value* base, std::uint64_t i) { return b_.CreateConstInBoundsGEP1_64(Double(), base, i); }
  llvm::Value* LoadAt(llvm::Value* base, std::uint64_t i) { return b_.CreateLoad(Double(), At(base, i)); }
  void StoreAt(llvm::Value* base, std::uint64_t i, llvm::Value* x) { b_.CreateStore(x, At(base, i)); }
  // The same with the state q a value (the loop form) and a constant offset.
  llvm::Value* At(llvm::Value* base, llvm::Value* q, std::uint64_t offset) {
    return b_.CreateInBoundsGEP(Double(), base, b_.CreateAdd(q, b_.getInt64(offset)));
  }
  llvm::Value* LoadAt(llvm::Value* base, llvm::Value* q, std::uint64_t offset) {
    return b_.CreateAlignedLoad(Value(), Cast(At(base, q, offset)), llvm::Align(8));
  }
  void StoreAt(llvm::Value* base, llvm::Value* q, std::uint64_t offset, llvm::Value* x) {
    b_.CreateAlignedStore(x, Cast(At(base, q, offset)), llvm::Align(8));
  }
  llvm::Value* Cast(llvm::Value* p) { return width_ == 1 ? p : b_.CreateBitCast(p, Value()->getPointerTo()); }
  // Calls body(q, index) for q = 0 .. n-1: written out per state for a
  // small model (index is q), a loop over q for a large one (index is
  // kInLoop, q a value of the loop, or a state after the loop's vectors).
  template <typename Body>
  void ForEachState(Body body);
  static constexpr std::uint32_t kInLoop = UINT32_MAX;
  // The derivative of state q at the stage just evaluated: the value read
  // in the straight-line form (`index`), else read back from k.
  llvm::Value* Rate(llvm::Value* q, std::uint32_t index, std::size_t stage);
  // Reads the stage's derivatives from `slots` (by state) into k and rates_.
  void KeepRates(int stage, const std::vector<std::uint32_t>& slots);

  void SaveStart();
  void SetStates(const std::vector<double>& w);
  void SetTime(double c);
  void EvaluateStage(int stage);

  llvm::Module& module_;
  llvm::IRBuilder<> b_;
  const Tableau& tableau_;
  const Program& program_;
  llvm::Function* derivative_;
  const std::uint32_t n_;
  unsigned width_ = 1;
  llvm::Function* fn_ = nullptr;
  llvm::Value *v_ = nullptr, *env_ = nullptr, *t_ = nullptr, *h_ = nullptr, *lo_ = nullptr, *hi_ = nullptr;
  llvm::Value *y0_ = nullptr, *k_ = nullptr, *evaluations_ = nullptr;
  // The straight-line form: where each state's derivative is read after a
  // stage's DERIVATIVE, and the values read at the stage rates_stage_.
  std::vector<std::uint32_t> stage_slots_;
  std::vector<llvm::Value*> rates_;
  int rates_stage_ = -1;
};

bool StepEmitter::Emit(const std::string& name) {
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::Type* dptr = llvm::Type::getDoublePtrTy(ctx);
  auto* type = llvm::FunctionType::get(
      b_.getInt64Ty(),
      {dptr, b_.getInt8PtrTy(), Double(), Double(), Double(), Double(), dptr, dptr, b_.getInt64Ty()->getPointerTo()},
      false);
  fn_ = llvm::Function::Create(type, llvm::Function::ExternalLinkage, name, module_);
  fn_->addFnAttr(llvm::Attribute::NoUnwind);
  for (unsigned arg : {0u, 6u, 7u, 8u}) fn_->addParamAttr(arg, llvm::Attribute::NoAlias);
  v_ = fn_->getArg(0);
  env_ = fn_->getArg(1);
  t_ = fn_->getArg(2);
  h_ = fn_->getArg(3);
  lo_ = fn_->getArg(4);
  hi_ = fn_->getArg(5);
  y0_ = fn_->getArg(6);
  k_ = fn_->getArg(7);
  evaluations_ = fn_->getArg(8);
  b_.SetInsertPoint(llvm::BasicBlock::Create(ctx, "entry", fn_));
  if (n_ <= kStraightLineStepStates) {
    stage_slots_ = StageDerivativeSlots(program_);
    rates_.assign(n_, nullptr);
  }
  SaveStart();
  for (int i = 1; i < tableau_.stages(); ++i) {
    SetStates(tableau_.a[i]);
    SetTime(tableau_.c[i]);
    EvaluateStage(i);
  }
  SetStates(tableau_.b);
  b_.CreateRet(b_.getInt64(static_cast<std::uint64_t>(-1)));
  std::string why;  // the callers say only that the step could not be made
  return VerifyOrErase(*fn_, why);
}

// Beyond kStraightLineStepStates the loop does kStateVector states a pass
// as one vector (the same operation on each state, so the same values),
// and the states left over one by one after it.
template <typename Body>
void StepEmitter::ForEachState(Body body) {
  if (n_ <= kStraightLineStepStates) {
    for (std::uint32_t q = 0; q < n_; ++q) body(b_.getInt64(q), q);
    return;
  }
  width_ = kStateVector;
  EmitCountedLoop(b_, fn_, n_ / kStateVector, "states", "states_done", [&](llvm::Value* k) {
    body(b_.CreateMul(k, b_.getInt64(kStateVector), "", true, true), kInLoop);
  });
  width_ = 1;
  for (std::uint32_t q = n_ / kStateVector * kStateVector; q < n_; ++q) body(b_.getInt64(q), kInLoop);
}

llvm::Value* StepEmitter::Rate(llvm::Value* q, std::uint32_t index, std::size_t stage) {
  if (index != kInLoop && static_cast<int>(stage) == rates_stage_) return rates_[index];
  return LoadAt(k_, q, static_cast<std::uint64_t>(stage) * n_);
}

void StepEmitter::KeepRates(int stage, const std::vector<std::uint32_t>& slots) {
  ForEachState([&](llvm::Value* q, std::uint32_t index) {
    llvm::Value* rate = index != kInLoop ? LoadAt(v_, slots[index]) : LoadAt(v_, q, n_);
    StoreAt(k_, q, static_cast<std::uint64_t>(stage) * n_, rate);
    if (index != kInLoop) rates_[index] = rate;
  });
  rates_stage_ = stage;
}

// y0 = y and k_0 = the derivatives of the evaluation before the step (made
// before this call, so read from the derivative slots themselves).
void StepEmitter::SaveStart() {
  ForEachState([&](llvm::Value* q, std::uint32_t index) {
    StoreAt(y0_, q, 0, LoadAt(v_, q, 0));
    llvm::Value* rate = LoadAt(v_, q, n_);
    StoreAt(k_, q, 0, rate);
    if (index != kInLoop) rates_[index] = rate;
  });
  rates_stage_ = 0;
}

// The states y0 + h * sum_j w[j] k_j, each sum from zero in j order. y0
// and the k_j are read back from their buffers rather than kept as values:
// every vector register is caller-saved, so values live across the
// DERIVATIVE calls would each be spilled and reloaded anyway, and the
// register allocator's work on them doubled the step's compile time.
void StepEmitter::SetStates(const std::vector<double>& w) {
  ForEachState([&](llvm::Value* q, std::uint32_t index) {
    llvm::Value* acc = Constant(0.0);
    for (std::size_t j = 0; j < w.size(); ++j) {
      acc = b_.CreateFAdd(acc, b_.CreateFMul(Constant(w[j]), Rate(q, index, j)));
    }
    StoreAt(v_, q, 0, b_.CreateFAdd(LoadAt(y0_, q, 0), b_.CreateFMul(Step(), acc)));
  });
}

// TIME = EvalWindow::At(t + c*h), KEEP = 0.
void StepEmitter::SetTime(double c) {
  llvm::Value* t = b_.CreateFAdd(t_, b_.CreateFMul(Constant(c), h_));
  llvm::Value* upper = b_.CreateSelect(b_.CreateFCmpOGT(t, hi_), hi_, t);
  llvm::Value* clamped = b_.CreateSelect(b_.CreateFCmpOLT(t, lo_), lo_, upper);
  StoreAt(v_, program_.system_slot(SystemSlot::Time), clamped);
  StoreAt(v_, program_.system_slot(SystemSlot::Keep), Constant(0.0));
}

// Counts the evaluation, calls DERIVATIVE, returns what it returned if it
// faulted, else keeps the stage's derivatives.
void StepEmitter::EvaluateStage(int stage) {
  llvm::Value* count = b_.CreateLoad(b_.getInt64Ty(), evaluations_);
  b_.CreateStore(b_.CreateAdd(count, b_.getInt64(1)), evaluations_);
  llvm::CallInst* at = b_.CreateCall(derivative_, {v_, env_});
  // Five copies of DERIVATIVE in a step would cost their compile time and
  // code size for a call saved per stage.
  at->setIsNoInline();
  llvm::LLVMContext& ctx = module_.getContext();
  auto* fault = llvm::BasicBlock::Create(ctx, "fault", fn_);
  auto* next = llvm::BasicBlock::Create(ctx, "stage", fn_);
  b_.CreateCondBr(b_.CreateICmpSGE(at, b_.getInt64(0)), fault, next);
  b_.SetInsertPoint(fault);
  b_.CreateRet(at);
  b_.SetInsertPoint(next);
  KeepRates(stage, stage_slots_);
}

}  // namespace

std::vector<std::uint32_t> StageDerivativeSlots(const Program& program) {
  const std::uint32_t n = program.state_count;
  std::vector<std::uint32_t> from(n);
  for (std::uint32_t q = 0; q < n; ++q) from[q] = program.derivative_slot(q);
  const Code& code = program.derivative;
  const std::vector<Instr>& stream = code.run.empty() ? code.instrs : code.run;
  // A block gets the slot array and may write any slot.
  for (const Instr& in : stream) {
    if (in.op == Op::Block) return from;
  }
  for (std::uint32_t q = 0; q < n; ++q) {
    // p: just after the last instruction that writes the derivative slot.
    std::size_t p = stream.size();
    while (p > 0 && !Writes(stream[p - 1], from[q])) --p;
    if (p-- == 0) continue;  // nothing writes it
    const std::uint32_t source = CopySource(stream[p], from[q]);
    if (source < program.slot_count && RunsEveryCall(stream, p) && !WrittenAfter(stream, p, source)) {
      from[q] = source;
    }
  }
  return from;
}

bool EmitRungeKuttaStep(llvm::Module& module, const std::string& name, const Tableau& tableau,
                        const Program& program, llvm::Function* derivative) {
  if (derivative == nullptr) return false;
  StepEmitter emitter(module, tableau, program, derivative);
  return emitter.Emit(name);
}

}  // namespace intgrl::runtime
