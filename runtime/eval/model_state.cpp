// The model's run-time state.
#include "runtime/eval/model_state.h"

#include <algorithm>
#include <thread>

#include "runtime/common/ibm_float.h"

namespace intgrl::runtime {
namespace {

// Tier::Auto compiles after kJitAfterEvaluations evaluations (made or
// expected) of a model of up to 64 states. An evaluation of a larger model does work in proportion
// to its states (each one's derivative is computed) while compiling does
// not grow with them (the loops of jit_loops.h and jit_step.cpp), so it
// compiles after as many times fewer evaluations: the heat equation of
// 10,000 cells (examples/heat) after 1,923, not after the 300,000 that
// take about 90 s to interpret.
long long AutoCompileAt(std::uint32_t states) {
  const long long per_evaluation = std::max<long long>(1, states / 64);
  return std::max<long long>(1, kJitAfterEvaluations / per_evaluation);
}

// A run planned long enough to compile at once with a native step: the
// phases and the step compile on two threads, so on a machine of one or two
// cores an interpreter going on meanwhile only takes a core from LLVM, and
// its steps (1.74x the native ones for Appendix B) add CPU time for little
// wall time (docs/performance.md, "Which tier runs"): the run waits. With
// three cores or more, or with the phases alone to compile (a variable-step
// method: one thread, so a core is free), it interprets meanwhile. A test
// that sets where the switch falls (wait_for_background_at) gets the
// background compile.
bool WaitsForAPlannedCompile(const JitOptions& options, const Tableau* step) {
  return step != nullptr && options.wait_for_background_at < 0 && std::thread::hardware_concurrency() < 3;
}

}  // namespace

ModelState::ModelState(const Program& program, Tier tier, JitOptions jit, std::shared_ptr<NativeCode> shared,
                       LaneHook* lanes)
    : program_(program), slots_(program.initial_values), lanes_(lanes), jit_options_(std::move(jit)) {
  env_.tables = &tables_;
  env_.events = &block_events_;
  env_.fault = &exec_fault_;
  env_.dumps = &debug_dumps_;
  env_.slot_count = program.slot_count;
  if (shared != nullptr) {
    native_ = std::move(shared);
    native_derivative_ = native_->For(program_.derivative);
    native_from_ = 0;
    return;
  }
  if (tier == Tier::Jit) CompileNative();
  if (tier == Tier::Auto) compile_at_ = AutoCompileAt(program.state_count);
}

ModelState::~ModelState() = default;

// Native and interpreted code give the same bits on the same slots, so the
// switch may come at any evaluation.
void ModelState::CompileNative() { Adopt(NativeCode::Compile(program_, jit_options_)); }

void ModelState::Adopt(std::unique_ptr<NativeCode> native) {
  native_ = std::move(native);
  native_derivative_ = native_->For(program_.derivative);
  native_from_ = evaluations_;
}

void ModelState::ExpectRun(long long evaluations, const Tableau* step) {
  expected_step_ = step;
  if (compile_at_ > evaluations_ && evaluations >= AutoCompileAt(program_.state_count)) {
    if (WaitsForAPlannedCompile(jit_options_, step)) {
      CompileBeforeTheRun(step);
    } else {
      StartBackgroundCompile();
    }
  }
}

// The run would only wait for a compile on a thread of its own: the phases
// compile on this one, as under Tier::Jit, and the step beside them. This
// thread's heap is the one in huge pages (runtime/cli/huge_pages.cpp): on a
// thread of their own LLVM's allocations came from a heap of 4 KB pages
// (about 400 more page faults for Appendix B, 1.05x the CPU time of
// Tier::Jit; docs/performance.md, "Which tier runs").
void ModelState::CompileBeforeTheRun(const Tableau* step) {
  compile_at_ = -1;
  if (native_ != nullptr || background_ != nullptr) return;
  JitOptions options = jit_options_;
  options.step = step;
  Adopt(NativeCode::Compile(program_, options));
  native_from_ = evaluations_ + 1;  // the next evaluation is native: --stats says the run waited
}

// Without LLVM there is nothing to wait for: the empty NativeCode is made
// here.
void ModelState::StartBackgroundCompile() {
  compile_at_ = -1;
  if (native_ != nullptr || background_ != nullptr) return;
  if (!JitAvailable()) {
    CompileNative();
    return;
  }
  background_ = std::make_unique<BackgroundCompile>(program_, jit_options_, expected_step_);
  // A listing run before loads from the code cache in a few milliseconds:
  // waiting for that costs less than interpreting meanwhile. The switch is
  // still made at the next accepted point (Evaluate), between steps.
  if (background_->FoundInCache()) background_->Wait();
}

void ModelState::AdoptIfReady() {
  const long long wait_at = jit_options_.wait_for_background_at;
  if (!background_->Ready() && (wait_at < 0 || evaluations_ < wait_at)) return;
  Adopt(background_->Take());
  background_.reset();
}

void ModelState::WaitForNativeCode() {
  if (background_ == nullptr) return;
  background_->Wait();
  AdoptIfReady();
}

void ModelState::BeginRun(std::vector<stdlib::Table> tables) {
  tables_ = std::move(tables);
  for (const auto& [begin, end] : program_.block_state) {
    for (std::uint32_t i = begin; i < end; ++i) slots_[i] = program_.initial_values[i];
  }
}

bool ModelState::Run(const Code& code) {
  NativeFn native = native_ != nullptr ? native_->For(code) : nullptr;
  return Finish(code, native != nullptr ? native(slots_.data(), &env_)
                                        : Execute(code, program_, slots_.data(), env_));
}

// `at` is what the code returned: -1, or where a GO TO loop was stopped.
bool ModelState::Finish(const Code& code, long long at) {
  if (at < 0) return true;
  if (!fault_.active) {
    fault_ = Fault{true, code.statement_of[static_cast<std::size_t>(at)], system(SystemSlot::Time),
                   exec_fault_};
  }
  return false;
}

void ModelState::BeginHexFloatRun(bool single_precision_states) {
  truncate_states_ = single_precision_states;
  round_ = program_.float32 ? &Ieee32Round : &HexFloatTruncate;
  for (std::uint32_t i = 0; i < program_.slot_count; ++i) {
    const SlotInfo& s = program_.slots[i];
    if (s.kind == lang::SymbolKind::Data && !s.integer) slots_[i] = round_(slots_[i]);
  }
}

void ModelState::TruncateStates() {
  for (std::uint32_t i = 0; i < program_.state_count; ++i) slots_[i] = round_(slots_[i]);
}

}  // namespace intgrl::runtime
