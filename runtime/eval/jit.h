// The JIT tier of the evaluator: the optimized stream of each phase
// (Code::run) compiled by LLVM ORC into one native function over the same
// slot array, and the step of a fixed-step Runge-Kutta method compiled
// around the native DERIVATIVE (jit_step.cpp).
//
// The native code is the interpreter's instructions in the interpreter's
// order, in IR without fast-math flags, compiled with FP contraction off, so
// it gives the interpreter's bits; intrinsics and blocks are called through
// the same C++ functions the interpreter calls. A phase with an instruction
// the code generator does not know (a newer opcode) is left to the
// interpreter: NativeCode::For returns nullptr for it. Built only with
// LLVM (CMake option INTGRL_JIT); without it JitAvailable() is false and
// NativeCode::Compile compiles nothing.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "runtime/eval/eval.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

// Which evaluator runs a model's code.
enum class Tier {
  Auto,    // interpret; compile natively once a run has made kJitAfterEvaluations evaluations
  Jit,     // compile natively before the first run
  Interp,  // interpret only
};

// Parses "auto", "jit", "interp"; false for anything else.
bool ParseTier(const std::string& text, Tier& tier);
const char* TierName(Tier tier);

// Tier::Auto's threshold. Compiling Appendix B's phases takes about 16-19
// ms of CPU and its RK5 step about 12 ms more (LLVM's pipeline and code
// generation, docs/performance.md); the interpreter spends that on about
// 300,000 evaluations (50,000 RK5 steps of about 460 ns), so Auto pays at
// most about twice the better of the two choices (the ski-rental bound)
// and nothing for a run shorter than that.
constexpr long long kJitAfterEvaluations = 300'000;

// A native phase: the same contract as Execute (eval.h).
using NativeFn = long long (*)(double* v, const ExecEnv* env);

struct Tableau;

// One step of a fixed-step Runge-Kutta method, natively: what
// ExplicitRungeKutta::Advance does from (t, y) over h with the stage times
// clamped to [lo, hi] (EvalWindow), calling the native DERIVATIVE. y0 and k
// get the start state and the stage derivatives (k[i*n + q]), as the C++
// stepper leaves them; *evaluations counts the stage evaluations. Returns
// -1, or what DERIVATIVE returned when it faulted.
using NativeStepFn = long long (*)(double* v, const ExecEnv* env, double t, double h, double lo, double hi,
                                   double* y0, double* k, long long* evaluations);

// Up to this many states the native step is straight-line code, a line per
// state and stage term; beyond, a loop over the states per stage (the same
// operations per state), so that its size does not grow with the model.
constexpr std::uint32_t kStraightLineStepStates = 64;

// W fixed steps of one method at once, one run per SIMD lane (lane_step.cpp,
// lane_codegen.cpp). The slots are lane-interleaved: slot s of lane l is
// vs[s*W + l], for the slots LaneStep::slots lists (the others are not
// touched); t, h, lo and hi hold W values, a lane's step start, step and
// evaluation window. Each lane's arithmetic is its scalar step's, operation
// for operation, but for the vector math (vector_math.h): a lane gives the
// same bits for any W and lane position, and the scalar run's bits where
// the run does not depend on SLEEF's functions. It cannot fault:
// code that can (GO TO loops, arrays, blocks) has no lane step.
using LaneStepFn = void (*)(double* vs, const double* t, const double* h, const double* lo, const double* hi);
// What the run loop does at the breakpoint a lane's step ends at, for W
// lanes at once on the same interleaved slots: TIME = t (W values), KEEP =
// 1, DYNAMIC, DERIVATIVE (lane_step.cpp). The same arithmetic as the scalar
// phases but for DERIVATIVE's vector math; DYNAMIC calls the scalar
// functions (lane_codegen.h).
using LaneKeepFn = void (*)(double* vs, const double* t);

// The lane step of one method and width, or why there is none.
struct LaneStep {
  LaneStepFn fn = nullptr;
  int width = 0;
  // The slots whose values the step needs, ascending: what a lane group
  // copies into the interleaved array before the step (a slot DERIVATIVE
  // writes before it reads it in every lane is not copied in: the step
  // never reads what the array held); and those the step writes, what the
  // group copies back after it.
  std::vector<std::uint32_t> slots;
  std::vector<std::uint32_t> written;
  std::string why_not;  // fn == nullptr: "DERIVATIVE has a GO TO loop", ...
  // Of `slots`, those that may change within a run: the states, the
  // derivatives, the system variables and what DYNAMIC or DERIVATIVE
  // writes. The others (PARAM and CONST values, constants, what INITIAL
  // sets) keep their values from a run's first step to its last, so a lane
  // group copies them in at a lane's first step of each run only
  // (LaneHook::RunStarts).
  std::vector<std::uint32_t> varying;
  // The breakpoint evaluation (null: DYNAMIC has no vector form, and the
  // lanes make it alone), and what the step and it together write.
  LaneKeepFn keep = nullptr;
  std::vector<std::uint32_t> keep_written;
};

