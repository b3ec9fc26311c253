// The Interpreter: the pipeline from source text to a runnable Program.
//
//   SourceFile -> cards -> Listing -> CheckedModel -> sorted -> Program -> runs
// Each stage reports into the session's DiagnosticSink; the pipeline stops
// after the first stage that reported an error, and a model with errors is
// never run.
#include "runtime/api/interpreter.h"

#include <algorithm>

#include <fmt/format.h>

#include "lang/expand_blocks.h"
#include "lang/fst/csmp_subprograms.h"
#include "lang/fst/fst_front_end.h"
#include "lang/macro.h"
#include "lang/parser.h"
#include "lang/probe_parser.h"
#include "lang/run_decks.h"
#include "lang/sort.h"
#include "runtime/api/check_overrides.h"
#include "runtime/api/data_variables.h"
#include "runtime/plot/graph_spec.h"
#include "runtime/solve/step_control.h"
#include "runtime/compile/compile.h"
#include "runtime/compile/optimize.h"
#include "runtime/run/timer.h"
#include "runtime/methods/method_names.h"
#include "runtime/methods/method_table.h"

namespace intgrl {

Interpreter::Interpreter(Options options) : options_(std::move(options)) {}
Interpreter::~Interpreter() = default;

bool Interpreter::LoadFile(const std::string& path) {
  std::string error;
  std::uint32_t id = sources_.load(path, error);
  if (id == 0) {
    file_unreadable_ = true;
    diags_.report(lang::DiagCode::FileUnreadable, {}, "cannot read " + path + ": " + error);
    return false;
  }
  return Build(id);
}

bool Interpreter::LoadString(const std::string& name, const std::string& text) {
  return Build(sources_.add(name, text));
}

// The listing read by its dialect's front end: FST's (lang/fst/) for a
// .fst file, FST-only cards or --dialect fst; CSMP III's and DSL/VS's else.
void Interpreter::ParseListing(std::uint32_t file_id) {
  const lang::SourceFile& file = *sources_.file(file_id);
  lang::ParseOptions parse_options;
  parse_options.cards.truncate_at_72 = options_.truncate_at_72;
  parse_options.nstar = options_.nstar;
  if (options_.dialect == lang::Dialect::Fst ||
      (options_.dialect == lang::Dialect::Auto && lang::fst::LooksLikeFst(file))) {
    fst_ = std::make_unique<lang::fst::FstSetup>();
    listing_ = std::make_unique<lang::Listing>(lang::fst::ParseFst(sources_, file_id, parse_options, diags_, *fst_));
    return;
  }
  // '!' comments: DSL/VS and intgrl's own decks; a strict CSMP III deck
  // keeps FORTRAN IV's rules ('!' is an illegal character there).
  parse_options.cards.bang_comments =
      options_.dialect == lang::Dialect::DslVs ||
      (options_.dialect == lang::Dialect::Auto && lang::HasDslVsOrIntgrlCards(file));
  listing_ = std::make_unique<lang::Listing>(lang::Parse(sources_, file_id, parse_options, diags_));
  lang::fst::AddCsmpSubprograms(*listing_, file, diags_, csmp_writes_);
}

bool Interpreter::Build(std::uint32_t file_id) {
  ParseListing(file_id);
  const lang::Dialect dialect = fst_ ? lang::Dialect::Fst : options_.dialect;
  CheckMethodCards();
  if (diags_.has_errors()) return false;
  for (std::size_t k = 0; k < options_.probes.size(); ++k) {
    const lang::Probe probe{lang::ProbeName(k), sources_.add(options_.probe_source, options_.probes[k])};
    probe_names_.push_back(probe.name);
    lang::AddProbe(*listing_, probe, sources_, diags_);
  }
  if (diags_.has_errors()) return false;
  plan_ = runtime::PlanRuns(*listing_, diags_);
  if (diags_.has_errors()) return false;
  lang::ExpandMacros(*listing_, names_, diags_);
  if (diags_.has_errors()) return false;
  lang::ExpandBlocks(*listing_, names_, diags_);
  if (diags_.has_errors()) return false;
  model_ = std::make_unique<lang::CheckedModel>(lang::Check(*listing_, dialect, diags_));
  if (diags_.has_errors()) return false;
  if (!lang::SortModel(*model_, diags_) || diags_.has_errors()) return false;
  CheckOverrides();
  FindHeldPerDelt();
  // --werror: the warnings so far (the listing's; run-time ones come later).
  if (options_.werror) diags_.PromoteWarnings();
  if (diags_.has_errors()) return false;
  runtime::CompileOptions compile_options;
  compile_options.hex_float = options_.ibm_float;
  compile_options.float32 = options_.float32 && !options_.ibm_float;
  compile_options.impuls_times_are_events = runtime::DefaultStepControl().impuls_times_are_events;
  compile_options.time_events = fst_ == nullptr;
  program_ = std::make_unique<runtime::Program>(runtime::Compile(*model_, diags_, compile_options));
  if (diags_.has_errors()) return false;
  if (!compile_options.hex_float && !compile_options.float32) runtime::Optimize(*program_);
  if (program_->find(lang::kDebugFlag) < program_->slot_count) {
    debug_ = std::make_unique<runtime::DebugLayout>(runtime::MakeDebugLayout(*model_, *program_));
  }
  runtime::CardReading reading;
  if (fst_) {
    reading.start_time = fst_->sttime.value_or(0.0);
    reading.data_of_every_deck = true;
  }
  card_specs_ = runtime::ReadRunSpecs(*listing_, *program_, plan_, diags_, reading);
  specs_ = runtime::FinishRunSpecs(card_specs_, runtime::RunOverrides{options_.overrides, options_.method},
                                   *program_, diags_);
  ReadOutputSpecs();
  if (options_.werror) diags_.PromoteWarnings();  // those of the run specifications
  return !diags_.has_errors();
}

// What the writers need of each run specification: the print-plots, RANGE
// names and graphs of the cards in force (RESET applied), read and checked
// now so that a misnamed GRAPH variable is reported by `check` too.
void Interpreter::ReadOutputSpecs() {
  const std::string& time_name = program_->system_name(runtime::SystemSlot::Time);
  auto known = [&](const std::string& n) { return n == time_name || program_->find(n) < program_->slot_count; };
  for (const runtime::RunSpec& spec : specs_) {
    const std::vector<lang::RunDeck> cards = lang::CardsInForce(*listing_, spec.deck);
    std::vector<const lang::RunDeck*> in_force;
    for (const lang::RunDeck& d : cards) in_force.push_back(&d);
    print_plots_.push_back(runtime::OutputRequests(in_force, time_name));
    std::vector<std::string> names;
    for (const lang::RunDeck& d : cards) {
      for (const lang::NameListCard& card : d.ranges) {
        for (const lang::NameRef& n : card.names) {
          if (std::find(names.begin(), names.end(), n.name) == names.end()) names.push_back(n.name);
        }
      }
    }
    ranges_.push_back(std::move(names));
    graphs_.graph_cards.push_back(runtime::KnownVariablesOnly(runtime::ReadGraphSpecs(cards, diags_), known, diags_));
    graphs_.output_cards.push_back(
        runtime::KnownVariablesOnly(runtime::OutputCardGraphs(cards, time_name), known, diags_));
  }
  std::vector<std::string> set_names;
  for (const auto& [name, value] : options_.overrides) set_names.push_back(name);
  parameters_ = runtime::DataVariables(*listing_, *program_, set_names);
}

void Interpreter::CheckOverrides() { runtime::CheckOverrides(options_.overrides, *listing_, *model_, diags_); }

// A METHOD card naming no method is an error of the listing, found before any
// run (`check` reports it), on every card, also one a later card or
// --method replaces. CENTRL is a CSMP method intgrl cannot run: the run
// specifications say so (runtime/run/run_specs.cpp).
void Interpreter::CheckMethodCards() {
  for (const lang::RunDeck& deck : listing_->runs) {
    for (const lang::MethodCard& m : deck.methods) {
      if (m.name.empty() || !runtime::WhyNotRun(m.name).empty() || runtime::FindMethod(m.name) != nullptr) continue;
      diags_.report(lang::DiagCode::UnknownMethod, m.span, "METHOD " + runtime::UnknownMethodMessage(m.name));
    }
  }
}

// DSL/VS: the DYNAMIC statements (run once per step) whose outputs the
// DERIVATIVE statements read; the run notes them under a variable-step
// method (runtime/run/run.cpp, W1085).
void Interpreter::FindHeldPerDelt() {
  std::vector<bool> read(model_->symbols.size(), false);
  for (const lang::CheckedSection& section : model_->phase(lang::Phase::Derivative)) {
    for (const lang::SortUnit& unit : section.units) {
      for (int u : unit.uses) read[u] = true;
    }
  }
  for (const lang::CheckedSection& section : model_->phase(lang::Phase::StepStart)) {
    for (const lang::SortUnit& unit : section.units) {
      for (const lang::Stmt* s : unit.statements) {
        bool feeds = false;
        for (const lang::Target& t : s->targets) {
          int id = model_->find(t.name);
          feeds = feeds || (id >= 0 && read[id]);
        }
        if (!feeds) continue;
        if (held_count_++ == 0) held_per_delt_ = s->span;
      }
    }
  }
}

runtime::RunRequest Interpreter::MakeRequest() const {
  runtime::RunRequest request;
  request.tier = options_.tier;
  request.jit.code_cache = options_.code_cache;
  request.limits = options_.limits;
  request.debug = debug_.get();
  request.output_evaluation = model_->dialect == lang::Dialect::Csmp3;
  request.held_per_delt = held_per_delt_;
  request.held_count = held_count_;
  request.finish_at_steps = fst_ != nullptr;
  // The text of the FORTRAN subprograms' WRITE and PRINT statements.
  request.writes = fst_ != nullptr ? &fst_->writes : &csmp_writes_;
  return request;
}

runtime::RunStatus Interpreter::Run(runtime::Observer& observer, runtime::RunStats* stats) {
  return runtime::RunSpecs(*program_, specs_, MakeRequest(), observer, diags_, stats);
}

int Interpreter::planned_runs() const {
  if (program_ && program_->find(lang::kRerunFlag) < program_->slot_count) return 0;
  return static_cast<int>(plan_.size());
}

std::string Interpreter::RenderDiagnostics() const {
  std::string out;
  for (const lang::Diagnostic& d : diags_.all()) out += lang::Render(d, sources_);
  return out;
}

namespace {

// A statement made by expanding a macro shows the body's text (its location
// is in the body); the note says which use made it and what it sets there,
// so that the copies of one body line can be told apart.
std::string ExpansionNote(const lang::Stmt& s) {
  if (!s.expanded_at.loc.valid()) return "";
  std::string sets;
  for (const lang::Target& t : s.targets) sets += (sets.empty() ? "" : ",") + t.name;
  return fmt::format("    (expanded at {}:{}{})", s.expanded_at.loc.line, s.expanded_at.loc.col,
                     sets.empty() ? "" : "; sets " + sets);
}

}  // namespace

std::string Interpreter::DumpSorted() const {
  std::string out;
  for (int p = 0; p < lang::kPhaseCount; ++p) {
    auto phase = static_cast<lang::Phase>(p);
    const auto& sections = model_->phase(phase);
    if (sections.empty()) continue;
    // Without a DERIVATIVE card (every CSMP III deck) DYNAMIC is the section
    // evaluated at every derivative evaluation, and the dump calls it that.
    const bool dynamic = phase == lang::Phase::Derivative && !listing_->has_derivative;
    out += fmt::format("{}\n", dynamic ? "DYNAMIC" : lang::PhaseName(phase));
    for (const lang::CheckedSection& section : sections) {
      out += section.sorted ? "  SORT\n" : "  NOSORT\n";
      for (const lang::SortUnit& unit : section.units) {
        for (const lang::Stmt* s : unit.statements) {
          out += fmt::format("    {:>4}:{:<3} {}{}\n", s->span.loc.line, s->span.loc.col, s->text,
                             ExpansionNote(*s));
        }
      }
    }
  }
  return out;
}

}  // namespace intgrl
