// The deck parser: segments, sections, block IF nesting and runs.
#include "lang/parser.h"

#include <array>
#include <string_view>

#include "lang/control_cards.h"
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
  Function, Fixed,
  Later,  // a CSMP card of the full language that this version does not run yet
};

struct CardKeyword {
  std::string_view word;
  CardKind kind;
};

constexpr std::array<CardKeyword, 46> kCardKeywords{{
    {"TITLE", CardKind::Title}, {"CONST", CardKind::Const}, {"CONSTANT", CardKind::Const},
    {"PARAM", CardKind::Param}, {"PARAMETER", CardKind::Param}, {"INCON", CardKind::Incon},
    {"INITIAL", CardKind::Initial}, {"DYNAMIC", CardKind::Dynamic},
    {"DERIVATIVE", CardKind::Derivative}, {"NOSORT", CardKind::Nosort}, {"SORT", CardKind::Sort},
    {"TERMINAL", CardKind::Terminal}, {"METHOD", CardKind::Method}, {"TIMER", CardKind::Timer},
    {"CONTRL", CardKind::Timer}, {"PRINT", CardKind::Print}, {"SAVE", CardKind::Save},
    {"OUTPUT", CardKind::Output}, {"GRAPH", CardKind::Graph}, {"LABEL", CardKind::Label},
    {"END", CardKind::End}, {"STOP", CardKind::Stop}, {"ENDJOB", CardKind::Endjob},
    {"MACRO", CardKind::Later}, {"ENDMAC", CardKind::Later}, {"PROCEDURE", CardKind::Later},
    {"PROCED", CardKind::Later}, {"ENDPRO", CardKind::Later}, {"ENDPROCEDURE", CardKind::Later},
    {"FIXED", CardKind::Fixed}, {"STORAGE", CardKind::Later}, {"TABLE", CardKind::Later},
    {"FUNCTION", CardKind::Function}, {"FINISH", CardKind::Later}, {"RELERR", CardKind::Later},
    {"ABSERR", CardKind::Later}, {"RESET", CardKind::Later}, {"RENAME", CardKind::Later},
    {"PAGE", CardKind::Later}, {"PRTPLT", CardKind::Later}, {"PREPAR", CardKind::Later},
    {"PREPARE", CardKind::Later}, {"RANGE", CardKind::Later}, {"MEMORY", CardKind::Later},
    {"HISTORY", CardKind::Later}, {"DECK", CardKind::Later},
}};

