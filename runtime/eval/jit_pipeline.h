// LLVM's optimizing passes for the JIT's modules (jit.cpp): the passes of
// LLVM's O1 pipeline that do something to intgrl's code, run through the
// legacy pass manager.
//
// Why not the O1 pipeline itself (llvm::PassBuilder): PassBuilder can
// parse and build every pass LLVM has, so linking it links them all into
// intgrl_jit.so (coroutines, the sanitizers' instrumentation, ObjC ARC,
// ...) with their static constructors and relocations, which every process
// that loads the JIT pays for (docs/performance.md, "The JIT's own
// passes"). The legacy pass manager takes the passes one by one and links
// only those.
#pragma once

namespace llvm {
class Module;
class TargetMachine;
}  // namespace llvm

namespace intgrl::runtime {

// Optimizes `module` for `machine`'s CPU. No pass changes a floating-point
// value: the IR has no fast-math flags, so no pass may reassociate,
// contract or drop an operation on doubles (jit_codegen.cpp).
void OptimizeModule(llvm::Module& module, llvm::TargetMachine& machine);

// The name of these passes in the code cache's keys (jit_object_cache.h):
// an object compiled after other passes is another object.
inline constexpr const char* kOptimizingPipeline = "O1-passes";

}  // namespace intgrl::runtime
