// The lexer for FORTRAN expressions.
#include "lang/lexer.h"

#include <array>
#include <cctype>
#include <string>

namespace intgrl::lang {
namespace {

struct DotOperator {
  std::string_view word;
  TokenKind kind;
};

constexpr std::array<DotOperator, 11> kDotOperators{{
    {"LT", TokenKind::Lt}, {"LE", TokenKind::Le}, {"EQ", TokenKind::Eq},
    {"NE", TokenKind::Ne}, {"GT", TokenKind::Gt}, {"GE", TokenKind::Ge},
    {"AND", TokenKind::And}, {"OR", TokenKind::Or}, {"NOT", TokenKind::Not},
    {"TRUE", TokenKind::True}, {"FALSE", TokenKind::False},
}};

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsAlpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool IsAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// The dotted operator starting at text[i] == '.', or End if there is none.
// Returns its length in `length`.
TokenKind MatchDotOperator(std::string_view text, std::size_t i, std::size_t& length) {
  std::size_t j = i + 1;
  while (j < text.size() && IsAlpha(text[j])) ++j;
  if (j >= text.size() || text[j] != '.' || j == i + 1) return TokenKind::End;
  std::string_view word = text.substr(i + 1, j - i - 1);
  for (const DotOperator& op : kDotOperators) {
    if (op.word == word) {
      length = j - i + 1;
      return op.kind;
    }
  }
  return TokenKind::End;
}

// Scans a FORTRAN number starting at i; returns its end and whether it is real.
std::size_t ScanNumber(std::string_view text, std::size_t i, bool& is_real) {
  is_real = false;
  while (i < text.size() && IsDigit(text[i])) ++i;
  std::size_t ignored = 0;
  if (i < text.size() && text[i] == '.' && MatchDotOperator(text, i, ignored) == TokenKind::End) {
    is_real = true;
    ++i;
    while (i < text.size() && IsDigit(text[i])) ++i;
  }
  if (i < text.size() && (text[i] == 'E' || text[i] == 'D')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (j < text.size() && IsDigit(text[j])) {
      while (j < text.size() && IsDigit(text[j])) ++j;
      is_real = true;
      i = j;
    }
  }
  return i;
}

TokenKind SingleCharKind(char c) {
  switch (c) {
    case '(': return TokenKind::LParen;
    case ')': return TokenKind::RParen;
    case ',': return TokenKind::Comma;
    case '=': return TokenKind::Equals;
    case '+': return TokenKind::Plus;
    case '-': return TokenKind::Minus;
    case '/': return TokenKind::Slash;
    default: return TokenKind::Error;
  }
}

}  // namespace

const char* TokenKindName(TokenKind kind) {
  switch (kind) {
    case TokenKind::Name: return "name";
    case TokenKind::Integer: return "integer";
    case TokenKind::Real: return "number";
    case TokenKind::String: return "string";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::Comma: return "','";
    case TokenKind::Equals: return "'='";
    case TokenKind::Plus: return "'+'";
    case TokenKind::Minus: return "'-'";
    case TokenKind::Star: return "'*'";
    case TokenKind::Slash: return "'/'";
    case TokenKind::Power: return "'**'";
    case TokenKind::Lt: return "'.LT.'";
    case TokenKind::Le: return "'.LE.'";
    case TokenKind::Eq: return "'.EQ.'";
    case TokenKind::Ne: return "'.NE.'";
    case TokenKind::Gt: return "'.GT.'";
    case TokenKind::Ge: return "'.GE.'";
    case TokenKind::And: return "'.AND.'";
    case TokenKind::Or: return "'.OR.'";
    case TokenKind::Not: return "'.NOT.'";
    case TokenKind::True: return "'.TRUE.'";
    case TokenKind::False: return "'.FALSE.'";
    case TokenKind::End: return "end of statement";
    case TokenKind::Error: return "illegal character";
  }
  return "token";
}

std::vector<Token> Lex(std::string_view text) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  auto emit = [&](TokenKind kind, std::size_t begin, std::size_t end) {
    tokens.push_back(Token{kind, text.substr(begin, end - begin), begin});
    i = end;
  };
  while (i < text.size()) {
    char c = text[i];
    std::size_t length = 0;
    if (IsAlpha(c)) {
      std::size_t j = i;
      // '_' as in FORTRAN 90 names (THETA_DOT): the checker refuses it in
      // a strict CSMP III deck (lang/sema.cpp).
      while (j < text.size() && (IsAlnum(text[j]) || text[j] == '_')) ++j;
      emit(TokenKind::Name, i, j);
    } else if (IsDigit(c) || (c == '.' && i + 1 < text.size() && IsDigit(text[i + 1]))) {
      bool is_real = false;
      std::size_t j = ScanNumber(text, i, is_real);
      emit(is_real ? TokenKind::Real : TokenKind::Integer, i, j);
    } else if (c == '.') {
      TokenKind kind = MatchDotOperator(text, i, length);
      emit(kind == TokenKind::End ? TokenKind::Error : kind, i, i + (length ? length : 1));
    } else if (c == '*') {
      bool power = i + 1 < text.size() && text[i + 1] == '*';
      emit(power ? TokenKind::Power : TokenKind::Star, i, i + (power ? 2 : 1));
    } else if (c == '\'' || c == '"') {
      std::size_t close = text.find(c, i + 1);
      emit(close == std::string_view::npos ? TokenKind::Error : TokenKind::String, i,
           close == std::string_view::npos ? text.size() : close + 1);
    } else {
      emit(SingleCharKind(c), i, i + 1);
    }
  }
  tokens.push_back(Token{TokenKind::End, text.substr(text.size()), text.size()});
  return tokens;
}

}  // namespace intgrl::lang
