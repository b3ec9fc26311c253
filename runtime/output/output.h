// The writers of a run's output: the PRINT table, CSV, JSON and in-memory
// series, each an Observer (runtime/run/observer.h) of the run loop.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "intgrl/writers.h"
#include "runtime/run/observer.h"

namespace intgrl::runtime {

// The PRINT table in the CSMP III layout: title, timer banner, a header of
// TIME and the PRINT names, one row per PRINT time (layout A, up to 9
// variables); with 10 or more, blocks of 9 print times in rows (layout B,
// runtime/output/print_layout.h).
class PrintTableWriter : public Observer {
 public:
  explicit PrintTableWriter(std::ostream& out) : out_(out) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;
  void Text(const RunHeader& run, const std::string& text) override;

 private:
  void WriteHeader(const RunHeader& run);
  void WriteRowBlock(const RunHeader& run);

  std::ostream& out_;
  // Layout B (10 or more PRINT variables): the print times not written yet.
  std::vector<double> block_times_;
  std::vector<std::vector<double>> block_values_;
  bool block_written_ = false;
  bool header_due_ = false;  // layout A's header is to be written before the next row
  bool header_written_ = false;  // in this run
};

// CSV: TIME and every output variable at every PRINT and SAVE time, values in
// shortest round-trip form; a RUN column first when the listing makes more
// than one run. `columns`, when given (--vars), replaces the output
// variables. Each row is written whole and flushed, so a run that fails
// part-way leaves a valid file holding every row before the failure.
class CsvWriter : public Observer {
 public:
  CsvWriter(std::ostream& out, bool run_column, std::vector<OutputVariable> columns = {})
      : out_(out), run_column_(run_column), columns_(std::move(columns)) {}
  ~CsvWriter() override { Flush(); }
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;
  // Writes the rows held so far.
  void Flush();

 private:
  const std::vector<OutputVariable>& ColumnsOf(const RunHeader& run) const;

  std::ostream& out_;
  bool run_column_;
  std::vector<OutputVariable> columns_;
  bool header_written_ = false;
  std::string pending_;  // whole rows not yet written
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
};

using intgrl::JsonSummary;  // intgrl/writers.h

// JSON (--json): for every run its title, number, method, timer values,
// the parameters in force and the series of TIME and the output variables
// (or `columns`) at every PRINT and SAVE time. Values are kept in memory and
// written by Write() after the runs, so the file is whole even when a run
// fails part-way; numbers are written so that they read back bit for bit,
// and a value that is not finite is written as null.
struct Program;

class JsonWriter : public Observer {
 public:
  // `parameters`: the data values to report, read at each run's first sample.
  JsonWriter(std::vector<OutputVariable> parameters, std::vector<OutputVariable> columns = {})
      : parameters_(std::move(parameters)), columns_(std::move(columns)) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;
  void Write(std::ostream& out, const JsonSummary& summary) const;

 private:
  struct RunRecord {
    RunHeader header;
    std::vector<OutputVariable> columns;
    std::vector<double> parameter_values;
    std::vector<double> times;
    std::vector<std::vector<double>> values;  // values[j][k]: column j at times[k]
    std::vector<bool> print_points;
  };
  std::vector<OutputVariable> parameters_;
  std::vector<OutputVariable> columns_;
  std::vector<RunRecord> runs_;
};

// Keeps every sample in memory: for tests and the embedding API.
struct Series {
  int run_number = 1;
  std::vector<std::string> names;   // TIME is not among them
  std::vector<double> times;
  std::vector<std::vector<double>> rows;  // rows[k][j]: variable j at times[k]
  std::vector<bool> print_points;

  // The column of `name`, or -1.
  int column(const std::string& name) const;
  // The values of `name` at every sample (empty if it is not recorded).
  std::vector<double> values(const std::string& name) const;
};

class SeriesRecorder : public Observer {
 public:
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  std::vector<Series>& runs() { return runs_; }

 private:
  std::vector<Series> runs_;
  std::vector<std::uint32_t> slots_;
};

}  // namespace intgrl::runtime
