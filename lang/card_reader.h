// The card reader: source lines -> cards (logical statements).
//
// CSMP input is a deck of 80-column cards. This stage drops comment cards
// (`*` in column 1, and `#` in column 1, the thesis's "line not used"), joins
// continuation cards (significant text ending in `...`), and remembers for
// every character of the joined text where it came from, so later stages can
// point at the original column of any token even across continuation cards.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::lang {

// Text with the source location of each character.
struct LocatedText {
  std::string text;
  std::vector<SourceLoc> locs;  // locs.size() == text.size()
  // Just after the last character: where a diagnostic at the end of the text
  // points, even when the text is empty (a PARAM card with nothing after it).
  SourceLoc end_loc;

  // The location of character `i`; the end of the text maps to `end_loc`.
  SourceLoc loc(std::size_t i) const;
  SourceSpan span(std::size_t begin, std::size_t end) const;
  LocatedText substr(std::size_t begin, std::size_t end = std::string::npos) const;
};

// `text` from character `begin` on with the blanks outside quotes removed
// and the letters outside quotes in upper case, each character keeping its
// location (blanks are insignificant in CSMP, DSL/VS and FST alike).
LocatedText Squeeze(const LocatedText& text, std::size_t begin = 0);

struct Card {
  // The joined significant text, continuation marks removed, blanks kept.
  LocatedText raw;

  // The first word (letters and digits up to a blank or other character),
  // upper-cased, and the position just after it in `raw`.
  std::string first_word;
  std::size_t after_first_word = 0;

  // `raw` from `begin` with blanks removed outside quoted strings and folded
  // to upper case outside quotes: FORTRAN's blank-insensitive statement text.
  LocatedText Squeezed(std::size_t begin = 0) const;
};

struct CardReaderOptions {
  // Ignore columns 73-80 (sequence numbers on punched decks).
  bool truncate_at_72 = false;
  // '!' starts a comment to the end of the line, outside quoted strings
  // (FORTRAN 90): DSL/VS decks and intgrl's own files, never strict CSMP III.
  bool bang_comments = false;
};

// Whether a deck is DSL/VS or intgrl's own by its cards, before they are
// read: a DERIVATIVE, CONTRL or SAVE card (the checker's rule for DSL/VS),
// or an INCLUDE card (intgrl's). Decides `bang_comments` for --dialect auto.
bool HasDslVsOrIntgrlCards(const SourceFile& file);

// Reads every card of a file. A continuation that runs off the end of the file
// is reported and the card kept as it is.
std::vector<Card> ReadCards(const SourceFile& file, const CardReaderOptions& options,
                            DiagnosticSink& diags);

}  // namespace intgrl::lang
