// The model's run-time state: the slot array and how to evaluate it.
//
// An integrator sees the model only through this: put the states in the
// front slots, set TIME, run the DERIVATIVE code, read the derivatives from
// the slots after the states.
#pragma once

#include <memory>
#include <vector>

#include "runtime/eval/background_compile.h"
#include "runtime/eval/eval.h"
#include "runtime/eval/jit.h"
#include "runtime/eval/lane_hook.h"
#include "runtime/compile/program.h"
#include "stdlib/functions.h"

namespace intgrl::runtime {

// The model's slots and its derivative evaluation.
class ModelState {
 public:
  // `tier` chooses the evaluator (jit.h): Jit compiles the program's
  // phases here; Auto compiles them on a second thread when a run is
  // expected to make kJitAfterEvaluations evaluations (ExpectRun), or once
  // it has made them, and switches to them at the first accepted point
  // after they are ready.
  // `shared`: the native code another state compiled for the same program
  // (a sweep compiles once for all its runs), used instead of `tier`;
  // `lanes`: the lane group the fixed steps go to (null: none).
  explicit ModelState(const Program& program, Tier tier = Tier::Interp, JitOptions jit = {},
                      std::shared_ptr<NativeCode> shared = nullptr, LaneHook* lanes = nullptr);
  ~ModelState();

  // Starts a run: block histories are cleared (variables keep their values,
  // as FORTRAN COMMON does) and the FUNCTION tables of the run installed.
  void BeginRun(std::vector<stdlib::Table> tables);
  // Goes on with the run before (a CONTINUE run): block histories are kept;
  // the FUNCTION tables of the new run are installed.
  void ContinueRun(std::vector<stdlib::Table> tables) { tables_ = std::move(tables); }

  // A run is about to make about `evaluations` DERIVATIVE evaluations with
  // the fixed-step method `step` (nullptr for any other): under Tier::Auto a
  // run long enough to pay for the compile starts it now, in the
  // background, with that method's native step.
  void ExpectRun(long long evaluations, const Tableau* step);

  const Program& program() const { return program_; }
  double* slots() { return slots_.data(); }
  const double* slots() const { return slots_.data(); }
  std::uint32_t state_count() const { return program_.state_count; }
  double* states() { return slots_.data(); }
  const double* derivatives() const { return slots_.data() + program_.state_count; }
  const std::vector<stdlib::Table>& tables() const { return tables_; }

  double& system(SystemSlot s) { return slots_[program_.system_slot(s)]; }

  // Evaluates the DERIVATIVE code at `time` with the current states.
  // `keep` is CSMP's KEEP flag: 1 at an accepted time point, 0 inside a step.
  // False if the code faulted (see fault()).
  // Inline: the integrators call it at every stage.
  bool Evaluate(double time, bool keep) {
    if (truncate_states_) TruncateStates();
    double* v = slots_.data();
    v[program_.system_slot(SystemSlot::Time)] = time;
    v[program_.system_slot(SystemSlot::Keep)] = keep ? 1.0 : 0.0;
    if (++evaluations_ == compile_at_) StartBackgroundCompile();
    // At an accepted point (KEEP = 1), between steps.
    if (keep && background_ != nullptr) AdoptIfReady();
    const long long at = native_derivative_ != nullptr
                             ? native_derivative_(v, &env_)
                             : Execute(program_.derivative, program_, v, env_);
    return at < 0 || Finish(program_.derivative, at);
  }
  // The native step of a fixed-step method (jit.h), once the phases are
  // compiled, or nullptr: before that, under --ibm-float (the states are
  // truncated at every evaluation, which the native step does not do), or
  // for a model the JIT made no step for. The step's DERIVATIVE, if one was
  // made for the run's values, then does the evaluations at the accepted
  // points too (the same bits; faster).
  NativeStepFn NativeStepFor(const Tableau& tableau) {
    if (native_ == nullptr || truncate_states_) return nullptr;
    NativeStepFn step = native_->StepFor(tableau, slots_.data());
    if (NativeFn derivative = native_->StepDerivative(tableau)) native_derivative_ = derivative;
    return step;
  }
  // Runs a native step from TIME t over h (see NativeStepFn); false if the
  // model faulted.
  bool RunNativeStep(NativeStepFn step, double t, double h, double lo, double hi, double* y0, double* k) {
    const long long at = step(slots_.data(), &env_, t, h, lo, hi, y0, k, &evaluations_);
    return at < 0 || Finish(program_.derivative, at);
  }
  // Runs one phase's code; false if it faulted.
  bool Run(const Code& code);

