// One swept name and where its values come from: --grid NAME=FROM:TO:COUNT,
// --list NAME=V1,V2,... or --random NAME=DIST.
#pragma once

#include <string>
#include <vector>

#include "runtime/sweep/distribution.h"

namespace intgrl::sweep {

struct SweepAxis {
  enum class Kind { Grid, List, Random };
  Kind kind = Kind::Grid;
  std::string name;            // upper case, as --set takes it
  std::vector<double> values;  // Grid and List: every value, in order
  Distribution distribution;   // Random
  std::string option;          // the option as typed, for messages: "--grid K1=5:30:6"
  // List: taken together with the List axis just before it (as many
  // values, value i with value i), instead of as one more factor of the
  // product. The library's paired lists (intgrl/sweep.h); no CLI option.
  bool together = false;
};

// COUNT values from FROM to TO, both included exactly. Value i is computed
// as (FROM*(COUNT-1-i) + TO*i)/(COUNT-1): with integer ends that is the
// double nearest the exact value (0:1:11 gives 0.3, not the
// 0.30000000000000004 of FROM + i*step).
std::vector<double> Linspace(double from, double to, int count);

// Parse the text after the option name ("K1=5:30:6"); false, with `error`
// set, when it is malformed. `option` is what the messages call the option
// (the library's callers name their own, e.g. Python's "grid").
bool ParseGrid(const std::string& text, SweepAxis& out, std::string& error, const std::string& option = "--grid");
bool ParseList(const std::string& text, SweepAxis& out, std::string& error, const std::string& option = "--list");
bool ParseRandom(const std::string& text, SweepAxis& out, std::string& error,
                 const std::string& option = "--random");

}  // namespace intgrl::sweep
