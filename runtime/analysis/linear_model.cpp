// Linearization: the Jacobians of the evaluation at the operating point.
#include "runtime/analysis/linear_model.h"

#include <algorithm>

#include <fmt/format.h>

#include "runtime/analysis/difference_jacobian.h"
#include "runtime/analysis/point_evaluator.h"
#include "runtime/solve/memory_vars.h"
#include "runtime/common/number_format.h"
#include "runtime/eval/fault_check.h"

namespace intgrl::analysis {
namespace {

std::vector<std::uint32_t> SlotsOf(const runtime::Program& program, const std::vector<std::string>& names) {
  std::vector<std::uint32_t> slots;
  for (const std::string& n : names) slots.push_back(program.find(n));
  return slots;
}

std::string At(const runtime::Program& program, double time) {
  return fmt::format("{} = {}", program.system_name(runtime::SystemSlot::Time), runtime::FormatRoundTrip(time));
}

// W1091 at every IF of DERIVATIVE, saying which way it went at the point.
void WarnSwitches(const runtime::Program& program, const OperatingPoint& point, lang::DiagnosticSink& diags) {
  for (const runtime::Program::Switch& sw : program.switches) {
    const runtime::StatementInfo& s = program.statements[sw.statement];
    runtime::ReportAtStatement(
        diags, lang::DiagCode::LocalLinearization, s,
        fmt::format("this IF switches the model; its condition is {} at {}, and the linear model "
                    "holds only as long as it stays so",
                    point.slots[sw.slot] != 0.0 ? "true" : "false", At(program, point.time)));
  }
}

// W1091 at every memory block of DYNAMIC and DERIVATIVE: its history is held.
void WarnMemoryBlocks(const runtime::Program& program, lang::DiagnosticSink& diags) {
  std::vector<std::uint32_t> seen;
  for (const runtime::Code* code : {&program.step_start, &program.derivative}) {
    for (std::size_t i = 0; i < code->instrs.size(); ++i) {
      const runtime::Instr& in = code->instrs[i];
      if (in.op != runtime::Op::Block) continue;
      const std::uint32_t statement = code->statement_of[i];
      if (std::find(seen.begin(), seen.end(), statement) != seen.end()) continue;
      for (const stdlib::Block& b : stdlib::AllBlocks()) {
        if (b.fn != program.blocks[in.aux] || b.kind != stdlib::BlockKind::Memory) continue;
        seen.push_back(statement);
        runtime::ReportAtStatement(diags, lang::DiagCode::LocalLinearization, program.statements[statement],
                                   fmt::format("{} is a memory block: the linear model holds its history "
                                               "at its value at the point",
                                               b.name));
      }
    }
  }
}

void WarnMemoryVariables(const runtime::Program& program, lang::DiagnosticSink& diags) {
  std::vector<std::string> names = runtime::MemoryVariableNames(program);
  if (names.empty()) return;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  diags.report(lang::DiagCode::LocalLinearization, {},
               fmt::format("{} {} read before {} set (memory: a friction slider, a latch); the linear "
                           "model holds {} at the point's value{}",
                           list, names.size() == 1 ? "is" : "are", names.size() == 1 ? "it is" : "they are",
                           names.size() == 1 ? "it" : "them", names.size() == 1 ? "" : "s"));
}

void WarnKinks(const std::vector<std::string>& variables, const DifferenceJacobian& j, double time,
               const runtime::Program& program, lang::DiagnosticSink& diags) {
  for (std::size_t k = 0; k < variables.size(); ++k) {
    if (!j.kinked_variables[k]) continue;
    diags.report(lang::DiagCode::LocalLinearization, {},
                 fmt::format("the model is not smooth in {} at {}: the slopes on either side differ "
                             "(a switch flips within the difference step); the linear model there is "
                             "their average",
                             variables[k], At(program, time)));
  }
}

}  // namespace

bool Linearize(const Interpreter& in, const OperatingPoint& point, const LinearizeRequest& request,
               LinearModel& model, lang::DiagnosticSink& diags) {
  const runtime::Program& program = in.program();
  const std::size_t n = program.state_count;
  model.time = point.time;
  model.states.clear();
  for (std::uint32_t i = 0; i < n; ++i) model.states.push_back(program.slot_name(i));
  model.inputs = request.inputs;
  model.outputs = request.outputs;
  PointEvaluator evaluator(program, point, SlotsOf(program, request.inputs));
  const std::vector<std::uint32_t> outputs = SlotsOf(program, request.outputs);
  const VectorFunction f = [&](std::span<const double> v, std::vector<double>& out) {
    return evaluator.Evaluate(v, outputs, out);
  };
  const std::vector<double> v0 = evaluator.PointVariables();
  std::vector<double> f0;
  DifferenceJacobian j;
  std::size_t failed = 0;
  std::vector<std::string> variables = model.states;
  variables.insert(variables.end(), model.inputs.begin(), model.inputs.end());
  if (!f(v0, f0)) {
    diags.report(lang::DiagCode::AnalysisEvaluation, {},
                 fmt::format("the model cannot be evaluated at the point ({}): {}", At(program, point.time),
                             evaluator.message()));
    return false;
  }
  if (!CentralDifferences(f, v0, f0, j, failed)) {
    diags.report(lang::DiagCode::AnalysisEvaluation, {},
                 fmt::format("the model cannot be evaluated next to the point ({}), with {} moved by {}: {}",
                             At(program, point.time), variables[failed],
                             runtime::FormatRoundTrip(DifferenceStep(v0[failed])), evaluator.message()));
    return false;
  }
  const auto ni = static_cast<Eigen::Index>(n), mi = static_cast<Eigen::Index>(model.inputs.size());
  const auto pi = static_cast<Eigen::Index>(model.outputs.size());
  model.a = j.jacobian.block(0, 0, ni, ni);
  model.b = j.jacobian.block(0, ni, ni, mi);
  model.c = j.jacobian.block(ni, 0, pi, ni);
  model.d = j.jacobian.block(ni, ni, pi, mi);
  WarnSwitches(program, point, diags);
  WarnMemoryBlocks(program, diags);
  WarnMemoryVariables(program, diags);
  WarnKinks(variables, j, point.time, program, diags);
  return true;
}

}  // namespace intgrl::analysis
