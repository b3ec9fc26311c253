// The model's derivative at (x, u), from the operating point each time.
#include "runtime/analysis/point_evaluator.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace intgrl::analysis {

runtime::Program ReferenceProgram(const runtime::Program& program) {
  runtime::Program p = program;
  for (runtime::Code* c : {&p.initial, &p.ic, &p.step_start, &p.derivative, &p.terminal, &p.event_times}) {
    c->run.clear();
    c->run_origin.clear();
  }
  return p;
}

PointEvaluator::PointEvaluator(const runtime::Program& program, const OperatingPoint& point,
                               std::vector<std::uint32_t> input_slots)
    : program_(ReferenceProgram(program)),
      point_(point),
      model_(program_, runtime::Tier::Interp),
      inputs_(std::move(input_slots)) {
  model_.ContinueRun(point.tables);
  std::copy(point.slots.begin(), point.slots.end(), model_.slots());
  model_.Run(program_.initial);
  initial_at_point_.assign(model_.slots(), model_.slots() + program_.slot_count);
}

std::vector<double> PointEvaluator::PointVariables() const {
  std::vector<double> v(point_.slots.begin(), point_.slots.begin() + program_.state_count);
  for (std::uint32_t s : inputs_) v.push_back(point_.slots[s]);
  return v;
}

// Sets the inputs, with what INITIAL computes differently from them.
void PointEvaluator::ApplyInputs(std::span<const double> u) {
  bool changed = false;
  for (std::size_t k = 0; k < inputs_.size(); ++k) changed = changed || u[k] != point_.slots[inputs_[k]];
  if (!changed) return;
  double* v = model_.slots();
  for (std::size_t k = 0; k < inputs_.size(); ++k) v[inputs_[k]] = u[k];
  model_.Run(program_.initial);
  const std::vector<double> initial(v, v + program_.slot_count);
  std::copy(point_.slots.begin(), point_.slots.end(), v);
  for (std::uint32_t i = 2 * program_.state_count; i < program_.slot_count; ++i) {
    if (initial[i] != initial_at_point_[i]) v[i] = initial[i];
  }
  for (std::size_t k = 0; k < inputs_.size(); ++k) v[inputs_[k]] = u[k];
}

// DYNAMIC (DSL/VS, outside DERIVATIVE) and DERIVATIVE at the point's TIME,
// KEEP = 0, as one stage of a step.
bool PointEvaluator::RunOnce() {
  model_.system(runtime::SystemSlot::Time) = point_.time;
  model_.system(runtime::SystemSlot::Keep) = 0.0;
  const bool ok = model_.Run(program_.step_start) && model_.Evaluate(point_.time, false);
  model_.block_events().clear();
  model_.debug_dumps().clear();
  if (!ok) {
    const runtime::StatementInfo& s = program_.statements[model_.fault().statement];
    message_ = fmt::format("the evaluation stopped in {} (a GO TO loop, a subscript out of range or "
                           "IMPL's iteration limit)", s.text);
  }
  return ok;
}

bool PointEvaluator::Evaluate(std::span<const double> variables, std::span<const std::uint32_t> output_slots,
                              std::vector<double>& out) {
  const std::size_t n = program_.state_count;
  std::copy(point_.slots.begin(), point_.slots.end(), model_.slots());
  ApplyInputs(variables.subspan(n));
  std::copy(variables.begin(), variables.begin() + n, model_.states());
  if (!RunOnce()) return false;
  out.assign(model_.derivatives(), model_.derivatives() + n);
  for (std::uint32_t s : output_slots) out.push_back(model_.slots()[s]);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::isfinite(out[i])) continue;
    message_ = i < n ? fmt::format("the derivative of {} is {}", program_.slot_name(i), out[i])
                     : fmt::format("{} is {}", program_.slot_name(output_slots[i - n]), out[i]);
    return false;
  }
  return true;
}

}  // namespace intgrl::analysis
