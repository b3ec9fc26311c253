// E1036: a step that no longer advances TIME stops the run, at the METHOD
// card's method name, naming the run (runtime/run/run_loop.cpp, ReportNoProgress).
//
// TIME at grid point n is n*DELT + TLAST (csmp-language.md 5.1 rule 7), so
// on a fresh run every step moves TIME. A CONTINUE run with a new DELT
// starts from TLAST, the time the run before stopped; when DELT is below the
// resolution of a double at TLAST, TLAST + DELT == TLAST and the method's
// step ends where it began. Here TLAST = 1e17, where doubles are 16 apart,
// and DELT = 1.
#include <gtest/gtest.h>

#include <string>

#include "runtime/api/interpreter.h"

namespace intgrl {
namespace {

constexpr const char* kContinuedBelowResolution = R"(Y = INTGRL(0.0, 1.0)
METHOD RECT
TIMER FINTIM=1.0E17, DELT=1.0E16, PRDEL=1.0E16
PRINT Y
END
TIMER FINTIM=2.0E17, DELT=1.0, PRDEL=1.0E16
CONTINUE
STOP
)";

TEST(StepUnderflow, AStepBelowTheResolutionOfTimeIsE1036AtTheMethodCard) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("model.csmp", kContinuedBelowResolution)) << in.RenderDiagnostics();
  runtime::SeriesRecorder series;
  EXPECT_EQ(in.Run(series), runtime::RunStatus::RuntimeError);
  const lang::Diagnostic* d = nullptr;
  int errors = 0;
  for (const lang::Diagnostic& x : in.diagnostics().all()) {
    if (x.code == lang::DiagCode::StepUnderflow) d = &x;
    errors += x.severity == lang::Severity::Error ? 1 : 0;
  }
  ASSERT_NE(d, nullptr) << in.RenderDiagnostics();
  EXPECT_EQ(errors, 1) << in.RenderDiagnostics();
  EXPECT_EQ(d->severity, lang::Severity::Error);
  EXPECT_EQ(d->span.loc.line, 2u);  // METHOD RECT: the method's name
  EXPECT_EQ(d->span.loc.col, 8u);
  EXPECT_NE(d->message.find("in run 2"), std::string::npos) << d->message;
  EXPECT_EQ(lang::DiagCodeName(lang::DiagCode::StepUnderflow), "E1036");
}

TEST(StepUnderflow, TheSameContinuationWithAStepTimeCanResolveGoesOn) {
  // DELT = 1e15 is representable next to 1e17: the continued run goes on.
  std::string text = kContinuedBelowResolution;
  text.replace(text.find("DELT=1.0,"), 9, "DELT=1.0E15,");
  Interpreter in;
  ASSERT_TRUE(in.LoadString("model.csmp", text)) << in.RenderDiagnostics();
  runtime::SeriesRecorder series;
  EXPECT_EQ(in.Run(series), runtime::RunStatus::Ok) << in.RenderDiagnostics();
}

}  // namespace
}  // namespace intgrl
