// The CSMP translator and run-time messages that apply to intgrl (the list
// of issue 3: 102, 103, 106, 110, 113, 115, 121, 122, 123, 129, 130, 136,
// 138, 140, 142), one listing each that should draw it, with the code and
// the line:col it must point at, found by reading the listing. Messages
// 100, 124, 128 and 134 (multiple runs) are tested in runs_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "runtime/api/interpreter.h"
#include "tests/support/run_helpers.h"

namespace intgrl {
namespace {

using lang::DiagCode;
using lang::Severity;

struct MessageCase {
  const char* listing;
  DiagCode code;
  Severity severity;
  std::uint32_t line, col;
  bool at_run_time = false;  // reported when the run starts or fails
};

class NullObserver : public runtime::Observer {
 public:
  void Sample(const runtime::RunHeader&, double, const double*, bool, bool) override {}
};

void ExpectMessage(const MessageCase& c) {
  SCOPED_TRACE(c.listing);
  Interpreter in;
  bool loaded = in.LoadString("msg.csmp", c.listing);
  if (c.at_run_time) {
    ASSERT_TRUE(loaded) << in.RenderDiagnostics();
    NullObserver none;
    EXPECT_NE(in.Run(none), runtime::RunStatus::Ok);
  }
  testing::ExpectDiagnosticAt(in, c.code, c.severity, c.line, c.col);
  if (!c.at_run_time && c.severity == Severity::Error) {
    EXPECT_FALSE(loaded);
  }
}

// Eleven FINISH conditions on A1..A11: the card is line 13, and A11 stands
// at col 8 + 9*6 ("A1=5.," .. "A9=5.,") + 7 ("A10=5.,") = 69.
std::string ElevenFinishConditions() {
  std::string s = "Y = INTGRL(0., 1.)\n";
  for (int i = 1; i <= 11; ++i) s += "A" + std::to_string(i) + " = Y\n";
  s += "FINISH ";
  for (int i = 1; i <= 11; ++i) s += std::string(i > 1 ? "," : "") + "A" + std::to_string(i) + "=5.";
  return s + "\nTIMER FINTIM=1.\nEND\n";
}

std::string NineContinuations() {
  std::string s = "Y = 1. ...\n";
  for (int i = 0; i < 9; ++i) s += "  + 1. ...\n";
  return s + "  + 1.\nTIMER FINTIM=1.\nEND\n";
}

TEST(CsmpMessages, EveryMessageWithItsLocation) {
  const std::string finish = ElevenFinishConditions();
  const std::string continued = NineContinuations();
  const MessageCase cases[] = {
      // 102: a MACRO after a structure statement; INITIAL after DYNAMIC.
      {"Y = 1.\nMACRO Z = F(X)\nZ = X\nENDMAC\nTIMER FINTIM=1.\nEND\n", DiagCode::OutOfSequence,
       Severity::Error, 2, 1},
      {"DYNAMIC\nY = 1.\nINITIAL\nTIMER FINTIM=1.\nEND\n", DiagCode::OutOfSequence, Severity::Error, 3, 1},
      // 103: AFGEN of a table no FUNCTION card gives: at the table's name.
      {"Y = AFGEN(TAB, TIME)\nTIMER FINTIM=1.\nEND\n", DiagCode::MissingTable, Severity::Error, 1, 11},
      // 106: an odd number of entries: at the entries; x not increasing: at
      // the x value that breaks the order (1. after 2., the third point;
      // -1. after 0. in the parenthesised form, its sign included; an x equal
      // to the one before).
      {"FUNCTION F=0.,1.,2.\nY = AFGEN(F, TIME)\nTIMER FINTIM=1.\nEND\n", DiagCode::BadTableEntries,
       Severity::Error, 1, 12},
      {"FUNCTION F=0.,1.,2.,3.,1.,4.\nY = AFGEN(F, TIME)\nTIMER FINTIM=1.\nEND\n",
       DiagCode::BadTableEntries, Severity::Error, 1, 24},
      {"FUNCTION F=(0.,1.),(-1.,4.)\nY = AFGEN(F, TIME)\nTIMER FINTIM=1.\nEND\n",
       DiagCode::BadTableEntries, Severity::Error, 1, 21},
      {"FUNCTION F=0.,1.,0.,3.\nY = AFGEN(F, TIME)\nTIMER FINTIM=1.\nEND\n",
       DiagCode::BadTableEntries, Severity::Error, 1, 18},
      // 110: no FINTIM: at the END card that makes the run, when the
      // listing is loaded (the run could not start, so `check` refuses it).
      {"Y = INTGRL(0., 1.)\nPRINT Y\nEND\n", DiagCode::FintimZero, Severity::Error, 3, 1, false},
      // 113: a macro with one argument used with two: at the use.
      {"MACRO Z = F(X)\nZ = X\nENDMAC\nY = F(1., 2.)\nTIMER FINTIM=1.\nEND\n", DiagCode::MacroArguments,
       Severity::Error, 4, 5},
      // 115: X = X + 1 in a sorted section: at the input X (the message is
      // INPUT NAME SAME AS OUTPUT NAME), also inside an IF's condition.
      {"X = X + 1.\nTIMER FINTIM=1.\nEND\n", DiagCode::InputSameAsOutput, Severity::Error, 1, 5},
      {"Y = 2.\nIF (Y .GT. 1.) Y = 0.\nTIMER FINTIM=1.\nEND\n", DiagCode::InputSameAsOutput,
       Severity::Error, 2, 5},
      // 121: a 14-character IC; a 13-character literal macro argument.
      {"Y = INTGRL(1.000000000000, 1.)\nTIMER FINTIM=1.\nEND\n", DiagCode::LongNumber, Severity::Error, 1, 12},
      {"MACRO Z = F(X)\nZ = X\nENDMAC\nY = F(0.00000000001)\nTIMER FINTIM=1.\nEND\n", DiagCode::LongNumber,
       Severity::Error, 4, 7},
      // 122: a number written wrong on a data card.
      {"PARAM X=A\nY = X\nTIMER FINTIM=1.\nEND\n", DiagCode::BadNumber, Severity::Error, 1, 9},
      // 123: the eleventh FINISH condition, when the listing is loaded.
      {finish.c_str(), DiagCode::TooManyFinish, Severity::Error, 13, 69, false},
      // 129: the same output name twice: a warning at the second.
      {"Y = 1.\nY = 2.\nTIMER FINTIM=1.\nEND\n", DiagCode::DuplicateOutput, Severity::Warning, 2, 1},
      // 130: a name never set is zero: a warning at its first use.
      {"Y = 2.*Z\nTIMER FINTIM=1.\nEND\n", DiagCode::UndefinedName, Severity::Warning, 1, 8},
      // 136: an algebraic loop, at the first statement in it.
      {"A = B + 1.\nB = 2.*A\nTIMER FINTIM=1.\nEND\n", DiagCode::AlgebraicLoop, Severity::Error, 1, 1},
      // 138: a name of 7 characters, where it is first set.
      {"   LENGTH7 = 1.\nTIMER FINTIM=1.\nEND\n", DiagCode::NameTooLong, Severity::Error, 1, 4},
      // 140: the ninth continuation card, at its first character.
      {continued.c_str(), DiagCode::TooManyContinuations, Severity::Error, 10, 3},
      // 142: RKS needs a step below DELMIN: at the METHOD card's name.
      {"Y = INTGRL(1., -1.0E6*Y)\nMETHOD RKS\nTIMER FINTIM=1., DELMIN=0.01\nEND\n",
       DiagCode::DelminReached, Severity::Error, 2, 8, true},
  };
  for (const MessageCase& c : cases) ExpectMessage(c);
}

// A MACRO label may have at most 3 continuation cards.
TEST(CsmpMessages, MacroLabelContinuations) {
  ExpectMessage({"MACRO Z = F(A, ...\n B, ...\n C, ...\n D, ...\n E)\nZ = A\nENDMAC\nY = F(1.,2.,3.,4.,5.)\n"
                 "TIMER FINTIM=1.\nEND\n",
                 DiagCode::TooManyContinuations, Severity::Error, 5, 2});
}

// Message 138 is CSMP III's: DSL/VS decks (ACSL-like) may use longer names.
TEST(CsmpMessages, LongNamesAreFineInDslVs) {
  Interpreter in;
  EXPECT_TRUE(in.LoadString("msg.csmp", "DYNAMIC\nDERIVATIVE\nLENGTH7 = INTGRL(0., 1.)\nCONTRL FINTIM=1.\nEND\n"))
      << in.RenderDiagnostics();
}

}  // namespace
}  // namespace intgrl
