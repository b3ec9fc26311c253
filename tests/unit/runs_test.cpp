// Multiple runs (csmp-language.md 2.7): families of runs from a list of
// PARAM values (both readings of n*v), values carried from run to run,
// RESET, CONTINUE and CALL RERUN, on small CSMP III programs whose results
// are known by hand or in closed form.
#include <cmath>
#include <sstream>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;

// Keeps the header of every run besides its samples.
class Recorder : public runtime::SeriesRecorder {
 public:
  void BeginRun(const runtime::RunHeader& run) override {
    headers.push_back(run);
    print_counts.push_back(run.print.size());
    SeriesRecorder::BeginRun(run);
  }
  std::vector<runtime::RunHeader> headers;
  std::vector<std::size_t> print_counts;
};

struct Runs {
  bool loaded = false;
  runtime::RunStatus status = runtime::RunStatus::InputError;
  std::vector<runtime::RunHeader> headers;
  std::vector<std::size_t> decks;  // the deck each planned run is made from
  std::vector<runtime::Series> series;
  std::vector<std::size_t> print_counts;
  std::string diagnostics;
  const lang::Diagnostic* first(DiagCode code) const {
    for (const lang::Diagnostic& d : all) {
      if (d.code == code) return &d;
    }
    return nullptr;
  }
  std::vector<lang::Diagnostic> all;
};

Runs RunDeck(const std::string& text, Options options = {}) {
  Interpreter in(std::move(options));
  Runs out;
  out.loaded = in.LoadString("runs.csmp", text);
  if (out.loaded) {
    Recorder r;
    out.status = in.Run(r);
    out.headers = r.headers;
    for (const runtime::RunSpec& s : in.run_specs()) out.decks.push_back(s.deck);
    out.print_counts = r.print_counts;
    out.series = std::move(r.runs());
  }
  out.diagnostics = in.RenderDiagnostics();
  out.all = in.diagnostics().all();
  return out;
}

// Euler on Y' = -K*Y from Y = 1: Y(1) = (1 - K*DELT)^8 with DELT = 1/8.
double EulerDecay(double k) {
  double y = 1.0;
  for (int n = 0; n < 8; ++n) y = y + 0.125 * (-k * y);
  return y;
}

constexpr const char* kDecayFamily = R"(TITLE DECAY FAMILY
PARAM K=(0.1,0.3,4*0.2)
Y = INTGRL(1.0, -K*Y)
METHOD RECT
TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.5
PRINT Y
END
STOP
)";

// Stenstrom: PARAM K=(0.1,0.3,4*0.2) "would result in six simulations for
// K = 0.1, 0.3, 0.5, 0.7, 0.9, 1.1".
TEST(Family, StenstromReadsNTimesVAsIncrements) {
  Runs r = RunDeck(kDecayFamily);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  const double k[] = {0.1, 0.3, 0.5, 0.7, 0.9, 1.1};
  ASSERT_EQ(r.series.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(r.headers[i].run_number, i + 1);
    EXPECT_EQ(r.headers[i].run_count, 6);
    EXPECT_EQ(r.headers[i].family_name, "K");
    EXPECT_NEAR(r.headers[i].family_value, k[i], 1e-15);
    EXPECT_NEAR(Last(r.series[i], "Y"), std::pow(1.0 - k[i] / 8.0, 8), 1e-14);
    EXPECT_NEAR(Last(r.series[i], "Y"), EulerDecay(k[i]), 1e-15);
  }
}

// The S/360 reading, by option: 3*2.0 is 2.0 three times.
TEST(Family, RepeatReadingByOption) {
  Options o;
  o.nstar = lang::NStarReading::Repeat;
  Runs r = RunDeck(R"(PARAM K=(5.0, 5.5, 3*2.0)
Y = INTGRL(1.0, -K*Y)
METHOD RECT
TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.5
PRINT Y
END
)",
                   o);
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  const double k[] = {5.0, 5.5, 2.0, 2.0, 2.0};
  ASSERT_EQ(r.headers.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(r.headers[i].family_value, k[i]);
    EXPECT_NEAR(Last(r.series[i], "Y"), EulerDecay(k[i]), 1e-15);
  }
}

