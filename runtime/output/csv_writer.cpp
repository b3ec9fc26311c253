// CSV output: one header row, then one row per output point.
//
// Rows are built whole and held, then written in one piece at most once a
// second while a run goes on, at the end of every run (also one that failed
// part-way or was interrupted by SIGINT, which ends the run at a step) and
// when the writer goes: the file never holds half a row, and a long run does
// not make one write per row.
#include "runtime/common/number_format.h"
#include "runtime/output/output.h"

namespace intgrl::runtime {

const std::vector<OutputVariable>& CsvWriter::ColumnsOf(const RunHeader& run) const {
  return columns_.empty() ? run.all : columns_;
}

void CsvWriter::BeginRun(const RunHeader& run) {
  if (header_written_) return;
  header_written_ = true;
  std::string row = (run_column_ ? "RUN," : "") + run.time_name();
  for (const OutputVariable& v : ColumnsOf(run)) row += ',' + v.name;
  row += '\n';
  out_ << row;
  out_.flush();
}

void CsvWriter::EndRun(const RunHeader&) { Flush(); }

void CsvWriter::Flush() {
  if (!pending_.empty()) out_ << pending_;
  pending_.clear();
  out_.flush();
  last_flush_ = std::chrono::steady_clock::now();
}

void CsvWriter::Sample(const RunHeader& run, double time, const double* slots, bool, bool) {
  std::string row;
  if (run_column_) row += std::to_string(run.run_number) + ",";
  row += FormatRoundTrip(time);
  for (const OutputVariable& v : ColumnsOf(run)) {
    row += ',';
    row += FormatRoundTrip(slots[v.slot]);
  }
  row += '\n';
  pending_ += row;
  if (std::chrono::steady_clock::now() - last_flush_ >= std::chrono::seconds(1)) Flush();
}

}  // namespace intgrl::runtime
