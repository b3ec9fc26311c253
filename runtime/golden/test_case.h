// Finding test cases: a case is a listing with an expected file beside it
// of the same stem, NAME.out (a printout), NAME.res (an FST RES.DAT table)
// or NAME.csv (a CSV as `intgrl run --csv` writes it), and optionally NAME.args, extra `intgrl run` options
// for the case on one line.
//
// A PATH is a listing (any extension, as `intgrl run` takes any) or a folder,
// searched recursively for .csmp, .dsl and .fst listings, in path order.
#pragma once

#include <string>
#include <vector>

namespace intgrl::golden {

struct TestCase {
  std::string name;                   // the listing's path without its extension
  std::string listing;
  std::vector<std::string> expected;  // the NAME.out, NAME.res and NAME.csv that exist
  std::string args;                   // NAME.args, or empty
};

struct CaseSearch {
  std::vector<TestCase> cases;
  std::vector<std::string> unreadable;  // PATHs that are neither a file nor a folder
  std::size_t without_expected = 0;     // listings found in folders with no expected file
};

// With `update`, listings in folders without an expected file are cases
// too (--update writes NAME.csv for them); a listing named as a PATH always
// is one.
CaseSearch FindCases(const std::vector<std::string>& paths, bool update);

// Whether a file is a listing when met in a folder.
bool IsListingExtension(const std::string& extension);

}  // namespace intgrl::golden
