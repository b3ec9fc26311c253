// The functional blocks against their definitions (csmp-language.md sections
// 2.4 and 7.1-7.3), through small CSMP III listings: no DERIVATIVE card, so
// the statements are DYNAMIC and run at every derivative evaluation; memory
// blocks change their history only at the KEEP = 1 evaluation that starts
// each step, and hold their output through the step's stages.
//
// Expected values are closed-form solutions or worked out by hand on the
// DELT grid (binary fractions such as 0.125, so that event times are exact),
// never taken from intgrl. A row of the Series at TIME t holds the values of
// the KEEP evaluation at t.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lang/expand_blocks.h"
#include "stdlib/functions.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Runs a listing that must load and run cleanly; returns its first run.
runtime::Series RunOk(const std::string& text, RunOutput* keep = nullptr) {
  RunOutput out = RunText(text);
  EXPECT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_FALSE(out.runs.empty());
  runtime::Series s = out.runs.empty() ? runtime::Series{} : out.runs.front();
  if (keep != nullptr) *keep = std::move(out);
  return s;
}

// Checks `name` at every row against expected(t), within `tolerance`; a
// failure shows the first rows that differ and how many do.
void ExpectEveryRow(const runtime::Series& s, const std::string& name,
                    const std::function<double(double)>& expected, double tolerance = 0.0) {
  int c = s.column(name);
  ASSERT_GE(c, 0) << name << " is not recorded";
  ASSERT_FALSE(s.times.empty());
  int bad = 0;
  std::string shown;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    double t = s.times[k];
    double want = expected(t);
    double got = s.rows[k][c];
    bool ok = tolerance == 0.0 ? got == want : std::abs(got - want) <= tolerance;
    if (ok) continue;
    if (++bad <= 3) {
      shown += (::testing::Message() << "\n  TIME " << t << ": " << got << ", expected " << want).GetString();
    }
  }
  EXPECT_EQ(bad, 0) << name << " differs at " << bad << " of " << s.times.size() << " rows"
                    << " (tolerance " << tolerance << "):" << shown;
}

// The number of times `needle` occurs in `text`.
int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// ---------------------------------------------------------------------------
// REALPL, LEDLAG, CMPXPL: expansions into INTGRL, against closed forms.

TEST(BlocksRealpl, StepResponseIsOneMinusExp) {
  const char* text = R"(TITLE REALPL STEP RESPONSE
X = STEP(0.0)
Y = REALPL(0.0, 2.0, X)
Y2 = REALPL(3.0, 0.5, X)
METHOD RK5
TIMER FINTIM=4.0, DELT=0.01, PRDEL=0.1
PRINT Y, Y2
END
STOP
)";
  runtime::Series s = RunOk(text);
  EXPECT_EQ(s.times.size(), 41u);
  // P*Y' + Y = X, Y(0) = IC:  Y = X + (IC - X)*exp(-t/P).
  ExpectEveryRow(s, "Y", [](double t) { return 1.0 - std::exp(-t / 2.0); }, 1e-8);
  ExpectEveryRow(s, "Y2", [](double t) { return 1.0 + 2.0 * std::exp(-t / 0.5); }, 1e-8);
  EXPECT_EQ(ValueAt(s, "Y", 0.0), 0.0);
  EXPECT_EQ(ValueAt(s, "Y2", 0.0), 3.0);
}

TEST(BlocksLedlag, StepAndRampFromRest) {
  // (P1 s + 1)/(P2 s + 1) with its internal lag starting at 0:
  //   step:  Y = P1/P2 + (1 - P1/P2)*(1 - exp(-t/P2))
  //   ramp:  Y = t + (P1 - P2)*(1 - exp(-t/P2))
  const char* text = R"(TITLE LEDLAG
X = STEP(0.0)
R = RAMP(0.0)
YS = LEDLAG(3.0, 2.0, X)
YR = LEDLAG(0.5, 2.0, R)
YL = LEDLAG(0.0, 2.0, X)
METHOD RK5
TIMER FINTIM=6.0, DELT=0.01, PRDEL=0.1
PRINT YS, YR, YL
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "YS", [](double t) { return 1.5 + (1.0 - 1.5) * (1.0 - std::exp(-t / 2.0)); },
                 1e-8);
  ExpectEveryRow(s, "YR", [](double t) { return t + (0.5 - 2.0) * (1.0 - std::exp(-t / 2.0)); },
                 1e-8);
  ExpectEveryRow(s, "YL", [](double t) { return 1.0 - std::exp(-t / 2.0); }, 1e-8);
  EXPECT_EQ(ValueAt(s, "YS", 0.0), 1.5);  // the lead passes the step through at once
}

// Y'' + 2 z w Y' + w^2 Y = X (X constant), Y(0) = y0, Y'(0) = v0:
//   Y = X/w^2 + exp(-z w t) (A cos(wd t) + B sin(wd t)),
//   wd = w sqrt(1 - z^2), A = y0 - X/w^2, B = (v0 + z w A)/wd.
double SecondOrder(double t, double x, double y0, double v0, double z, double w) {
  double wd = w * std::sqrt(1.0 - z * z);
  double a = y0 - x / (w * w);
  double b = (v0 + z * w * a) / wd;
  return x / (w * w) + std::exp(-z * w * t) * (a * std::cos(wd * t) + b * std::sin(wd * t));
}

