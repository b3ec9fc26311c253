// "Did you mean --method?" for a command line CLI11 refused: it says only
// that an argument was not expected, and a user who typed --metod or
// `intgrl rnu` should be told the name they meant.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace intgrl::cli {

// A line naming the nearest option (of the subcommand given, or of intgrl
// itself) or subcommand to each argument `app` did not expect, or "" when
// the error is of another kind or nothing is near.
std::string UsageHint(const CLI::App& app, const CLI::ParseError& error);

}  // namespace intgrl::cli
