// Planning the runs: one per deck, a family per list of values.
#include "runtime/run/run_plan.h"

#include <algorithm>

namespace intgrl::runtime {
namespace {

// The one item of a deck with a list of values, or null; a second one is an
// error ("Only one multiple PARAM statement can be used per simulation" [STEN]).
const lang::DataItem* FamilyItem(const lang::RunDeck& deck, lang::DiagnosticSink& diags) {
  const lang::DataItem* found = nullptr;
  for (const lang::DataCard& card : deck.data) {
    for (const lang::DataItem& item : card.items) {
      if (item.values.size() < 2) continue;
      if (found == nullptr) {
        found = &item;
        continue;
      }
      diags.report(lang::DiagCode::BadDataValue, item.list_span,
                   "only one list of values may make a family of runs; " + found->name +
                       " already does")
          .notes.push_back(lang::DiagNote{found->list_span, "the first list"});
    }
  }
  return found;
}

}  // namespace

std::vector<PlannedRun> PlanRuns(const lang::Listing& listing, lang::DiagnosticSink& diags) {
  std::vector<PlannedRun> plan;
  for (std::size_t d = 0; d < listing.runs.size(); ++d) {
    const lang::RunDeck& deck = listing.runs[d];
    PlannedRun run;
    run.deck = d;
    run.continues = deck.continues;
    const lang::DataItem* family = FamilyItem(deck, diags);
    if (family == nullptr) {
      plan.push_back(run);
      continue;
    }
    std::size_t count = family->values.size();
    if (count > kMaxFamilyValues) {
      diags.report(lang::Severity::Warning, lang::DiagCode::FamilyTooLong, family->list_span,
                   "ONLY FIRST 50 VALUES WILL BE USED: the list of " + family->name + " has " +
                       std::to_string(count) + " values");
      count = kMaxFamilyValues;
    }
    run.family = family;
    if (deck.continues) {
      diags.report(lang::Severity::Warning, lang::DiagCode::FamilyInContinue, family->list_span,
                   "ONLY LAST VALUE OF FAMILY USED FOR CONTIN RUN: a continued run is one run");
      run.member = count - 1;
      plan.push_back(run);
      continue;
    }
    for (std::size_t m = 0; m < count; ++m) {
      run.member = m;
      plan.push_back(run);
    }
  }
  return plan;
}

}  // namespace intgrl::runtime
