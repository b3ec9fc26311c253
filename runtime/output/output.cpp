// The in-memory series recorder.
#include "runtime/output/output.h"

#include <algorithm>

namespace intgrl::runtime {

int Series::column(const std::string& name) const {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::vector<double> Series::values(const std::string& name) const {
  std::vector<double> out;
  int c = column(name);
  if (c < 0) return out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[c]);
  return out;
}

void SeriesRecorder::BeginRun(const RunHeader& run) {
  Series s;
  s.run_number = run.run_number;
  slots_.clear();
  for (const OutputVariable& v : run.all) {
    s.names.push_back(v.name);
    slots_.push_back(v.slot);
  }
  runs_.push_back(std::move(s));
}

void SeriesRecorder::Sample(const RunHeader&, double time, const double* slots, bool print_point,
                            bool) {
  Series& s = runs_.back();
  s.times.push_back(time);
  std::vector<double> row;
  row.reserve(slots_.size());
  for (std::uint32_t slot : slots_) row.push_back(slots[slot]);
  s.rows.push_back(std::move(row));
  s.print_points.push_back(print_point);
}

}  // namespace intgrl::runtime
