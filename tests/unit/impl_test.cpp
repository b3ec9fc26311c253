// IMPL (csmp-language.md 7.1): Y=IMPL(IC,P,FOFY) and the statements after it
// up to the one that sets FOFY solve Y = f(Y) by substitution until
// |Y-FOFY| <= P*|Y|; at most 100 iterations, then message 109; message 112
// for a loop that does not end in FOFY or never reads Y. The roots are
// known: Y = cos(Y) at 0.7390851332151607 (the fixed point of cos), and
// Y = 0.5*Y + TIME at Y = 2*TIME.
#include <cmath>
#include <string>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

constexpr double kCosRoot = 0.7390851332151607;

TEST(Impl, SolvesYEqualsCosY) {
  RunOutput out = RunText(R"(TITLE IMPL: Y = COS(Y)
W = 2.0*Y
Y = IMPL(0.5, 1.0E-7, FY)
FY = COS(Y)
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
METHOD RECT
PRINT Y, FY, W
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  // |Y - cos Y| <= 1e-7 |Y| puts Y within 1e-7 / (1 + sin(root)) of the root.
  EXPECT_NEAR(Last(s, "Y"), kCosRoot, 1e-7);
  EXPECT_LE(std::fabs(Last(s, "Y") - Last(s, "FY")), 1e-7 * std::fabs(Last(s, "Y")));
  // W is written before the loop but sorted after it.
  EXPECT_DOUBLE_EQ(Last(s, "W"), 2.0 * Last(s, "Y"));
}

// Y = 0.5*Y + TIME at every derivative evaluation, integrated: Z = TIME**2.
TEST(Impl, InsideTheDerivativeOfAnIntegrator) {
  RunOutput out = RunText(R"(Z = INTGRL(0.0, Y)
Y = IMPL(0.0, 1.0E-12, FY)
H = 0.5*Y
FY = H + TIME
TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.5
METHOD RK5
PRINT Y, Z
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  EXPECT_NEAR(Last(s, "Y"), 2.0, 1e-10);
  EXPECT_NEAR(Last(s, "Z"), 1.0, 1e-10);
  EXPECT_NEAR(ValueAt(s, "Z", 0.5), 0.25, 1e-10);
}

// Substitution diverges for Y = 2Y + 1: after 100 iterations, message 109
// stops the run, at the IMPL statement, with TIME and the run.
TEST(Impl, HundredIterationsIsMessage109) {
  RunOutput out = RunText(R"(Y = IMPL(1.0, 1.0E-6, FY)
FY = 2.0*Y + 1.0
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
PRINT Y
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError);
  EXPECT_TRUE(Has(out.diagnostics, "test.csmp:1:1: error[E0109]: exceeded maximum iterations on implicit "
                                   "loop: IMPL did not converge in 100 iterations"))
      << out.diagnostics;
  EXPECT_TRUE(Has(out.diagnostics, "at TIME = 0 in run 1; the run stops")) << out.diagnostics;
}

// The limit is 100 tests of the loop: FY = Y + 1 from Y = 1 gives
// |Y-FY| = 1 and Y = k at the k-th test, which passes when P*k >= 1. With
// P = 0.01000001 the 100th test passes; with P = 0.00999 the 101st would be
// needed.
TEST(Impl, TheLimitIsOneHundredIterations) {
  auto run = [](const char* p) {
    return RunText(std::string(R"(Y = IMPL(1.0, )") + p + R"(, FY)
FY = Y + 1.0
TIMER FINTIM=1.0, DELT=1.0, PRDEL=1.0
PRINT Y
END
STOP
)");
  };
  RunOutput ok = run("0.01000001");
  ASSERT_EQ(ok.status, runtime::RunStatus::Ok) << ok.diagnostics;
  EXPECT_DOUBLE_EQ(Last(ok.runs.front(), "Y"), 100.0);
  RunOutput too_many = run("0.00999");
  EXPECT_EQ(too_many.status, runtime::RunStatus::RuntimeError) << too_many.diagnostics;
  EXPECT_TRUE(Has(too_many.diagnostics, "error[E0109]")) << too_many.diagnostics;
}

TEST(Impl, LoopMustEndInFofyAndReadY) {
  Interpreter a;
  EXPECT_FALSE(a.LoadString("m.csmp", "Y = IMPL(1.0, 1.0E-6, FZ)\nFY = COS(Y)\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(a.RenderDiagnostics(), "m.csmp:1:23: error[E0112]")) << a.RenderDiagnostics();
  Interpreter b;
  EXPECT_FALSE(b.LoadString("m.csmp", "Y = IMPL(1.0, 1.0E-6, FY)\nFY = 2.0\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(b.RenderDiagnostics(), "m.csmp:1:1: error[E0112]: the loop of IMPL must read its output Y"))
      << b.RenderDiagnostics();
  Interpreter c;
  EXPECT_FALSE(c.LoadString("m.csmp", "NOSORT\nY = IMPL(1.0, 1.0E-6, FY)\nFY = COS(Y)\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(c.RenderDiagnostics(), "m.csmp:2:5: error[E1017]: IMPL must stand in a sorted section"))
      << c.RenderDiagnostics();
}

}  // namespace
}  // namespace intgrl::testing
