// The deck parser: segments, sections, block IF nesting and runs.
#include "lang/parser.h"

#include <array>
#include <memory>
#include <optional>
#include <string_view>

#include "lang/array_cards.h"
#include "lang/card_typos.h"
#include "lang/include_cards.h"
#include "lang/control_cards.h"
#include "lang/limits.h"
#include "lang/csmp_rules.h"
#include "lang/run_decks.h"
#include "lang/statement_parser.h"

namespace intgrl::lang {

const char* SegmentName(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Initial: return "INITIAL";
    case SegmentKind::Dynamic: return "DYNAMIC";
    case SegmentKind::Derivative: return "DERIVATIVE";
    case SegmentKind::Terminal: return "TERMINAL";
  }
  return "DYNAMIC";
}

namespace {

enum class CardKind {
  Statement, Title, Const, Param, Incon, Initial, Dynamic, Derivative, Nosort, Sort,
  Terminal, Method, Timer, Print, Save, Output, Graph, Label, End, Stop, Endjob,
  Function, Fixed, Macro, Endmac, Procedure, Endpro,
  Finish, Relerr, Abserr,  // integration control, read by runtime/run/run.cpp
  Page, Prtplt, Prepar, Range,  // print-plots and RANGE tables (runtime/output/print_plot.cpp)
  Storage, Table, Memory, History,  // arrays (lang/array_cards.cpp)
  Reset, Continue,  // multiple runs (lang/run_decks.h, runtime/run/run_plan.h)
  Rename,  // system variables under other names (lang/sema.cpp)
  Deck, Common,  // for the FORTRAN a translator generates: accepted and ignored (W1070)
  Data, Enddata,  // data for user FORTRAN: refused (E1071)
};

struct CardKeyword {
  std::string_view word;
  CardKind kind;
};

constexpr std::array<CardKeyword, 50> kCardKeywords{{
    {"TITLE", CardKind::Title}, {"CONST", CardKind::Const}, {"CONSTANT", CardKind::Const},
    {"PARAM", CardKind::Param}, {"PARAMETER", CardKind::Param}, {"INCON", CardKind::Incon},
    {"INITIAL", CardKind::Initial}, {"DYNAMIC", CardKind::Dynamic},
    {"DERIVATIVE", CardKind::Derivative}, {"NOSORT", CardKind::Nosort}, {"SORT", CardKind::Sort},
    {"TERMINAL", CardKind::Terminal}, {"METHOD", CardKind::Method}, {"TIMER", CardKind::Timer},
    {"CONTRL", CardKind::Timer}, {"PRINT", CardKind::Print}, {"SAVE", CardKind::Save},
    {"OUTPUT", CardKind::Output}, {"GRAPH", CardKind::Graph}, {"LABEL", CardKind::Label},
    {"END", CardKind::End}, {"STOP", CardKind::Stop}, {"ENDJOB", CardKind::Endjob},
    {"MACRO", CardKind::Macro}, {"ENDMAC", CardKind::Endmac}, {"PROCEDURE", CardKind::Procedure},
    {"PROCED", CardKind::Procedure}, {"ENDPRO", CardKind::Endpro}, {"ENDPROCEDURE", CardKind::Endpro},
    {"FIXED", CardKind::Fixed}, {"STORAGE", CardKind::Storage}, {"TABLE", CardKind::Table},
    {"FUNCTION", CardKind::Function}, {"FINISH", CardKind::Finish}, {"RELERR", CardKind::Relerr},
    {"ABSERR", CardKind::Abserr}, {"RESET", CardKind::Reset}, {"RENAME", CardKind::Rename},
    {"PAGE", CardKind::Page}, {"PRTPLT", CardKind::Prtplt}, {"PREPAR", CardKind::Prepar},
    {"PREPARE", CardKind::Prepar}, {"RANGE", CardKind::Range}, {"MEMORY", CardKind::Memory},
    {"HISTORY", CardKind::History}, {"CONTINUE", CardKind::Continue}, {"DECK", CardKind::Deck},
    {"COMMON", CardKind::Common}, {"DATA", CardKind::Data}, {"ENDDATA", CardKind::Enddata},
}};

// Where the card's first word stands: cards may be indented, and a caret
// under the blanks before it would point at nothing.
SourceSpan FirstWordSpan(const Card& card) {
  std::size_t begin = card.after_first_word - card.first_word.size();
  return card.raw.span(begin, card.after_first_word);
}

bool IsStructureKind(CardKind k) {
  return k == CardKind::Statement || k == CardKind::Initial || k == CardKind::Dynamic ||
         k == CardKind::Derivative || k == CardKind::Nosort || k == CardKind::Sort ||
         k == CardKind::Terminal || k == CardKind::Macro || k == CardKind::Endmac ||
         k == CardKind::Procedure || k == CardKind::Endpro;
}

// The card's kind from its first word. A keyword followed by '=' is an
// assignment to a variable of that name, and a first word that runs into
// other characters without a blank (`ENDIF`, `PRINTX=1`) is not a keyword.
CardKind Classify(const Card& card) {
  const std::string& t = card.raw.text;
  std::size_t i = card.after_first_word;
  while (i < t.size() && t[i] == ' ') ++i;
  if (i < t.size() && t[i] == '=') return CardKind::Statement;
  for (const CardKeyword& k : kCardKeywords) {
    if (k.word != card.first_word) continue;
    // `END IF` is the block-IF terminator, not the END card.
    if (k.kind == CardKind::End && card.Squeezed().text != "END") return CardKind::Statement;
    return k.kind;
  }
  return CardKind::Statement;
}

// A block IF or a PROCEDURE whose statements are being read.
struct OpenBlock {
  StmtPtr stmt;  // StmtKind::BlockIf or StmtKind::Procedure
};

class DeckParser {
 public:
  DeckParser(const SourceFile& file, const ParseOptions& options, DiagnosticSink& diags)
      : file_(file), options_(options), diags_(diags) {
    listing_.file_id = file.id();
    for (int k = 0; k < kSegmentCount; ++k) listing_.segments[k].kind = static_cast<SegmentKind>(k);
    listing_.runs.emplace_back();
  }