TEST(BlocksCmpxpl, UnderdampedStepAndInitialConditions) {
  const char* text = R"(TITLE CMPXPL
X = STEP(0.0)
Y = CMPXPL(0.0, 0.0, 0.2, 3.0, X)
YN = CMPXPL(0.0, 0.0, 0.2, 3.0, 9.0)
YI = CMPXPL(0.5, 2.0, 0.2, 3.0, X)
YV = CMPXPL(0.0, 2.0, 0.2, 3.0, 0.0)
METHOD RK5
TIMER FINTIM=5.0, DELT=0.01, PRDEL=0.01
PRINT Y, YN, YI, YV
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "Y", [](double t) { return SecondOrder(t, 1.0, 0.0, 0.0, 0.2, 3.0); }, 1e-8);
  ExpectEveryRow(s, "YN", [](double t) { return SecondOrder(t, 9.0, 0.0, 0.0, 0.2, 3.0); }, 1e-8);
  ExpectEveryRow(s, "YI", [](double t) { return SecondOrder(t, 1.0, 0.5, 2.0, 0.2, 3.0); }, 1e-8);
  // Only the initial slope: Y = (IC2/wd) exp(-z w t) sin(wd t).
  const double wd = 3.0 * std::sqrt(1.0 - 0.04);
  ExpectEveryRow(s, "YV", [wd](double t) { return 2.0 / wd * std::exp(-0.6 * t) * std::sin(wd * t); },
                 1e-8);
  // Y(0) = IC1 and Y'(0) = IC2: the slope over the first 0.01 is IC2 to O(DELT).
  EXPECT_EQ(ValueAt(s, "YI", 0.0), 0.5);
  EXPECT_EQ(ValueAt(s, "YV", 0.0), 0.0);
  EXPECT_NEAR((ValueAt(s, "YV", 0.01) - ValueAt(s, "YV", 0.0)) / 0.01, 2.0, 0.02);
  // The step response settles at X/w^2 and first overshoots by exp(-z pi/sqrt(1-z^2)).
  EXPECT_NEAR(ValueAt(s, "YN", 5.0), 1.0, 0.06);
  double peak = 0.0;
  for (double v : s.values("YN")) peak = std::max(peak, v);
  EXPECT_NEAR(peak, 1.0 + std::exp(-0.2 * 3.14159265358979 / std::sqrt(0.96)), 1e-4);
}

// ---------------------------------------------------------------------------
// MODINT: integrate, reset, hold.

TEST(BlocksModint, IntegrateResetAndHoldModes) {
  // The modes are sampled by ZHOLD at the start of each step, so they are
  // constant through each step and change exactly on the grid:
  //   [0,0.5)  X1=1, X2=1   integrate (X1 > 0 wins over the reset)
  //   [0.5,1)  X1=1, X2=0   integrate
  //   [1,2)    X1=0, X2=0   hold (zero is not > 0)
  //   [2,2.5)  X1=0, X2=1   reset to IC
  //   [2.5,3)  X1=0, X2=0   hold
  //   [3,4]    X1=1, X2=0   integrate
  const char* text = R"(TITLE MODINT
X1 = ZHOLD(1.0, 1.0 - STEP(1.0) + STEP(3.0))
X2 = ZHOLD(1.0, 1.0 - STEP(0.5) + STEP(2.0) - STEP(2.5))
Y = MODINT(0.5, X1, X2, 2.0)
METHOD RKSFX
TIMER FINTIM=4.0, DELT=0.125, PRDEL=0.125
PRINT Y, X1, X2
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "X1", [](double t) { return t < 1.0 || t >= 3.0 ? 1.0 : 0.0; });
  ExpectEveryRow(s, "Y", [](double t) {
    if (t <= 1.0) return 0.5 + 2.0 * t;
    if (t < 2.0) return 2.5;
    if (t < 3.0) return 0.5;
    return 0.5 + 2.0 * (t - 3.0);
  }, 1e-12);
  EXPECT_EQ(ValueAt(s, "Y", 0.0), 0.5);
  EXPECT_NEAR(ValueAt(s, "Y", 4.0), 2.5, 1e-12);
}

// ---------------------------------------------------------------------------
// DERIV

TEST(BlocksDeriv, RampSlopeAfterTheFirstStep) {
  const char* text = R"(TITLE DERIV
X = 3.0*TIME + 1.0
D = DERIV(5.0, X)
R = RAMP(0.0)
DR = DERIV(-1.0, R)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.125, PRDEL=0.125
PRINT D, DR
END
STOP
)";
  runtime::Series s = RunOk(text);
  // Y(0) = IC; from the first step on, the slope.
  ExpectEveryRow(s, "D", [](double t) { return t == 0.0 ? 5.0 : 3.0; }, 1e-12);
  ExpectEveryRow(s, "DR", [](double t) { return t == 0.0 ? -1.0 : 1.0; }, 1e-12);
}

// ---------------------------------------------------------------------------
// DELAY

TEST(BlocksDelay, RampDelayedByPWithNPoints) {
  // Y(t) = X(t - P) for t >= P, 0 before. X = 2t + 1 jumps at P from 0 to 1,
  // which tells the 0 reading from the X(0) one. Sample spacings P/N against
  // DELT = 0.0625: multiples (0.125, and 0.5 with a single point), not a
  // multiple (1/6), and smaller than DELT (0.025). The samples are
  // interpolated, so a ramp comes out exactly in every case.
  const char* text = R"(TITLE DELAY
X = 2.0*TIME + 1.0
Y4 = DELAY(4, 0.5, X)
Y3 = DELAY(3, 0.5, X)
Y20 = DELAY(20, 0.5, X)
Y1 = DELAY(1, 0.5, X)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.0625, PRDEL=0.0625
PRINT Y4, Y3, Y20, Y1
END
STOP
)";
  runtime::Series s = RunOk(text);
  auto delayed = [](double t) { return t < 0.5 ? 0.0 : 2.0 * (t - 0.5) + 1.0; };
  ExpectEveryRow(s, "Y4", delayed, 1e-12);
  ExpectEveryRow(s, "Y3", delayed, 1e-12);
  ExpectEveryRow(s, "Y20", delayed, 1e-12);
  ExpectEveryRow(s, "Y1", delayed, 1e-12);
  EXPECT_EQ(ValueAt(s, "Y4", 0.4375), 0.0);
  EXPECT_NEAR(ValueAt(s, "Y4", 0.5), 1.0, 1e-12);
}

// A dead time of 0 (or less) is none: Y = X, so Z = integral of 2t = t^2,
// which RK4 integrates exactly. DELAY(3, 0., X) once sent the sampling loop
// round for ever (a fuzzer finding, tests/fuzz/regressions/). A dead time
// of 1E-9 with N = 1 (1E9 samples due per unit of TIME) keeps only the
// samples it can still read: Y = 2(t - 1E-9).
TEST(BlocksDelay, ZeroNegativeAndTinyDeadTimes) {
  const char* text = R"(TITLE DEAD TIMES OF 0, -1 AND 1E-9
X = 2.0*TIME
Y0 = DELAY(3, 0., X)
Z0 = INTGRL(0.0, Y0)
YN = DELAY(3, -1., X)
ZN = INTGRL(0.0, YN)
YT = DELAY(1, 1.0E-9, X)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.0625, PRDEL=0.125
PRINT Y0, Z0, ZN, YT
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "Y0", [](double t) { return 2.0 * t; });
  ExpectEveryRow(s, "Z0", [](double t) { return t * t; }, 1e-12);
  ExpectEveryRow(s, "ZN", [](double t) { return t * t; }, 1e-12);
  ExpectEveryRow(s, "YT", [](double t) { return t < 1e-9 ? 0.0 : 2.0 * (t - 1e-9); }, 1e-12);
}

