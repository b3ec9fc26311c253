// The observer that computes a sweep's metrics while a run goes on: at each
// output point every metric's expression is evaluated on the slots and fed
// to its reducer; at the end of each run of the listing the values are kept
// and the reducers start again. Nothing of the series is kept, so a run's
// memory does not grow with its length.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "runtime/run/observer.h"
#include "runtime/sweep/metric.h"

namespace intgrl::sweep {

class MetricObserver : public runtime::Observer {
 public:
  explicit MetricObserver(const std::vector<Metric>& metrics) : metrics_(metrics) {}

  void BeginRun(const runtime::RunHeader& run) override;
  void Sample(const runtime::RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const runtime::RunHeader& run) override;

  // The metrics of each run of the listing that ended, in order.
  const std::vector<std::vector<std::optional<double>>>& runs() const { return finished_; }
  // Forgets the runs, for the next point.
  void Clear() { finished_.clear(); }

 private:
  const std::vector<Metric>& metrics_;
  std::vector<std::unique_ptr<Reducer>> reducers_;
  std::vector<std::vector<std::optional<double>>> finished_;
};

}  // namespace intgrl::sweep
