// An observer that keeps, of a run's output points, only those an expected
// file has a row for, and of them only the variables it names: a long run
// with a fine output grid checked against a page of a printout keeps a page
// of values, not the run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/golden/expected.h"
#include "runtime/golden/tolerance.h"
#include "runtime/output/output.h"
#include "runtime/compile/program.h"

namespace intgrl::golden {

struct RecordedRun {
  int run_number = 1;
  std::vector<bool> known;              // known[j]: names[j] is a variable of the run
  std::vector<double> times;            // the output points kept
  std::vector<std::vector<double>> values;  // values[k][j]: names[j] at times[k]
  std::size_t samples = 0;              // output points the run made
  double last_time = 0.0;               // of the run's last output point
};

class ValueRecorder : public runtime::Observer {
 public:
  // The k-th run made is compared with the tables of run k of `expected`.
  ValueRecorder(const runtime::Program& program, const Expected& expected, const Tolerance& tolerance);
  void BeginRun(const runtime::RunHeader& run) override;
  void Sample(const runtime::RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;

  const std::vector<std::string>& names() const { return names_; }
  const std::vector<RecordedRun>& runs() const { return runs_; }

 private:
  bool Wanted(double time) const;

  const runtime::Program& program_;
  const Expected& expected_;
  Tolerance tolerance_;
  std::vector<std::string> names_;
  std::vector<std::uint32_t> slots_;  // of this run; kNoSlot where names_[j] is unknown
  std::vector<RecordedRun> runs_;
};

// The row of `run` whose time is nearest `time` within `allowed`, or -1.
int NearestSample(const RecordedRun& run, double time, double allowed);

}  // namespace intgrl::golden