TEST(BlocksDelay, DelayedRampIntegratesExactly) {
  // Z = integral of X(t - P) with X = 2t: (t - P)^2 for t >= P. RK4 integrates
  // a piecewise-linear integrand exactly when the delayed values at the
  // stages (between the samples) are right too.
  const char* text = R"(TITLE DELAY INSIDE A STEP
X = 2.0*TIME
Y = DELAY(4, 0.5, X)
Z = INTGRL(0.0, Y)
Y3 = DELAY(3, 0.5, X)
Z3 = INTGRL(0.0, Y3)
Y20 = DELAY(20, 0.5, X)
Z20 = INTGRL(0.0, Y20)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.0625, PRDEL=0.125
PRINT Z, Z3, Z20
END
STOP
)";
  runtime::Series s = RunOk(text);
  auto area = [](double t) { return t < 0.5 ? 0.0 : (t - 0.5) * (t - 0.5); };
  ExpectEveryRow(s, "Z", area, 1e-12);
  ExpectEveryRow(s, "Z3", area, 1e-12);
  ExpectEveryRow(s, "Z20", area, 1e-12);
}

// ---------------------------------------------------------------------------
// ZHOLD

TEST(BlocksZhold, HoldsBetweenTriggers) {
  const char* text = R"(TITLE ZHOLD
T1 = IMPULS(0.5, 1.0)
Y1 = ZHOLD(T1, TIME)
Y2 = ZHOLD(0.0, 7.0)
C = TIME - 2.0
Y3 = ZHOLD(C, TIME)
Y4 = ZHOLD(1.0, TIME)
Z1 = INTGRL(0.0, Y1)
Z4 = INTGRL(0.0, Y4)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.125, PRDEL=0.125
PRINT Y1, Y2, Y3, Y4, Z1, Z4
END
STOP
)";
  runtime::Series s = RunOk(text);
  // Sampled at the triggers 0.5, 1.5, 2.5; 0 before the first.
  ExpectEveryRow(s, "Y1", [](double t) {
    if (t < 0.5) return 0.0;
    if (t < 1.5) return 0.5;
    if (t < 2.5) return 1.5;
    return 2.5;
  });
  ExpectEveryRow(s, "Y2", [](double) { return 0.0; });  // X1 = 0 never samples
  // X1 = TIME - 2 is 0 at t = 2 exactly: still holding the initial 0.
  ExpectEveryRow(s, "Y3", [](double t) { return t <= 2.0 ? 0.0 : t; });
  ExpectEveryRow(s, "Y4", [](double t) { return t; });
  // Held through the steps: Z1 integrates a staircase, Z4 is the left Riemann
  // sum of TIME, h^2 n(n-1)/2 after n steps.
  ExpectEveryRow(s, "Z1", [](double t) {
    if (t < 0.5) return 0.0;
    if (t < 1.5) return 0.5 * (t - 0.5);
    if (t < 2.5) return 0.5 + 1.5 * (t - 1.5);
    return 0.5 + 1.5 + 2.5 * (t - 2.5);
  }, 1e-12);
  ExpectEveryRow(s, "Z4", [](double t) {
    double n = t / 0.125;
    return 0.125 * 0.125 * n * (n - 1.0) / 2.0;
  }, 1e-12);
  EXPECT_NEAR(ValueAt(s, "Z4", 3.0), 4.3125, 1e-12);
}

// ---------------------------------------------------------------------------
// HSTRSS

TEST(BlocksHstrss, TriangularInputTracesTheBacklashLoop) {
  // X rises 0 -> 2 on [0,2], falls to -2 on [2,6], rises to 0 on [6,8].
  // P1 = -0.5, P2 = 0.5: Y stays within [X - 0.5, X + 0.5], follows X - 0.5
  // while X rises and X + 0.5 while it falls, and is flat for 1 time unit
  // (the backlash width / slope) after each reversal.
  const char* text = R"(TITLE HSTRSS
X = 2.0 - ABS(TIME - 2.0) + 2.0*RAMP(6.0)
Y = HSTRSS(0.0, -0.5, 0.5, X)
METHOD RKSFX
TIMER FINTIM=8.0, DELT=0.125, PRDEL=0.125
PRINT X, Y
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "X", [](double t) { return t <= 2.0 ? t : (t <= 6.0 ? 4.0 - t : t - 8.0); });
  ExpectEveryRow(s, "Y", [](double t) {
    if (t <= 0.5) return 0.0;        // Y(0) = IC; X has not yet taken up the slack
    if (t <= 2.0) return t - 0.5;    // rising: X - P2
    if (t <= 3.0) return 1.5;        // reversal: flat
    if (t <= 6.0) return 4.5 - t;    // falling: X - P1
    if (t <= 7.0) return -1.5;       // reversal: flat
    return t - 8.5;                  // rising again
  }, 1e-12);
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    double x = s.rows[k][s.column("X")], y = s.rows[k][s.column("Y")];
    EXPECT_GE(y, x - 0.5 - 1e-12) << "TIME " << s.times[k];
    EXPECT_LE(y, x + 0.5 + 1e-12) << "TIME " << s.times[k];
  }
}

TEST(BlocksHstrss, StartsAtItsInitialCondition) {
  // Y(0) = IC even outside the band; Y moves only when X, rising, reaches
  // Y + P2 (or, falling, Y + P1). A constant X never moves it.
  const char* text = R"(TITLE HSTRSS IC
R = TIME
YR = HSTRSS(2.0, -0.5, 0.5, R)
YC = HSTRSS(-3.0, -0.5, 0.5, 0.0)
F = -TIME
YF = HSTRSS(-2.0, -0.5, 0.5, F)
METHOD RKSFX
TIMER FINTIM=4.0, DELT=0.125, PRDEL=0.125
PRINT YR, YC, YF
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "YR", [](double t) { return t <= 2.5 ? 2.0 : t - 0.5; }, 1e-12);
  ExpectEveryRow(s, "YC", [](double) { return -3.0; });
  // Falling: Y_prev >= X - P1 = -t + 0.5 from t = 2.5 on.
  ExpectEveryRow(s, "YF", [](double t) { return t <= 2.5 ? -2.0 : 0.5 - t; }, 1e-12);
}

