// The cards that serve user-written FORTRAN (csmp-language.md 5.5): DECK,
// COMMON (any form, COMMON MEM among them) and ENDJOB STACK are accepted with
// one warning each (W1070) and the listing runs; DATA ... ENDDATA, data that
// user FORTRAN reads, is a located error (E1071) that skips to ENDDATA, so
// the cards after it are still checked. Lines and columns are read off the
// listings.
#include <string>
#include <vector>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;
using lang::Severity;

// X' = 1 from 0: RECT is exact, X = TIME, so X is 1 at FINTIM.
const std::string kModel =
    "X=INTGRL(0.,1.)\nTIMER FINTIM=1.,DELT=0.25,PRDEL=0.5\nMETHOD RECT\nPRINT X\n";

int CountOf(const Interpreter& in, DiagCode code) {
  int n = 0;
  for (const lang::Diagnostic& d : in.diagnostics().all()) n += d.code == code ? 1 : 0;
  return n;
}

// Loads and runs `text`, expecting it to run to FINTIM with X = 1.
void ExpectRuns(Interpreter& in, const std::string& text) {
  ASSERT_TRUE(in.LoadString("cards.csmp", text)) << in.RenderDiagnostics();
  runtime::SeriesRecorder recorder;
  ASSERT_EQ(in.Run(recorder), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  EXPECT_DOUBLE_EQ(Last(recorder.runs().at(0), "X"), 1.0);
}

TEST(FortranCards, DeckIsIgnoredWithAWarning) {
  Interpreter in;
  ExpectRuns(in, "   DECK\n" + kModel + "END\nSTOP\n");
  ExpectDiagnosticAt(in, DiagCode::IgnoredCard, Severity::Warning, 1, 4);
  EXPECT_EQ(CountOf(in, DiagCode::IgnoredCard), 1);
}

// COMMON MEM and a FORTRAN COMMON block: one warning at each card.
TEST(FortranCards, CommonInAnyFormIsIgnoredWithAWarningEach) {
  Interpreter in;
  ExpectRuns(in, "COMMON MEM\n" + kModel + "  COMMON /NAME1/ A(10,10),B(10,10)\nEND\nSTOP\n");
  ExpectDiagnosticAt(in, DiagCode::IgnoredCard, Severity::Warning, 1, 1);
  std::vector<lang::SourceLoc> at;
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == DiagCode::IgnoredCard) at.push_back(d.span.loc);
  }
  ASSERT_EQ(at.size(), 2u) << in.RenderDiagnostics();
  EXPECT_EQ(at[1].line, 6u);
  EXPECT_EQ(at[1].col, 3u);
}

// A keyword followed by '=' is still an assignment to a variable.
TEST(FortranCards, CommonAndDataFollowedByEqualsAreVariables) {
  Interpreter in;
  ExpectRuns(in, "COMMON=1.\nDATA=COMMON\nX=INTGRL(0.,DATA)\nTIMER FINTIM=1.,DELT=0.25,PRDEL=0.5\n"
                 "METHOD RECT\nPRINT X\nEND\nSTOP\n");
  EXPECT_EQ(CountOf(in, DiagCode::IgnoredCard), 0);
  EXPECT_EQ(CountOf(in, DiagCode::UserFortranData), 0);
}

// ENDJOB STACK ends the job as ENDJOB does, after STOP or without it; the
// warning points at STACK (column 8), and the cards after it are not read.
TEST(FortranCards, EndjobStackEndsTheJobWithAWarning) {
  for (const char* stop : {"STOP\n", ""}) {
    SCOPED_TRACE(stop);
    Interpreter in;
    const std::string text = kModel + "END\n" + stop + "ENDJOB STACK\nFOO BAR\n";
    ExpectRuns(in, text);
    const std::uint32_t line = *stop == '\0' ? 6 : 7;
    ExpectDiagnosticAt(in, DiagCode::IgnoredCard, Severity::Warning, line, 8);
    EXPECT_EQ(CountOf(in, DiagCode::UnknownStatement), 0) << in.RenderDiagnostics();
  }
}

// The cards between DATA and ENDDATA are not read, whatever they hold; the
// card after ENDDATA (line 6) is.
TEST(FortranCards, DataUpToEnddataIsAnErrorThatSkipsToEnddata) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("cards.csmp",
                             "X=INTGRL(0.,1.)\n  DATA\n 1.0 2.0, 3.0\nNOT CSMP AT ALL (\nENDDATA\n"
                             "FOO BAR\nEND\nSTOP\n"));
  ExpectDiagnosticAt(in, DiagCode::UserFortranData, Severity::Error, 2, 3);
  ExpectDiagnosticAt(in, DiagCode::UnknownStatement, Severity::Error, 6, 1);
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    EXPECT_TRUE(d.span.loc.line < 3 || d.span.loc.line > 5) << in.RenderDiagnostics();
  }
}

// With no ENDDATA after it only the DATA card is refused: the next card is
// checked as usual.
TEST(FortranCards, DataWithoutEnddataRefusesOnlyItsCard) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("cards.csmp", "X=INTGRL(0.,1.)\nDATA\nFOO BAR\nEND\nSTOP\n"));
  ExpectDiagnosticAt(in, DiagCode::UserFortranData, Severity::Error, 2, 1);
  ExpectDiagnosticAt(in, DiagCode::UnknownStatement, Severity::Error, 3, 1);
}

TEST(FortranCards, EnddataWithoutDataIsOutOfSequence) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("cards.csmp", kModel + " ENDDATA\nEND\nSTOP\n"));
  ExpectDiagnosticAt(in, DiagCode::OutOfSequence, Severity::Error, 5, 2);
}

}  // namespace
}  // namespace intgrl::testing
