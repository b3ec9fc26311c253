// The evaluator: runs one instruction stream over a slot array.
#pragma once

#include "runtime/program.h"

namespace intgrl::runtime {

// How many backward jumps (GO TO loops) one execution may take before it is
// taken to be a loop that never ends.
constexpr long long kMaxBackwardJumps = 100'000'000;

// Executes `code` on the slots `v`. Never allocates and never looks up a
// name. Returns the index of the instruction at which a GO TO loop was
// stopped, or -1 when the code ran to its end.
long long Execute(const Code& code, const Program& program, double* v);

}  // namespace intgrl::runtime