  Listing Run(const std::vector<Card>& cards) {
    if (cards.empty()) {
      diags_.report(DiagCode::EmptyModel, SourceSpan{SourceLoc{file_.id(), 1, 1}, 1},
                    "the listing has no cards, only comments or blank lines: there is nothing to run");
      return std::move(listing_);
    }
    const Card* last = nullptr;  // the last card read
    for (std::size_t k = 0; k < cards.size(); ++k) {
      const Card& card = cards[k];
      if (stopped_) {
        // STOP ends the CSMP input; what stands between it and ENDJOB is
        // FORTRAN subprograms [STEN], read by lang/fst/csmp_subprograms.h.
        // After ENDJOB nothing belongs to the job.
        if (Classify(card) == CardKind::Endjob) {
          CheckEndjob(card);
        } else if (ended_) {
          diags_.report(Severity::Warning, DiagCode::MisplacedStatement, FirstWordSpan(card),
                        "cards after ENDJOB are ignored");
        }
        break;
      }
      if (Classify(card) == CardKind::Data) {
        k = SkipUserData(cards, k);
      } else {
        OnCard(card);
      }
      last = &cards[k];
    }
    CloseOpenIfs();
    if (last != nullptr) CloseLastDeck(*last);
    // A last END is optional: drop the empty deck that the final END opened.
    if (listing_.runs.size() > 1 && IsEmpty(listing_.runs.back())) listing_.runs.pop_back();
    return std::move(listing_);
  }

 private:
  static bool IsEmpty(const RunDeck& d) {
    return d.data.empty() && d.timers.empty() && d.methods.empty() && d.outputs.empty() &&
           d.graphs.empty() && d.labels.empty() && !d.title.has_value() && d.finishes.empty() &&
           d.error_bounds.empty() && d.functions.empty() && d.pages.empty() &&
           d.prtplts.empty() && d.ranges.empty() && d.prepares.empty() && d.resets.empty() &&
           !d.continues;
  }

  RunDeck& deck() { return listing_.runs.back(); }

  // A run the listing leaves open (no END or CONTINUE after its cards):
  // CSMP needs the END; intgrl makes the run as if it stood at the last
  // card read, which is also where run-time messages about the run point.
  void CloseLastDeck(const Card& last) {
    const bool closed = listing_.runs.size() > 1 && IsEmpty(deck());  // the deck after a last END
    if (closed || deck().end_span.loc.valid()) return;
    SourceSpan at = FirstWordSpan(last);
    diags_.report(DiagCode::MissingEnd, at,
                  "no END card ends the last run; it is made as if END stood here");
    deck().end_span = at;
  }