// ---------------------------------------------------------------------------
// RST

TEST(BlocksRst, SetResetToggle) {
  // Toggles from IMPULS at 0.5, 1.5, 2.5, 3.5, 4.5; set on [2,2.75) and
  // [3.25,3.5); reset on [3,3.75). Reset beats set, set beats toggle.
  const char* text = R"(TITLE RST
TG = IMPULS(0.5, 1.0)
S = STEP(2.0) - STEP(2.75) + STEP(3.25) - STEP(3.5)
RS = STEP(3.0) - STEP(3.75)
Y = RST(RS, S, TG)
Y0 = RST(0.0, 0.0, 0.0)
METHOD RKSFX
TIMER FINTIM=5.0, DELT=0.125, PRDEL=0.125
PRINT Y, Y0
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "Y", [](double t) {
    if (t < 0.5) return 0.0;  // Y(0) = 0
    if (t < 1.5) return 1.0;  // toggled
    if (t < 2.0) return 0.0;  // toggled back
    if (t < 3.0) return 1.0;  // set; the toggle at 2.5 is overridden by the set
    if (t < 4.5) return 0.0;  // reset (also while set at 3.25); toggle at 3.5 overridden; hold
    return 1.0;               // toggled
  });
  ExpectEveryRow(s, "Y0", [](double) { return 0.0; });
}

// ---------------------------------------------------------------------------
// IMPULS and PULSE

TEST(BlocksImpuls, FiresAtP1PlusKP2ForOneStep) {
  const char* text = R"(TITLE IMPULS
I = IMPULS(0.5, 0.75)
Z = INTGRL(0.0, I)
I0 = IMPULS(0.0, 1.0)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.125, PRDEL=0.125
PRINT I, Z, I0
END
STOP
)";
  runtime::Series s = RunOk(text);
  auto at = [](double t, std::initializer_list<double> times) {
    for (double e : times) {
      if (t == e) return 1.0;
    }
    return 0.0;
  };
  ExpectEveryRow(s, "I", [&](double t) { return at(t, {0.5, 1.25, 2.0, 2.75}); });
  ExpectEveryRow(s, "I0", [&](double t) { return at(t, {0.0, 1.0, 2.0, 3.0}); });
  // Held through its step and only that step: each impulse adds exactly DELT.
  ExpectEveryRow(s, "Z", [](double t) {
    double n = 0;
    for (double e : {0.5, 1.25, 2.0, 2.75}) n += e < t ? 1.0 : 0.0;
    return 0.125 * n;
  }, 1e-15);
}

// A period far below DELT gives an impulse at every KEEP point, and the
// impulse times inside each step are skipped by arithmetic: with P2 = 1E-12
// counting them one by one took 1.25E11 passes a step. The period of 0.5
// from 0.25 beside it still fires at 0.25 and 0.75 only.
TEST(BlocksImpuls, APeriodFarBelowDeltFiresAtEveryPoint) {
  const char* text = R"(TITLE IMPULSES FAR FASTER THAN DELT
Y = IMPULS(0., 1.0E-12)
Z = IMPULS(0.25, 0.5)
METHOD RECT
TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.125
PRINT Y, Z
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "Y", [](double) { return 1.0; });
  ExpectEveryRow(s, "Z", [](double t) { return t == 0.25 || t == 0.75 ? 1.0 : 0.0; });
}

TEST(BlocksImpuls, OffTheGridStillOncePerPeriod) {
  // 0.3 + k are not step points of DELT = 0.125: one impulse per period, of
  // one step each, at the first step point at or after 0.3 + k (0.375 + k).
  const char* text = R"(TITLE IMPULS OFF THE GRID
I = IMPULS(0.3, 1.0)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.125, PRDEL=0.125
PRINT I
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "I", [](double t) {
    return t == 0.375 || t == 1.375 || t == 2.375 ? 1.0 : 0.0;
  });
}

TEST(BlocksPulse, WidthIsExactlyP) {
  const char* text = R"(TITLE PULSE
TRIG = STEP(1.0) - STEP(1.25)
P = PULSE(0.5, TRIG)
Z = INTGRL(0.0, P)
LONG = STEP(1.0) - STEP(2.0)
PL = PULSE(0.5, LONG)
IMP = IMPULS(0.25, 2.0)
PP = PULSE(0.5, IMP)
ZI = INTGRL(0.0, PP)
P0 = PULSE(0.5, 0.0)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.125, PRDEL=0.125
PRINT P, Z, PL, PP, ZI, P0
END
STOP
)";
  runtime::Series s = RunOk(text);
  // Triggered at 1.0 by a trigger that ends before P has passed.
  ExpectEveryRow(s, "P", [](double t) { return t >= 1.0 && t < 1.5 ? 1.0 : 0.0; });
  ExpectEveryRow(s, "Z", [](double t) { return t <= 1.0 ? 0.0 : std::min(t, 1.5) - 1.0; }, 1e-15);
  EXPECT_NEAR(ValueAt(s, "Z", 3.0), 0.5, 1e-15);
  // A trigger longer than P keeps it on while X > 0.
  ExpectEveryRow(s, "PL", [](double t) { return t >= 1.0 && t < 2.0 ? 1.0 : 0.0; });
  // Triggered by one-step impulses at 0.25 and 2.25.
  ExpectEveryRow(s, "PP", [](double t) {
    return (t >= 0.25 && t < 0.75) || (t >= 2.25 && t < 2.75) ? 1.0 : 0.0;
  });
  EXPECT_NEAR(ValueAt(s, "ZI", 3.0), 1.0, 1e-15);
  ExpectEveryRow(s, "P0", [](double) { return 0.0; });  // X = 0 does not trigger
}

// ---------------------------------------------------------------------------
// RNDGEN and GAUSS

