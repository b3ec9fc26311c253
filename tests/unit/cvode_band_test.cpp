// CVODE BDF's linear solver (runtime/solve/cvode.cpp): the band solver with
// the bandwidths DERIVATIVE's dependencies give (runtime/eval/
// state_dependencies.h) when the band is narrow, the dense one otherwise,
// and the same solution either way within CVODE's tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "runtime/run/run.h"
#include "tests/support/heat_listing.h"

namespace intgrl::testing {
namespace {

struct Result {
  runtime::RunStatus status = runtime::RunStatus::InputError;
  std::vector<runtime::Series> runs;
  runtime::RunStats stats;
};

// Runs the listing's specifications under CVODE with the band solver on or
// off.
Result RunCvode(const Interpreter& in, bool band) {
  runtime::StepControl control = runtime::DefaultStepControl();
  control.cvode_band_solver = band;
  runtime::RunRequest request;
  request.tier = runtime::Tier::Interp;
  request.step_control = &control;
  lang::DiagnosticSink diags;
  const std::vector<runtime::RunSpec> specs =
      runtime::FinishRunSpecs(in.card_specs(), runtime::RunOverrides{{}, "CVODE"}, in.program(), diags);
  runtime::SeriesRecorder recorder;
  Result r;
  r.status = runtime::RunSpecs(in.program(), specs, request, recorder, diags, &r.stats);
  r.runs = std::move(recorder.runs());
  return r;
}

// The band and the dense solver's solutions at every printed point: both
// are CVODE's solution to RELERR 1E-6, ABSERR 1E-9 (the overrides below), so
// they differ by a small multiple of the tolerance, RELERR*|U| + ABSERR.
void ExpectSameWithinTolerance(const Result& band, const Result& dense) {
  ASSERT_EQ(band.status, runtime::RunStatus::Ok);
  ASSERT_EQ(dense.status, runtime::RunStatus::Ok);
  const runtime::Series& a = band.runs.front();
  const runtime::Series& b = dense.runs.front();
  ASSERT_EQ(a.times.size(), b.times.size());
  for (std::size_t k = 0; k < a.times.size(); ++k) {
    for (std::size_t j = 0; j < a.names.size(); ++j) {
      const double scale = 1e-6 * std::fabs(b.rows[k][j]) + 1e-9;
      EXPECT_NEAR(a.rows[k][j], b.rows[k][j], 20.0 * scale) << a.names[j] << " at " << a.times[k];
    }
  }
}

std::unique_ptr<Interpreter> Load(const std::string& text) {
  Options options;
  options.overrides = {{"RELERR", 1e-6}, {"ABSERR", 1e-9}};
  auto in = std::make_unique<Interpreter>(options);
  EXPECT_TRUE(in->LoadString("model.csmp", text)) << in->RenderDiagnostics();
  return in;
}

// The heat equation's second difference: state derivative i reads states
// i-1, i and i+1, bandwidths 1 and 1.
TEST(CvodeBandSolver, HeatEquationIsTridiagonalAndMatchesTheDenseSolver) {
  auto in = Load(HeatListing(100, "U1,U(1-100)"));
  const Result band = RunCvode(*in, true);
  const Result dense = RunCvode(*in, false);
  EXPECT_EQ(band.stats.method.cvode_linear_solver,
            "band, lower bandwidth 1, upper 1 (from DERIVATIVE's dependencies; 100 states)");
  EXPECT_EQ(dense.stats.method.cvode_linear_solver, "dense (the band solver is off)");
  ExpectSameWithinTolerance(band, dense);
  // The difference-quotient Jacobian: 3 evaluations per Jacobian for the
  // band, one per state (100) for the dense one.
  ASSERT_GT(band.stats.method.jacobians, 0);
  EXPECT_LT(band.stats.method.cvode_rhs_evaluations, dense.stats.method.cvode_rhs_evaluations);
}

// Reach two below the diagonal and one above (X(I) reads Y(I-2) and
// Y(I+1)), written in two DO loops: bandwidths 2 and 1.
constexpr const char* kSkewedStencil = R"(TITLE A SKEWED STENCIL OF 40 STATES
TABLE IC(1-40)=40*1.0
FIXED I
      Y=INTGRL(IC,X,40)
PROCEDURE X=RATES(Y)
      DO 10 I=1,40
      X(I) = -Y(I)
   10 CONTINUE
      DO 20 I=3,39
      X(I) = X(I) + 0.3*Y(I-2) - 0.2*Y(I+1)
   20 CONTINUE
ENDPRO
TIMER FINTIM=2.0, PRDEL=0.5
PRINT Y(1-40)
END
STOP
)";

TEST(CvodeBandSolver, BandwidthsAreTheWidestReachBelowAndAboveTheDiagonal) {
  auto in = Load(kSkewedStencil);
  const Result band = RunCvode(*in, true);
  EXPECT_EQ(band.stats.method.cvode_linear_solver,
            "band, lower bandwidth 2, upper 1 (from DERIVATIVE's dependencies; 40 states)");
  ExpectSameWithinTolerance(band, RunCvode(*in, false));
}

// Where the band does not pay or is not known, the dense solver, and
// --stats says why.
TEST(CvodeBandSolver, DenseWhenSmallWideOrNotKnown) {
  {
    auto in = Load(HeatListing(10));
    EXPECT_EQ(RunCvode(*in, true).stats.method.cvode_linear_solver, "dense (10 states, fewer than 32)");
  }
  {
    // Every derivative reads the sum of all states: a full Jacobian.
    std::string text = kSkewedStencil;
    text.replace(text.find("X(I) = -Y(I)"), 12, "X(I) = -Y(I) - 0.01*S");
    text.replace(text.find("PROCEDURE X=RATES(Y)\n"), 21, "PROCEDURE X,S=RATES(Y)\n      S = 0.0\n"
                 "      DO 5 I=1,40\n      S = S + Y(I)\n    5 CONTINUE\n");
    auto in = Load(text);
    const Result r = RunCvode(*in, true);
    EXPECT_EQ(r.stats.method.cvode_linear_solver,
              "dense (the Jacobian's band, lower bandwidth 39, upper 39, is wider than a quarter of its 40 "
              "columns)");
  }
  {
    // A jump on a state: the trace's path is not the only one.
    std::string text = kSkewedStencil;
    text.replace(text.find("   10 CONTINUE"), 14, "      IF (Y(I).LT.0.5) X(I) = 0.0\n   10 CONTINUE");
    auto in = Load(text);
    const std::string why = RunCvode(*in, true).stats.method.cvode_linear_solver;
    EXPECT_EQ(why.rfind("dense (the Jacobian's structure is not known: a jump condition depends on the "
                        "states, TIME or an earlier evaluation: ", 0),
              0u)
        << why;
    EXPECT_TRUE(Has(why, ".LT.0.5")) << why;
  }
}

}  // namespace
}  // namespace intgrl::testing