  // The names and values a data, TABLE or output card just read holds: with
  // ranges and repeat counts a short card can stand for many thousands.
  std::size_t NamedBy(CardKind kind) {
    std::size_t n = 0;
    switch (kind) {
      case CardKind::Const:
      case CardKind::Param:
      case CardKind::Incon:
      case CardKind::Table:
        for (const DataItem& item : deck().data.back().items) n += 1 + item.values.size();
        return n;
      case CardKind::Print:
      case CardKind::Save:
      case CardKind::Output: return deck().outputs.back().names.size();
      case CardKind::Prtplt:
        for (const PrtpltItem& item : deck().prtplts.back().items) n += 1 + item.beside.size();
        return n;
      case CardKind::Prepar: return deck().prepares.back().names.size();
      case CardKind::Range: return deck().ranges.back().names.size();
      default: return 0;
    }
  }

  static bool NamesMany(CardKind kind) {
    return kind == CardKind::Const || kind == CardKind::Param || kind == CardKind::Incon ||
           kind == CardKind::Table || kind == CardKind::Print || kind == CardKind::Save ||
           kind == CardKind::Output || kind == CardKind::Prtplt || kind == CardKind::Prepar ||
           kind == CardKind::Range;
  }

  // Bounds what all the cards of the listing name together (lang/limits.h):
  // past the limit, one error, and such cards are no longer read.
  void CountNames(CardKind kind, const Card& card) {
    named_ += NamedBy(kind);
    if (named_ <= kMaxTotalArrayElements || too_many_named_) return;
    too_many_named_ = true;
    diags_.report(DiagCode::ArrayTooLarge, FirstWordSpan(card),
                  "the data and output cards of a listing name or give at most " +
                      std::to_string(kMaxTotalArrayElements) +
                      " variables, elements and values in all; the cards after this one are not read");
  }

  void OnCard(const Card& card) {
    CardKind kind = Classify(card);
    if (too_many_named_ && NamesMany(kind)) return;
    ReadCard(kind, card);
    if (NamesMany(kind)) CountNames(kind, card);
  }

