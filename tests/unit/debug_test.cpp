// CALL DEBUG(N, T) (csmp-language.md 6.3): N dumps of every variable, from
// the first evaluation with TIME >= T, in the print output, in the layout of
// Stenstrom's printouts. The expected dumps are worked out by hand below.
#include <sstream>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;

// RECT with DELT 0.1: each output row's evaluation (KEEP = 1) is followed by
// the step's own evaluation at the same TIME (KEEP = 0), whose rates RECT
// takes.
// X' = -K*X, X(0) = X0 = 1; V' = A, V(0) = 0; Y = 3*X.
const char* kDeck = R"(TITLE DEBUG
PARAM K=2., A=0.5
INCON X0=1.
X=INTGRL(X0,-K*X)
V=INTGRL(0.,A)
Y=3.*X
NOSORT
CALL DEBUG(2,0.)
TIMER FINTIM=0.2,DELT=0.1,PRDEL=0.1
METHOD RECT
PRINT X
END
STOP
)";

std::string PrintOutput(const std::string& text, bool& ok) {
  Interpreter in;
  ok = in.LoadString("debug.csmp", text);
  if (!ok) return in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  ok = in.Run(table) == runtime::RunStatus::Ok;
  return out.str() + in.RenderDiagnostics();
}

// Dump 1 at TIME 0 (the first output point): the IC of X is X0 = 1, its
// derivative -K*X = -2, an expression, so it gets the generated name
// ZZ1000; V's IC is the literal 0 (ZZ1001), its derivative the name A.
// PARAMETERS are A, K, X0 (alphabetical); the only other variable is Y = 3.
const char* kDump1 =
    "DEBUG    1   OUTPUT    1    KEEP 1    DELT  1.0000D-01    TIME 0.0\n"
    "   PARAMETERS\n"
    "      A      .50000   K      2.0000   X0     1.0000\n"
    "   INTEGRATOR VARIABLES\n"
    "LOCATION   OUTPUTS            DERIVATIVES          INITIAL CONDITIONS\n"
    "   1    X      1.0000       ZZ1000    -2.0000      X0      1.0000\n"
    "   2    V      .0           A         .50000       ZZ1001  .0\n"
    "   OUTPUT VARIABLES\n"
    "      Y      3.0000\n";

// Dump 2: CSMP III evaluates once more at each output time (structure_test):
// after the row at TIME 0 (KEEP 1) comes the first evaluation of the step,
// still at TIME 0, with KEEP 0, which leads to the second output point. The
// values are those of TIME 0 again.
const char* kDump2 =
    "DEBUG    2   OUTPUT    2    KEEP 0    DELT  1.0000D-01    TIME 0.0\n"
    "   PARAMETERS\n"
    "      A      .50000   K      2.0000   X0     1.0000\n"
    "   INTEGRATOR VARIABLES\n"
    "LOCATION   OUTPUTS            DERIVATIVES          INITIAL CONDITIONS\n"
    "   1    X      1.0000       ZZ1000    -2.0000      X0      1.0000\n"
    "   2    V      .0           A         .50000       ZZ1001  .0\n"
    "   OUTPUT VARIABLES\n"
    "      Y      3.0000\n";

TEST(Debug, DumpsEveryVariableInStenstromsLayout) {
  bool ok = false;
  std::string out = PrintOutput(kDeck, ok);
  ASSERT_TRUE(ok) << out;
  std::size_t d1 = out.find(kDump1), d2 = out.find(kDump2);
  ASSERT_NE(d1, std::string::npos) << out;
  ASSERT_NE(d2, std::string::npos) << out;
  // N = 2: no third dump.
  EXPECT_EQ(out.find("DEBUG    3"), std::string::npos) << out;
  // Between the banner and the table, as in the printouts; the second dump
  // before the row of the point it leads to, and the heading again after it.
  std::size_t banner = out.find("TIMER VARIABLES"), row0 = out.find("\n.0            1.0000\n");
  std::size_t row1 = out.find("\n.100000       .80000\n");
  ASSERT_NE(row0, std::string::npos) << out;
  ASSERT_NE(row1, std::string::npos) << out;
  EXPECT_LT(banner, d1);
  EXPECT_LT(d1, row0);
  EXPECT_LT(row0, d2);
  EXPECT_LT(d2, row1);
  EXPECT_NE(out.find(std::string(kDump2) + "\nTIME          X\n.100000"), std::string::npos) << out;
  EXPECT_EQ(out.find("KEEP 1    DELT  1.0000D-01    TIME 1.0000D-01"), std::string::npos) << out;
}

// T: the first evaluation with TIME >= 0.15 is the one at 0.2. An IF may
// control the CALL; here it is always true.
TEST(Debug, StartsAtTheFirstEvaluationFromT) {
  std::string deck = kDeck;
  deck.replace(deck.find("CALL DEBUG(2,0.)"), 16, "IF (K .GT. 0.) CALL DEBUG(1,0.15)");
  bool ok = false;
  std::string out = PrintOutput(deck, ok);
  ASSERT_TRUE(ok) << out;
  EXPECT_NE(out.find("DEBUG    1   OUTPUT    3    KEEP 1    DELT  1.0000D-01    TIME 2.0000D-01\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("DEBUG    2"), std::string::npos) << out;
}

struct BadDebug {
  const char* text;
  DiagCode code;
  std::uint32_t line, col;
};

TEST(Debug, MisplacedOrMalformedCallsAreLocated) {
  const BadDebug cases[] = {
      // In a sorted section: it must stand in NOSORT (or a PROCEDURE).
      {"X=INTGRL(0.,1.)\nCALL DEBUG(1,0.)\nTIMER FINTIM=1.\nEND\n", DiagCode::MisplacedStatement, 2, 1},
      // DEBUG is a subroutine, not a function.
      {"NOSORT\nY=DEBUG(1.,0.)\nTIMER FINTIM=1.\nEND\n", DiagCode::MisplacedStatement, 2, 3},
      // N and T.
      {"NOSORT\nCALL DEBUG(1)\nTIMER FINTIM=1.\nEND\n", DiagCode::Syntax, 2, 13},
      {"NOSORT\nCALL DEBUG\nTIMER FINTIM=1.\nEND\n", DiagCode::Syntax, 2, 11},
  };
  for (const BadDebug& c : cases) {
    Interpreter in;
    EXPECT_FALSE(in.LoadString("bad.csmp", c.text)) << c.text;
    const lang::Diagnostic* found = nullptr;
    for (const lang::Diagnostic& d : in.diagnostics().all()) {
      if (d.severity == lang::Severity::Error && found == nullptr) found = &d;
    }
    ASSERT_NE(found, nullptr) << c.text;
    EXPECT_EQ(found->code, c.code) << c.text << in.RenderDiagnostics();
    EXPECT_EQ(found->span.loc.line, c.line) << c.text << in.RenderDiagnostics();
    EXPECT_EQ(found->span.loc.col, c.col) << c.text << in.RenderDiagnostics();
  }
}

}  // namespace
}  // namespace intgrl::testing
