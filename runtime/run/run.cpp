// Run control: every run of a listing, from its cards to its TERMINAL.
//
// For each run: the data and control cards in force, the timer, the METHOD
// (RKS, CSMP's default, when there is none), RELERR/ABSERR and FINISH; then
// INITIAL, the initial conditions, the model's time events, and the step
// loop (run_loop.cpp), then TERMINAL.
#include "runtime/run/run.h"

#include <cmath>

#include <fmt/format.h>

#include "runtime/run/debug_dump.h"
#include "runtime/common/fp_flags.h"
#include "runtime/solve/integrator.h"
#include "runtime/common/number_format.h"
#include "lang/run_decks.h"
#include "runtime/run/run_loop.h"

namespace intgrl::runtime {
namespace {

// The cards in force for run r: those of every deck up to r.
std::vector<const lang::RunDeck*> DecksUpTo(const lang::Listing& listing, std::size_t r) {
  std::vector<const lang::RunDeck*> decks;
  for (std::size_t i = 0; i <= r; ++i) decks.push_back(&listing.runs[i]);
  return decks;
}

const lang::OutputCard* LastOutput(const std::vector<const lang::RunDeck*>& decks,
                                   lang::OutputKind kind) {
  const lang::OutputCard* last = nullptr;
  for (const lang::RunDeck* d : decks) {
    for (const lang::OutputCard& c : d->outputs) {
      if (c.kind == kind) last = &c;
    }
  }
  return last;
}

void AddVariables(const lang::OutputCard* card, const Program& program,
                  std::vector<OutputVariable>& out) {
  if (card == nullptr) return;
  for (const lang::NameRef& n : card->names) {
    bool present = false;
    for (const OutputVariable& v : out) present = present || v.name == n.name;
    if (!present) out.push_back(OutputVariable{n.name, program.find(n.name)});
  }
}

RunHeader MakeHeader(const std::vector<const lang::RunDeck*>& decks, const Program& program) {
  RunHeader h;
  for (const lang::RunDeck* d : decks) {
    if (d->title) h.title = *d->title;
  }
  h.system_names = program.system_names();
  AddVariables(LastOutput(decks, lang::OutputKind::Print), program, h.print);
  h.all = h.print;
  AddVariables(LastOutput(decks, lang::OutputKind::Save), program, h.all);
  for (const lang::RunDeck* d : decks) {
    for (const lang::OutputCard& c : d->outputs) {
      if (c.kind == lang::OutputKind::Output) AddVariables(&c, program, h.all);
    }
  }
  return h;
}

// The METHOD for this run and where it was asked for: --method, else the
// last METHOD card in force, else RKS, CSMP's default.
const MethodInfo* ChooseMethod(const std::vector<const lang::RunDeck*>& decks,
                               const RunRequest& request, std::string& method,
                               lang::SourceSpan& where, lang::DiagnosticSink& diags) {
  std::string asked = request.method;
  for (const lang::RunDeck* d : decks) {
    for (const lang::MethodCard& m : d->methods) {
      if (request.method.empty()) {
        asked = m.name;
        where = m.span;
      }
    }
  }
  if (asked.empty()) asked = "RKS";
  const MethodInfo* found = FindMethod(asked);
  if (found == nullptr) {
    std::string why = asked == "CENTRL" ? " (CENTRL calls a user-supplied FORTRAN integration "
                                          "routine, which intgrl cannot run)"
                                        : "";
    diags.report(lang::DiagCode::UnknownMethod, where,
                 "METHOD " + asked + " is not implemented" + why + "; intgrl runs " + KnownMethods());
    return nullptr;
  }
  method = std::string(found->name);
  return found;
}

// RELERR and ABSERR in force for every integrator: a named item sets that
// integrator's bound, an item without a name the default for the others
// (csmp-language.md 5.4). Later cards override earlier ones. False (with a
// diagnostic) if a name is not an integrator output.
bool ReadTolerances(const std::vector<const lang::RunDeck*>& decks, const Program& program,
                    const StepControl& control, Tolerances& tol, lang::DiagnosticSink& diags) {
  const std::uint32_t n = program.state_count;
  double defaults[2] = {control.default_relerr, control.default_abserr};
  lang::SourceSpan default_span[2] = {};  // the card that set each default, if any
  std::vector<double> given[2] = {std::vector<double>(n, -1.0), std::vector<double>(n, -1.0)};
  std::vector<lang::SourceSpan> given_span[2] = {std::vector<lang::SourceSpan>(n),
                                                 std::vector<lang::SourceSpan>(n)};
  bool ok = true;
  for (const lang::RunDeck* d : decks) {
    for (const lang::ErrorBoundCard& card : d->error_bounds) {
      const int kind = card.relative ? 0 : 1;
      for (const lang::ErrorBoundItem& item : card.items) {
        if (item.name.name.empty()) {
          defaults[kind] = item.value;
          default_span[kind] = card.span;
          continue;
        }
        std::uint32_t slot = program.find(item.name.name);
        if (slot >= n) {
          diags.report(lang::DiagCode::ErrorBoundName, item.name.span,
                       std::string(card.relative ? "RELERR" : "ABSERR") + " names " +
                           item.name.name + ", which is not an integrator output");
          ok = false;
          continue;
        }
        given[kind][slot] = item.value;
        given_span[kind][slot] = item.name.span;
      }
    }
  }
  tol.relerr.assign(n, defaults[0]);
  tol.abserr.assign(n, defaults[1]);
  for (std::uint32_t i = 0; i < n; ++i) {
    lang::SourceSpan set_by[2] = {default_span[0], default_span[1]};
    for (int kind = 0; kind < 2; ++kind) {
      if (given[kind][i] < 0.0) continue;
      (kind == 0 ? tol.relerr : tol.abserr)[i] = given[kind][i];
      set_by[kind] = given_span[kind][i];
    }
    if (!(tol.relerr[i] > 0.0) && !(tol.abserr[i] > 0.0)) {
      // Point at the card that made the second bound zero: the ABSERR one
      // unless only RELERR came from a card.
      diags.report(lang::DiagCode::BadDataValue, set_by[1].loc.valid() ? set_by[1] : set_by[0],
                   "RELERR and ABSERR of " + program.slots[i].name +
                       " are both zero: no step could be accepted");
      ok = false;
    }
  }
  return ok;
}

// The FUNCTION tables in force for a run: for each table the listing uses,
// its last FUNCTION card up to this run.
std::vector<stdlib::Table> TablesFor(const std::vector<const lang::RunDeck*>& decks,
                                     const Program& program) {
  std::vector<stdlib::Table> tables(program.table_names.size());
  for (const lang::RunDeck* d : decks) {
    for (const lang::FunctionTable& f : d->functions) {
      for (std::size_t i = 0; i < program.table_names.size(); ++i) {
        if (program.table_names[i] == f.name && !f.x.empty()) tables[i] = stdlib::Table{f.x, f.y};
      }
    }
  }
  return tables;
}

// A value from a data card, a family or --set, as the variable holds it: a
// FIXED variable is an INTEGER, and FORTRAN converts a REAL to it by
// truncation (PARAM M=5.7 for a FIXED M gives 5, J=-2.7 gives -2;
// csmp-language.md 3, "every value is converted to the variable's type").
double DataValue(const Program& program, std::uint32_t slot, double v) {
  return program.slots[slot].integer ? std::trunc(v) : v;
}

void ApplyData(const lang::RunDeck& deck, const Program& program, ModelState& model) {
  for (const lang::DataCard& card : deck.data) {
    for (const lang::DataItem& item : card.items) {
      std::uint32_t slot = program.find(item.name);
      if (slot < program.slot_count && !item.values.empty()) {
        model.slots()[slot] = DataValue(program, slot, item.values.front());
      }
    }
  }
}

void ApplyOverrides(const RunRequest& request, const Program& program, ModelState& model) {
  for (const auto& [name, value] : request.overrides) {
    if (IsTimerName(name, program.system_names())) continue;
    std::uint32_t slot = program.find(name);
    if (slot < program.slot_count) model.slots()[slot] = DataValue(program, slot, value);
  }
}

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
bool PrepareMethod(const std::vector<const lang::RunDeck*>& decks, const Program& program,
                   const TimerValues& given, const TimerPlan& plan, IntegratorSetup& setup,
                   lang::DiagnosticSink& diags) {
  setup.n = program.state_count;
  setup.delt = plan.values.delt;
  setup.delt_given = given.delt > 0.0;
  setup.output_interval = std::min(plan.values.prdel, plan.values.outdel);
  setup.delmin = plan.values.delmin;
  setup.delmax = plan.values.delmax;
  return ReadTolerances(decks, program, *setup.control, setup.tolerances, diags);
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
  if (s.jit_compiled) {
    out += fmt::format("JIT: {} of 6 phases native, compiled in {:.1f} ms\n", s.native_phases,
                       s.jit_seconds * 1e3);
    for (const std::string& m : s.native_steps) out += "JIT: native step of METHOD " + m + "\n";
    for (const std::string& f : s.jit_fallbacks) out += "JIT: interpreted: " + f + "\n";
  }
  return out;
}

namespace {

// CALL RERUN can repeat a run without end (a search whose TERMINAL never
// stops asking): this many repeats of one planned run end the job.
constexpr int kMaxReruns = 1000;

// Every run of a listing in order, with what carries from one to the next:
// the model's slots (FORTRAN COMMON) and where the last run stopped.
class RunSequence {
 public:
  RunSequence(const lang::Listing& listing, const Program& program, const RunRequest& request,
              Observer& observer, lang::DiagnosticSink& diags)
      : listing_(listing), program_(program), request_(request), observer_(observer),
        diags_(diags), budget_(request.limits), model_(program, request.tier, request.jit),
        rerun_slot_(program.find(lang::kRerunFlag)) {}

