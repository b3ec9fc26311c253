// The JIT's optimizing passes (jit_pipeline.h).
//
// A subset of LLVM 14's O1 pipeline (`opt -passes='default<O1>'
// -print-pipeline-passes` lists it), in its order: the passes that change
// intgrl's IR. Run by `opt` on the modules of the six thesis listings, the
// heat equation and two lane steps, the IR left differs from O1's only in
// function attributes and in the operand order of some commutative
// multiplies (O1's Reassociate ranks them; either order is the same
// product), but for the heat stencil's DO loop, which `opt`'s O1 left
// scalar and the unforced loop vectorizer here vectorizes (the same
// operations on each element).
#include "runtime/eval/jit_pipeline.h"

#include <llvm/ADT/Triple.h>
#include <llvm/Analysis/TargetLibraryInfo.h>
#include <llvm/Analysis/TargetTransformInfo.h>
#include <llvm/IR/LegacyPassManager.h>
#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>
#include <llvm/Transforms/IPO.h>
#include <llvm/Transforms/InstCombine/InstCombine.h>
#include <llvm/Transforms/Scalar.h>
#include <llvm/Transforms/Vectorize.h>

namespace intgrl::runtime {

namespace {

constexpr int kOptLevel = 1;

// Locals to registers, the slots' loads forwarded from their stores and
// repeated ones dropped, the arithmetic and branches simplified.
void AddScalarSimplification(llvm::legacy::PassManager& passes) {
  passes.add(llvm::createSROAPass());
  passes.add(llvm::createEarlyCSEPass(true));
  passes.add(llvm::createInstructionCombiningPass());
  passes.add(llvm::createCFGSimplificationPass());
}

// The inliner: the lane step's calls of its DERIVATIVE.
void AddInlining(llvm::legacy::PassManager& passes) {
  passes.add(llvm::createFunctionInliningPass(kOptLevel, 0, false));
}

// DO loops and GO TO loops: invariants hoisted, loops vectorized and
// unrolled. The vectorizer keeps each element's operations as the scalar
// loop has them.
void AddLoopOptimization(llvm::legacy::PassManager& passes) {
  passes.add(llvm::createLoopRotatePass());
  passes.add(llvm::createLICMPass());
  passes.add(llvm::createIndVarSimplifyPass());
  passes.add(llvm::createLoopDeletionPass());
  passes.add(llvm::createLoopVectorizePass(false, false));
  passes.add(llvm::createInstructionCombiningPass());
  passes.add(llvm::createLoopUnrollPass(kOptLevel));
  passes.add(llvm::createCFGSimplificationPass());
}

}  // namespace

void OptimizeModule(llvm::Module& module, llvm::TargetMachine& machine) {
  llvm::legacy::PassManager passes;
  passes.add(new llvm::TargetLibraryInfoWrapperPass(llvm::Triple(module.getTargetTriple())));
  passes.add(llvm::createTargetTransformInfoWrapperPass(machine.getTargetIRAnalysis()));
  AddScalarSimplification(passes);
  AddInlining(passes);
  AddScalarSimplification(passes);
  AddLoopOptimization(passes);
  passes.run(module);
}

}  // namespace intgrl::runtime
