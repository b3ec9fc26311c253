#include "runtime/sweep/metric_observer.h"

namespace intgrl::sweep {

void MetricObserver::BeginRun(const runtime::RunHeader&) {
  reducers_.clear();
  for (const Metric& m : metrics_) reducers_.push_back(MakeReducer(m.reducer, m.constant));
}

void MetricObserver::Sample(const runtime::RunHeader&, double time, const double* slots, bool, bool) {
  for (std::size_t i = 0; i < metrics_.size(); ++i) {
    reducers_[i]->Add(time, metrics_[i].expression.Evaluate(time, slots));
  }
}

void MetricObserver::EndRun(const runtime::RunHeader&) {
  std::vector<std::optional<double>> values;
  for (const auto& r : reducers_) values.push_back(r->Result());
  finished_.push_back(std::move(values));
}

}  // namespace intgrl::sweep
