// The run specifications from the cards: the cards in force for each planned
// run (csmp-language.md 2.7: every deck up to the run's, values not changed
// carrying over), read once when the listing is loaded.
#include "runtime/run/run_specs.h"

#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <unordered_set>

#include <fmt/format.h>

#include "lang/run_decks.h"
#include "runtime/common/number_format.h"
#include "runtime/methods/method_names.h"
#include "runtime/solve/step_control.h"

namespace intgrl::runtime {
namespace {

// The decks whose data and control cards are in force for deck r: every
// deck up to it (RESET cancels output cards only, lang/run_decks.h).
std::vector<const lang::RunDeck*> DecksUpTo(const lang::Listing& listing, std::size_t r) {
  std::vector<const lang::RunDeck*> decks;
  for (std::size_t i = 0; i <= r; ++i) decks.push_back(&listing.runs[i]);
  return decks;
}

const lang::OutputCard* LastOutput(const std::vector<lang::RunDeck>& decks, lang::OutputKind kind) {
  const lang::OutputCard* last = nullptr;
  for (const lang::RunDeck& d : decks) {
    for (const lang::OutputCard& c : d.outputs) {
      if (c.kind == kind) last = &c;
    }
  }
  return last;
}

// The card's names that are not in `out` yet, in the card's order. A set
// answers "already there": a card may name 100,000 array elements.
void AddVariables(const lang::OutputCard* card, const Program& program,
                  std::vector<OutputVariable>& out) {
  if (card == nullptr) return;
  std::unordered_set<std::string> present;
  for (const OutputVariable& v : out) present.insert(v.name);
  for (const lang::NameRef& n : card->names) {
    if (present.insert(n.name).second) out.push_back(OutputVariable{n.name, program.find(n.name)});
  }
}

// The title and output variables from the cards in force, RESET applied:
// the last PRINT card's names, then the last SAVE card's and every OUTPUT
// card's that are not among them.
void ReadOutputs(const std::vector<lang::RunDeck>& cards, const Program& program, RunSpec& spec) {
  for (const lang::RunDeck& d : cards) {
    if (d.title) spec.title = *d.title;
  }
  AddVariables(LastOutput(cards, lang::OutputKind::Print), program, spec.print);
  spec.all = spec.print;
  AddVariables(LastOutput(cards, lang::OutputKind::Save), program, spec.all);
  for (const lang::RunDeck& d : cards) {
    for (const lang::OutputCard& c : d.outputs) {
      if (c.kind == lang::OutputKind::Output) AddVariables(&c, program, spec.all);
    }
  }
}

// The last METHOD card in force, if any.
void ReadMethodCard(const std::vector<const lang::RunDeck*>& decks, RunSpec& spec) {
  for (const lang::RunDeck* d : decks) {
    for (const lang::MethodCard& m : d->methods) {
      spec.method_name = m.name;
      spec.method_span = m.span;
    }
  }
}

// RELERR and ABSERR in force for every integrator: a named item sets that
// integrator's bound, an item without a name the default for the others
// (csmp-language.md 5.4). Later cards override earlier ones. Reports a name
// that is not an integrator output, and both bounds zero.
void ReadTolerances(const std::vector<const lang::RunDeck*>& decks, const Program& program,
                    const StepControl& control, Tolerances& tol, lang::DiagnosticSink& diags) {
  const std::uint32_t n = program.state_count;
  double defaults[2] = {control.default_relerr, control.default_abserr};
  lang::SourceSpan default_span[2] = {};  // the card that set each default, if any
  std::vector<double> given[2] = {std::vector<double>(n, -1.0), std::vector<double>(n, -1.0)};
  std::vector<lang::SourceSpan> given_span[2] = {std::vector<lang::SourceSpan>(n),
                                                 std::vector<lang::SourceSpan>(n)};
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
                   "RELERR and ABSERR of " + program.slot_name(i) +
                       " are both zero: no step could be accepted");
    }
  }
}