// IBM SSP RANDU, by hand: IX <- IX*65539 mod 2^31, value IX * 2^-31.
std::vector<double> Randu(std::uint64_t seed, int count) {
  std::vector<double> v;
  std::uint64_t x = seed;
  for (int i = 0; i < count; ++i) {
    x = (x * 65539u) % 2147483648u;
    v.push_back(static_cast<double>(x) / 2147483648.0);
  }
  return v;
}

const char* kNoise = R"(TITLE NOISE
U1 = RNDGEN(1.0)
U1B = RNDGEN(1.0)
U3 = RNDGEN(3.0)
G = GAUSS(7.0, 5.0, 2.0)
G7 = GAUSS(7.0, 5.0, 2.0)
G9 = GAUSS(9.0, 5.0, 2.0)
METHOD RKSFX
TIMER FINTIM=2000.0, DELT=1.0, PRDEL=1.0
PRINT U1, U1B, U3, G, G7, G9
END
STOP
)";

TEST(BlocksRandom, RnduFirstValuesForSeedOne) {
  runtime::Series s = RunOk(kNoise);
  std::vector<double> u = s.values("U1");
  ASSERT_GE(u.size(), 4u);
  // 65539, 65539^2 mod 2^31 = 393225, 393225*65539 mod 2^31 = 1769499, then 7077969.
  EXPECT_EQ(u[0], 65539.0 / 2147483648.0);
  EXPECT_EQ(u[1], 393225.0 / 2147483648.0);
  EXPECT_EQ(u[2], 1769499.0 / 2147483648.0);
  EXPECT_EQ(u[3], 7077969.0 / 2147483648.0);
  std::vector<double> expected = Randu(1, static_cast<int>(u.size()));
  for (std::size_t k = 0; k < u.size(); ++k) ASSERT_EQ(u[k], expected[k]) << "draw " << k;
  expected = Randu(3, static_cast<int>(u.size()));
  std::vector<double> u3 = s.values("U3");
  for (std::size_t k = 0; k < u3.size(); ++k) ASSERT_EQ(u3[k], expected[k]) << "draw " << k;
}

TEST(BlocksRandom, UniformOnZeroOneWithTheRightMean) {
  runtime::Series s = RunOk(kNoise);
  std::vector<double> u = s.values("U1");
  ASSERT_EQ(u.size(), 2001u);
  double sum = 0.0;
  for (double v : u) {
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1.0);
    sum += v;
  }
  // Mean 1/2, standard error sqrt(1/12)/sqrt(2001) = 0.0065; allow 4 of them.
  EXPECT_NEAR(sum / u.size(), 0.5, 0.026);
}

TEST(BlocksRandom, ReproducibleAndSeeded) {
  runtime::Series a = RunOk(kNoise);
  runtime::Series b = RunOk(kNoise);
  EXPECT_EQ(a.values("U1"), b.values("U1"));  // same listing, same numbers
  EXPECT_EQ(a.values("G"), b.values("G"));
  EXPECT_EQ(a.values("U1"), a.values("U1B"));  // same seed, same sequence
  EXPECT_EQ(a.values("G"), a.values("G7"));
  EXPECT_NE(a.values("U1"), a.values("U3"));  // different seeds differ
  EXPECT_NE(a.values("G"), a.values("G9"));
  // Not a constant.
  std::vector<double> g = a.values("G");
  ASSERT_GE(g.size(), 2u);
  EXPECT_NE(g[0], g[1]);
}

TEST(BlocksRandom, GaussIsTheSspSumOfTwelveAndHasTheRightMoments) {
  runtime::Series s = RunOk(kNoise);
  std::vector<double> g = s.values("G");
  ASSERT_EQ(g.size(), 2001u);
  // SSP GAUSS: (sum of 12 RANDU values - 6) * S + AM, with seed 7.
  std::vector<double> r = Randu(7, 24);
  double first = 0.0, second = 0.0;
  for (int i = 0; i < 12; ++i) first += r[i];
  for (int i = 12; i < 24; ++i) second += r[i];
  EXPECT_NEAR(g[0], (first - 6.0) * 2.0 + 5.0, 1e-12);
  EXPECT_NEAR(g[1], (second - 6.0) * 2.0 + 5.0, 1e-12);
  // Moments: mean 5 (standard error 2/sqrt(2001) = 0.045), standard deviation
  // 2 (standard error about 2/sqrt(2*2001) = 0.032); 4 standard errors each.
  double mean = 0.0;
  for (double v : g) mean += v;
  mean /= g.size();
  double var = 0.0;
  for (double v : g) var += (v - mean) * (v - mean);
  double sd = std::sqrt(var / (g.size() - 1));
  EXPECT_NEAR(mean, 5.0, 0.18);
  EXPECT_NEAR(sd, 2.0, 0.13);
  // The sum of 12 uniforms is bounded: |G - 5| <= 6*2.
  for (double v : g) EXPECT_LE(std::abs(v - 5.0), 12.0);
}

// ---------------------------------------------------------------------------
// AFGEN and NLFGEN

TEST(BlocksAfgen, LinearInterpolation) {
  const char* text = R"(TITLE AFGEN
FUNCTION F = 0.,1., 1.,3., 3.,-1.
Y = AFGEN(F, TIME)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.125, PRDEL=0.125
PRINT Y
END
STOP
)";
  RunOutput out;
  runtime::Series s = RunOk(text, &out);
  ExpectEveryRow(s, "Y", [](double t) { return t <= 1.0 ? 1.0 + 2.0 * t : 3.0 - 2.0 * (t - 1.0); },
                 1e-14);
  EXPECT_EQ(Count(out.diagnostics, "W0116"), 0) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "W0117"), 0) << out.diagnostics;
}

TEST(BlocksAfgen, EndValuesOutsideTheRangeWarnOnce) {
  const char* text = R"(TITLE AFGEN ABOVE
FUNCTION F = 0.,1., 1.,3., 3.,-1.
Y = AFGEN(F, TIME)
METHOD RKSFX
TIMER FINTIM=5.0, DELT=0.125, PRDEL=0.125
PRINT Y
END
STOP
)";
  RunOutput out;
  runtime::Series s = RunOk(text, &out);
  ExpectEveryRow(s, "Y", [](double t) {
    if (t <= 1.0) return 1.0 + 2.0 * t;
    if (t <= 3.0) return 3.0 - 2.0 * (t - 1.0);
    return -1.0;  // above x_n: y_n
  }, 1e-14);
  // Above the range is CSMP message 117 (below is 116), given once.
  EXPECT_EQ(Count(out.diagnostics, "W0117"), 1) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "W0116"), 0) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("test.csmp:3:"), std::string::npos) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("above"), std::string::npos) << out.diagnostics;
}

