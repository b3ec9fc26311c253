// `intgrl test PATH... [-j N] [--rtol R] [--atol A] [--junit REPORT.xml]
// [--update] [--quiet]`: check listings against old printouts and golden
// files (docs/golden.md). runtime/golden/ does the work; this file reads the
// command line and each case's NAME.args, runs the cases on -j threads and
// prints the report.
//
// Exit status: 0 all passed, 1 a case failed, 65 a listing (or NAME.args)
// has errors, 66 a listing or expected file cannot be read, 64 a usage
// error, 74 the JUnit file cannot be written, 130 SIGINT stopped it.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeTestCommand();

}  // namespace intgrl::cli
