// The chattering detector.
#include "runtime/solve/switches.h"

#include <algorithm>
#include <cctype>

namespace intgrl::runtime {

SwitchTracker::SwitchTracker(const Program& program, const StepControl& control)
    : program_(program), control_(control) {
  for (const Program::Switch& s : program.switches) slots_.push_back(s.slot);
  last_.assign(slots_.size(), 0.0);
  in_step_.assign(slots_.size(), 0);
  changed_count_.assign(slots_.size(), 0);
  const int window = std::max(1, control.chatter_window);
  window_h_.assign(static_cast<std::size_t>(window), 0.0);
  window_changed_.assign(static_cast<std::size_t>(window) * slots_.size(), 0);
}

void SwitchTracker::Reset(const double* slots) {
  for (std::size_t i = 0; i < slots_.size(); ++i) last_[i] = slots[slots_[i]];
  std::fill(in_step_.begin(), in_step_.end(), 0);
  std::fill(changed_count_.begin(), changed_count_.end(), 0);
  std::fill(window_changed_.begin(), window_changed_.end(), 0);
  std::fill(window_h_.begin(), window_h_.end(), 0.0);
  window_span_ = 0.0;
  window_fill_ = 0;
  window_next_ = 0;
}

void SwitchTracker::BeginStep() { std::fill(in_step_.begin(), in_step_.end(), 0); }

bool SwitchTracker::StepAccepted(double h, double delmax) {
  if (slots_.empty()) return false;
  const int window = static_cast<int>(window_h_.size());
  const std::size_t row = static_cast<std::size_t>(window_next_) * slots_.size();
  if (window_fill_ == window) {
    window_span_ -= window_h_[window_next_];
    for (std::size_t i = 0; i < slots_.size(); ++i) changed_count_[i] -= window_changed_[row + i];
  } else {
    ++window_fill_;
  }
  window_h_[window_next_] = h;
  window_span_ += h;
  bool chattering = false;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    unsigned char changed = in_step_[i] > 0 ? 1 : 0;
    window_changed_[row + i] = changed;
    changed_count_[i] += changed;
    chattering = chattering || changed_count_[i] >= control_.chatter_window_switching;
  }
  window_next_ = (window_next_ + 1) % window;
  BeginStep();
  return chattering && window_fill_ == window &&
         window_span_ < control_.chatter_span_fraction * delmax;
}

int SwitchTracker::Busiest(int& count) const {
  int best = -1;
  count = 0;
  for (std::size_t i = 0; i < in_step_.size(); ++i) {
    if (in_step_[i] > count) {
      count = in_step_[i];
      best = static_cast<int>(i);
    }
  }
  return best;
}

int SwitchTracker::BusiestInWindow(int& steps) const {
  int best = -1;
  steps = 0;
  for (std::size_t i = 0; i < changed_count_.size(); ++i) {
    if (changed_count_[i] > steps) {
      steps = changed_count_[i];
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::string SwitchTarget(const std::string& text) {
  // Skip "IF(" and the balanced condition; what follows up to '=' is the name.
  std::size_t open = text.find('(');
  if (open == std::string::npos) return "";
  int depth = 0;
  std::size_t i = open;
  for (; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')' && --depth == 0) break;
  }
  std::string rest = i + 1 < text.size() ? text.substr(i + 1) : "";
  std::size_t eq = rest.find('=');
  if (eq == std::string::npos || eq == 0) return "";
  std::string name = rest.substr(0, eq);
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) return "";
  }
  return name;
}

}  // namespace intgrl::runtime