TEST(BlocksAfgen, BelowTheRangeWarnsOnce) {
  const char* text = R"(TITLE AFGEN BELOW
FUNCTION F = 1.,3., 3.,-1.
X = TIME - 1.0
Y = AFGEN(F, X)
METHOD RKSFX
TIMER FINTIM=4.0, DELT=0.125, PRDEL=0.125
PRINT Y
END
STOP
)";
  RunOutput out;
  runtime::Series s = RunOk(text, &out);
  ExpectEveryRow(s, "Y", [](double t) {
    double x = t - 1.0;
    if (x < 1.0) return 3.0;  // below x_1: y_1
    return 3.0 - 2.0 * (x - 1.0);
  }, 1e-14);
  EXPECT_EQ(Count(out.diagnostics, "W0116"), 1) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "W0117"), 0) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("test.csmp:4:"), std::string::npos) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("below"), std::string::npos) << out.diagnostics;
}

TEST(BlocksNlfgen, QuadraticThroughThePointsOfTheRule) {
  // CUBE: y = x^3 at x = 0..4. Rule of section 7.2: x in (x[i-1], x[i]] uses
  // points i-2, i-1, i; the first interval uses points 1-3.
  //   x = 0.5 (first interval), points 1-3 (0,0),(1,1),(2,8): 3x^2 - 2x = -0.25
  //   x = 1.5 (interval 3),    points 1-3:                     3.75
  //   x = 2.5 (interval 4),    points 2-4 (1,1),(2,8),(3,27):  16
  //   x = 3.5 (interval 5),    points 3-5 (2,8),(3,27),(4,64): 43.25
  // Picking the other neighbouring triple would give 3.0, 15.25 or 15.625 (the cubic).
  // G, unevenly spaced: x = 2 uses (0,1),(1,2),(3,0): 5/3; x = 3.5 uses
  // (1,2),(3,0),(4,5): 2.
  const char* text = R"(TITLE NLFGEN
FUNCTION CUBE = 0.,0., 1.,1., 2.,8., 3.,27., 4.,64.
FUNCTION G = 0.,1., 1.,2., 3.,0., 4.,5.
Y = NLFGEN(CUBE, TIME)
YG = NLFGEN(G, TIME)
METHOD RKSFX
TIMER FINTIM=5.0, DELT=0.5, PRDEL=0.5
PRINT Y, YG
END
STOP
)";
  RunOutput out;
  runtime::Series s = RunOk(text, &out);
  const double tol = 1e-13;
  EXPECT_NEAR(ValueAt(s, "Y", 0.0), 0.0, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 0.5), -0.25, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 1.0), 1.0, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 1.5), 3.75, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 2.0), 8.0, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 2.5), 16.0, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 3.0), 27.0, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 3.5), 43.25, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 4.0), 64.0, tol);
  EXPECT_NEAR(ValueAt(s, "Y", 4.5), 64.0, tol);  // above the range: y_n
  EXPECT_NEAR(ValueAt(s, "Y", 5.0), 64.0, tol);
  EXPECT_NEAR(ValueAt(s, "YG", 0.0), 1.0, tol);
  EXPECT_NEAR(ValueAt(s, "YG", 2.0), 5.0 / 3.0, tol);
  EXPECT_NEAR(ValueAt(s, "YG", 3.0), 0.0, tol);
  EXPECT_NEAR(ValueAt(s, "YG", 3.5), 2.0, tol);
  EXPECT_NEAR(ValueAt(s, "YG", 5.0), 5.0, tol);
  // One warning for each block, at its statement (above the range: 117).
  EXPECT_EQ(Count(out.diagnostics, "W0117"), 2) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "test.csmp:4:1: warning[W0117]"), 1) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "test.csmp:5:1: warning[W0117]"), 1) << out.diagnostics;
}

// CSPLIN (an FST function, in every dialect): the natural cubic spline
// through the points, by hand. SQ, the points of x*x at 0..3 (h = 1): the
// inner curvatures solve 4 m1 + m2 = 12, m1 + 4 m2 = 12, so m1 = m2 = 2.4,
// and at a midpoint y = (y0 + y1)/2 - (m0 + m1)/16: 0.35, 2.2, 6.35.
// U, (0,0), (1,1), (3,0): 6 m1 = 6 ((0-1)/2 - 1) gives m1 = -1.5; at 0.5
// 0.5 + 0.375*1.5/6 = 0.59375, at 2 (h = 2) 0.5 + 0.375*1.5*4/6 = 0.875.
TEST(BlocksFunctionTables, CsplinIsTheNaturalCubicSpline) {
  const char* text = R"(TITLE CSPLIN
FUNCTION SQ = 0.,0., 1.,1., 2.,4., 3.,9.
FUNCTION U = 0.,0., 1.,1., 3.,0.
Y = CSPLIN(SQ, TIME)
YU = CSPLIN(U, TIME)
METHOD RKSFX
TIMER FINTIM=3.5, DELT=0.5, PRDEL=0.5
PRINT Y, YU
END
STOP
)";
  RunOutput out;
  runtime::Series s = RunOk(text, &out);
  const double tol = 1e-14;
  const double y[] = {0.0, 0.35, 1.0, 2.2, 4.0, 6.35, 9.0, 9.0};  // above the range: y_n
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(ValueAt(s, "Y", 0.5 * k), y[k], tol) << 0.5 * k;
  EXPECT_NEAR(ValueAt(s, "YU", 0.5), 0.59375, tol);
  EXPECT_NEAR(ValueAt(s, "YU", 1.0), 1.0, tol);
  EXPECT_NEAR(ValueAt(s, "YU", 2.0), 0.875, tol);
  EXPECT_NEAR(ValueAt(s, "YU", 3.0), 0.0, tol);
  EXPECT_NEAR(ValueAt(s, "YU", 3.5), 0.0, tol);
  EXPECT_EQ(Count(out.diagnostics, "test.csmp:4:1: warning[W0117]"), 1) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "test.csmp:5:1: warning[W0117]"), 1) << out.diagnostics;
}

