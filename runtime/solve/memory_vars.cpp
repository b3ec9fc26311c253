// Finding the memory slots of a program from its DERIVATIVE code.
#include "runtime/solve/memory_vars.h"

namespace intgrl::runtime {
namespace {

// Whether an instruction writes its d operand.
bool WritesDestination(Op op) {
  return op != Op::Jump && op != Op::JumpIfZero && op != Op::Halt && op != Op::Fail;
}

bool IsDerivativeSlot(const Program& p, std::uint32_t slot) {
  return slot >= p.state_count && slot < 2 * p.state_count;
}

}  // namespace

MemorySet FindMemorySet(const Program& program) {
  // The slots are marked, then listed in ascending order from the marks: a
  // large model's DERIVATIVE writes 100,000 elements, which a sort of the
  // list took 20 M instructions over at every run's start.
  std::vector<bool> seen(program.slot_count, false);
  auto add = [&](std::uint32_t slot) {
    if (slot < program.slot_count) seen[slot] = true;
  };
  for (const Instr& in : program.derivative.instrs) {
    if (!WritesDestination(in.op) || IsDerivativeSlot(program, in.d)) continue;
    std::uint32_t first = 0, end = 0;
    WrittenSlots(in, first, end);
    for (std::uint32_t s = first; s < end && s < program.slots.size(); ++s) {
      if (program.named(s)) add(s);
    }
    // MODINT writes the integrator's state itself (its b operand).
    if (in.op == Op::Block && in.b < program.state_count) add(in.b);
  }
  for (const auto& [begin, end] : program.block_state) {
    for (std::uint32_t s = begin; s < end; ++s) add(s);
  }
  MemorySet set;
  for (std::uint32_t s = 0; s < program.slot_count; ++s) {
    if (seen[s]) set.slots.push_back(s);
  }
  return set;
}

std::vector<std::string> MemoryVariableNames(const Program& program) {
  std::vector<bool> written(program.slot_count, false);
  std::vector<bool> reported(program.slot_count, false);
  std::vector<bool> assigned(program.slot_count, false);
  for (const Instr& in : program.derivative.instrs) {
    std::uint32_t first = 0, end = 0;
    WrittenSlots(in, first, end);
    for (std::uint32_t s = first; s < end && s < program.slot_count; ++s) assigned[s] = true;
  }
  std::vector<std::string> names;
  auto read = [&](std::uint32_t slot) {
    if (slot >= program.slot_count || written[slot] || reported[slot] || !assigned[slot]) return;
    if (!program.named(slot) || IsDerivativeSlot(program, slot)) return;
    reported[slot] = true;
    names.push_back(program.slot_name(slot));
  };
  // Code order is a good reading of "before": a NOSORT section runs in
  // written order, a sorted one in the sorted order the code was made in.
  for (const Instr& in : program.derivative.instrs) {
    switch (in.op) {
      case Op::Jump: break;
      case Op::JumpIfZero: read(in.a); break;
      case Op::Neg: case Op::Not: case Op::Trunc: case Op::HexRound: case Op::F32Round: case Op::Mov: case Op::PowK: read(in.a); break;
      case Op::Call:
        for (std::uint32_t k = 0; k < in.b; ++k) read(in.a + k);
        break;
      case Op::Block: read(in.a); break;
      case Op::Fail: read(in.a); break;
      case Op::Load:  // some element of the array: each counts as read
        for (std::uint32_t k = 0; k < in.aux; ++k) read(in.a + k);
        read(in.b);
        break;
      default:
        read(in.a);
        read(in.b);
        break;
    }
    if (WritesDestination(in.op) && in.d < program.slot_count) written[in.d] = true;
  }
  return names;
}

}  // namespace intgrl::runtime
