// The parser: cards -> Listing.
//
// Recognises each card by its first word (TITLE, PARAM, DYNAMIC, ...); every
// other card is a structure statement. It keeps going after an error and
// resynchronises at the next card, so one pass reports every error in a
// listing.
#pragma once

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/diagnostic.h"

namespace intgrl::lang {

struct ParseOptions {
  CardReaderOptions cards;
  NStarReading nstar = NStarReading::Increment;  // `n*v` in PARAM lists
};

Listing Parse(const SourceFile& file, const ParseOptions& options, DiagnosticSink& diags);
// The same, with INCLUDE cards read in place (lang/include_cards.h); the
// included files are added to `sources`.
Listing Parse(SourceManager& sources, std::uint32_t file_id, const ParseOptions& options,
              DiagnosticSink& diags);

// The same for cards already read (and rewritten) by a dialect's front end
// (lang/fst/): `cards` must come from `file`.
Listing ParseCards(const SourceFile& file, const std::vector<Card>& cards, const ParseOptions& options,
                   DiagnosticSink& diags);

}  // namespace intgrl::lang