// Two points: the spline is the straight line, as AFGEN's.
TEST(BlocksFunctionTables, CsplinOfTwoPointsIsLinear) {
  runtime::Series s = RunOk("TITLE LINE\nFUNCTION L = 0.,1., 2.,5.\nY = CSPLIN(L, TIME)\nMETHOD RKSFX\n"
                            "TIMER FINTIM=2.0, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n");
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(ValueAt(s, "Y", 0.5 * k), 1.0 + k, 1e-15);
}

// The warning of the run's last point is given too: X = 1.5 is past F's
// range only at FINTIM (it was lost before, the run ending with it pending).
TEST(BlocksFunctionTables, ARangeWarningAtFintimIsReported) {
  for (const char* method : {"RKSFX", "RKS"}) {
    RunOutput out;
    runtime::Series s = RunOk(std::string("TITLE LAST\nFUNCTION F = 0.,0., 1.,2.\nY = AFGEN(F, TIME)\nMETHOD ") +
                                  method + "\nTIMER FINTIM=1.5, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n",
                              &out);
    EXPECT_DOUBLE_EQ(ValueAt(s, "Y", 1.5), 2.0);
    EXPECT_EQ(Count(out.diagnostics, "test.csmp:3:1: warning[W0117]"), 1) << method << out.diagnostics;
  }
}

TEST(BlocksFunctionTables, OddNumberOfEntriesIsE0106) {
  const char* text = R"(TITLE BAD TABLE
FUNCTION F = 0.,1., 1.,3., 3.
Y = AFGEN(F, TIME)
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
PRINT Y
END
STOP
)";
  RunOutput out = RunText(text);
  EXPECT_FALSE(out.loaded);
  EXPECT_NE(out.diagnostics.find("test.csmp:2:"), std::string::npos) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("error[E0106]"), std::string::npos) << out.diagnostics;
}

TEST(BlocksFunctionTables, XValuesMustIncreaseStrictly) {
  for (const char* values : {"0.,1., 1.,3., 0.5,4.", "0.,1., 1.,3., 1.,4."}) {
    std::string text = std::string("TITLE BAD TABLE\n* a comment card\nFUNCTION H = ") + values +
                       "\nY = AFGEN(H, TIME)\nMETHOD RKSFX\nTIMER FINTIM=1.0, DELT=0.5, "
                       "PRDEL=0.5\nPRINT Y\nEND\nSTOP\n";
    RunOutput out = RunText(text);
    EXPECT_FALSE(out.loaded) << values;
    EXPECT_NE(out.diagnostics.find("test.csmp:3:"), std::string::npos) << out.diagnostics;
    EXPECT_NE(out.diagnostics.find("error[E0106]"), std::string::npos) << out.diagnostics;
  }
}

TEST(BlocksFunctionTables, TableNeverGivenIsE0103) {
  const char* text = R"(TITLE NO TABLE
FUNCTION F = 0.,1., 1.,3.
Y = AFGEN(F, TIME)
Y2 = NLFGEN(NOPE, TIME)
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
PRINT Y, Y2
END
STOP
)";
  RunOutput out = RunText(text);
  EXPECT_FALSE(out.loaded);
  EXPECT_NE(out.diagnostics.find("test.csmp:4:"), std::string::npos) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("error[E0103]"), std::string::npos) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("NOPE"), std::string::npos) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "E0103"), 1) << out.diagnostics;
}

// AFGEN and NLFGEN keep no history, so like the FORTRAN FUNCTIONs they are
// in CSMP they may stand in expressions, two in one, nested in an intrinsic,
// under an IF and in INITIAL and TERMINAL. On the DELT = 0.25 grid:
//   AMAX = AFGEN(AMTB, T) * AFGEN(TMPTB, 5T): AMTB = 40 to T = 1, then
//   40 - 10(T - 1); TMPTB = 0.5 + 0.05*5T to 5T = 10: at T = 1.5,
//   35 * 0.875 = 30.625;
//   Y = LIMIT(0, 50, 2*NLFGEN(SQ, T) - 1) with SQ the points of x*x:
//   2T^2 - 1 (the quadratic through them is exact), held at 0 below T = .7071;
//   A = AFGEN(AMTB, 0.5) in INITIAL = 40; B = AFGEN(TMPTB, 10T) in a NOSORT IF
//   for T > 0.5, else 0 (TERMINAL's own test is the next one).
TEST(BlocksAfgen, InExpressionsAndEverySegment) {
  const char* text = R"(TITLE TABLE LOOKUPS IN EXPRESSIONS
FUNCTION AMTB = 0.,40., 1.,40., 2.,30.
FUNCTION TMPTB = 0.,0.5, 10.,1.
FUNCTION SQ = 0.,0., 1.,1., 2.,4., 3.,9.
INITIAL
A = AFGEN(AMTB, 0.5) + 0.0
DYNAMIC
T = INTGRL(0.0, 1.0)
AMAX = AFGEN(AMTB, T)*AFGEN(TMPTB, 5.0*T)
Y = LIMIT(0.0, 50.0, 2.0*NLFGEN(SQ, T) - 1.0)
NOSORT
B = 0.0
IF (T .GT. 0.5) B = AFGEN(TMPTB, 10.0*T)
TERMINAL
C = NLFGEN(SQ, 1.5)
METHOD RECT
TIMER FINTIM=2.0, DELT=0.25, PRDEL=0.25
PRINT T, AMAX, Y, A, B
END
STOP
)";
  RunOutput out;
  runtime::Series s = RunOk(text, &out);
  ExpectEveryRow(s, "AMAX", [](double t) {
    const double amtb = t <= 1.0 ? 40.0 : 40.0 - 10.0 * (t - 1.0);
    return amtb * (0.5 + 0.05 * 5.0 * t);
  }, 1e-12);
  EXPECT_NEAR(ValueAt(s, "AMAX", 1.5), 30.625, 1e-12);
  ExpectEveryRow(s, "Y", [](double t) { return std::max(0.0, 2.0 * t * t - 1.0); }, 1e-12);
  ExpectEveryRow(s, "A", [](double) { return 40.0; });
  ExpectEveryRow(s, "B", [](double t) { return t > 0.5 ? 0.5 + 0.05 * std::min(10.0 * t, 10.0) : 0.0; }, 1e-12);
  // 10T passes TMPTB's last x at T = 1: one W0117 for that use alone.
  EXPECT_EQ(Count(out.diagnostics, "W0117"), 1) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "test.csmp:13:"), 1) << out.diagnostics;
  EXPECT_EQ(Count(out.diagnostics, "W0116"), 0) << out.diagnostics;
}

