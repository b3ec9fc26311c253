// CHARACTER values in the FORTRAN subprograms after STOP (docs/fst.md).
//
// The register code holds doubles, so a CHARACTER*n value is n slots of a
// STORAGE array, one character code (a byte, 0-255) each, and every length
// is known when a subprogram's copy is made (an assumed length, *(*), is
// the actual argument's). The statement parser knows no strings, so before
// a statement is parsed its character syntax is rewritten into calls it
// reads, which the inliner (fortran_characters.cpp) turns into operations
// on the characters:
//   'text'      ZZSTR(n, c1, ..., cn)   the codes of the string
//   S(i:j)      ZZSUB(S, i, j)          S(:j) is ZZSUB(S, 1, j), S(i:) ZZSUB(S, i, ZZEND)
//   A // B      ZZCAT(A, B)             (the operands of // are primaries)
// and FORTRAN 90's relational operators ==, /=, <, <=, >, >= (for numbers
// too) are written .EQ., .NE., .LT., .LE., .GT., .GE.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/fst/fst_setup.h"

namespace intgrl::lang::fst {

inline constexpr const char* kStringCall = "ZZSTR";
inline constexpr const char* kSubstringCall = "ZZSUB";
inline constexpr const char* kConcatCall = "ZZCAT";
inline constexpr const char* kSubstringEnd = "ZZEND";

// The longest CHARACTER value: every operation on a value is an operation
// per character, so a bound keeps a statement's code finite (FORTRAN 77
// compilers had 32767; FST's models use tens).
inline constexpr long kMaxCharacterLength = 4096;
// INDEX(S, T) compares every position of S with T: at most this many pairs.
inline constexpr std::size_t kMaxIndexWork = 65536;

// The character codes of a quoted string's inside, its doubled quotes made single.
std::vector<double> StringCodes(std::string_view quoted);

// `t` (a squeezed statement) with its strings, substrings, concatenations
// and relational operators rewritten as above.
LocatedText RewriteCharacterSyntax(const LocatedText& t);

// Whether `e` (as parsed from the rewritten text) is a CHARACTER value in `sub`.
bool IsCharacterExpr(const Expr& e, const Subprogram& sub);

}  // namespace intgrl::lang::fst