  RunStatus RunAll(RunStats* stats_out);

 private:
  RunStatus RunOne(const PlannedRun& run, bool rerun);
  bool RunTerminal(FaultCheck& faults, int run_number);
  bool Prepare(const PlannedRun& run, const std::vector<const lang::RunDeck*>& decks,
               RunHeader& header, RunSetup& setup, FinishSet& finish);
  void ApplyRunData(const PlannedRun& run, bool rerun);
  TimeBase TimeBaseFor(const PlannedRun& run, double delt) const;
  bool RerunAsked();

  const lang::Listing& listing_;
  const Program& program_;
  const RunRequest& request_;
  Observer& observer_;
  lang::DiagnosticSink& diags_;
  RunBudget budget_;  // --max-steps, --timeout, SIGINT: for the whole job
  ModelState model_;
  std::uint32_t rerun_slot_;
  std::vector<PlannedRun> plan_;
  RunStats stats_;
  RunEnd last_end_;
  int run_number_ = 0;
  std::size_t planned_index_ = 0;
};

RunStatus RunSequence::RunAll(RunStats* stats_out) {
  plan_ = request_.plan.empty() ? PlanRuns(listing_, diags_) : request_.plan;
  RunStatus status = RunStatus::Ok;
  for (planned_index_ = 0; planned_index_ < plan_.size() && status == RunStatus::Ok; ++planned_index_) {
    const PlannedRun& run = plan_[planned_index_];
    status = RunOne(run, false);
    for (int reruns = 0; status == RunStatus::Ok && RerunAsked(); ++reruns) {
      if (reruns == kMaxReruns) {
        diags_.report(lang::DiagCode::RerunLimit, listing_.runs[run.deck].end_span,
                      fmt::format("CALL RERUN repeated run {} {} times; the job stops", run_number_ - reruns,
                                  kMaxReruns));
        status = RunStatus::RuntimeError;
        break;
      }
      status = RunOne(run, true);
    }
  }
  stats_.evaluations = model_.evaluations();
  if (const NativeCode* native = model_.native()) {
    stats_.jit_compiled = true;
    stats_.native_phases = native->native_phases();
    stats_.native_steps = native->native_steps();
    stats_.jit_seconds = native->compile_seconds();
    stats_.jit_fallbacks = native->fallbacks();
  }
  if (stats_out != nullptr) *stats_out = stats_;
  return status;
}

// Whether TERMINAL did CALL RERUN (and clears the request). A CONTINUE run
// next goes on from this run's end instead (message 134).
bool RunSequence::RerunAsked() {
  if (rerun_slot_ >= program_.slot_count || model_.slots()[rerun_slot_] == 0.0) return false;
  model_.slots()[rerun_slot_] = 0.0;
  const bool next_continues = planned_index_ + 1 < plan_.size() && plan_[planned_index_ + 1].continues;
  if (next_continues) {
    diags_.report(lang::Severity::Warning, lang::DiagCode::RerunCancelled,
                  listing_.runs[plan_[planned_index_ + 1].deck].end_span,
                  fmt::format("RERUN FROM TERMIN CANCELED FOR CONTIN RUN: run {} is continued, "
                              "not made again", run_number_));
    return false;
  }
  return true;
}

// The data of a run: the deck's cards (for a family, only the first member
// applies them: PARAM values are set once [STEN 2.6]; later members change
// the family's variable alone), then --set. A rerun applies nothing: it
// runs with the values TERMINAL left.
void RunSequence::ApplyRunData(const PlannedRun& run, bool rerun) {
  if (rerun) return;
  if (run.family == nullptr || run.member == 0 || run.continues) {
    ApplyData(listing_.runs[run.deck], program_, model_);
  }
  if (run.family != nullptr) {
    std::uint32_t slot = program_.find(run.family->name);
    if (slot < program_.slot_count) model_.slots()[slot] = DataValue(program_, slot, run.family->values[run.member]);
  }
  ApplyOverrides(request_, program_, model_);
}

TimeBase RunSequence::TimeBaseFor(const PlannedRun& run, double delt) const {
  if (!run.continues) return {};
  if (last_end_.on_grid && last_end_.delt == delt) {
    return TimeBase{last_end_.base.base_ticks + last_end_.ticks, last_end_.base.offset};
  }
  return TimeBase{0, last_end_.time};
}

bool RunSequence::Prepare(const PlannedRun& run, const std::vector<const lang::RunDeck*>& decks,
                          RunHeader& header, RunSetup& setup, FinishSet& finish) {
  // The card that closes this run's deck (END or CONTINUE): where messages
  // about a default point; ChooseMethod moves `where` to the METHOD card.
  const lang::SourceSpan deck_end = listing_.runs[run.deck].end_span;
  lang::SourceSpan where = deck_end;
  setup.method = ChooseMethod(decks, request_, header.method, where, diags_);
  if (setup.method == nullptr) return false;
  setup.method_span = where;
  const lang::SystemNames names = program_.system_names();
  TimerValues timer = ReadTimer(decks, request_.overrides, names, diags_);
  const double tlast = run.continues ? last_end_.time : 0.0;
  if (!PlanTimer(timer, deck_end, header.timer, diags_, names, tlast)) return false;
  header.start_time = tlast;
  if (!PrepareMethod(decks, program_, timer, header.timer, setup.integrator, diags_)) return false;
  std::vector<const lang::RunDeck*> in_force;
  for (const lang::RunDeck& d : *header.cards) in_force.push_back(&d);
  if (!finish.Read(in_force, program_, diags_)) return false;
  setup.finish = &finish;
  setup.integrator.roots = finish.empty() ? nullptr : &finish;
  setup.time_base = TimeBaseFor(run, header.timer.values.delt);
  setup.output_evaluation = request_.output_evaluation;
  setup.budget = &budget_;
  return true;
}

RunStatus RunSequence::RunOne(const PlannedRun& run, bool rerun) {
  std::vector<const lang::RunDeck*> decks = DecksUpTo(listing_, run.deck);
  const std::vector<lang::RunDeck> cards = lang::CardsInForce(listing_, run.deck);
  std::vector<const lang::RunDeck*> in_force;
  for (const lang::RunDeck& d : cards) in_force.push_back(&d);
  RunHeader header = MakeHeader(in_force, program_);
  header.run_number = ++run_number_;
  header.run_count = rerun_slot_ < program_.slot_count ? 0 : static_cast<int>(plan_.size());
  header.deck = run.deck;
  header.cards = &cards;
  header.continued = run.continues;
  header.rerun = rerun;
  if (run.family != nullptr) {
    header.family_name = run.family->name;
    header.family_value = run.family->values[run.member];
  }
  RunSetup setup;
  FinishSet finish;
  if (!Prepare(run, decks, header, setup, finish)) return RunStatus::InputError;
  if (run.continues) {
    model_.ContinueRun(TablesFor(decks, program_));
  } else {
    model_.BeginRun(TablesFor(decks, program_));
  }
  ApplyRunData(run, rerun);
  if (program_.hex_float) model_.BeginHexFloatRun(header.method != "RKSDP");
  if (rerun_slot_ < program_.slot_count) model_.slots()[rerun_slot_] = 0.0;
  SetSystemValues(model_, header.timer);
  setup.end = &last_end_;
  // CALL DEBUG's dumps go to the print output before the row after them.
  DebugDumpWriter observer(observer_, model_, request_.debug);
  observer.BeginRun(header);
  // A CONTINUE run keeps TIME, the states and the block histories: no
  // INITIAL and no IC reload [GD-PORT, csmp-language.md 2.7].
  fp_flags::Clear();  // the first point's fault check covers INITIAL
  bool ok = run.continues ? model_.Run(program_.event_times)
                          : model_.Run(program_.initial) && LoadInitialConditions(model_) &&
                                model_.Run(program_.event_times);
  if (!ok) ReportFault(model_, header.run_number, diags_);
  FaultCheck faults(program_);
  setup.faults = &faults;
  RunStatus ended = ok ? RunSteps(model_, setup, header, observer, diags_, stats_) : RunStatus::RuntimeError;
  if (ended == RunStatus::Ok && !RunTerminal(faults, header.run_number)) ended = RunStatus::RuntimeError;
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

RunStatus RunListing(const lang::Listing& listing, const Program& program,
                     const RunRequest& request, Observer& observer, lang::DiagnosticSink& diags,
                     RunStats* stats_out) {
  return RunSequence(listing, program, request, observer, diags).RunAll(stats_out);
}

}  // namespace intgrl::runtime
