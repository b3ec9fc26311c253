// The mistakes people make writing new models (issue 13), each caught with
// its code, its line:column and the suggestion: a misspelt card read as an
// assignment, a data-card name set by a statement, names, functions, macros
// and methods that are slips of known ones, integer division in a REAL
// expression. Each listing is written so that the mistake sits at a known
// place; the expected location is that place, counted by hand.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "runtime/api/interpreter.h"
#include "lang/suggest.h"
#include "tests/support/run_helpers.h"

namespace intgrl {
namespace {

using lang::DiagCode;
using lang::Severity;
using testing::ExpectDiagnosticAt;

std::unique_ptr<Interpreter> Load(const std::string& text) {
  auto in = std::make_unique<Interpreter>();
  in->LoadString("model.csmp", text);
  return in;
}

// The message of the first diagnostic with `code`, or "" if there is none.
std::string MessageOf(const Interpreter& in, DiagCode code) {
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    if (d.code == code) return d.message;
  }
  return "";
}

int CountOf(const Interpreter& in, DiagCode code) {
  int n = 0;
  for (const lang::Diagnostic& d : in.diagnostics().all()) n += d.code == code ? 1 : 0;
  return n;
}

TEST(EditDistance, CountsInsertionsDeletionsChangesAndSwaps) {
  EXPECT_EQ(lang::EditDistance("PARM", "PARAM"), 1);     // one letter missing
  EXPECT_EQ(lang::EditDistance("CONTROL", "CONTRL"), 1); // one extra
  EXPECT_EQ(lang::EditDistance("SQTR", "SQRT"), 1);      // two neighbours swapped
  EXPECT_EQ(lang::EditDistance("frict", "FRIC"), 1);     // case does not count
  EXPECT_EQ(lang::EditDistance("RK4", "RKSFX"), 3);
  EXPECT_EQ(lang::DidYouMean("VV", {"V", "X", "VELO"}), "; did you mean V?");
  EXPECT_EQ(lang::DidYouMean("ZZZZ", {"V", "X"}), "");
}

// A DSL/VS deck (CONTRL) with each card slip of issue 13, after METHOD as
// the user had it: MU stays 0.3 and FINTIM 1.0 because the cards are
// assignments. (In a CSMP III deck TIMRFINTIM is also message 138, too long.)
constexpr const char* kSlips = R"(TITLE SLIPS
PARAM MU=0.3
X = INTGRL(1.0, -MU*X)
METHOD RKS
PARM MU=0.05
TIMR FINTIM=2.0
CONTRL FINTIM=1.0, DELT=0.01
PRINT X
END
STOP
)";

// After END only data and control cards may follow: the slip is the error
// E0102 (it would change the structure), and it names the card meant.
TEST(CardSlips, AfterEndTheSlipIsOutOfSequenceAndNamesTheCard) {
  auto in = Load("TITLE AFTER END\nPARAM MU=0.3\nX = INTGRL(1.0, -MU*X)\nTIMER FINTIM=1.0, DELT=0.1\n"
                 "PRINT X\nEND\nPARM MU=0.05\nEND\nSTOP\n");
  ExpectDiagnosticAt(*in, DiagCode::OutOfSequence, Severity::Error, 7, 1);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::OutOfSequence), "PARM is not a card: did you mean PARAM?"))
      << in->RenderDiagnostics();
}

TEST(CardSlips, AnAssignmentThatReadsLikeACardAndIsUnusedIsAWarningNamingTheCard) {
  auto in = Load(kSlips);
  ASSERT_FALSE(in->diagnostics().has_errors()) << in->RenderDiagnostics();
  ExpectDiagnosticAt(*in, DiagCode::MisspelledCard, Severity::Warning, 5, 1);
  EXPECT_EQ(MessageOf(*in, DiagCode::MisspelledCard),
            "this card is read as the statement PARMMU=0.05, and nothing uses PARMMU; did you mean PARAM?");
  EXPECT_EQ(CountOf(*in, DiagCode::MisspelledCard), 2);
  EXPECT_TRUE(testing::Has(in->RenderDiagnostics(),
                           "model.csmp:6:1: warning[W1081]: this card is read as the statement "
                           "TIMRFINTIM=2.0, and nothing uses TIMRFINTIM; did you mean TIMER?"))
      << in->RenderDiagnostics();
}

