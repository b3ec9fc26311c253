// The test command's report (runtime/golden/report.h).
#include "runtime/golden/report.h"

#include <fmt/format.h>

namespace intgrl::golden {
namespace {

bool Failed(Outcome o) { return o == Outcome::Failed || o == Outcome::ListingError || o == Outcome::Unreadable; }

}  // namespace

std::string FormatCaseReport(const CaseResult& result, bool quiet) {
  std::string text;
  switch (result.outcome) {
    case Outcome::Passed:
      if (!quiet) text = "PASS " + result.name + "\n";
      break;
    case Outcome::Unchanged:
      if (!quiet) text = "UNCHANGED " + result.name + "\n";
      break;
    case Outcome::Updated:
      for (const std::string& file : result.written) text += "UPDATED " + file + "\n";
      break;
    case Outcome::Failed:
    case Outcome::ListingError:
    case Outcome::Unreadable:
      text = "FAIL " + result.name + ": " + result.summary + "\n";
      for (const std::string& line : result.details) text += "  " + line + "\n";
      break;
  }
  return text;
}

std::string FormatSummary(const std::vector<CaseResult>& results, std::size_t without_expected) {
  std::size_t passed = 0, failed = 0, files = 0, unchanged = 0;
  for (const CaseResult& r : results) {
    if (Failed(r.outcome)) ++failed;
    else if (r.outcome == Outcome::Unchanged) ++unchanged;
    else if (r.outcome == Outcome::Updated) files += r.written.size();
    else ++passed;
  }
  std::string text = fmt::format("{} passed, {} failed", passed, failed);
  if (files > 0 || unchanged > 0) text += fmt::format(", {} files updated, {} unchanged", files, unchanged);
  if (without_expected > 0) {
    text += fmt::format(" ({} listing{} without an expected file)", without_expected,
                        without_expected == 1 ? "" : "s");
  }
  return text + "\n";
}

// The most serious reason wins: a file that cannot be read hides what the
// other cases would have shown, so it is what CI should report first.
int ExitStatus(const std::vector<CaseResult>& results) {
  int status = 0;
  for (const CaseResult& r : results) {
    if (r.outcome == Outcome::Unreadable) status = kExitUnreadable;
    else if (r.outcome == Outcome::ListingError && status != kExitUnreadable) status = kExitListingError;
    else if (r.outcome == Outcome::Failed && status == 0) status = kExitFailed;
  }
  return status;
}

}  // namespace intgrl::golden
