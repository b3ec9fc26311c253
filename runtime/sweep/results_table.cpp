#include "runtime/sweep/results_table.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runtime/common/number_format.h"

namespace intgrl::sweep {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    out += c;
    if (c == '"') out += '"';
  }
  return out + "\"";
}

std::string HeaderLine(const TableLayout& layout) {
  std::string line = "RUN";
  if (layout.listing_run) line += ",LISTING_RUN";
  for (const std::string& n : layout.swept) line += "," + CsvField(n);
  for (const std::string& n : layout.metrics) line += "," + CsvField(n);
  if (layout.error) line += ",ERROR";
  return line;
}

std::string RowLine(const TableLayout& layout, const ResultRow& row) {
  std::string line = std::to_string(row.run);
  if (layout.listing_run) line += "," + std::to_string(row.listing_run);
  for (double v : row.values) line += "," + runtime::FormatRoundTrip(v);
  for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
    line += ",";
    if (m < row.metrics.size() && row.metrics[m]) line += runtime::FormatRoundTrip(*row.metrics[m]);
  }
  if (layout.error) line += "," + CsvField(row.error);
  return line;
}

bool ReadResults(const std::string& path, ResultsFile& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read " + path + ": " + std::strerror(errno);
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  std::size_t pos = 0;
  int line_no = 0;
  out = ResultsFile{};
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // cut off mid-line: not a row
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line_no == 1) {
      if (line != "RUN" && line.rfind("RUN,", 0) != 0) {
        error = path + ":1: not a sweep's results table (the first column is not RUN)";
        return false;
      }
      out.header = line;
      continue;
    }
    if (line.empty()) continue;
    std::size_t comma = line.find(',');
    std::string run_text = line.substr(0, comma);
    char* stop = nullptr;
    long long run = std::strtoll(run_text.c_str(), &stop, 10);
    if (run_text.empty() || *stop != '\0' || run < 1) {
      error = path + ":" + std::to_string(line_no) + ": '" + run_text + "' is not a RUN number";
      return false;
    }
    auto [it, inserted] = out.rows.emplace(run, line);
    if (!inserted && it->second != line) {
      error = path + ":" + std::to_string(line_no) + ": RUN " + run_text + " appears twice with different values";
      return false;
    }
  }
  if (line_no == 0) {
    error = path + ": empty, not a sweep's results table";
    return false;
  }
  return true;
}

bool WriteResults(const std::string& path, const ResultsFile& file, std::string& error) {
  std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "cannot write " + temp + ": " + std::strerror(errno);
      return false;
    }
    out << file.header << '\n';
    for (const auto& [run, line] : file.rows) out << line << '\n';
    out.flush();
    if (!out) {
      error = "error writing " + temp;
      return false;
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    error = "cannot rename " + temp + " to " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace intgrl::sweep
