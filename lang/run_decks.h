// Which data and control cards are in force for a run.
//
// Cards carry over from one run to the next (csmp-language.md 2.7): the
// PRINT list of run 1 still holds in run 3 unless a later card replaces it.
// RESET cancels output and finish specifications for the runs that follow.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lang/ast.h"

namespace intgrl::lang {

// The RESET item a name stands for (PRINT, OUTPUT, PRTPLT, PREPAR/PREPARE,
// FINISH, RANGE, LABEL, TITLE), if any.
std::optional<ResetKind> ResetKindOf(const std::string& name);

// Cancels the cards of `kind` in `deck` (those read so far). Cancelled
// PRINT and OUTPUT cards keep their place, with no names, so that the
// positions PAGE cards refer to stay valid.
void CancelCards(RunDeck& deck, ResetKind kind);

// Copies of decks 0..r with every card a RESET in a later deck (up to r)
// cancelled: the output, label, title and finish cards in force for the
// runs made from deck r.
std::vector<RunDeck> CardsInForce(const Listing& listing, std::size_t r);

}  // namespace intgrl::lang
