// The LLVM JIT's entry point: the one function of the module intgrl_jit.so
// (jit.cpp), which NativeCode::Compile (native_code.cpp) calls, loading the
// module at the first compile unless the program links the JIT's objects
// itself (module_loader.h).
//
// Only the core and the module include this; both are built from the same
// sources by the same compiler, so the C++ types cross the boundary as they
// are. The version suffix changes with the signature, NativeCode's virtual
// functions or the layout of a type that crosses (Program, JitOptions,
// LaneStep, ...), so that a stale module is refused by name: v5 since
// NativeCode::StepFor takes the run's slots and StepDerivative (a step's
// DERIVATIVE made for a run's values; v4: Program::block_names; v3:
// SlotInfo's name made on demand, Program::slot_name; v2:
// Program::function_names and LaneStep's
// run-constant slots).
#pragma once

#include "runtime/eval/jit.h"

// Compiles what it can of `program` (NativeCode::Compile's contract); the
// caller owns the result.
extern "C" __attribute__((visibility("default"))) intgrl::runtime::NativeCode* intgrl_jit_compile_v5(const intgrl::runtime::Program& program,
                                                             const intgrl::runtime::JitOptions& options);

namespace intgrl::runtime {

// The module's file name and its entry point's name.
inline constexpr const char* kJitModuleFile = "intgrl_jit.so";
inline constexpr const char* kJitModuleEntry = "intgrl_jit_compile_v5";

}  // namespace intgrl::runtime
