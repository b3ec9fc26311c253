// The notes and warnings of the catalogue that a run, not the front end,
// reports and that no other test pins down: each with a listing that draws
// it, its code, its severity, the line:col it must point at (read off the
// listing) and how the run ends.
#include <gtest/gtest.h>

#include <string>

#include "runtime/api/interpreter.h"
#include "tests/support/run_helpers.h"

namespace intgrl {
namespace {

using lang::DiagCode;
using lang::Severity;

class NullObserver : public runtime::Observer {
 public:
  void Sample(const runtime::RunHeader&, double, const double*, bool, bool) override {}
};

struct RunMessage {
  const char* listing;
  DiagCode code;
  Severity severity;
  std::uint32_t line, col;
  runtime::RunStatus status;  // how the run ends
};

void ExpectRunMessage(const RunMessage& c) {
  SCOPED_TRACE(c.listing);
  Interpreter in;
  ASSERT_TRUE(in.LoadString("run.csmp", c.listing)) << in.RenderDiagnostics();
  NullObserver none;
  EXPECT_EQ(in.Run(none), c.status) << in.RenderDiagnostics();
  testing::ExpectDiagnosticAt(in, c.code, c.severity, c.line, c.col);
}

// A listing whose run could not start is refused when it is loaded (so
// `intgrl check` refuses it as `intgrl run` does), with the message at its
// place.
void ExpectLoadRefused(const char* listing, DiagCode code, std::uint32_t line, std::uint32_t col) {
  SCOPED_TRACE(listing);
  Interpreter in;
  EXPECT_FALSE(in.LoadString("run.csmp", listing));
  testing::ExpectDiagnosticAt(in, code, Severity::Error, line, col);
}

// Message 114: a TIMER name that is not a timer variable is ignored, at the name.
TEST(RunMessages, IncorrectTimerVariableName114) {
  ExpectRunMessage({"X=INTGRL(1.,-X)\n"
                    "TIMER FINTIM=1.,DELT=.1,PRDEL=.1,DELTX=.1\n"
                    "PRINT X\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::BadTimerName, Severity::Warning, 2, 34, runtime::RunStatus::Ok});
}

// W1020: DELT larger than the output interval becomes the interval (rule 5
// of csmp-language.md 5.1), reported at the run's END card.
TEST(RunMessages, TimerAdjusted1020) {
  ExpectRunMessage({"X=INTGRL(1.,-X)\n"
                    "TIMER FINTIM=1.,DELT=.3,PRDEL=.1\n"
                    "PRINT X\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::TimerAdjusted, Severity::Warning, 2, 17, runtime::RunStatus::Ok});
}

// Message 1020 points at the value that was changed, in the deck of the run
// that changed it, even with a METHOD card in the first deck: run 2's
// DELT=0.03 (0.25/0.03 = 8.33, n = AINT(8.33+0.9) = 9) is at 6:7.
TEST(RunMessages, TimerAdjustedPointsAtTheValueInItsOwnDeck) {
  ExpectRunMessage({"X=INTGRL(1.,-X)\n"
                    "METHOD RECT\n"
                    "TIMER FINTIM=1.,PRDEL=.25\n"
                    "PRINT X\n"
                    "END\n"
                    "TIMER DELT=0.03\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::TimerAdjusted, Severity::Warning, 6, 7, runtime::RunStatus::Ok});
}

// Message 135: the run ends at the FINISH crossing X = 0.5 (TIME = ln 2), a
// note at the condition; the run itself ends normally.
TEST(RunMessages, FinishHalt135) {
  ExpectRunMessage({"X=INTGRL(1.,-X)\n"
                    "METHOD RKSFX\n"
                    "TIMER FINTIM=2.,DELT=.01,PRDEL=.1\n"
                    "FINISH X=.5\n"
                    "PRINT X\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::FinishHalt, Severity::Note, 4, 8, runtime::RunStatus::Ok});
}

// Message 134: TERMINAL asks for the run again, but the next run card is a
// CONTINUE: the rerun is cancelled, at that CONTINUE card. K = 1 after the
// first run (RERUN asked), 2 after the continued one (not asked).
TEST(RunMessages, RerunCancelledForAContinueRun134) {
  ExpectRunMessage({"PARAM K=0.\n"
                    "DYNAMIC\n"
                    "Y=INTGRL(1.,-Y)\n"
                    "TERMINAL\n"
                    "K=K+1.\n"
                    "IF (K .LT. 1.5) CALL RERUN\n"
                    "TIMER FINTIM=1.,DELT=.1\n"
                    "END\n"
                    "TIMER FINTIM=2.\n"
                    "CONTINUE\n"
                    "STOP\n",
                    DiagCode::RerunCancelled, Severity::Warning, 10, 1, runtime::RunStatus::Ok});
}

// E1053: METHOD CVODE fails otherwise than by DELMIN. X' = 1E200*X*X from
// X = 1 has its pole at TIME = 1E-200, far below DELMIN = 1E-7, so every
// trial step CVODE takes overflows the integrand (1E200 * X*X beyond 1.8E308
// once X > 1.4E54), a recoverable error each time until CVODE gives up at
// TIME 0. The message stands at the METHOD card's method.
TEST(RunMessages, MethodFailure1053) {
  ExpectRunMessage({"X=INTGRL(1.,1.0E200*X*X)\n"
                    "METHOD CVODE\n"
                    "TIMER FINTIM=1.,DELT=.1,PRDEL=.5\n"
                    "PRINT X\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::IntegrationFailed, Severity::Error, 2, 8, runtime::RunStatus::RuntimeError});
}

// E1011 for error bounds: RELERR and ABSERR of X both zero leave no step
// acceptable (csmp-language.md 5.4's test |error| <= ABSERR + RELERR*|X|
// with a nonzero error), so the run cannot start and the listing is refused
// when it is loaded; the message stands at the name on the card that made
// the second bound zero.
TEST(RunMessages, BothErrorBoundsZero1011) {
  ExpectLoadRefused("X=INTGRL(0.,1.)\n"
                    "RELERR X=0.\n"
                    "ABSERR  X=0.\n"
                    "METHOD RKS\n"
                    "TIMER FINTIM=1.,DELT=.1\n"
                    "PRINT X\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::BadDataValue, 3, 9);
  // A name-less bound sets the default, and the card is where it came from.
  ExpectLoadRefused("X=INTGRL(0.,1.)\n"
                    "ABSERR 0.\n"
                    "RELERR X=0.\n"
                    "METHOD RKS\n"
                    "TIMER FINTIM=1.,DELT=.1\n"
                    "PRINT X\n"
                    "END\n"
                    "STOP\n",
                    DiagCode::BadDataValue, 2, 1);
}

}  // namespace
}  // namespace intgrl
