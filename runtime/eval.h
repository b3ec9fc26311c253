// The evaluator: runs one instruction stream over a slot array.
#pragma once

#include "runtime/program.h"

namespace intgrl::runtime {

// Executes `code` on the slots `v`. Never allocates and never looks up a name.
void Execute(const Code& code, const Program& program, double* v);

}  // namespace intgrl::runtime
