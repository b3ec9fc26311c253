// RESET and the cards in force for a run.
//
// The spec lists PRINT, FINISH, OUTPUT, PREPAR and RANGE [STEN] and LABEL,
// TITLE [REC] as what RESET applies to; PRTPLT is named in CSMPy's quote of
// the manual (`RESET PRINT, PRTPLT, FINISH`). All of them are accepted here.
// Timer, METHOD, data values and FUNCTION tables are not resettable: they
// stay in force until a card changes them.
#include "lang/run_decks.h"

#include <array>
#include <utility>

namespace intgrl::lang {
namespace {

constexpr std::array<std::pair<const char*, ResetKind>, 9> kResetNames{{
    {"PRINT", ResetKind::Print},   {"OUTPUT", ResetKind::Output}, {"PRTPLT", ResetKind::Prtplt},
    {"PREPAR", ResetKind::Prepar}, {"PREPARE", ResetKind::Prepar}, {"FINISH", ResetKind::Finish},
    {"RANGE", ResetKind::Range},   {"LABEL", ResetKind::Label},   {"TITLE", ResetKind::Title},
}};

void ClearNames(RunDeck& deck, OutputKind kind) {
  for (OutputCard& c : deck.outputs) {
    if (c.kind == kind) c.names.clear();
  }
}

}  // namespace

std::optional<ResetKind> ResetKindOf(const std::string& name) {
  for (const auto& [word, kind] : kResetNames) {
    if (name == word) return kind;
  }
  return std::nullopt;
}

void CancelCards(RunDeck& deck, ResetKind kind) {
  switch (kind) {
    case ResetKind::Print: ClearNames(deck, OutputKind::Print); break;
    case ResetKind::Output: ClearNames(deck, OutputKind::Output); break;
    case ResetKind::Prtplt: deck.prtplts.clear(); break;
    case ResetKind::Prepar: deck.prepares.clear(); break;
    case ResetKind::Finish: deck.finishes.clear(); break;
    case ResetKind::Range: deck.ranges.clear(); break;
    case ResetKind::Label: deck.labels.clear(); break;
    case ResetKind::Title: deck.title.reset(); break;
  }
}

std::vector<RunDeck> CardsInForce(const Listing& listing, std::size_t r) {
  std::vector<RunDeck> decks(listing.runs.begin(), listing.runs.begin() + static_cast<long>(r + 1));
  for (std::size_t k = 1; k <= r; ++k) {
    for (ResetKind kind : decks[k].resets) {
      for (std::size_t j = 0; j < k; ++j) CancelCards(decks[j], kind);
    }
  }
  return decks;
}

}  // namespace intgrl::lang
