// The runs a listing makes, in order (csmp-language.md 2.7).
//
// Each deck (the cards up to an END or CONTINUE) makes one run, or, when one
// of its PARAM/CONST/INCON items has a list of values, a family of runs, one
// per value. A deck closed by CONTINUE goes on with the run before it.
// CALL RERUN in TERMINAL repeats a run at run time; that is not planned here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"

namespace intgrl::runtime {

// Message 124: at most 50 values in a family.
constexpr std::size_t kMaxFamilyValues = 50;

struct PlannedRun {
  std::size_t deck = 0;      // listing.runs index: the cards up to it are in force
  bool continues = false;    // goes on from where the run before stopped
  // A member of a family: the item with the list, and which of its values.
  const lang::DataItem* family = nullptr;
  std::size_t member = 0;
};

// The runs of `listing`. Reports a deck with more than one list of values
// (only one multiple PARAM per simulation), lists longer than 50 (message
// 124: only the first 50 are used) and a list in a CONTINUE deck (message
// 128: only its last value is used).
std::vector<PlannedRun> PlanRuns(const lang::Listing& listing, lang::DiagnosticSink& diags);

}  // namespace intgrl::runtime
