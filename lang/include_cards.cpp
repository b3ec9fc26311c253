// INCLUDE cards: path resolution, cycles and the splice.
#include "lang/include_cards.h"

#include <filesystem>
#include <string>

namespace intgrl::lang {
namespace {

// Far more than a model's shared files need; it bounds the recursion.
constexpr std::size_t kMaxIncludeDepth = 16;

// The path of an INCLUDE card, `'fric.mac'` after the word; false (and
// E1084 or E1002) if the card does not have that form.
bool IncludePath(const Card& card, std::string& path, SourceSpan& span, DiagnosticSink& diags) {
  LocatedText rest = card.Squeezed(card.after_first_word);
  const std::string& t = rest.text;
  const char quote = t.empty() ? 0 : t[0];
  std::size_t close = quote == '\'' || quote == '"' ? t.find(quote, 1) : std::string::npos;
  if (close == std::string::npos || close + 1 != t.size() || close == 1) {
    diags.report(DiagCode::Syntax, rest.span(0, t.size()),
                 "INCLUDE takes one file name in quotes: INCLUDE 'friction.csmp'");
    return false;
  }
  path = t.substr(1, close - 1);
  span = rest.span(0, t.size());
  return true;
}

class IncludeReader {
 public:
  IncludeReader(SourceManager& sources, const CardReaderOptions& options, DiagnosticSink& diags)
      : sources_(sources), options_(options), diags_(diags) {}

  void Read(std::uint32_t file_id, Deck& deck) {
    const SourceFile& file = *sources_.file(file_id);
    open_.push_back(Canonical(file.name()));
    for (Card& card : ReadCards(file, options_, diags_)) {
      if (!IsInclude(card)) {
        deck.cards.push_back(std::move(card));
        continue;
      }
      deck.has_include = true;
      Include(file, card, deck);
    }
    open_.pop_back();
  }

 private:
  // `INCLUDE 'x'`, not an assignment `INCLUDE = 1` or a name INCLUDEX.
  static bool IsInclude(const Card& card) {
    if (card.first_word != "INCLUDE") return false;
    const std::string& t = card.raw.text;
    std::size_t i = card.after_first_word;
    while (i < t.size() && t[i] == ' ') ++i;
    return i == t.size() || t[i] != '=';
  }

  static std::string Canonical(const std::string& path) {
    std::error_code ec;
    std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : p.string();
  }

  void Include(const SourceFile& from, const Card& card, Deck& deck) {
    std::string path;
    SourceSpan span;
    if (!IncludePath(card, path, span, diags_)) return;
    std::filesystem::path resolved(path);
    if (resolved.is_relative()) resolved = std::filesystem::path(from.name()).parent_path() / resolved;
    const std::string name = resolved.lexically_normal().string();
    const std::string canonical = Canonical(name);
    for (const std::string& open : open_) {
      if (open != canonical) continue;
      diags_.report(DiagCode::IncludeFailed, span,
                    "INCLUDE '" + path + "' includes " + name + ", which is already being read: "
                    "the files include each other in a cycle");
      return;
    }
    if (open_.size() >= kMaxIncludeDepth) {
      diags_.report(DiagCode::IncludeFailed, span,
                    "INCLUDE files nest more than " + std::to_string(kMaxIncludeDepth) + " deep here");
      return;
    }
    std::string error;
    std::uint32_t id = sources_.load(name, error);
    if (id == 0) {
      diags_.report(DiagCode::IncludeFailed, span, "cannot read the INCLUDE file " + name + ": " + error);
      return;
    }
    sources_.file(id)->set_included_from(span.loc);
    Read(id, deck);
  }

  SourceManager& sources_;
  const CardReaderOptions& options_;
  DiagnosticSink& diags_;
  std::vector<std::string> open_;  // the files being read, outermost first
};

}  // namespace

Deck ReadDeck(SourceManager& sources, std::uint32_t file_id, const CardReaderOptions& options,
              DiagnosticSink& diags) {
  Deck deck;
  IncludeReader(sources, options, diags).Read(file_id, deck);
  return deck;
}

}  // namespace intgrl::lang
