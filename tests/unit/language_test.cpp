// The structure features of CSMP III: macros and procedures, with
// analytic results.
#include <cmath>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Two first-order lags in cascade, through a macro used twice:
// A = 1 - exp(-t/T1); B is the step response of 1/((T1 s+1)(T2 s+1)).
constexpr const char* kLagMacro = R"(TITLE MACRO LAG
MACRO Y = LAG(X, T)
  Y = INTGRL(0.0, DY)
  DY = (X - Y)/T
ENDMAC
A = LAG(1.0, 0.5)
B = LAG(A, 0.25)
METHOD RK5
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.5
PRINT A, B
END
STOP
)";

TEST(Macro, ExpandsWithLiteralArgumentsAndChainedUses) {
  RunOutput out = RunText(kLagMacro);
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  const double t = 2.0, t1 = 0.5, t2 = 0.25;
  EXPECT_NEAR(Last(s, "A"), 1.0 - std::exp(-t / t1), 1e-9);
  double b = 1.0 - (t1 * std::exp(-t / t1) - t2 * std::exp(-t / t2)) / (t1 - t2);
  EXPECT_NEAR(Last(s, "B"), b, 1e-9);
}

TEST(Macro, LocalsGetUniqueGeneratedNames) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("m.csmp", kLagMacro)) << in.RenderDiagnostics();
  // DY is assigned in the body and is neither an output nor a dummy: each
  // use gets its own ZZnnnn; no global DY exists.
  EXPECT_LT(in.model().find("DY"), 0);
  EXPECT_GE(in.model().find("ZZ1000"), 0);
  EXPECT_GE(in.model().find("ZZ1001"), 0);
  EXPECT_EQ(in.model().integrators.size(), 2u);
}

TEST(Macro, GlobalsAreReadThroughAndMacrosNest) {
  RunOutput out = RunText(R"(MACRO Y = LAG(X)
  Y = INTGRL(0.0, (X - Y)/TAU)
ENDMAC
MACRO Y = LAG2(X)
  Z = LAG(X)
  Y = LAG(Z)
ENDMAC
PARAM TAU=0.5
B = LAG2(1.0)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT B
END
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  // Two equal lags: 1 - (1 + t/T) exp(-t/T).
  double t = 1.0, tau = 0.5;
  EXPECT_NEAR(Last(out.runs.front(), "B"), 1.0 - (1.0 + t / tau) * std::exp(-t / tau), 1e-9);
}

TEST(Macro, SeveralOutputs) {
  RunOutput out = RunText(R"(MACRO P, M = PM(X, Y)
  P = X + Y
  M = X - Y
ENDMAC
S, D = PM(5.0, 3.0)
Z = INTGRL(0.0, S)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.5
PRINT S, D, Z
END
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(Last(out.runs.front(), "S"), 8.0);
  EXPECT_EQ(Last(out.runs.front(), "D"), 2.0);
  EXPECT_NEAR(Last(out.runs.front(), "Z"), 8.0, 1e-12);
}

TEST(Macro, ArgumentCountMismatchIsMessage113) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "MACRO Y = F(X)\n Y = 2*X\nENDMAC\nA = F(1.0, 2.0)\nEND\n"));
  ASSERT_FALSE(in.diagnostics().all().empty());
  const lang::Diagnostic& d = in.diagnostics().all().front();
  EXPECT_EQ(d.code, lang::DiagCode::MacroArguments);
  EXPECT_EQ(d.span.loc.line, 4u);
}

TEST(Macro, DefinitionAfterStructureIsMessage102) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "A = 1.0\nMACRO Y = F(X)\n Y = 2*X\nENDMAC\nEND\n"));
  EXPECT_EQ(in.diagnostics().all().front().code, lang::DiagCode::OutOfSequence);
  EXPECT_EQ(in.diagnostics().all().front().span.loc.line, 2u);
}

TEST(Macro, ErrorInTheBodyPointsAtTheBodyAndTheCall) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "MACRO Y = F(X)\n Y = NOSUCH(X)\nENDMAC\nA = F(1.0)\nEND\n"));
  const lang::Diagnostic& d = in.diagnostics().all().front();
  EXPECT_EQ(d.code, lang::DiagCode::UnknownFunction);
  EXPECT_EQ(d.span.loc.line, 2u);
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(d.notes.back().span.loc.line, 4u);
}