TEST(CardSlips, AUsedVariableThatStartsLikeACardIsNoSlip) {
  // PRINTX starts with PRINT, but it is printed: an ordinary variable.
  auto in = Load("X = INTGRL(1.0, -X)\nPRINTX = 2*X\nTIMER FINTIM=1.0\nPRINT PRINTX\nEND\n");
  EXPECT_EQ(CountOf(*in, DiagCode::MisspelledCard), 0) << in->RenderDiagnostics();
}

TEST(CardSlips, RunIntoTheNameWithoutABlank) {
  auto in = Load("X = INTGRL(1.0, -X)\nPARAMK=3.0\nTIMER FINTIM=1.0\nPRINT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::MisspelledCard, Severity::Warning, 2, 1);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::MisspelledCard), "did you mean PARAM?"));
}

TEST(CardSlips, BeforeInitialTheSlipIsNamedNotTheInitialCard) {
  auto in = Load("PARM MU=0.05\nINITIAL\nX0 = 1.0\nDYNAMIC\nX = INTGRL(X0, -X)\nTIMER FINTIM=1.0\nPRINT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UnknownStatement, Severity::Error, 1, 1);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownStatement), "did you mean PARAM?"));
  EXPECT_EQ(CountOf(*in, DiagCode::OutOfSequence), 0) << in->RenderDiagnostics();
}

TEST(CardSlips, ACardThatIsNoStatementEitherIsNamedNotASyntaxError) {
  auto in = Load("X = INTGRL(1.0, -X)\nCONTROL FINTIM=2.0, DELT=0.1\nPRINT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UnknownStatement, Severity::Error, 2, 1);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownStatement), "CONTROL is not a card"));
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownStatement), "did you mean CONTRL?"));
  EXPECT_EQ(CountOf(*in, DiagCode::Syntax), 0) << in->RenderDiagnostics();
}

