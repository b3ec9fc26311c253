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

#include "lang/ast.h"
#include "lang/csmp_rules.h"
#include "runtime/run/timer.h"

namespace intgrl::runtime {

struct OutputVariable {
  std::string name;
  std::uint32_t slot = 0;
};

struct RunHeader {
  int run_number = 1;     // 1-based, counting every run made (family members, reruns)
  int run_count = 1;      // the runs planned; 0 when CALL RERUN made more than planned
  std::size_t deck = 0;   // the listing.runs index whose cards are in force
  // The data and control cards in force for this run, RESET applied
  // (lang/run_decks.h): decks 0..deck. Valid from BeginRun to EndRun.
  const std::vector<lang::RunDeck>* cards = nullptr;
  // A member of a family of runs: the variable and its value in this run.
  std::string family_name;
  double family_value = 0.0;
  bool continued = false;    // a CONTINUE run: it starts at start_time, not 0
  bool rerun = false;        // made by CALL RERUN in TERMINAL
  double start_time = 0.0;
  std::string title;
  std::string method;
  // The names of TIME, DELT, ... in this listing (RENAME): every heading,
  // column and key that names a system variable uses them.
  lang::SystemNames system_names = lang::OwnSystemNames();
  const std::string& time_name() const { return lang::NameOf(system_names, lang::SystemName::Time); }
  TimerPlan timer;
  std::vector<OutputVariable> print;  // PRINT card names, in card order
  std::vector<OutputVariable> all;    // PRINT, SAVE and OUTPUT names, first occurrence order
};

// The decks whose cards are in force for `run`: *run.cards, or, for a header
// made without them, the listing's decks up to run.deck.
std::vector<const lang::RunDeck*> DecksInForce(const RunHeader& run, const lang::Listing& listing);

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void BeginRun(const RunHeader&) {}
  // `slots` holds the values of the evaluation at (time, y(time)).
  virtual void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
                      bool save_point) = 0;
  virtual void EndRun(const RunHeader&) {}
  // Text for the print output between the rows: a CALL DEBUG dump
  // (runtime/run/debug_dump.h). Only the PRINT table writes it.
  virtual void Text(const RunHeader&, const std::string&) {}
};

// Hands every call to several observers.
class ObserverList : public Observer {
 public:
  void Add(Observer* o) { observers_.push_back(o); }
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;
  void Text(const RunHeader& run, const std::string& text) override;

 private:
  std::vector<Observer*> observers_;
};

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
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;

 private:
  const std::vector<OutputVariable>& ColumnsOf(const RunHeader& run) const;

  std::ostream& out_;
  bool run_column_;
  std::vector<OutputVariable> columns_;
  bool header_written_ = false;
};

// What the JSON file says about the whole invocation, known once the runs
// are over.
struct JsonSummary {
  std::string listing;
  std::string status;               // "ok", "input-error" or "runtime-error"
  int runs = 0;
  long long steps = 0;
  long long evaluations = 0;
  std::vector<std::string> errors;  // the run-time diagnostics' messages
};

// JSON (--json): for every run its title, number, method, timer values,
// the parameters in force and the series of TIME and the output variables
// (or `columns`) at every PRINT and SAVE time. Values are kept in memory and
// written by Write() after the runs, so the file is whole even when a run
// fails part-way; numbers are written so that they read back bit for bit,
// and a value that is not finite is written as null.
struct Program;

// The names on the listing's CONST, PARAM and INCON cards (every run's) and
// the --set names that are not timer values, with their slots: the
// parameters a JsonWriter reports.
std::vector<OutputVariable> DataVariables(const lang::Listing& listing, const Program& program,
                                          const std::vector<std::string>& set_names);

class JsonWriter : public Observer {
 public:
  // `parameters`: the data values to report, read at each run's first sample.
  JsonWriter(std::vector<OutputVariable> parameters, std::vector<OutputVariable> columns = {})
      : parameters_(std::move(parameters)), columns_(std::move(columns)) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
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
