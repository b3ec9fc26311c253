// Per-evaluation benchmarks: one DERIVATIVE evaluation of the thesis's
// Appendix B model (sine input), intgrl's compiled code against the
// hand-written reference model (tests/reference/gimbal_models.h).
//
// Both sides evaluate the same sequence of 1000 stage states taken from a
// reference run (TIME 0.5 to 0.6, so the friction sliders THS and XS move
// as they do in a run), with DYNAMIC's held values of TIME = 0.55. intgrl
// runs runtime::Execute on a ModelState's slots at three evaluator tiers:
//   Raw        the code as runtime::Compile emits it, run by the reference
//              tier (one switch);
//   Threaded   the same instructions in the threaded loop (Optimize with
//              no pass);
//   Fused      + simplification and superinstructions, without hoisting;
//   Optimized  what Interpreter runs: Optimize with every pass;
//   Jit        Optimized compiled to native code (runtime/eval/jit.h), called
//              directly and through ModelState::Evaluate (JitEvaluate).
// Before timing, every tier's derivatives are checked bit for bit against
// the reference's on the whole sequence.
#include <benchmark/benchmark.h>

#include <array>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "gimbal_models.h"
#include "gimbal_reference.h"
#include "runtime/compile/compile.h"
#include "runtime/eval/eval.h"
#include "runtime/api/interpreter.h"
#include "runtime/eval/jit.h"
#include "runtime/eval/model_state.h"
#include "runtime/compile/optimize.h"

namespace intgrl::bench {
namespace {

using runtime::Program;
using runtime::SystemSlot;

constexpr double kDynamicTime = 0.55;

// A stage state: TIME and THDOT, TH, X, XDOT.
struct StageState {
  double time;
  std::array<double, 4> y;
};

std::vector<StageState> StageStates() {
  reference::RunControl run{0.0001, 0.6, 0.0001};
  auto rows = reference::SimulateAppendixB(reference::GimbalParams{}, reference::Input::kSine,
                                           reference::Method::kRk5, run);
  std::vector<StageState> out;
  for (std::size_t i = rows.size() - 1001; i + 1 < rows.size(); ++i) {
    const reference::Sample& s = rows[i];
    out.push_back(StageState{s.time, {s.thdot, s.th, s.x, s.xdot}});
  }
  return out;
}

const std::vector<StageState>& States() {
  static const std::vector<StageState> states = StageStates();
  return states;
}

// The hand-written model after INITIAL and DYNAMIC at kDynamicTime.
reference::AppendixBModel MakeReference() {
  reference::AppendixBModel m(reference::GimbalParams{}, reference::Input::kSine);
  m.Initial();
  m.Dynamic(kDynamicTime);
  return m;
}

// Appendix B loaded through the public API, and its program at each tier.
struct Listing {
  Interpreter interpreter;
  Program raw, threaded, fused, optimized;
  std::array<std::uint32_t, 4> state_slot{};  // THDOT, TH, X, XDOT