TEST(Macro, RecursionIsStopped) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "MACRO Y = F(X)\n Y = F(X)\nENDMAC\nA = F(1.0)\nEND\n"));
  EXPECT_EQ(in.diagnostics().all().front().code, lang::DiagCode::MacroDepth);
}

// A procedure is one unit of the sort: written before its input, it still
// runs after it; inside, statements run in written order with GO TO.
TEST(Procedure, SortsAsOneUnitAndRunsInOrder) {
  RunOutput out = RunText(R"(PROCEDURE C, D = P(A)
  C = 2.0*A
  IF (C .GT. 5.0) GO TO 10
  D = 0.0
  GO TO 20
10 D = 1.0
20 CONTINUE
ENDPRO
A = 3.0
Y = INTGRL(0.0, C + D)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.5
PRINT C, D, Y
END
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  EXPECT_EQ(Last(s, "C"), 6.0);
  EXPECT_EQ(Last(s, "D"), 1.0);
  EXPECT_NEAR(Last(s, "Y"), 7.0, 1e-12);  // RK5 weights sum to 1 only within rounding
}

TEST(Procedure, MissingEndproIsReported) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("p.csmp", "PROCEDURE C = P(A)\n C = A\nEND\n"));
  EXPECT_EQ(in.diagnostics().all().front().code, lang::DiagCode::UnbalancedIf);
  EXPECT_EQ(in.diagnostics().all().front().span.loc.line, 1u);
}

}  // namespace
}  // namespace intgrl::testing

namespace intgrl::testing {
namespace {

// FORTRAN DO loops and the arithmetic IF in procedural sections.
TEST(Fortran, DoLoopsAndArithmeticIf) {
  RunOutput out = RunText(R"(FIXED I, J, N
INITIAL
NOSORT
  S = 0.0
  DO 10 I = 1, 10
    S = S + FLOAT(I)
10 CONTINUE
* nested loops sharing a terminal statement, a negative step
  T = 0.0
  DO 20 I = 3, 1, -1
  DO 20 J = 1, I
20 T = T + 1.0
* F66 one-trip: the body runs once even when the limits are reversed
  U = 0.0
  DO 30 I = 5, 1
30 U = U + 1.0
  N = 7/2
  IF (S - 55.0) 40, 50, 40
40 V = -1.0
  GO TO 60
50 V = 1.0
60 CONTINUE
DYNAMIC
Y = INTGRL(0.0, 1.0)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.5
PRINT S, T, U, V, N
END
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  EXPECT_EQ(Last(s, "S"), 55.0);
  EXPECT_EQ(Last(s, "T"), 6.0);  // 3 + 2 + 1
  EXPECT_EQ(Last(s, "U"), 1.0);
  EXPECT_EQ(Last(s, "V"), 1.0);
  EXPECT_EQ(Last(s, "N"), 3.0);  // integer division into a FIXED variable
}

TEST(Fortran, DoInASortedSectionIsAnError) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("d.csmp", "DO 10 I=1,2\n10 X = 1.0\nEND\n"));
  EXPECT_EQ(in.diagnostics().all().front().code, lang::DiagCode::ProceduralInSorted);
}

}  // namespace
}  // namespace intgrl::testing

namespace intgrl::testing {
namespace {

TEST(Fortran, IntegerPowersAndLinearBlocksWithIntegerArguments) {
  RunOutput out = RunText(R"(FIXED N, M
INITIAL
NOSORT
  N = 2
  M = N**(-1)
  K = N**(-1)
  J = 2.0**(-1)
DYNAMIC
Y = LEDLAG(1, 2, 1.0)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT M, K, J, Y
END
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  EXPECT_EQ(Last(s, "M"), 0.0);  // INTEGER ** negative INTEGER
  EXPECT_EQ(Last(s, "K"), 0.0);  // the same value stored in a REAL
  EXPECT_EQ(Last(s, "J"), 0.5);
  // (s+1)/(2s+1) on a unit step from rest: 1/2 + (1 - 1/2)(1 - exp(-t/2)).
  EXPECT_NEAR(Last(s, "Y"), 0.5 + 0.5 * (1.0 - std::exp(-0.5)), 1e-9);
}

}  // namespace
}  // namespace intgrl::testing
