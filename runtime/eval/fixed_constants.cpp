// The constants no code writes, and the run constants (fixed_constants.h).
#include "runtime/eval/fixed_constants.h"

#include <initializer_list>

namespace intgrl::runtime {
namespace {

// The stream each phase runs: its optimized one, or its instructions.
const std::vector<Instr>& Stream(const Code& code) { return code.run.empty() ? code.instrs : code.run; }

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

// Whether any phase calls a block, which gets the slot array and may write
// any slot.
bool CallsBlock(const Program& program) {
  for (const Code* code : {&program.initial, &program.ic, &program.step_start, &program.derivative,
                           &program.terminal, &program.event_times}) {
    for (const std::vector<Instr>* stream : {&code->instrs, &code->run}) {
      for (const Instr& in : *stream) {
        if (in.op == Op::Block) return true;
      }
    }
  }
  return false;
}

// The memory blocks' hidden slots, and what the phases `codes` write.
std::vector<bool> WrittenBy(const Program& program, std::initializer_list<const Code*> codes) {
  std::vector<bool> written(program.slot_count, false);
  for (const auto& [begin, end] : program.block_state) {
    for (std::uint32_t s = begin; s < end && s < written.size(); ++s) written[s] = true;
  }
  for (const Code* code : codes) MarkWritten(*code, written);
  return written;
}

}  // namespace

std::vector<bool> FixedConstantSlots(const Program& program) {
  std::vector<bool> fixed(program.slot_count, false);
  if (CallsBlock(program)) return fixed;
  const std::vector<bool> written =
      WrittenBy(program, {&program.initial, &program.ic, &program.step_start, &program.derivative,
                          &program.terminal, &program.event_times});
  for (std::uint32_t s = program.system_slot(SystemSlot::Count); s < program.slot_count; ++s) {
    fixed[s] = !program.named(s) && !written[s];
  }
  return fixed;
}

std::vector<std::uint32_t> RunConstantSlots(const Program& program) {
  if (CallsBlock(program)) return {};
  const std::vector<bool> written =
      WrittenBy(program, {&program.step_start, &program.derivative, &program.event_times});
  // What a DERIVATIVE made for a run's values folds: a subscript, and the
  // source of a copy (a DO loop's start, limit and step are copies).
  std::vector<bool> read(program.slot_count, false);
  auto reads = [&](std::uint32_t s) {
    if (s < read.size()) read[s] = true;
  };
  for (const Instr& in : Stream(program.derivative)) {
    if (in.op == Op::Load || in.op == Op::Store) reads(in.b);
    if (in.op == Op::Mov || in.op == Op::Mov2) reads(in.a);
    if (in.op == Op::Mov2) reads(in.aux);
  }
  std::vector<std::uint32_t> slots;
  for (std::uint32_t s = program.system_slot(SystemSlot::Count); s < program.slot_count; ++s) {
    if (program.named(s) && program.slots[s].integer && read[s] && !written[s]) slots.push_back(s);
  }
  return slots;
}

}  // namespace intgrl::runtime
