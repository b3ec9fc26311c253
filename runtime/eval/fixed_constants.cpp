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

namespace {

// Marks every slot an instruction of `code` (either stream) writes.
void MarkWritten(const Code& code, std::vector<bool>& written) {
  for (const std::vector<Instr>* stream : {&code.instrs, &code.run}) {
    for (const Instr& in : *stream) {
      std::uint32_t first = 0, end = 0;
      WrittenSlots(in, first, end);
      for (std::uint32_t s = first; s < end && s < written.size(); ++s) written[s] = true;
      if (in.op == Op::Mov2 && in.b < written.size()) written[in.b] = true;
    }
  }
}

bool CallsBlock(const Code& code) {
  for (const std::vector<Instr>* stream : {&code.instrs, &code.run}) {
    for (const Instr& in : *stream) {
      if (in.op == Op::Block) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::uint32_t> RunConstantSlots(const Program& program) {
  for (const Code* code : {&program.initial, &program.ic, &program.step_start, &program.derivative,
                           &program.terminal, &program.event_times}) {
    if (CallsBlock(*code)) return {};
  }
  std::vector<bool> written(program.slot_count, false);
  for (const auto& [begin, end] : program.block_state) {
    for (std::uint32_t s = begin; s < end && s < written.size(); ++s) written[s] = true;
  }
  for (const Code* code : {&program.step_start, &program.derivative, &program.event_times}) {
    MarkWritten(*code, written);
  }
  std::vector<bool> read(program.slot_count, false);
  const std::vector<Instr>& stream = program.derivative.run.empty() ? program.derivative.instrs : program.derivative.run;
  for (const Instr& in : stream) {
    for (std::uint32_t s : {in.d, in.a, in.b, in.aux}) {
      if (s < read.size()) read[s] = true;
    }
  }
  std::vector<std::uint32_t> slots;
  for (std::uint32_t s = program.system_slot(SystemSlot::Count); s < program.slot_count; ++s) {
    if (program.named(s) && program.slots[s].integer && read[s] && !written[s]) slots.push_back(s);
  }
  return slots;
}

}  // namespace intgrl::runtime