  void ReadCard(CardKind kind, const Card& card) {
    if (kind != CardKind::End) continued_ = false;
    if (kind == CardKind::Save || card.first_word == "CONTRL") listing_.has_dslvs_cards = true;
    std::size_t after = card.after_first_word;
    if (IsStructureKind(kind) && after_end_) {
      // After END a misspelt data card (`PARM MU=0.05`) is read as a
      // statement: name the card it looks like.
      std::optional<CardTypo> typo = kind == CardKind::Statement ? LooksLikeCard(card) : std::nullopt;
      diags_.report(DiagCode::OutOfSequence, typo ? typo->span : FirstWordSpan(card),
                    "the structure of a model cannot change after END; only data and control "
                    "cards may follow it" +
                        (typo ? "; " + typo->written + " is not a card: did you mean " + typo->keyword + "?"
                              : std::string()));
      return;
    }
    switch (kind) {
      case CardKind::Statement: OnStatement(card); break;
      case CardKind::Title: deck().title = ParseTitleText(card, after); break;
      case CardKind::Const: deck().data.push_back(ParseDataCard(DataKind::Const, card, after, diags_, options_.nstar)); break;
      case CardKind::Param: deck().data.push_back(ParseDataCard(DataKind::Param, card, after, diags_, options_.nstar)); break;
      case CardKind::Incon: deck().data.push_back(ParseDataCard(DataKind::Incon, card, after, diags_, options_.nstar)); break;
      case CardKind::Initial: OpenSegment(SegmentKind::Initial, card); break;
      case CardKind::Dynamic: OpenSegment(SegmentKind::Dynamic, card); break;
      case CardKind::Derivative: OpenSegment(SegmentKind::Derivative, card); break;
      case CardKind::Terminal: OpenSegment(SegmentKind::Terminal, card); break;
      case CardKind::Nosort: OpenSection(false, card); break;
      case CardKind::Sort: OpenSection(true, card); break;
      case CardKind::Method: deck().methods.push_back(ParseMethodCard(card, after, diags_)); break;
      case CardKind::Timer: deck().timers.push_back(ParseTimerCard(card, after, diags_)); break;
      case CardKind::Print: deck().outputs.push_back(ParseOutputCard(OutputKind::Print, card, after, diags_)); break;
      case CardKind::Save: deck().outputs.push_back(ParseOutputCard(OutputKind::Save, card, after, diags_)); break;
      case CardKind::Output: deck().outputs.push_back(ParseOutputCard(OutputKind::Output, card, after, diags_)); break;
      case CardKind::Graph: deck().graphs.push_back(ParseGraphCard(card, after, diags_)); break;
      case CardKind::Label: deck().labels.push_back(ParseLabelCard(card, after)); break;
      case CardKind::Function: deck().functions.push_back(ParseFunctionCard(card, after, diags_)); break;
      case CardKind::Finish: deck().finishes.push_back(ParseFinishCard(card, after, diags_)); break;
      case CardKind::Relerr: deck().error_bounds.push_back(ParseErrorBoundCard(true, card, after, diags_)); break;
      case CardKind::Abserr: deck().error_bounds.push_back(ParseErrorBoundCard(false, card, after, diags_)); break;
      case CardKind::Page: deck().pages.push_back(ParsePageCard(card, after, deck().outputs.size(), diags_)); break;
      case CardKind::Prtplt: deck().prtplts.push_back(ParsePrtpltCard(card, after, diags_)); break;
      case CardKind::Prepar: deck().prepares.push_back(ParseNameListCard(card, after, diags_)); break;
      case CardKind::Range: deck().ranges.push_back(ParseNameListCard(card, after, diags_)); break;
      case CardKind::Fixed: OnFixed(card); break;
      case CardKind::Storage: OnDeclaration(card, [&] {
          for (ArrayDecl& a : ParseStorageCard(card, after, diags_)) listing_.storage.push_back(a);
        }); break;
      case CardKind::Memory:
      case CardKind::History: OnDeclaration(card, [&] {
          for (MemoryDecl& m : ParseMemoryCard(kind == CardKind::History, card, after, diags_)) {
            listing_.memory.push_back(m);
          }
        }); break;
      case CardKind::Table: deck().data.push_back(ParseTableCard(card, after, diags_)); break;
      case CardKind::Macro: OnMacro(card); break;
      case CardKind::Endmac: OnEndmac(card); break;
      case CardKind::Procedure: OnProcedure(card); break;
      case CardKind::Endpro: OnEndpro(card); break;
      case CardKind::End: OnEnd(card); break;
      case CardKind::Continue: OnContinue(card); break;
      case CardKind::Reset: OnReset(card); break;
      case CardKind::Rename: OnDeclaration(card, [&] {
          for (RenameItem& r : ParseRenameCard(card, after, diags_)) listing_.renames.push_back(r);
        }); break;
      case CardKind::Stop: CloseOpenIfs(); stopped_ = true; break;
      case CardKind::Endjob: CheckEndjob(card); CloseOpenIfs(); stopped_ = ended_ = true; break;
      case CardKind::Deck:
        diags_.report(DiagCode::IgnoredCard, FirstWordSpan(card),
                      "DECK is ignored: it has CSMP punch the FORTRAN deck it translates the "
                      "listing into, and intgrl runs the listing without making one");
        break;
      case CardKind::Common:
        diags_.report(DiagCode::IgnoredCard, FirstWordSpan(card),
                      "COMMON is ignored: it shares storage with user-written FORTRAN "
                      "subprograms, and the subprograms intgrl runs share none (COMMON is refused "
                      "in them)");
        break;
      case CardKind::Data: break;  // read by SkipUserData
      case CardKind::Enddata:
        diags_.report(DiagCode::OutOfSequence, FirstWordSpan(card), "ENDDATA without a DATA card");
        break;
    }
  }

  // ENDJOB ends the job, and ENDJOB STACK too: what STACK asked of the
  // S/360 job stream is not recorded (csmp-language.md 2.7, 5.5 only say it
  // exists and may be ignored), and intgrl reads one job per listing.
  void CheckEndjob(const Card& card) {
    LocatedText rest = card.Squeezed(card.after_first_word);
    if (rest.text != "STACK") return;
    diags_.report(DiagCode::IgnoredCard, rest.span(0, rest.text.size()),
                  "STACK is ignored: ENDJOB STACK ends the job as ENDJOB does (intgrl reads one "
                  "job per listing)");
  }