TEST(Family, OneListPerDeckAndAtMostFiftyValues) {
  Runs two = RunDeck("PARAM A=(1.,2.), B=(3.,4.)\nY = A + B\nTIMER FINTIM=1.\nEND\n");
  EXPECT_FALSE(two.loaded);
  const lang::Diagnostic* d = two.first(DiagCode::BadDataValue);
  ASSERT_NE(d, nullptr) << two.diagnostics;
  EXPECT_EQ(d->span.loc.line, 1u);
  EXPECT_EQ(d->span.loc.col, 20u);  // the second list's '('

  Runs many = RunDeck("PARAM A=(1.,60*1.)\nY = A\nTIMER FINTIM=1.\nPRINT Y\nEND\n");
  ASSERT_TRUE(many.loaded) << many.diagnostics;
  const lang::Diagnostic* w = many.first(DiagCode::FamilyTooLong);
  ASSERT_NE(w, nullptr) << many.diagnostics;
  EXPECT_EQ(w->severity, lang::Severity::Warning);
  EXPECT_EQ(w->span.loc.line, 1u);
  EXPECT_EQ(w->span.loc.col, 9u);
  ASSERT_EQ(many.series.size(), 50u);
  EXPECT_EQ(Last(many.series.back(), "Y"), 50.0);  // 1, 2, ..., 50
}

// END / PARAM A=2 / END: run 2 with A = 2; run 3 changes only FINTIM and
// still has A = 2 (ex. 2 run 3 keeps ICC from run 2); a family after END
// continues the numbering of the runs.
TEST(Family, ValuesCarryOverFromRunToRun) {
  Runs r = RunDeck(R"(PARAM A=1.0
Y = INTGRL(0.0, A)
METHOD RECT
TIMER FINTIM=1.0, DELT=0.25, PRDEL=0.25
PRINT Y
END
PARAM A=2.0
END
TIMER FINTIM=2.0
END
PARAM A=(3.,4.)
END
STOP
)");
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  ASSERT_EQ(r.series.size(), 5u);
  EXPECT_EQ(Last(r.series[0], "Y"), 1.0);
  EXPECT_EQ(Last(r.series[1], "Y"), 2.0);
  EXPECT_EQ(Last(r.series[2], "Y"), 4.0);  // A = 2 over 2 time units
  EXPECT_EQ(Last(r.series[3], "Y"), 6.0);  // FINTIM = 2 carried too
  EXPECT_EQ(Last(r.series[4], "Y"), 8.0);
  EXPECT_EQ(r.headers[4].run_number, 5);
  EXPECT_EQ(r.headers[4].run_count, 5);
  EXPECT_EQ(r.decks[r.headers[4].spec_index], 3u);
}

