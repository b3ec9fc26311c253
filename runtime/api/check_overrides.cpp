#include "runtime/api/check_overrides.h"

#include "lang/suggest.h"
#include "runtime/run/run_spec.h"
#include "runtime/run/timer.h"

namespace intgrl::runtime {
namespace {

// The RENAME item that gave system variable `name` another name, or null.
const lang::RenameItem* RenameOf(const lang::Listing& listing, const std::string& name) {
  for (const lang::RenameItem& r : listing.renames) {
    if (r.from.name == name) return &r;
  }
  return nullptr;
}

// What --set may name: the data-card names, the timer values by the
// listing's names, RELERR and ABSERR.
std::vector<std::string> SettableNames(const lang::CheckedModel& model) {
  std::vector<std::string> names;
  for (int id = 0; id < static_cast<int>(model.symbols.size()); ++id) {
    if (model.symbols[static_cast<std::size_t>(id)].kind == lang::SymbolKind::Data) names.push_back(model.symbol_name(id));
  }
  for (const std::string& n : model.system_names) {
    if (IsTimerName(n, model.system_names)) names.push_back(n);
  }
  for (const char* n : kErrorBoundNames) names.emplace_back(n);
  return names;
}

}  // namespace

// --set may name a data-card value, a timer value, or a name the listing
// reads but never sets. Anything a statement computes would be overwritten.
// Timer values go by the listing's names: after RENAME FINTIM=FTIME it is
// --set FTIME=2, as on the TIMER card, and FINTIM is an ordinary name (a
// PARAM FINTIM of the listing could be set by it).
void CheckOverrides(const std::map<std::string, double>& overrides, const lang::Listing& listing,
                    const lang::CheckedModel& model, lang::DiagnosticSink& diags) {
  for (const auto& [name, value] : overrides) {
    if (IsTimerName(name, model.system_names) || IsErrorBoundName(name)) continue;
    int id = model.find(name);
    if (id < 0) {
      lang::Diagnostic& d = diags.report(lang::DiagCode::UnknownOverride, {},
                                          "--set " + name + ": the listing has no variable of that name" +
                                              lang::DidYouMean(name, SettableNames(model)));
      if (const lang::RenameItem* r = RenameOf(listing, name)) {
        d.notes.push_back(lang::DiagNote{r->from.span, "RENAME calls " + name + " " + r->to.name +
                                                           " in this listing: --set " + r->to.name + "=..."});
      }
      continue;
    }
    const lang::Symbol& s = model.symbols[id];
    bool settable = s.kind == lang::SymbolKind::Data || s.kind == lang::SymbolKind::Predefined ||
                    (s.kind == lang::SymbolKind::Variable && !s.assigned);
    if (settable) continue;
    lang::Diagnostic& d = diags.report(
        lang::DiagCode::UnknownOverride, {},
        "--set " + name + ": " + name +
            (s.kind == lang::SymbolKind::State ? " is an integrator output; set its initial condition instead"
                                               : " is computed by the listing, so a value set before the run would be overwritten"));
    if (s.first_def.loc.valid()) d.notes.push_back(lang::DiagNote{s.first_def, name + " is set here"});
  }
}

}  // namespace intgrl::runtime