  // DATA ... ENDDATA: cards that user-written FORTRAN READs, which intgrl
  // does not support. The cards up to ENDDATA are skipped unread (they need not
  // be CSMP), so the cards after it are still checked; with no ENDDATA after
  // it, only the DATA card is refused. Returns the last card skipped.
  std::size_t SkipUserData(const std::vector<Card>& cards, std::size_t data) {
    std::size_t end = data + 1;
    while (end < cards.size() && Classify(cards[end]) != CardKind::Enddata) ++end;
    const bool closed = end < cards.size();
    diags_.report(DiagCode::UserFortranData, FirstWordSpan(cards[data]),
                  closed ? "DATA ... ENDDATA is data for user-written FORTRAN to READ, which intgrl "
                           "does not support; the cards up to ENDDATA (line " +
                               std::to_string(cards[end].raw.loc(0).line) + ") are not read"
                         : "DATA cards are data for user-written FORTRAN to READ, which intgrl does "
                           "not support; no ENDDATA follows, so the cards after this one are read as usual");
    return closed ? end : data;
  }

  // FIXED is a declaration: it belongs to the structure, before END.
  void OnFixed(const Card& card) {
    if (after_end_) {
      diags_.report(DiagCode::OutOfSequence, FirstWordSpan(card), "FIXED cannot follow END");
      return;
    }
    for (NameRef& n : ParseNameList(card, card.after_first_word, diags_)) listing_.fixed.push_back(std::move(n));
  }

  // STORAGE, MEMORY and HISTORY declare, like FIXED: before END.
  template <typename F>
  void OnDeclaration(const Card& card, F declare) {
    if (after_end_) {
      diags_.report(DiagCode::OutOfSequence, FirstWordSpan(card), card.first_word + " cannot follow END");
      return;
    }
    declare();
  }

  // MACRO outs=NAME(dummies): the statements up to ENDMAC are its body.
  // Macros must come before every other structure statement (message 102).
  void OnMacro(const Card& card) {
    SourceSpan span = FirstWordSpan(card);
    if (macro_) {
      diags_.report(DiagCode::OutOfSequence, span, "a MACRO definition cannot contain another one")
          .notes.push_back(DiagNote{macro_->span, "the MACRO still open"});
      return;
    }
    if (seen_structure_) {
      diags_.report(DiagCode::OutOfSequence, span,
                    "MACRO definitions must come before all other structure statements");
    }
    CheckContinuations(card, kMaxMacroLabelContinuations, "a MACRO label");
    BlockHeader h;
    if (!ParseBlockHeader(card, card.after_first_word, h, diags_)) return;
    macro_.emplace();
    macro_->name = h.name;
    macro_->span = h.name_span;
    macro_->outputs = std::move(h.outputs);
    macro_->dummies = std::move(h.inputs);
  }

  void OnEndmac(const Card& card) {
    CloseOpenIfs();
    if (!macro_) {
      diags_.report(DiagCode::OutOfSequence, FirstWordSpan(card), "ENDMAC without a MACRO");
      return;
    }
    listing_.macros.push_back(std::move(*macro_));
    macro_.reset();
  }

  // PROCEDURE outs=NAME(ins) ... ENDPRO: one unit for the sort.
  void OnProcedure(const Card& card) {
    CheckContinuations(card, kMaxStatementContinuations, "a PROCEDURE card");
    BlockHeader h;
    if (!ParseBlockHeader(card, card.after_first_word, h, diags_)) return;
    auto s = std::make_unique<Stmt>();
    s->kind = StmtKind::Procedure;
    s->span = FirstWordSpan(card);
    s->text = "PROCEDURE " + card.Squeezed(card.after_first_word).text;
    s->targets = std::move(h.outputs);
    s->block_name = h.name;
    s->inputs = std::move(h.inputs);
    if (TooDeep(s->span)) return;
    open_.push_back(OpenBlock{std::move(s)});
  }

  // lang/limits.h: blocks nest at most kMaxBlockNesting deep (the passes
  // over the statement tree recurse). Deeper blocks are reported once and
  // counted, so that their ENDIF / ENDPRO cards still balance.
  bool TooDeep(SourceSpan span) {
    if (open_.size() < static_cast<std::size_t>(kMaxBlockNesting)) return false;
    if (too_deep_++ == 0) {
      diags_.report(DiagCode::NestingTooDeep, span,
                    "IF blocks and PROCEDUREs nest more than " + std::to_string(kMaxBlockNesting) +
                        " deep here");
    }
    return true;
  }

