// The golden comparison (runtime/golden/compare.h).
#include "runtime/golden/compare.h"

#include <cmath>

#include <fmt/format.h>

#include "runtime/common/number_format.h"

namespace intgrl::golden {
namespace {

// Counts a difference; keeps the first kKeptDifferences for the report.
void Record(Comparison& c, Difference d) {
  ++c.differing;
  if (c.differences.size() < kKeptDifferences) c.differences.push_back(std::move(d));
}

// Every value of `row` is missing from the run, for `why`.
// One difference is listed for the row, but each of its values counts, so
// "N of M values differ" stays a count of values.
void RowMissing(Comparison& c, int run, const ExpectedRow& row, const std::string& why) {
  c.compared += row.values.size();
  Difference d{run, row.time.text, "", "", 0.0, 0.0, why, row.line};
  if (row.values.empty()) {
    Record(c, d);
    return;
  }
  ++c.differing;
  c.differing += row.values.size() - 1;
  if (c.differences.size() < kKeptDifferences) c.differences.push_back(d);
}

void CompareRow(Comparison& c, int run, const ExpectedRow& row, const RecordedRun& recorded,
                const std::vector<std::string>& names, int sample, const Tolerance& tolerance,
                bool full_precision) {
  for (const ExpectedValue& v : row.values) {
    ++c.compared;
    std::size_t j = 0;
    while (j < names.size() && names[j] != v.name) ++j;
    Difference d{run, row.time.text, v.name, v.number.text, 0.0, 0.0, "", row.line};
    if (!recorded.known[j]) {
      d.missing = "not a variable of the listing";
      Record(c, d);
      continue;
    }
    d.got = recorded.values[static_cast<std::size_t>(sample)][j];
    d.allowed = Allowed(v.number, tolerance, full_precision);
    if (!Matches(v.number, d.got, d.allowed)) Record(c, d);
  }
}

}  // namespace

Comparison Compare(const Expected& expected, const ValueRecorder& recorded, const Tolerance& tolerance) {
  Comparison c;
  const std::vector<RecordedRun>& runs = recorded.runs();
  for (const ExpectedTable& table : expected.tables) {
    const std::size_t r = static_cast<std::size_t>(table.run - 1);
    for (const ExpectedRow& row : table.rows) {
      if (r >= runs.size()) {
        RowMissing(c, table.run, row,
                   fmt::format("the listing made {} run{}", runs.size(), runs.size() == 1 ? "" : "s"));
        continue;
      }
      const double allowed = Allowed(row.time, tolerance, expected.full_precision);
      const int sample = NearestSample(runs[r], row.time.value, allowed);
      if (sample < 0) {
        RowMissing(c, table.run, row,
                   runs[r].samples == 0 ? std::string("the run made no output")
                                        : "no output point at this time (the run's last is at " +
                                              runtime::FormatRoundTrip(runs[r].last_time) + ")");
        continue;
      }
      CompareRow(c, table.run, row, runs[r], recorded.names(), sample, tolerance, expected.full_precision);
    }
  }
  for (std::size_t j = 0; j < recorded.names().size(); ++j) {
    bool known = false;
    for (const RecordedRun& run : runs) known = known || run.known[j];
    if (!known && !runs.empty()) c.unknown_names.push_back(recorded.names()[j]);
  }
  return c;
}

std::string Describe(const Difference& d, const std::string& time_name) {
  std::string where = fmt::format("run {}, {} {}", d.run, time_name, d.time);
  if (d.name.empty()) return where + ": " + d.missing;
  if (!d.missing.empty()) return fmt::format("{}, {}: {}", where, d.name, d.missing);
  // Ten digits show any difference beyond a printed tolerance; finer ones
  // (CSV's 1e-12) need every digit.
  const bool coarse = d.allowed >= 1e-8 * std::fabs(d.got);
  const std::string got = coarse ? fmt::format("{:.10g}", d.got) : runtime::FormatRoundTrip(d.got);
  return fmt::format("{}, {}: expected {}, got {} (tolerance {:.3g})", where, d.name, d.expected, got,
                     d.allowed);
}

}  // namespace intgrl::golden
