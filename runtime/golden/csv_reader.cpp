// The expected-CSV reader (runtime/golden/csv_reader.h).
#include "runtime/golden/csv_reader.h"

#include <sstream>
#include <vector>

namespace intgrl::golden {
namespace {

// The comma-separated fields of a line, blanks trimmed; intgrl's names
// and numbers never need quoting.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    std::size_t first = field.find_first_not_of(" \r");
    std::size_t last = field.find_last_not_of(" \r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// A full-precision value: read as printed, but with no printed unit.
std::optional<PrintedNumber> FullPrecision(const std::string& field) {
  std::optional<PrintedNumber> n = ReadPrintedNumber(field);
  if (n) n->unit = 0.0;
  return n;
}

}  // namespace

ExpectedRead ReadExpectedCsv(const std::string& text, const std::string& time_name) {
  ExpectedRead read;
  read.expected.full_precision = true;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \r") != std::string::npos) header = Fields(line);
  }
  const bool run_column = !header.empty() && header[0] == "RUN";
  const std::size_t time_at = run_column ? 1 : 0;
  if (header.size() <= time_at || header[time_at] != time_name) {
    read.errors.push_back("line " + std::to_string(number) + ": the header must start with " +
                          (run_column ? "RUN," : "") + time_name);
    return read;
  }
  std::string last_run;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    std::vector<std::string> fields = Fields(line);
    const std::string where = "line " + std::to_string(number) + ": ";
    if (fields.size() != header.size()) {
      read.errors.push_back(where + std::to_string(fields.size()) + " fields under a header of " +
                            std::to_string(header.size()));
      continue;
    }
    std::optional<PrintedNumber> time = FullPrecision(fields[time_at]);
    if (!time) {
      read.errors.push_back(where + "'" + fields[time_at] + "' is not a number");
      continue;
    }
    std::vector<ExpectedTable>& tables = read.expected.tables;
    const std::string run = run_column ? fields[0] : "";
    if (tables.empty() || run != last_run ||
        (!run_column && !(time->value > tables.back().rows.back().time.value))) {
      tables.push_back(ExpectedTable{static_cast<int>(tables.size()) + 1, {}});
    }
    last_run = run;
    ExpectedRow row{*time, {}, number};
    for (std::size_t k = time_at + 1; k < fields.size(); ++k) {
      std::optional<PrintedNumber> v = FullPrecision(fields[k]);
      if (!v) {
        read.errors.push_back(where + "'" + fields[k] + "' is not a number");
        continue;
      }
      row.values.push_back(ExpectedValue{header[k], *v});
    }
    tables.back().rows.push_back(std::move(row));
  }
  if (read.expected.tables.empty() && read.errors.empty()) read.errors.push_back("no rows");
  return read;
}

}  // namespace intgrl::golden
