// The FST cards of the model part (before STOP), rewritten into the CSMP
// cards the deck parser reads, and what only FST has recorded in FstSetup.
//
//   DEFINE_CALL, DEFINE_FUNCTION, TRANSLATION_GENERAL, WEATHER, ARRAY,
//   ARRAY_SIZE      recorded, not passed on
//   TIMER           STTIME and IPFORM recorded; the rest passed on
//   PARAM/PARAMETER/INCON/CONST   `;` read as `,`; array elements and slices
//                   (MNDAT(1)=1., MNDAT(6:NH)=999.) passed on as a TABLE card
//   FINISH cond    FINISH ZZFINk=0.5, ZZFINk computed in DYNAMIC (see below)
//   STOP           an END first if the last rerun block has none (RC-P)
//   CALL NAME(...)  a PROCEDURE outs=NAME(ins) card and an ENDPRO card, the
//                   outputs being the DEFINE_CALL's OUTPUT arguments; the body
//                   is the inlined subroutine (lang/fst/inline_calls.h)
// Every other card is passed on unchanged.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "lang/card_reader.h"
#include "lang/diagnostic.h"
#include "lang/fst/fst_setup.h"

namespace intgrl::lang::fst {

// One CALL of the model: the PROCEDURE card made for it starts at `at`.
struct CallSite {
  std::string name;
  SourceLoc at;
  SourceSpan span;
  std::vector<Target> args;  // the actual arguments: names, or ' and a STRING argument's text
};

struct RewrittenCards {
  std::vector<Card> cards;
  std::vector<CallSite> calls;
  // ARRAY X(1:N) with its size resolved through ARRAY_SIZE.
  std::vector<ArrayDecl> arrays;
  std::vector<DataItem> array_sizes;  // ARRAY_SIZE N=10: also a CONST of the model
  std::size_t stop_line = 0;          // the line of the STOP card; 0 if none
  // FINISH DVS > 2.: the statement ZZFINk = FCNSW(...) (1 when the condition
  // holds, else 0) for DYNAMIC, whose FINISH ZZFINk=0.5 card is passed on.
  std::vector<Card> finish_statements;
  // Each ZZFINk with its condition as written ("DVS > 2."), for the message
  // of the halt (FinishItem::condition).
  std::vector<std::pair<std::string, std::string>> finish_conditions;
};

// The keyword a card starts with, underscores included, upper-cased.
std::string FstKeyword(const Card& card);

RewrittenCards RewriteFstCards(const std::vector<Card>& cards, FstSetup& setup, DiagnosticSink& diags);

}  // namespace intgrl::lang::fst
