// The evaluator: runs one instruction stream over a slot array.
#pragma once

#include "runtime/program.h"

namespace intgrl::runtime {

// What blocks need beyond the slots: the run's FUNCTION tables and a place
// for the messages they raise.
struct ExecEnv {
  const std::vector<stdlib::Table>* tables = nullptr;
  std::vector<stdlib::BlockEvent>* events = nullptr;
};

// How many backward jumps (GO TO loops) one execution may take before it is
// taken to be a loop that never ends.
constexpr long long kMaxBackwardJumps = 100'000'000;

// Executes `code` on the slots `v`. Never allocates and never looks up a
// name. Returns the index of the instruction at which a GO TO loop was
// stopped, or -1 when the code ran to its end.
long long Execute(const Code& code, const Program& program, double* v, const ExecEnv& env);

}  // namespace intgrl::runtime