struct JitOptions {
  // Opcodes to treat as unknown, so that tests can exercise the fallback.
  std::vector<Op> refuse;
  // Load compiled objects from, and store them in, the code cache of the
  // environment (code_cache.h: $XDG_CACHE_HOME/intgrl unless
  // INTGRL_NO_CACHE). Off unless asked for: the public RunOptions asks.
  bool code_cache = false;
  // Tier::Auto, for tests: at the first accepted point after this many
  // evaluations, wait for the background compile instead of going on
  // interpreting, so that the switch falls where the test wants it.
  long long wait_for_background_at = -1;
  // Compile INITIAL, the initial conditions and TERMINAL too. They run once
  // a run, so interpreting them costs microseconds where compiling them cost
  // a sixth of a compiling run of Appendix B (22 M of 137 M instructions);
  // tests turn it on to prove their native code against the interpreter.
  bool once_a_run_phases = false;
  // Called once the phases' object has been looked up in the code cache
  // (true: found, so no LLVM compile follows), before anything is compiled.
  // Tier::Auto's background compile waits for it: a hit is loaded at once
  // instead of being interpreted meanwhile.
  std::function<void(bool found)> on_cache_lookup;
  // The fixed-step method whose native step the run will want: compiled on
  // a second thread while the phases compile (StepFor then finds it).
  const Tableau* step = nullptr;
};

// The native functions of one program's phases and the JIT that owns them:
// an interface, whose implementation is the LLVM side (jit.cpp), linked
// into the program or loaded as the module intgrl_jit.so at the first
// Compile (native_code.cpp, jit_entry.h), so that a process that never
// compiles never maps LLVM.
class NativeCode {
 public:
  // Compiles every phase of `program` it can. Never fails: a phase that
  // cannot be compiled is interpreted (see fallbacks()); without the JIT
  // (INTGRL_JIT=OFF, or the module cannot be loaded) every phase is, and
  // fallbacks() says why.
  static std::unique_ptr<NativeCode> Compile(const Program& program, const JitOptions& options = {});
  virtual ~NativeCode() = default;
  NativeCode(const NativeCode&) = delete;
  NativeCode& operator=(const NativeCode&) = delete;

  // The native function of `code`, one of the program's phases, or nullptr
  // if it is interpreted.
  virtual NativeFn For(const Code& code) const = 0;

  // The native step of the fixed-step method `tableau`, compiled at the
  // first call, or nullptr (no native DERIVATIVE, or too many states).
  // `slots`, the run's slot array after INITIAL (or nullptr), gives the
  // values of the run constants the step's DERIVATIVE is made for
  // (fixed_constants.h's RunConstantSlots); it is read during the call only.
  virtual NativeStepFn StepFor(const Tableau& tableau, const double* slots) = 0;
  // The DERIVATIVE the native step of `tableau` calls where it is not the
  // phases' own (For(program.derivative)): one made for the run constants'
  // values of the run that asked for the step first, which checks them at
  // each call. nullptr if the step calls the phases' own, or there is none.
  virtual NativeFn StepDerivative(const Tableau& tableau) = 0;

  // The lane step of `tableau` for `width` lanes, compiled at the first
  // call. Safe to call from several threads (as StepFor is).
  virtual const LaneStep& LaneStepFor(const Tableau& tableau, int width) = 0;

  virtual int native_phases() const = 0;
  // The fixed-step methods whose step has been compiled, by name.
  virtual std::vector<std::string> native_steps() const = 0;
  // Why each interpreted phase is: "DERIVATIVE: opcode Xyz", or LLVM's error.
  const std::vector<std::string>& fallbacks() const { return fallbacks_; }
  // Compiling and loading together: LLVM's work, or the cache's.
  double compile_seconds() const { return compile_seconds_; }
  // The objects (the phases' module, each native step) loaded from the code
  // cache and compiled; the cache's directory, "" if it was not used.
  int objects_loaded() const { return objects_loaded_; }
  int objects_compiled() const { return objects_compiled_; }
  const std::string& cache_directory() const { return cache_directory_; }
  // The run values the DERIVATIVE of a native step was made for (StepDerivative),
  // as "NC = 10, NM1 = 9"; "" if no step has one.
  const std::string& step_made_for() const { return step_made_for_; }

 protected:
  NativeCode() = default;
  std::vector<std::string> fallbacks_;
  double compile_seconds_ = 0.0;
  int objects_loaded_ = 0;
  int objects_compiled_ = 0;
  std::string cache_directory_;
  std::string step_made_for_;
};

// Whether this process has the JIT tier: linked in, or the module
// intgrl_jit.so loaded (the first call loads it).
bool JitAvailable();
// Why not, when JitAvailable() is false: "this build has no JIT
// (INTGRL_JIT=OFF)", or the paths tried to load the module and why each
// failed.
const std::string& JitUnavailableReason();

}  // namespace intgrl::runtime
