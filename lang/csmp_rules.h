// The limits of CSMP's own translator that a listing must keep, with their
// message numbers (csmp-language.md 2.6, 3). They are rules of the language,
// not limits of intgrl (those are in lang/limits.h).
#pragma once

#include <cstddef>

namespace intgrl::lang {

// Message 121: a number in a MACRO argument or an INTGRL initial condition
// has at most 12 characters.
inline constexpr std::size_t kMaxLiteralLength = 12;

// Message 138: a symbolic name has at most 6 characters. Checked in CSMP III
// decks only: no DSL/VS text was found, and its ACSL relatives allow longer
// names (csmp-language.md 9).
inline constexpr std::size_t kMaxNameLength = 6;

// Message 140: a structure statement has at most 8 continuation cards, a
// MACRO label (its MACRO card) at most 3.
inline constexpr int kMaxStatementContinuations = 8;
inline constexpr int kMaxMacroLabelContinuations = 3;

}  // namespace intgrl::lang
