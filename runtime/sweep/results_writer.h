// The results file while a sweep runs: rows appended and flushed one line
// at a time as they arrive (in RUN order), so the file holds whole rows
// whenever the process stops, and kept as text for the JSON file, the plots
// and the final rewrite in RUN order after a resume.
#pragma once

#include <fstream>
#include <string>

#include "runtime/sweep/results_table.h"
#include "runtime/sweep/sweep_runner.h"

namespace intgrl::sweep {

class ResultsWriter : public RowSink {
 public:
  // `existing`: the rows a --resume keeps (already in the file at `path`,
  // which is opened for appending); empty `path`: rows are only kept.
  ResultsWriter(TableLayout layout, ResultsFile existing) : layout_(std::move(layout)), rows_(std::move(existing)) {}

  // Opens `path`: a new file with the header, or (append) after the rows kept.
  bool Open(const std::string& path, bool append, std::string& error);
  void Write(const std::vector<ResultRow>& rows) override;
  bool ok() const { return !out_.is_open() || static_cast<bool>(out_); }

  const ResultsFile& rows() const { return rows_; }
  const TableLayout& layout() const { return layout_; }

 private:
  TableLayout layout_;
  ResultsFile rows_;
  std::ofstream out_;
};

}  // namespace intgrl::sweep
