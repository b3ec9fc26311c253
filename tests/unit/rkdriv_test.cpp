// METHOD RKDRIV (runtime/solve/rkdriv.cpp): Numerical Recipes' ODEINT/RKQC,
// the reading of FST's RKDRIV driver (docs/methods.md). Checked against the
// analytic solutions and against an independent implementation of the same
// algorithm: a Python transcription of the book's Fortran ODEINT/RKQC/RK4
// (run once; its numbers are pasted below), which integrates each output
// interval as ODEINT does and carries the step from one to the next.
#include <cmath>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

struct Stepped {
  runtime::Series series;
  runtime::RunStats stats;
};

Stepped RunListing(const std::string& text, const std::string& name = "model.csmp") {
  Interpreter in;
  Stepped out;
  EXPECT_TRUE(in.LoadString(name, text)) << in.RenderDiagnostics();
  runtime::SeriesRecorder r;
  EXPECT_EQ(in.Run(r, &out.stats), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  if (!r.runs().empty()) out.series = r.runs()[0];
  return out;
}

// Y' = -Y, Y(0) = 1 to 2, output every 0.5; EPS (RELERR) 1E-6, first step
// DELT = 0.1, DELMAX 1.
constexpr const char* kDecay = R"(TITLE DECAY
INCON Y0=1.
Y = INTGRL(Y0, -Y)
METHOD RKDRIV
RELERR 1.0E-6
TIMER FINTIM=2., DELT=0.1, PRDEL=0.5, DELMAX=1.
PRINT Y
END
STOP
)";

TEST(Rkdriv, DecayAgainstTheIndependentImplementation) {
  Stepped s = RunListing(kDecay);
  // Python: 16 steps, none rejected; Y at 0.5, 1, 1.5, 2.
  const double python[] = {0.6065306553329903, 0.36787943462926576, 0.22313015414529824, 0.13533527816961186};
  ASSERT_EQ(s.series.times.size(), 5u);
  std::vector<double> y = s.series.values("Y");
  for (int k = 1; k <= 4; ++k) {
    EXPECT_NEAR(y[k], python[k - 1], 1e-14) << k;
    // The analytic solution, to the accuracy EPS asks for.
    EXPECT_NEAR(y[k], std::exp(-0.5 * k), 1e-6 * std::exp(-0.5 * k)) << k;
  }
  EXPECT_EQ(s.stats.steps, 16);
  EXPECT_EQ(s.stats.method.rejected, 0);
}

// X'' = -X, X(0) = 1, X'(0) = 0 to 10, output every 1; EPS 1E-8, first step
// 0.05, DELMAX 0.8: steps are rejected on the way.
constexpr const char* kOscillator = R"(TITLE OSCILLATOR
INCON X0=1., V0=0.
X = INTGRL(X0, V)
V = INTGRL(V0, -X)
METHOD RKDRIV
RELERR 1.0E-8
TIMER FINTIM=10., DELT=0.05, PRDEL=1., DELMAX=0.8
PRINT X, V
END
STOP
)";

TEST(Rkdriv, OscillatorAgainstTheIndependentImplementation) {
  Stepped s = RunListing(kOscillator);
  // Python: 215 steps, 6 rejected; X at TIME 1, 5 and 10, V at 10.
  ASSERT_EQ(s.series.times.size(), 11u);
  std::vector<double> x = s.series.values("X"), v = s.series.values("V");
  EXPECT_NEAR(x[1], 0.5403023059173734, 1e-13);
  EXPECT_NEAR(x[5], 0.2836621855626326, 1e-13);
  EXPECT_NEAR(x[10], -0.839071529769905, 1e-13);
  EXPECT_NEAR(v[10], 0.5440211113057316, 1e-13);
  for (int k = 0; k <= 10; ++k) EXPECT_NEAR(x[k], std::cos(k), 1e-9) << k;
  EXPECT_EQ(s.stats.steps, 215);
  EXPECT_EQ(s.stats.method.rejected, 6);
}

// FST: TRANSLATION_GENERAL DRIVER='RKDRIV'; EPS=...; DELMAX=... is METHOD
// RKDRIV with RELERR EPS and that DELMAX: the decay above, written in FST.
constexpr const char* kFstDecay = R"(TITLE DECAY
INCON Y0 = 1.
TIMER STTIME = 0.; FINTIM = 2.; DELT = 0.1; PRDEL = 0.5
TRANSLATION_GENERAL DRIVER='RKDRIV'; EPS=1.0E-6; DELMAX=1.
PRINT Y
DYNAMIC
   Y = INTGRL(Y0, -Y)
END
STOP
)";

TEST(Rkdriv, FstsDriverCardMapsToIt) {
  Stepped s = RunListing(kFstDecay, "decay.fst");
  ASSERT_EQ(s.series.times.size(), 5u);
  EXPECT_NEAR(s.series.values("Y")[4], 0.13533527816961186, 1e-14);
  EXPECT_EQ(s.stats.steps, 16);
}

}  // namespace
}  // namespace intgrl::testing
