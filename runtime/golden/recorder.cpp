// Recording the values an expected file will be compared with
// (runtime/golden/recorder.h).
#include "runtime/golden/recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intgrl::golden {
namespace {

constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();

// The slot of `name` in `run`: an output variable's (array elements such as
// C(3) are named there), else any variable of the program.
std::uint32_t SlotOf(const std::string& name, const runtime::RunHeader& run, const runtime::Program& program) {
  for (const runtime::OutputVariable& v : run.all) {
    if (v.name == name) return v.slot;
  }
  for (const runtime::OutputVariable& v : run.print) {
    if (v.name == name) return v.slot;
  }
  std::uint32_t slot = program.find(name);
  return slot < program.slot_count ? slot : kNoSlot;
}

}  // namespace

ValueRecorder::ValueRecorder(const runtime::Program& program, const Expected& expected,
                             const Tolerance& tolerance)
    : program_(program), expected_(expected), tolerance_(tolerance), names_(expected.Names()) {}

void ValueRecorder::BeginRun(const runtime::RunHeader& run) {
  RecordedRun recorded;
  recorded.run_number = run.run_number;
  slots_.clear();
  for (const std::string& name : names_) {
    slots_.push_back(SlotOf(name, run, program_));
    recorded.known.push_back(slots_.back() != kNoSlot);
  }
  runs_.push_back(std::move(recorded));
}

// Whether an expected row of this run lies within its time tolerance of `time`.
bool ValueRecorder::Wanted(double time) const {
  const int run = static_cast<int>(runs_.size());
  for (const ExpectedTable& table : expected_.tables) {
    if (table.run != run) continue;
    auto later = std::lower_bound(table.rows.begin(), table.rows.end(), time,
                                  [](const ExpectedRow& row, double t) { return row.time.value < t; });
    for (auto it : {later, later == table.rows.begin() ? later : later - 1}) {
      if (it == table.rows.end()) continue;
      if (Matches(it->time, time, Allowed(it->time, tolerance_, expected_.full_precision))) return true;
    }
  }
  return false;
}

void ValueRecorder::Sample(const runtime::RunHeader&, double time, const double* slots, bool, bool) {
  RecordedRun& run = runs_.back();
  ++run.samples;
  run.last_time = time;
  if (!Wanted(time)) return;
  std::vector<double> values;
  for (std::uint32_t slot : slots_) {
    values.push_back(slot == kNoSlot ? std::numeric_limits<double>::quiet_NaN() : slots[slot]);
  }
  run.times.push_back(time);
  run.values.push_back(std::move(values));
}

int NearestSample(const RecordedRun& run, double time, double allowed) {
  // The times kept increase (a run's output points do), so the nearest is
  // next to where `time` would go.
  auto later = std::lower_bound(run.times.begin(), run.times.end(), time);
  int best = -1;
  double best_distance = 0.0;
  for (auto it : {later == run.times.begin() ? later : later - 1, later}) {
    if (it == run.times.end()) continue;
    const double distance = std::fabs(*it - time);
    if (distance <= allowed * (1.0 + 1e-9) && (best < 0 || distance < best_distance)) {
      best = static_cast<int>(it - run.times.begin());
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace intgrl::golden
