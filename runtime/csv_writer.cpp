// CSV output: one header row, then one row per output point.
#include "runtime/number_format.h"
#include "runtime/output.h"

namespace intgrl::runtime {

void CsvWriter::BeginRun(const RunHeader& run) {
  if (header_written_) return;
  header_written_ = true;
  if (run_column_) out_ << "RUN,";
  out_ << "TIME";
  for (const OutputVariable& v : run.all) out_ << ',' << v.name;
  out_ << '\n';
  out_.flush();
}

void CsvWriter::Sample(const RunHeader& run, double time, const double* slots, bool, bool) {
  std::string row;
  if (run_column_) row += std::to_string(run.run_number) + ",";
  row += FormatRoundTrip(time);
  for (const OutputVariable& v : run.all) {
    row += ',';
    row += FormatRoundTrip(slots[v.slot]);
  }
  row += '\n';
  out_ << row;
  out_.flush();
}

}  // namespace intgrl::runtime
