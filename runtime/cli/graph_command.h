// `intgrl graph`: the equation graph of a listing, as DOT, JSON or SVG.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeGraphCommand();

}  // namespace intgrl::cli
