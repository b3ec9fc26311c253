// Which states each state derivative is computed from, as the bandwidths of
// the Jacobian d(derivative)/d(state): what CVODE's band solver needs
// (runtime/solve/cvode.cpp).
//
// DERIVATIVE runs once on a copy of the slots with a shadow per slot: the
// range of states [lo, hi] its value was computed from. A model's states are
// mostly arrays handled by DO loops with computed subscripts, which only the
// subscripts' values resolve (U(I-1) is one element at each pass), so the
// trace follows the code's own control flow. That path is the only one
// DERIVATIVE can take at any state and any time if no jump condition and no
// computed subscript depends on a state, TIME, KEEP or a value carried over
// from an earlier evaluation or step (a memory variable, DYNAMIC's output, a
// block's hidden state); when one does, or DERIVATIVE calls a block (whose
// arguments and hidden slots the instruction does not list), the structure
// is unknown and the caller keeps the dense solver.
#pragma once

#include <cstdint>
#include <string>

#include "runtime/compile/program.h"

namespace intgrl::runtime {

struct StateDependencies {
  bool known = false;
  std::string why_unknown;  // "a jump condition depends on the states at: IF (X.GT.0.) ..."
  // The widest reach below and above the diagonal: state derivative i is
  // computed from states i - lower .. i + upper at most.
  std::uint32_t lower = 0;
  std::uint32_t upper = 0;
};

// Traces DERIVATIVE (program.derivative's compiled stream) from `slots`, the
// model's slots at the start of a run (not changed).
StateDependencies TraceStateDependencies(const Program& program, const double* slots);

}  // namespace intgrl::runtime
