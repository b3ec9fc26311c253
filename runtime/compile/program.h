// A Program: everything a run needs, produced by the compiler.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "lang/sema.h"
#include "runtime/compile/code.h"

namespace intgrl::runtime {

// Slots of the system variables, in this order after the derivatives.
enum class SystemSlot { Time, Delt, Delmin, Delmax, Fintim, Prdel, Outdel, Keep, Count };
static_assert(static_cast<std::size_t>(SystemSlot::Count) == lang::kSystemNames.size(),
              "SystemSlot follows lang::kSystemNames");

// A slot's kind and where its name is, which Program::slot_name makes: 8
// bytes a slot, where a large model has hundreds of thousands of element
// slots (a std::string in each made it 40, 16 MB more at 100,000 cells).
struct SlotInfo {
  // Where the name is: kUnnamed (constants, temporaries, derivatives, ICs),
  // an index into Program::names, or kElement | an index into
  // Program::element_runs.
  static constexpr std::uint32_t kUnnamed = 0xffffffffu;
  static constexpr std::uint32_t kElement = 0x80000000u;
  lang::SymbolKind kind = lang::SymbolKind::Variable;
  bool integer = false;      // a FIXED variable
  std::uint32_t name_ref = kUnnamed;
  bool named() const { return name_ref != kUnnamed; }
};

// Array elements in consecutive slots: slot + j holds element first_index + j
// of `array`, named "A(k)" (lang/array_cards.h's ElementName).
struct ElementRun {
  std::string array;
  std::uint32_t slot = 0;
  long first_index = 1;
};

struct Program {
  // Slot layout: [states][derivatives][system][variables...][constants][temporaries].
  std::uint32_t state_count = 0;
  std::uint32_t slot_count = 0;
  std::vector<SlotInfo> slots;
  std::vector<std::string> names;          // of the named slots that are not array elements
  std::vector<ElementRun> element_runs;    // of those that are
  std::vector<double> initial_values;   // constants and PI; everything else starts at 0
  std::unordered_map<std::string, std::uint32_t> slot_of;  // by name
  // Compiled for --ibm-float (CompileOptions::hex_float): REALs are S/360
  // short floats, and ModelState truncates the data values and the states.
  bool hex_float = false;
  // Compiled for --float32 (CompileOptions::float32): REALs are IEEE singles.
  bool float32 = false;

  // Where each integrator's IC is computed before it is loaded into its state.
  std::vector<std::uint32_t> ic_slots;

  Code initial;      // INITIAL, once per run
  Code ic;           // integrator initial conditions, after INITIAL
  Code step_start;   // DSL/VS DYNAMIC outside DERIVATIVE, once per step
  Code derivative;   // at every derivative evaluation
  Code terminal;     // TERMINAL, once at the end of a run

  std::vector<StatementInfo> statements;
  std::vector<std::uint32_t> state_statements;  // the INTGRL statement of each state
  std::vector<stdlib::IntrinsicFn> functions;  // indexed by Instr::aux of Call
  // Each one's name (SIN, ...): the JIT's module (intgrl_jit.so) has a copy
  // of the stdlib of its own, whose functions are not at these addresses,
  // so the JIT tells them apart by name (lane_codegen.cpp).
  std::vector<std::string> function_names;
  std::vector<stdlib::BlockFn> blocks;         // indexed by Instr::aux of Block
  // Each one's name (DELAY, ...), for the JIT's module as function_names.
  std::vector<std::string> block_names;
  // Hidden slots of the memory blocks, [begin, end): reset at every run.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> block_state;
  // The FUNCTION tables the listing uses; a table's index is its position.
  std::vector<std::string> table_names;

  // Time events (runtime/solve/events.h): times, known before the run reaches
  // them, at which the model switches; the run loop lands a step on each.
  // An event's time is slots[time] (plus slots[base] when base is a slot),
  // every slots[period] after it when period is a slot holding a positive
  // value, and counts only while slots[active] is nonzero when active is a
  // slot. `event_times` computes the static parts (STEP(P), RAMP(P), SINE's
  // delay, IF (TIME.GT.T0) with T0 independent of TIME, IMPULS's train,
  // PULSE's width) after INITIAL. A memory block may add an event of its own
  // whose time slot it keeps up to date.
  struct TimeEvent {
    static constexpr std::uint32_t kNone = 0xffffffffu;
    std::uint32_t time = kNone;
    std::uint32_t period = kNone;
    std::uint32_t base = kNone;
    std::uint32_t active = kNone;
  };
  Code event_times;
  std::vector<TimeEvent> time_events;
  // Every slot the time events read, for passes over the code that must keep them.
  std::vector<std::uint32_t> event_slots;
  // The IF conditions of DERIVATIVE, each kept in a slot of its own: the
  // switches whose chattering the variable-step methods watch for.
  struct Switch {
    std::uint32_t slot;
    std::uint32_t statement;
  };
  std::vector<Switch> switches;

  std::uint32_t system_slot(SystemSlot s) const {
    return 2 * state_count + static_cast<std::uint32_t>(s);
  }
  // The name the listing gives a system variable (RENAME): its slot's.
  const std::string& system_name(SystemSlot s) const { return names[slots[system_slot(s)].name_ref]; }
  // All of them, in SystemSlot order.
  lang::SystemNames system_names() const {
    lang::SystemNames names;
    for (std::size_t k = 0; k < names.size(); ++k) names[k] = system_name(static_cast<SystemSlot>(k));
    return names;
  }
  std::uint32_t derivative_slot(std::uint32_t state) const { return state_count + state; }
  // The slot of a name, or UINT32_MAX.
  std::uint32_t find(const std::string& name) const;
  // A slot's name ("" for one without), made for an array element.
  std::string slot_name(std::uint32_t slot) const;
  bool named(std::uint32_t slot) const { return slots[slot].named(); }
};

}  // namespace intgrl::runtime
