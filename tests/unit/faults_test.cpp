// Run-time faults (runtime/eval/fault_check.h, docs/diagnostics.md): each stops
// the run with its code at the statement to blame, naming the variable, TIME
// and the run; integer overflow in FIXED arithmetic warns once and goes on.
//
// The listings integrate Y' = 1 with RECT and DELT = 0.5, so Y = TIME
// exactly at every accepted point and the TIME of each fault follows by hand.
#include <gtest/gtest.h>

#include <string>

#include "runtime/api/interpreter.h"

namespace intgrl {
namespace {

using lang::DiagCode;

struct Outcome {
  runtime::RunStatus status = runtime::RunStatus::InputError;
  std::vector<lang::Diagnostic> diags;
  std::string rendered;
  std::size_t rows = 0;  // samples recorded before the stop
};

Outcome RunListing(const std::string& text, runtime::Tier tier = runtime::Tier::Auto) {
  Options options;
  options.tier = tier;
  Interpreter in(options);
  Outcome out;
  bool loaded = in.LoadString("model.csmp", text);
  EXPECT_TRUE(loaded) << in.RenderDiagnostics();
  if (loaded) {
    runtime::SeriesRecorder series;
    out.status = in.Run(series);
    for (const runtime::Series& s : series.runs()) out.rows += s.times.size();
  }
  out.diags = in.diagnostics().all();
  out.rendered = in.RenderDiagnostics();
  return out;
}

std::string Ramp(const std::string& statements) {
  return "Y = INTGRL(0.0, 1.0)\n" + statements + "METHOD RECT\nTIMER FINTIM=4.0, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n";
}

// Expects the run to stop with `code` at line:col, the message naming
// `variable` and "TIME = <time> in run <run>".
void ExpectFault(const Outcome& o, DiagCode code, std::uint32_t line, std::uint32_t col,
                 const std::string& variable, const std::string& time, int run = 1) {
  EXPECT_EQ(o.status, runtime::RunStatus::RuntimeError) << o.rendered;
  const lang::Diagnostic* d = nullptr;
  for (const lang::Diagnostic& x : o.diags) {
    if (x.code == code) d = &x;
  }
  ASSERT_NE(d, nullptr) << "expected " << lang::DiagCodeName(code) << ", got:\n" << o.rendered;
  EXPECT_EQ(d->severity, lang::Severity::Error);
  EXPECT_EQ(d->span.loc.line, line) << o.rendered;
  EXPECT_EQ(d->span.loc.col, col) << o.rendered;
  EXPECT_EQ(d->message.rfind(variable + " ", 0), 0u) << d->message;
  EXPECT_NE(d->message.find("TIME = " + time + " in run " + std::to_string(run)), std::string::npos)
      << d->message;
  int errors = 0;
  for (const lang::Diagnostic& x : o.diags) errors += x.severity == lang::Severity::Error ? 1 : 0;
  EXPECT_EQ(errors, 1) << o.rendered;  // one message, no GO TO loop report after it
}

TEST(Faults, DivisionByZeroStopsAtTheStatement) {
  // 2 - Y = 0 at TIME 2.
  Outcome o = RunListing(Ramp("X = 1.0/(2.0 - Y)\nPRINT X\n"));
  ExpectFault(o, DiagCode::DivisionByZero, 2, 1, "X", "2");
  EXPECT_EQ(o.rows, 4u);  // TIME 0, 0.5, 1, 1.5: the row at 2 is not written
}

TEST(Faults, IntegerDivisionByZero) {
  Outcome o = RunListing(Ramp("FIXED I, J\nJ = 2 - IFIX(Y)\nI = 7/J\nPRINT I\n"));
  ExpectFault(o, DiagCode::DivisionByZero, 4, 1, "I", "2");
}

TEST(Faults, SquareRootOfANegativeNumber) {
  // 1 - Y < 0 first at TIME 1.5.
  ExpectFault(RunListing(Ramp("  X = SQRT(1.0 - Y)\n")), DiagCode::SqrtNegative, 2, 3, "X", "1.5");
}

TEST(Faults, LogarithmOfZeroAndOfANegativeNumber) {
  // 1 - Y = 0 at TIME 1: ALOG(0) = -Inf.
  ExpectFault(RunListing(Ramp("X = ALOG(1.0 - Y)\n")), DiagCode::LogNotPositive, 2, 1, "X", "1");
  // ALOG10 of -0.5 at TIME 1.5 (at TIME 1 it is ALOG10(0)... 1.0 - Y + 0.5 > 0 until 1.5).
  ExpectFault(RunListing(Ramp("X = ALOG10(1.5 - Y) + 1.0\n")), DiagCode::LogNotPositive, 2, 1, "X", "1.5");
}

TEST(Faults, NegativeBaseToARealPower) {
  ExpectFault(RunListing(Ramp("X = (1.0 - Y)**0.5\n")), DiagCode::NegativeBasePower, 2, 1, "X", "1.5");
}

TEST(Faults, ANegativeBaseToAnIntegerPowerIsFine) {
  Outcome o = RunListing(Ramp("X = (1.0 - Y)**3\nZ = (1.0 - Y)**2.0\n"));
  EXPECT_EQ(o.status, runtime::RunStatus::Ok) << o.rendered;
}

TEST(Faults, OverflowToInfinity) {
  // EXP(1000*Y): EXP(500) = 1.4e217 at TIME 0.5, EXP(1000) overflows at TIME 1.
  ExpectFault(RunListing(Ramp("X = EXP(1000.0*Y)\n")), DiagCode::NonFiniteValue, 2, 1, "X", "1");
}

TEST(Faults, InInitialTheRunStopsAtTimeZero) {
  Outcome o = RunListing("INITIAL\nPARAM B=0.0\nA = 1.0/B\nDYNAMIC\nY = INTGRL(0.0, A)\n"
                  "METHOD RECT\nTIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\nSTOP\n");
  ExpectFault(o, DiagCode::DivisionByZero, 3, 1, "A", "0");
}

TEST(Faults, InDslVsDynamicOutsideDerivative) {
  Outcome o = RunListing("DYNAMIC\nX = 1.0/(1.0 - TIME)\nDERIVATIVE\nY = INTGRL(0.0, X)\n"
                  "METHOD RECT\nTIMER FINTIM=2.0, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n");
  ExpectFault(o, DiagCode::DivisionByZero, 2, 1, "X", "1");
}

TEST(Faults, TheRunNumberIsTheRunThatFailed) {
  // Run 1 with C = 1 is fine; run 2 sets C = 0.
  Outcome o = RunListing("PARAM C=1.0\nX = 1.0/C\nY = INTGRL(0.0, X)\nMETHOD RECT\n"
                  "TIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\nPARAM C=0.0\nEND\nSTOP\n");
  ExpectFault(o, DiagCode::DivisionByZero, 2, 1, "X", "0", 2);
}

// A NaN or Inf that no named variable keeps (docs/diagnostics.md): the
// IEEE flags of the accepted point's evaluation show it was made, and the
// replay finds where. The message names the statement's variable, finite.
TEST(Faults, ANanOnlyComparedStopsTheRun) {
  // SQRT(1 - Y) of -0.5 first at TIME 1.5; X stays 0 whatever the branch.
  // The same with the phases compiled: the flags are the machine's.
  for (runtime::Tier tier : {runtime::Tier::Interp, runtime::Tier::Jit}) {
    Outcome o = RunListing(Ramp("NOSORT\nX = 0.0\nIF (SQRT(1.0 - Y) .GT. 2.0) X = 1.0\n"), tier);
    ExpectFault(o, DiagCode::SqrtNegative, 4, 1, "an intermediate value", "1.5");
    EXPECT_EQ(o.rows, 3u);  // TIME 0, 0.5, 1
  }
}

TEST(Faults, AnInfinityAmax1DropsStopsTheRun) {
  // ALOG(1 - Y) = -Inf at TIME 1, and AMAX1(0, -Inf) = 0.
  Outcome o = RunListing(Ramp("Z = AMAX1(0.0, ALOG(1.0 - Y))\n"));
  ExpectFault(o, DiagCode::LogNotPositive, 2, 1, "an intermediate value", "1");
  EXPECT_NE(o.diags.back().message.find("the statement setting Z (= 0)"), std::string::npos)
      << o.rendered;
}

TEST(Faults, ADivisionByZeroASwitchDropsStopsTheRun) {
  // 1/(2 - Y) = +Inf at TIME 2 selects FCNSW's third value, 3.
  Outcome o = RunListing(Ramp("W = FCNSW(1.0/(2.0 - Y), 1.0, 2.0, 3.0)\n"));
  ExpectFault(o, DiagCode::DivisionByZero, 2, 1, "an intermediate value", "2");
}

// The variable-step methods' own arithmetic may raise the flags too (a zero
// error estimate gives an infinite step ratio, Y' = 1 has one at every
// step); only what the model's statements raise counts.
TEST(Faults, FlagsTheIntegratorRaisesAreNotFaults) {
  for (const char* method : {"RKS", "MILNE", "STIFF", "CVODE", "RKSFX"}) {
    SCOPED_TRACE(method);
    Outcome o = RunListing("Y = INTGRL(0.0, 1.0)\nX = AMAX1(0.0, Y - 1.0)\nMETHOD " + std::string(method) +
                           "\nTIMER FINTIM=4.0, DELT=0.5, PRDEL=0.5\nPRINT Y, X\nEND\nSTOP\n");
    EXPECT_EQ(o.status, runtime::RunStatus::Ok) << o.rendered;
    EXPECT_EQ(o.rows, 9u);
  }
}

// A fault in a statement a macro use made points at the macro body and,
// in a note, at the use, as the checker's messages do.
TEST(Faults, InAMacroExpansionTheNoteIsAtTheUse) {
  Outcome o = RunListing("MACRO Q=RATIO(A,B)\nQ=A/B\nENDMAC\n" +
                         Ramp("R=RATIO(1.0,2.0-Y)\n"));  // 2 - Y = 0 at TIME 2
  ExpectFault(o, DiagCode::DivisionByZero, 2, 1, "R", "2");
  const lang::Diagnostic& d = o.diags.back();
  ASSERT_EQ(d.notes.size(), 1u) << o.rendered;
  EXPECT_EQ(d.notes[0].span.loc.line, 5u);
  EXPECT_EQ(d.notes[0].span.loc.col, 1u);
  EXPECT_NE(o.rendered.find("note: in the expansion used here"), std::string::npos) << o.rendered;
}

TEST(Faults, IntegerOverflowWarnsOnceAndTheRunGoesOn) {
  // N = IFIX(Y) * 10**9: 2e9 at TIME 2 fits INTEGER*4, 3e9 at TIME 3 does not.
  Outcome o = RunListing(Ramp("FIXED N\nN = IFIX(Y)*1000000000\nPRINT N\n"));
  EXPECT_EQ(o.status, runtime::RunStatus::Ok) << o.rendered;
  int warnings = 0;
  for (const lang::Diagnostic& d : o.diags) {
    if (d.code != DiagCode::IntegerOverflow) continue;
    ++warnings;
    EXPECT_EQ(d.severity, lang::Severity::Warning);
    EXPECT_EQ(d.span.loc.line, 3u);
    EXPECT_NE(d.message.find("N = 3000000000 at TIME = 3 in run 1"), std::string::npos) << d.message;
  }
  EXPECT_EQ(warnings, 1) << o.rendered;
  EXPECT_EQ(o.rows, 9u);  // every row to FINTIM
}

// The scan after each step checks only the FIXED variables the phases set
// (fault_check.h): one that only INITIAL sets is checked at the run's first
// point, and warned about once, at TIME 0; one that DYNAMIC sets at TIME 3
// (K = 3E9) is warned about at TIME 3, as the scan of every FIXED variable
// at every point did.
TEST(Faults, IntegerOverflowOfAVariableSetOnlyInInitialWarnsAtTheFirstPoint) {
  Outcome o = RunListing("FIXED M, K\nINITIAL\nM = 3000000000.\nDYNAMIC\n"
                         "K = 0\nIF (TIME .GE. 3.0) K = 3000000000.\n" +
                         Ramp("PRINT M, K\n"));
  EXPECT_EQ(o.status, runtime::RunStatus::Ok) << o.rendered;
  std::vector<std::string> found;
  for (const lang::Diagnostic& d : o.diags) {
    if (d.code == DiagCode::IntegerOverflow) found.push_back(d.message);
  }
  ASSERT_EQ(found.size(), 2u) << o.rendered;
  EXPECT_NE(found[0].find("M = 3000000000 at TIME = 0 in run 1"), std::string::npos) << found[0];
  EXPECT_NE(found[1].find("K = 3000000000 at TIME = 3 in run 1"), std::string::npos) << found[1];
}

// TERMINAL runs once, at FINTIM (TIME = 4 here), after the last row.
std::string WithTerminal(const std::string& terminal) {
  return "DYNAMIC\nY = INTGRL(0.0, 1.0)\nTERMINAL\n" + terminal +
         "METHOD RECT\nTIMER FINTIM=4.0, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n";
}

TEST(Faults, InTerminalTheRunStopsAtTheStatementAtFintim) {
  // Y = 4 at FINTIM.
  Outcome o = RunListing(WithTerminal("Z = 1.0/(4.0 - Y)\n"));
  ExpectFault(o, DiagCode::DivisionByZero, 4, 1, "Z", "4");
  EXPECT_EQ(o.rows, 9u);  // every row was written before TERMINAL ran
}

TEST(Faults, InTerminalEachKindOfFaultHasItsCode) {
  ExpectFault(RunListing(WithTerminal("  Z = SQRT(3.0 - Y)\n")), DiagCode::SqrtNegative, 4, 3, "Z", "4");
  ExpectFault(RunListing(WithTerminal("Z = ALOG(Y - 4.0)\n")), DiagCode::LogNotPositive, 4, 1, "Z", "4");
  ExpectFault(RunListing(WithTerminal("Z = EXP(1000.0*Y)\n")), DiagCode::NonFiniteValue, 4, 1, "Z", "4");
}

TEST(Faults, InTerminalTheFaultIsFoundFromTheValuesTerminalStartedWith) {
  // W = 1 after the first statement, so the second divides by zero. Run
  // again from what TERMINAL left (W = 2) the division would be fine: the
  // statement is found only by replaying from where TERMINAL began.
  Outcome o = RunListing(WithTerminal("W = W + 1.0\nZ = 1.0/(W - 1.0)\n"));
  ExpectFault(o, DiagCode::DivisionByZero, 5, 1, "Z", "4");
}

TEST(Faults, InTerminalOfTheSecondRunTheRunNumberIsTwo) {
  // Run 1 (C = 1) is fine; run 2 sets C = 0.
  Outcome o = RunListing("PARAM C=1.0\nDYNAMIC\nY = INTGRL(0.0, 1.0)\nTERMINAL\nZ = Y/C\n"
                         "METHOD RECT\nTIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\nPARAM C=0.0\nEND\nSTOP\n");
  ExpectFault(o, DiagCode::DivisionByZero, 5, 1, "Z", "1", 2);
}

TEST(Faults, ANanOnlyComparedInTerminalStopsTheJob) {
  // SQRT(-Y) of -4 at FINTIM.
  Outcome o = RunListing(WithTerminal("Q = 0.0\nIF (SQRT(-Y) .GT. 1.0) Q = 1.0\n"));
  ExpectFault(o, DiagCode::SqrtNegative, 5, 1, "an intermediate value", "4");
}

TEST(Faults, AFaultInTerminalEndsTheJob) {
  // Run 2 is never started: the rows are those of run 1 alone.
  Outcome o = RunListing("PARAM C=0.0\nDYNAMIC\nY = INTGRL(0.0, 1.0)\nTERMINAL\nZ = Y/C\n"
                         "METHOD RECT\nTIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nPARAM C=1.0\nEND\nSTOP\n");
  ExpectFault(o, DiagCode::DivisionByZero, 5, 1, "Z", "1", 1);
  EXPECT_EQ(o.rows, 3u);
}

TEST(Faults, CodesAreStable) {
  EXPECT_EQ(lang::DiagCodeName(DiagCode::DivisionByZero), "E1027");
  EXPECT_EQ(lang::DiagCodeName(DiagCode::SqrtNegative), "E1028");
  EXPECT_EQ(lang::DiagCodeName(DiagCode::LogNotPositive), "E1029");
  EXPECT_EQ(lang::DiagCodeName(DiagCode::NegativeBasePower), "E1030");
  EXPECT_EQ(lang::DiagCodeName(DiagCode::IntegerOverflow), "W1031");
  EXPECT_EQ(lang::DiagCodeName(DiagCode::NonFiniteValue), "E1014");
}

}  // namespace
}  // namespace intgrl
