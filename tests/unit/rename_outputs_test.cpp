// RENAME reaches every output and the command line (csmp-language.md 2.6,
// 5.5): after `RENAME TIME=DISP, DELT=DELTX, FINTIM=FTIME` every heading,
// column, key and axis that names a system variable uses the listing's name,
// the old names appear nowhere, and `--set FTIME=...` sets the final time.
#include <sstream>

#include <nlohmann/json.hpp>

#include "runtime/plot/plot_writer.h"
#include "runtime/output/print_plot.h"
#include "runtime/output/range_table.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;
using lang::Severity;

// X' = 2*DISP from X(0) = 0 is X = DISP**2, which RK4 (RKSFX) integrates
// exactly: X is 0, .25 and 1 at the output times 0, .5 and 1.
const char* kDeck = R"(TITLE RENAMED OUTPUTS
RENAME TIME=DISP, DELT=DELTX, FINTIM=FTIME
X=INTGRL(0.,2.*DISP)
TIMER FTIME=1.,DELTX=0.125,PRDEL=0.5,OUTDEL=0.5
METHOD RKSFX
PRINT X
OUTPUT X
RANGE X
END
STOP
)";

// Loads kDeck (or `text`); the observers that read the listing and the
// program are made after this.
bool Load(Interpreter& in, const char* text = kDeck) {
  bool loaded = in.LoadString("renamed.csmp", text);
  EXPECT_TRUE(loaded) << in.RenderDiagnostics();
  return loaded;
}

bool Ran(Interpreter& in, runtime::Observer& observer) {
  return in.Run(observer) == runtime::RunStatus::Ok;
}

// The print-plot's column heading is DISP and X, and its rows are labelled by
// DISP's values: at DISP = .5, X = .25 sits at round(.25*50) = 13 of the bar
// between the limits .0 and 1.0.
TEST(RenameOutputs, PrintPlotHeadingIsTheNewTimeName) {
  Interpreter in;
  ASSERT_TRUE(Load(in));
  std::ostringstream out;
  runtime::PrintPlotWriter plots(in.print_plots(), in.program(), out);
  ASSERT_TRUE(Ran(in, plots));
  const std::string text = out.str();
  EXPECT_TRUE(Has(text, "\nDISP        X\n")) << text;
  EXPECT_TRUE(Has(text, "\n.50000      .25000      I         -  +      -")) << text;
  EXPECT_FALSE(Has(text, "TIME")) << text;
}

