// Comparing a case's expected values with what its runs produced.
//
// The tables of run k of the expected file are compared with run k made
// (family members and reruns counted in order). Every expected row must have an output point of its
// run at its time (within the time's own tolerance); every value in it must
// match the run's value at that point (runtime/golden/tolerance.h). A row
// the run does not have, or a run it did not make, is a difference for each
// value of the row; rows and runs the file does not hold are not checked.
#pragma once

#include <string>
#include <vector>

#include "runtime/golden/expected.h"
#include "runtime/golden/recorder.h"
#include "runtime/golden/tolerance.h"

namespace intgrl::golden {

struct Difference {
  int run = 1;
  std::string time;       // as the file prints it
  std::string name;       // empty when the whole row is missing
  std::string expected;   // as the file prints it
  double got = 0.0;
  double allowed = 0.0;
  std::string missing;    // why there is no value to compare, or empty
  int line = 0;           // of the expected file
};

struct Comparison {
  std::size_t compared = 0;   // expected values
  std::size_t differing = 0;  // of them, not matched (missing ones included)
  std::vector<Difference> differences;  // the first kKeptDifferences
  std::vector<std::string> unknown_names;  // named by the file, not variables of the listing
};

constexpr std::size_t kKeptDifferences = 50;

Comparison Compare(const Expected& expected, const ValueRecorder& recorded, const Tolerance& tolerance);

// "run 1, TIME 6.00000, CIN: expected 10.000, got 0 (tolerance 0.001)".
std::string Describe(const Difference& d, const std::string& time_name);

}  // namespace intgrl::golden