// The FUNCTION tables in force for a run: for each table the listing uses,
// its last FUNCTION card up to this run.
std::vector<stdlib::Table> ReadTables(const std::vector<const lang::RunDeck*>& decks,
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

// The data a run stores before INITIAL: the deck's data cards (the first
// member of a family only: PARAM values are set once [STEN 2.6], later
// members change the family's variable alone), then the family's value.
void ReadDeckData(const lang::RunDeck& deck, const Program& program, RunSpec& spec) {
  for (const lang::DataCard& card : deck.data) {
    for (const lang::DataItem& item : card.items) {
      std::uint32_t slot = program.find(item.name);
      if (slot < program.slot_count && !item.values.empty()) {
        spec.data.push_back(SlotValue{slot, DataValue(program, slot, item.values.front())});
      }
    }
  }
}

void ReadData(const lang::Listing& listing, const PlannedRun& run, const Program& program,
              const CardReading& reading, RunSpec& spec) {
  if (reading.data_of_every_deck && !run.continues) {
    for (std::size_t d = 0; d < run.deck; ++d) ReadDeckData(listing.runs[d], program, spec);
  }
  if (run.family == nullptr || run.member == 0 || run.continues) ReadDeckData(listing.runs[run.deck], program, spec);
  if (run.family == nullptr) return;
  spec.family_name = run.family->name;
  spec.family_value = run.family->values[run.member];
  spec.family_member = run.member;
  spec.family_span = run.family->span;
  std::uint32_t slot = program.find(run.family->name);
  if (slot < program.slot_count) spec.data.push_back(SlotValue{slot, DataValue(program, slot, spec.family_value)});
}

// The FINISH conditions in force (a later condition on the same variable
// replaces an earlier one); reports unknown names and more than 10
// conditions (message 123).
std::vector<FinishCondition> ReadFinish(const std::vector<const lang::RunDeck*>& decks,
                                        const Program& program, lang::DiagnosticSink& diags) {
  std::vector<FinishCondition> conditions;
  std::map<std::string, std::size_t> index;
  const lang::FinishItem* too_many = nullptr;
  for (const lang::RunDeck* d : decks) {
    for (const lang::FinishCard& card : d->finishes) {
      for (const lang::FinishItem& item : card.items) {
        std::uint32_t var = program.find(item.variable.name);
        std::uint32_t limit = item.limit_name.name.empty() ? UINT32_MAX : program.find(item.limit_name.name);
        if (var >= program.slot_count || (!item.limit_name.name.empty() && limit >= program.slot_count)) {
          const lang::NameRef& bad = var >= program.slot_count ? item.variable : item.limit_name;
          diags.report(lang::DiagCode::FinishUnknownName, bad.span,
                       "FINISH names " + bad.name + ", which the listing does not have");
          continue;
        }
        FinishCondition c;
        c.variable = var;
        c.limit_slot = limit;
        c.limit = item.value;
        c.span = item.variable.span;
        c.written = !item.condition.empty();
        c.text = c.written ? item.condition
                           : item.variable.name + "=" +
                                 (item.limit_name.name.empty() ? FormatRoundTrip(item.value) : item.limit_name.name);
        auto [it, inserted] = index.emplace(item.variable.name, conditions.size());
        if (inserted) {
          conditions.push_back(c);
          if (static_cast<int>(conditions.size()) > kMaxFinishConditions && too_many == nullptr) {
            too_many = &item;
          }
        } else {
          conditions[it->second] = c;
        }
      }
    }
  }
  if (too_many != nullptr) {
    diags.report(lang::DiagCode::TooManyFinish, too_many->variable.span,
                 fmt::format("more than {} FINISH conditions", kMaxFinishConditions));
  }
  return conditions;
}

// Moves the diagnostics of `from` into `into`, each once: the cards of a
// deck are in force for every later run, and a family's members share
// theirs, so the same problem is found once per run that reads the card.
void ReportOnce(const lang::DiagnosticSink& from, lang::DiagnosticSink& into) {
  std::set<std::tuple<int, std::uint32_t, std::uint32_t, std::uint32_t, std::string>> seen;
  for (const lang::Diagnostic& d : from.all()) {
    auto key = std::make_tuple(static_cast<int>(d.code), d.span.loc.file_id, d.span.loc.line, d.span.loc.col,
                               d.message);
    if (!seen.insert(key).second) continue;
    lang::Diagnostic& copy = into.report(d.severity, d.code, d.span, d.message);
    copy.notes = d.notes;
  }
}

RunSpec ReadRunSpec(const lang::Listing& listing, const Program& program, const PlannedRun& run,
                    const CardReading& reading, lang::DiagnosticSink& diags) {
  RunSpec spec;
  spec.start_time = reading.start_time;
  spec.deck = run.deck;
  spec.continues = run.continues;
  spec.end_span = listing.runs[run.deck].end_span;
  spec.method_span = spec.end_span;
  const std::vector<const lang::RunDeck*> decks = DecksUpTo(listing, run.deck);
  const std::vector<lang::RunDeck> cards = lang::CardsInForce(listing, run.deck);
  std::vector<const lang::RunDeck*> in_force;
  for (const lang::RunDeck& d : cards) in_force.push_back(&d);
  ReadOutputs(cards, program, spec);
  ReadMethodCard(decks, spec);
  spec.timer = ReadTimer(decks, {}, program.system_names(), diags);
  ReadTolerances(decks, program, DefaultStepControl(), spec.tolerances, diags);
  spec.finish = ReadFinish(in_force, program, diags);
  spec.tables = ReadTables(decks, program);
  ReadData(listing, run, program, reading, spec);
  return spec;
}

// The method a run uses: --method, else the last METHOD card in force, else
// the default (RKS, CSMP's).
void ChooseMethod(const RunOverrides& overrides, RunSpec& spec, lang::DiagnosticSink& diags) {
  if (!overrides.method.empty()) {
    spec.method_name = overrides.method;
    spec.method_span = spec.end_span;
  }
  if (spec.method_name.empty()) spec.method_name = std::string(DefaultMethod().name);
  spec.method = FindMethod(spec.method_name);
  if (spec.method == nullptr) {
    // --method is checked where it is given (the CLI: a usage error); a
    // library caller's unknown name has no place in the listing. A method
    // intgrl knows but does not run (CENTRL) says why, under its own name.
    const bool from_card = overrides.method.empty();
    const bool known_not_run = !WhyNotRun(spec.method_name).empty();
    const std::string message = UnknownMethodMessage(spec.method_name);
    diags.report(lang::DiagCode::UnknownMethod, from_card ? spec.method_span : lang::SourceSpan{},
                 known_not_run ? message : (from_card ? "METHOD " : "--method ") + message);
    return;
  }
  spec.method_name = std::string(spec.method->name);
}

// --set values that are not timer values, after the cards' data.
void ApplyDataOverrides(const RunOverrides& overrides, const Program& program, RunSpec& spec) {
  for (const auto& [name, value] : overrides.values) {
    if (IsTimerName(name, program.system_names()) || IsErrorBoundName(name)) continue;
    std::uint32_t slot = program.find(name);
    if (slot < program.slot_count) spec.data.push_back(SlotValue{slot, DataValue(program, slot, value)});
  }
}

// --set RELERR=... / ABSERR=...: the bound of every integrator, over the
// cards, as --set FINTIM replaces the TIMER card's value.
void ApplyErrorBoundOverrides(const RunOverrides& overrides, RunSpec& spec) {
  for (int kind = 0; kind < 2; ++kind) {
    auto it = overrides.values.find(kErrorBoundNames[kind]);
    if (it == overrides.values.end()) continue;
    std::vector<double>& bounds = kind == 0 ? spec.tolerances.relerr : spec.tolerances.abserr;
    bounds.assign(bounds.size(), it->second);
  }
}

// --set of a family variable: the family becomes one run with the value
// set (its first member's, which carries the deck's data cards), and a note
// at the family's card says so. False for the members dropped.
bool ReplaceSetFamily(const RunOverrides& overrides, RunSpec& spec, std::size_t members,
                      lang::DiagnosticSink& diags) {
  if (spec.family_name.empty()) return true;
  auto set = overrides.values.find(spec.family_name);
  if (set == overrides.values.end()) return true;
  if (spec.family_member != 0) return false;
  spec.family_set = true;
  spec.family_value = set->second;
  diags.report(lang::DiagCode::FamilyReplaced, spec.family_span,
               fmt::format("--set {0}={1} replaces the family of {2} values of {0} here: one run "
                           "with {0} = {1}",
                           spec.family_name, FormatRoundTrip(set->second), members));
  return true;
}

// How many runs the family of `spec` has among `specs` (its deck's).
std::size_t FamilySize(const std::vector<RunSpec>& specs, const RunSpec& spec) {
  std::size_t n = 0;
  for (const RunSpec& s : specs) n += s.deck == spec.deck && !s.family_name.empty() ? 1 : 0;
  return n;
}

}  // namespace