  Listing() {
    interpreter.LoadFile(INTGRL_SOURCE_DIR "/examples/thesis/appendix_b_sine.csmp");
    lang::DiagnosticSink diags;
    raw = runtime::Compile(interpreter.model(), diags);
    threaded = raw;
    runtime::Optimize(threaded, runtime::OptimizeOptions{false, false, false});
    fused = raw;
    runtime::Optimize(fused, runtime::OptimizeOptions{true, false, true});
    optimized = interpreter.program();
    const char* names[] = {"THDOT", "TH", "X", "XDOT"};
    for (int i = 0; i < 4; ++i) state_slot[i] = raw.find(names[i]);
  }
};

Listing& TheListing() {
  static Listing listing;
  return listing;
}

// A ModelState of `program` as a run has it after INITIAL, the initial
// conditions and DYNAMIC at kDynamicTime.
std::unique_ptr<runtime::ModelState> MakeModel(const Program& program,
                                               runtime::Tier tier = runtime::Tier::Interp) {
  auto model = std::make_unique<runtime::ModelState>(program, tier);
  model->BeginRun({});
  const lang::Listing& listing = TheListing().interpreter.listing();
  for (const lang::DataCard& card : listing.runs[0].data) {
    for (const lang::DataItem& item : card.items) {
      std::uint32_t slot = program.find(item.name);
      if (slot < program.slot_count && !item.values.empty()) model->slots()[slot] = item.values[0];
    }
  }
  model->Run(program.initial);
  model->Run(program.ic);
  for (std::uint32_t i = 0; i < program.state_count; ++i) {
    model->slots()[i] = model->slots()[program.ic_slots[i]];
  }
  model->system(SystemSlot::Time) = kDynamicTime;
  model->system(SystemSlot::Keep) = 1.0;
  model->Run(program.step_start);
  return model;
}

// Runs the whole sequence on a fresh reference model and a fresh intgrl
// model of `program`; false at the first derivative that differs in a bit.
bool AgreesWithReference(const Program& program, runtime::Tier tier = runtime::Tier::Interp) {
  reference::AppendixBModel ref = MakeReference();
  auto model = MakeModel(program, tier);
  const Listing& l = TheListing();
  for (const StageState& s : States()) {
    double dydt[4];
    ref.Derivative(s.time, s.y.data(), dydt);
    for (int q = 0; q < 4; ++q) model->slots()[l.state_slot[q]] = s.y[q];
    model->Evaluate(s.time, false);
    for (int q = 0; q < 4; ++q) {
      double mine = model->derivatives()[l.state_slot[q]];
      if (std::memcmp(&mine, &dydt[q], sizeof mine) != 0) return false;
    }
  }
  return true;
}

void BM_DerivativeReference(benchmark::State& state) {
  reference::AppendixBModel ref = MakeReference();
  const std::vector<StageState>& states = States();
  double dydt[4];
  std::size_t i = 0;
  for (auto _ : state) {
    const StageState& s = states[i];
    ref.Derivative(s.time, s.y.data(), dydt);
    benchmark::DoNotOptimize(dydt);
    benchmark::ClobberMemory();
    if (++i == states.size()) i = 0;
  }
}
BENCHMARK(BM_DerivativeReference);

// runtime::Execute of the DERIVATIVE code on the slots, as a stage of an
// integrator runs it: the stage's states written into the state slots and
// TIME set first.
void ExecuteTier(benchmark::State& state, const Program& program) {
  if (!AgreesWithReference(program)) {
    state.SkipWithError("the derivatives differ from the reference's");
    return;
  }
  auto model = MakeModel(program);
  const Listing& l = TheListing();
  const std::vector<StageState>& states = States();
  std::vector<stdlib::Table> tables;
  std::vector<stdlib::BlockEvent> events;
  runtime::ExecEnv env{&tables, &events};
  double* v = model->slots();
  const std::uint32_t time_slot = program.system_slot(SystemSlot::Time);
  std::size_t i = 0;
  for (auto _ : state) {
    const StageState& s = states[i];
    for (int q = 0; q < 4; ++q) v[l.state_slot[q]] = s.y[q];
    v[time_slot] = s.time;
    runtime::Execute(program.derivative, program, v, env);
    benchmark::ClobberMemory();
    if (++i == states.size()) i = 0;
  }
}

void BM_DerivativeIntgrl_Raw(benchmark::State& state) { ExecuteTier(state, TheListing().raw); }
void BM_DerivativeIntgrl_Threaded(benchmark::State& state) {
  ExecuteTier(state, TheListing().threaded);
}
void BM_DerivativeIntgrl_Fused(benchmark::State& state) { ExecuteTier(state, TheListing().fused); }
void BM_DerivativeIntgrl_Optimized(benchmark::State& state) {
  ExecuteTier(state, TheListing().optimized);
}
BENCHMARK(BM_DerivativeIntgrl_Raw);
BENCHMARK(BM_DerivativeIntgrl_Threaded);
BENCHMARK(BM_DerivativeIntgrl_Fused);
BENCHMARK(BM_DerivativeIntgrl_Optimized);

// The same through ModelState::Evaluate, the call every integrator makes.
void BM_DerivativeIntgrl_Evaluate(benchmark::State& state) {
  const Program& program = TheListing().optimized;
  auto model = MakeModel(program);
  const Listing& l = TheListing();
  const std::vector<StageState>& states = States();
  double* v = model->slots();
  std::size_t i = 0;
  for (auto _ : state) {
    const StageState& s = states[i];
    for (int q = 0; q < 4; ++q) v[l.state_slot[q]] = s.y[q];
    model->Evaluate(s.time, false);
    benchmark::ClobberMemory();
    if (++i == states.size()) i = 0;
  }
}
BENCHMARK(BM_DerivativeIntgrl_Evaluate);

// The native DERIVATIVE function, called as ModelState calls it.
void BM_DerivativeIntgrl_Jit(benchmark::State& state) {
  const Program& program = TheListing().optimized;
  if (!runtime::JitAvailable() || !AgreesWithReference(program, runtime::Tier::Jit)) {
    state.SkipWithError("no JIT, or the derivatives differ from the reference's");
    return;
  }
  auto model = MakeModel(program, runtime::Tier::Jit);
  runtime::NativeFn derivative = model->native()->For(program.derivative);
  const Listing& l = TheListing();
  const std::vector<StageState>& states = States();
  std::vector<stdlib::Table> tables;
  std::vector<stdlib::BlockEvent> events;
  runtime::ExecEnv env{&tables, &events};
  double* v = model->slots();
  const std::uint32_t time_slot = program.system_slot(SystemSlot::Time);
  std::size_t i = 0;
  for (auto _ : state) {
    const StageState& s = states[i];
    for (int q = 0; q < 4; ++q) v[l.state_slot[q]] = s.y[q];
    v[time_slot] = s.time;
    derivative(v, &env);
    benchmark::ClobberMemory();
    if (++i == states.size()) i = 0;
  }
}
BENCHMARK(BM_DerivativeIntgrl_Jit);

void BM_DerivativeIntgrl_JitEvaluate(benchmark::State& state) {
  const Program& program = TheListing().optimized;
  if (!runtime::JitAvailable()) {
    state.SkipWithError("this build has no JIT");
    return;
  }
  auto model = MakeModel(program, runtime::Tier::Jit);
  const Listing& l = TheListing();
  const std::vector<StageState>& states = States();
  double* v = model->slots();
  std::size_t i = 0;
  for (auto _ : state) {
    const StageState& s = states[i];
    for (int q = 0; q < 4; ++q) v[l.state_slot[q]] = s.y[q];
    model->Evaluate(s.time, false);
    benchmark::ClobberMemory();
    if (++i == states.size()) i = 0;
  }
}
BENCHMARK(BM_DerivativeIntgrl_JitEvaluate);

}  // namespace
}  // namespace intgrl::bench
