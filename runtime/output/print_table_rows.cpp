// Layout B (rows) and layout A (columns) of CSMP III tables
// (csmp-language.md 6.1): shared by the PRINT table and the OUTPUT tables.
#include <fmt/format.h>

#include <algorithm>

#include "runtime/common/number_format.h"
#include "runtime/output/print_layout.h"

namespace intgrl::runtime {
namespace {

void TrimRight(std::string& s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
}

constexpr int kColumnWidth = 14;  // layout A, as in print_table.cpp

}  // namespace

std::string FormatRowBlock(const std::vector<std::string>& names, const std::vector<double>& times,
                           const std::vector<std::vector<double>>& values,
                           const std::string& time_name) {
  std::string out;
  std::string row = fmt::format("{:<{}}", time_name, kRowNameWidth);
  for (double t : times) row += fmt::format("{:<{}}", FormatCsmp(t, 5), kRowValueWidth);
  TrimRight(row);
  out += row + "\n\n";
  for (std::size_t j = 0; j < names.size(); ++j) {
    row = fmt::format("{:<{}}", names[j], kRowNameWidth);
    for (std::size_t k = 0; k < times.size(); ++k) {
      row += fmt::format("{:<{}}", FormatCsmp(values[k][j]), kRowValueWidth);
    }
    TrimRight(row);
    out += row + "\n";
  }
  return out;
}

std::string FormatRowTable(const std::vector<std::string>& names, const std::vector<double>& times,
                           const std::vector<std::vector<double>>& values,
                           const std::string& time_name) {
  std::string out;
  for (std::size_t b = 0; b < times.size(); b += kRowBlockTimes) {
    std::size_t e = std::min(times.size(), b + kRowBlockTimes);
    if (b > 0) out += "\n";
    out += FormatRowBlock(names, std::vector<double>(times.begin() + b, times.begin() + e),
                          std::vector<std::vector<double>>(values.begin() + b, values.begin() + e),
                          time_name);
  }
  return out;
}

std::string FormatColumnTable(const std::vector<std::string>& names,
                              const std::vector<double>& times,
                              const std::vector<std::vector<double>>& values,
                              const std::string& time_name) {
  std::string out;
  std::string row = fmt::format("{:<{}}", time_name, kColumnWidth);
  for (const std::string& n : names) row += fmt::format("{:<{}}", n, kColumnWidth);
  TrimRight(row);
  out += row + "\n";
  for (std::size_t k = 0; k < times.size(); ++k) {
    row = fmt::format("{:<{}}", FormatCsmp(times[k], 6), kColumnWidth);
    for (std::size_t j = 0; j < names.size(); ++j) {
      row += fmt::format("{:<{}}", FormatCsmp(values[k][j]), kColumnWidth);
    }
    TrimRight(row);
    out += row + "\n";
  }
  return out;
}

}  // namespace intgrl::runtime
