// The constants no code writes (fixed_constants.h).
#include "runtime/eval/fixed_constants.h"

namespace intgrl::runtime {

std::vector<bool> FixedConstantSlots(const Program& program) {
  std::vector<bool> fixed(program.slot_count, false);
  for (std::uint32_t s = program.system_slot(SystemSlot::Count); s < program.slot_count; ++s) {
    fixed[s] = !program.named(s);
  }
  auto written = [&](std::uint32_t s) {
    if (s < program.slot_count) fixed[s] = false;
  };
  for (const auto& [begin, end] : program.block_state) {
    for (std::uint32_t s = begin; s < end; ++s) written(s);
  }
  for (const Code* code : {&program.initial, &program.ic, &program.step_start, &program.derivative,
                           &program.terminal, &program.event_times}) {
    for (const std::vector<Instr>* stream : {&code->instrs, &code->run}) {
      for (const Instr& in : *stream) {
        if (in.op == Op::Block) return std::vector<bool>(program.slot_count, false);
        std::uint32_t first = 0, end = 0;
        WrittenSlots(in, first, end);
        for (std::uint32_t s = first; s < end; ++s) written(s);
        if (in.op == Op::Mov2) written(in.b);
      }
    }
  }
  return fixed;
}

}  // namespace intgrl::runtime
