// The run structure of a CSMP III deck (csmp-language.md 2.1-2.3), with
// expected values worked out by hand.
#include <cmath>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Data and control cards may stand anywhere, after TERMINAL too [STEN-OUT
// ex. 2]: the PARAM and the TIMER card after TERMINAL are in force for the
// run. X' = K = 3 with RECT and DELT 0.1 from X = 0: X = 0.3*n at TIME
// 0.1*n, so 1.5 at TIME 0.5 and 3 at TIME 1 (without the PARAM, K would be
// 0 and X stay 0).
TEST(Structure, ParamAfterTerminalTakesEffect) {
  RunOutput out = RunText(R"(X=INTGRL(0.,K)
TERMINAL
Z=X
PARAM K=3.
TIMER FINTIM=1.,DELT=0.1,PRDEL=0.5
METHOD RECT
PRINT X
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.at(0);
  ASSERT_EQ(s.times.size(), 3u);
  EXPECT_NEAR(ValueAt(s, "X", 0.5), 1.5, 1e-12);
  EXPECT_NEAR(ValueAt(s, "X", 1.0), 3.0, 1e-12);
  EXPECT_EQ(out.diagnostics.find("W0130"), std::string::npos) << out.diagnostics;
}

// CSMP III evaluates DYNAMIC at every derivative evaluation and once more at
// each output time (csmp-language.md 2.2). With RKSFX, DELT = PRDEL = 0.1
// and FINTIM 1: the row at TIME 0 is one evaluation; each of the 10 steps
// is 4 stage evaluations and the evaluation of its end's row, 5. The
// counter N in the NOSORT section counts them: N = 1 + 5k in the row at
// TIME 0.1k, 51 at the end, and --stats-style counts agree.
TEST(Structure, Csmp3DynamicOncePerDerivativeEvaluationAndOnceMorePerOutput) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("count.csmp", R"(X=INTGRL(0.,1.)
NOSORT
N=N+1.
TIMER FINTIM=1.,DELT=0.1,PRDEL=0.1
METHOD RKSFX
PRINT X,N
END
STOP
)")) << in.RenderDiagnostics();
  runtime::SeriesRecorder series;
  runtime::RunStats stats;
  ASSERT_EQ(in.Run(series, &stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  const runtime::Series& s = series.runs().at(0);
  ASSERT_EQ(s.times.size(), 11u);
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    EXPECT_EQ(s.rows[k][s.column("N")], 1.0 + 5.0 * static_cast<double>(k)) << "row " << k;
  }
  EXPECT_EQ(stats.steps, 10);
  EXPECT_EQ(stats.evaluations, 51);
}

}  // namespace
}  // namespace intgrl::testing
