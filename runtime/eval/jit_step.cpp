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
// time do not grow with the model.
#include <llvm/IR/IRBuilder.h>

#include "runtime/eval/jit_codegen.h"
#include "runtime/eval/jit_instr.h"
#include "runtime/eval/jit_loops.h"

namespace intgrl::runtime {
namespace {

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
  // Calls body(q) for q = 0 .. n-1: written out per state for a small
  // model, a loop over q for a large one.
  template <typename Body>
  void ForEachState(Body body);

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
  std::uint32_t q = 0;
  if (n_ > kStraightLineStepStates) {
    width_ = kStateVector;
    EmitCountedLoop(b_, fn_, n_ / kStateVector, "states", "states_done",
                    [&](llvm::Value* k) { body(b_.CreateMul(k, b_.getInt64(kStateVector), "", true, true)); });
    width_ = 1;
    q = n_ / kStateVector * kStateVector;
  }
  for (; q < n_; ++q) body(b_.getInt64(q));
}

// y0 = y and k_0 = the derivatives of the evaluation before the step.
void StepEmitter::SaveStart() {
  ForEachState([&](llvm::Value* q) {
    StoreAt(y0_, q, 0, LoadAt(v_, q, 0));
    StoreAt(k_, q, 0, LoadAt(v_, q, n_));
  });
}

// The states y0 + h * sum_j w[j] k_j, each sum from zero in j order. y0
// and the k_j are read back from their buffers rather than kept as values:
// every vector register is caller-saved, so values live across the
// DERIVATIVE calls would each be spilled and reloaded anyway, and the
// register allocator's work on them doubled the step's compile time.
void StepEmitter::SetStates(const std::vector<double>& w) {
  ForEachState([&](llvm::Value* q) {
    llvm::Value* acc = Constant(0.0);
    for (std::size_t j = 0; j < w.size(); ++j) {
      llvm::Value* rate = LoadAt(k_, q, static_cast<std::uint64_t>(j) * n_);
      acc = b_.CreateFAdd(acc, b_.CreateFMul(Constant(w[j]), rate));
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
  ForEachState([&](llvm::Value* q) {
    StoreAt(k_, q, static_cast<std::uint64_t>(stage) * n_, LoadAt(v_, q, n_));
  });
}

}  // namespace

bool EmitRungeKuttaStep(llvm::Module& module, const std::string& name, const Tableau& tableau,
                        const Program& program, llvm::Function* derivative) {
  if (derivative == nullptr) return false;
  StepEmitter emitter(module, tableau, program, derivative);
  return emitter.Emit(name);
}

}  // namespace intgrl::runtime
