// The FST front end (fst_front_end.h).
#include "lang/fst/fst_front_end.h"

#include <filesystem>

#include "lang/card_reader.h"
#include "lang/fst/fortran.h"
#include "lang/fst/fst_cards.h"
#include "lang/fst/inline_calls.h"
#include "lang/fst/weather_model.h"
#include "lang/statement_parser.h"

namespace intgrl::lang::fst {
namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// EUDRIV is CSMP's RECT: rates from the states at TIME, then every state
// advances by DELT. RKDRIV is METHOD RKDRIV (runtime/solve/rkdriv.cpp),
// TRANSLATION_GENERAL's EPS its RELERR and DELMAX its DELMAX; DELT is its
// first step.
void AddMethod(Listing& listing, const FstSetup& setup) {
  RunDeck& first = listing.runs.front();
  if (!first.methods.empty()) return;
  const bool rk = setup.driver == "RKDRIV";
  first.methods.push_back(MethodCard{rk ? "RKDRIV" : "RECT", setup.driver_at});
  if (!rk) return;
  if (setup.eps > 0.0) {
    first.error_bounds.push_back(ErrorBoundCard{true, setup.driver_at, {ErrorBoundItem{NameRef{}, setup.eps}}});
  }
  if (setup.delmax > 0.0) {
    DataItem delmax;
    delmax.name = "DELMAX";
    delmax.span = setup.driver_at;
    delmax.values = {setup.delmax};
    first.timers.push_back(TimerCard{setup.driver_at, {delmax}});
  }
}

// The 0/1 variables of FST's FINISH conditions, computed in DYNAMIC.
void AddFinishStatements(Listing& listing, const RewrittenCards& cards, DiagnosticSink& diags) {
  if (cards.finish_statements.empty()) return;
  Segment& seg = listing.segment(SegmentKind::Dynamic);
  if (seg.sections.empty()) {
    seg.present = true;
    seg.sections.push_back(Section{true, cards.finish_statements.front().raw.span(0, 1), {}});
  }
  for (const Card& c : cards.finish_statements) {
    ParsedStatement ps = ParseStatementCard(c, diags);
    if (ps.kind == ParsedStatement::Kind::Statement) seg.sections.front().statements.push_back(std::move(ps.stmt));
  }
}

// FINISH ZZFINk=0.5 says, in the halt's message, the condition it stands for.
void NameFinishConditions(Listing& listing, const RewrittenCards& cards) {
  for (RunDeck& run : listing.runs) {
    for (FinishCard& card : run.finishes) {
      for (FinishItem& item : card.items) {
        for (const auto& [name, condition] : cards.finish_conditions) {
          if (item.variable.name == name) item.condition = condition;
        }
      }
    }
  }
}

void AddArrays(Listing& listing, const RewrittenCards& cards) {
  for (const ArrayDecl& a : cards.arrays) listing.storage.push_back(a);
  if (cards.array_sizes.empty()) return;
  DataCard sizes;
  sizes.kind = DataKind::Const;
  sizes.span = cards.array_sizes.front().span;
  sizes.items = cards.array_sizes;
  listing.runs.front().data.push_back(std::move(sizes));
}

}  // namespace

bool LooksLikeFst(const SourceFile& file) {
  if (Upper(std::filesystem::path(file.name()).extension().string()) == ".FST") return true;
  for (std::uint32_t n = 1; n <= file.line_count(); ++n) {
    std::string line = Upper(std::string(file.line(n)));
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[0] == '*') continue;
    for (const char* word : {"TRANSLATION_GENERAL", "TRANSLATION_FSE", "DEFINE_CALL", "DEFINE_FUNCTION",
                             "WEATHER ", "ARRAY_SIZE"}) {
      if (line.compare(i, std::string(word).size(), word) == 0) return true;
    }
    if (line.compare(i, 5, "TIMER") == 0 && line.find("STTIME") != std::string::npos) return true;
    if (line.compare(i, 4, "STOP") == 0 && line.find_first_not_of(" \t\r", i + 4) == std::string::npos) break;
  }
  return false;
}

std::set<std::string> InitiallyKnown(const Listing& listing, const FstSetup& setup) {
  std::set<std::string> known;
  for (const DataCard& card : listing.runs.front().data) {
    if (setup.weather.present && card.span.loc == setup.weather.span.loc) continue;
    for (const DataItem& item : card.items) known.insert(item.name);
  }
  for (const Section& section : listing.segment(SegmentKind::Initial).sections) {
    for (const StmtPtr& s : section.statements) {
      for (const Target& t : s->targets) known.insert(t.name);
    }
  }
  return known;
}

Listing ParseFst(SourceManager& sources, std::uint32_t file_id, const ParseOptions& options, DiagnosticSink& diags,
                 FstSetup& setup) {
  const SourceFile& file = *sources.file(file_id);
  setup.listing_dir = std::filesystem::path(file.name()).parent_path().string();
  std::vector<Card> cards = ReadCards(file, options.cards, diags);
  RewrittenCards rewritten = RewriteFstCards(cards, setup, diags);
  Listing listing = ParseCards(file, rewritten.cards, options, diags);
  if (rewritten.stop_line > 0) {
    setup.subprograms = ParseFortran(file, static_cast<std::uint32_t>(rewritten.stop_line + 1), diags, setup.writes);
  }
  AddArrays(listing, rewritten);
  AddFinishStatements(listing, rewritten, diags);
  NameFinishConditions(listing, rewritten);
  InlineCalls(listing, setup, rewritten.calls, diags);
  AddMethod(listing, setup);
  SupplyWeather(listing, setup, sources, diags);
  return listing;
}

}  // namespace intgrl::lang::fst
