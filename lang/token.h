// Tokens of FORTRAN expression text.
//
// Tokens point into the squeezed text of one card (see card_reader.h) by
// offset; the card's LocatedText turns an offset back into a source column.
#pragma once

#include <cstddef>
#include <string_view>

namespace intgrl::lang {

enum class TokenKind {
  Name,
  Integer,   // 10, 1000
  Real,      // 10., .5, 1.E-3, 1.5E+06, 2D0
  String,    // 'SEC'
  LParen,
  RParen,
  Comma,
  Equals,
  Plus,
  Minus,
  Star,
  Slash,
  Power,     // **
  Lt,
  Le,
  Eq,
  Ne,
  Gt,
  Ge,
  And,
  Or,
  Not,
  True,
  False,
  End,
  Error,
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;
  std::size_t offset = 0;  // into the card's squeezed text

  std::size_t end() const { return offset + text.size(); }
};

const char* TokenKindName(TokenKind kind);

}  // namespace intgrl::lang
