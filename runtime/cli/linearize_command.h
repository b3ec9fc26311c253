// `intgrl linearize`: the state-space model about an operating point.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeLinearizeCommand();

}  // namespace intgrl::cli