// The same for PRTPLT and for an OUTPUT card of 6 variables (a column table).
TEST(RenameOutputs, PrtpltAndOutputTablesHeadTheirTimeColumnWithTheNewName) {
  Interpreter in;
  ASSERT_TRUE(Load(in, R"(RENAME TIME=DISP
X=INTGRL(0.,1.)
A=1.
B=2.
C=3.
D=4.
E=5.
TIMER FINTIM=1.,DELT=0.5,OUTDEL=0.5
METHOD RECT
PRTPLT X
OUTPUT X,A,B,C,D,E
END
STOP
)"));
  std::ostringstream out;
  runtime::PrintPlotWriter plots(in.print_plots(), in.program(), out);
  ASSERT_TRUE(Ran(in, plots));
  const std::string text = out.str();
  EXPECT_TRUE(Has(text, "\nDISP        X\n")) << text;
  EXPECT_TRUE(Has(text, "\nDISP          X             A             B             C             D             E\n"))
      << text;
  EXPECT_FALSE(Has(text, "TIME")) << text;
}

// GD-PORT's RANGE layout with DISP over both time columns: X is smallest, 0,
// at DISP = 0 and largest, 1, at DISP = 1.
TEST(RenameOutputs, RangeTableTimeColumnsAreTheNewTimeName) {
  Interpreter in;
  ASSERT_TRUE(Load(in));
  std::ostringstream out;
  runtime::RangeTable ranges(in.ranges(), in.program(), out);
  ASSERT_TRUE(Ran(in, ranges));
  EXPECT_EQ(out.str(),
            "\nPROBLEM DURATION  0.0000E+00 TO  1.0000E+00\n"
            "VARIABLE        MINIMUM         DISP      MAXIMUM         DISP\n"
            "X            0.0000E+00   0.0000E+00   1.0000E+00   1.0000E+00\n");
}

// The JSON series of the time is keyed DISP, and the timer values by their
// new names.
TEST(RenameOutputs, JsonKeysAreTheNewNames) {
  Interpreter in;
  ASSERT_TRUE(Load(in));
  runtime::JsonWriter json(std::vector<runtime::OutputVariable>{});
  ASSERT_TRUE(Ran(in, json));
  std::ostringstream out;
  json.Write(out, runtime::JsonSummary{"renamed.csmp", "ok", 1, 0, 0, {}});
  nlohmann::json doc = nlohmann::json::parse(out.str());
  const nlohmann::json& run = doc["runs"][0];
  EXPECT_EQ(run["series"]["DISP"], nlohmann::json({0.0, 0.5, 1.0}));
  EXPECT_FALSE(run["series"].contains("TIME")) << run["series"].dump();
  EXPECT_EQ(run["timer"]["FTIME"], 1.0);
  EXPECT_EQ(run["timer"]["DELTX"], 0.125);
  EXPECT_FALSE(run["timer"].contains("FINTIM")) << run["timer"].dump();
  EXPECT_FALSE(run["timer"].contains("DELT")) << run["timer"].dump();
}

// The PRINT banner names the timer values as the listing does, each in its
// old place (DELTX over column 3, DELMIN 15, FTIME 28, PRDEL 40, ...).
TEST(RenameOutputs, TimerBannerUsesTheNewNames) {
  Interpreter in;
  ASSERT_TRUE(Load(in));
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  ASSERT_TRUE(Ran(in, table));
  EXPECT_TRUE(Has(out.str(), "\n   DELTX       DELMIN       FTIME       PRDEL       OUTDEL      DELMAX\n"))
      << out.str();
  EXPECT_FALSE(Has(out.str(), "FINTIM")) << out.str();
}

// CALL DEBUG's header line names KEEP, DELT and TIME as the listing does.
TEST(RenameOutputs, DebugDumpHeaderUsesTheNewNames) {
  Interpreter in;
  ASSERT_TRUE(Load(in, R"(RENAME TIME=DISP, DELT=DELTX, KEEP=KP
X=INTGRL(1.,-X)
NOSORT
CALL DEBUG(1,0.)
TIMER FINTIM=0.2,DELTX=0.1,PRDEL=0.1
METHOD RECT
PRINT X
END
STOP
)"));
  std::ostringstream out;
  runtime::PrintTableWriter table(out);
  ASSERT_TRUE(Ran(in, table));
  EXPECT_TRUE(Has(out.str(), "DEBUG    1   OUTPUT    1    KP 1    DELTX  1.0000D-01    DISP 0.0\n")) << out.str();
}

// The image plots: a graph of chosen variables is drawn against DISP, which
// titles its X axis; its X values are the output times.
TEST(RenameOutputs, ImagePlotXAxisIsTheNewTimeName) {
  Interpreter in;
  ASSERT_TRUE(Load(in));
  lang::DiagnosticSink diags;
  runtime::PlotRequest request;
  request.graph_cards = false;
  request.variables = {"X"};
  request.outdir = ::testing::TempDir();
  request.stem = "renamed";
  runtime::PlotWriter plots(in.graphs(), in.program(), request);
  ASSERT_TRUE(Ran(in, plots));
  ASSERT_EQ(plots.plots().size(), 1u);
  const runtime::PlotSpec& p = plots.plots()[0];
  EXPECT_TRUE(Has(p.x_axis.title, "DISP")) << p.x_axis.title;
  EXPECT_FALSE(Has(p.x_axis.title, "TIME")) << p.x_axis.title;
  ASSERT_EQ(p.curves.size(), 1u);
  EXPECT_EQ(p.curves[0].x, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_TRUE(diags.all().empty()) << diags.all().front().message;
}

// --set names a timer value by the listing's name for it: FTIME=0.5 ends the
// run at .5, where X = .25.
TEST(RenameOutputs, SetTakesTheNewTimerName) {
  RunOutput out = RunText(kDeck, {{"FTIME", 0.5}});
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.at(0);
  EXPECT_EQ(s.times, (std::vector<double>{0.0, 0.5}));
  EXPECT_NEAR(Last(s, "X"), 0.25, 1e-15);
}

// The old name is an ordinary name after RENAME: --set FINTIM is E1013, whose
// note points at FINTIM on the RENAME card (line 2, column 31) and names FTIME.
TEST(RenameOutputs, SetRefusesTheOldTimerName) {
  Options options;
  options.overrides = {{"FINTIM", 0.5}};
  Interpreter in(options);
  EXPECT_FALSE(in.LoadString("renamed.csmp", kDeck));
  const lang::Diagnostic* d = nullptr;
  for (const lang::Diagnostic& x : in.diagnostics().all()) {
    if (x.code == DiagCode::UnknownOverride) d = &x;
  }
  ASSERT_NE(d, nullptr) << in.RenderDiagnostics();
  EXPECT_EQ(d->severity, Severity::Error);
  ASSERT_EQ(d->notes.size(), 1u);
  EXPECT_EQ(d->notes[0].span.loc.line, 2u);
  EXPECT_EQ(d->notes[0].span.loc.col, 31u);
  EXPECT_TRUE(Has(d->notes[0].message, "FTIME")) << d->notes[0].message;
}

// So is it on a TIMER card: FINTIM=2. there is not a timer value (W0114 at
// it), and the run ends at FTIME = 1.
TEST(RenameOutputs, TimerCardOldNameIsNotATimerValue) {
  Interpreter in;
  ASSERT_TRUE(Load(in, R"(RENAME FINTIM=FTIME
X=INTGRL(0.,1.)
TIMER FTIME=1.,FINTIM=2.,DELT=0.5,PRDEL=0.5
METHOD RECT
PRINT X
END
STOP
)"));
  runtime::SeriesRecorder recorder;
  ASSERT_TRUE(Ran(in, recorder));
  ExpectDiagnosticAt(in, DiagCode::BadTimerName, Severity::Warning, 3, 16);
  EXPECT_DOUBLE_EQ(recorder.runs().at(0).times.back(), 1.0);
}

// Run-time messages give the time by its new name: 1/(DISP-.5) divides by
// zero at the output point DISP = .5 (E1027 at the statement, line 3).
TEST(RenameOutputs, RunTimeMessagesUseTheNewTimeName) {
  Interpreter in;
  ASSERT_TRUE(Load(in, R"(RENAME TIME=DISP
X=INTGRL(0.,1.)
Y=1./(DISP-0.5)
TIMER FINTIM=1.,DELT=0.25,PRDEL=0.25
METHOD RECT
PRINT X,Y
END
STOP
)"));
  runtime::SeriesRecorder recorder;
  EXPECT_EQ(in.Run(recorder), runtime::RunStatus::RuntimeError);
  ExpectDiagnosticAt(in, DiagCode::DivisionByZero, Severity::Error, 3, 1);
  const std::string messages = in.RenderDiagnostics();
  EXPECT_TRUE(Has(messages, "at DISP = 0.5 in run 1")) << messages;
  EXPECT_FALSE(Has(messages, "TIME")) << messages;
}

}  // namespace
}  // namespace intgrl::testing
