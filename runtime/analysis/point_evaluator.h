// The model's derivative at a given state, input values and TIME.
//
// f(x, u) for linearization and the frequency response: the states x are the
// INTGRL outputs, the inputs u data values (PARAM, CONST, INCON). Every
// evaluation starts again from the operating point's slots, so it is a pure
// function of (x, u): memory variables (the friction sliders THS, XS) and
// block histories hold their values at the point, and what one evaluation
// leaves in them never reaches the next. Then, as one stage of the run's
// integration does it: DYNAMIC's statements outside DERIVATIVE (DSL/VS, so
// that an input that DYNAMIC reads, such as the step amplitude, enters), and
// the DERIVATIVE code with KEEP = 0 (runtime/eval/model_state.h).
//
// An input that INITIAL reads (K2 = SQRT(8*IM*K1)) changes what INITIAL
// computed: INITIAL is run again with the input's new value, and the values
// it then computes differently from the point's are taken over (not the
// ones it resets regardless of the input, which a run to --at T has changed
// since: TH = 0.0, THS = 0.0).
//
// The code run is the compiler's instruction stream, not the optimizer's,
// which computes values that depend only on data values once at the end of
// INITIAL (runtime/optimize.h) and would not see an input change.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/analysis/operating_point.h"
#include "runtime/eval/model_state.h"

namespace intgrl::analysis {

class PointEvaluator {
 public:
  PointEvaluator(const runtime::Program& program, const OperatingPoint& point,
                 std::vector<std::uint32_t> input_slots);

  std::size_t state_count() const { return program_.state_count; }
  std::size_t input_count() const { return inputs_.size(); }
  // x then u at the operating point.
  std::vector<double> PointVariables() const;

  // f at `variables` (x then u) and the operating point's TIME: `out` gets
  // the derivatives of the states, then the values of `output_slots`. False
  // if the code faulted or a value came out NaN or infinite (message()).
  bool Evaluate(std::span<const double> variables, std::span<const std::uint32_t> output_slots,
                std::vector<double>& out);
  const std::string& message() const { return message_; }

 private:
  void ApplyInputs(std::span<const double> u);
  bool RunOnce();

  runtime::Program program_;  // the compiler's streams (see above)
  const OperatingPoint& point_;
  runtime::ModelState model_;
  std::vector<std::uint32_t> inputs_;
  std::vector<double> initial_at_point_;  // the slots after INITIAL with the point's inputs
  std::string message_;
};

// The program's code as the compiler made it: every Code::run cleared.
runtime::Program ReferenceProgram(const runtime::Program& program);

}  // namespace intgrl::analysis
