// The FST dialect's front end: an FST listing to the Listing the checker
// reads, plus what FST adds (FstSetup). docs/fst.md describes the dialect.
//
//   cards (lang/card_reader) -> FST cards rewritten (fst_cards.h) -> deck
//   parser -> FORTRAN after STOP parsed (fortran.h) and inlined into the
//   CALLs (inline_calls.h) -> arrays, driver and weather added.
#pragma once

#include <set>
#include <string>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/fst/fst_setup.h"
#include "lang/parser.h"
#include "lang/source.h"

namespace intgrl::lang::fst {

// An FST listing: a .fst file name (any case), or a card only FST has
// (TRANSLATION_GENERAL, TRANSLATION_FSE, DEFINE_CALL, DEFINE_FUNCTION,
// WEATHER, ARRAY_SIZE, or STTIME on a TIMER card).
bool LooksLikeFst(const SourceFile& file);

// The PRINT names FST 3.00 shows in the first row of RES.DAT, the
// "initially known" ones: names on the listing's PARAM, INCON and CONST
// cards and variables set in INITIAL (not what WEATHER supplies).
std::set<std::string> InitiallyKnown(const Listing& listing, const FstSetup& setup);

Listing ParseFst(SourceManager& sources, std::uint32_t file_id, const ParseOptions& options, DiagnosticSink& diags,
                 FstSetup& setup);

}  // namespace intgrl::lang::fst