double DataValue(const Program& program, std::uint32_t slot, double v) {
  return program.slots[slot].integer ? std::trunc(v) : v;
}

std::vector<RunSpec> ReadRunSpecs(const lang::Listing& listing, const Program& program,
                                  const std::vector<PlannedRun>& plan, lang::DiagnosticSink& diags,
                                  const CardReading& reading) {
  std::vector<RunSpec> specs;
  specs.reserve(plan.size());
  lang::DiagnosticSink found;
  for (const PlannedRun& run : plan) specs.push_back(ReadRunSpec(listing, program, run, reading, found));
  ReportOnce(found, diags);
  return specs;
}

std::vector<RunSpec> FinishRunSpecs(const std::vector<RunSpec>& specs, const RunOverrides& overrides,
                                    const Program& program, lang::DiagnosticSink& diags) {
  std::vector<RunSpec> out;
  const lang::SystemNames names = program.system_names();
  lang::DiagnosticSink found;
  for (const RunSpec& card_spec : specs) {
    RunSpec spec = card_spec;
    if (!ReplaceSetFamily(overrides, spec, FamilySize(specs, card_spec), found)) continue;
    ChooseMethod(overrides, spec, found);
    ApplyErrorBoundOverrides(overrides, spec);
    ApplyTimerOverrides(spec.timer, overrides.values, names);
    ApplyDataOverrides(overrides, program, spec);
    // A CONTINUE run's timer depends on where the run before it stops: it is
    // planned when the run starts.
    if (!spec.continues) PlanTimer(spec.timer, spec.end_span, spec.plan, found, names, spec.start_time);
    out.push_back(std::move(spec));
  }
  ReportOnce(found, diags);
  return out;
}

}  // namespace intgrl::runtime