  // The ENDIF or ENDPRO of a block TooDeep refused.
  bool EndsRefusedBlock() {
    if (too_deep_ == 0) return false;
    --too_deep_;
    return true;
  }

  void OnEndpro(const Card& card) {
    SourceSpan span = FirstWordSpan(card);
    if (EndsRefusedBlock()) return;
    if (open_.empty() || open_.back().stmt->kind != StmtKind::Procedure) {
      diags_.report(DiagCode::UnbalancedIf, span,
                    open_.empty() ? "ENDPRO without a PROCEDURE" : "ENDPRO inside an open IF block")
          .notes.push_back(DiagNote{open_.empty() ? span : open_.back().stmt->span, "the open block"});
      return;
    }
    StmtPtr s = std::move(open_.back().stmt);
    open_.pop_back();
    CurrentBody(card).push_back(std::move(s));
  }

  // RESET PRINT, FINISH, ...: cancels those cards for the runs that follow,
  // including the ones read so far in this deck.
  void OnReset(const Card& card) {
    std::vector<NameRef> names = ParseNameList(card, card.after_first_word, diags_);
    if (names.empty()) {
      diags_.report(DiagCode::Syntax, FirstWordSpan(card), "RESET names what it cancels, e.g. RESET PRINT, FINISH");
    }
    for (const NameRef& n : names) {
      std::optional<ResetKind> kind = ResetKindOf(n.name);
      if (!kind) {
        diags_.report(DiagCode::BadDataValue, n.span,
                      "RESET applies to PRINT, OUTPUT, PRTPLT, PREPAR, FINISH, RANGE, LABEL and "
                      "TITLE, not " + n.name);
        continue;
      }
      CancelCards(deck(), *kind);
      deck().resets.push_back(*kind);
    }
  }

  // CONTINUE closes the deck in place of END, and the run it makes goes on
  // from where the run before stopped. The S/360 manual is recalled, not
  // read (csmp-language.md 2.7): this takes CONTINUE as the card that ends
  // a continuation's data, and an END right after it (no card between) as
  // part of it rather than another run.
  void OnContinue(const Card& card) {
    if (listing_.runs.size() == 1) {
      diags_.report(DiagCode::MisplacedStatement, FirstWordSpan(card),
                    "CONTINUE goes on with the run before it, and there is none; end the first "
                    "run with END");
      return;
    }
    deck().continues = true;
    OnEnd(card);
    continued_ = true;
  }

  void OnEnd(const Card& card) {
    if (continued_ && IsEmpty(deck())) return;  // the END of `CONTINUE / END`
    CloseOpenIfs();
    if (macro_) {
      diags_.report(DiagCode::OutOfSequence, macro_->span, "MACRO " + macro_->name + " has no ENDMAC");
      macro_.reset();
    }
    deck().end_span = FirstWordSpan(card);
    after_end_ = true;
    listing_.runs.emplace_back();
  }

  // Segment order is INITIAL, DYNAMIC (with DERIVATIVE inside it), TERMINAL.
  void OpenSegment(SegmentKind kind, const Card& card) {
    CloseOpenIfs();
    SourceSpan span = FirstWordSpan(card);
    int order = static_cast<int>(kind);
    if (opened_by_typo_ && !segment_card_seen_) {
      // `PARM MU=0.05` before INITIAL: the misspelt card, not INITIAL, is wrong.
      diags_.report(DiagCode::UnknownStatement, opened_by_typo_->span,
                    opened_by_typo_->written + " is not a card intgrl knows; read as the statement " +
                        opened_by_typo_text_ + " it starts DYNAMIC before the " + SegmentName(kind) +
                        " card; did you mean " + opened_by_typo_->keyword + "?");
      opened_by_typo_.reset();
      current_order_ = -1;
    }
    segment_card_seen_ = true;
    if (order < current_order_ || listing_.segment(kind).present) {
      diags_.report(DiagCode::OutOfSequence, span,
                    std::string("the ") + SegmentName(kind) + " card is out of sequence");
      return;
    }
    current_order_ = order;
    current_ = kind;
    seen_structure_ = true;
    if (kind == SegmentKind::Derivative) listing_.has_derivative = true;
    Segment& seg = listing_.segment(kind);
    seg.present = true;
    seg.span = span;
    seg.sections.push_back(Section{true, span, {}});
    std::size_t i = card.after_first_word;
    while (i < card.raw.text.size() && card.raw.text[i] == ' ') ++i;
    if (i < card.raw.text.size()) {
      diags_.report(DiagCode::Syntax, card.raw.span(i, card.raw.text.size()),
                    std::string("unexpected text after ") + SegmentName(kind));
    }
  }

