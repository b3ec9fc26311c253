// LLVM IR for one instruction stream (jit_codegen.h).
//
// Every instruction becomes the IR of its handler in eval.cpp: the same
// loads from and stores to the slot array, the same IEEE operations on the
// same operands in the same order (those that compute a value from slots
// emitted by InstrEmitter, jit_instr.h, which the lanes share). No instruction carries fast-math flags,
// so LLVM's optimizer may only make changes that keep every value (store
// to load forwarding, dead code, branch folding), and the target is set up
// with FP contraction off (jit.cpp): no multiply-add is fused.
//
// The slot array is `noalias`: only the code and the blocks it calls (which
// get pointers into it) touch it while a phase runs. In a stream that calls
// no block, every slot the code names one at a time inside a loop (between
// a backward jump and its target), outside the arrays its subscripts and
// copy loops reach, is a local of the function: read from the slot array
// where the function starts and, if the code stores to it, written back
// wherever it returns (one exit block), so that the slot array holds what
// the interpreter's would between phases and after a fault. LLVM keeps such
// locals in registers, also across the stores of a DO loop into an array
// element, which it could not do for the slots themselves (it may not move
// a store to memory another thread could see out of a loop that may exit
// early). The other slots stay in the slot array, where LLVM forwards
// stores to loads in straight-line code as well: as locals they would cost
// a load and a store at each call (a fifth of the heat equation's run at 10
// cells, whose DERIVATIVE is called 6,000,000 times). An intrinsic gets a
// copy of its arguments on the stack, as a pointer that is not into the
// slot array, so LLVM may keep slot values in registers across the call.
// The C++ functions the interpreter calls (the intrinsics and blocks of
// Program::functions and Program::blocks, std::pow, stdlib::PowInteger,
// HexFloatTruncate) are called by name, "intgrl_function_3" and the like:
// the JIT defines each name at its address in this process
// (ExternalSymbols), so the compiled object holds no address of this
// process and the code cache can give it to the next one.
#include "runtime/eval/jit_codegen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <bit>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/MDBuilder.h>

#include "runtime/common/ibm_float.h"
#include "runtime/eval/jit_do_loops.h"
#include "runtime/eval/jit_instr.h"
#include "runtime/eval/jit_loops.h"
#include "runtime/eval/vector_math.h"

namespace intgrl::runtime {
namespace {

// The DO loops run unchecked take whole numbers below this in magnitude
// (start, step, limits, offsets), so that no sum of them overflows.
constexpr double kWholeLimit = 2147483648.0;

constexpr const char* kCallBlockSymbol = "intgrl_call_block";
constexpr const char* kStopRunSymbol = "intgrl_stop_run";
constexpr const char* kHexFloatTruncateSymbol = "intgrl_hex_float_truncate";
std::string BlockSymbol(std::size_t i) { return "intgrl_block_" + std::to_string(i); }

// A block's call as eval.cpp makes it: the context from TIME and KEEP, and
// the statement of a message the block raised.
double CallBlock(stdlib::BlockFn fn, double* v, std::uint32_t a, std::uint32_t b,
                 const ExecEnv* env, std::uint32_t time_slot, std::uint32_t keep_slot,
                 std::uint32_t statement) {
  std::size_t events = env->events->size();
  double out = fn(&v[a], &v[b],
                  stdlib::BlockContext{v[time_slot], v[keep_slot] != 0.0, env->tables, env->events,
                                       v, env->slot_count, env->dumps});
  if (env->events->size() != events) env->events->back().statement = statement;
  return out;
}

// The code stopped (a GO TO loop, a subscript out of range, IMPL's
// iteration limit), recorded as eval.cpp records it; returns `at`.
long long StopRun(const ExecEnv* env, std::uint64_t kind, double value, long long at) {
  if (env->fault != nullptr) *env->fault = ExecFault{static_cast<ExecFault::Kind>(kind), value};
  return at;
}

bool EndsBlock(const Instr& in) {
  return JumpTarget(in) != kNoTarget || in.op == Op::Halt || in.op == Op::Fail;
}

class PhaseEmitter final : public InstrEmitter {
 public:
  PhaseEmitter(llvm::Module& module, const Code& code, const Program& program,
               const std::vector<bool>& fixed_constants, const RunConstants* run = nullptr)
      : InstrEmitter(module, llvm::Type::getDoubleTy(module.getContext())),
        code_(code),
        program_(program),
        stream_(code.run.empty() ? code.instrs : code.run),
        fixed_(fixed_constants),
        run_(run) {}

  bool Emit(const std::string& name, const JitOptions& options, std::string& why);

 private:
  bool Check(const JitOptions& options, std::string& why) const;
  void MakeBlocks();
  bool EmitInstr(std::size_t i);
  bool EmitControl(std::size_t i);

