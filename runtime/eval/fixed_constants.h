// The constants of a program that keep their value through every run, which
// native code may use as constants instead of reading their slots.
#pragma once

#include <vector>

#include "runtime/compile/program.h"

namespace intgrl::runtime {

// For each slot of `program`, whether it is a constant that keeps its
// initial value through every run: unnamed (the listing's literals), after
// the system variables, in no block's hidden state, and written by no
// instruction of any phase (either stream), in a program that calls no
// block (a block gets the slot array). Nothing outside the phases writes an
// unnamed slot there: a run sets the states, the derivatives, the system
// variables and named data. All false for a program with a block.
std::vector<bool> FixedConstantSlots(const Program& program);

}  // namespace intgrl::runtime
