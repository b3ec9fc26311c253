// The integrator interface: what the run loop asks of a METHOD.
//
// The run loop (run.cpp) cuts a run into intervals between breakpoints: the
// points of the DELT grid that matter to the method, the output points, the
// time events (STEP, RAMP, IF (TIME.GT.T0), ...) and FINTIM. It asks the
// integrator for one step at a time inside such an interval; a step never
// passes the interval's end. Before every step the model has been evaluated
// at the step's start with KEEP = 1 (its derivatives are in the derivative
// slots); the integrator leaves the new state in the state slots, and the
// run loop evaluates it again with KEEP = 1. An integrator knows nothing of
// the AST, of output or of FINISH beyond the root functions it is handed.
//
// The methods (table in runtime/methods/method_table.cpp; integrators made in methods.cpp):
//   fixed step     RECT TRAPZ SIMP RKSFX RKSDP RK5 (rk.cpp, tableau.cpp), ADAMS (adams.cpp)
//   variable step  RKS (rks.cpp), MILNE (milne.cpp), RKDRIV (rkdriv.cpp)
//   stiff          STIFF (stiff.cpp), CVODE and CVODEADAMS (cvode.cpp)
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/methods/method_table.h"
#include "runtime/solve/memory_vars.h"
#include "runtime/eval/model_state.h"
#include "runtime/solve/stats.h"
#include "runtime/solve/step_control.h"
#include "runtime/solve/switches.h"

namespace intgrl::runtime {

// Where the model is evaluated inside one interval between breakpoints. A
// time event at an end of the interval is a discontinuity: evaluations at
// the interval's start are made just after the event and evaluations at its
// end just before it, so that no stage sees the other side of a STEP or of
// an IF (TIME.GT.T0). Away from events both bounds are infinite and the
// window changes no time at all.
struct EvalWindow {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double At(double t) const { return t < lo ? lo : (t > hi ? hi : t); }
};

// RELERR and ABSERR of every integrator, in state order.
struct Tolerances {
  std::vector<double> relerr;
  std::vector<double> abserr;
  double Of(std::uint32_t i, double y) const { return abserr[i] + relerr[i] * (y < 0 ? -y : y); }
};

// The model as a method steps it: evaluations through the switch tracker,
// and the slots an evaluation may change besides the derivatives (memory
// variables such as the thesis's friction sliders THS and XS, and the
// hidden slots of memory blocks), to be saved and restored.
class StepModel {
 public:
  StepModel(ModelState& model, const MemorySet& memory, SwitchTracker* switches)
      : model_(model), memory_(memory), switches_(switches) {}

  ModelState& model() { return model_; }
  std::uint32_t n() const { return model_.state_count(); }
  double* y() { return model_.states(); }
  double* f() { return model_.slots() + model_.state_count(); }

  // A stage evaluation (KEEP = 0) at time t; false if the model faulted.
  bool Eval(double t) {
    bool ok = model_.Evaluate(t, false);
    if (switches_ != nullptr) switches_->AfterEvaluation(model_.slots());
    return ok;
  }
  void SaveMemory(MemoryBuffer& b) const { b.Save(memory_, model_.slots()); }
  void RestoreMemory(const MemoryBuffer& b) { b.Restore(memory_, model_.slots()); }
  SwitchTracker* switches() { return switches_; }

 private:
  ModelState& model_;
  const MemorySet& memory_;
  SwitchTracker* switches_;
};

// What one step may do.
struct StepRequest {
  double t = 0.0;        // the step's start; the model is evaluated there
  double t_end = 0.0;    // the breakpoint the step must not pass
  double h_fixed = 0.0;  // fixed-step methods: the step (DELT, or shorter up to an event)
  EvalWindow window;
  // A step made in a lane group (ModelState::lanes) may make the KEEP = 1
  // evaluation at its end, DYNAMIC first (lane.keep_at; NaN: not asked),
  // and further steps after it (lane.further); StepResult::lane says what
  // it did.
  LaneHook::Ask lane;
};

struct StepResult {
  enum class Status {
    Ok,            // a step was taken: t is the new time, the state in the state slots
    Fault,         // the model faulted (a GO TO loop); see ModelState::fault()
    DelminReached, // the step would have to fall below DELMIN
    Root,          // CVODE found a FINISH crossing at t; the state is there
    Failed,        // the method failed otherwise; see message
  };
  StepResult() = default;
  StepResult(Status s, double time, double step) : status(s), t(time), h(step) {}

  Status status = Status::Ok;
  double t = 0.0;
  double h = 0.0;          // the last step tried (for messages)
  double stiffness = 0.0;  // DelminReached: rho*DELMIN of the failing step, 0 if unknown
  int root = -1;           // Root: the FINISH condition found
  std::string message;
  // What a lane group made of the step (LaneHook::Done: the evaluation
  // StepRequest::lane.keep_at asked for, its flags, the group's scan, the
  // steps made; t is the last one's end). A step made alone leaves it at
  // one step, nothing kept.
  LaneHook::Done lane;
};

// The FINISH conditions as root functions g_i(t, y) = variable - limit, with
// the direction in which each one crosses zero (csmp-language.md 5.2).
class RootFunctions {
 public:
  virtual ~RootFunctions() = default;
  virtual int count() const = 0;
  // +1: the root is where g_i rises through zero; -1: where it falls.
  virtual int direction(int i) const = 0;
  // g_i from the slots of an evaluation.
  virtual void Values(const double* slots, double* g) const = 0;
};

// What a method is given once per run.
struct IntegratorSetup {
  std::uint32_t n = 0;
  double delt = 0.0;         // the fixed step; the first step of a variable-step method
  bool delt_given = false;   // DELT came from the listing or --set
  double output_interval = 0.0;  // min(PRDEL, OUTDEL)
  double delmin = 0.0;
  double delmax = 0.0;
  Tolerances tolerances;
  const StepControl* control = &DefaultStepControl();
  const RootFunctions* roots = nullptr;  // FINISH, for methods that find roots themselves
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Called at the start of a run and after every discontinuity (a time
  // event, a state reset by a block); `input_change` is set when the only
  // discontinuity is that DYNAMIC's held values changed. The model has just
  // been evaluated at t with KEEP = 1.
  virtual void Start(StepModel& model, double t, bool input_change) = 0;
  // One step from request.t toward request.t_end.
  virtual StepResult Step(StepModel& model, const StepRequest& request) = 0;
  // Whether the method chooses its own steps (RKS, MILNE, STIFF, CVODE).
  virtual bool variable_step() const { return false; }
  // Whether Start() must be called when DYNAMIC's held values change (the
  // method keeps history that would straddle the jump: CVODE).
  virtual bool restarts_on_input_change() const { return false; }
  // Whether the method locates FINISH crossings itself (CVODE's rootfinding).
  virtual bool finds_roots() const { return false; }
  // Implicit methods evaluate at trial states: their evaluations see the
  // memory variables of the last accepted point (see docs/methods.md).
  virtual bool commits_memory() const { return false; }
  virtual IntegratorStats stats() const { return stats_; }

 protected:
  IntegratorStats stats_;
};

std::unique_ptr<Integrator> MakeIntegrator(const MethodInfo& method, const IntegratorSetup& setup);

}  // namespace intgrl::runtime
