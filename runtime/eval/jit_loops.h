// Internal to runtime/jit*.cpp: loops in the generated code where the
// instruction stream repeats one operation over consecutive slots, so that
// the size of the IR, and LLVM's time, does not grow with an array's length.
//
// The compiler writes an array INTGRL's inputs and initial conditions as a
// copy per element (the derivative slot of Y(k) from X(k), the IC slot of
// Y(k) from IC(k)); at 100,000 cells that is 100,000 loads and stores of
// straight-line IR per phase. A run of such copies becomes one loop doing
// the same copies in the same order, which gives the same slots.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <llvm/IR/IRBuilder.h>

#include "runtime/compile/code.h"

namespace intgrl::runtime {

// Copies v[dest + k] = v[source + k] for k = 0 .. count-1, in that order.
struct CopyRun {
  std::uint32_t dest = 0, source = 0, count = 0;
  std::size_t instructions = 0;  // how many instructions of the stream it stands for
};

// Runs shorter than this stay straight-line code.
constexpr std::uint32_t kMinCopyRun = 16;

// The run of Mov and Mov2 copies that starts at stream[i] and whose
// instructions after the first start no basic block (starts_block[j] is
// false), or a run of count 0.
CopyRun FindCopyRun(const std::vector<Instr>& stream, std::size_t i, const std::vector<bool>& starts_block);

// Emits `body(k)` for k = 0 .. count-1 (count > 0) as one loop at b's
// insertion point, its blocks named `name` and `done`, and leaves b after
// it. `body` may emit blocks of its own.
template <typename Body>
void EmitCountedLoop(llvm::IRBuilder<>& b, llvm::Function* fn, std::uint64_t count, const char* name,
                     const char* done, Body body) {
  llvm::LLVMContext& ctx = b.getContext();
  llvm::BasicBlock* before = b.GetInsertBlock();
  llvm::BasicBlock* loop = llvm::BasicBlock::Create(ctx, name, fn);
  llvm::BasicBlock* after = llvm::BasicBlock::Create(ctx, done, fn);
  b.CreateBr(loop);
  b.SetInsertPoint(loop);
  llvm::PHINode* k = b.CreatePHI(b.getInt64Ty(), 2);
  k->addIncoming(b.getInt64(0), before);
  body(static_cast<llvm::Value*>(k));
  llvm::Value* next = b.CreateAdd(k, b.getInt64(1));
  k->addIncoming(next, b.GetInsertBlock());
  b.CreateCondBr(b.CreateICmpULT(next, b.getInt64(count)), loop, after);
  b.SetInsertPoint(after);
}

// Emits the loop of `run` over the slot array v at b's insertion point and
// leaves b after it.
void EmitCopyLoop(llvm::IRBuilder<>& b, llvm::Function* fn, llvm::Value* v, const CopyRun& run);

}  // namespace intgrl::runtime
