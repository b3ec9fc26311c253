// The Interpreter: the pipeline from source text to a runnable Program.
//
//   SourceFile -> cards -> Listing -> CheckedModel -> sorted -> Program -> runs
// Each stage reports into the session's DiagnosticSink; the pipeline stops
// after the first stage that reported an error, and a model with errors is
// never run.
#include "intgrl/intgrl.h"

#include <fmt/format.h>

#include "lang/expand_blocks.h"
#include "lang/macro.h"
#include "lang/parser.h"
#include "lang/sort.h"
#include "runtime/compile/compile.h"
#include "runtime/compile/optimize.h"
#include "runtime/run/timer.h"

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

bool Interpreter::Build(std::uint32_t file_id) {
  lang::ParseOptions parse_options;
  parse_options.cards.truncate_at_72 = options_.truncate_at_72;
  parse_options.nstar = options_.nstar;
  listing_ = std::make_unique<lang::Listing>(lang::Parse(*sources_.file(file_id), parse_options, diags_));
  if (diags_.has_errors()) return false;
  plan_ = runtime::PlanRuns(*listing_, diags_);
  if (diags_.has_errors()) return false;
  lang::ExpandMacros(*listing_, names_, diags_);
  if (diags_.has_errors()) return false;
  lang::ExpandBlocks(*listing_, names_, diags_);
  if (diags_.has_errors()) return false;
  model_ = std::make_unique<lang::CheckedModel>(lang::Check(*listing_, options_.dialect, diags_));
  if (diags_.has_errors()) return false;
  if (!lang::SortModel(*model_, diags_) || diags_.has_errors()) return false;
  CheckOverrides();
  if (diags_.has_errors()) return false;
  runtime::CompileOptions compile_options;
  compile_options.hex_float = options_.ibm_float;
  program_ = std::make_unique<runtime::Program>(runtime::Compile(*model_, diags_, compile_options));
  if (!options_.ibm_float) runtime::Optimize(*program_);
  if (program_->find(lang::kDebugFlag) < program_->slot_count) {
    debug_ = std::make_unique<runtime::DebugLayout>(runtime::MakeDebugLayout(*model_, *program_));
  }
  return !diags_.has_errors();
}

// --set may name a data-card value, a timer value, or a name the listing
// reads but never sets. Anything a statement computes would be overwritten.
// Timer values go by the listing's names: after RENAME FINTIM=FTIME it is
// --set FTIME=2, as on the TIMER card, and FINTIM is an ordinary name (a
// PARAM FINTIM of the listing could be set by it).
void Interpreter::CheckOverrides() {
  for (const auto& [name, value] : options_.overrides) {
    if (runtime::IsTimerName(name, model_->system_names)) continue;
    int id = model_->find(name);
    if (id < 0) {
      lang::Diagnostic& d = diags_.report(lang::DiagCode::UnknownOverride, {},
                                          "--set " + name + ": the listing has no variable of that name");
      if (const lang::RenameItem* r = RenameOf(name)) {
        d.notes.push_back(lang::DiagNote{r->from.span, "RENAME calls " + name + " " + r->to.name +
                                                           " in this listing: --set " + r->to.name + "=..."});
      }
      continue;
    }
    const lang::Symbol& s = model_->symbols[id];
    bool settable = s.kind == lang::SymbolKind::Data || s.kind == lang::SymbolKind::Predefined ||
                    (s.kind == lang::SymbolKind::Variable && !s.assigned);
    if (settable) continue;
    lang::Diagnostic& d = diags_.report(
        lang::DiagCode::UnknownOverride, {},
        "--set " + name + ": " + name +
            (s.kind == lang::SymbolKind::State ? " is an integrator output; set its initial condition instead"
                                               : " is computed by the listing, so a value set before the run would be overwritten"));
    if (s.first_def.loc.valid()) d.notes.push_back(lang::DiagNote{s.first_def, name + " is set here"});
  }
}

// The RENAME item that gave system variable `name` another name, or null.
const lang::RenameItem* Interpreter::RenameOf(const std::string& name) const {
  for (const lang::RenameItem& r : listing_->renames) {
    if (r.from.name == name) return &r;
  }
  return nullptr;
}

runtime::RunStatus Interpreter::Run(runtime::Observer& observer, runtime::RunStats* stats) {
  runtime::RunRequest request;
  request.overrides = options_.overrides;
  request.method = options_.method;
  request.tier = options_.tier;
  request.limits = options_.limits;
  request.plan = plan_;
  request.debug = debug_.get();
  request.output_evaluation = model_->dialect == lang::Dialect::Csmp3;
  return runtime::RunListing(*listing_, *program_, request, observer, diags_, stats);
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
