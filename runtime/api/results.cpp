// The in-memory results recorder (intgrl/results.h).
#include "intgrl/results.h"

#include <algorithm>
#include <numeric>

namespace intgrl {
namespace {

// The output points a run makes: the ticks 0..steps on the PRINT or the
// SAVE grid, and the last one; a FINISH condition makes fewer. Reserving
// them gives each column one allocation (the Python module hands the
// columns to numpy as they are). Capped, so that a run with a huge FINTIM
// that FINISH ends early does not reserve gigabytes.
std::size_t ExpectedPoints(const RunTimer& t) {
  constexpr long long kCap = 1LL << 22;
  if (t.steps <= 0 || t.print_every <= 0 || t.save_every <= 0) return 0;
  long long both = std::lcm(t.print_every, t.save_every);
  long long n = t.steps / t.print_every + t.steps / t.save_every - t.steps / both + 2;
  return static_cast<std::size_t>(std::min(n, kCap));
}

}  // namespace

const std::vector<double>* RunResult::column(const std::string& name) const {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? nullptr : &columns[static_cast<std::size_t>(it - names.begin())];
}

void ResultsRecorder::BeginRun(const RunInfo& run) {
  RunResult r;
  r.run_number = run.run_number;
  r.title = run.title;
  r.method = run.method;
  r.family_name = run.family_name;
  r.family_value = run.family_value;
  slots_.clear();
  auto add = [&](const OutputVariable& v) {
    if (std::find(r.names.begin(), r.names.end(), v.name) != r.names.end()) return;
    r.names.push_back(v.name);
    slots_.push_back(v.slot);
  };
  for (const OutputVariable& v : run.all) add(v);
  for (const OutputVariable& v : extra_) add(v);
  r.columns.assign(r.names.size(), {});
  std::size_t expected = ExpectedPoints(run.timer);
  r.time.reserve(expected);
  r.print_points.reserve(expected);
  for (std::vector<double>& c : r.columns) c.reserve(expected);
  runs_.push_back(std::move(r));
}

void ResultsRecorder::Sample(const RunInfo&, double time, const double* slots, bool print_point, bool) {
  RunResult& r = runs_.back();
  r.time.push_back(time);
  for (std::size_t j = 0; j < slots_.size(); ++j) r.columns[j].push_back(slots[slots_[j]]);
  r.print_points.push_back(print_point);
}

}  // namespace intgrl
