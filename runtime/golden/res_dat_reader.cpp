// The RES.DAT reader (runtime/golden/res_dat_reader.h).
#include "runtime/golden/res_dat_reader.h"

#include <cctype>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace intgrl::golden {
namespace {

std::string Trim(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \r") - first + 1);
}

// The cells of a line: between tabs when it has any (IPFORM 5), else
// between blanks (IPFORM 4).
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  if (line.find('\t') != std::string::npos) {
    while (std::getline(in, cell, '\t')) cells.push_back(Trim(cell));
  } else {
    while (in >> cell) cells.push_back(cell);
  }
  return cells;
}

// The run a header line starts: `* Output from rerun set: n` is run n + 1,
// `* Output table number : 0` run 1; 0 for the header's other lines.
int RunOfHeaderLine(const std::string& line) {
  for (const char* key : {"rerun set", "Output table number"}) {
    std::size_t at = line.find(key);
    if (at == std::string::npos) continue;
    std::size_t colon = line.find(':', at);
    if (colon == std::string::npos) return 0;
    return std::atoi(line.c_str() + colon + 1) + 1;
  }
  return 0;
}

}  // namespace

bool IsResDatPath(const std::string& path) { return path.size() >= 4 && path.compare(path.size() - 4, 4, ".res") == 0; }

ExpectedRead ReadResDat(const std::string& text, const std::string& time_name) {
  ExpectedRead read;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  int run = 1;
  std::vector<std::string> columns;
  bool new_table = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = "line " + std::to_string(number) + ": ";
    if (line.starts_with("*")) {
      if (int r = RunOfHeaderLine(line); r > 0) run = r;
      new_table = true;
      continue;
    }
    if (Trim(line).empty()) continue;
    std::vector<std::string> cells = Cells(line);
    // FST's names are case-insensitive; the listing's are upper case.
    for (char& c : cells[0]) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (cells[0] == time_name) {
      columns = cells;
      for (std::string& name : columns) {
        for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
      new_table = true;
      continue;
    }
    if (columns.empty()) {
      read.errors.push_back(where + "a row before the column line (" + time_name + " and the names)");
      return read;
    }
    if (cells.size() > columns.size()) {
      read.errors.push_back(where + std::to_string(cells.size()) + " cells under " + std::to_string(columns.size()) +
                            " column names");
      continue;
    }
    std::optional<PrintedNumber> time = ReadPrintedNumber(cells[0]);
    if (!time) {
      read.errors.push_back(where + "'" + cells[0] + "' is not a time");
      continue;
    }
    std::vector<ExpectedTable>& tables = read.expected.tables;
    if (new_table || tables.empty()) tables.push_back(ExpectedTable{run, {}});
    new_table = false;
    ExpectedRow row{*time, {}, number};
    for (std::size_t k = 1; k < cells.size(); ++k) {
      if (cells[k] == "-" || cells[k].empty()) continue;
      std::optional<PrintedNumber> v = ReadPrintedNumber(cells[k]);
      if (!v) {
        read.errors.push_back(where + "'" + cells[k] + "' under " + columns[k] + " is not a number or -");
        continue;
      }
      row.values.push_back(ExpectedValue{columns[k], *v});
    }
    tables.back().rows.push_back(std::move(row));
  }
  if (read.expected.tables.empty() && read.errors.empty()) read.errors.push_back("no rows");
  return read;
}

}  // namespace intgrl::golden