  void OpenSection(bool sorted, const Card& card) {
    CloseOpenIfs();
    Segment& seg = CurrentSegment(card);
    seg.sections.push_back(Section{sorted, FirstWordSpan(card), {}});
  }

  // Statements before any segment card belong to DYNAMIC (a deck with no
  // segment cards is all DYNAMIC).
  Segment& CurrentSegment(const Card& card) {
    Segment& seg = listing_.segment(current_);
    if (seg.sections.empty()) {
      seg.sections.push_back(Section{true, FirstWordSpan(card), {}});
      if (current_order_ < static_cast<int>(current_)) current_order_ = static_cast<int>(current_);
    }
    return seg;
  }

  std::vector<StmtPtr>& CurrentBody(const Card& card) {
    seen_structure_ = seen_structure_ || !macro_;
    if (!open_.empty()) {
      Stmt& s = *open_.back().stmt;
      return s.kind == StmtKind::Procedure ? s.body : s.branches.back().body;
    }
    if (macro_) return macro_->body;
    return CurrentSegment(card).sections.back().statements;
  }

  // Message 140: more continuation cards than a statement may have. The
  // message points at the first card too many.
  void CheckContinuations(const Card& card, int limit, const char* what) {
    int continuations = 0;
    std::uint32_t line = card.raw.locs.empty() ? 0 : card.raw.locs.front().line;
    for (std::size_t i = 0; i < card.raw.locs.size(); ++i) {
      if (card.raw.locs[i].line == line) continue;
      line = card.raw.locs[i].line;
      if (++continuations == limit + 1) {
        while (i + 1 < card.raw.text.size() && card.raw.text[i] == ' ' && card.raw.locs[i + 1].line == line) ++i;
        diags_.report(DiagCode::TooManyContinuations, card.raw.span(i, i + 1),
                      std::string(what) + " may have at most " + std::to_string(limit) +
                          " continuation cards (CSMP message 140)");
        return;
      }
    }
  }

  // A statement card that looks like a misspelt card (lang/card_typos.h).
  // If it is no statement either (`CONTROL FINTIM=2.0, DELT=0.1`), the card
  // is what was meant: one error naming it, not the statement parser's. If
  // it is one, it is marked for the checker; standing before every segment
  // card, it would start DYNAMIC there, so OpenSegment names the card.
  bool OnCardTypo(const Card& card, const CardTypo& typo) {
    if (!typo.separate) return false;
    DiagnosticSink trial;
    ParseStatementCard(card, trial);
    if (!trial.has_errors()) return false;
    diags_.report(DiagCode::UnknownStatement, typo.span,
                  typo.written + " is not a card intgrl knows, and the card is no statement "
                  "either; did you mean " + typo.keyword + "?");
    return true;
  }

  void OnStatement(const Card& card) {
    CheckContinuations(card, kMaxStatementContinuations, "a structure statement");
    std::optional<CardTypo> typo = LooksLikeCard(card);
    if (typo && OnCardTypo(card, *typo)) return;
    ParsedStatement ps = ParseStatementCard(card, diags_);
    switch (ps.kind) {
      case ParsedStatement::Kind::Statement:
        if (typo && ps.stmt->kind == StmtKind::Assign) {
          ps.stmt->card_like = typo->keyword;
          ps.stmt->card_like_span = typo->span;
          if (typo->separate && current_order_ < 0 && !seen_structure_ && !macro_ && open_.empty()) {
            opened_by_typo_ = std::make_unique<CardTypo>(*typo);
            opened_by_typo_text_ = ps.stmt->text;
          }
        }
        CurrentBody(card).push_back(std::move(ps.stmt));
        break;
      case ParsedStatement::Kind::IfThen: {
        auto s = std::make_unique<Stmt>();
        s->kind = StmtKind::BlockIf;
        s->span = ps.span;
        s->label = ps.label;
        s->text = card.Squeezed().text;
        s->branches.push_back(IfBranch{std::move(ps.condition), ps.span, {}});
        if (TooDeep(ps.span)) break;
        open_.push_back(OpenBlock{std::move(s)});
        break;
      }
      case ParsedStatement::Kind::ElseIf:
      case ParsedStatement::Kind::Else:
        OnElse(ps);
        break;
      case ParsedStatement::Kind::EndIf:
        OnEndIf(card, ps.span);
        break;
      case ParsedStatement::Kind::Invalid:
        break;
    }
  }

