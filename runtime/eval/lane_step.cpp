// One fixed step of an explicit Runge-Kutta method for W lanes at once
// (jit_codegen.h: EmitLaneStep).
//
// The scalar native step (jit_step.cpp) over <W x double>: each stage's
// states y0 + h * (0 + a_i0*k_0 + a_i1*k_1 + ...) summed in j order, TIME
// the window's clamp of t + c_i*h, KEEP 0, then the vector DERIVATIVE
// (lane_codegen.cpp). t, h and the window are each lane's own, so lanes
// whose steps were shortened to land on their own events still step
// together. No fast-math flag: every lane's value is its scalar step's.
// Beside it, the breakpoint the step ends at (LaneKeepFn): DYNAMIC and the
// KEEP = 1 evaluation, which each lane's run loop would otherwise make
// alone, with glibc's functions for DERIVATIVE's (docs/performance.md,
// "Lanes: the sweep targets").
#include <llvm/IR/IRBuilder.h>

#include "runtime/eval/jit_instr.h"
#include "runtime/eval/lane_codegen.h"

namespace intgrl::runtime {
namespace {

class LaneStepEmitter {
 public:
  LaneStepEmitter(llvm::Module& module, const Tableau& tableau, const Program& program, int width,
                  llvm::Function* derivative)
      : module_(module), b_(module.getContext()), tableau_(tableau), program_(program),
        width_(static_cast<unsigned>(width)), derivative_(derivative), n_(program.state_count) {}

  bool Emit(const std::string& name);
  bool EmitKeep(const std::string& name, llvm::Function* dynamic);

 private:
  llvm::Type* Double() { return b_.getDoubleTy(); }
  llvm::Type* Vector() { return llvm::FixedVectorType::get(Double(), width_); }
  llvm::Value* Splat(double x) { return llvm::ConstantFP::get(Vector(), x); }
  llvm::Value* SlotPtr(std::uint32_t s) {
    return b_.CreateBitCast(b_.CreateConstInBoundsGEP1_64(Double(), vs_, std::uint64_t{s} * width_),
                            Vector()->getPointerTo());
  }
  llvm::Value* LoadSlot(std::uint32_t s) { return b_.CreateAlignedLoad(Vector(), SlotPtr(s), llvm::Align(8)); }
  void StoreSlot(std::uint32_t s, llvm::Value* x) { b_.CreateAlignedStore(x, SlotPtr(s), llvm::Align(8)); }
  llvm::Value* LoadLanes(llvm::Value* p) {
    return b_.CreateAlignedLoad(Vector(), b_.CreateBitCast(p, Vector()->getPointerTo()), llvm::Align(8));
  }

  void SetStates(const std::vector<double>& w);
  void SetTime(double c);

