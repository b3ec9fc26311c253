// Internal to runtime/jit*.cpp: LLVM IR for one instruction stream.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <llvm/IR/Module.h>

#include "runtime/eval/fixed_constants.h"
#include "runtime/eval/jit.h"
#include "runtime/methods/tableau.h"

namespace intgrl::runtime {

// Adds to `module` the function `name` with the NativeFn signature
// i64 (double* noalias v, const ExecEnv* env) that does what Execute does
// with `code` (its optimized stream Code::run, or Code::instrs if it has
// none). Returns false, adding nothing, if the stream has an instruction the
// generator does not know; `why` then names it. `fixed_constants` is
// FixedConstantSlots(program): the code uses those slots' values as IR
// constants where that lets LLVM fold no operation at compile time.
bool EmitPhase(llvm::Module& module, const std::string& name, const Code& code, const Program& program,
               const std::vector<bool>& fixed_constants, const JitOptions& options, std::string& why);

// One run's values of the run constants (RunConstantSlots) a DERIVATIVE is
// made for, and the function made for any values. Where that DERIVATIVE
// subscripts an array with one of them, or sets a DO loop's start, limit or
// step from one, it uses the value as an IR constant, as it does a literal
// (FixedConstantSlots): the subscript's check and the loop's are then
// folded, and at 10 cells of the heat equation the stencil's loads and
// stores have constant addresses. At each call it first compares the slots
// with the values, bit for bit, and returns what `fallback` returns if one
// differs (a later run of a sweep with another NC): the same bits either way.
struct RunConstants {
  std::vector<std::pair<std::uint32_t, double>> values;
  std::string fallback;
};

// EmitPhase for `code` made for `run`'s values.
bool EmitPhaseForRun(llvm::Module& module, const std::string& name, const Code& code, const Program& program,
                     const std::vector<bool>& fixed_constants, const JitOptions& options, const RunConstants& run,
                     std::string& why);

// The C++ functions the phases call, by the names the IR calls them, and
// their addresses in this process: the intrinsics and blocks of `program`,
// std::pow, the interpreter's helpers and SLEEF's functions for the lanes
// (vector_math.h). The JIT defines every one, so the
// compiled code depends only on its IR and not on where this process is.
std::vector<std::pair<std::string, const void*>> ExternalSymbols(const Program& program);

// Adds to `module` the function `name` with the NativeStepFn signature
// (jit.h): one step of the fixed-step method `tableau`, calling
// `derivative` (the module's native DERIVATIVE) at every stage, for any
// number of states (straight-line code up to kStraightLineStepStates, loops
// over the states beyond). False, adding nothing, if the IR is invalid.
bool EmitRungeKuttaStep(llvm::Module& module, const std::string& name, const Tableau& tableau,
                        const Program& program, llvm::Function* derivative);

// For each state q, the slot the native step reads q's derivative from
// after a native DERIVATIVE returned without a fault: the derivative slot,
// or the slot DERIVATIVE last copies into it (UDOT(q) of an array INTGRL)
// where that copy runs at every call and nothing writes either slot after
// it, so both hold the same bits when DERIVATIVE returns. Reading the
// source saves the step a store-to-load round trip through the derivative
// slot on the path from one stage's derivatives to the next stage's states.
std::vector<std::uint32_t> StageDerivativeSlots(const Program& program);

// What a lane step touches (lane_codegen.cpp), ascending: the slots whose
// values it needs (what its DERIVATIVE and DYNAMIC read before writing
// them, the states, the derivatives, TIME and KEEP), those the step writes,
// and those the step and its breakpoint evaluation together write (`keep`:
// there is a breakpoint function, LaneKeepFn).
struct LaneLayout {
  std::vector<std::uint32_t> slots;
  std::vector<std::uint32_t> varying;  // of slots, those that may change within a run (LaneStep::varying)
  std::vector<std::uint32_t> written;
  bool keep = false;
  std::vector<std::uint32_t> keep_written;
};

// Adds to `module` the function `name` with the LaneStepFn signature
// (jit.h): one step of the fixed-step method `tableau` for `width` lanes,
// with a DERIVATIVE over vectors of its own; and, when DYNAMIC has a vector
// form too, `name`_keep with the LaneKeepFn signature: DYNAMIC and the
// KEEP = 1 evaluation at the breakpoint the step ends at. False, adding
// nothing, with `why` saying why, for code the vector form cannot express
// (a GO TO loop, arrays, blocks, --ibm-float) or more than
// kStraightLineStepStates states.
bool EmitLaneStep(llvm::Module& module, const std::string& name, const Tableau& tableau, const Program& program,
                  int width, LaneLayout& layout, std::string& why);

}  // namespace intgrl::runtime
