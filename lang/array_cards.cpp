// STORAGE, TABLE, MEMORY/HISTORY and element references (array_cards.h).
#include "lang/array_cards.h"

#include <charconv>
#include <cstring>
#include <string>

#include "lang/limits.h"

namespace intgrl::lang {
namespace {

// The largest array intgrl accepts (lang/limits.h).
constexpr long kMaxArrayLength = static_cast<long>(kMaxArrayElements);

SourceSpan Join(SourceSpan first, SourceSpan last) {
  SourceSpan s = first;
  if (last.loc.line == first.loc.line && last.loc.col >= first.loc.col) {
    s.length = last.loc.col + last.length - first.loc.col;
  }
  return s;
}

// A positive whole number: a subscript or a size.
bool ParseCount(TokenCursor& cur, long& value, const char* what) {
  const Token& t = cur.peek();
  if (t.kind != TokenKind::Integer) {
    cur.error(DiagCode::Syntax, std::string("expected ") + what + ", a whole number");
    return false;
  }
  value = std::stol(std::string(t.text.substr(0, 9)));
  cur.next();
  return true;
}

// NAME '(' size ')'
bool ParseDeclaration(TokenCursor& cur, ArrayDecl& decl) {
  const Token& name = cur.peek();
  if (name.kind != TokenKind::Name) {
    cur.error(DiagCode::Syntax, "expected an array name");
    return false;
  }
  cur.next();
  decl.name = std::string(name.text);
  decl.span = cur.span(name);
  if (!cur.accept(TokenKind::LParen)) return true;  // a name without a size
  long size = 0;
  if (!ParseCount(cur, size, "the number of elements")) return false;
  if (!cur.expect(TokenKind::RParen, "')' after the size")) return false;
  if (size < 1 || size > kMaxArrayLength) {
    cur.error_at(size < 1 ? DiagCode::BadStorage : DiagCode::ArrayTooLarge, name,
                 "an array has 1 to " + std::to_string(kMaxArrayLength) + " elements, not " +
                     std::to_string(size));
    return false;
  }
  decl.length = static_cast<int>(size);
  return true;
}

// table-values -> value { ',' value } ; value -> number | count '*' number
// (a count repeats the number, as in a FORTRAN DATA statement: the range
// says how many values there are, so repetition is the only reading that
// fills it). Stops before the next item (a name).
bool ParseTableValues(TokenCursor& cur, std::vector<double>& values) {
  do {
    if (cur.at(TokenKind::Name) || cur.at_end()) return true;  // the next item, or a trailing comma
    long repeat = 1;
    if (cur.at(TokenKind::Integer) && cur.peek(1).kind == TokenKind::Star) {
      ParseCount(cur, repeat, "a repeat count");
      cur.next();
    }
    double v = 0.0;
    bool is_integer = false;
    if (!ParseSignedNumber(cur, v, is_integer)) return false;
    if (repeat < 1 || repeat > kMaxArrayLength) {
      cur.error(DiagCode::BadTableEntry, "a repeat count is 1 to " + std::to_string(kMaxArrayLength));
      return false;
    }
    if (values.size() + static_cast<std::size_t>(repeat) > kMaxArrayElements) {
      cur.error(DiagCode::ArrayTooLarge,
                "one TABLE item gives at most " + std::to_string(kMaxArrayElements) + " values");
      return false;
    }
    values.insert(values.end(), static_cast<std::size_t>(repeat), v);
  } while (cur.accept(TokenKind::Comma));
  return true;
}

}  // namespace

std::string ElementName(const std::string& array, long index) {
  // Written into a buffer and made a string once: a large model names
  // hundreds of thousands of elements (a string appended to four times
  // took about 200 instructions a name).
  char text[64];
  if (array.size() + 24 > sizeof text) return array + "(" + std::to_string(index) + ")";
  std::memcpy(text, array.data(), array.size());
  char* end = text + array.size();
  *end++ = '(';
  end = std::to_chars(end, text + sizeof text - 1, index).ptr;
  *end++ = ')';
  return std::string(text, static_cast<std::size_t>(end - text));
}

// element-suffix -> '(' k ')' | '(' k1 '-' k2 ')'
bool ParseElementSuffix(TokenCursor& cur, const std::string& name, SourceSpan name_span,
                        std::vector<NameRef>& out) {
  cur.expect(TokenKind::LParen, "'('");
  long first = 0, last = 0;
  if (!ParseCount(cur, first, "an element number")) return false;
  last = first;
  if (cur.accept(TokenKind::Minus) && !ParseCount(cur, last, "the last element number")) return false;
  SourceSpan span = Join(name_span, cur.span(cur.peek()));
  if (!cur.expect(TokenKind::RParen, "')' after the element numbers")) return false;
  if (first < 1 || last < first || last > kMaxArrayLength) {
    cur.diags().report(DiagCode::SubscriptRange, span,
                       "the element range of " + name + " must run upwards from 1 or more");
    return false;
  }
  // `out` holds what the card named so far: its ranges together stay within
  // the limit, so a short card cannot stand for millions of names.
  if (out.size() + static_cast<std::size_t>(last - first + 1) > kMaxArrayElements) {
    cur.diags().report(DiagCode::ArrayTooLarge, span,
                       "one card names at most " + std::to_string(kMaxArrayElements) + " array elements");
    return false;
  }
  for (long k = first; k <= last; ++k) out.push_back(NameRef{ElementName(name, k), span});
  return true;
}

// storage-card -> NAME '(' size ')' { ',' NAME '(' size ')' }
std::vector<ArrayDecl> ParseStorageCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  std::vector<ArrayDecl> out;
  TokenCursor cur(card.Squeezed(begin), diags);
  do {
    ArrayDecl decl;
    if (!ParseDeclaration(cur, decl)) return out;
    if (decl.length == 0) {
      diags.report(DiagCode::BadStorage, decl.span, "STORAGE needs the number of elements: " +
                                                        decl.name + "(n)");
      return out;
    }
    out.push_back(decl);
  } while (cur.accept(TokenKind::Comma));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected ',' between the arrays");
  return out;
}

