// The card reader: comments, continuation and blank handling.
#include "lang/card_reader.h"

#include <cctype>
#include <string>

#include "lang/limits.h"

namespace intgrl::lang {
namespace {

constexpr std::size_t kCardWidth = 72;

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Where the significant text of a line ends (trailing blanks dropped).
std::size_t SignificantEnd(std::string_view line) {
  std::size_t end = line.size();
  while (end > 0 && IsBlank(line[end - 1])) --end;
  return end;
}

bool EndsWithContinuation(std::string_view line, std::size_t end) {
  return end >= 3 && line.substr(end - 3, 3) == "...";
}

void Append(LocatedText& out, std::string_view line, std::size_t end, std::uint32_t file_id,
            std::uint32_t line_no) {
  for (std::size_t i = 0; i < end; ++i) {
    out.text += line[i] == '\t' ? ' ' : line[i];
    out.locs.push_back(SourceLoc{file_id, line_no, static_cast<std::uint32_t>(i + 1)});
  }
  out.end_loc = SourceLoc{file_id, line_no, static_cast<std::uint32_t>(end + 1)};
}

void FindFirstWord(Card& card) {
  const std::string& t = card.raw.text;
  std::size_t i = 0;
  while (i < t.size() && IsBlank(t[i])) ++i;
  std::size_t begin = i;
  while (i < t.size() && (std::isalnum(static_cast<unsigned char>(t[i])) || t[i] == '_')) ++i;
  card.first_word.clear();
  for (std::size_t k = begin; k < i; ++k) {
    card.first_word += static_cast<char>(std::toupper(static_cast<unsigned char>(t[k])));
  }
  card.after_first_word = i;
}

// lang/limits.h: a line longer than kMaxLineLength is reported and cut there.
std::string_view CheckLineLength(std::string_view line, const SourceFile& file, std::uint32_t n,
                                 DiagnosticSink& diags) {
  if (line.size() <= kMaxLineLength) return line;
  diags.report(DiagCode::LineTooLong,
               SourceSpan{SourceLoc{file.id(), n, static_cast<std::uint32_t>(kMaxLineLength + 1)}, 1},
               "line " + std::to_string(n) + " has " + std::to_string(line.size()) +
                   " characters; at most " + std::to_string(kMaxLineLength) + " are read");
  return line.substr(0, kMaxLineLength);
}

// lang/limits.h: a statement is at most kMaxStatementLength characters with
// its continuation cards; the rest is reported once and dropped.
bool StatementTooLong(const Card& card, std::size_t adding, DiagnosticSink& diags) {
  if (card.raw.text.size() + adding <= kMaxStatementLength) return false;
  std::size_t first = 0;
  while (first < card.raw.text.size() && IsBlank(card.raw.text[first])) ++first;
  diags.report(DiagCode::LineTooLong, card.raw.span(first, first + 1),
               "the statement starting here is longer than " + std::to_string(kMaxStatementLength) +
                   " characters with its continuation cards");
  return true;
}

// The first word of a line, upper-cased (for the line-level decisions).
std::string LineFirstWord(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && IsBlank(line[i])) ++i;
  std::string word;
  while (i < line.size() && std::isalnum(static_cast<unsigned char>(line[i]))) {
    word += static_cast<char>(std::toupper(static_cast<unsigned char>(line[i++])));
  }
  return word;
}

// FORTRAN 90's end-of-line comment: the line up to a '!' outside quoted
// strings. TITLE and LABEL text is free text and keeps its '!'.
std::string_view WithoutBangComment(std::string_view line, bool continuing) {
  if (!continuing) {
    std::string first = LineFirstWord(line);
    if (first == "TITLE" || first == "LABEL") return line;
  }
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '!') {
      return line.substr(0, i);
    }
  }
  return line;
}

}  // namespace

bool HasDslVsOrIntgrlCards(const SourceFile& file) {
  for (std::uint32_t n = 1; n <= file.line_count(); ++n) {
    std::string_view line = file.line(n);
    if (!line.empty() && (line[0] == '*' || line[0] == '#')) continue;
    std::string first = LineFirstWord(line);
    if (first == "DERIVATIVE" || first == "CONTRL" || first == "SAVE" || first == "INCLUDE") return true;
  }
  return false;
}

