#include "runtime/sweep/results_writer.h"

#include <cerrno>
#include <cstring>

namespace intgrl::sweep {

bool ResultsWriter::Open(const std::string& path, bool append, std::string& error) {
  rows_.header = HeaderLine(layout_);
  out_.open(path, std::ios::binary | (append ? std::ios::app : std::ios::trunc));
  if (!out_) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  if (!append) out_ << rows_.header << '\n' << std::flush;
  return static_cast<bool>(out_);
}

void ResultsWriter::Write(const std::vector<ResultRow>& rows) {
  for (const ResultRow& row : rows) {
    std::string line = RowLine(layout_, row);
    if (out_.is_open()) out_ << line << '\n';
    rows_.rows[row.run] = std::move(line);
  }
  if (out_.is_open()) out_.flush();
}

}  // namespace intgrl::sweep
