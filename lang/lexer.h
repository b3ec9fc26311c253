// The lexer: squeezed statement text -> tokens.
//
// Input is blank-free and upper-case outside quotes (card_reader.h), as
// FORTRAN sees it. The one subtle rule is the dot: after digits, `.` starts a
// fraction unless it begins a dotted operator (`1.LT.2` is 1 .LT. 2, while
// `1.E5` is a number).
#pragma once

#include <string_view>
#include <vector>

#include "lang/token.h"

namespace intgrl::lang {

// Tokenises all of `text`; the last token is End. An illegal character
// yields an Error token and lexing goes on after it.
std::vector<Token> Lex(std::string_view text);

}  // namespace intgrl::lang