// memory-card -> NAME [ '(' size ')' ] { ',' NAME [ '(' size ')' ] }
std::vector<MemoryDecl> ParseMemoryCard(bool history, const Card& card, std::size_t begin,
                                        DiagnosticSink& diags) {
  std::vector<MemoryDecl> out;
  TokenCursor cur(card.Squeezed(begin), diags);
  do {
    MemoryDecl decl{history, {}};
    if (!ParseDeclaration(cur, decl.item)) return out;
    out.push_back(decl);
  } while (cur.accept(TokenKind::Comma));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected ',' between the names");
  return out;
}

// table-card -> item { ',' item } ; item -> NAME element-suffix '=' table-values
// Message 107 (ERROR IN TABLE ENTRY) when the values do not fill the elements.
DataCard ParseTableCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  DataCard out{DataKind::Table, card.raw.span(begin - card.first_word.size(), begin), {}};
  TokenCursor cur(card.Squeezed(begin), diags);
  do {
    if (cur.at_end() && !out.items.empty()) break;
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name || cur.peek(1).kind != TokenKind::LParen) {
      cur.error(DiagCode::BadTableEntry, "expected an array element, A(3)=..., or a range, A(1-5)=...");
      return out;
    }
    cur.next();
    std::vector<NameRef> elements;
    if (!ParseElementSuffix(cur, std::string(name.text), cur.span(name), elements)) return out;
    if (!cur.expect(TokenKind::Equals, "'=' after the element")) return out;
    if (out.items.size() + elements.size() > kMaxArrayElements) {
      diags.report(DiagCode::ArrayTooLarge, elements.front().span,
                   "one TABLE card fills at most " + std::to_string(kMaxArrayElements) + " elements");
      return out;
    }
    std::vector<double> values;
    if (!ParseTableValues(cur, values)) return out;
    if (values.size() != elements.size()) {
      diags.report(DiagCode::BadTableEntry, elements.front().span,
                   std::to_string(elements.size()) + " element" + (elements.size() == 1 ? "" : "s") +
                       " but " + std::to_string(values.size()) + " value" +
                       (values.size() == 1 ? "" : "s"));
      return out;
    }
    for (std::size_t i = 0; i < elements.size(); ++i) {
      out.items.push_back(DataItem{elements[i].name, elements[i].span, {values[i]}, false, {}});
    }
  } while (!cur.at_end() && (cur.at(TokenKind::Name) || cur.accept(TokenKind::Comma)));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected ',' between the TABLE items");
  return out;
}

}  // namespace intgrl::lang
