// `intgrl check` and `intgrl dump`: the listing's checks, and stages of the
// pipeline, without running it.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeCheckCommand();
std::unique_ptr<Command> MakeDumpCommand();

}  // namespace intgrl::cli
