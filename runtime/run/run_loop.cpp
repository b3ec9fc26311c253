// The step loop of one run: breakpoints, events, accepted points, FINISH.
//
// TIME at a point of the DELT grid is always n*DELT (never accumulated), and
// a fixed-step method is handed exactly DELT for a step between two grid
// points, so a fixed-step run without events is the same, bit for bit, as a
// plain `for n: t = n*DELT` loop. Nothing here allocates once the loop runs.
#include "runtime/run/run_loop.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "runtime/compile/time_events.h"
#include "runtime/eval/fault_check.h"
#include "runtime/common/fp_flags.h"
#include "runtime/common/number_format.h"
#include "runtime/solve/next_event.h"
#include "runtime/solve/rk.h"

namespace intgrl::runtime {

void ReportBlockEvents(ModelState& model, lang::DiagnosticSink& diags) {
  for (const stdlib::BlockEvent& e : model.block_events()) {
    // CSMP messages 116 and 117: below and above the table's range.
    ReportAtStatement(diags, e.above ? lang::DiagCode::TableAboveRange : lang::DiagCode::TableRange,
                      model.program().statements[e.statement], e.message);
  }
  model.block_events().clear();
}

void ReportFault(const ModelState& model, int run, lang::DiagnosticSink& diags) {
  const ModelState::Fault& f = model.fault();
  if (!f.active) return;  // the failure was a fault FaultCheck reported
  const StatementInfo& s = model.program().statements[f.statement];
  std::string where = fmt::format("at {} = {} in run {}; the run stops",
                                  model.program().system_name(SystemSlot::Time), FormatRoundTrip(f.time), run);
  switch (f.what.kind) {
    case ExecFault::Kind::Subscript:
      ReportAtStatement(diags, lang::DiagCode::SubscriptRange, s,
                        fmt::format("subscript {} is outside its array, in {}, {}",
                                    FormatRoundTrip(f.what.value), s.text, where));
      return;
    case ExecFault::Kind::ImplIterations:
      // CSMP message 109: EXCEEDED MAXIMUM ITERATIONS ON IMPLICIT LOOP.
      ReportAtStatement(diags, lang::DiagCode::ImplIterations, s,
                        fmt::format("exceeded maximum iterations on implicit loop: IMPL did not converge "
                                    "in {} iterations (last |Y-FOFY| = {}), {}",
                                    kImplMaxIterations, FormatRoundTrip(f.what.value), where));
      return;
    case ExecFault::Kind::Stop:
      // FORTRAN's STOP in a subprogram: s.text is STOP or STOP 'message'.
      ReportAtStatement(diags, lang::DiagCode::FortranStop, s, fmt::format("{} at {} = {} in run {}: the run ends here", s.text,
                                                model.program().system_name(SystemSlot::Time),
                                                FormatRoundTrip(f.time), run));
      return;
    case ExecFault::Kind::None:
    case ExecFault::Kind::GotoLoop: break;
  }
  ReportAtStatement(diags, lang::DiagCode::EndlessLoop, s,
                    fmt::format("a GO TO loop ran {} times without ending, {}", kMaxBackwardJumps, where));
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoEvent = std::numeric_limits<double>::quiet_NaN();
// A FINISH stop this close to the last output row (in units of the crossing
// search's tolerance) is taken to be at that row.
constexpr double kSameRowTolerance = 8.0;

// The slots DYNAMIC writes: when their values change at a breakpoint, a
// method with history (CVODE) starts again.
std::vector<std::uint32_t> StepStartWrites(const Program& p) {
  std::vector<std::uint32_t> out;
  std::vector<bool> seen(p.slot_count, false);
  for (const Instr& in : p.step_start.instrs) {
    std::uint32_t first = 0, end = 0;
    WrittenSlots(in, first, end);
    for (std::uint32_t s = first; s < end && s < p.slot_count; ++s) {
      if (seen[s] || !p.named(s)) continue;
      seen[s] = true;
      out.push_back(s);
    }
  }
  return out;
}

// Whether the time events read only slots that keep their values through a
// run (none that DYNAMIC or DERIVATIVE writes), so that the next event from
// any time can be known before the run gets there.
bool EventsFixedWithinRun(const Program& p) {
  std::vector<char> read(p.slot_count, 0);
  for (std::uint32_t s : p.event_slots) {
    if (s < p.slot_count) read[s] = 1;
  }
  for (const Code* code : {&p.step_start, &p.derivative}) {
    for (const std::vector<Instr>* stream : {&code->instrs, &code->run}) {
      for (const Instr& in : *stream) {
        std::uint32_t first = 0, end = 0;
        WrittenSlots(in, first, end);
        for (std::uint32_t s = first; s < end && s < p.slot_count; ++s) {
          if (read[s]) return false;
        }
      }
    }
  }
  return true;
}

// Whether a block may set a state itself (MODINT's reset).
bool BlocksSetStates(const Program& p) {
  for (const Instr& in : p.derivative.instrs) {
    if (in.op == Op::Block && in.b < p.state_count) return true;
  }
  return false;
}

// The outputs of the switching blocks, whose output is piecewise constant
// and changes only at KEEP = 1 evaluations: a change there is a jump in the
// model, after which a method with history starts again.
std::vector<std::uint32_t> SwitchingBlockOutputs(const Program& p) {
  std::vector<stdlib::BlockFn> switching;
  for (const stdlib::Block& b : stdlib::AllBlocks()) {
    if (b.output == stdlib::BlockOutput::Switching) switching.push_back(b.fn);
  }
  std::vector<std::uint32_t> out;
  for (const Code* code : {&p.step_start, &p.derivative}) {
    for (const Instr& in : code->instrs) {
      if (in.op != Op::Block || in.d >= p.slot_count) continue;
      if (std::find(switching.begin(), switching.end(), p.blocks[in.aux]) != switching.end()) {
        out.push_back(in.d);
      }
    }
  }
  return out;
}

class Loop final : public LaneHook::Rows {
 public:
  Loop(ModelState& model, const RunSetup& setup, const RunHeader& header, Observer& observer,
       lang::DiagnosticSink& diags, RunStats& stats);
  bool Run();
  IntegratorStats method_stats() const { return integrator_->stats(); }
  // Why Run() returned false early without a fault: a limit or SIGINT.
  RunStatus stop_reason() const { return stop_reason_; }
  RunEnd End() const;

 private:
  double TickTime(long long n) const {
    return static_cast<double>(time_base_.base_ticks + n) * delt_ + time_base_.offset;
  }
  double Tolerance(double t) const {
    return control_.event_merge_tolerance * std::max(1.0, std::fabs(t));
  }
  bool PrintTick(long long n) const { return n % header_.timer.print_every == 0 || n == last_tick_; }
  bool SaveTick(long long n) const { return n % header_.timer.save_every == 0 || n == last_tick_; }
  // The first grid point after the last one reached that matters to the
  // method: every one but for a variable-step method (no division then).
  long long NextTick() const {
    return std::min(stride_ == 1 ? tick_ + 1 : (tick_ / stride_ + 1) * stride_, last_tick_);
  }
  // An event at t itself (within the merge tolerance), or NaN.
  double EventAt(double t) const;

  void BeginKeep();
  void EndKeep();
  bool Evaluate(double t, bool after_dynamic);
  void WatchFlags();
  bool Breakpoint(double t, double event_time);
  bool KeptBreakpoint(double t, const StepResult& r);
  bool AfterEvent();
  bool EvaluateAfterOutput();
  void NoteInputChange(bool watch_inputs);
  // Where the next step ends.
  struct Target {
    long long tick = 0;         // the next grid point that matters
    double time = 0.0;          // the step's end: that point, or an event before it
    bool is_tick = true;        // time is the grid point
    double event_time = kNoEvent;  // the event at time, if any
  };
  // Inline: the plain steps ask before every step (RunPlainSteps).
  [[gnu::always_inline]] Target NextTarget() { return TargetAt(NextTick(), t_); }
  // The end of a step from `from` towards grid point `tick`.
  [[gnu::always_inline]] Target TargetAt(long long tick, double from);
  void AskLanes(const Target& g, StepRequest& request);
  std::size_t FurtherLaneSteps(const Target& g);
  std::uint8_t RowAt(long long tick) const { return (PrintTick(tick) ? 1 : 0) | (SaveTick(tick) ? 2 : 0); }
  void Row(std::size_t k) override;
  StepRequest RequestFor(const Target& g) const;
  bool Accept(const StepResult& r, const Target& g);
  bool FinishInStep();
  bool TakeStep();
  bool PlainBreakpoint(double t);
  bool RunPlainSteps();
  bool WithinBudget();
  bool ReportNoProgress(const StepResult& r);
  void SaveForFinish();
  double Interpolate(std::uint32_t i, double s, double h) const;
  void SetInterpolated(double t);
  double LocateCrossing(int condition);
  // `evaluate`: the model is evaluated at t first (false: the slots hold that evaluation).
  bool StopAt(double t, int condition, bool interpolate, bool evaluate = true);
  bool Fail(const StepResult& r);
  bool ReportChattering(int which, int count, bool in_window, double h);

  ModelState& model_;
  const Program& program_;
  const RunSetup& setup_;
  const StepControl& control_;
  const RunHeader& header_;
  Observer& observer_;
  lang::DiagnosticSink& diags_;
  RunStats& stats_;
  MemorySet memory_;
  FaultCheck& faults_;
  bool first_point_ = true;  // the next KEEP = 1 evaluation is the run's first
  SwitchTracker switches_;
  std::unique_ptr<Integrator> integrator_;
  // The integrator when it is an explicit Runge-Kutta stepper, whose steps
  // between output points RunPlainSteps() makes; nullptr otherwise.
  ExplicitRungeKutta* plain_;
  StepModel step_model_;
  FinishSet* finish_;
  std::vector<std::uint32_t> step_start_writes_;
  std::vector<double> held_;           // DYNAMIC's values before a breakpoint
  std::vector<double> states_before_;  // the states before a KEEP = 1 evaluation
  bool blocks_set_states_;
  std::vector<std::uint32_t> switching_outputs_;
  std::vector<double> switching_before_;
  // The phases run at a breakpoint after the first, and the slots the fault
  // scan looks at after them.
  std::array<const Code*, 2> breakpoint_phases_;
  const FaultCheck::Scan& breakpoint_scan_;
  // A lane group may make the breakpoint evaluation at a step's end (a grid
  // point without an event) with the step: the run's steps go to one, and
  // the breakpoint has no work but DYNAMIC, the evaluation and the scan (no
  // block may reset a state or switch, no method history to restart).
  bool lanes_keep_ = false;
  // ... and the plain steps after it (LaneHook::Ask::further: no FINISH, no
  // event that a step could move, no FIXED variable to check at each
  // point), past output rows too unless CSMP III evaluates after each row,
  // with the ends of the call's steps and their rows kept here ...
  bool lanes_further_ = false;
  bool lanes_rows_ = false;
  std::array<double, 65> ends_{};
  std::array<std::uint8_t, 65> rows_{};  // bit 0: a PRINT row, bit 1: a SAVE row
  long long evaluations_per_step_ = 0;
  // ... with what the fault scan looks at (empty: FIXED variables, which
  // only the run's own scan checks) ...
  std::span<const std::pair<std::uint32_t, std::uint32_t>> lane_scan_;
  // ... and whether the slots are as the group's last step left them.
  bool lane_slots_current_ = false;
  // FINISH: all slots at the last accepted point, and the states and
  // derivatives at the current one while a crossing is located.
  std::vector<double> previous_;
  std::vector<double> end_;
  std::vector<char> met_;
  double previous_t_ = 0.0;
  EvalWindow step_window_;
  NextEventCache next_event_;

  double delt_ = 0.0;
  TimeBase time_base_;
  long long last_tick_ = 0;
  long long stride_ = 1;
  long long tick_ = 0;   // the last grid point reached
  double t_ = 0.0;
  bool at_tick_ = true;  // t_ is the grid point tick_
  double window_lo_ = -kInf;
  double after_event_ = 0.0;  // where the next step's first evaluation is (t_, or just after an event)
  bool input_changed_ = false;
  bool state_reset_ = false;  // a block made a jump at the last accepted point
  bool stopped_ = false;  // a FINISH condition ended the run
  double last_row_t_ = kNoEvent;  // the time of the last output row (NaN: none yet)
  RunStatus stop_reason_ = RunStatus::Ok;
};

Loop::Loop(ModelState& model, const RunSetup& setup, const RunHeader& header, Observer& observer,
           lang::DiagnosticSink& diags, RunStats& stats)
    : model_(model),
      program_(model.program()),
      setup_(setup),
      control_(*setup.integrator.control),
      header_(header),
      observer_(observer),
      diags_(diags),
      stats_(stats),
      memory_(FindMemorySet(model.program())),
      faults_(*setup.faults),
      switches_(model.program(), control_),
      integrator_(MakeIntegrator(*setup.method, setup.integrator)),
      plain_(setup.method->variable_step ? nullptr : dynamic_cast<ExplicitRungeKutta*>(integrator_.get())),
      step_model_(model, memory_,
                  setup.method->variable_step && !switches_.empty() ? &switches_ : nullptr),
      finish_(setup.finish != nullptr && !setup.finish->empty() ? setup.finish : nullptr),
      step_start_writes_(StepStartWrites(model.program())),
      held_(step_start_writes_.size()),
      states_before_(model.state_count()),
      blocks_set_states_(BlocksSetStates(model.program())),
      switching_outputs_(SwitchingBlockOutputs(model.program())),
      switching_before_(switching_outputs_.size()),
      breakpoint_phases_{&model.program().step_start, &model.program().derivative},
      breakpoint_scan_(faults_.SlotsAfter(breakpoint_phases_)),
      next_event_(model.program()) {
  const RunTimer& plan = header.timer;
  delt_ = plan.values.delt;
  time_base_ = setup.time_base;
  last_tick_ = plan.steps;
  if (setup.method->variable_step && !StepStartVaries(program_)) {
    stride_ = std::max(1LL, std::min(plan.print_every, plan.save_every));
  }
  if (finish_ != nullptr) {
    previous_.resize(program_.slot_count);
    end_.resize(2 * static_cast<std::size_t>(model.state_count()));
    met_.resize(static_cast<std::size_t>(finish_->count()));
  }
  lanes_keep_ = model.lanes_allowed() && plain_ != nullptr && step_model_.switches() == nullptr &&
                !blocks_set_states_ && switching_outputs_.empty() && !integrator_->restarts_on_input_change();
  if (lanes_keep_ && breakpoint_scan_.fixed.empty()) lane_scan_ = breakpoint_scan_.runs;
  lanes_further_ = !lane_scan_.empty() && finish_ == nullptr && setup.method->tableau != nullptr &&
                   EventsFixedWithinRun(program_);
  if (lanes_further_) evaluations_per_step_ = setup.method->tableau->stages();
  lanes_rows_ = lanes_further_ && !setup.output_evaluation;
}

double Loop::EventAt(double t) const {
  return EventTimeAt(program_, model_.slots(), t, control_.event_merge_tolerance);
}

// Before and after the KEEP = 1 work at an accepted point (DYNAMIC, the
// evaluation): notes a jump made by a block, a state reset (MODINT) or a
// switching block's new output.
void Loop::BeginKeep() {
  WatchFlags();
  if (blocks_set_states_) std::copy(model_.states(), model_.states() + model_.state_count(), states_before_.begin());
  for (std::size_t i = 0; i < switching_outputs_.size(); ++i) {
    switching_before_[i] = model_.slots()[switching_outputs_[i]];
  }
}

void Loop::EndKeep() {
  if (blocks_set_states_) {
    for (std::uint32_t i = 0; i < model_.state_count(); ++i) {
      state_reset_ = state_reset_ || model_.states()[i] != states_before_[i];
    }
  }
  for (std::size_t i = 0; i < switching_outputs_.size(); ++i) {
    state_reset_ = state_reset_ || switching_before_[i] != model_.slots()[switching_outputs_[i]];
  }
}

// Clears the IEEE flags before the KEEP = 1 work of an accepted point, so
// that the fault check after it sees only what the model raised there
// (fault_check.h). Not before the first point: its check covers INITIAL,
// before which the run cleared them.
void Loop::WatchFlags() {
  if (!first_point_) fp_flags::Clear();
}

// The KEEP = 1 evaluation at an accepted point, and the scan for run-time
// faults after it (fault_check.h): at a breakpoint the values DYNAMIC set
// are checked too, at the first point also those of INITIAL.
bool Loop::Evaluate(double t, bool after_dynamic) {
  bool ok = model_.Evaluate(t, true);
  if (step_model_.switches() != nullptr) switches_.AfterEvaluation(model_.slots());
  if (!ok) return false;
  const Code* phases[4];  // no allocation per step
  std::size_t n = 0;
  if (first_point_) {
    phases[n++] = &program_.initial;
    phases[n++] = &program_.ic;
  }
  if (after_dynamic) phases[n++] = &program_.step_start;
  phases[n++] = &program_.derivative;
  first_point_ = false;
  return faults_.Check(model_, std::span<const Code* const>(phases, n), t, header_.run_number, diags_);
}

// A breakpoint at t, a grid point or the event at event_time: DYNAMIC runs,
// then the KEEP = 1 evaluation, at t itself: that is the row printed at t
// and the point FINISH is tested at. When the event is a switch at t, the
// step that starts there needs the model just after it: AfterEvent() does
// that evaluation once the row is out.
bool Loop::Breakpoint(double t, double event_time) {
  after_event_ = std::isnan(event_time) ? t : std::max(t, std::nextafter(event_time, kInf));
  const bool watch_inputs = integrator_->restarts_on_input_change() && !held_.empty();
  if (watch_inputs) {
    for (std::size_t i = 0; i < held_.size(); ++i) held_[i] = model_.slots()[step_start_writes_[i]];
  }
  model_.system(SystemSlot::Time) = t;
  model_.system(SystemSlot::Keep) = 1.0;
  BeginKeep();
  if (!model_.Run(program_.step_start) || !Evaluate(t, true)) return false;
  EndKeep();
  if (after_event_ == t) {
    window_lo_ = -kInf;
    NoteInputChange(watch_inputs);
  }
  return true;
}

// Breakpoint() at a grid point without an event, whose DYNAMIC and KEEP = 1
// evaluation the lane group made with the step (StepResult::lane.kept;
// lanes_keep_ says that there is nothing else to do there): the fault scan
// after them. The IEEE flags are the thread's, which the lanes share, so `flags` (raised
// in some lane of the group) raises them: the scan then replays this lane's
// phases, which reports a fault only where this lane's values make one.
// When the group's own scan of the lanes found nothing (r.lane.scanned),
// neither would this one.
bool Loop::KeptBreakpoint(double t, const StepResult& r) {
  after_event_ = t;
  window_lo_ = -kInf;
  fp_flags::Clear();
  if (r.lane.scanned) return true;
  if (r.lane.flags) fp_flags::RaiseInvalid();
  return faults_.Check(model_, breakpoint_phases_, breakpoint_scan_, t, header_.run_number, diags_);
}

// DYNAMIC and the derivatives just after the event at the last breakpoint
// (TIME the next double up, KEEP = 0: memory blocks decided at the KEEP = 1
// evaluation at the event); the stages of the next step stay on that side.
bool Loop::AfterEvent() {
  if (at_tick_ && tick_ == last_tick_) return true;
  if (after_event_ == t_) return EvaluateAfterOutput();
  const bool watch_inputs = integrator_->restarts_on_input_change() && !held_.empty();
  model_.system(SystemSlot::Time) = after_event_;
  model_.system(SystemSlot::Keep) = 0.0;
  lane_slots_current_ = false;
  if (!model_.Run(program_.step_start) || !model_.Evaluate(after_event_, false)) return false;
  window_lo_ = after_event_;
  NoteInputChange(watch_inputs);
  after_event_ = t_;
  return true;
}

// CSMP III evaluates DYNAMIC at every derivative evaluation and once more at
// each output time (csmp-language.md 2.2): the KEEP = 1 evaluation of an
// output row is not also the first stage of the next step, which evaluates
// again, with KEEP = 0 (RKSFX: 1 + 4 evaluations per step).
bool Loop::EvaluateAfterOutput() {
  if (!setup_.output_evaluation || !at_tick_ || !(PrintTick(tick_) || SaveTick(tick_))) return true;
  lane_slots_current_ = false;
  return model_.Evaluate(t_, false);
}

void Loop::NoteInputChange(bool watch_inputs) {
  if (!watch_inputs) return;
  for (std::size_t i = 0; i < held_.size(); ++i) {
    input_changed_ = input_changed_ || held_[i] != model_.slots()[step_start_writes_[i]];
  }
}

void Loop::SaveForFinish() {
  std::copy(model_.slots(), model_.slots() + program_.slot_count, previous_.begin());
  previous_t_ = t_;
}

// State i on the cubic Hermite interpolant of the last step, at s in [0, 1].
double Loop::Interpolate(std::uint32_t i, double s, double h) const {
  const std::uint32_t n = model_.state_count();
  const double y0 = previous_[i], f0 = previous_[n + i], y1 = end_[i], f1 = end_[n + i];
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  return h00 * y0 + h10 * h * f0 + h01 * y1 + h11 * h * f1;
}

// Puts back the slots of the last accepted point, with the states
// interpolated to t (in the step just taken).
void Loop::SetInterpolated(double t) {
  std::copy(previous_.begin(), previous_.end(), model_.slots());
  const double h = t_ - previous_t_;
  const double s = h > 0.0 ? (t - previous_t_) / h : 1.0;
  for (std::uint32_t i = 0; i < model_.state_count(); ++i) model_.states()[i] = Interpolate(i, s, h);
}

// When condition i is first met in the step just taken: a bracketed search
// (Illinois' regula falsi) on the step's interpolant, evaluating the model
// (KEEP = 0) at the interpolated states.
double Loop::LocateCrossing(int condition) {
  const int side = finish_->at(condition).side;
  auto met = [side](double g) { return g == 0.0 || (side > 0 && g < 0.0) || (side < 0 && g > 0.0); };
  auto g_at = [&](double t) {
    SetInterpolated(t);
    model_.Evaluate(step_window_.At(t), false);
    return finish_->Value(condition, model_.slots());
  };
  double a = previous_t_, b = t_;
  double ga = finish_->Value(condition, previous_.data());
  double gb = g_at(b);
  int last = 0;
  for (int k = 0; k < control_.finish_max_iterations; ++k) {
    if (b - a <= control_.finish_time_tolerance * std::max(1.0, std::fabs(b))) break;
    double c = gb != ga ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double gc = g_at(c);
    if (met(gc)) {
      b = c;
      gb = gc;
      if (last > 0) ga *= 0.5;
      last = 1;
    } else {
      a = c;
      ga = gc;
      if (last < 0) gb *= 0.5;
      last = -1;
    }
  }
  return b;
}

// Ends the run at t for FINISH condition i: the model at t (from the step's
// interpolant, or as the method left it), a last row, the message.
bool Loop::StopAt(double t, int condition, bool interpolate, bool evaluate) {
  const FinishCondition& c = finish_->at(condition);
  if (interpolate) SetInterpolated(t);
  t_ = t;  // where the run stopped, for a CONTINUE run after it
  model_.system(SystemSlot::Time) = t;
  model_.system(SystemSlot::Keep) = 1.0;
  WatchFlags();
  if (evaluate && (!model_.Run(program_.step_start) || !Evaluate(t, true))) {
    ReportFault(model_, header_.run_number, diags_);
    return false;
  }
  // A crossing located within rounding of the row just written (FINISH X=Y
  // with X reaching Y at an output time, found at 1.0000000000000009 after
  // the row at 1.0) makes no second row for the same printed time: CSMP,
  // which tests FINISH at the step points, would stop at that row.
  const bool same_row = !std::isnan(last_row_t_) &&
                        std::fabs(t - last_row_t_) <=
                            kSameRowTolerance * control_.finish_time_tolerance * std::max(1.0, std::fabs(t));
  if (!same_row) observer_.Sample(header_, t, model_.slots(), true, true);
  // A condition as written (FST's DVS > 2.) is met, and its 0/1 variable
  // would say nothing more.
  const std::string value = c.written ? "" : fmt::format(" ({} = {})", program_.slot_name(c.variable),
                                                           FormatRoundTrip(model_.slots()[c.variable]));
  diags_.report(lang::DiagCode::FinishHalt, c.span,
                fmt::format("SIMULATION HALTED FOR FINISH CONDITION {} at {} = {} in run {}{}", c.text,
                            header_.time_name(), FormatRoundTrip(t), header_.run_number, value));
  ++stats_.finish_stops;
  stopped_ = true;
  return true;
}

bool Loop::ReportChattering(int which, int count, bool in_window, double h) {
  const Program::Switch& sw = program_.switches[which];
  const StatementInfo& s = program_.statements[sw.statement];
  std::string target = SwitchTarget(s.text);
  std::string what = target.empty() ? "the condition of " + s.text : target + " (" + s.text + ")";
  std::string how =
      in_window ? fmt::format("changed in {} of the last {} steps, which together covered less "
                              "than {} of DELMAX",
                              count, control_.chatter_window, control_.chatter_span_fraction)
                : fmt::format("changed {} times within one step", count);
  ReportAtStatement(diags_, lang::DiagCode::Chattering, s,
                    fmt::format("chattering: the switch setting {} {} at {} = {} in run {} (step "
                                "{}); METHOD {} cannot get past it. A fixed-step method (e.g. METHOD "
                                "RKSFX) steps through a chattering switch",
                                what, how, header_.time_name(), FormatRoundTrip(t_), header_.run_number,
                                FormatRoundTrip(h), header_.method));
  return false;
}

bool Loop::Fail(const StepResult& r) {
  if (r.status == StepResult::Status::Fault) {
    ReportFault(model_, header_.run_number, diags_);
    return false;
  }
  int count = 0;
  int which = step_model_.switches() != nullptr ? switches_.Busiest(count) : -1;
  if (which >= 0 && count >= control_.chatter_switches_per_step) {
    return ReportChattering(which, count, false, r.h);
  }
  if (r.status == StepResult::Status::DelminReached) {
    std::string message = fmt::format(
        "VARIABLE STEP DELT LESS THAN DELMIN. SIMULATION HALT. METHOD {} needed a step below "
        "{} = {} at {} = {} in run {}",
        header_.method, lang::NameOf(header_.system_names, lang::SystemName::Delmin),
        FormatRoundTrip(setup_.integrator.delmin), header_.time_name(), FormatRoundTrip(r.t),
        header_.run_number);
    if (r.stiffness > control_.stiff_suggestion_h_rho) {
      message += fmt::format(
          ". The problem looks stiff (the spectral radius of its Jacobian times DELMIN is {}); "
          "METHOD STIFF or METHOD CVODE integrate stiff problems",
          std::isfinite(r.stiffness) ? fmt::format("{:.3g}", r.stiffness) : "beyond any bound");
    }
    diags_.report(lang::DiagCode::DelminReached, setup_.method_span, message);
    return false;
  }
  diags_.report(lang::DiagCode::IntegrationFailed, setup_.method_span,
                fmt::format("METHOD {} failed at {} = {} in run {}: {}", header_.method,
                            header_.time_name(), FormatRoundTrip(r.t), header_.run_number, r.message));
  return false;
}

// The end of a step from `from` towards grid point `tick`: that point, or
// an event before it (one within the merge tolerance of the grid point is
// taken to be at it). NextTarget(): the next grid point that matters.
inline Loop::Target Loop::TargetAt(long long tick, double from) {
  Target g;
  g.tick = tick;
  g.time = TickTime(g.tick);
  const double te = next_event_.Next(model_.slots(), from, control_.event_merge_tolerance);
  if (te < g.time - Tolerance(g.time)) {
    g.time = te;
    g.is_tick = false;
    g.event_time = te;
  } else if (std::fabs(te - g.time) <= Tolerance(g.time)) {
    g.event_time = te;
  }
  return g;
}

StepRequest Loop::RequestFor(const Target& g) const {
  StepRequest request;
  request.t = t_;
  request.t_end = g.time;
  request.h_fixed = at_tick_ && g.is_tick && g.tick == tick_ + 1 ? delt_ : g.time - t_;
  request.window.lo = window_lo_;
  request.window.hi = std::isnan(g.event_time) ? kInf : std::min(g.time, std::nextafter(g.event_time, -kInf));
  return request;
}

// The accepted point the step reached: a breakpoint (DYNAMIC, KEEP = 1) or
// one of a variable-step method's own points (KEEP = 1 only).
bool Loop::Accept(const StepResult& r, const Target& g) {
  const double reached = r.t;
  if (reached >= g.time) {
    t_ = g.time;
    at_tick_ = g.is_tick;
    if (g.is_tick) tick_ = g.tick;
    if (!std::isnan(g.event_time)) ++stats_.events;
    return r.lane.kept ? KeptBreakpoint(g.time, r) : Breakpoint(g.time, g.event_time);
  }
  t_ = reached;
  at_tick_ = false;
  window_lo_ = -kInf;
  after_event_ = t_;
  BeginKeep();
  bool ok = Evaluate(t_, false);
  EndKeep();
  return ok;
}

// After a step whose end meets a FINISH condition: the conditions met at
// the end, located in the step; the run stops at the earliest.
bool Loop::FinishInStep() {
  const std::uint32_t n = model_.state_count();
  std::copy(model_.slots(), model_.slots() + 2 * n, end_.begin());
  for (int i = 0; i < finish_->count(); ++i) met_[i] = finish_->MetAt(i, model_.slots()) ? 1 : 0;
  int first = -1;
  double when = t_;
  if (setup_.finish_at_steps) {
    // FST tests its FINISH conditions at the step points: the run ends at
    // the step that meets one, whose evaluation is the last row.
    for (int i = 0; i < finish_->count() && first < 0; ++i) {
      if (met_[i]) first = i;
    }
    return StopAt(t_, first, false, false);
  }
  for (int i = 0; i < finish_->count(); ++i) {
    if (!met_[i]) continue;
    double at = LocateCrossing(i);
    if (first < 0 || at < when) {
      when = at;
      first = i;
    }
  }
  return StopAt(when, first, true);
}

// --max-steps, --max-evaluations, --timeout and SIGINT, before every step.
bool Loop::WithinBudget() {
  if (setup_.budget == nullptr) return true;
  RunStatus why = setup_.budget->Check(stats_.steps, model_.evaluations());
  if (why == RunStatus::Ok) return true;
  lang::DiagCode code = why == RunStatus::StepLimit ? lang::DiagCode::StepLimit
                        : why == RunStatus::Timeout ? lang::DiagCode::Timeout
                                                    : lang::DiagCode::Interrupted;
  diags_.report(code, {}, setup_.budget->Message(why, t_, header_.run_number, header_.time_name()));
  stop_reason_ = why;
  return false;
}

// A step that ended where it began: the step is below the resolution of
// TIME (t + h == t), so the run could never reach FINTIM.
bool Loop::ReportNoProgress(const StepResult& r) {
  diags_.report(lang::DiagCode::StepUnderflow, setup_.method_span,
                fmt::format("METHOD {0} took a step of {1} at {2} = {3} in run {4}, which does not "
                            "change {2} (the step is below the resolution of a double there); "
                            "the run stops",
                            header_.method, FormatRoundTrip(r.h), header_.time_name(), FormatRoundTrip(t_),
                            header_.run_number));
  return false;
}

// What a lane group is asked besides the step to g, a grid point with no
// event (LaneHook::Ask): the breakpoint evaluation there, and the steps
// after it that it may make in the same call, with the rows at their ends.
void Loop::AskLanes(const Target& g, StepRequest& request) {
  request.lane.keep_at = g.time;
  request.lane.scan = lane_scan_;
  request.lane.slots_unchanged = lane_slots_current_;
  const std::size_t further = FurtherLaneSteps(g);
  request.lane.further = std::span<const double>(ends_.data() + 1, further);
  if (lanes_rows_ && further > 0) {
    request.lane.rows = std::span<const std::uint8_t>(rows_.data(), further + 1);
    request.lane.writer = this;
  }
}

// How many steps a lane group may make after the step to g in the same call
// (LaneHook::Ask::further), their ends after g's in ends_, each one's row
// in rows_: the grid points after g up to FINTIM, at most 64, each reached
// with no event and nothing for the loop to do at the one before but what
// TakeStep() does for a kept step there (the fault scan, which the group
// makes, and the row, which the group has Row() write; without
// lanes_rows_, up to the first row), within --max-steps and
// --max-evaluations. The time events read no slot a step changes, so
// TargetAt() finds now what it would find at each of those points.
std::size_t Loop::FurtherLaneSteps(const Target& g) {
  if (!lanes_further_ || !at_tick_ || g.tick != tick_ + 1) return 0;
  ends_[0] = g.time;
  rows_[0] = RowAt(g.tick);
  if (rows_[0] != 0 && !lanes_rows_) return 0;
  long long most = static_cast<long long>(ends_.size()) - 1;
  if (setup_.budget != nullptr) {
    most = std::min(most, setup_.budget->StepsLeft(stats_.steps, model_.evaluations(), evaluations_per_step_) - 1);
  }
  std::size_t n = 0;
  for (long long tick = g.tick; static_cast<long long>(n) < most && tick < last_tick_; ++tick) {
    const Target next = TargetAt(tick + 1, ends_[n]);
    if (!next.is_tick || !std::isnan(next.event_time) || !(next.time > ends_[n])) break;
    ++n;
    ends_[n] = next.time;
    rows_[n] = RowAt(tick + 1);
    if (rows_[n] != 0 && !lanes_rows_) break;
  }
  return n;
}

// The row at the end of step k of a lane group's call (LaneHook::Rows), as
// TakeStep() writes it after a step.
void Loop::Row(std::size_t k) {
  const bool print = (rows_[k] & 1) != 0, save = (rows_[k] & 2) != 0;
  observer_.Sample(header_, ends_[k], model_.slots(), print, save);
  if (print && save) last_row_t_ = ends_[k];
}

// One step of the method, the evaluation at its end, FINISH, output, and a
// restart of the method after a discontinuity.
bool Loop::TakeStep() {
  Target g = NextTarget();
  StepRequest request = RequestFor(g);
  if (lanes_keep_ && g.is_tick && std::isnan(g.event_time)) AskLanes(g, request);
  lane_slots_current_ = false;
  if (finish_ != nullptr) SaveForFinish();
  if (step_model_.switches() != nullptr) switches_.BeginStep();
  StepResult r = integrator_->Step(step_model_, request);
  if (r.status != StepResult::Status::Ok && r.status != StepResult::Status::Root) return Fail(r);
  if (r.status == StepResult::Status::Ok && !(r.t > t_)) return ReportNoProgress(r);
  stats_.steps += r.lane.steps;
  step_window_ = request.window;
  if (r.lane.steps > 1) {
    // The group made further steps (FurtherLaneSteps), and wrote the rows
    // before the last: g is the last one's.
    g.tick += r.lane.steps - 1;
    g.time = r.t;
    step_window_ = EvalWindow{-kInf, kInf};
  }
  if (!model_.block_events().empty()) ReportBlockEvents(model_, diags_);
  if (r.status == StepResult::Status::Root) {
    t_ = r.t;
    return StopAt(r.t, r.root >= 0 ? r.root : 0, false);
  }
  if (!Accept(r, g)) {
    ReportFault(model_, header_.run_number, diags_);
    return false;
  }
  lane_slots_current_ = r.lane.kept;
  if (step_model_.switches() != nullptr && switches_.StepAccepted(r.h, setup_.integrator.delmax)) {
    int steps = 0;
    return ReportChattering(switches_.BusiestInWindow(steps), steps, true, r.h);
  }
  if (finish_ != nullptr && finish_->Met(model_.slots()) >= 0) return FinishInStep();
  const bool on_tick = at_tick_ && t_ == g.time;
  if (on_tick && (PrintTick(tick_) || SaveTick(tick_))) {
    observer_.Sample(header_, t_, model_.slots(), PrintTick(tick_), SaveTick(tick_));
    if (PrintTick(tick_) && SaveTick(tick_)) last_row_t_ = t_;
  }
  if (!AfterEvent()) {
    ReportFault(model_, header_.run_number, diags_);
    return false;
  }
  const bool event = t_ == g.time && !std::isnan(g.event_time);
  if (event || state_reset_) {
    integrator_->Start(step_model_, t_, false);
    lane_slots_current_ = false;
  } else if (input_changed_) {
    integrator_->Start(step_model_, t_, true);
    lane_slots_current_ = false;
  }
  input_changed_ = false;
  state_reset_ = false;
  return true;
}

// Breakpoint() at a grid point without an event, for a method that keeps
// no history (an explicit Runge-Kutta stepper, whose Start() does nothing,
// so a jump made by a block or a new DYNAMIC value needs no notice):
// DYNAMIC, the KEEP = 1 evaluation and the fault scan after it.
bool Loop::PlainBreakpoint(double t) {
  after_event_ = t;
  window_lo_ = -kInf;
  model_.system(SystemSlot::Time) = t;
  model_.system(SystemSlot::Keep) = 1.0;
  fp_flags::Clear();
  if (!model_.Run(program_.step_start) || !model_.Evaluate(t, true)) return false;
  return faults_.Check(model_, breakpoint_phases_, breakpoint_scan_, t, header_.run_number, diags_);
}

// The steps of an explicit Runge-Kutta method up to the next output point
// (a PRINT or SAVE row, or FINTIM), each what TakeStep() does for a step
// from one grid point to the next with no event, no row and no restart,
// in the same order, without the bookkeeping such a step does not need.
// Returns at that output point's step, before an event, after a FINISH
// stop, or false on a fault or a limit; TakeStep() goes on from there.
bool Loop::RunPlainSteps() {
  if (plain_ == nullptr || !at_tick_ || model_.lanes_allowed()) return true;
  const RunTimer& timer = header_.timer;
  const long long end = std::min({(tick_ / timer.print_every + 1) * timer.print_every,
                                  (tick_ / timer.save_every + 1) * timer.save_every, last_tick_});
  while (tick_ + 1 < end) {
    const Target g = NextTarget();
    if (!g.is_tick || !std::isnan(g.event_time) || !(g.time > t_)) return true;
    if (!WithinBudget()) return false;
    const EvalWindow window{window_lo_, kInf};
    if (finish_ != nullptr) SaveForFinish();
    if (!plain_->Advance(step_model_, t_, delt_, window)) {
      ReportFault(model_, header_.run_number, diags_);
      return false;
    }
    ++stats_.steps;
    step_window_ = window;
    if (!model_.block_events().empty()) ReportBlockEvents(model_, diags_);
    t_ = g.time;
    tick_ = g.tick;
    if (!PlainBreakpoint(t_)) {
      ReportFault(model_, header_.run_number, diags_);
      return false;
    }
    if (finish_ != nullptr && finish_->Met(model_.slots()) >= 0) return FinishInStep();
  }
  return true;
}

bool Loop::Run() {
  if (model_.lanes_allowed()) model_.lanes()->RunStarts();
  const double t0 = TickTime(0);
  t_ = t0;
  if (!Breakpoint(t0, EventAt(t0))) {
    ReportFault(model_, header_.run_number, diags_);
    return false;
  }
  if (finish_ != nullptr) {
    if (int met = finish_->Begin(model_.slots()); met >= 0) {
      SaveForFinish();
      return StopAt(t0, met, false);
    }
  }
  observer_.Sample(header_, t0, model_.slots(), true, true);
  last_row_t_ = t0;
  if (!AfterEvent()) {
    ReportFault(model_, header_.run_number, diags_);
    return false;
  }
  if (step_model_.switches() != nullptr) switches_.Reset(model_.slots());
  integrator_->Start(step_model_, t0, false);
  input_changed_ = false;
  state_reset_ = false;
  while (!(at_tick_ && tick_ == last_tick_)) {
    if (!RunPlainSteps()) return false;
    if (stopped_) return true;
    if (!WithinBudget() || !TakeStep()) return false;
    if (stopped_) return true;
  }
  return true;
}

RunEnd Loop::End() const {
  RunEnd end;
  end.time = t_;
  end.delt = delt_;
  end.on_grid = at_tick_ && !stopped_;
  end.base = time_base_;
  end.ticks = tick_;
  return end;
}

}  // namespace

RunStatus RunSteps(ModelState& model, const RunSetup& setup, const RunHeader& header,
                   Observer& observer, lang::DiagnosticSink& diags, RunStats& stats) {
  Loop loop(model, setup, header, observer, diags, stats);
  bool ok = loop.Run();
  // The last point's warnings (an AFGEN input past its table at FINTIM):
  // each step reports those of the step before it.
  if (!model.block_events().empty()) ReportBlockEvents(model, diags);
  stats.method += loop.method_stats();
  if (setup.end != nullptr) *setup.end = loop.End();
  if (ok) return RunStatus::Ok;
  return loop.stop_reason() != RunStatus::Ok ? loop.stop_reason() : RunStatus::RuntimeError;
}

}  // namespace intgrl::runtime