  llvm::Module& module_;
  llvm::IRBuilder<> b_;
  const Tableau& tableau_;
  const Program& program_;
  const unsigned width_;
  llvm::Function* derivative_;
  const std::uint32_t n_;
  llvm::Value *vs_ = nullptr, *t_ = nullptr, *h_ = nullptr, *lo_ = nullptr, *hi_ = nullptr;
  std::vector<llvm::Value*> y0_;
  std::vector<std::vector<llvm::Value*>> k_;  // k_[stage][state]
};

bool LaneStepEmitter::Emit(const std::string& name) {
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::Type* dptr = llvm::Type::getDoublePtrTy(ctx);
  auto* type = llvm::FunctionType::get(b_.getVoidTy(), {dptr, dptr, dptr, dptr, dptr}, false);
  llvm::Function* fn = llvm::Function::Create(type, llvm::Function::ExternalLinkage, name, module_);
  fn->addFnAttr(llvm::Attribute::NoUnwind);
  fn->addParamAttr(0, llvm::Attribute::NoAlias);
  vs_ = fn->getArg(0);
  b_.SetInsertPoint(llvm::BasicBlock::Create(ctx, "entry", fn));
  t_ = LoadLanes(fn->getArg(1));
  h_ = LoadLanes(fn->getArg(2));
  lo_ = LoadLanes(fn->getArg(3));
  hi_ = LoadLanes(fn->getArg(4));
  k_.assign(static_cast<std::size_t>(tableau_.stages()), {});
  for (std::uint32_t q = 0; q < n_; ++q) {
    y0_.push_back(LoadSlot(q));
    k_[0].push_back(LoadSlot(n_ + q));
  }
  for (int i = 1; i < tableau_.stages(); ++i) {
    SetStates(tableau_.a[i]);
    SetTime(tableau_.c[i]);
    b_.CreateCall(derivative_, {vs_});
    for (std::uint32_t q = 0; q < n_; ++q) k_[i].push_back(LoadSlot(n_ + q));
  }
  SetStates(tableau_.b);
  b_.CreateRetVoid();
  std::string why;  // the callers say only that the step could not be made
  return VerifyOrErase(*fn, why);
}

// `name`: TIME = t and KEEP = 1 in each lane, then DYNAMIC and DERIVATIVE,
// as the run loop's Breakpoint() makes them after a step.
bool LaneStepEmitter::EmitKeep(const std::string& name, llvm::Function* dynamic) {
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::Type* dptr = llvm::Type::getDoublePtrTy(ctx);
  auto* type = llvm::FunctionType::get(b_.getVoidTy(), {dptr, dptr}, false);
  llvm::Function* fn = llvm::Function::Create(type, llvm::Function::ExternalLinkage, name, module_);
  fn->addFnAttr(llvm::Attribute::NoUnwind);
  fn->addParamAttr(0, llvm::Attribute::NoAlias);
  vs_ = fn->getArg(0);
  b_.SetInsertPoint(llvm::BasicBlock::Create(ctx, "entry", fn));
  StoreSlot(program_.system_slot(SystemSlot::Time), LoadLanes(fn->getArg(1)));
  StoreSlot(program_.system_slot(SystemSlot::Keep), Splat(1.0));
  b_.CreateCall(dynamic, {vs_});
  b_.CreateCall(derivative_, {vs_});
  b_.CreateRetVoid();
  std::string why;
  return VerifyOrErase(*fn, why);
}

// The states y0 + h * sum_j w[j] k_j, each sum from zero in j order.
void LaneStepEmitter::SetStates(const std::vector<double>& w) {
  for (std::uint32_t q = 0; q < n_; ++q) {
    llvm::Value* acc = Splat(0.0);
    for (std::size_t j = 0; j < w.size(); ++j) acc = b_.CreateFAdd(acc, b_.CreateFMul(Splat(w[j]), k_[j][q]));
    StoreSlot(q, b_.CreateFAdd(y0_[q], b_.CreateFMul(h_, acc)));
  }
}

// TIME = EvalWindow::At(t + c*h) in each lane, KEEP = 0.
void LaneStepEmitter::SetTime(double c) {
  llvm::Value* t = b_.CreateFAdd(t_, b_.CreateFMul(Splat(c), h_));
  llvm::Value* upper = b_.CreateSelect(b_.CreateFCmpOGT(t, hi_), hi_, t);
  llvm::Value* clamped = b_.CreateSelect(b_.CreateFCmpOLT(t, lo_), lo_, upper);
  StoreSlot(program_.system_slot(SystemSlot::Time), clamped);
  StoreSlot(program_.system_slot(SystemSlot::Keep), Splat(0.0));
}

}  // namespace

bool EmitLaneStep(llvm::Module& module, const std::string& name, const Tableau& tableau, const Program& program,
                  int width, LaneLayout& layout, std::string& why) {
  // The lane step is straight-line code, a line per state and term (the
  // scalar step's loops for larger models, jit_step.cpp, are not here).
  if (program.state_count > kStraightLineStepStates) {
    why = "the model has more than " + std::to_string(kStraightLineStepStates) + " states";
    return false;
  }
  if (program.hex_float || program.float32) {
    why = program.hex_float ? "--ibm-float truncates the states at every evaluation"
                            : "--float32 rounds the states at every evaluation";
    return false;
  }
  llvm::Function* derivative = EmitLaneDerivative(module, program, width, layout, why);
  if (derivative == nullptr) return false;
  LaneStepEmitter emitter(module, tableau, program, width, derivative);
  if (!emitter.Emit(name)) {
    why = "invalid IR for the step";
    return false;
  }
  // The step reads and writes the states, the derivatives, TIME and KEEP,
  // besides what DERIVATIVE reads and writes.
  std::vector<char> in(program.slot_count, 0), out(program.slot_count, 0);
  for (std::uint32_t s : layout.slots) in[s] = 1;
  for (std::uint32_t s : layout.written) out[s] = 1;
  for (std::uint32_t s = 0; s < 2 * program.state_count; ++s) in[s] = out[s] = 1;
  for (SystemSlot s : {SystemSlot::Time, SystemSlot::Keep}) in[program.system_slot(s)] = out[program.system_slot(s)] = 1;
  // The breakpoint evaluation, when DYNAMIC has a vector form (else the
  // lanes make it alone, and why is not said: the steps are still shared).
  LaneLayout dynamic_layout;
  std::string dynamic_why;
  llvm::Function* dynamic = EmitLaneDynamic(module, program, width, dynamic_layout, dynamic_why);
  layout.keep = dynamic != nullptr && emitter.EmitKeep(name + "_keep", dynamic);
  std::vector<char> keep_out = out;
  if (layout.keep) {
    for (std::uint32_t s : dynamic_layout.slots) in[s] = 1;
    for (std::uint32_t s : dynamic_layout.written) keep_out[s] = 1;
  } else if (dynamic != nullptr) {
    dynamic->eraseFromParent();
  }
  // What may change within a run: the system slots and those before them,
  // and whatever DYNAMIC or DERIVATIVE writes (either of their streams).
  std::vector<char> varies(program.slot_count, 0);
  const std::uint32_t first_variable = program.system_slot(SystemSlot::Count);
  for (std::uint32_t s = 0; s < first_variable && s < program.slot_count; ++s) varies[s] = 1;
  for (const Code* code : {&program.step_start, &program.derivative}) {
    for (const std::vector<Instr>* stream : {&code->instrs, &code->run}) {
      for (const Instr& instr : *stream) {
        std::uint32_t first = 0, end = 0;
        WrittenSlots(instr, first, end);
        for (std::uint32_t s = first; s < end && s < program.slot_count; ++s) varies[s] = 1;
      }
    }
  }
  layout.slots.clear();
  layout.varying.clear();
  layout.written.clear();
  layout.keep_written.clear();
  for (std::uint32_t s = 0; s < program.slot_count; ++s) {
    if (in[s]) layout.slots.push_back(s);
    if (in[s] && varies[s]) layout.varying.push_back(s);
    if (out[s]) layout.written.push_back(s);
    if (layout.keep && keep_out[s]) layout.keep_written.push_back(s);
  }
  return true;
}

}  // namespace intgrl::runtime
