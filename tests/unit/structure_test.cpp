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

}  // namespace
}  // namespace intgrl::testing
