// Cards misspelt into statements: the keywords and the two shapes of slip.
#include "lang/card_typos.h"

#include <array>
#include <cctype>
#include <string_view>

#include "lang/suggest.h"

namespace intgrl::lang {
namespace {

// The cards a slip can turn into a statement that still parses or into
// one that does not (`CONTROL FINTIM=2.0, DELT=...`). END, SORT and the
// other short words are left out: too many names begin like them.
constexpr std::array<std::string_view, 30> kKeywords = {
    "PARAM",  "PARAMETER", "CONST",   "CONSTANT", "INCON",   "TIMER",   "CONTRL",  "PRINT",
    "SAVE",   "METHOD",    "OUTPUT",  "FINISH",   "RELERR",  "ABSERR",  "TABLE",   "FUNCTION",
    "FIXED",  "STORAGE",   "TITLE",   "LABEL",    "GRAPH",   "RANGE",   "PRTPLT",  "RENAME",
    "INITIAL", "DYNAMIC",  "DERIVATIVE", "TERMINAL", "NOSORT", "MACRO",
};

std::string Upper(std::string_view s) {
  std::string out;
  for (char c : s) out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// The nearest keyword to `word` within one slip (a missing, extra, wrong or
// swapped letter; none for words under four letters), or "".
std::string NearestKeyword(std::string_view word, bool exact_only) {
  if (word.size() < 4) return "";
  std::string best;
  int best_distance = exact_only ? 1 : 2;
  for (std::string_view k : kKeywords) {
    int d = EditDistance(word, k);
    if (d < best_distance) {
      best_distance = d;
      best = std::string(k);
    }
  }
  return best;
}

}  // namespace

std::optional<CardTypo> LooksLikeCard(const Card& card) {
  const std::string& t = card.raw.text;
  const std::size_t end = card.after_first_word;
  const std::size_t begin = end - card.first_word.size();
  std::size_t next = end;
  while (next < t.size() && t[next] == ' ') ++next;
  // `PARM MU=0.05`: a word, a blank, and a name (not '=': `PARM = 1` is a
  // plain assignment to PARM).
  if (next > end && next < t.size() && IsNameChar(t[next])) {
    std::string keyword = NearestKeyword(card.first_word, false);
    if (!keyword.empty() && keyword != card.first_word) {
      return CardTypo{keyword, card.first_word, card.raw.span(begin, end), true};
    }
  }
  // `TIMRFINTIM=2.0`: a keyword or a slip of one run into a name. The
  // keyword must leave at least two letters of name after it.
  const std::string word = Upper(card.first_word);
  for (std::string_view k : kKeywords) {
    for (std::size_t n = k.size() - 1; n <= k.size() + 1; ++n) {
      if (n + 2 > word.size()) break;
      std::string_view prefix = std::string_view(word).substr(0, n);
      // Exact for the four-letter SAVE; one slip for the longer words.
      int allowed = k.size() < 5 ? 0 : 1;
      if (EditDistance(prefix, k) <= allowed) {
        return CardTypo{std::string(k), std::string(prefix), card.raw.span(begin, begin + n), false};
      }
    }
  }
  return std::nullopt;
}

}  // namespace intgrl::lang
