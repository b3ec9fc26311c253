// The text of FORTRAN and FST statements (fortran_text.h).
#include "lang/fst/fortran_text.h"

#include <cctype>

namespace intgrl::lang::fst {
namespace {

// The first of `chars` at or after `from` that stands outside parentheses
// and quotes (the scan starts at depth 0, outside a string), or npos.
std::size_t FindTopLevel(std::string_view s, std::string_view chars, std::size_t from) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = from; i < s.size(); ++i) {
    const char c = s[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '(') {
      ++depth;
    } else if (c == ')') {
      --depth;
    } else if (depth == 0 && chars.find(c) != std::string_view::npos) {
      return i;
    }
  }
  return std::string_view::npos;
}

}  // namespace

std::vector<LocatedText> SplitTopLevel(const LocatedText& t, std::string_view seps) {
  std::vector<LocatedText> out;
  std::size_t begin = 0;
  for (std::size_t at; (at = FindTopLevel(t.text, seps, begin)) != std::string_view::npos; begin = at + 1) {
    out.push_back(t.substr(begin, at));
  }
  out.push_back(t.substr(begin));
  return out;
}

bool HasTopLevelEquals(std::string_view s) {
  // Not the = of FORTRAN 90's ==, /=, <=, >=.
  for (std::size_t at = 0; (at = FindTopLevel(s, "=", at)) != std::string_view::npos; ++at) {
    const char before = at > 0 ? s[at - 1] : ' ';
    const char after = at + 1 < s.size() ? s[at + 1] : ' ';
    if (after == '=') {
      ++at;
      continue;
    }
    if (before != '/' && before != '<' && before != '>') return true;
  }
  return false;
}

bool IsFortranName(std::string_view s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

bool IsQuotedString(std::string_view s) {
  if (s.size() < 2 || (s.front() != '\'' && s.front() != '"') || s.back() != s.front()) return false;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i] != s.front()) continue;
    if (s[i + 1] != s.front() || i + 2 == s.size()) return false;
    ++i;
  }
  return true;
}

}  // namespace intgrl::lang::fst