// The PRINT table heads each member with its value.
TEST(Family, PrintTableLabelsEachMember) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("f.csmp", kDecayFamily)) << in.RenderDiagnostics();
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  ASSERT_EQ(in.Run(table), runtime::RunStatus::Ok);
  EXPECT_NE(out.str().find("RUN 1 OF 6    K = .10000\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("RUN 6 OF 6    K = 1.1000\n"), std::string::npos) << out.str();
}

// ---- RESET --------------------------------------------------------------

// Run 1 stops on FINISH at Y = 0.5 (Y = exp(-t): t = ln 2); RESET FINISH
// lets run 2 go to FINTIM; RESET PRINT and TITLE cancel those for run 3.
TEST(Reset, CancelsFinishPrintAndTitleForTheRunsAfter) {
  Runs r = RunDeck(R"(TITLE DECAY
Y = INTGRL(1.0, -Y)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1
PRINT Y
FINISH Y=0.5
END
RESET FINISH
END
RESET PRINT, TITLE
OUTPUT Y
END
STOP
)");
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  ASSERT_EQ(r.series.size(), 3u);
  EXPECT_NEAR(r.series[0].times.back(), std::log(2.0), 1e-8);
  EXPECT_EQ(r.series[1].times.back(), 2.0);
  EXPECT_NEAR(Last(r.series[1], "Y"), std::exp(-2.0), 1e-9);
  EXPECT_EQ(r.headers[1].title, "DECAY");
  EXPECT_EQ(r.print_counts[1], 1u);
  EXPECT_EQ(r.print_counts[2], 0u);
  EXPECT_EQ(r.headers[2].title, "");
  EXPECT_EQ(r.series[2].times.size(), 21u);  // the OUTPUT grid still records
}

// A RESET cancels what came before it in its own deck too, not what follows.
TEST(Reset, WithinOneDeckOnlyEarlierCardsAreCancelled) {
  Runs r = RunDeck(R"(Y = INTGRL(1.0, -Y)
Z = 2.0*Y
TIMER FINTIM=1.0, DELT=0.1
PRINT Y
END
RESET PRINT
PRINT Z
END
)");
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  ASSERT_EQ(r.headers.size(), 2u);
  ASSERT_EQ(r.headers[1].print.size(), 1u);
  EXPECT_EQ(r.headers[1].print[0].name, "Z");
}

TEST(Reset, UnknownItemIsLocated) {
  Runs r = RunDeck("Y = 1.\nTIMER FINTIM=1.\nEND\nRESET PRINT, METHOD\nEND\n");
  EXPECT_FALSE(r.loaded);
  const lang::Diagnostic* d = r.first(DiagCode::BadDataValue);
  ASSERT_NE(d, nullptr) << r.diagnostics;
  EXPECT_EQ(d->span.loc.line, 4u);
  EXPECT_EQ(d->span.loc.col, 14u);
}

// ---- CONTINUE -----------------------------------------------------------

std::string DecayTo(const char* method, const char* first_fintim, bool continued) {
  std::string s = std::string("Y = INTGRL(1.0, -Y)\nMETHOD ") + method +
                  "\nTIMER FINTIM=" + first_fintim + ", DELT=0.01, PRDEL=0.05\nPRINT Y\nEND\n";
  if (continued) s += "TIMER FINTIM=2.0\nCONTINUE\n";
  return s + "STOP\n";
}

// Y' = -Y run to 1 and CONTINUEd to 2 is, bit for bit, one run to 2 with a
// fixed-step method: TIME goes on counting DELT steps from where run 1
// stopped, and nothing is reloaded.
TEST(Continue, GoesOnBitForBitWithAFixedStep) {
  for (const char* method : {"RECT", "RKSFX", "TRAPZ"}) {
    SCOPED_TRACE(method);
    Runs whole = RunDeck(DecayTo(method, "2.0", false));
    Runs split = RunDeck(DecayTo(method, "1.0", true));
    ASSERT_EQ(whole.status, runtime::RunStatus::Ok) << whole.diagnostics;
    ASSERT_EQ(split.status, runtime::RunStatus::Ok) << split.diagnostics;
    ASSERT_EQ(split.series.size(), 2u);
    EXPECT_TRUE(split.headers[1].continued);
    EXPECT_EQ(split.headers[1].start_time, 1.0);
    const runtime::Series& a = whole.series[0];
    const runtime::Series& b1 = split.series[0];
    const runtime::Series& b2 = split.series[1];
    ASSERT_EQ(b1.times.size() + b2.times.size(), a.times.size() + 1);  // TIME 1 is in both runs
    for (std::size_t k = 0; k < b1.times.size(); ++k) {
      EXPECT_EQ(b1.times[k], a.times[k]);
      EXPECT_EQ(b1.rows[k][0], a.rows[k][0]);
    }
    for (std::size_t k = 0; k < b2.times.size(); ++k) {
      const std::size_t j = b1.times.size() - 1 + k;
      EXPECT_EQ(b2.times[k], a.times[j]) << k;
      EXPECT_EQ(b2.rows[k][0], a.rows[j][0]) << k;
    }
    EXPECT_NEAR(b2.rows.back()[0], std::exp(-2.0), std::string(method) == "RKSFX" ? 1e-9 : 2e-2);
  }
}

// After a FINISH stop the continued run starts at that time, and FINTIM is
// rounded to a whole number of output intervals after it (5.1 rule 4:
// FINTIM = H*AINT((FINTIM-TLAST)/H + 0.0001) + TLAST).
TEST(Continue, AfterAFinishStopFintimIsCountedFromTlast) {
  Runs r = RunDeck(R"(Y = INTGRL(1.0, -Y)
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.1
PRINT Y
FINISH Y=0.5
END
RESET FINISH
TIMER FINTIM=1.0
CONTINUE
STOP
)");
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  ASSERT_EQ(r.series.size(), 2u);
  const double tlast = r.series[0].times.back();
  EXPECT_NEAR(tlast, std::log(2.0), 1e-8);
  EXPECT_EQ(r.series[1].times.front(), tlast);
  const double h = 0.1;
  const double fintim = h * std::trunc((1.0 - tlast) / h + 0.0001) + tlast;
  EXPECT_NEAR(r.series[1].times.back(), fintim, 1e-12);
  EXPECT_NEAR(Last(r.series[1], "Y"), std::exp(-fintim), 1e-8);
}

TEST(Continue, NeedsARunBeforeItAndUsesTheLastValueOfAFamily) {
  Runs first = RunDeck("Y = 1.\nTIMER FINTIM=1.\nCONTINUE\n");
  EXPECT_FALSE(first.loaded);
  const lang::Diagnostic* d = first.first(DiagCode::MisplacedStatement);
  ASSERT_NE(d, nullptr) << first.diagnostics;
  EXPECT_EQ(d->span.loc.line, 3u);
  EXPECT_EQ(d->span.loc.col, 1u);

  Runs fam = RunDeck(R"(PARAM A=1.
Y = INTGRL(0., A)
METHOD RECT
TIMER FINTIM=1., DELT=0.5, PRDEL=0.5
PRINT Y
END
PARAM A=(2.,3.)
TIMER FINTIM=2.
CONTINUE
)");
  ASSERT_EQ(fam.status, runtime::RunStatus::Ok) << fam.diagnostics;
  const lang::Diagnostic* w = fam.first(DiagCode::FamilyInContinue);
  ASSERT_NE(w, nullptr) << fam.diagnostics;
  EXPECT_EQ(w->span.loc.line, 7u);
  EXPECT_EQ(w->span.loc.col, 9u);
  ASSERT_EQ(fam.series.size(), 2u);
  EXPECT_EQ(Last(fam.series[1], "Y"), 1.0 + 3.0);  // 1 from run 1, then A = 3 for 1 time unit
}

TEST(Continue, FintimMustLieAfterTheStop) {
  Runs r = RunDeck("Y = INTGRL(0., 1.)\nTIMER FINTIM=1.\nEND\nCONTINUE\n");
  EXPECT_EQ(r.status, runtime::RunStatus::InputError);
  const lang::Diagnostic* d = r.first(DiagCode::FintimZero);
  ASSERT_NE(d, nullptr) << r.diagnostics;
  EXPECT_EQ(d->span.loc.line, 4u);
}

// ---- CALL RERUN ---------------------------------------------------------

// TERMINAL raises K and asks for the run again until K passes 3: three runs
// with K = 1, 2, 3, Y(1) = exp(-K) (RK4, DELT = 0.01).
TEST(Rerun, TerminalMakesTheRunAgainWithItsValues) {
  Runs r = RunDeck(R"(PARAM K=1.0
DYNAMIC
Y = INTGRL(1.0, -K*Y)
TERMINAL
K = K + 1.0
IF (K .LT. 3.5) CALL RERUN
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT Y
END
STOP
)");
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  ASSERT_EQ(r.series.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    // Classical RK4 multiplies Y by R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24,
    // z = -K*DELT, at every step: Y(1) = R^100 (and close to exp(-K)).
    const double z = -(i + 1.0) * 0.01;
    const double rk4 = std::pow(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0, 100);
    EXPECT_NEAR(Last(r.series[i], "Y"), rk4, 1e-14);
    EXPECT_NEAR(Last(r.series[i], "Y"), std::exp(-(i + 1.0)), 2e-9);
    EXPECT_EQ(r.headers[i].rerun, i > 0);
    EXPECT_EQ(r.headers[i].run_count, 0);  // not known before the runs
  }
}

TEST(Rerun, OnlyInTerminalAndNotWithoutEnd) {
  Runs dyn = RunDeck("Y = INTGRL(0., 1.)\n      CALL RERUN\nTIMER FINTIM=1.\nEND\n");
  EXPECT_FALSE(dyn.loaded);
  const lang::Diagnostic* d = dyn.first(DiagCode::RerunOutsideTerminal);
  ASSERT_NE(d, nullptr) << dyn.diagnostics;
  EXPECT_EQ(d->span.loc.line, 2u);
  EXPECT_EQ(d->span.loc.col, 7u);

  Runs forever = RunDeck("Y = INTGRL(0., 1.)\nTERMINAL\nCALL RERUN\nTIMER FINTIM=0.1, DELT=0.1\nEND\n");
  ASSERT_TRUE(forever.loaded) << forever.diagnostics;
  EXPECT_EQ(forever.status, runtime::RunStatus::RuntimeError);
  EXPECT_NE(forever.first(DiagCode::RerunLimit), nullptr) << forever.diagnostics;
  EXPECT_EQ(forever.series.size(), 1001u);
}

// ---- Deck structure -----------------------------------------------------

TEST(Dialect, DerivativeContrlOrSaveMeanDslVs) {
  struct Case {
    const char* text;
    lang::Dialect dialect;
  } cases[] = {
      {"X = INTGRL(0., 1.)\nTIMER FINTIM=1.\nEND\n", lang::Dialect::Csmp3},
      {"DYNAMIC\nDERIVATIVE\nX = INTGRL(0., 1.)\nCONTRL FINTIM=1.\nEND\n", lang::Dialect::DslVs},
      {"DYNAMIC\nDERIVATIVE\nX = INTGRL(0., 1.)\nTIMER FINTIM=1.\nEND\nCONTRL FINTIM=2.\nEND\n",
       lang::Dialect::DslVs},
      {"DYNAMIC\nA = 1.\nCONTRL FINTIM=1.\nEND\n", lang::Dialect::DslVs},
      {"DYNAMIC\nA = 1.\nTIMER FINTIM=1.\nSAVE 0.1, A\nEND\n", lang::Dialect::DslVs},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    Interpreter in;
    ASSERT_TRUE(in.LoadString("d.csmp", c.text)) << in.RenderDiagnostics();
    EXPECT_EQ(in.model().dialect, c.dialect);
  }
  Options forced;
  forced.dialect = lang::Dialect::Csmp3;
  Interpreter in(forced);
  ASSERT_TRUE(in.LoadString("d.csmp", "A = 1.\nCONTRL FINTIM=1.\nEND\n")) << in.RenderDiagnostics();
  EXPECT_EQ(in.model().dialect, lang::Dialect::Csmp3);
}

// A deck after the last END that holds only cards of the newer kinds
// (FUNCTION, RANGE, RESET, ...) is a run, not an empty trailing deck.
TEST(Deck, ALastDeckOfNewerCardsIsARun) {
  for (const char* tail : {"FUNCTION F=0.,1.,1.,1.\n", "RANGE Y\n", "RESET PRINT\n", "PRTPLT Y\n",
                           "PREPAR Y\n", "OUTPUT Y\nPAGE GROUP\n"}) {
    SCOPED_TRACE(tail);
    Interpreter in;
    std::string text = std::string("Y = AFGEN(F, TIME)\nFUNCTION F=0.,0.,1.,1.\nTIMER FINTIM=1.\nPRINT Y\nEND\n") + tail;
    ASSERT_TRUE(in.LoadString("d.csmp", text)) << in.RenderDiagnostics();
    EXPECT_EQ(in.listing().runs.size(), 2u);
  }
}

TEST(Deck, EndjobAfterStopIsNotAnIgnoredCard) {
  Runs r = RunDeck("Y = 1.\nTIMER FINTIM=1.\nPRINT Y\nEND\nSTOP\nENDJOB\n");
  ASSERT_TRUE(r.loaded);
  EXPECT_EQ(r.first(DiagCode::MisplacedStatement), nullptr) << r.diagnostics;
  // A subprogram between STOP and ENDJOB is read as FORTRAN (docs/fst.md).
  Runs f = RunDeck("Y = 1.\nTIMER FINTIM=1.\nPRINT Y\nEND\nSTOP\n      SUBROUTINE F\n      END\nENDJOB\n");
  ASSERT_TRUE(f.loaded) << f.diagnostics;
  EXPECT_EQ(f.first(DiagCode::MisplacedStatement), nullptr) << f.diagnostics;
}

}  // namespace
}  // namespace intgrl::testing
