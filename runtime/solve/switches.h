// Watching the model's switches for chattering.
//
// A switch is the outcome of an IF in DERIVATIVE; the compiler keeps each
// condition in a slot of its own (Program::switches). A discontinuous
// right-hand side makes a variable-step method shrink its step where a
// switch flips; when it flips back and forth (a relay on a sliding surface,
// a friction model sticking and slipping at every evaluation) the method
// stalls. The tracker counts the flips of every switch over the evaluations
// of each step, so that a failing step can be blamed on the switch that
// chattered, and it stops a run that crawls with a switch flipping in most
// of its steps. Nothing here allocates after construction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/compile/program.h"
#include "runtime/solve/step_control.h"

namespace intgrl::runtime {

class SwitchTracker {
 public:
  SwitchTracker(const Program& program, const StepControl& control);

  bool empty() const { return slots_.empty(); }
  // The values at the start of a run.
  void Reset(const double* slots);
  // After every evaluation: counts the switches that changed.
  void AfterEvaluation(const double* slots) {
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      double v = slots[slots_[i]];
      if (v != last_[i]) {
        last_[i] = v;
        ++in_step_[i];
        ++changes_;
      }
    }
  }
  // How many switch changes there have been in the run: a multistep method
  // whose history straddles a change starts its history again.
  long long changes() const { return changes_; }
  // At the start of every step (its first attempt).
  void BeginStep();
  // After an accepted step of length h. True if the run is stalling: a
  // switch changed in most of the last steps while they covered almost no
  // time (StepControl::chatter_*).
  bool StepAccepted(double h, double delmax);
  // The switch that changed most often in the current step, or -1 if none
  // changed; `count` receives how often.
  int Busiest(int& count) const;
  // The switch that changed in the most steps of the window, or -1.
  int BusiestInWindow(int& steps) const;
  // "IF((ABS(F)).GT.MU)THS=... at file:line" style description, for messages.
  const Program::Switch& at(int i) const { return program_.switches[i]; }

 private:
  const Program& program_;
  const StepControl& control_;
  std::vector<std::uint32_t> slots_;
  std::vector<double> last_;
  std::vector<int> in_step_;
  // Ring buffer over the last `window` accepted steps: their lengths, and
  // for every switch whether it changed in that step (window x switches).
  std::vector<double> window_h_;
  std::vector<unsigned char> window_changed_;
  std::vector<int> changed_count_;  // per switch: steps of the window in which it changed
  double window_span_ = 0.0;
  int window_fill_ = 0;
  int window_next_ = 0;
  long long changes_ = 0;
};

// The name of the variable an IF sets, from its statement text
// ("IF(X.GT.0.)U=-1." gives U), or the empty string for a block IF.
std::string SwitchTarget(const std::string& statement_text);

}  // namespace intgrl::runtime