  std::uint32_t Origin(std::size_t i) const {
    return code_.run.empty() ? static_cast<std::uint32_t>(i) : code_.run_origin[i];
  }
  llvm::Type* DoublePtr() { return llvm::Type::getDoublePtrTy(module_.getContext()); }
  llvm::Value* SlotPtr(std::uint32_t s) { return b_.CreateConstInBoundsGEP1_64(Double(), v_, s); }
  llvm::Value* Load(std::uint32_t s) override {
    if ((fold_all_ && Foldable(s)) || s == folded_[0] || s == folded_[1]) {
      return llvm::ConstantFP::get(Double(), FoldedValue(s));
    }
    return b_.CreateLoad(Double(), Place(s));
  }
  bool Fixed(std::uint32_t s) const { return s < fixed_.size() && fixed_[s]; }
  // A literal no code writes, or one of the run constants this function is
  // made for, and its value.
  bool Foldable(std::uint32_t s) const { return Fixed(s) || RunValue(s) != nullptr; }
  double FoldedValue(std::uint32_t s) const {
    const double* run = RunValue(s);
    return run != nullptr ? *run : program_.initial_values[s];
  }
  const double* RunValue(std::uint32_t s) const;
  void EmitRunCheck();
  bool CopiesIntoDerivatives(const Instr& in) const;
  void EmitDerivativeCopy(const Instr& in);
  llvm::Value* LoadOnItsOwn(std::uint32_t s);
  void ChooseFoldedConstants(const Instr& in);
  void Store(std::uint32_t s, llvm::Value* x) override {
    llvm::Value* place = Place(s);
    if (locals_.contains(s)) written_.insert(s);
    b_.CreateStore(x, place);
  }
  // Where slot s lives while the function runs: its local, or the slot array.
  llvm::Value* Place(std::uint32_t s);
  void FindSlotsInMemory();
  void FindDoLoops();
  llvm::Value* WholeNumber(llvm::Value* x, llvm::Value*& ok);
  llvm::Value* AssumedWholeNumber(std::uint32_t slot, std::uint32_t from, llvm::Value*& ok);
  std::uint32_t StepSource(const DoLoop& loop) const;
  void EmitUncheckedIterations(const DoLoop& loop);
  void EmitExit();
  llvm::Value* Callee(const std::string& name, llvm::FunctionType* type) {
    return module_.getOrInsertFunction(name, type).getCallee();
  }
  llvm::Value* CallIntrinsic(std::uint32_t fn, std::uint32_t first, std::uint32_t count) override;
  llvm::Value* CallBlockAt(std::size_t i);
  llvm::Value* CallPowInteger(llvm::Value* base, llvm::Value* exponent) override;
  llvm::Value* CallPow(llvm::Value* x, llvm::Value* y) override;
  llvm::Value* CallHexFloatTruncate(llvm::Value* x);
  void CompareAndJump(std::size_t i, llvm::Value* condition);
  void EmitJump(std::size_t i);
  llvm::BasicBlock* StopBlock(std::uint32_t origin);
  void EmitStop(ExecFault::Kind kind, llvm::Value* value, std::uint32_t origin);
  llvm::Value* ElementPtr(std::size_t i, std::uint32_t first);
  void Return(std::int64_t value) { Return(b_.getInt64(static_cast<std::uint64_t>(value))); }
  // Returns `value` through the exit block, which writes the locals back.
  void Return(llvm::Value* value) {
    result_->addIncoming(value, b_.GetInsertBlock());
    b_.CreateBr(exit_);
  }

