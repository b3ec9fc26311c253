// Discovering test cases (runtime/golden/test_case.h).
#include "runtime/golden/test_case.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace intgrl::golden {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The case of a listing: its expected files and options beside it.
TestCase CaseOf(const fs::path& listing) {
  TestCase c;
  c.listing = listing.string();
  fs::path stem = listing;
  stem.replace_extension();
  c.name = stem.string();
  std::error_code ec;
  for (const char* extension : {".out", ".res", ".csv"}) {
    fs::path expected = stem;
    expected += extension;
    if (fs::is_regular_file(expected, ec)) c.expected.push_back(expected.string());
  }
  fs::path args = stem;
  args += ".args";
  if (fs::is_regular_file(args, ec)) c.args = args.string();
  return c;
}

// Listings in path order, so reports and JUnit files are the same from
// one machine to the next (directory order is not).
void SearchFolder(const fs::path& folder, bool update, CaseSearch& search) {
  std::vector<fs::path> listings;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it->is_regular_file(ec) && IsListingExtension(Lower(it->path().extension().string()))) {
      listings.push_back(it->path());
    }
  }
  std::sort(listings.begin(), listings.end());
  for (const fs::path& listing : listings) {
    TestCase c = CaseOf(listing);
    if (c.expected.empty() && !update) {
      ++search.without_expected;
      continue;
    }
    search.cases.push_back(std::move(c));
  }
}

}  // namespace

bool IsListingExtension(const std::string& extension) {
  return extension == ".csmp" || extension == ".dsl" || extension == ".fst";
}

CaseSearch FindCases(const std::vector<std::string>& paths, bool update) {
  CaseSearch search;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      SearchFolder(path, update, search);
    } else if (fs::is_regular_file(path, ec)) {
      search.cases.push_back(CaseOf(path));
    } else {
      search.unreadable.push_back(path);
    }
  }
  return search;
}

}  // namespace intgrl::golden
