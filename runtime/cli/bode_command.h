// `intgrl bode`: the frequency response of the linear model, its margins
// and bandwidth, a CSV and a Bode plot.
#pragma once

#include <memory>

#include "runtime/cli/command.h"

namespace intgrl::cli {

std::unique_ptr<Command> MakeBodeCommand();

}  // namespace intgrl::cli
