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

// The FIXED variables DERIVATIVE subscripts with or copies (a DO loop's
// bounds are copies) that keep their value while a run steps: named, after
// the system variables, in no block's hidden state,
// and written by no instruction of DERIVATIVE, of the step's start or of
// the time events (either stream), in a program that calls no block. INITIAL
// sets them (NM1 = NC - 1) and a PARAM or --set may change them between
// runs, so their values are a run's, not the program's: a DERIVATIVE made
// for the values of one run checks them when it is called
// (jit_codegen.h's RunConstants). Sorted.
std::vector<std::uint32_t> RunConstantSlots(const Program& program);

}  // namespace intgrl::runtime