  const Code& code_;
  const Program& program_;
  const std::vector<Instr>& stream_;
  llvm::Function* fn_ = nullptr;
  llvm::Value* v_ = nullptr;
  llvm::Value* env_ = nullptr;
  llvm::Value* args_ = nullptr;   // the stack copy of an intrinsic's arguments
  llvm::Value* jumps_ = nullptr;  // backward jumps taken (GO TO loops)
  std::vector<llvm::BasicBlock*> blocks_;  // blocks_[i]: the block instruction i starts, or null
  std::vector<bool> starts_block_;         // blocks_[i] != null
  std::unordered_map<std::size_t, DoLoop> do_loops_;  // by the body's first instruction
  std::unordered_set<std::uint32_t> do_bounds_;      // their variables, limits and steps
  // While a DO loop's iterations are emitted unchecked: I as an integer,
  // and where each Load's or Store's element k = I + offset is, k - 1 +
  // the array's first slot - I.
  llvm::Value* unchecked_index_ = nullptr;
  std::unordered_map<std::size_t, llvm::Value*> element_base_;
  llvm::BasicBlock* entry_ = nullptr;
  llvm::BasicBlock* exit_ = nullptr;
  llvm::PHINode* result_ = nullptr;  // the value the function returns, in exit_
  // Whether the stream may keep slots in locals: it calls no block (which
  // reads and writes the slot array by pointer).
  bool locals_allowed_ = false;
  // The slot ranges [first, end) the code reaches through the slot array (an
  // array's elements by subscript, copy loops), sorted and merged.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> in_memory_;
  // The slots the code names inside a loop (between a backward jump and its
  // target), the only ones kept in locals: elsewhere LLVM forwards a slot's
  // stores to its loads in memory as well, and a local would cost a load
  // where the function starts and a store where it returns at every call.
  std::unordered_set<std::uint32_t> in_loops_;
  std::unordered_map<std::uint32_t, llvm::AllocaInst*> locals_;
  std::vector<std::uint32_t> local_order_;  // the locals' slots, in the order they were made
  std::unordered_set<std::uint32_t> written_;  // the locals the code stores to
  // FixedConstantSlots; those read as IR constants: every one while
  // fold_all_ is set (a DO loop's check), else the instruction's folded_.
  static constexpr std::uint32_t kNoSlot = UINT32_MAX;
  const std::vector<bool>& fixed_;
  const RunConstants* run_ = nullptr;
  bool fold_all_ = false;
  std::array<std::uint32_t, 2> folded_ = {kNoSlot, kNoSlot};
};

// The slot ranges the stream reaches through the slot array, and whether it
// calls a block.
void PhaseEmitter::FindSlotsInMemory() {
  locals_allowed_ = true;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
  const std::vector<bool>& starts_block = starts_block_;
  for (std::size_t i = 0; i < stream_.size(); ++i) {
    const Instr& in = stream_[i];
    if (in.op == Op::Block) locals_allowed_ = false;
    if (in.op == Op::Load) ranges.emplace_back(in.a, in.a + in.aux);
    if (in.op == Op::Store) ranges.emplace_back(in.d, in.d + in.aux);
    if (CopyRun run = FindCopyRun(stream_, i, starts_block); run.count > 0) {
      ranges.emplace_back(run.dest, run.dest + run.count);
      ranges.emplace_back(run.source, run.source + run.count);
      i += run.instructions - 1;
    }
  }
  for (std::size_t j = 0; j < stream_.size(); ++j) {
    const Instr& jump = stream_[j];
    if (jump.op != Op::Jump || jump.a > j) continue;
    for (std::size_t i = jump.a; i < j; ++i) {
      // Every field that may name a slot, and an intrinsic's arguments.
      const Instr& in = stream_[i];
      in_loops_.insert({in.d, in.a, in.b, in.aux});
      if (in.op == Op::Call) {
        for (std::uint32_t k = 0; k < in.b; ++k) in_loops_.insert(in.a + k);
      }
    }
  }
  std::sort(ranges.begin(), ranges.end());
  for (const auto& r : ranges) {
    if (!in_memory_.empty() && r.first <= in_memory_.back().second) {
      in_memory_.back().second = std::max(in_memory_.back().second, r.second);
    } else {
      in_memory_.push_back(r);
    }
  }
}

llvm::Value* PhaseEmitter::Place(std::uint32_t s) {
  if (!locals_allowed_ || !in_loops_.contains(s)) return SlotPtr(s);
  if (auto it = locals_.find(s); it != locals_.end()) return it->second;
  auto range = std::upper_bound(in_memory_.begin(), in_memory_.end(), std::make_pair(s, 0xffffffffu));
  if (range != in_memory_.begin() && s < std::prev(range)->second) return SlotPtr(s);
  // The local starts as the slot's value, in the entry block.
  llvm::IRBuilder<> entry(entry_);
  if (llvm::Instruction* branch = entry_->getTerminator()) entry.SetInsertPoint(branch);
  llvm::AllocaInst* local = entry.CreateAlloca(Double());
  entry.CreateStore(entry.CreateLoad(Double(), entry.CreateConstInBoundsGEP1_64(Double(), v_, s)), local);
  locals_.emplace(s, local);
  local_order_.push_back(s);
  return local;
}

// The exit block: the locals the code stores to back into their slots (the
// others still hold their slot's value), then the result.
void PhaseEmitter::EmitExit() {
  b_.SetInsertPoint(exit_);
  for (std::uint32_t s : local_order_) {
    if (written_.contains(s)) b_.CreateStore(b_.CreateLoad(Double(), locals_.at(s)), SlotPtr(s));
  }
  b_.CreateRet(result_);
}

// Refuses a stream with an opcode to be treated as unknown, a jump out of
// the stream, or a function index the program does not have; the
// generator's own unknown opcodes are found while emitting.
bool PhaseEmitter::Check(const JitOptions& options, std::string& why) const {
  for (const Instr& in : stream_) {
    if (std::find(options.refuse.begin(), options.refuse.end(), in.op) != options.refuse.end()) {
      why = std::string("opcode ") + OpName(in.op);
      return false;
    }
    std::uint32_t t = JumpTarget(in);
    if (t != kNoTarget && t > stream_.size()) {
      why = "a jump out of the stream";
      return false;
    }
    if ((CallsFunction(in) && in.aux >= program_.functions.size()) ||
        (in.op == Op::Block && in.aux >= program_.blocks.size())) {
      why = "a function the program does not have";
      return false;
    }
  }
  return true;
}

bool PhaseEmitter::Emit(const std::string& name, const JitOptions& options, std::string& why) {
  if (!Check(options, why)) return false;
  llvm::LLVMContext& ctx = module_.getContext();
  auto* type = llvm::FunctionType::get(b_.getInt64Ty(), {DoublePtr(), b_.getInt8PtrTy()}, false);
  fn_ = llvm::Function::Create(type, llvm::Function::ExternalLinkage, name, module_);
  fn_->addFnAttr(llvm::Attribute::NoUnwind);
  fn_->addParamAttr(0, llvm::Attribute::NoAlias);
  v_ = fn_->getArg(0);
  env_ = fn_->getArg(1);
  entry_ = llvm::BasicBlock::Create(ctx, "entry", fn_);
  exit_ = llvm::BasicBlock::Create(ctx, "exit", fn_);
  result_ = llvm::PHINode::Create(b_.getInt64Ty(), 2, "result", exit_);
  b_.SetInsertPoint(entry_);
  args_ = b_.CreateAlloca(Double(), b_.getInt32(MaxCallArguments(stream_)));
  jumps_ = b_.CreateAlloca(b_.getInt64Ty());
  b_.CreateStore(b_.getInt64(0), jumps_);
  if (run_ != nullptr) EmitRunCheck();
  MakeBlocks();
  FindSlotsInMemory();
  FindDoLoops();
  for (std::size_t i = 0; i <= stream_.size(); ++i) {
    if (blocks_[i] != nullptr) {
      if (b_.GetInsertBlock()->getTerminator() == nullptr) {
        // The way into a DO loop's body from the statements before it.
        auto loop = do_loops_.find(i);
        if (loop != do_loops_.end()) {
          EmitUncheckedIterations(loop->second);
        } else {
          b_.CreateBr(blocks_[i]);
        }
      }
      b_.SetInsertPoint(blocks_[i]);
    }
    if (i == stream_.size()) break;
    if (CopyRun run = FindCopyRun(stream_, i, starts_block_); run.count > 0) {
      EmitCopyLoop(b_, fn_, v_, run);
      i += run.instructions - 1;
      continue;
    }
    if (!EmitInstr(i)) {
      why = std::string("opcode ") + OpName(stream_[i].op);
      fn_->eraseFromParent();
      return false;
    }
  }
  if (b_.GetInsertBlock()->getTerminator() == nullptr) Return(-1);
  EmitExit();
  return VerifyOrErase(*fn_, why);
}

// A basic block starts at 0, at every jump target and after every jump or
// Halt; blocks_[size] is the end of a stream without Halt.
void PhaseEmitter::MakeBlocks() {
  llvm::LLVMContext& ctx = module_.getContext();
  blocks_.assign(stream_.size() + 1, nullptr);
  auto make = [&](std::size_t i) {
    if (blocks_[i] == nullptr) blocks_[i] = llvm::BasicBlock::Create(ctx, llvm::Twine("i") + llvm::Twine(i), fn_);
  };
  make(0);
  for (std::size_t i = 0; i < stream_.size(); ++i) {
    std::uint32_t t = JumpTarget(stream_[i]);
    if (t != kNoTarget) make(t);
    if (EndsBlock(stream_[i])) make(i + 1);
  }
  starts_block_.resize(blocks_.size());
  for (std::size_t i = 0; i < blocks_.size(); ++i) starts_block_[i] = blocks_[i] != nullptr;
}

// The DO loops whose iterations may run unchecked, by their body's start.
void PhaseEmitter::FindDoLoops() {
  for (std::size_t i = 0; i < stream_.size(); ++i) {
    if (stream_[i].op != Op::Jump || stream_[i].a >= i) continue;
    DoLoop loop = FindDoLoop(stream_, i, starts_block_);
    if (!loop.found()) continue;
    do_bounds_.insert({loop.var, loop.end, loop.step});
    do_loops_.emplace(loop.body, std::move(loop));
  }
}

// x as an integer, and ok' = ok and x is a whole number below 2^31 in
// magnitude (not NaN, not infinite). The conversion reads 0 otherwise, so
// that it is never out of range.
llvm::Value* PhaseEmitter::WholeNumber(llvm::Value* x, llvm::Value*& ok) {
  llvm::Value* small =
      b_.CreateFCmpOLT(Unary(llvm::Intrinsic::fabs, x), llvm::ConstantFP::get(Double(), kWholeLimit));
  llvm::Value* n = b_.CreateFPToSI(b_.CreateSelect(small, x, Zero()), b_.getInt64Ty());
  ok = b_.CreateAnd(ok, b_.CreateAnd(small, b_.CreateFCmpOEQ(b_.CreateSIToFP(n, Double()), x)));
  return n;
}

// v[slot] as an integer, and ok' = ok and it is a whole number. When
// v[from] starts as a nonzero whole number (a constant's slot), the code
// checks that v[slot] is that number and uses it as a constant: LLVM then
// sees how far apart a loop's elements are, and may vectorize it.
llvm::Value* PhaseEmitter::AssumedWholeNumber(std::uint32_t slot, std::uint32_t from, llvm::Value*& ok) {
  const double assumed = program_.initial_values[from];
  llvm::Value* value = Load(slot);
  if (assumed == 0.0 || std::trunc(assumed) != assumed || std::fabs(assumed) >= kWholeLimit) {
    return WholeNumber(value, ok);
  }
  ok = b_.CreateAnd(ok, b_.CreateFCmpOEQ(value, llvm::ConstantFP::get(Double(), assumed)));
  return b_.getInt64(static_cast<std::uint64_t>(static_cast<std::int64_t>(assumed)));
}

// The slot a DO loop's step is copied from before its body (DO I=1,N,2
// copies a constant's slot), or the step's own slot (1 unless the DO
// gives a step).
std::uint32_t PhaseEmitter::StepSource(const DoLoop& loop) const {
  for (std::size_t j = loop.body; j-- > 0;) {
    const Instr& in = stream_[j];
    if (in.op == Op::Store || (in.d != loop.step && !(in.op == Op::Mov2 && in.b == loop.step))) continue;
    if (in.op == Op::Mov) return in.a;
    if (in.op == Op::Mov2) return in.d == loop.step ? in.a : in.aux;
    return loop.step;
  }
  return loop.step;
}

// The way into `loop`'s body: if every iteration's subscripts are inside
// their arrays (jit_do_loops.h), every iteration as a counted loop over I
// in integers with unchecked elements, then the DO's own increment and
// test, which leave the loop; else the checked body. The iterations, their
// values and the backward jumps counted are the checked loop's: I starts
// at `start` and goes by `step` while (end - I) * step >= 0, that is,
// while I <= floor(end) (step > 0) or I >= ceil(end) (step < 0), I and the
// limits being whole numbers.
void PhaseEmitter::EmitUncheckedIterations(const DoLoop& loop) {
  llvm::Type* i64 = b_.getInt64Ty();
  llvm::Value* ok = b_.getTrue();
  // The check reads the fixed constants (a start, a step, an offset) as IR
  // constants: it is the JIT's own code, which raises no flag, and LLVM
  // then folds what it can of it and sees the loop's first index.
  fold_all_ = true;
  llvm::Value* start_value = Load(loop.var);
  llvm::Value* start = WholeNumber(start_value, ok);
  // I's first value is `start` bit for bit (not -0).
  ok = b_.CreateAnd(ok, b_.CreateICmpEQ(b_.CreateBitCast(start_value, i64),
                                         b_.CreateBitCast(b_.CreateSIToFP(start, Double()), i64)));
  llvm::Value* step = AssumedWholeNumber(loop.step, StepSource(loop), ok);
  ok = b_.CreateAnd(ok, b_.CreateICmpNE(step, b_.getInt64(0)));
  ok = b_.CreateAnd(ok, b_.CreateFCmpOEQ(Load(loop.zero), Zero()));
  llvm::Value* up = b_.CreateICmpSGT(step, b_.getInt64(0));
  llvm::Value* end_value = Load(loop.end);
  llvm::Value* end = WholeNumber(b_.CreateSelect(up, Unary(llvm::Intrinsic::floor, end_value),
                                                 Unary(llvm::Intrinsic::ceil, end_value)),
                                 ok);
  llvm::Value* span = b_.CreateSelect(up, b_.CreateSub(end, start), b_.CreateSub(start, end));
  llvm::Value* stride = b_.CreateSelect(up, step, b_.CreateNeg(step));
  // At least two iterations; the divisor is 1 where the test fails already.
  ok = b_.CreateAnd(ok, b_.CreateICmpSGE(span, stride));
  llvm::Value* unchecked = b_.CreateUDiv(span, b_.CreateSelect(ok, stride, b_.getInt64(1)));  // trips - 1
  llvm::Value* last = b_.CreateAdd(start, b_.CreateMul(unchecked, step));
  llvm::Value* low = b_.CreateSelect(up, start, last);
  llvm::Value* high = b_.CreateSelect(up, last, start);
  llvm::Value* jumps = b_.CreateAdd(b_.CreateLoad(i64, jumps_), unchecked);
  ok = b_.CreateAnd(ok, b_.CreateICmpSLE(jumps, b_.getInt64(static_cast<std::uint64_t>(kMaxBackwardJumps))));
  element_base_.clear();
  for (const DoLoopAccess& access : loop.accesses) {
    const Instr& in = stream_[access.instr];
    llvm::Value* offset = b_.getInt64(0);
    if (access.offset != DoLoopAccess::kNoOffset) {
      offset = AssumedWholeNumber(access.offset, access.offset, ok);
      if (access.sign < 0) offset = b_.CreateNeg(offset);
    }
    ok = b_.CreateAnd(ok, b_.CreateICmpSGE(b_.CreateAdd(low, offset), b_.getInt64(1)));
    ok = b_.CreateAnd(ok, b_.CreateICmpSLE(b_.CreateAdd(high, offset), b_.getInt64(in.aux)));
    const std::uint32_t first = in.op == Op::Load ? in.a : in.d;
    element_base_[access.instr] = b_.CreateAdd(offset, b_.getInt64(static_cast<std::uint64_t>(first) - 1));
  }
  fold_all_ = false;
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::BasicBlock* before = b_.GetInsertBlock();
  llvm::BasicBlock* body = llvm::BasicBlock::Create(ctx, "do_unchecked", fn_);
  llvm::BasicBlock* after_loop = llvm::BasicBlock::Create(ctx, "do_done", fn_);
  b_.CreateCondBr(ok, body, blocks_[loop.body]);
  b_.SetInsertPoint(body);
  llvm::PHINode* k = b_.CreatePHI(i64, 2);
  llvm::PHINode* i = b_.CreatePHI(i64, 2);
  k->addIncoming(b_.getInt64(0), before);
  i->addIncoming(start, before);
  Store(loop.var, b_.CreateSIToFP(i, Double()));
  unchecked_index_ = i;
  for (std::size_t j = loop.body; j < loop.close; ++j) {
    CopyRun run = FindCopyRun(stream_, j, starts_block_);
    if (run.count > 0 && j + run.instructions <= loop.close) {
      EmitCopyLoop(b_, fn_, v_, run);
      j += run.instructions - 1;
      continue;
    }
    EmitInstr(j);
  }
  unchecked_index_ = nullptr;
  llvm::Value* next_k = b_.CreateAdd(k, b_.getInt64(1), "", true, true);
  k->addIncoming(next_k, b_.GetInsertBlock());
  i->addIncoming(b_.CreateNSWAdd(i, step), b_.GetInsertBlock());
  b_.CreateCondBr(b_.CreateICmpULE(next_k, unchecked), body, after_loop);
  // After the last iteration (I is `last`, the body's temporaries hold what
  // it left): the DO's increment and test, which leave the loop.
  b_.SetInsertPoint(after_loop);
  b_.CreateStore(jumps, jumps_);
  for (std::size_t j = loop.close; j < loop.close + 3; ++j) EmitInstr(j);
}

llvm::Value* PhaseEmitter::CallIntrinsic(std::uint32_t fn, std::uint32_t first, std::uint32_t count) {
  for (std::uint32_t k = 0; k < count; ++k) {
    b_.CreateStore(Load(first + k), b_.CreateConstInBoundsGEP1_64(Double(), args_, k));
  }
  auto* type = llvm::FunctionType::get(Double(), {DoublePtr(), b_.getInt32Ty()}, false);
  return b_.CreateCall(type, Callee(FunctionSymbol(fn), type), {args_, b_.getInt32(count)});
}

llvm::Value* PhaseEmitter::CallBlockAt(std::size_t i) {
  const Instr& in = stream_[i];
  llvm::Type* u32 = b_.getInt32Ty();
  llvm::Type* ptr = b_.getInt8PtrTy();
  auto* type = llvm::FunctionType::get(Double(), {ptr, DoublePtr(), u32, u32, ptr, u32, u32, u32}, false);
  // The block's function is CallBlock's argument, not called here.
  llvm::Value* block_ptr = b_.CreatePointerCast(
      Callee(BlockSymbol(in.aux), llvm::FunctionType::get(b_.getVoidTy(), false)), ptr);
  std::uint32_t statement = code_.statement_of[Origin(i)];
  return b_.CreateCall(type, Callee(kCallBlockSymbol, type),
                       {block_ptr, v_, b_.getInt32(in.a), b_.getInt32(in.b), env_,
                        b_.getInt32(program_.system_slot(SystemSlot::Time)),
                        b_.getInt32(program_.system_slot(SystemSlot::Keep)), b_.getInt32(statement)});
}

llvm::Value* PhaseEmitter::CallPowInteger(llvm::Value* base, llvm::Value* exponent) {
  auto* type = llvm::FunctionType::get(Double(), {Double(), b_.getInt64Ty()}, false);
  return b_.CreateCall(type, Callee(kPowIntegerSymbol, type), {base, exponent});
}

llvm::Value* PhaseEmitter::CallHexFloatTruncate(llvm::Value* x) {
  auto* type = llvm::FunctionType::get(Double(), {Double()}, false);
  return b_.CreateCall(type, Callee(kHexFloatTruncateSymbol, type), {x});
}

llvm::Value* PhaseEmitter::CallPow(llvm::Value* x, llvm::Value* y) {
  auto* type = llvm::FunctionType::get(Double(), {Double(), Double()}, false);
  return b_.CreateCall(type, Callee(kPowSymbol, type), {x, y});
}

// The value opcodes as InstrEmitter emits them, but for the two only the
// phases have: a block's call and --ibm-float's rounding.
bool PhaseEmitter::EmitInstr(std::size_t i) {
  const Instr& in = stream_[i];
  ChooseFoldedConstants(in);
  bool emitted = true;
  switch (in.op) {
    case Op::HexRound: Store(in.d, CallHexFloatTruncate(Load(in.a))); break;
    case Op::Block: Store(in.d, CallBlockAt(i)); break;
    case Op::Mov:
    case Op::Mov2:
      if (CopiesIntoDerivatives(in)) {
        EmitDerivativeCopy(in);
        break;
      }
      emitted = EmitValue(in);
      break;
    default: emitted = EmitValue(in) || EmitControl(i);
  }
  folded_ = {kNoSlot, kNoSlot};
  return emitted;
}

// Whether `in` copies a value into a derivative slot: an INTGRL's input
// (in DERIVATIVE, after the statements that set it).
bool PhaseEmitter::CopiesIntoDerivatives(const Instr& in) const {
  const auto is_derivative = [&](std::uint32_t s) {
    return s >= program_.state_count && s < 2 * std::uint64_t{program_.state_count};
  };
  return is_derivative(in.d) || (in.op == Op::Mov2 && is_derivative(in.b));
}

// The copies into the derivative slots, each value loaded on its own. LLVM
// merges the loads of consecutive slots into 32-byte ones (and the stores
// likewise), and a 32-byte load cannot take its data from the four 8-byte
// stores just before it (an array INTGRL's copy of UDOT right after the DO
// loop set UDOT's elements): it waits until those stores reach the cache,
// and the store after it too, where it crosses a 4,096-byte boundary. The
// heat equation at 10 cells took 0.173-0.217 s for 10^6 RK5 steps, by where
// the heap placed the slots, and takes 0.165 s with the loads on their own
// (docs/performance.md, "The array INTGRL's copy, again").
void PhaseEmitter::EmitDerivativeCopy(const Instr& in) {
  Store(in.d, LoadOnItsOwn(in.a));
  if (in.op == Op::Mov2) Store(in.b, LoadOnItsOwn(in.aux));
}

// A load LLVM keeps as it is, 8 bytes: an unordered atomic one, which it
// may forward from a store or drop, but not widen or merge with another. A
// local (an alloca) is loaded plainly, so that it still becomes a register.
llvm::Value* PhaseEmitter::LoadOnItsOwn(std::uint32_t s) {
  llvm::Value* value = Load(s);
  auto* load = llvm::dyn_cast<llvm::LoadInst>(value);
  if (load != nullptr && !llvm::isa<llvm::AllocaInst>(load->getPointerOperand())) {
    load->setAlignment(llvm::Align(8));
    load->setAtomic(llvm::AtomicOrdering::Unordered);
  }
  return value;
}

// Which fixed constants `in` reads as IR constants (folded_): the start,
// limit or step a DO loop's variables are set to (DO 20 I=2,NM1 copies the
// constant 2 into I), so that the loop's check (EmitUncheckedIterations)
// folds and LLVM sees where the loop starts: at 10 cells it runs the heat
// stencil's 8 iterations written out. In a DERIVATIVE made for a run's
// values (RunConstants) also a run constant there, and one that subscripts
// an array (U(NM1)): the subscript's check folds and the element's address
// is a constant. Neither raises a flag the code would have raised. Elsewhere a constant in the IR costs
// as much as its slot's load or more (the JIT's code reaches its constant
// pool through an absolute address), and an operation of constants alone
// would be folded by LLVM at compile time, where the compiler leaves
// 1.0/0.0 for run time to raise its flag. Measured and not kept: 2.0 as a
// factor (LLVM makes X*2.0 into X+X), no faster for RK5 on the heat
// equation at 10 cells with normal numbers and 20 % slower once they are
// subnormal (docs/performance.md).
void PhaseEmitter::ChooseFoldedConstants(const Instr& in) {
  folded_ = {kNoSlot, kNoSlot};
  if ((in.op == Op::Load || in.op == Op::Store) && RunValue(in.b) != nullptr) folded_[0] = in.b;
  if (in.op != Op::Mov && in.op != Op::Mov2) return;
  if (do_bounds_.contains(in.d) && Foldable(in.a)) folded_[0] = in.a;
  if (in.op == Op::Mov2 && do_bounds_.contains(in.b) && Foldable(in.aux)) folded_[1] = in.aux;
}

const double* PhaseEmitter::RunValue(std::uint32_t s) const {
  if (run_ == nullptr) return nullptr;
  for (const auto& [slot, value] : run_->values) {
    if (slot == s) return &value;
  }
  return nullptr;
}

// The entry's check that the run constants hold the values this function
// was made for, bit for bit; if one does not, the function made for any
// values does the call.
void PhaseEmitter::EmitRunCheck() {
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::Type* i64 = b_.getInt64Ty();
  llvm::Value* same = b_.getTrue();
  for (const auto& [slot, value] : run_->values) {
    llvm::Value* bits = b_.CreateLoad(i64, b_.CreateBitCast(SlotPtr(slot), i64->getPointerTo()));
    same = b_.CreateAnd(same, b_.CreateICmpEQ(bits, b_.getInt64(std::bit_cast<std::uint64_t>(value))));
  }
  auto* other = llvm::BasicBlock::Create(ctx, "other_run", fn_);
  auto* made_for = llvm::BasicBlock::Create(ctx, "run", fn_);
  b_.CreateCondBr(same, made_for, other, llvm::MDBuilder(ctx).createBranchWeights(1000, 1));
  b_.SetInsertPoint(other);
  llvm::FunctionCallee fallback = module_.getOrInsertFunction(run_->fallback, fn_->getFunctionType());
  llvm::CallInst* call = b_.CreateCall(fallback, {v_, env_});
  call->setTailCall();
  b_.CreateRet(call);
  b_.SetInsertPoint(made_for);
}

// Jumps, Halt, array elements, Fail and the comparisons with their IF jump.
bool PhaseEmitter::EmitControl(std::size_t i) {
  const Instr& in = stream_[i];
  if (llvm::Value* go_on = GoOnCondition(in)) {
    CompareAndJump(i, go_on);
    return true;
  }
  switch (in.op) {
    case Op::Jump: EmitJump(i); return true;
    case Op::JumpIfZero:
      b_.CreateCondBr(b_.CreateFCmpOEQ(Load(in.a), Zero()), blocks_[in.b], blocks_[i + 1]);
      return true;
    case Op::Halt: Return(-1); return true;
    case Op::Load: Store(in.d, b_.CreateLoad(Double(), ElementPtr(i, in.a))); return true;
    case Op::Store: b_.CreateStore(Load(in.a), ElementPtr(i, in.d)); return true;
    case Op::Fail: EmitStop(static_cast<ExecFault::Kind>(in.aux), Load(in.a), Origin(i)); return true;
    default: return false;
  }
}

// v[d] = the condition; on to the next instruction if it holds, else to aux.
void PhaseEmitter::CompareAndJump(std::size_t i, llvm::Value* condition) {
  const Instr& in = stream_[i];
  Store(in.d, Bool(condition));
  b_.CreateCondBr(condition, blocks_[i + 1], blocks_[in.aux]);
}

// A backward jump (a GO TO loop) counts, and stops the code after
// kMaxBackwardJumps of them, as the interpreter does.
void PhaseEmitter::EmitJump(std::size_t i) {
  const std::uint32_t target = stream_[i].a;
  if (target > i) {
    b_.CreateBr(blocks_[target]);
    return;
  }
  llvm::Value* taken = b_.CreateAdd(b_.CreateLoad(b_.getInt64Ty(), jumps_), b_.getInt64(1));
  b_.CreateStore(taken, jumps_);
  llvm::Value* too_many = b_.CreateICmpSGT(taken, b_.getInt64(static_cast<std::uint64_t>(kMaxBackwardJumps)));
  b_.CreateCondBr(too_many, StopBlock(Origin(i)), blocks_[target]);
}

// Returns from the code with the fault recorded (StopRun).
void PhaseEmitter::EmitStop(ExecFault::Kind kind, llvm::Value* value, std::uint32_t origin) {
  auto* type = llvm::FunctionType::get(
      b_.getInt64Ty(), {b_.getInt8PtrTy(), b_.getInt64Ty(), Double(), b_.getInt64Ty()}, false);
  Return(b_.CreateCall(type, Callee(kStopRunSymbol, type),
                       {env_, b_.getInt64(static_cast<std::uint64_t>(kind)), value, b_.getInt64(origin)}));
}

// A block that stops the code for a GO TO loop.
llvm::BasicBlock* PhaseEmitter::StopBlock(std::uint32_t origin) {
  llvm::BasicBlock* here = b_.GetInsertBlock();
  llvm::BasicBlock* stop = llvm::BasicBlock::Create(module_.getContext(), "stop", fn_);
  b_.SetInsertPoint(stop);
  EmitStop(ExecFault::Kind::GotoLoop, Zero(), origin);
  b_.SetInsertPoint(here);
  return stop;
}

// The address of element k = trunc(v[b]) of the array of `aux` elements at
// `first`, for Load (first = a) and Store (first = d). A subscript outside
// 1..aux (NaN included: both compares are ordered) stops the code as
// eval.cpp's Element does; the code goes on in a new block after the check.
llvm::Value* PhaseEmitter::ElementPtr(std::size_t i, std::uint32_t first) {
  const Instr& in = stream_[i];
  if (unchecked_index_ != nullptr) {
    return b_.CreateInBoundsGEP(Double(), v_, b_.CreateNSWAdd(unchecked_index_, element_base_.at(i)));
  }
  llvm::Value* subscript = Load(in.b);
  llvm::Value* k = Unary(llvm::Intrinsic::trunc, subscript);
  llvm::Value* inside =
      b_.CreateAnd(b_.CreateFCmpOGE(k, llvm::ConstantFP::get(Double(), 1.0)),
                   b_.CreateFCmpOLE(k, llvm::ConstantFP::get(Double(), static_cast<double>(in.aux))));
  llvm::LLVMContext& ctx = module_.getContext();
  llvm::BasicBlock* out_of_range = llvm::BasicBlock::Create(ctx, "subscript", fn_);
  llvm::BasicBlock* element = llvm::BasicBlock::Create(ctx, "element", fn_);
  b_.CreateCondBr(inside, element, out_of_range);
  b_.SetInsertPoint(out_of_range);
  EmitStop(ExecFault::Kind::Subscript, subscript, Origin(i));
  b_.SetInsertPoint(element);
  // k - 1 is in [0, aux) here. Saying so with a umin that changes nothing
  // lets LLVM's alias analysis see that the element is none of the slots
  // outside the array (the temporaries, a DO loop's variable), which it may
  // then keep in registers across a Store in a loop.
  llvm::Value* offset = b_.CreateBinaryIntrinsic(
      llvm::Intrinsic::umin, b_.CreateSub(b_.CreateFPToSI(k, b_.getInt64Ty()), b_.getInt64(1)),
      b_.getInt64(static_cast<std::uint64_t>(in.aux) - 1));
  llvm::Value* index = b_.CreateAdd(offset, b_.getInt64(first));
  return b_.CreateInBoundsGEP(Double(), v_, index);
}

}  // namespace

std::vector<std::pair<std::string, const void*>> ExternalSymbols(const Program& program) {
  double (*pow)(double, double) = &std::pow;
  double (*pow_integer)(double, long long) = &stdlib::PowInteger;
  double (*hex_float_truncate)(double) = &HexFloatTruncate;
  std::vector<std::pair<std::string, const void*>> symbols = {
      {kCallBlockSymbol, reinterpret_cast<const void*>(&CallBlock)},
      {kStopRunSymbol, reinterpret_cast<const void*>(&StopRun)},
      {kPowSymbol, reinterpret_cast<const void*>(pow)},
      {kPowIntegerSymbol, reinterpret_cast<const void*>(pow_integer)},
      {kHexFloatTruncateSymbol, reinterpret_cast<const void*>(hex_float_truncate)},
  };
  for (std::size_t i = 0; i < program.functions.size(); ++i) {
    symbols.emplace_back(FunctionSymbol(i), reinterpret_cast<const void*>(program.functions[i]));
  }
  for (std::size_t i = 0; i < program.blocks.size(); ++i) {
    symbols.emplace_back(BlockSymbol(i), reinterpret_cast<const void*>(program.blocks[i]));
  }
  for (auto& symbol : VectorMathSymbols()) symbols.push_back(std::move(symbol));
  return symbols;
}

bool EmitPhase(llvm::Module& module, const std::string& name, const Code& code, const Program& program,
               const std::vector<bool>& fixed_constants, const JitOptions& options, std::string& why) {
  PhaseEmitter emitter(module, code, program, fixed_constants);
  return emitter.Emit(name, options, why);
}

bool EmitPhaseForRun(llvm::Module& module, const std::string& name, const Code& code, const Program& program,
                     const std::vector<bool>& fixed_constants, const JitOptions& options, const RunConstants& run,
                     std::string& why) {
  PhaseEmitter emitter(module, code, program, fixed_constants, &run);
  return emitter.Emit(name, options, why);
}

}  // namespace intgrl::runtime
