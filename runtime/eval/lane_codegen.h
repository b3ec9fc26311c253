// Internal to runtime/eval/lane_*.cpp: DERIVATIVE (and DYNAMIC) over
// vectors of W lanes.
#pragma once

#include <string>

#include <llvm/IR/Function.h>
#include <llvm/IR/Module.h>

#include "runtime/eval/jit_codegen.h"

namespace intgrl::runtime {

// Adds to `module` an internal function `void (double* noalias vs)` that
// does what the DERIVATIVE stream does, for `width` runs at once on the
// lane-interleaved slots (slot s of lane l at vs[s*width + l]). Adds every
// slot it reads or writes to `layout`. Null, with `why`, for a stream the
// vector form cannot express.
llvm::Function* EmitLaneDerivative(llvm::Module& module, const Program& program, int width, LaneLayout& layout,
                                   std::string& why);

// The same for DYNAMIC (Program::step_start, the DSL/VS statements outside
// DERIVATIVE), which a lane step runs at the breakpoint it ends at
// (lane_step.cpp), as `intgrl_lane_dynamic`. Its intrinsics are the scalar
// functions, called once per lane, not SLEEF's: DYNAMIC runs once per step,
// so vector math would gain little there, and the values it computes (the
// inputs, the commands) stay the scalar run's bits.
llvm::Function* EmitLaneDynamic(llvm::Module& module, const Program& program, int width, LaneLayout& layout,
                                std::string& why);

}  // namespace intgrl::runtime
