// CALL DEBUG's dumps (csmp-language.md 6.3): what they list and how they
// are printed.
//
// The DEBUG block copies every slot where the CALL stands
// (stdlib/blocks.cpp); the run hands the copies, as text, to the print
// output before the next row (DebugDumpWriter), so a dump comes just before
// the row of the step it was made in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/fst/output_statement.h"
#include "lang/sema.h"
#include "runtime/eval/model_state.h"
#include "runtime/run/observer.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

struct DebugEntry {
  std::string name;
  std::uint32_t slot = 0;
};

// One integrator's line: its output, its derivative and its IC.
struct DebugIntegrator {
  DebugEntry output, derivative, ic;
};

// What a dump lists, fixed when the model is compiled.
struct DebugLayout {
  std::vector<DebugEntry> parameters;  // PARAM, CONST, INCON, PI, names never set
  std::vector<DebugIntegrator> integrators;  // in the order they were defined
  std::vector<DebugEntry> outputs;     // every other variable a statement sets
};

// The layout of a model that has CALL DEBUG.
DebugLayout MakeDebugLayout(const lang::CheckedModel& model, const Program& program);

// One dump: the header line, PARAMETERS, INTEGRATOR VARIABLES, OUTPUT
// VARIABLES. `output` is the number of the output point the evaluation
// leads to (1 at TIME 0).
std::string FormatDebugDump(const DebugLayout& layout, const Program& program,
                            const stdlib::DebugSnapshot& dump, int output);

// Passes every call on to `next`, and before each sample and at the end of
// the run writes the dumps the model made since (Observer::Text), and the
// text of the FST WRITE and PRINT statements it executed (same channel,
// runtime/run/fortran_write.h).
class DebugDumpWriter : public Observer {
 public:
  DebugDumpWriter(Observer& next, ModelState& model, const DebugLayout* layout,
                  const std::vector<lang::fst::OutputStatement>* writes = nullptr)
      : next_(next), model_(model), layout_(layout), writes_(writes) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;
  void Text(const RunHeader& run, const std::string& text) override { next_.Text(run, text); }

 private:
  void Flush(const RunHeader& run);

  Observer& next_;
  ModelState& model_;
  const DebugLayout* layout_;  // null: the model has no CALL DEBUG
  const std::vector<lang::fst::OutputStatement>* writes_;  // null: no WRITE statements
  int samples_ = 0;            // output points written in this run
};

}  // namespace intgrl::runtime
