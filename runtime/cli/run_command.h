// `intgrl run` and `intgrl plot`.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeRunCommand();
std::unique_ptr<Command> MakePlotCommand();

}  // namespace intgrl::cli
