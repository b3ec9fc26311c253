// Memory variables: what an evaluation of the model changes besides the
// derivatives.
//
// CSMP variables keep their values between evaluations (FORTRAN COMMON), so
// DERIVATIVE code can read a variable before it sets it and so remember
// something from one evaluation to the next: the thesis's friction sliders
// THS and XS are such memory variables. Memory blocks (DELAY, PULSE, ...)
// keep hidden slots too. A method that throws a step away, or evaluates the
// model at trial states it may discard (STIFF, CVODE), must put these slots
// back; this file finds them once per program and saves and restores them
// without allocating.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/compile/program.h"

namespace intgrl::runtime {

// The slots an evaluation of DERIVATIVE may change, other than the
// derivative slots and the temporaries: every named slot its code writes,
// and the hidden slots of memory blocks.
struct MemorySet {
  std::vector<std::uint32_t> slots;
};

MemorySet FindMemorySet(const Program& program);

// The named variables DERIVATIVE reads before it writes them, in code order
// (the memory variables proper; for messages and documentation).
std::vector<std::string> MemoryVariableNames(const Program& program);

// Saved values of a MemorySet; sized once, never reallocated.
class MemoryBuffer {
 public:
  MemoryBuffer() = default;
  explicit MemoryBuffer(const MemorySet& set) : values_(set.slots.size()) {}
  void Save(const MemorySet& set, const double* slots) {
    values_.resize(set.slots.size());  // allocates only the first time
    for (std::size_t i = 0; i < set.slots.size(); ++i) values_[i] = slots[set.slots[i]];
  }
  void Restore(const MemorySet& set, double* slots) const {
    for (std::size_t i = 0; i < set.slots.size(); ++i) slots[set.slots[i]] = values_[i];
  }

 private:
  std::vector<double> values_;
};

}  // namespace intgrl::runtime
