// Run control: every run of a listing, from its cards to its TERMINAL.
//
// For each run: the data and control cards in force, the timer, the METHOD
// (RKS, CSMP's default, when there is none), RELERR/ABSERR and FINISH; then
// INITIAL, the initial conditions, the model's time events, and the step
// loop (run_loop.cpp), then TERMINAL.
#include "runtime/run.h"

#include <cmath>

#include <fmt/format.h>

#include "runtime/integrator.h"
#include "runtime/number_format.h"
#include "runtime/run_loop.h"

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
  std::vector<double> given[2] = {std::vector<double>(n, -1.0), std::vector<double>(n, -1.0)};
  bool ok = true;
  for (const lang::RunDeck* d : decks) {
    for (const lang::ErrorBoundCard& card : d->error_bounds) {
      const int kind = card.relative ? 0 : 1;
      for (const lang::ErrorBoundItem& item : card.items) {
        if (item.name.name.empty()) {
          defaults[kind] = item.value;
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
      }
    }
  }
  tol.relerr.assign(n, defaults[0]);
  tol.abserr.assign(n, defaults[1]);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (given[0][i] >= 0.0) tol.relerr[i] = given[0][i];
    if (given[1][i] >= 0.0) tol.abserr[i] = given[1][i];
    if (!(tol.relerr[i] > 0.0) && !(tol.abserr[i] > 0.0)) {
      diags.report(lang::DiagCode::BadDataValue, {},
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

void ApplyData(const lang::RunDeck& deck, const Program& program, ModelState& model) {
  for (const lang::DataCard& card : deck.data) {
    for (const lang::DataItem& item : card.items) {
      std::uint32_t slot = program.find(item.name);
      if (slot < program.slot_count && !item.values.empty()) model.slots()[slot] = item.values.front();
    }
  }
}

void ApplyOverrides(const RunRequest& request, const Program& program, ModelState& model) {
  for (const auto& [name, value] : request.overrides) {
    if (IsTimerName(name)) continue;
    std::uint32_t slot = program.find(name);
    if (slot < program.slot_count) model.slots()[slot] = value;
  }
}

void SetSystemValues(ModelState& model, const TimerValues& t) {
  model.system(SystemSlot::Time) = 0.0;
  model.system(SystemSlot::Delt) = t.delt;
  model.system(SystemSlot::Delmin) = t.delmin;
  model.system(SystemSlot::Delmax) = t.delmax;
  model.system(SystemSlot::Fintim) = t.fintim;
  model.system(SystemSlot::Prdel) = t.prdel;
  model.system(SystemSlot::Outdel) = t.outdel;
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
    for (const std::string& f : s.jit_fallbacks) out += "JIT: interpreted: " + f + "\n";
  }
  return out;
}

RunStatus RunListing(const lang::Listing& listing, const Program& program,
                     const RunRequest& request, Observer& observer, lang::DiagnosticSink& diags,
                     RunStats* stats_out) {
  RunStats stats;
  RunBudget budget(request.limits);
  ModelState model(program, request.tier, request.jit);
  RunStatus status = RunStatus::Ok;
  const int run_count = static_cast<int>(listing.runs.size());
  for (int r = 0; r < run_count && status == RunStatus::Ok; ++r) {
    std::vector<const lang::RunDeck*> decks = DecksUpTo(listing, r);
    RunHeader header = MakeHeader(decks, program);
    header.run_number = r + 1;
    header.run_count = run_count;
    lang::SourceSpan where = listing.runs[r].end_span;
    RunSetup setup;
    setup.method = ChooseMethod(decks, request, header.method, where, diags);
    if (setup.method == nullptr) return RunStatus::InputError;
    setup.method_span = where;
    TimerValues timer = ReadTimer(decks, request.overrides, diags);
    if (!PlanTimer(timer, where, header.timer, diags)) return RunStatus::InputError;
    if (!PrepareMethod(decks, program, timer, header.timer, setup.integrator, diags)) {
      return RunStatus::InputError;
    }
    FinishSet finish;
    if (!finish.Read(decks, program, diags)) return RunStatus::InputError;
    setup.finish = &finish;
    setup.budget = &budget;
    setup.integrator.roots = finish.empty() ? nullptr : &finish;

    model.BeginRun(TablesFor(decks, program));
    ApplyData(listing.runs[r], program, model);
    ApplyOverrides(request, program, model);
    if (program.hex_float) model.BeginHexFloatRun(header.method != "RKSDP");
    SetSystemValues(model, header.timer.values);
    observer.BeginRun(header);
    bool ok = model.Run(program.initial) && LoadInitialConditions(model) &&
              model.Run(program.event_times);
    if (!ok) ReportFault(model, header.run_number, diags);
    RunStatus ended = ok ? RunSteps(model, setup, header, observer, diags, stats) : RunStatus::RuntimeError;
    if (ended == RunStatus::Ok && !model.Run(program.terminal)) {
      ReportFault(model, header.run_number, diags);
      ended = RunStatus::RuntimeError;
    }
    status = ended;
    observer.EndRun(header);
    ++stats.runs;
  }
  stats.evaluations = model.evaluations();
  if (const NativeCode* native = model.native()) {
    stats.jit_compiled = true;
    stats.native_phases = native->native_phases();
    stats.jit_seconds = native->compile_seconds();
    stats.jit_fallbacks = native->fallbacks();
  }
  if (stats_out != nullptr) *stats_out = stats;
  return status;
}

}  // namespace intgrl::runtime