  // The innermost open block if it is a block IF, else null.
  Stmt* OpenIf() { return open_.empty() || open_.back().stmt->kind != StmtKind::BlockIf ? nullptr : open_.back().stmt.get(); }

  void OnElse(ParsedStatement& ps) {
    Stmt* s = OpenIf();
    if (s == nullptr) {
      diags_.report(DiagCode::UnbalancedIf, ps.span, "ELSE without a matching IF (...) THEN");
      return;
    }
    if (!s->branches.back().condition) {
      diags_.report(DiagCode::UnbalancedIf, ps.span, "a block IF has only one ELSE")
          .notes.push_back(DiagNote{s->branches.back().span, "the first ELSE"});
      return;
    }
    s->branches.push_back(IfBranch{std::move(ps.condition), ps.span, {}});
  }

  void OnEndIf(const Card& card, SourceSpan span) {
    if (EndsRefusedBlock()) return;
    if (OpenIf() == nullptr) {
      diags_.report(DiagCode::UnbalancedIf, span, "ENDIF without a matching IF (...) THEN");
      return;
    }
    StmtPtr s = std::move(open_.back().stmt);
    open_.pop_back();
    CurrentBody(card).push_back(std::move(s));
  }

  // A segment, section or run ends every open block IF and PROCEDURE:
  // report each one.
  void CloseOpenIfs() {
    too_deep_ = 0;
    while (!open_.empty()) {
      StmtPtr s = std::move(open_.back().stmt);
      open_.pop_back();
      diags_.report(DiagCode::UnbalancedIf, s->span,
                    s->kind == StmtKind::Procedure ? "PROCEDURE has no matching ENDPRO"
                                                   : "IF (...) THEN has no matching ENDIF");
    }
  }

  const SourceFile& file_;
  const ParseOptions& options_;
  DiagnosticSink& diags_;
  Listing listing_;
  SegmentKind current_ = SegmentKind::Dynamic;
  int current_order_ = -1;
  bool after_end_ = false;
  bool stopped_ = false;  // STOP or ENDJOB read
  bool ended_ = false;    // ENDJOB read
  std::size_t named_ = 0;         // what the data and output cards name (CountNames)
  bool too_many_named_ = false;
  bool continued_ = false;  // the last card was CONTINUE
  std::vector<OpenBlock> open_;
  int too_deep_ = 0;  // blocks opened beyond kMaxBlockNesting, not yet closed
  std::optional<MacroDef> macro_;  // the MACRO being read
  bool seen_structure_ = false;    // a structure statement outside a macro
  bool segment_card_seen_ = false; // an INITIAL, DYNAMIC, DERIVATIVE or TERMINAL card
  // The misspelt card that, read as a statement, opened DYNAMIC before any
  // segment card (OpenSegment reports it if a segment card follows).
  std::unique_ptr<CardTypo> opened_by_typo_;
  std::string opened_by_typo_text_;
};

}  // namespace

Listing Parse(const SourceFile& file, const ParseOptions& options, DiagnosticSink& diags) {
  std::vector<Card> cards = ReadCards(file, options.cards, diags);
  return DeckParser(file, options, diags).Run(cards);
}

Listing Parse(SourceManager& sources, std::uint32_t file_id, const ParseOptions& options,
              DiagnosticSink& diags) {
  Deck deck = ReadDeck(sources, file_id, options.cards, diags);
  Listing listing = DeckParser(*sources.file(file_id), options, diags).Run(deck.cards);
  listing.has_include = deck.has_include;
  return listing;
}

Listing ParseCards(const SourceFile& file, const std::vector<Card>& cards, const ParseOptions& options,
                   DiagnosticSink& diags) {
  return DeckParser(file, options, diags).Run(cards);
}

}  // namespace intgrl::lang
