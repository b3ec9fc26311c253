// --ibm-float: S/360 short hexadecimal truncation and its use in a run.
//
// The truncation is checked against values worked out by hand in
// hexadecimal and against the construction of csmp-language.md 10.2
// (scale the fraction into [1/16, 1) by powers of 16, keep 24 bits), written
// here independently of runtime/common/ibm_float.cpp. A run is checked against a
// loop that does the same arithmetic by hand.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "runtime/common/ibm_float.h"
#include "tests/support/run_helpers.h"

namespace intgrl {
namespace {

using runtime::HexFloatTruncate;

// csmp-language.md 10.2's sketch: |v| = f * 16^e with f in [1/16, 1), f
// truncated to 24 bits. Powers of 16 and 2 are exact in double.
double HexBySketch(double v) {
  if (v == 0.0) return 0.0;
  double f = std::fabs(v), scale = 1.0;
  while (f >= 1.0) { f /= 16.0; scale *= 16.0; }
  while (f < 1.0 / 16.0) { f *= 16.0; scale /= 16.0; }
  f = std::floor(f * 16777216.0) / 16777216.0;
  return std::copysign(f * scale, v);
}

TEST(HexFloat, KnownValues) {
  // 0.1 = 0x0.19999999...: six hexadecimal digits keep 0x199999.
  EXPECT_EQ(HexFloatTruncate(0.1), 1677721.0 / 16777216.0);
  EXPECT_EQ(HexFloatTruncate(-0.1), -1677721.0 / 16777216.0);
  // 1/3 = 0x0.555555...
  EXPECT_EQ(HexFloatTruncate(1.0 / 3.0), 5592405.0 / 16777216.0);
  // Just below 1/8 the leading digit is 1 (0x0.1FFFFF...): only 21
  // significant bits survive, where binary REAL*4 would keep 24.
  EXPECT_EQ(HexFloatTruncate(0.125 - std::ldexp(1.0, -40)), 0.125 - std::ldexp(1.0, -24));
  // Just below 1/4 the digit is 3: 22 bits.
  EXPECT_EQ(HexFloatTruncate(0.25 - std::ldexp(1.0, -40)), 0.25 - std::ldexp(1.0, -24));
  // 1000.1 = 0x3E8.1999...: three digits before the point, three after.
  EXPECT_EQ(HexFloatTruncate(1000.1), 1000.0 + 0x199 / 4096.0);
}

TEST(HexFloat, ExactValuesStay) {
  for (double v : {0.0, 1.0, -1.0, 0.5, 100.0, 16777215.0, 0.0625, 1.5, -2.75}) {
    EXPECT_EQ(HexFloatTruncate(v), v) << v;
  }
  EXPECT_TRUE(std::isnan(HexFloatTruncate(std::nan(""))));
  EXPECT_EQ(HexFloatTruncate(INFINITY), INFINITY);
}

TEST(HexFloat, ExponentRange) {
  // The smallest normalised short float is 16^-65, the largest just under 16^63.
  double smallest = std::ldexp(1.0, -260);
  EXPECT_EQ(HexFloatTruncate(smallest), smallest);
  EXPECT_EQ(HexFloatTruncate(smallest * 0.99), 0.0);
  double largest = std::ldexp(1.0, 252) * (1.0 - std::ldexp(1.0, -24));
  EXPECT_EQ(HexFloatTruncate(largest), largest);
  EXPECT_EQ(HexFloatTruncate(std::ldexp(1.0, 252)), INFINITY);
  EXPECT_EQ(HexFloatTruncate(-std::ldexp(1.0, 253)), -INFINITY);
}

TEST(HexFloat, AgreesWithTheSketchOnRandomValues) {
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-200, 200);
  for (int i = 0; i < 20000; ++i) {
    double v = std::ldexp(mantissa(gen), exponent(gen));
    double t = HexFloatTruncate(v);
    ASSERT_EQ(t, HexBySketch(v)) << v;
    ASSERT_EQ(HexFloatTruncate(t), t) << v;  // idempotent
    ASSERT_LE(std::fabs(t), std::fabs(v));    // toward zero
  }
}

constexpr const char* kDecay = R"(TITLE DECAY IN SHORT HEXADECIMAL FLOATING POINT
PARAM K=0.3
INCON Y0=1.0
Y=INTGRL(Y0,-K*Y)
TIMER DELT=0.1,FINTIM=1.0,PRDEL=0.1
PRINT Y
METHOD RECT
END
STOP
)";

testing::RunOutput RunDecay(bool ibm_float, const std::string& method) {
  Options options;
  options.ibm_float = ibm_float;
  options.method = method;
  Interpreter in(options);
  bool loaded = in.LoadString("decay.csmp", kDecay);
  return testing::RunInterpreter(in, loaded);
}

// RECT by hand: K is a short float; K*Y is truncated when it is made; the
// integrator forms Y + DELT*X in double (DELT is double) and the sum is
// stored as a short float.
TEST(HexFloatRun, RectDecayMatchesHandArithmetic) {
  double k = HexBySketch(0.3), y = 1.0;
  testing::RunOutput out = RunDecay(true, "");
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.at(0);
  for (int n = 0; n <= 10; ++n) {
    double t = n * 0.1;
    EXPECT_EQ(testing::ValueAt(s, "Y", t), y) << "TIME " << t;
    y = HexBySketch(y + 0.1 * -HexBySketch(k * y));
  }
}

TEST(HexFloatRun, DiffersFromDoubleInTheSeventhDigit) {
  double single = testing::ValueAt(RunDecay(true, "").runs.at(0), "Y", 1.0);
  double dbl = testing::ValueAt(RunDecay(false, "").runs.at(0), "Y", 1.0);
  EXPECT_NEAR(dbl, std::pow(0.97, 10.0), 1e-15);  // Euler in double: 0.97^10
  EXPECT_NE(single, dbl);
  EXPECT_NEAR(single, dbl, 1e-6 * dbl);
}

// RKSFX stores its states as short floats; RKSDP ("double precision")
// keeps them in double while the model's arithmetic stays short.
TEST(HexFloatRun, RksdpKeepsStatesInDouble) {
  double rksfx = testing::ValueAt(RunDecay(true, "RKSFX").runs.at(0), "Y", 1.0);
  double rksdp = testing::ValueAt(RunDecay(true, "RKSDP").runs.at(0), "Y", 1.0);
  EXPECT_EQ(HexFloatTruncate(rksfx), rksfx);
  EXPECT_NE(HexFloatTruncate(rksdp), rksdp);
  EXPECT_NEAR(rksfx, std::exp(-0.3), 1e-6);
  EXPECT_NEAR(rksdp, std::exp(-0.3), 1e-6);
}

// The thesis's PD loop under --ibm-float: the steady-state error MU/K1 of
// section IV.B, 0.00667 for MU = 0.1, as in double (thesis_test.cpp).
TEST(HexFloatRun, ThesisPdStepSteadyStateError) {
  Options options;
  options.ibm_float = true;
  options.overrides = {{"MU", 0.1}};
  Interpreter in(options);
  bool loaded = in.LoadFile(testing::SourcePath("examples/thesis/appendix_a_pd_step.csmp"));
  testing::RunOutput out = testing::RunInterpreter(in, loaded);
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.at(0);
  EXPECT_NEAR(s.rows.back()[s.column("THE")], 0.1 / 15.0, 2e-5);
}

}  // namespace
}  // namespace intgrl
