// The model's run-time state.
#include "runtime/model_state.h"

#include "runtime/ibm_float.h"

namespace intgrl::runtime {

ModelState::ModelState(const Program& program)
    : program_(program), slots_(program.initial_values) {
  env_.tables = &tables_;
  env_.events = &block_events_;
}

void ModelState::BeginRun(std::vector<stdlib::Table> tables) {
  tables_ = std::move(tables);
  for (const auto& [begin, end] : program_.block_state) {
    for (std::uint32_t i = begin; i < end; ++i) slots_[i] = program_.initial_values[i];
  }
}

bool ModelState::Run(const Code& code) {
  long long at = Execute(code, program_, slots_.data(), env_);
  if (at < 0) return true;
  if (!fault_.active) {
    fault_ = Fault{true, code.statement_of[static_cast<std::size_t>(at)], system(SystemSlot::Time)};
  }
  return false;
}

void ModelState::BeginHexFloatRun(bool single_precision_states) {
  truncate_states_ = single_precision_states;
  for (std::uint32_t i = 0; i < program_.slot_count; ++i) {
    const SlotInfo& s = program_.slots[i];
    if (s.kind == lang::SymbolKind::Data && !s.integer) slots_[i] = HexFloatTruncate(slots_[i]);
  }
}

bool ModelState::Evaluate(double time, bool keep) {
  if (truncate_states_) {
    for (std::uint32_t i = 0; i < program_.state_count; ++i) slots_[i] = HexFloatTruncate(slots_[i]);
  }
  system(SystemSlot::Time) = time;
  system(SystemSlot::Keep) = keep ? 1.0 : 0.0;
  ++evaluations_;
  return Run(program_.derivative);
}

}  // namespace intgrl::runtime
