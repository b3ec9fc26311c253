// The test command's report: a line per case (`PASS name`, `FAIL name: 3
// of 120 values differ`, then the first differences indented), a summary
// line `N passed, N failed`, and the exit status.
#pragma once

#include <string>
#include <vector>

#include "runtime/golden/case_runner.h"

namespace intgrl::golden {

// The lines for one case; with `quiet`, nothing for a case that passed or
// was already up to date.
std::string FormatCaseReport(const CaseResult& result, bool quiet);

// "12 passed, 1 failed", with the files --update changed and the listings
// found without an expected file.
std::string FormatSummary(const std::vector<CaseResult>& results, std::size_t without_expected);

// 0 when every case passed (or was updated), 66 if a listing or expected
// file could not be read, else 65 if a listing has errors, else 1 if any
// case failed.
int ExitStatus(const std::vector<CaseResult>& results);

constexpr int kExitFailed = 1;
constexpr int kExitListingError = 65;
constexpr int kExitUnreadable = 66;

}  // namespace intgrl::golden
