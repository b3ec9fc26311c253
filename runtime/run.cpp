// The run loop.
//
// Each step of a run, at t = n*DELT:
//   1. DYNAMIC (DSL/VS: the statements outside DERIVATIVE) runs at TIME = t;
//      what it sets is held for the whole step;
//   2. DERIVATIVE is evaluated at (t, y(t)) with KEEP = 1; if t is a PRINT or
//      SAVE time, these values are the output at t;
//   3. the integrator takes the step, evaluating DERIVATIVE at its stages.
// At t = FINTIM steps 1 and 2 run once more for the last output, then
// TERMINAL runs.
#include "runtime/run.h"

#include <cmath>

#include <fmt/format.h>

#include "runtime/integrator.h"
#include "runtime/number_format.h"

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

// The METHOD for this run and where it was asked for.
bool ChooseMethod(const std::vector<const lang::RunDeck*>& decks, const RunRequest& request,
                  std::string& method, lang::SourceSpan& where, lang::DiagnosticSink& diags) {
  method = request.method;
  for (const lang::RunDeck* d : decks) {
    for (const lang::MethodCard& m : d->methods) {
      if (request.method.empty()) {
        method = m.name;
        where = m.span;
      }
    }
  }
  if (method.empty()) {
    diags.report(lang::DiagCode::UnknownMethod, where,
                 "no METHOD card: the CSMP default RKS is not implemented yet; give METHOD "
                 "(or --method) " + KnownMethods());
    return false;
  }
  if (FindTableau(method) == nullptr) {
    diags.report(lang::DiagCode::UnknownMethod, where,
                 "METHOD " + method + " is not implemented; intgrl runs " + KnownMethods());
    return false;
  }
  return true;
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

// Messages that blocks raised (AFGEN out of range): warnings, at the block's statement.
void ReportBlockEvents(ModelState& model, lang::DiagnosticSink& diags) {
  for (const stdlib::BlockEvent& e : model.block_events()) {
    diags.report(lang::DiagCode::TableRange, model.program().statements[e.statement].span, e.message);
  }
  model.block_events().clear();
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

// The first state that is not finite, or -1.
int NonFiniteState(const ModelState& model) {
  for (std::uint32_t i = 0; i < model.state_count(); ++i) {
    if (!std::isfinite(model.slots()[i])) return static_cast<int>(i);
  }
  return -1;
}

void ReportNonFinite(int state, double time, int run, const ModelState& model,
                     lang::DiagnosticSink& diags) {
  const Program& p = model.program();
  lang::SourceSpan span = p.statements[p.state_statements[state]].span;
  diags.report(lang::DiagCode::NonFiniteValue, span,
               fmt::format("integrator output {} became {} at TIME = {} in run {}; the run stops",
                           p.slots[state].name, FormatRoundTrip(model.slots()[state]),
                           FormatRoundTrip(time), run));
}

void ReportFault(const ModelState& model, int run, lang::DiagnosticSink& diags) {
  const ModelState::Fault& f = model.fault();
  const StatementInfo& s = model.program().statements[f.statement];
  diags.report(lang::DiagCode::NonFiniteValue, s.span,
               fmt::format("a GO TO loop ran {} times without ending, at TIME = {} in run {}; "
                           "the run stops",
                           kMaxBackwardJumps, FormatRoundTrip(f.time), run));
}

// One run's step loop; false if it failed.
bool Integrate(ModelState& model, Integrator& integrator, const TimerPlan& plan,
               const RunHeader& header, Observer& observer, lang::DiagnosticSink& diags,
               RunStats& stats) {
  const Program& p = model.program();
  const double h = plan.values.delt;
  for (long long n = 0;; ++n) {
    const double t = static_cast<double>(n) * h;
    model.system(SystemSlot::Time) = t;
    model.system(SystemSlot::Keep) = 1.0;
    if (!model.Run(p.step_start) || !model.Evaluate(t, true)) break;
    bool print_point = n % plan.print_every == 0 || n == plan.steps;
    bool save_point = n % plan.save_every == 0 || n == plan.steps;
    if (print_point || save_point) observer.Sample(header, t, model.slots(), print_point, save_point);
    if (n == plan.steps) return true;
    if (!integrator.Step(model, t, h)) break;
    ++stats.steps;
    if (!model.block_events().empty()) ReportBlockEvents(model, diags);
    if (int bad = NonFiniteState(model); bad >= 0) {
      ReportNonFinite(bad, static_cast<double>(n + 1) * h, header.run_number, model, diags);
      return false;
    }
  }
  ReportFault(model, header.run_number, diags);
  return false;
}

}  // namespace

RunStatus RunListing(const lang::Listing& listing, const Program& program,
                     const RunRequest& request, Observer& observer, lang::DiagnosticSink& diags,
                     RunStats* stats_out) {
  RunStats stats;
  ModelState model(program);
  RunStatus status = RunStatus::Ok;
  const int run_count = static_cast<int>(listing.runs.size());
  for (int r = 0; r < run_count && status == RunStatus::Ok; ++r) {
    std::vector<const lang::RunDeck*> decks = DecksUpTo(listing, r);
    RunHeader header = MakeHeader(decks, program);
    header.run_number = r + 1;
    header.run_count = run_count;
    lang::SourceSpan where = listing.runs[r].end_span;
    if (!ChooseMethod(decks, request, header.method, where, diags)) return RunStatus::InputError;
    TimerValues timer = ReadTimer(decks, request.overrides, diags);
    if (!PlanTimer(timer, where, header.timer, diags)) return RunStatus::InputError;
    std::unique_ptr<Integrator> integrator = MakeIntegrator(header.method, program.state_count);

    model.BeginRun(TablesFor(decks, program));
    ApplyData(listing.runs[r], program, model);
    ApplyOverrides(request, program, model);
    SetSystemValues(model, header.timer.values);
    observer.BeginRun(header);
    bool ok = model.Run(program.initial) && LoadInitialConditions(model);
    if (!ok) ReportFault(model, header.run_number, diags);
    ok = ok && Integrate(model, *integrator, header.timer, header, observer, diags, stats);
    if (ok && !model.Run(program.terminal)) {
      ReportFault(model, header.run_number, diags);
      ok = false;
    }
    if (!ok) status = RunStatus::RuntimeError;
    observer.EndRun(header);
    ++stats.runs;
  }
  stats.evaluations = model.evaluations();
  if (stats_out != nullptr) *stats_out = stats;
  return status;
}

}  // namespace intgrl::runtime
