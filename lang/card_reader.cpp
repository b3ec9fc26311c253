// The card reader: comments, continuation and blank handling.
#include "lang/card_reader.h"

#include <cctype>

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
  while (i < t.size() && std::isalnum(static_cast<unsigned char>(t[i]))) ++i;
  card.first_word.clear();
  for (std::size_t k = begin; k < i; ++k) {
    card.first_word += static_cast<char>(std::toupper(static_cast<unsigned char>(t[k])));
  }
  card.after_first_word = i;
}

}  // namespace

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

LocatedText Card::Squeezed(std::size_t begin) const {
  LocatedText out;
  char quote = 0;
  for (std::size_t i = begin; i < raw.text.size(); ++i) {
    char c = raw.text[i];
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
    out.locs.push_back(raw.locs[i]);
  }
  out.end_loc = raw.loc(raw.text.size());
  return out;
}

std::vector<Card> ReadCards(const SourceFile& file, const CardReaderOptions& options,
                            DiagnosticSink& diags) {
  std::vector<Card> cards;
  Card current;
  bool continuing = false;
  SourceLoc continued_at;
  for (std::uint32_t n = 1; n <= file.line_count(); ++n) {
    std::string_view line = file.line(n);
    if (options.truncate_at_72 && line.size() > kCardWidth) line = line.substr(0, kCardWidth);
    // '#' marks a line the author took out of use; it never joins a statement,
    // so a pending continuation carries over it.
    if (!line.empty() && line[0] == '#') continue;
    // A '*' card is a comment, except straight after a card ending in '...':
    // the thesis continues `TH2DOT = (...SIN(TH) ...` on a card `*SIN(PH)))/...`.
    if (!continuing && !line.empty() && line[0] == '*') continue;
    std::size_t end = SignificantEnd(line);
    if (!continuing && end == 0) continue;
    bool continues = EndsWithContinuation(line, end);
    if (continues) end -= 3;
    Append(current.raw, line, end, file.id(), n);
    if (continues) {
      continued_at = SourceLoc{file.id(), n, static_cast<std::uint32_t>(end + 1)};
      continuing = true;
      continue;
    }
    continuing = false;
    FindFirstWord(current);
    cards.push_back(std::move(current));
    current = Card{};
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