TEST(CardSlips, AnUnknownCardWordIsNamedWithTheCard) {
  auto in = Load("X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0\nPRNT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UnknownStatement, Severity::Error, 3, 1);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownStatement), "did you mean PRINT?"));
}

TEST(DataNames, AStatementSettingAParamNameIsAWarningWithANoteAtTheCard) {
  // FA, a frequency parameter, reused as the friction torque's output.
  auto in = Load("PARAM FA=2.0, K=1.0\nX = INTGRL(1.0, -K*X)\n   FA = 0.5*X\nTIMER FINTIM=1.0\nPRINT X, FA\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::DataNameAssigned, Severity::Warning, 3, 4);
  const lang::Diagnostic* d = nullptr;
  for (const lang::Diagnostic& x : in->diagnostics().all()) {
    if (x.code == DiagCode::DataNameAssigned) d = &x;
  }
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->notes.size(), 1u);
  EXPECT_EQ(d->notes[0].span.loc.line, 1u);
  EXPECT_EQ(d->notes[0].span.loc.col, 7u);
  EXPECT_TRUE(testing::Has(d->message, "FA is given on a PARAM card"));
}

TEST(Suggestions, AnUndefinedNameOnAPrintCardSuggestsTheNearestKnownName) {
  auto in = Load("X = INTGRL(1.0, -X)\nVELO = 2*X\nTIMER FINTIM=1.0\nPRINT X, VELOC\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UndefinedName, Severity::Warning, 4, 10);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UndefinedName), "did you mean VELO?"));
}

TEST(Suggestions, AnUndefinedNameInAStatementCaseInsensitive) {
  auto in = Load("THETA = INTGRL(1.0, -THETA)\nY = 2*THEAT\nTIMER FINTIM=1.0\nPRINT Y\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UndefinedName, Severity::Warning, 2, 7);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UndefinedName), "did you mean THETA?"));
}

TEST(Suggestions, AnUnknownFunctionSuggestsTheLibrarysName) {
  auto in = Load("X = INTGRL(1.0, -X)\nY = SQTR(X)\nTIMER FINTIM=1.0\nPRINT Y\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UnknownFunction, Severity::Error, 2, 5);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownFunction), "did you mean SQRT?"));
}

constexpr const char* kFrictionMacro = "MACRO FF,SS=FRIC(V,MU)\nFF=MU*V\nSS=2.0*V\nENDMAC\n";

TEST(Suggestions, AMisspeltMacroIsNotAMacroAndTheMacroIsSuggested) {
  auto in = Load(std::string(kFrictionMacro) +
                 "X = INTGRL(1.0, -FA)\nFA,SA = FRICT(X, 0.3)\nTIMER FINTIM=1.0\nPRINT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::NotAMacro, Severity::Error, 6, 9);
  EXPECT_EQ(MessageOf(*in, DiagCode::NotAMacro),
            "FRICT is not a macro of this listing, and only a macro use sets several outputs; did you mean FRIC?");
  EXPECT_FALSE(testing::Has(in->RenderDiagnostics(), "not supported")) << in->RenderDiagnostics();
}

TEST(Suggestions, AMisspeltMacroWithOneOutputIsAnUnknownFunctionSuggestingTheMacro) {
  auto in = Load(std::string(kFrictionMacro) +
                 "X = INTGRL(1.0, -FA)\nFA = FRICT(X, 0.3)\nTIMER FINTIM=1.0\nPRINT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UnknownFunction, Severity::Error, 6, 6);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownFunction), "did you mean FRIC?"));
}

TEST(Suggestions, AnUnknownMethodCardIsUnknownNotUnimplemented) {
  auto in = Load("X = INTGRL(1.0, -X)\nMETHOD RK55\nTIMER FINTIM=1.0\nPRINT X\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::UnknownMethod, Severity::Error, 2, 8);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownMethod), "RK55 is not an integration method intgrl knows"));
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::UnknownMethod), "did you mean RK5?"));
  EXPECT_FALSE(testing::Has(MessageOf(*in, DiagCode::UnknownMethod), "not implemented"));
}

TEST(IntegerDivision, ATruncatingDivisionInARealExpressionNamesItsValue) {
  // 7/10 is 0 in FORTRAN's integer arithmetic, so K2A = 0.
  auto in = Load("PARAM K1=15.0\nX = INTGRL(1.0, -X)\nK2A = 2*(7/10)*K1\nTIMER FINTIM=1.0\nPRINT X, K2A\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::IntegerDivision, Severity::Warning, 3, 10);
  EXPECT_TRUE(testing::Has(MessageOf(*in, DiagCode::IntegerDivision), "it is 0 (truncated), not 0.7"));
}

TEST(IntegerDivision, NotForExactQuotientsFixedOperandsOrFixedTargets) {
  auto in = Load("FIXED I, J, N\nX = INTGRL(1.0, -X)\nA = 10/5*X\nI = 3\nJ = 2\nB = I/J\n"
                 "N = 7/2\nC = 1./2\nTIMER FINTIM=1.0\nPRINT X, A, B, C, N\nEND\n");
  EXPECT_EQ(CountOf(*in, DiagCode::IntegerDivision), 0) << in->RenderDiagnostics();
}

TEST(IntegerDivision, AFixedVariableOverAnIntegerConstantIsWarned) {
  auto in = Load("FIXED I\nX = INTGRL(1.0, -X)\nI = 3\nA = I/2*X\nTIMER FINTIM=1.0\nPRINT X, A\nEND\n");
  ExpectDiagnosticAt(*in, DiagCode::IntegerDivision, Severity::Warning, 4, 5);
}

// DSL/VS: DYNAMIC's U (line 3) is held per DELT and read by DERIVATIVE.
constexpr const char* kHeld = R"(TITLE HELD
DYNAMIC
U = 1.0
DERIVATIVE
Y = INTGRL(0.0, U)
CONTRL FINTIM=1.0, DELT=0.1, PRDEL=0.5
PRINT Y
END
)";

TEST(HeldPerDelt, AVariableStepMethodNotesOnceThatDynamicIsSampledPerDelt) {
  testing::RunOutput cvode = testing::RunText(kHeld, {}, "CVODE");
  ASSERT_EQ(cvode.status, runtime::RunStatus::Ok) << cvode.diagnostics;
  EXPECT_TRUE(testing::Has(cvode.diagnostics, "model.csmp:3:1: note[W1085]") ||
              testing::Has(cvode.diagnostics, "test.csmp:3:1: note[W1085]")) << cvode.diagnostics;
  EXPECT_TRUE(testing::Has(cvode.diagnostics, "sampled once per DELT = 0.1")) << cvode.diagnostics;
  EXPECT_TRUE(testing::Has(cvode.diagnostics, "(10 intervals to FINTIM), and CVODE restarts at each")) << cvode.diagnostics;
  // Y = TIME either way: the numbers are the DSL rule's.
  EXPECT_NEAR(testing::Last(cvode.runs[0], "Y"), 1.0, 1e-6);
  testing::RunOutput fixed = testing::RunText(kHeld, {}, "RK5");
  EXPECT_FALSE(testing::Has(fixed.diagnostics, "W1085")) << fixed.diagnostics;
}

}  // namespace
}  // namespace intgrl
