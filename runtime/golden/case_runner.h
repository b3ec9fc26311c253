// Running one test case in-process: load the listing with the case's
// options, run it, and compare its output with the expected files, or,
// with --update, write them from the run.
#pragma once

#include <string>
#include <vector>

#include "runtime/golden/test_case.h"
#include "runtime/golden/tolerance.h"
#include "intgrl/model.h"

namespace intgrl::golden {

// A case and its options (NAME.args read as `intgrl run` options by the
// caller, runtime/cli/test_command.cpp).
struct CaseInput {
  TestCase test;
  LoadOptions load;  // NAME.args: the dialect options, --set, --method
  RunOptions run;    // NAME.args: --tier, the limits
  std::vector<std::string> csv_vars;  // --vars: the columns of a CSV --update writes
  std::string input_error;            // NAME.args could not be used: the case fails with it
};

struct CaseSettings {
  Tolerance tolerance;
  bool update = false;
};

enum class Outcome {
  Passed,
  Failed,        // values differ, rows are missing, or a run failed part-way
  ListingError,  // the listing (or NAME.args) has errors: exit 65
  Unreadable,    // the listing or its expected file cannot be read: exit 66
  Updated,       // --update wrote an expected file
  Unchanged,     // --update found every expected file already as the run writes it
};

struct CaseResult {
  std::string name;
  Outcome outcome = Outcome::Passed;
  std::string summary;               // "3 of 120 values differ", "the listing has errors"
  std::vector<std::string> details;  // the first differences, diagnostics
  std::vector<std::string> written;  // files --update changed
  std::size_t compared = 0;
  std::size_t differing = 0;
  double seconds = 0.0;
};

// The details a report shows of a failure.
constexpr std::size_t kReportedDifferences = 10;

CaseResult RunCase(const CaseInput& input, const CaseSettings& settings);

}  // namespace intgrl::golden
