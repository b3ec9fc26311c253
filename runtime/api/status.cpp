// The names and exit codes of the run statuses (intgrl/status.h).
#include "intgrl/status.h"

namespace intgrl {

const char* StatusName(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::InputError: return "input-error";
    case RunStatus::RuntimeError: return "runtime-error";
    case RunStatus::StepLimit: return "step-limit";
    case RunStatus::Timeout: return "timeout";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "runtime-error";
}

// The numbers of runtime/cli/exit_codes.h (tests/unit/status_test.cpp
// checks that they agree).
int ExitCode(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return 0;
    case RunStatus::InputError: return 65;    // EX_DATAERR
    case RunStatus::RuntimeError: return 70;  // EX_SOFTWARE
    case RunStatus::StepLimit: return 75;     // EX_TEMPFAIL
    case RunStatus::Timeout: return 124;      // as timeout(1)
    case RunStatus::Interrupted: return 130;  // 128 + SIGINT
  }
  return 70;
}

}  // namespace intgrl
