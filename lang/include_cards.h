// INCLUDE 'path': the cards of another file, read in place.
//
// intgrl's own card (no CSMP has it), so that one file of shared MACROs,
// a friction model say, serves many models. The path is relative to the
// file whose card names it. A file that includes itself, directly or
// through others, and a file that cannot be read are located errors (E1084)
// at the path; diagnostics inside an included file point at its own lines,
// and the renderer adds `included from file:line` (lang/diagnostic.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "lang/card_reader.h"
#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::lang {

struct Deck {
  std::vector<Card> cards;
  bool has_include = false;  // some INCLUDE card was read
};

// The cards of file `file_id` with each INCLUDE card replaced by the cards
// of the file it names (loaded into `sources`).
Deck ReadDeck(SourceManager& sources, std::uint32_t file_id, const CardReaderOptions& options,
              DiagnosticSink& diags);

}  // namespace intgrl::lang
