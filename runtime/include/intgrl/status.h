// How runs end, and the limits that may end them.
#pragma once

#include <csignal>

namespace intgrl {

enum class RunStatus {
  Ok,
  InputError,    // the listing asks for something that cannot run (no FINTIM, unknown METHOD)
  RuntimeError,  // a run started and failed (a fault, DELMIN, the method failed)
  StepLimit,     // --max-steps or --max-evaluations reached
  Timeout,       // --timeout reached
  Interrupted,   // SIGINT
};

// The status's name in JSON summaries and the Python module: "ok",
// "input-error", "runtime-error", "step-limit", "timeout", "interrupted".
const char* StatusName(RunStatus status);

// The exit status the intgrl command ends with after runs that ended with
// `status` (sysexits.h style, docs/diagnostics.md): 0, 65 (the listing has errors),
// 70 (a run failed), 75 (a step limit), 124 (--timeout), 130 (SIGINT). A
// program embedding the library may end the same way.
int ExitCode(RunStatus status);

// Bounds on a model's runs (--max-steps, --max-evaluations, --timeout,
// SIGINT), checked once per accepted step. A run that hits one ends like a
// run that fails: its message, the rows written so far, no TERMINAL, no
// later runs.
struct RunLimits {
  long long max_steps = 0;        // accepted steps over all runs; 0: no limit
  long long max_evaluations = 0;  // DERIVATIVE evaluations over all runs; 0: no limit
  double timeout_seconds = 0.0;   // wall clock from the start of the first run; 0: no limit
  // Set (to non-zero) by whoever handles SIGINT; the library only reads it.
  const volatile std::sig_atomic_t* interrupted = nullptr;
};

}  // namespace intgrl
