// The results of a sweep as a CSV table: one row per run, RUN (1-based, in
// run-list order) first, LISTING_RUN when the listing makes several runs per
// point (families, END decks), then the swept names in the order given, the
// metrics, and ERROR under --keep-going. Values are in shortest round-trip
// form (runtime/common/number_format.h); an empty metric is an empty field.
//
// The text of a row depends only on its run, never on when or by which
// thread it was made, so files made with any -j, by shards and merged, or
// resumed are byte for byte the same once their rows are in RUN order.
#pragma once

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace intgrl::sweep {

// One finished run of the listing at one point of the run list.
struct ResultRow {
  long long run = 0;         // RUN
  int listing_run = 1;       // which run of the listing (1 when it makes one)
  std::vector<double> values;                 // the swept values
  std::vector<std::optional<double>> metrics; // empty: the reducer found no value
  std::string error;         // --keep-going: why the run failed; empty if it did not
};

struct TableLayout {
  std::vector<std::string> swept;
  std::vector<std::string> metrics;
  bool listing_run = false;  // the LISTING_RUN column
  bool error = false;        // the ERROR column
};

std::string HeaderLine(const TableLayout& layout);
std::string RowLine(const TableLayout& layout, const ResultRow& row);

// A CSV field: quoted (with "" for a quote) when it holds a comma, a quote
// or a line break.
std::string CsvField(const std::string& text);

// A results file read back: its header line and its rows by RUN, each row
// the exact line it was written as. A last line without its line end (a
// process killed while writing it) is left out.
struct ResultsFile {
  std::string header;
  std::map<long long, std::string> rows;
};

// Reads `path`; false, with `error` set, if it cannot be read or is not a
// results table (no RUN column, a row whose RUN is not a number, one RUN
// twice with different text).
bool ReadResults(const std::string& path, ResultsFile& out, std::string& error);

// Writes the header and the rows in RUN order to `path` through a temporary
// file renamed over it, so that the file is whole at every moment.
bool WriteResults(const std::string& path, const ResultsFile& file, std::string& error);

}  // namespace intgrl::sweep
