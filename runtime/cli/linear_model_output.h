// The linear model and its modes as `intgrl linearize` prints them and as
// its --json writes them (docs/analysis.md).
#pragma once

#include <string>

#include "runtime/analysis/linear_model.h"
#include "runtime/analysis/modes.h"

namespace intgrl::cli {

// The matrices with row and column names, then the eigenvalues with their
// damping ratios and natural frequencies.
std::string FormatLinearModel(const analysis::LinearModel& model, const std::vector<analysis::Mode>& modes,
                              const std::string& time_name);

// {"time", "states", "inputs", "outputs", "A", "B", "C", "D", "eigenvalues":
// [[re, im], ...], "modes": [{"eigenvalue", "damping", "natural_frequency"}]}.
std::string LinearModelJson(const analysis::LinearModel& model, const std::vector<analysis::Mode>& modes);

}  // namespace intgrl::cli
