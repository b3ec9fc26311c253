// The thesis's numbers under every method, CVODE included.
//
// The thesis ran its listings with METHOD RK5; intgrl's RK5 reproduces its
// chapter IV numbers (thesis_test.cpp). Run with any other method, the
// same listing must give the same numbers within that method's accuracy:
// the fourth- and fifth-order fixed-step methods to 5 significant digits,
// the first- and second-order ones within 0.5 %, the variable-step ones
// (RELERR 1E-4, ABSERR 1E-3 by default) within ABSERR, and CVODE within 1 %
// of RK5 both at its default tolerances and at matching accuracy
// (RELERR 1E-6, ABSERR 1E-8). The friction sliders THS and XS are memory
// variables: under CVODE and STIFF every evaluation sees their values at the
// last accepted point (docs/methods.md); these tests are the evidence that
// this reading keeps the thesis's numbers.
#include <cmath>

#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

const char* kBSine = "examples/thesis/appendix_b_sine.csmp";
const char* kPdStep = "examples/thesis/appendix_a_pd_step.csmp";
const char* kPdSine = "examples/thesis/appendix_a_pd_sine.csmp";

// The listing's text with cards added before its END.
std::string WithCards(const char* file, const std::string& cards) {
  std::string text = ReadFile(SourcePath(file));
  std::size_t end = text.rfind("\nEND");
  EXPECT_NE(end, std::string::npos);
  return text.insert(end + 1, cards);
}

runtime::Series RunListing(const char* file, const std::string& method,
                    std::map<std::string, double> overrides, const std::string& cards = "") {
  Options options;
  options.method = method;
  options.overrides = std::move(overrides);
  Interpreter in(options);
  EXPECT_TRUE(in.LoadString(file, WithCards(file, cards))) << in.RenderDiagnostics();
  runtime::SeriesRecorder recorder;
  EXPECT_EQ(in.Run(recorder), runtime::RunStatus::Ok) << method << "\n" << in.RenderDiagnostics();
  return recorder.runs().empty() ? runtime::Series{} : recorder.runs().front();
}

// max |THCOM - TH| over the PRINT points, as the thesis measures it.
double MaxPrintError(const runtime::Series& s) {
  double worst = 0.0;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    if (!s.print_points[k]) continue;
    worst = std::max(worst, std::abs(s.rows[k][s.column("THCOM")] - s.rows[k][s.column("TH")]));
  }
  return worst;
}

double SteadyStateError(const runtime::Series& s) { return s.values("THE").back(); }

const std::map<std::string, double> kFig423 = {{"K1", 30.0}, {"G1", 30.0}};

struct MethodTolerance {
  std::string method;
  double absolute;  // |max error - RK5's| may be this large
};

class ThesisUnderEveryMethod : public ::testing::TestWithParam<MethodTolerance> {};

TEST_P(ThesisUnderEveryMethod, ModelReferenceSineMaxErrorAsUnderRk5) {
  static const double rk5 = MaxPrintError(RunListing(kBSine, "RK5", kFig423));
  ASSERT_NEAR(rk5, 0.09086, 0.09086 * 0.005);  // Fig. 4.23
  const MethodTolerance& c = GetParam();
  double got = MaxPrintError(RunListing(kBSine, c.method, kFig423));
  EXPECT_NEAR(got, rk5, c.absolute) << c.method << ": " << got << " against RK5's " << rk5;
}

INSTANTIATE_TEST_SUITE_P(
    Methods, ThesisUnderEveryMethod,
    ::testing::Values(MethodTolerance{"RECT", 0.005 * 0.0909}, MethodTolerance{"TRAPZ", 0.005 * 0.0909},
                      MethodTolerance{"ADAMS", 0.005 * 0.0909}, MethodTolerance{"SIMP", 0.005 * 0.0909},
                      MethodTolerance{"RKSFX", 1e-5}, MethodTolerance{"RKSDP", 1e-5},
                      MethodTolerance{"RKS", 1e-3}, MethodTolerance{"MILNE", 1e-3},
                      MethodTolerance{"STIFF", 1e-3}, MethodTolerance{"CVODE", 0.01 * 0.0909},
                      MethodTolerance{"CVODEADAMS", 0.01 * 0.0909}),
    [](const auto& info) { return info.param.method; });

const std::string kMatchingAccuracy = "RELERR 1.0E-6\nABSERR 1.0E-8\n";

TEST(ThesisUnderCvode, AppendixBSineWithinOnePercentOfRk5AtMatchingAccuracy) {
  for (const auto& overrides : {kFig423, std::map<std::string, double>{{"K1", 30.0}, {"G1", 500.0}}}) {
    double rk5 = MaxPrintError(RunListing(kBSine, "RK5", overrides));
    for (const char* method : {"CVODE", "CVODEADAMS"}) {
      double got = MaxPrintError(RunListing(kBSine, method, overrides, kMatchingAccuracy));
      EXPECT_NEAR(got, rk5, 0.01 * rk5) << method << " G1=" << overrides.at("G1");
    }
  }
}

TEST(ThesisUnderCvode, AppendixAPdStepSteadyStateErrorsWithinOnePercentOfRk5) {
  // Section IV.B: MU/K1 = 0.00667, 0.01333, 0.02 for MU = 0.1, 0.2, 0.3.
  for (double mu : {0.1, 0.2, 0.3}) {
    double rk5 = SteadyStateError(RunListing(kPdStep, "RK5", {{"MU", mu}}));
    for (const char* method : {"CVODE", "CVODEADAMS", "STIFF"}) {
      double got = SteadyStateError(RunListing(kPdStep, method, {{"MU", mu}}, kMatchingAccuracy));
      EXPECT_NEAR(got, rk5, 0.01 * rk5) << method << " MU=" << mu;
      EXPECT_NEAR(got, mu / 15.0, 0.01 * mu / 15.0) << method << " MU=" << mu;
    }
  }
}

TEST(ThesisUnderCvode, AppendixAPdSineIdealMaxErrorWithinOnePercentOfRk5) {
  // Fig. 4.18: 0.12092 rad.
  std::map<std::string, double> ideal = {{"MU", 0.0}, {"SM", 0.0}};
  double rk5 = MaxPrintError(RunListing(kPdSine, "RK5", ideal));
  double got = MaxPrintError(RunListing(kPdSine, "CVODE", ideal, kMatchingAccuracy));
  EXPECT_NEAR(got, rk5, 0.01 * rk5);
}

}  // namespace
}  // namespace intgrl::testing
