// Observers: what a run hands its output to.
//
// The run loop calls an Observer at every output point (the union of the
// PRINT and SAVE grids); observers turn those samples into the PRINT table,
// CSV rows or in-memory series. They are the odeint "observer" of this
// design: the integrator knows nothing about output.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/timer.h"

namespace intgrl::runtime {

struct OutputVariable {
  std::string name;
  std::uint32_t slot = 0;
};

struct RunHeader {
  int run_number = 1;     // 1-based
  int run_count = 1;
  std::string title;
  std::string method;
  TimerPlan timer;
  std::vector<OutputVariable> print;  // PRINT card names, in card order
  std::vector<OutputVariable> all;    // PRINT, SAVE and OUTPUT names, first occurrence order
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void BeginRun(const RunHeader&) {}
  // `slots` holds the values of the evaluation at (time, y(time)).
  virtual void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
                      bool save_point) = 0;
  virtual void EndRun(const RunHeader&) {}
};

// Hands every call to several observers.
class ObserverList : public Observer {
 public:
  void Add(Observer* o) { observers_.push_back(o); }
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;

 private:
  std::vector<Observer*> observers_;
};

// The PRINT table in the CSMP III layout: title, timer banner, a header of
// TIME and the PRINT names, one row per PRINT time.
class PrintTableWriter : public Observer {
 public:
  explicit PrintTableWriter(std::ostream& out) : out_(out) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;

 private:
  std::ostream& out_;
};

// CSV: TIME and every output variable at every PRINT and SAVE time, values in
// shortest round-trip form; a RUN column first when the listing makes more
// than one run. Rows are flushed as they are written, so a run that fails
// part-way leaves a valid file.
class CsvWriter : public Observer {
 public:
  CsvWriter(std::ostream& out, bool run_column) : out_(out), run_column_(run_column) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;

 private:
  std::ostream& out_;
  bool run_column_;
  bool header_written_ = false;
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