TEST(BlocksAfgen, TheTableLookupInTerminalIsComputed) {
  // TERMINAL's C = NLFGEN(SQ, 1.5) = 2.25 (points 0-2 of x*x), printed in
  // the last row, which DYNAMIC's statements do not set.
  RunOutput out = RunText(R"(FUNCTION SQ = 0.,0., 1.,1., 2.,4., 3.,9.
T = INTGRL(0.0, 1.0)
TERMINAL
C = 2.0*NLFGEN(SQ, 1.5)
CALL RERUN
METHOD RECT
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
PRINT T, C
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_GE(out.runs.size(), 2u) << out.diagnostics;
  // The rerun starts from TERMINAL's value: C = 4.5 in its first row.
  EXPECT_NEAR(ValueAt(out.runs[1], "C", 0.0), 4.5, 1e-12);
}

TEST(BlocksAfgen, AMemoryBlockInAnExpressionIsStillE1005) {
  RunOutput out = RunText("FUNCTION F = 0.,1., 1.,3.\nY = 2.0*AFGEN(F, TIME) + DELAY(4, 0.5, TIME)\n"
                          "TIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\nSTOP\n");
  EXPECT_FALSE(out.loaded);
  EXPECT_EQ(Count(out.diagnostics, "error[E1005]"), 1) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("test.csmp:2:26: error[E1005]"), std::string::npos) << out.diagnostics;
}

// ---------------------------------------------------------------------------
// OUTSW

TEST(BlocksOutsw, BothOutputsAroundZero) {
  // X1 < 0: Y1 = X2, Y2 = 0; X1 >= 0 (including exactly 0): Y1 = 0, Y2 = X2.
  const char* text = R"(TITLE OUTSW
X1 = TIME - 1.0
X2 = 10.0 + TIME
Y1, Y2 = OUTSW(X1, X2)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.25, PRDEL=0.25
PRINT Y1, Y2
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "Y1", [](double t) { return t < 1.0 ? 10.0 + t : 0.0; });
  ExpectEveryRow(s, "Y2", [](double t) { return t < 1.0 ? 0.0 : 10.0 + t; });
  EXPECT_EQ(ValueAt(s, "Y1", 1.0), 0.0);
  EXPECT_EQ(ValueAt(s, "Y2", 1.0), 11.0);
}

// ---------------------------------------------------------------------------
// Switching functions at exactly zero, driven by TIME through a listing.

TEST(BlocksZeroEdges, SwitchesOnTheGrid) {
  // X = TIME - 1 passes through exactly 0 at t = 1.
  const char* text = R"(TITLE ZERO EDGES
X = TIME - 1.0
F = FCNSW(X, -1.0, 0.0, 1.0)
S = INSW(X, -1.0, 1.0)
C = COMPAR(TIME, 1.0)
L = LIMIT(0.5, 1.5, TIME)
D = DEADSP(-0.25, 0.25, X)
Q = QNTZR(0.5, X)
N = NOT(X)
A = AND(X, 1.0)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.25, PRDEL=0.25
PRINT F, S, C, L, D, Q, N, A
END
STOP
)";
  runtime::Series s = RunOk(text);
  ExpectEveryRow(s, "F", [](double t) { return t < 1.0 ? -1.0 : (t == 1.0 ? 0.0 : 1.0); });
  ExpectEveryRow(s, "S", [](double t) { return t < 1.0 ? -1.0 : 1.0; });
  ExpectEveryRow(s, "C", [](double t) { return t < 1.0 ? 0.0 : 1.0; });
  ExpectEveryRow(s, "L", [](double t) { return t < 0.5 ? 0.5 : (t > 1.5 ? 1.5 : t); });
  ExpectEveryRow(s, "D", [](double t) {
    double x = t - 1.0;
    return x > 0.25 ? x - 0.25 : (x < -0.25 ? x + 0.25 : 0.0);
  });
  // X on the grid of 0.25: the halves of P = 0.5 go down (0.25 -> 0, 0.75 -> 0.5).
  ExpectEveryRow(s, "Q", [](double t) {
    double x = t - 1.0;
    if (x <= -0.75) return -1.0;
    if (x <= -0.25) return -0.5;
    if (x <= 0.25) return 0.0;
    if (x <= 0.75) return 0.5;
    return 1.0;
  });
  ExpectEveryRow(s, "N", [](double t) { return t <= 1.0 ? 1.0 : 0.0; });
  ExpectEveryRow(s, "A", [](double t) { return t > 1.0 ? 1.0 : 0.0; });
}

// The table's columns against what they describe: the outputs column is the
// number of names left of the '=' in the row's own signature ("Y1,Y2=OUTSW"),
// a Subroutine row is a CALL, and every Expansion row has its rewrite
// (lang/expand_blocks.cpp).
TEST(BlocksTable, OutputsMatchTheSignatureAndExpansionsHaveARewrite) {
  for (const stdlib::Block& b : stdlib::AllBlocks()) {
    std::string_view sig = b.signature;
    EXPECT_EQ(lang::HasExpansion(b.name), b.kind == stdlib::BlockKind::Expansion) << b.name;
    std::size_t eq = sig.find('=');
    EXPECT_EQ(sig.starts_with("CALL "), b.kind == stdlib::BlockKind::Subroutine) << b.name;
    if (b.kind == stdlib::BlockKind::Subroutine) {  // CALL DEBUG(N,T): one hidden output, ZZDEBG
      EXPECT_EQ(b.outputs, 1) << b.name;
      continue;
    }
    ASSERT_NE(eq, std::string_view::npos) << b.name;
    std::string_view left = sig.substr(0, eq);
    int names = 1 + static_cast<int>(std::count(left.begin(), left.end(), ','));
    EXPECT_EQ(b.outputs, names) << b.name;
  }
}

}  // namespace
}  // namespace intgrl::testing
