// Cards misspelt into statements.
//
// Blanks are insignificant, so `PARM MU=0.05` is the assignment PARMMU=0.05
// and `TIMR FINTIM=2.0` sets TIMRFINTIM: the value the author meant for MU
// or FINTIM is silently lost. A statement whose first letters are a card
// keyword, or a slip of one (lang/suggest.h), is marked here so that the
// parser and the checker can name the card it was probably meant to be.
#pragma once

#include <optional>
#include <string>

#include "lang/card_reader.h"

namespace intgrl::lang {

struct CardTypo {
  std::string keyword;  // the card it looks like: PARAM
  std::string written;  // the letters that look like it: PARM
  SourceSpan span;      // where they stand
  // The letters stand alone, followed by a blank and more text
  // (`PARM MU=.05`), not run into a name (`TIMRFINTIM=2.`).
  bool separate = false;
};

// The card keyword a statement card's first letters look like, if any. A
// card whose first word is a keyword is not a statement, so `written` is
// never a keyword itself unless it runs into the name after it.
std::optional<CardTypo> LooksLikeCard(const Card& card);

}  // namespace intgrl::lang
