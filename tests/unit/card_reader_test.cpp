// Unit tests for the card reader (lang/card_reader.*): source lines -> cards.
//
// Covers `*` comment cards, `#` unused lines (also between a `...` card and
// its continuation), `...` continuation with the source location of every
// character kept across cards, a continuation card that starts with `*` (the
// thesis's TH2DOT statement), blank and case insensitivity of the squeezed
// text, blanks kept inside quotes and in the raw text, CR LF line ends, the
// 72-column option, and a continuation that runs off the end of the file.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lang/card_reader.h"
#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::lang {
namespace {

// The cards of one in-memory file, with the diagnostics reading raised.
struct Deck {
  SourceManager sources;
  DiagnosticSink diags;
  std::vector<Card> cards;
};

Deck Read(const std::string& text, bool truncate_at_72 = false) {
  Deck deck;
  std::uint32_t id = deck.sources.add("t.csmp", text);
  CardReaderOptions options;
  options.truncate_at_72 = truncate_at_72;
  deck.cards = ReadCards(*deck.sources.file(id), options, deck.diags);
  return deck;
}

std::vector<std::string> SqueezedTexts(const Deck& deck) {
  std::vector<std::string> out;
  for (const Card& c : deck.cards) out.push_back(c.Squeezed().text);
  return out;
}

// A line padded with blanks so that `tail` starts in column 73.
std::string WithSequenceField(const std::string& card, const std::string& tail) {
  std::string line = card;
  line.resize(72, ' ');
  return line + tail;
}

struct CardsCase {
  const char* input;
  std::vector<std::string> expected;  // squeezed text of each card
};

TEST(CardReader, CommentsContinuationAndBlanks) {
  const CardsCase cases[] = {
      // `*` in column 1 is a comment card.
      {"* A COMMENT\nX = 1.\n", {"X=1."}},
      // `#` in column 1 marks a line that is not used.
      {"# X = 2.\nX = 1.\n", {"X=1."}},
      // A `*` or `#` later on the line is text, not a comment.
      {"  * X\n", {"*X"}},
      // Blank lines are dropped.
      {"\n   \nX = 1.\n\n", {"X=1."}},
      // Continuation joins the text straight on, with no blank between.
      {"X = A + ...\n    B\n", {"X=A+B"}},
      {"PARAM X=(1.15,11.0,...\n1.3)\n", {"PARAMX=(1.15,11.0,1.3)"}},
      {"X = A + ...\n B + ...\n C\nY = 2.\n", {"X=A+B+C", "Y=2."}},
      // A `#` line between a `...` card and its continuation is skipped.
      {"X = A + ...\n# Y = 3.\n    B\n", {"X=A+B"}},
      // A card that starts with `*` right after a `...` card is a
      // continuation: the thesis's TH2DOT statement.
      {"      TH2DOT = (TX-F-SM*Z2DOT*R*(COS(TH)*COS(PH)-SIN(TH) ...\n"
       "*SIN(PH)))/(IM+SM*R**2)\n",
       {"TH2DOT=(TX-F-SM*Z2DOT*R*(COS(TH)*COS(PH)-SIN(TH)*SIN(PH)))/(IM+SM*R**2)"}},
      // ...but the `*` card after the continued statement is a comment again.
      {"X = A + ...\n B\n* COMMENT\nY = 2.\n", {"X=A+B", "Y=2."}},
      // Blanks are insignificant outside quotes, case is folded to upper.
      {"X = A + B\nX=A+B\n", {"X=A+B", "X=A+B"}},
      {"x = a + sin(b)\n", {"X=A+SIN(B)"}},
      {"\tX\t=\t1.\n", {"X=1."}},
      // Blanks and case are kept inside quoted strings.
      {"GRAPH (A) TIME(UNIT='s e c') X\n", {"GRAPH(A)TIME(UNIT='s e c')X"}},
      // CR LF line ends.
      {"X = 1. + ...\r\n2.\r\nY = 2.\r\n", {"X=1.+2.", "Y=2."}},
      // No line terminator on the last card.
      {"X = 1.", {"X=1."}},
  };
  for (const CardsCase& c : cases) {
    SCOPED_TRACE(c.input);
    Deck deck = Read(c.input);
    EXPECT_EQ(SqueezedTexts(deck), c.expected);
    EXPECT_TRUE(deck.diags.all().empty());
  }
}

TEST(CardReader, RawTextKeepsBlanksAndFirstWordIsUpperCased) {
  Deck deck = Read("  title   My  Model  \n");
  ASSERT_EQ(deck.cards.size(), 1u);
  const Card& card = deck.cards[0];
  EXPECT_EQ(card.raw.text, "  title   My  Model");  // trailing blanks dropped
  EXPECT_EQ(card.first_word, "TITLE");
  EXPECT_EQ(card.after_first_word, 7u);
  // Squeezing from the end of the first word gives the rest of the card.
  EXPECT_EQ(card.Squeezed(card.after_first_word).text, "MYMODEL");
}

TEST(CardReader, FirstWordStopsAtTheFirstNonAlphanumeric) {
  struct Case {
    const char* input;
    const char* first_word;
  };
  const Case cases[] = {
      {"PARAM K=1.", "PARAM"}, {"  param k=1.", "PARAM"}, {"PRINTX=1.", "PRINTX"},
      {"IF(X.GT.0.) Y=1.", "IF"}, {"10 CONTINUE", "10"},    {"END IF", "END"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.input);
    Deck deck = Read(c.input);
    ASSERT_EQ(deck.cards.size(), 1u);
    EXPECT_EQ(deck.cards[0].first_word, c.first_word);
  }
}

// Every character of a joined card remembers its own line and column.
TEST(CardReader, LocationsSurviveContinuation) {
  Deck deck = Read("Y = A + ...\n# unused\n      B*C\n");
  ASSERT_EQ(deck.cards.size(), 1u);
  LocatedText text = deck.cards[0].Squeezed();
  ASSERT_EQ(text.text, "Y=A+B*C");
  struct Expect {
    std::size_t index;
    std::uint32_t line, col;
  };
  const Expect expected[] = {{0, 1, 1}, {2, 1, 5}, {3, 1, 7}, {4, 3, 7}, {5, 3, 8}, {6, 3, 9}};
  for (const Expect& e : expected) {
    SCOPED_TRACE(text.text.substr(e.index, 1));
    EXPECT_EQ(text.loc(e.index).line, e.line);
    EXPECT_EQ(text.loc(e.index).col, e.col);
    EXPECT_TRUE(text.loc(e.index).valid());
  }
  // Just past the end maps to the column after the last character.
  EXPECT_EQ(text.loc(text.text.size()).line, 3u);
  EXPECT_EQ(text.loc(text.text.size()).col, 10u);
}

TEST(CardReader, SpansAreUnderlinedOnOneLine) {
  Deck deck = Read("Y = ALPHA + ...\n  BETA\n");
  ASSERT_EQ(deck.cards.size(), 1u);
  LocatedText text = deck.cards[0].Squeezed();  // Y=ALPHA+BETA
  SourceSpan alpha = text.span(2, 7);
  EXPECT_EQ(alpha.loc.col, 5u);
  EXPECT_EQ(alpha.length, 5u);
  SourceSpan beta = text.span(8, 12);
  EXPECT_EQ(beta.loc.line, 2u);
  EXPECT_EQ(beta.loc.col, 3u);
  EXPECT_EQ(beta.length, 4u);
  // A span that crosses the continuation is underlined on its first line only.
  SourceSpan across = text.span(2, 12);
  EXPECT_EQ(across.loc.line, 1u);
  EXPECT_EQ(across.length, 1u);
}

TEST(CardReader, Columns73To80AreDroppedOnlyWhenAsked) {
  const std::string deck_text = WithSequenceField("X = 1.", "SEQ00010") + "\n" +
                                WithSequenceField("Y = X + ...", "SEQ00020") + "\n" +
                                WithSequenceField("    2.", "SEQ00030") + "\n";
  Deck truncated = Read(deck_text, /*truncate_at_72=*/true);
  EXPECT_EQ(SqueezedTexts(truncated), (std::vector<std::string>{"X=1.", "Y=X+2."}));

  // Without the option the sequence field is text, and the `...` in columns
  // 70-72 is no longer at the end of the card.
  Deck whole = Read(deck_text, /*truncate_at_72=*/false);
  EXPECT_EQ(SqueezedTexts(whole),
            (std::vector<std::string>{"X=1.SEQ00010", "Y=X+...SEQ00020", "2.SEQ00030"}));
}

TEST(CardReader, ContinuationAtEndOfFileIsAnError) {
  struct Case {
    const char* input;
    std::uint32_t line, col;  // where the dangling `...` is
    const char* kept;         // the card is still handed on
  };
  const Case cases[] = {
      {"X = 1 + ...\n", 1, 9, "X=1+"},
      {"X = 1 + ...\n# unused\n", 1, 9, "X=1+"},
      // The error points at the last card, the one that has nothing after it.
      {"X = 1 + ...\n  2 + ...\n", 2, 7, "X=1+2+"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.input);
    Deck deck = Read(c.input);
    ASSERT_EQ(deck.diags.all().size(), 1u);
    const Diagnostic& d = deck.diags.all()[0];
    EXPECT_EQ(d.code, DiagCode::Syntax);
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.span.loc.line, c.line);
    EXPECT_EQ(d.span.loc.col, c.col);
    EXPECT_EQ(SqueezedTexts(deck), std::vector<std::string>{c.kept});
  }
}

}  // namespace
}  // namespace intgrl::lang
