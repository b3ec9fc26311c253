// Plots from the command line: GRAPH cards with --outdir, the file names,
// --plot-format, `intgrl plot FILE VAR...`, --plot and --plots images, and the
// PlotWriter observer behind them (the data it draws is the SAVE grid's).
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/paths.h"
#include "runtime/plot/plot_writer.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/intgrl-plot-cli-XXXXXX";
    path_ = mkdtemp(name) ? name : "/tmp";
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

bool IsPng(const std::string& path) { return ReadFile(path).compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

constexpr const char* kOutputCards = R"(TITLE OSCILLATOR
X = INTGRL(1.0, V)
V = INTGRL(0.0, -X)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.01, OUTDEL=0.1
LABEL BOTH OUTPUT CARDS
OUTPUT X, V
OUTPUT TIME, X
LABEL ONLY THE SECOND
END
STOP
)";

TEST(PlotCli, RunDrawsTheGraphCardsIntoOutdir) {
  TempDir dir;
  ProcessResult r = RunIntgrl("run " + SourcePath("examples/thesis/appendix_b_step.csmp") +
                              " --quiet --outdir " + dir.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(IsPng(dir.file("appendix_b_step_A.png")));
}

TEST(PlotCli, PlainRunWritesNoPlot) {
  ProcessResult r = RunIntgrl("run " + SourcePath("examples/thesis/appendix_b_step.csmp") + " --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(access(SourcePath("appendix_b_step_A.png").c_str(), F_OK), 0);
}

TEST(PlotCli, PlotFormatChoosesTheFileType) {
  TempDir dir;
  ProcessResult r = RunIntgrl("run " + SourcePath("examples/thesis/appendix_b_sine.csmp") +
                              " --quiet --outdir " + dir.path() + " --plot-format svg");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(ReadFile(dir.file("appendix_b_sine_A.svg")).compare(0, 5, "<?xml"), 0);
  r = RunIntgrl("run " + SourcePath("examples/thesis/appendix_b_sine.csmp") + " --quiet --outdir " +
                dir.path() + " --plot-format pdf");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(ReadFile(dir.file("appendix_b_sine_A.pdf")).compare(0, 5, "%PDF-"), 0);
  EXPECT_EQ(RunIntgrl("run x.csmp --plot-format gif").exit_status, 64);
}

TEST(PlotCli, PlotSubcommandDrawsVariablesAgainstTime) {
  TempDir dir;
  ProcessResult r = RunIntgrl("plot " + SourcePath("examples/thesis/appendix_a_pd_step.csmp") +
                              " TH,THCOM TX --set MU=0.1 --outdir " + dir.path() + " --label 'MU = 0.1'");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.out, dir.file("appendix_a_pd_step_PLOT.png") + "\n");  // the files written, one a line
  EXPECT_TRUE(IsPng(dir.file("appendix_a_pd_step_PLOT.png")));
  ProcessResult bad = RunIntgrl("plot " + SourcePath("examples/thesis/appendix_a_pd_step.csmp") +
                                " NOPE --outdir " + dir.path());
  EXPECT_EQ(bad.exit_status, 64);
  EXPECT_NE(bad.err.find("NOPE"), std::string::npos);
  // An --outdir that cannot be made (a missing one is made since issue 13).
  EXPECT_EQ(RunIntgrl("plot " + SourcePath("examples/thesis/appendix_a_pd_step.csmp") +
                      " TH --outdir /dev/null/plots").exit_status, 74);
}

// A list option takes one value per occurrence, so it may come before FILE.
TEST(PlotCli, ListOptionsDoNotSwallowTheFile) {
  TempDir dir;
  ProcessResult r = RunIntgrl("run --vars TH --plot TH,THCOM " + SourcePath("examples/thesis/appendix_a_pd_step.csmp") +
                              " --vars K1 --label one --quiet --outdir " + dir.path() + " --csv " + dir.file("a.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(ReadFile(dir.file("a.csv")).substr(0, 11), "TIME,TH,K1\n");
  EXPECT_TRUE(IsPng(dir.file("appendix_a_pd_step_PLOT.png")));
}

TEST(PlotCli, PlotsImagesDrawsTheOutputCards) {
  TempDir dir;
  std::ofstream(dir.file("osc.csmp")) << kOutputCards;
  ProcessResult r = RunIntgrl("run " + dir.file("osc.csmp") + " --quiet --plots images --outdir " + dir.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(IsPng(dir.file("osc_OUTPUT1.png")));
  EXPECT_TRUE(IsPng(dir.file("osc_OUTPUT2.png")));
}

// The observer itself: the graphs it draws, with the data of the SAVE grid.
TEST(PlotCli, PlotWriterDrawsTheSaveGridWithCaptions) {
  TempDir dir;
  Interpreter in;
  ASSERT_TRUE(in.LoadString("osc.csmp", kOutputCards)) << in.RenderDiagnostics();
  lang::DiagnosticSink diags;
  runtime::PlotRequest request;
  request.output_cards = true;
  request.variables = {"V"};
  request.caption = {"V ALONE"};
  request.outdir = dir.path();
  request.stem = "osc";
  runtime::PlotWriter plots(in.graphs(), in.program(), request);
  ASSERT_EQ(in.Run(plots), runtime::RunStatus::Ok);
  ASSERT_EQ(plots.files().size(), 3u);
  EXPECT_EQ(plots.files()[2], dir.file("osc_PLOT.png"));
  const auto& p = plots.plots();
  ASSERT_EQ(p[0].curves.size(), 2u);  // OUTPUT X, V
  ASSERT_EQ(p[1].curves.size(), 1u);  // OUTPUT TIME, X: TIME is the X axis
  EXPECT_EQ(p[1].curves[0].name, "X");
  EXPECT_EQ(p[0].caption, std::vector<std::string>{"BOTH OUTPUT CARDS"});
  EXPECT_EQ(p[1].caption, (std::vector<std::string>{"BOTH OUTPUT CARDS", "ONLY THE SECOND"}));
  EXPECT_EQ(p[2].caption, std::vector<std::string>{"V ALONE"});
  for (const runtime::PlotSpec& s : p) {
    for (const runtime::PlotCurve& c : s.curves) {
      ASSERT_EQ(c.x.size(), 21u);  // OUTDEL = 0.1 over 2 s
      EXPECT_DOUBLE_EQ(c.x[10], 1.0);
    }
  }
  EXPECT_TRUE(in.diagnostics().all().empty());  // no GRAPH or OUTPUT warning at load
}

// PAGE XYPLOT: the image plots V against X. X = cos t and V = -sin t, so
// every point drawn lies on the unit circle (to RKSFX's accuracy at DELT
// 0.01). PAGE GROUP puts X and V on one Y axis.
TEST(PlotCli, PageXyplotAndGroupShapeTheOutputImages) {
  TempDir dir;
  Interpreter in;
  ASSERT_TRUE(in.LoadString("xy.csmp", R"(TITLE OSCILLATOR
X = INTGRL(1.0, V)
V = INTGRL(0.0, -X)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.01, OUTDEL=0.1
OUTPUT X, V
PAGE XYPLOT
OUTPUT X, V
PAGE GROUP
END
STOP
)")) << in.RenderDiagnostics();
  lang::DiagnosticSink diags;
  runtime::PlotRequest request;
  request.output_cards = true;
  request.outdir = dir.path();
  request.stem = "xy";
  runtime::PlotWriter plots(in.graphs(), in.program(), request);
  ASSERT_EQ(in.Run(plots), runtime::RunStatus::Ok);
  const auto& p = plots.plots();
  ASSERT_EQ(p.size(), 2u);
  ASSERT_EQ(p[0].curves.size(), 1u);
  const runtime::PlotCurve& v = p[0].curves[0];
  EXPECT_EQ(v.name, "V");
  EXPECT_NE(p[0].x_axis.title.find('X'), std::string::npos) << p[0].x_axis.title;
  ASSERT_EQ(v.x.size(), 21u);
  for (std::size_t k = 0; k < v.x.size(); ++k) EXPECT_NEAR(v.x[k] * v.x[k] + v.y[k] * v.y[k], 1.0, 1e-8);
  EXPECT_DOUBLE_EQ(v.x[0], 1.0);
  ASSERT_EQ(p[1].curves.size(), 2u);
  EXPECT_EQ(p[1].y_axes.size(), 1u);
  EXPECT_EQ(p[1].curves[0].axis, 0);
  EXPECT_EQ(p[1].curves[1].axis, 0);
  EXPECT_TRUE(IsPng(dir.file("xy_OUTPUT1.png")));
}

TEST(PlotCli, MultipleRunsGetOneFilePerRun) {
  TempDir dir;
  std::ofstream(dir.file("two.csmp")) << "Y = INTGRL(1.0, -K*Y)\nPARAM K=1.0\nMETHOD RK5\n"
                                          "TIMER FINTIM=1.0, DELT=0.01\nSAVE 0.05, Y\n"
                                          "GRAPH (A) TIME, Y\nEND\nPARAM K=2.0\nEND\nSTOP\n";
  ProcessResult r = RunIntgrl("run " + dir.file("two.csmp") + " --quiet --outdir " + dir.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(IsPng(dir.file("two_A_run1.png")));
  EXPECT_TRUE(IsPng(dir.file("two_A_run2.png")));
}

TEST(PlotCli, CheckWarnsAboutUnknownGraphOptions) {
  TempDir dir;
  std::ofstream(dir.file("w.csmp")) << "Y = INTGRL(1.0, -Y)\nMETHOD RK5\nTIMER FINTIM=1.0\n"
                                        "GRAPH (A,DE=TEK618) TIME(LE=8,WOBBLE=3) Y\nEND\nSTOP\n";
  ProcessResult r = RunIntgrl("check " + dir.file("w.csmp"));
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_NE(r.err.find("w.csmp:4:31: warning[W1018]"), std::string::npos) << r.err;
}

// The one-command figure script (examples/thesis/figures.sh), on three of
// its figures: the images, their data and the table of quoted numbers.
TEST(PlotCli, ThesisFigureScriptMakesFiguresAndTheTable) {
  TempDir dir;
  std::string command = "FIGURES_ONLY='4.1 4.12 4.18' bash " + SourcePath("examples/thesis/figures.sh") + " " +
                        std::string(intgrl::test::IntgrlBinary()) + " " + dir.path() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  ASSERT_EQ(pclose(pipe), 0) << output;
  EXPECT_TRUE(IsPng(dir.file("fig4_01.png")));
  EXPECT_TRUE(IsPng(dir.file("fig4_18.png")));
  EXPECT_NE(access(dir.file("fig4_12.png").c_str(), F_OK), 0);  // caption lost: table only
  std::string table = ReadFile(dir.file("quantities.md"));
  EXPECT_NE(table.find("| 4.1 | 95 % rise time | 0.12 s | 0.1207 s |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 4.18 | max error | 0.12092 | 0.12092 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 4.18 | time lag | 0.04 s | 0.041 s |"), std::string::npos) << table;
  std::string csv = ReadFile(dir.file("quantities.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "figure,quantity,thesis,intgrl");
  EXPECT_EQ(ReadFile(dir.file("csv/fig4_18.csv")).substr(0, 20), "TIME,TH,THCOM,THE,TX");
}

}  // namespace
}  // namespace intgrl::testing
