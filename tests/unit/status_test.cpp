// intgrl/status.h: the names and exit codes of the run statuses.
#include "intgrl/status.h"

#include <gtest/gtest.h>

#include <string>

#include "runtime/cli/exit_codes.h"

namespace intgrl {
namespace {

// The names the JSON summary (docs/diagnostics.md) and the Python module's
// "status" are written with.
TEST(Status, NamesAreTheDocumentedOnes) {
  EXPECT_EQ(std::string(StatusName(RunStatus::Ok)), "ok");
  EXPECT_EQ(std::string(StatusName(RunStatus::InputError)), "input-error");
  EXPECT_EQ(std::string(StatusName(RunStatus::RuntimeError)), "runtime-error");
  EXPECT_EQ(std::string(StatusName(RunStatus::StepLimit)), "step-limit");
  EXPECT_EQ(std::string(StatusName(RunStatus::Timeout)), "timeout");
  EXPECT_EQ(std::string(StatusName(RunStatus::Interrupted)), "interrupted");
}

// The library's exit codes are the command's (runtime/cli/exit_codes.h),
// which are sysexits.h's EX_DATAERR 65, EX_SOFTWARE 70, EX_TEMPFAIL 75,
// timeout(1)'s 124 and the shell's 128 + SIGINT(2).
TEST(Status, ExitCodesAreTheCommands) {
  EXPECT_EQ(ExitCode(RunStatus::Ok), cli::kExitOk);
  EXPECT_EQ(ExitCode(RunStatus::InputError), cli::kExitDataError);
  EXPECT_EQ(ExitCode(RunStatus::RuntimeError), cli::kExitRuntime);
  EXPECT_EQ(ExitCode(RunStatus::StepLimit), cli::kExitStepLimit);
  EXPECT_EQ(ExitCode(RunStatus::Timeout), cli::kExitTimeout);
  EXPECT_EQ(ExitCode(RunStatus::Interrupted), cli::kExitInterrupted);
  EXPECT_EQ(ExitCode(RunStatus::InputError), 65);
  EXPECT_EQ(ExitCode(RunStatus::RuntimeError), 70);
  EXPECT_EQ(ExitCode(RunStatus::StepLimit), 75);
  EXPECT_EQ(ExitCode(RunStatus::Timeout), 124);
  EXPECT_EQ(ExitCode(RunStatus::Interrupted), 130);
}

}  // namespace
}  // namespace intgrl
