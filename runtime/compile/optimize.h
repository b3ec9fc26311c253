// Internal to runtime/: the optimizer, a post-pass over a compiled Program.
//
// Compile -> Optimize -> Execute. For every instruction stream of the
// program the optimizer makes the stream Execute runs (Code::run), leaving
// the compiler's stream (Code::instrs) as it is: every analysis of the code
// (memory variables, events, DYNAMIC's outputs) reads instrs, and the
// evaluator's reference tier runs it. The passes, each optional so that the
// tiers can be tested against each other and timed (docs/performance.md):
//   simplify  an intrinsic of one argument reads its argument where it is
//             (ABS and SQRT become instructions of their own); copies into
//             temporaries are propagated; a jump to the next instruction and
//             a temporary nobody reads are dropped;
//   hoist     a DERIVATIVE value computed only from values that do not
//             change within a run (CONST, PARAM, what INITIAL sets) is
//             computed once at the end of INITIAL; one that changes only
//             when DYNAMIC runs (DSL/VS), at the end of DYNAMIC;
//   fuse      superinstructions: two arithmetic operations in one dispatch,
//             a comparison with its IF jump, ABS with its comparison or
//             division, two copies at once.
// Every tier computes the same bits as the compiler's stream: each
// operation is kept, in its order, with its operands in their order; only
// where a value is stored and how often it is recomputed change.
#pragma once

#include "runtime/compile/program.h"

namespace intgrl::runtime {

struct OptimizeOptions {
  bool simplify = true;
  bool hoist = true;  // needs simplify
  bool fuse = true;
};

// Makes Code::run for every stream of `program`, and adds the slots that
// hoisted values live in. Call it once, before any ModelState of the
// program is made.
void Optimize(Program& program, const OptimizeOptions& options = {});

}  // namespace intgrl::runtime
