// Trim against known answers, and its failures.
#include <cmath>

#include <gtest/gtest.h>

#include "runtime/analysis/trim.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

struct Trimmed {
  bool ok = false;
  analysis::TrimResult result;
  std::string diagnostics;
  lang::DiagnosticSink diags;
};

Trimmed TrimFile(const std::string& file, const std::vector<std::string>& free,
                 const std::vector<std::string>& targets, std::map<std::string, double> overrides = {}) {
  Trimmed out;
  Options options;
  options.overrides = std::move(overrides);
  options.probes = targets;
  Interpreter in(options);
  if (!in.LoadFile(SourcePath(file))) {
    out.diagnostics = in.RenderDiagnostics();
    return out;
  }
  out.ok = analysis::Trim(in, analysis::TrimRequest{free, targets, {}}, out.result, out.diags);
  for (const lang::Diagnostic& d : out.diags.all()) out.diagnostics += lang::Render(d, in.sources());
  return out;
}

TEST(AnalysisTrim, SpringDeflectionUnderALoad) {
  // At rest A = (F - K X0)/M = 0: X0 = F/K = 2/8.
  Trimmed t = TrimFile("tests/analysis/mass_spring_damper.csmp", {"X0"}, {"A"}, {{"F", 2.0}});
  ASSERT_TRUE(t.ok) << t.diagnostics;
  EXPECT_NEAR(t.result.values[0], 0.25, 1e-12);
  EXPECT_NEAR(t.result.residuals[0], 0.0, 1e-10);
  EXPECT_EQ(t.result.start[0], 0.0);
}

TEST(AnalysisTrim, PendulumHeldByATorque) {
  // W' = (T - M G L SIN(TH0))/(M L^2) = 0: TH0 = ASIN(T/(M G L)), nonlinear.
  Trimmed t = TrimFile("tests/analysis/pendulum.csmp", {"TH0"}, {"WDOT"}, {{"T", 5.0}});
  ASSERT_TRUE(t.ok) << t.diagnostics;
  EXPECT_NEAR(t.result.values[0], std::asin(5.0 / (9.81 * 2.0)), 1e-12);
  EXPECT_GE(t.result.iterations, 2);
}

TEST(AnalysisTrim, TwoFreeNamesAndAnExpressionTarget) {
  // Rest at X = 0.3: X0 = 0.3 and F = K*0.3 = 2.4 (targets written as
  // expressions: and the acceleration).
  Trimmed t = TrimFile("tests/analysis/mass_spring_damper.csmp", {"X0", "F"}, {"X-0.3", "A*M"});
  ASSERT_TRUE(t.ok) << t.diagnostics;
  EXPECT_NEAR(t.result.values[0], 0.3, 1e-12);
  EXPECT_NEAR(t.result.values[1], 2.4, 1e-11);
  EXPECT_NEAR(t.result.point.slots[0] + t.result.point.slots[1], 0.3, 1e-12);  // V = 0, X = 0.3
}

TEST(AnalysisTrim, NoRealSolutionIsReported) {
  // X0**2 + 1 is never 0: Newton cannot reduce it below 1 (E1093).
  Trimmed t = TrimFile("tests/analysis/mass_spring_damper.csmp", {"X0"}, {"X**2+1.0"}, {{"X0", 0.5}});
  EXPECT_FALSE(t.ok);
  EXPECT_TRUE(Has(t.diagnostics, "E1093")) << t.diagnostics;
  EXPECT_TRUE(Has(t.diagnostics, "X0 = ")) << t.diagnostics;
}

TEST(AnalysisTrim, TargetThatIgnoresTheFreeNameIsReported) {
  Trimmed t = TrimFile("tests/analysis/mass_spring_damper.csmp", {"C"}, {"X-1.0"});
  EXPECT_FALSE(t.ok);
  EXPECT_TRUE(Has(t.diagnostics, "the targets do not change with C")) << t.diagnostics;
}

TEST(AnalysisTrim, TargetSyntaxErrorPointsIntoTheTarget) {
  Options options;
  options.probes = {"X*(A+"};
  Interpreter in(options);
  EXPECT_FALSE(in.LoadFile(SourcePath("tests/analysis/mass_spring_damper.csmp")));
  const std::string text = in.RenderDiagnostics();
  EXPECT_TRUE(Has(text, "--target:1:")) << text;
  EXPECT_TRUE(Has(text, "X*(A+")) << text;
}

}  // namespace
}  // namespace intgrl::testing
