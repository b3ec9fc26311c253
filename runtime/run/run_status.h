// How the runs of a listing ended.
#pragma once

namespace intgrl::runtime {

enum class RunStatus {
  Ok,
  InputError,    // the listing asks for something that cannot run (no FINTIM, unknown METHOD)
  RuntimeError,  // a run started and failed (a fault, DELMIN, the method failed)
  StepLimit,     // --max-steps or --max-evaluations reached
  Timeout,       // --timeout reached
  Interrupted,   // SIGINT
};

}  // namespace intgrl::runtime
