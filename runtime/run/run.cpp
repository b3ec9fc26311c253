// Run control: every run of a listing, from its specification to its
// TERMINAL.
//
// For each run its RunSpec (run_spec.h, read and checked when the listing
// was loaded) gives the data, the timer, the METHOD, RELERR/ABSERR and
// FINISH; then come INITIAL, the initial conditions, the model's time
// events, the step loop (run_loop.cpp) and TERMINAL.
#include "runtime/run/run.h"

#include <cmath>

#include <fmt/format.h>

#include "runtime/run/debug_dump.h"
#include "runtime/common/fp_flags.h"
#include "runtime/solve/integrator.h"
#include "runtime/common/number_format.h"
#include "runtime/run/run_loop.h"

namespace intgrl::runtime {
namespace {

void SetSystemValues(ModelState& model, const TimerPlan& t) {
  model.system(SystemSlot::Time) = t.start_time;
  model.system(SystemSlot::Delt) = t.values.delt;
  model.system(SystemSlot::Delmin) = t.values.delmin;
  model.system(SystemSlot::Delmax) = t.values.delmax;
  model.system(SystemSlot::Fintim) = t.values.fintim;
  model.system(SystemSlot::Prdel) = t.values.prdel;
  model.system(SystemSlot::Outdel) = t.values.outdel;
}

bool LoadInitialConditions(ModelState& model) {
  const Program& p = model.program();
  if (!model.Run(p.ic)) return false;
  for (std::uint32_t i = 0; i < p.state_count; ++i) model.slots()[i] = model.slots()[p.ic_slots[i]];
  return true;
}

// What the method needs from the timer and the RELERR/ABSERR cards.
void PrepareMethod(const RunSpec& spec, const TimerPlan& plan, IntegratorSetup& setup,
                   std::uint32_t states) {
  setup.n = states;
  setup.delt = plan.values.delt;
  setup.delt_given = spec.timer.delt > 0.0;
  setup.output_interval = std::min(plan.values.prdel, plan.values.outdel);
  setup.delmin = plan.values.delmin;
  setup.delmax = plan.values.delmax;
  setup.tolerances = spec.tolerances;
}

RunTimer PublicTimer(const TimerPlan& plan) {
  RunTimer t;
  t.values = TimerNumbers{plan.values.fintim, plan.values.delt, plan.values.delmin,
                          plan.values.delmax, plan.values.prdel, plan.values.outdel};
  t.start_time = plan.start_time;
  t.steps = plan.steps;
  t.print_every = plan.print_every;
  t.save_every = plan.save_every;
  return t;
}

}  // namespace

std::string FormatStats(const RunStats& s) {
  const IntegratorStats& m = s.method;
  std::string out = fmt::format("runs {}, steps {}, rejected {}, derivative evaluations {}, events {}",
                                s.runs, s.steps, m.rejected, s.evaluations, s.events);
  if (s.finish_stops > 0) out += fmt::format(", FINISH stops {}", s.finish_stops);
  if (m.restarts > 0) out += fmt::format(", restarts {}", m.restarts);
  if (m.jacobians > 0 || m.newton_iterations > 0) {
    out += fmt::format(", Jacobians {}, factorizations {}, nonlinear iterations {} ({} failed to converge)",
                       m.jacobians, m.factorizations, m.newton_iterations, m.newton_failures);
  }
  out += "\n";
  if (m.cvode_steps > 0) {
    out += fmt::format("CVODE: steps {}, RHS evaluations {}, error test failures {}, "
                       "root function evaluations {}, last order {}\n",
                       m.cvode_steps, m.cvode_rhs_evaluations, m.cvode_error_test_failures,
                       m.cvode_root_evaluations, m.cvode_last_order);
  }
  if (!m.cvode_linear_solver.empty()) out += "CVODE: linear solver " + m.cvode_linear_solver + "\n";
  // Nothing compiled nor loaded (no JIT in this process, or LLVM failed):
  // only why, once.
  const bool nothing_native = s.native_phases == 0 && s.jit_objects_loaded + s.jit_objects_compiled == 0;
  if (s.jit_compiled && nothing_native) {
    for (const std::string& f : s.jit_fallbacks) out += "JIT: interpreted: " + f + "\n";
  } else if (s.jit_compiled) {
    const bool hit = s.jit_objects_loaded > 0 && s.jit_objects_compiled == 0;
    out += fmt::format("JIT: {} of 6 phases native, {} in {:.1f} ms\n", s.native_phases,
                       hit ? "cache hit, loaded" : "compiled", s.jit_seconds * 1e3);
    // A phase neither native nor a fallback is one of those the JIT leaves
    // to the interpreter because they run once a run (JitOptions).
    if (s.native_phases + static_cast<int>(s.jit_fallbacks.size()) < 6) {
      out += "JIT: interpreted: INITIAL, initial conditions and TERMINAL (they run once a run)\n";
    }
    if (s.jit_cache_directory.empty()) {
      out += "JIT: code cache off\n";
    } else {
      out += fmt::format("JIT: code cache {}: {} object{} loaded, {} compiled\n", s.jit_cache_directory,
                         s.jit_objects_loaded, s.jit_objects_loaded == 1 ? "" : "s", s.jit_objects_compiled);
    }
    if (s.jit_native_from > 0) {
      // Compiled code adopted at the first accepted point without a whole
      // cache hit was made while the run waited (the phases and the step
      // on two threads, or the step after the phases' hit): a compile in
      // the background is never ready by then (ModelState::ExpectRun).
      const char* how = hit                       ? "loaded from the code cache"
                        : s.jit_native_from == 1 ? "compiled while the run waited"
                                                 : "compiled in the background";
      out += fmt::format("JIT: {}; native from evaluation {} of {}\n", how, s.jit_native_from, s.evaluations);
    }
    for (const std::string& m : s.native_steps) out += "JIT: native step of METHOD " + m + "\n";
    if (!s.jit_step_made_for.empty()) {
      out += "JIT: the step's DERIVATIVE is made for " + s.jit_step_made_for +
             "; a run with other values calls the one made for any values\n";
    }
    for (const std::string& f : s.jit_fallbacks) out += "JIT: interpreted: " + f + "\n";
  }
  if (s.jit_unfinished) out += "JIT: the job ended before it switched to the code compiled in the background; it was interpreted\n";
  return out;
}

namespace {

// The fixed-step Runge-Kutta method whose whole step the JIT can make
// natively, or nullptr.
const Tableau* NativeStepOf(const MethodInfo& method) {
  const bool fixed_rk = method.kind == MethodKind::RungeKutta && !method.variable_step && method.tableau != nullptr;
  return fixed_rk ? method.tableau : nullptr;
}

// Tier::Jit compiles when the model is made, before the first run: the
// first run's native step is compiled then too, beside the phases
// (JitOptions::step), instead of after them at the first step.
JitOptions JitOptionsFor(const RunRequest& request, const std::vector<RunSpec>& specs) {
  JitOptions jit = request.jit;
  if (request.tier == Tier::Jit && jit.step == nullptr && !specs.empty() && specs.front().method != nullptr) {
    jit.step = NativeStepOf(*specs.front().method);
  }
  return jit;
}

// CALL RERUN can repeat a run without end (a search whose TERMINAL never
// stops asking): this many repeats of one planned run end the job.
constexpr int kMaxReruns = 1000;

// Every run of a listing in order, with what carries from one to the next:
// the model's slots (FORTRAN COMMON) and where the last run stopped.
class RunSequence {
 public:
  RunSequence(const Program& program, const std::vector<RunSpec>& specs, const RunRequest& request,
              Observer& observer, lang::DiagnosticSink& diags)
      : program_(program), specs_(specs), request_(request), observer_(observer), diags_(diags),
        budget_(request.limits), model_(program, request.tier, JitOptionsFor(request, specs), request.native,
                                        request.lanes),
        rerun_slot_(program.find(lang::kRerunFlag)) {}