bool IsStructureKind(CardKind k) {
  return k == CardKind::Statement || k == CardKind::Initial || k == CardKind::Dynamic ||
         k == CardKind::Derivative || k == CardKind::Nosort || k == CardKind::Sort ||
         k == CardKind::Terminal;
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

// One open IF ... ENDIF block while its statements are read.
struct OpenIf {
  StmtPtr stmt;
};

class DeckParser {
 public:
  DeckParser(const SourceFile& file, DiagnosticSink& diags) : file_(file), diags_(diags) {
    listing_.file_id = file.id();
    for (int k = 0; k < kSegmentCount; ++k) listing_.segments[k].kind = static_cast<SegmentKind>(k);
    listing_.runs.emplace_back();
  }

  Listing Run(const std::vector<Card>& cards) {
    for (const Card& card : cards) {
      if (stopped_) {
        diags_.report(Severity::Warning, DiagCode::MisplacedStatement, card.raw.span(0, 1),
                      "cards after STOP are ignored (FORTRAN subprograms are not supported)");
        break;
      }
      OnCard(card);
    }
    CloseOpenIfs();
    // A last END is optional: drop the empty deck that the final END opened.
    if (listing_.runs.size() > 1 && IsEmpty(listing_.runs.back())) listing_.runs.pop_back();
    return std::move(listing_);
  }

 private:
  static bool IsEmpty(const RunDeck& d) {
    return d.data.empty() && d.timers.empty() && d.methods.empty() && d.outputs.empty() &&
           d.graphs.empty() && d.labels.empty() && !d.title.has_value();
  }

  RunDeck& deck() { return listing_.runs.back(); }

  void OnCard(const Card& card) {
    CardKind kind = Classify(card);
    std::size_t after = card.after_first_word;
    if (IsStructureKind(kind) && after_end_) {
      diags_.report(DiagCode::OutOfSequence, card.raw.span(0, card.first_word.size()),
                    "the structure of a model cannot change after END; only data and control "
                    "cards may follow it");
      return;
    }
    switch (kind) {
      case CardKind::Statement: OnStatement(card); break;
      case CardKind::Title: deck().title = ParseTitleText(card, after); break;
      case CardKind::Const: deck().data.push_back(ParseDataCard(DataKind::Const, card, after, diags_)); break;
      case CardKind::Param: deck().data.push_back(ParseDataCard(DataKind::Param, card, after, diags_)); break;
      case CardKind::Incon: deck().data.push_back(ParseDataCard(DataKind::Incon, card, after, diags_)); break;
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
      case CardKind::Fixed: OnFixed(card); break;
      case CardKind::End: OnEnd(card); break;
      case CardKind::Stop:
      case CardKind::Endjob: CloseOpenIfs(); stopped_ = true; break;
      case CardKind::Later:
        diags_.report(DiagCode::Unsupported, card.raw.span(0, card.first_word.size()),
                      "the " + card.first_word + " card is not supported yet");
        break;
    }
  }

  // FIXED is a declaration: it belongs to the structure, before END.
  void OnFixed(const Card& card) {
    if (after_end_) {
      diags_.report(DiagCode::OutOfSequence, card.raw.span(0, 5), "FIXED cannot follow END");
      return;
    }
    for (NameRef& n : ParseNameList(card, card.after_first_word, diags_)) listing_.fixed.push_back(std::move(n));
  }

  void OnEnd(const Card& card) {
    CloseOpenIfs();
    deck().end_span = card.raw.span(0, 3);
    after_end_ = true;
    listing_.runs.emplace_back();
  }

  // Segment order is INITIAL, DYNAMIC (with DERIVATIVE inside it), TERMINAL.
  void OpenSegment(SegmentKind kind, const Card& card) {
    CloseOpenIfs();
    SourceSpan span = card.raw.span(0, card.first_word.size());
    int order = static_cast<int>(kind);
    if (order < current_order_ || listing_.segment(kind).present) {
      diags_.report(DiagCode::OutOfSequence, span,
                    std::string("the ") + SegmentName(kind) + " card is out of sequence");
      return;
    }
    current_order_ = order;
    current_ = kind;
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
    seg.sections.push_back(Section{sorted, card.raw.span(0, card.first_word.size()), {}});
  }

  // Statements before any segment card belong to DYNAMIC (a deck with no
  // segment cards is all DYNAMIC).
  Segment& CurrentSegment(const Card& card) {
    Segment& seg = listing_.segment(current_);
    if (seg.sections.empty()) {
      seg.sections.push_back(Section{true, card.raw.span(0, 1), {}});
      if (current_order_ < static_cast<int>(current_)) current_order_ = static_cast<int>(current_);
    }
    return seg;
  }

  std::vector<StmtPtr>& CurrentBody(const Card& card) {
    if (!open_ifs_.empty()) {
      Stmt& s = *open_ifs_.back().stmt;
      return s.branches.back().body;
    }
    return CurrentSegment(card).sections.back().statements;
  }

  void OnStatement(const Card& card) {
    ParsedStatement ps = ParseStatementCard(card, diags_);
    switch (ps.kind) {
      case ParsedStatement::Kind::Statement:
        CurrentBody(card).push_back(std::move(ps.stmt));
        break;
      case ParsedStatement::Kind::IfThen: {
        auto s = std::make_unique<Stmt>();
        s->kind = StmtKind::BlockIf;
        s->span = ps.span;
        s->label = ps.label;
        s->text = card.Squeezed().text;
        s->branches.push_back(IfBranch{std::move(ps.condition), ps.span, {}});
        open_ifs_.push_back(OpenIf{std::move(s)});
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

  void OnElse(ParsedStatement& ps) {
    if (open_ifs_.empty()) {
      diags_.report(DiagCode::UnbalancedIf, ps.span, "ELSE without a matching IF (...) THEN");
      return;
    }
    Stmt& s = *open_ifs_.back().stmt;
    if (!s.branches.back().condition) {
      diags_.report(DiagCode::UnbalancedIf, ps.span, "a block IF has only one ELSE")
          .notes.push_back(DiagNote{s.branches.back().span, "the first ELSE"});
      return;
    }
    s.branches.push_back(IfBranch{std::move(ps.condition), ps.span, {}});
  }

  void OnEndIf(const Card& card, SourceSpan span) {
    if (open_ifs_.empty()) {
      diags_.report(DiagCode::UnbalancedIf, span, "ENDIF without a matching IF (...) THEN");
      return;
    }
    StmtPtr s = std::move(open_ifs_.back().stmt);
    open_ifs_.pop_back();
    CurrentBody(card).push_back(std::move(s));
  }

  // A segment, section or run ends every open block IF: report each one.
  void CloseOpenIfs() {
    while (!open_ifs_.empty()) {
      StmtPtr s = std::move(open_ifs_.back().stmt);
      open_ifs_.pop_back();
      diags_.report(DiagCode::UnbalancedIf, s->span, "IF (...) THEN has no matching ENDIF");
    }
  }

  const SourceFile& file_;
  DiagnosticSink& diags_;
  Listing listing_;
  SegmentKind current_ = SegmentKind::Dynamic;
  int current_order_ = -1;
  bool after_end_ = false;
  bool stopped_ = false;
  std::vector<OpenIf> open_ifs_;
};

}  // namespace

Listing Parse(const SourceFile& file, const ParseOptions& options, DiagnosticSink& diags) {
  std::vector<Card> cards = ReadCards(file, options.cards, diags);
  return DeckParser(file, diags).Run(cards);
}

}  // namespace intgrl::lang
