// The text of FORTRAN and FST statements: what their readers share.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/card_reader.h"

namespace intgrl::lang::fst {

// Splits at the separators that stand outside parentheses and quotes (' and
// "); the piece after the last separator is always there, empty or not.
std::vector<LocatedText> SplitTopLevel(const LocatedText& t, std::string_view seps);

// Whether `s` has an `=` outside parentheses and quotes: an assignment, not
// a statement that starts with a keyword (WRITEX = 1, DO10I = 1.5). The =
// of ==, /=, <=, >= is not one.
bool HasTopLevelEquals(std::string_view s);

// A FORTRAN name: a letter, then letters, digits and underscores.
bool IsFortranName(std::string_view s);

// One quoted string ('...' or "..."), its inner quotes doubled: 'IT''S', not 'A'//'B'.
bool IsQuotedString(std::string_view s);

}  // namespace intgrl::lang::fst
