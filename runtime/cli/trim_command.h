// `intgrl trim`: the values of free data names that make targets zero.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeTrimCommand();

}  // namespace intgrl::cli
