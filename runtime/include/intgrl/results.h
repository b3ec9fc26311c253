// Results in memory: every output point of every run, a column of doubles
// per variable (the union grid of PRINT, SAVE and OUTPUT, as the CSV has it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "intgrl/observer.h"

namespace intgrl {

struct RunResult {
  int run_number = 1;
  std::string title;
  std::string method;
  std::string family_name;  // a member of a family: the variable and its value
  double family_value = 0.0;
  std::vector<std::string> names;            // the output variables (TIME is not among them)
  std::vector<double> time;                  // the output points
  std::vector<std::vector<double>> columns;  // columns[j][k]: names[j] at time[k]
  std::vector<bool> print_points;            // time[k] is a PRINT time

  // The column of `name`, or null.
  const std::vector<double>* column(const std::string& name) const;
};

// Keeps every run's output points: the embedding API's results.
class ResultsRecorder : public Observer {
 public:
  // `extra`: variables to record besides the listing's output variables.
  explicit ResultsRecorder(std::vector<OutputVariable> extra = {}) : extra_(std::move(extra)) {}
  void BeginRun(const RunInfo& run) override;
  void Sample(const RunInfo& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  const std::vector<RunResult>& runs() const { return runs_; }
  std::vector<RunResult> take() { return std::move(runs_); }

 private:
  std::vector<OutputVariable> extra_;
  std::vector<std::uint32_t> slots_;
  std::vector<RunResult> runs_;
};

}  // namespace intgrl