  RunStatus RunAll(RunStats* stats_out);

 private:
  RunStatus RunOne(const RunSpec& spec, bool rerun);
  void ReportKeptGoing(const RunSpec& spec);
  void NoteHeldPerDelt(const MethodInfo& method, const TimerPlan& plan);
  void ExpectEvaluations(const MethodInfo& method, const TimerPlan& plan);
  bool RunTerminal(FaultCheck& faults, int run_number);
  bool Prepare(const RunSpec& spec, RunHeader& header, RunSetup& setup, TimerPlan& plan);
  void ApplyRunData(const RunSpec& spec, bool rerun);
  TimeBase TimeBaseFor(const RunSpec& spec, double delt) const;
  bool RerunAsked();

  const Program& program_;
  const std::vector<RunSpec>& specs_;
  const RunRequest& request_;
  Observer& observer_;
  lang::DiagnosticSink& diags_;
  RunBudget budget_;  // --max-steps, --timeout, SIGINT: for the whole job
  ModelState model_;
  std::uint32_t rerun_slot_;
  RunStats stats_;
  RunEnd last_end_;
  int run_number_ = 0;
  std::size_t planned_index_ = 0;
  bool held_noted_ = false;  // W1085 was given
};

RunStatus RunSequence::RunAll(RunStats* stats_out) {
  RunStatus status = RunStatus::Ok;
  bool any_failed = false;  // --keep-going: a run failed and the job went on
  for (planned_index_ = 0; planned_index_ < specs_.size() && status == RunStatus::Ok; ++planned_index_) {
    const RunSpec& spec = specs_[planned_index_];
    status = RunOne(spec, false);
    if (status == RunStatus::RuntimeError && request_.keep_going) {
      ReportKeptGoing(spec);
      any_failed = true;
      status = RunStatus::Ok;
      continue;
    }
    for (int reruns = 0; status == RunStatus::Ok && RerunAsked(); ++reruns) {
      if (reruns == kMaxReruns) {
        diags_.report(lang::DiagCode::RerunLimit, spec.end_span,
                      fmt::format("CALL RERUN repeated run {} {} times; the job stops", run_number_ - reruns,
                                  kMaxReruns));
        status = RunStatus::RuntimeError;
        break;
      }
      status = RunOne(spec, true);
    }
  }
  if (any_failed && status == RunStatus::Ok) status = RunStatus::RuntimeError;
  stats_.evaluations = model_.evaluations();
  stats_.jit_unfinished = model_.compiling();
  if (const NativeCode* native = model_.native()) {
    stats_.jit_compiled = true;
    stats_.jit_native_from = model_.native_from();
    stats_.native_phases = native->native_phases();
    stats_.native_steps = native->native_steps();
    stats_.jit_step_made_for = native->step_made_for();
    stats_.jit_seconds = native->compile_seconds();
    stats_.jit_fallbacks = native->fallbacks();
    stats_.jit_objects_loaded = native->objects_loaded();
    stats_.jit_objects_compiled = native->objects_compiled();
    stats_.jit_cache_directory = native->cache_directory();
  }
  if (stats_out != nullptr) *stats_out = stats_;
  return status;
}

// --keep-going: the run that failed, by number and family value, and that
// the job goes on (its fault was reported at its statement already).
void RunSequence::ReportKeptGoing(const RunSpec& spec) {
  std::string which = fmt::format("run {}", run_number_);
  if (!spec.family_name.empty()) which += fmt::format(" ({} = {})", spec.family_name, FormatRoundTrip(spec.family_value));
  const bool more = planned_index_ + 1 < specs_.size();
  diags_.report(lang::Severity::Note, lang::DiagCode::KeptGoing, spec.end_span,
                which + " failed; its rows so far are kept" +
                    (more ? " and the runs after it are still made (--keep-going)" : ""));
}

// Tells the model how long the run will be, so that Tier::Auto can start
// compiling at once for a long one. A fixed-step Runge-Kutta method makes a
// DERIVATIVE evaluation per stage of each DELT; for the others DELT is the
// planned output spacing and one evaluation per DELT is a floor.
void RunSequence::ExpectEvaluations(const MethodInfo& method, const TimerPlan& plan) {
  const Tableau* step = NativeStepOf(method);
  const long long per_step = step != nullptr ? step->stages() : 1;
  model_.ExpectRun(plan.steps * per_step, step);
}

// W1085: in a DSL/VS deck DYNAMIC (outside DERIVATIVE) runs once per step,
// at the step's start, and DERIVATIVE sees its values held for the whole
// step. With a variable-step method the step is still DELT for DYNAMIC: the
// method integrates within each DELT, and CVODE starts afresh at each. The
// numbers follow the DSL rule; the note says so once per job.
void RunSequence::NoteHeldPerDelt(const MethodInfo& method, const TimerPlan& plan) {
  if (held_noted_ || !method.variable_step || !request_.held_per_delt.loc.valid()) return;
  held_noted_ = true;
  const double intervals = (plan.values.fintim - plan.start_time) / plan.values.delt;
  const bool cvode = method.kind == MethodKind::CvodeBdf || method.kind == MethodKind::CvodeAdams;
  const int n = request_.held_count;
  diags_.report(lang::Severity::Note, lang::DiagCode::SampledPerDelt, request_.held_per_delt,
                fmt::format("{} DYNAMIC statement{} outside DERIVATIVE feed{} DERIVATIVE: under {} "
                            "{} sampled once per DELT = {} and held between ({} "
                            "intervals to FINTIM){}",
                            n, n == 1 ? "" : "s", n == 1 ? "s" : "", method.name,
                            n == 1 ? "its value is" : "their values are", FormatRoundTrip(plan.values.delt),
                            std::llround(intervals),
                            cvode ? fmt::format(", and {} restarts at each of them", method.name) : ""));
}

// Whether TERMINAL did CALL RERUN (and clears the request). A CONTINUE run
// next goes on from this run's end instead (message 134).
bool RunSequence::RerunAsked() {
  if (rerun_slot_ >= program_.slot_count || model_.slots()[rerun_slot_] == 0.0) return false;
  model_.slots()[rerun_slot_] = 0.0;
  const bool next_continues = planned_index_ + 1 < specs_.size() && specs_[planned_index_ + 1].continues;
  if (next_continues) {
    diags_.report(lang::Severity::Warning, lang::DiagCode::RerunCancelled,
                  specs_[planned_index_ + 1].end_span,
                  fmt::format("RERUN FROM TERMIN CANCELED FOR CONTIN RUN: run {} is continued, "
                              "not made again", run_number_));
    return false;
  }
  return true;
}

// The data of a run (RunSpec::data: the deck's cards, the family's value,
// --set). A rerun applies nothing: it runs with the values TERMINAL left.
void RunSequence::ApplyRunData(const RunSpec& spec, bool rerun) {
  if (rerun) return;
  for (const SlotValue& v : spec.data) model_.slots()[v.slot] = v.value;
}

TimeBase RunSequence::TimeBaseFor(const RunSpec& spec, double delt) const {
  if (!spec.continues) return TimeBase{0, spec.plan.start_time};
  if (last_end_.on_grid && last_end_.delt == delt) {
    return TimeBase{last_end_.base.base_ticks + last_end_.ticks, last_end_.base.offset};
  }
  return TimeBase{0, last_end_.time};
}

// The timer of the run (a CONTINUE run's is planned now, from where the run
// before stopped) and what the method is given.
bool RunSequence::Prepare(const RunSpec& spec, RunHeader& header, RunSetup& setup, TimerPlan& plan) {
  setup.method = spec.method;
  setup.method_span = spec.method_span;
  header.method = spec.method_name;
  plan = spec.plan;
  if (spec.continues &&
      !PlanTimer(spec.timer, spec.end_span, plan, diags_, program_.system_names(), last_end_.time)) {
    return false;
  }
  header.start_time = plan.start_time;
  header.timer = PublicTimer(plan);
  PrepareMethod(spec, plan, setup.integrator, program_.state_count);
  if (request_.step_control != nullptr) setup.integrator.control = request_.step_control;
  setup.integrator.roots = setup.finish->empty() ? nullptr : setup.finish;
  setup.time_base = TimeBaseFor(spec, plan.values.delt);
  setup.output_evaluation = request_.output_evaluation;
  setup.finish_at_steps = request_.finish_at_steps;
  setup.budget = &budget_;
  return true;
}

RunStatus RunSequence::RunOne(const RunSpec& spec, bool rerun) {
  RunHeader header;
  header.title = spec.title;
  header.system_names = program_.system_names();
  header.print = spec.print;
  header.all = spec.all;
  header.run_number = ++run_number_;
  header.run_count = rerun_slot_ < program_.slot_count ? 0 : static_cast<int>(specs_.size());
  header.spec_index = planned_index_;
  header.continued = spec.continues;
  header.rerun = rerun;
  header.family_name = spec.family_name;
  header.family_value = spec.family_value;
  header.family_set = spec.family_set;
  RunSetup setup;
  FinishSet finish(spec.finish);
  setup.finish = &finish;
  TimerPlan plan;
  if (!Prepare(spec, header, setup, plan)) return RunStatus::InputError;
  if (spec.continues) {
    model_.ContinueRun(spec.tables);
  } else {
    model_.BeginRun(spec.tables);
  }
  ApplyRunData(spec, rerun);
  if (program_.hex_float || program_.float32) model_.BeginHexFloatRun(!spec.method->double_precision);
  if (rerun_slot_ < program_.slot_count) model_.slots()[rerun_slot_] = 0.0;
  SetSystemValues(model_, plan);
  setup.end = &last_end_;
  // CALL DEBUG's dumps go to the print output before the row after them.
  DebugDumpWriter observer(observer_, model_, request_.debug, request_.writes);
  header.slots = model_.slots();
  NoteHeldPerDelt(*spec.method, plan);
  ExpectEvaluations(*spec.method, plan);
  observer.BeginRun(header);
  const long long steps_before = stats_.steps;
  // A CONTINUE run keeps TIME, the states and the block histories: no
  // INITIAL and no IC reload [GD-PORT, csmp-language.md 2.7].
  fp_flags::Clear();  // the first point's fault check covers INITIAL
  bool ok = spec.continues ? model_.Run(program_.event_times)
                           : model_.Run(program_.initial) && LoadInitialConditions(model_) &&
                                 model_.Run(program_.event_times);
  if (!ok) ReportFault(model_, header.run_number, diags_);
  FaultCheck faults(program_);
  setup.faults = &faults;
  RunStatus ended = ok ? RunSteps(model_, setup, header, observer, diags_, stats_) : RunStatus::RuntimeError;
  if (ended == RunStatus::Ok && !RunTerminal(faults, header.run_number)) ended = RunStatus::RuntimeError;
  header.steps_taken = stats_.steps - steps_before;
  header.failed = ended != RunStatus::Ok;
  observer.EndRun(header);
  ++stats_.runs;
  return ended;
}

// TERMINAL, and the fault scan after it (fault_check.h), as after every
// accepted point of the run: a NaN made here stops the job too.
bool RunSequence::RunTerminal(FaultCheck& faults, int run_number) {
  if (program_.terminal.instrs.empty()) return true;
  const std::vector<double> before(model_.slots(), model_.slots() + program_.slot_count);
  fp_flags::Clear();
  if (!model_.Run(program_.terminal)) {
    ReportFault(model_, run_number, diags_);
    return false;
  }
  return faults.CheckTerminal(model_, before, model_.system(SystemSlot::Time), run_number, diags_);
}

}  // namespace

RunStatus RunSpecs(const Program& program, const std::vector<RunSpec>& specs, const RunRequest& request,
                  Observer& observer, lang::DiagnosticSink& diags, RunStats* stats_out) {
  return RunSequence(program, specs, request, observer, diags).RunAll(stats_out);
}

}  // namespace intgrl::runtime
