// The evaluator: runs one instruction stream over a slot array.
#pragma once

#include "runtime/compile/program.h"

namespace intgrl::runtime {

// What blocks need beyond the slots: the run's FUNCTION tables and a place
// for the messages they raise.
// Why an execution stopped before its end, with the value at fault.
struct ExecFault {
  using Kind = FaultKind;
  Kind kind = Kind::None;
  double value = 0.0;  // Subscript: the subscript; ImplIterations: the last |Y - FOFY|
};

struct ExecEnv {
  const std::vector<stdlib::Table>* tables = nullptr;
  std::vector<stdlib::BlockEvent>* events = nullptr;
  ExecFault* fault = nullptr;  // set when Execute stops early
  std::vector<stdlib::DebugSnapshot>* dumps = nullptr;  // CALL DEBUG's copies; null: none
  std::uint32_t slot_count = 0;                          // the slots a copy holds
};

// How many backward jumps (GO TO loops) one execution may take before it is
// taken to be a loop that never ends.
constexpr long long kMaxBackwardJumps = 100'000'000;

// Executes `code` on the slots `v`. Never allocates and never looks up a
// name. Returns the index (in code.instrs) of the instruction at which the
// execution stopped (a GO TO loop, a subscript out of range, IMPL's
// iteration limit; env.fault says which), or -1 when the code ran to its end.
long long Execute(const Code& code, const Program& program, double* v, const ExecEnv& env);

}  // namespace intgrl::runtime
