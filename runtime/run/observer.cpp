// The fan-out observer.
#include "runtime/run/observer.h"

namespace intgrl {

void ObserverList::BeginRun(const RunInfo& run) {
  for (Observer* o : observers_) o->BeginRun(run);
}

void ObserverList::Sample(const RunInfo& run, double time, const double* slots, bool print_point,
                          bool save_point) {
  for (Observer* o : observers_) o->Sample(run, time, slots, print_point, save_point);
}

void ObserverList::EndRun(const RunInfo& run) {
  for (Observer* o : observers_) o->EndRun(run);
}

void ObserverList::Text(const RunInfo& run, const std::string& text) {
  for (Observer* o : observers_) o->Text(run, text);
}

}  // namespace intgrl
