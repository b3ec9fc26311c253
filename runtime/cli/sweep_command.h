// `intgrl sweep` (a parameter study: runs, metrics, a results table) and
// `intgrl merge` (the results of its shards in one file). docs/sweeps.md.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeSweepCommand();
std::unique_ptr<Command> MakeMergeCommand();

}  // namespace intgrl::cli