  long long evaluations() const { return evaluations_; }
  // Counts evaluations made elsewhere (a lane step's stages).
  void CountEvaluations(long long n) { evaluations_ += n; }
  LaneHook* lanes() const { return lanes_; }
  // Whether a lane step may stand for this state's steps: not under
  // --ibm-float or --float32 (the states are rounded at every evaluation).
  bool lanes_allowed() const { return lanes_ != nullptr && !truncate_states_; }

  // --ibm-float (Program::hex_float) or --float32 (Program::float32; IEEE
  // single rounding instead): truncates the REAL data values now set
  // (CONST, PARAM, INCON, --set) to S/360 short floats and, if
  // `single_precision_states`, makes every evaluation truncate the states
  // first, so what the integrator stores is a REAL*4. RKSDP, "Runge-Kutta
  // double precision", keeps its states in double. TIME and DELT stay double.
  void BeginHexFloatRun(bool single_precision_states);
  // The native code of the phases, once compiled; nullptr before.
  const NativeCode* native() const { return native_.get(); }
  // The evaluation from which native code ran: 0 for Tier::Jit, -1 if none.
  long long native_from() const { return native_from_; }
  // Whether a background compile was started and its code not switched to
  // (still compiling, or ready after the last accepted point).
  bool compiling() const { return background_ != nullptr; }
  // Waits for a background compile and switches to its code at once.
  void WaitForNativeCode();

  // Messages blocks raised since the last call (AFGEN out of range, ...).
  std::vector<stdlib::BlockEvent>& block_events() { return block_events_; }
  // The CALL DEBUG dumps made and not printed yet (runtime/run/debug_dump.h).
  std::vector<stdlib::DebugSnapshot>& debug_dumps() { return debug_dumps_; }

  // The first fault of the run: a GO TO loop that did not end, a subscript
  // out of range, IMPL's iteration limit (`what` says which, with the value
  // at fault). `statement` indexes program().statements.
  struct Fault {
    bool active = false;
    std::uint32_t statement = 0;
    double time = 0.0;
    ExecFault what;
  };
  const Fault& fault() const { return fault_; }

 private:
  const Program& program_;
  std::vector<double> slots_;
  std::vector<stdlib::Table> tables_;
  std::vector<stdlib::BlockEvent> block_events_;
  std::vector<stdlib::DebugSnapshot> debug_dumps_;
  ExecEnv env_;
  ExecFault exec_fault_;
  long long evaluations_ = 0;
  bool truncate_states_ = false;
  double (*round_)(double) = nullptr;  // --ibm-float or --float32 rounding
  Fault fault_;
  std::shared_ptr<NativeCode> native_;
  LaneHook* lanes_ = nullptr;
  NativeFn native_derivative_ = nullptr;
  JitOptions jit_options_;
  long long compile_at_ = -1;  // the evaluation that starts the compile (Tier::Auto)
  long long native_from_ = -1;
  const Tableau* expected_step_ = nullptr;  // the method of the run ExpectRun announced
  // Declared last: destroyed first, so its thread ends before what it reads.
  std::unique_ptr<BackgroundCompile> background_;

  void CompileNative();
  void CompileBeforeTheRun(const Tableau* step);
  void StartBackgroundCompile();
  void AdoptIfReady();
  void Adopt(std::unique_ptr<NativeCode> native);
  void TruncateStates();
  bool Finish(const Code& code, long long at);
};

}  // namespace intgrl::runtime
