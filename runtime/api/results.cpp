// The in-memory results recorder (intgrl/results.h).
#include "intgrl/results.h"

#include <algorithm>

namespace intgrl {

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
  runs_.push_back(std::move(r));
}

void ResultsRecorder::Sample(const RunInfo&, double time, const double* slots, bool print_point, bool) {
  RunResult& r = runs_.back();
  r.time.push_back(time);
  for (std::size_t j = 0; j < slots_.size(); ++j) r.columns[j].push_back(slots[slots_[j]]);
  r.print_points.push_back(print_point);
}

}  // namespace intgrl
