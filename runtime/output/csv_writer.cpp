// CSV output: one header row, then one row per output point.
//
// Every row is built whole, then written and flushed in one piece: a run that
// fails part-way (or a process that is stopped) leaves a file whose rows are
// all complete.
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

void CsvWriter::Sample(const RunHeader& run, double time, const double* slots, bool, bool) {
  std::string row;
  if (run_column_) row += std::to_string(run.run_number) + ",";
  row += FormatRoundTrip(time);
  for (const OutputVariable& v : ColumnsOf(run)) {
    row += ',';
    row += FormatRoundTrip(slots[v.slot]);
  }
  row += '\n';
  out_ << row;
  out_.flush();
}

}  // namespace intgrl::runtime