SourceLoc LocatedText::loc(std::size_t i) const {
  if (i < locs.size()) return locs[i];
  if (end_loc.valid() || locs.empty()) return end_loc;
  SourceLoc last = locs.back();
  last.col += 1;
  return last;
}

SourceSpan LocatedText::span(std::size_t begin, std::size_t end) const {
  SourceLoc first = loc(begin);
  std::uint32_t length = 1;
  if (end > begin && end <= locs.size()) {
    SourceLoc last = locs[end - 1];
    // A span that crosses a continuation is underlined on its first line only.
    if (last.line == first.line && last.col >= first.col) length = last.col - first.col + 1;
  }
  return SourceSpan{first, length};
}

LocatedText LocatedText::substr(std::size_t begin, std::size_t end) const {
  LocatedText out;
  out.end_loc = loc(text.size());
  if (begin >= text.size()) return out;
  if (end > text.size()) end = text.size();
  out.text = text.substr(begin, end - begin);
  out.locs.assign(locs.begin() + static_cast<std::ptrdiff_t>(begin),
                  locs.begin() + static_cast<std::ptrdiff_t>(end));
  out.end_loc = loc(end);
  return out;
}

LocatedText Squeeze(const LocatedText& text, std::size_t begin) {
  LocatedText out;
  char quote = 0;
  for (std::size_t i = begin; i < text.text.size(); ++i) {
    char c = text.text[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (IsBlank(c)) {
      continue;
    } else {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    out.text += c;
    out.locs.push_back(text.locs[i]);
  }
  out.end_loc = text.loc(text.text.size());
  return out;
}

LocatedText Card::Squeezed(std::size_t begin) const { return Squeeze(raw, begin); }

std::vector<Card> ReadCards(const SourceFile& file, const CardReaderOptions& options,
                            DiagnosticSink& diags) {
  std::vector<Card> cards;
  Card current;
  bool continuing = false;
  bool too_long = false;  // the current statement was reported as too long
  SourceLoc continued_at;
  for (std::uint32_t n = 1; n <= file.line_count(); ++n) {
    std::string_view line = file.line(n);
    if (options.truncate_at_72 && line.size() > kCardWidth) line = line.substr(0, kCardWidth);
    line = CheckLineLength(line, file, n, diags);
    // '#' marks a line the author took out of use; it never joins a statement,
    // so a pending continuation carries over it.
    if (!line.empty() && line[0] == '#') continue;
    // A '*' card is a comment, except straight after a card ending in '...':
    // the thesis continues `TH2DOT = (...SIN(TH) ...` on a card `*SIN(PH)))/...`.
    if (!continuing && !line.empty() && line[0] == '*') continue;
    if (options.bang_comments) line = WithoutBangComment(line, continuing);
    std::size_t end = SignificantEnd(line);
    if (!continuing && end == 0) continue;
    bool continues = EndsWithContinuation(line, end);
    if (continues) end -= 3;
    if (!too_long && StatementTooLong(current, end, diags)) too_long = true;
    if (!too_long) Append(current.raw, line, end, file.id(), n);
    if (continues) {
      continued_at = SourceLoc{file.id(), n, static_cast<std::uint32_t>(end + 1)};
      continuing = true;
      continue;
    }
    continuing = false;
    too_long = false;
    FindFirstWord(current);
    cards.push_back(std::move(current));
    current = Card{};
    if (cards.size() > kMaxStatements) {
      diags.report(DiagCode::TooManyStatements, cards.back().raw.span(0, 1),
                   "the listing has more than " + std::to_string(kMaxStatements) +
                       " cards; the rest is not read");
      cards.pop_back();
      return cards;
    }
  }
  if (continuing) {
    diags.report(DiagCode::Syntax, SourceSpan{continued_at, 3},
                 "the last card ends with '...' but no card follows it");
    FindFirstWord(current);
    if (!current.raw.text.empty()) cards.push_back(std::move(current));
  }
  return cards;
}

}  // namespace intgrl::lang
