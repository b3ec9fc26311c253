// examples/heat/heat.csmp, the 1-D heat equation of the large-model
// benchmark, with NC cells instead of its 100 (tests/bench/heat_bench.sh
// makes the same copies with sed).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {

// The listing with `n` interior points; `print` replaces its PRINT card's
// list (U1) if given.
inline std::string HeatListing(int n, const std::string& print = "") {
  std::ifstream file(SourcePath("examples/heat/heat.csmp"));
  std::stringstream text;
  text << file.rdbuf();
  std::string s = text.str();
  auto replace = [&s](const std::string& from, const std::string& to) {
    std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
  };
  replace("PARAM NC=100", "PARAM NC=" + std::to_string(n));
  replace("INTGRL(UIC,UDOT,100)", "INTGRL(UIC,UDOT," + std::to_string(n) + ")");
  if (!print.empty()) replace("PRINT U1", "PRINT " + print);
  return s;
}

}  // namespace intgrl::testing
