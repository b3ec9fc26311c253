// Plot layout and rendering: the axes chosen from the options and the data,
// the curves and points handed to PLplot, and files that decode as PNG, SVG
// (well-formed XML) and PDF.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "runtime/plot/plot_render.h"
#include "runtime/plot/plot_spec.h"
#include "tests/support/process.h"

namespace intgrl::testing {
namespace {

using runtime::AxisOptions;
using runtime::GraphSpec;
using runtime::PlotAxis;
using runtime::PlotData;
using runtime::PlotSpec;

// A directory for the files of one test, removed with them.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/intgrl-plot-test-XXXXXX";
    path_ = mkdtemp(name) ? name : "/tmp";
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// TIME, a sine and a cosine of amplitude 0.2, and a torque of amplitude 40,
// at 101 points.
PlotData SampleData() {
  PlotData d;
  d.names = {"TIME", "TH", "THCOM", "TX"};
  d.columns.assign(4, {});
  for (int k = 0; k <= 100; ++k) {
    double t = k * 0.01;
    d.columns[0].push_back(t);
    d.columns[1].push_back(0.2 * std::sin(2 * M_PI * t / 0.4));
    d.columns[2].push_back(0.2 * std::cos(2 * M_PI * t / 0.4));
    d.columns[3].push_back(40 * std::sin(2 * M_PI * t / 0.4));
  }
  return d;
}

// TIME(LE=8,UNIT='SEC') TH(LO=-.3,SC=.1,NI=6,UN='RAD') THCOM(AX=OMIT,LI=4) TX(LI=3)
GraphSpec ThesisSineGraph() {
  GraphSpec g;
  g.id = "A";
  g.caption = {"Figure 4.18 Balanced System, PD Control, No Friction, Sin Input", "second line"};
  g.x_name = "TIME";
  g.x_options.length_in = 8.0;
  g.x_options.unit = "SEC";
  AxisOptions th;
  th.low = -0.3, th.scale = 0.1, th.divisions = 6, th.unit = "RAD";
  g.y_axes = {{"TH", th}, {"TX", {}}};
  g.curves = {{"TH", {}, 1, 0}, {"THCOM", {}, 4, 0}, {"TX", {}, 3, 1}};
  return g;
}

std::uint32_t BigEndian32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
  return v;
}

// Walks the chunks of a PNG file: signature, IHDR first, IEND last, every
// length inside the file. Returns the IHDR size, or {0, 0}.
std::pair<std::uint32_t, std::uint32_t> PngSize(const std::string& png) {
  if (png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.size() < 33) return {0, 0};
  if (png.compare(12, 4, "IHDR") != 0) return {0, 0};
  std::size_t at = 8;
  std::string last;
  while (at + 12 <= png.size()) {
    std::uint32_t length = BigEndian32(png, at);
    last = png.substr(at + 4, 4);
    at += 12 + length;
  }
  if (at != png.size() || last != "IEND") return {0, 0};
  return {BigEndian32(png, 16), BigEndian32(png, 20)};
}

// A small XML well-formedness check: a declaration, then properly nested
// elements with quoted attributes, one root, text and comments between.
bool WellFormedXml(const std::string& x, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = 0, roots = 0;
  if (x.compare(0, 5, "<?xml") == 0) i = x.find("?>") + 2;
  while ((i = x.find('<', i)) != std::string::npos) {
    if (x.compare(i, 4, "<!--") == 0) { i = x.find("-->", i) + 3; continue; }
    std::size_t end = i + 1;
    char quote = 0;
    for (; end < x.size() && (quote || x[end] != '>'); ++end) {
      if (quote && x[end] == quote) quote = 0;
      else if (!quote && (x[end] == '"' || x[end] == '\'')) quote = x[end];
    }
    if (end >= x.size()) { why = "unterminated tag"; return false; }
    std::string tag = x.substr(i + 1, end - i - 1);
    bool closing = !tag.empty() && tag[0] == '/';
    bool empty = !tag.empty() && tag.back() == '/';
    std::string name = tag.substr(closing ? 1 : 0, tag.find_first_of(" \t\n/>", closing ? 1 : 0) - (closing ? 1 : 0));
    if (closing) {
      if (open.empty() || open.back() != name) { why = "</" + name + "> closes nothing open"; return false; }
      open.pop_back();
    } else {
      if (open.empty()) ++roots;
      if (!empty) open.push_back(name);
    }
    i = end + 1;
  }
  if (!open.empty()) { why = "<" + open.back() + "> is never closed"; return false; }
  if (roots != 1) { why = "not exactly one root element"; return false; }
  return true;
}

// ---- layout ----

TEST(PlotLayout, CardScalesAreKeptExactly) {
  PlotSpec p = runtime::LayOutPlot(ThesisSineGraph(), SampleData(), "footer");
  ASSERT_EQ(p.y_axes.size(), 2u);
  EXPECT_EQ(p.y_axes[0].low, -0.3);
  EXPECT_EQ(p.y_axes[0].step, 0.1);
  EXPECT_EQ(p.y_axes[0].divisions, 6);
  EXPECT_EQ(p.y_axes[0].title, "TH, THCOM (RAD)");
  EXPECT_EQ(p.x_axis.length_in, 8.0);
  EXPECT_EQ(p.x_axis.title, "TIME (SEC)");
  EXPECT_EQ(p.x_axis.low, 0.0);
  EXPECT_GE(p.x_axis.high(), 1.0);
  // TX's axis is chosen from its data, -40..40: nice limits in steps of 20.
  EXPECT_EQ(p.y_axes[1].low, -40.0);
  EXPECT_EQ(p.y_axes[1].step, 20.0);
  EXPECT_EQ(p.y_axes[1].divisions, 4);
  ASSERT_EQ(p.curves.size(), 3u);
  for (const runtime::PlotCurve& c : p.curves) {
    EXPECT_EQ(c.x.size(), 101u);
    EXPECT_EQ(c.y.size(), 101u);
  }
  EXPECT_EQ(p.curves[1].axis, 0);
  EXPECT_EQ(p.curves[2].axis, 1);
  EXPECT_EQ(p.curves[1].line_style, 4);
  EXPECT_EQ(p.curves[1].y, SampleData().columns[2]);  // THCOM's values, unchanged
}

TEST(PlotLayout, OpenOptionsAreFilledWithNiceNumbers) {
  AxisOptions none;
  PlotAxis a = runtime::ChooseAxis(none, 0.013, 0.91, 5.0);
  EXPECT_EQ(a.low, 0.0);
  EXPECT_DOUBLE_EQ(a.step, 0.2);
  EXPECT_EQ(a.divisions, 5);
  EXPECT_EQ(a.length_in, 5.0);
  AxisOptions lo_sc;
  lo_sc.low = 0.0, lo_sc.scale = 0.04;  // NI from the data
  a = runtime::ChooseAxis(lo_sc, 0.0, 0.21, 5.0);
  EXPECT_EQ(a.divisions, 6);
  AxisOptions ni;
  ni.divisions = 4;
  a = runtime::ChooseAxis(ni, -0.19, 0.37, 5.0);
  EXPECT_LE(a.low, -0.19);
  EXPECT_GE(a.high(), 0.37);
  EXPECT_EQ(a.divisions, 4);
}

TEST(PlotLayout, AutoAxesGroupByMagnitudeAndMissingVariablesAreLeftOut) {
  GraphSpec g = runtime::VariablesGraph("PLOT", {"TH", "TX", "THCOM", "NOPE"}, {});
  PlotSpec p = runtime::LayOutPlot(g, SampleData(), "");
  ASSERT_EQ(p.curves.size(), 3u);
  ASSERT_EQ(p.y_axes.size(), 2u);
  EXPECT_EQ(p.curves[0].axis, 0);  // TH
  EXPECT_EQ(p.curves[1].axis, 1);  // TX, 200 times larger
  EXPECT_EQ(p.curves[2].axis, 0);  // THCOM, like TH
  EXPECT_EQ(p.y_axes[0].title, "TH, THCOM");
}

// ---- rendering ----

TEST(PlotRender, PngDecodesWithThePageSizeAndEveryPoint) {
  TempDir dir;
  PlotSpec p = runtime::LayOutPlot(ThesisSineGraph(), SampleData(), "intgrl test");
  runtime::RenderLog log;
  std::string error;
  ASSERT_TRUE(runtime::RenderPlot(p, runtime::PlotFormat::Png, dir.file("a.png"), error, &log)) << error;
  auto [w, h] = PngSize(ReadFile(dir.file("a.png")));
  EXPECT_EQ(w, static_cast<std::uint32_t>(log.width));
  EXPECT_EQ(h, static_cast<std::uint32_t>(log.height));
  // 100 pixels per inch: an 8 in X axis and margins.
  EXPECT_GT(w, 800u);
  EXPECT_LT(w, 1200u);
  ASSERT_EQ(log.curve_segments.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(log.curve_segments[c].size(), 1u);
    EXPECT_EQ(log.points(c), 101u);
  }
}

TEST(PlotRender, ValuesThatAreNotFiniteSplitTheCurve) {
  TempDir dir;
  PlotData d = SampleData();
  d.columns[1][40] = NAN;
  d.columns[1][41] = INFINITY;
  PlotSpec p = runtime::LayOutPlot(ThesisSineGraph(), d, "");
  runtime::RenderLog log;
  std::string error;
  ASSERT_TRUE(runtime::RenderPlot(p, runtime::PlotFormat::Png, dir.file("nan.png"), error, &log));
  EXPECT_EQ(log.curve_segments[0], (std::vector<std::size_t>{40, 59}));
  EXPECT_EQ(p.y_axes[0].low, -0.3);  // the range ignores them
}

TEST(PlotRender, SvgIsWellFormedXml) {
  TempDir dir;
  PlotSpec p = runtime::LayOutPlot(ThesisSineGraph(), SampleData(), "a & b < c");
  p.caption.push_back("quotes \" and 'apostrophes' & <angles> # hash");
  runtime::RenderLog log;
  std::string error;
  ASSERT_TRUE(runtime::RenderPlot(p, runtime::PlotFormat::Svg, dir.file("a.svg"), error, &log)) << error;
  std::string svg = ReadFile(dir.file("a.svg"));
  std::string why;
  EXPECT_TRUE(WellFormedXml(svg, why)) << why;
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"" + std::to_string(log.width) + "pt\""), std::string::npos);
  EXPECT_EQ(log.points(2), 101u);
}

TEST(PlotRender, PdfHasHeaderAndTrailer) {
  TempDir dir;
  PlotSpec p = runtime::LayOutPlot(ThesisSineGraph(), SampleData(), "");
  std::string error;
  ASSERT_TRUE(runtime::RenderPlot(p, runtime::PlotFormat::Pdf, dir.file("a.pdf"), error));
  std::string pdf = ReadFile(dir.file("a.pdf"));
  EXPECT_EQ(pdf.compare(0, 5, "%PDF-"), 0);
  EXPECT_NE(pdf.find("%%EOF", pdf.size() - 8), std::string::npos);
}

// PLplot keeps its state per stream; each plot has its own, so drawing
// other plots in between changes nothing about a plot's bytes.
TEST(PlotRender, PlotsInOneProcessDoNotInterfere) {
  TempDir dir;
  PlotSpec a = runtime::LayOutPlot(ThesisSineGraph(), SampleData(), "first");
  PlotSpec b = runtime::LayOutPlot(runtime::VariablesGraph("B", {"TX", "TH"}, {"other", "two lines"}),
                                   SampleData(), "second");
  std::string error;
  ASSERT_TRUE(runtime::RenderPlot(a, runtime::PlotFormat::Png, dir.file("a1.png"), error));
  ASSERT_TRUE(runtime::RenderPlot(b, runtime::PlotFormat::Svg, dir.file("b.svg"), error));
  ASSERT_TRUE(runtime::RenderPlot(b, runtime::PlotFormat::Png, dir.file("b.png"), error));
  ASSERT_TRUE(runtime::RenderPlot(a, runtime::PlotFormat::Png, dir.file("a2.png"), error));
  std::string a1 = ReadFile(dir.file("a1.png"));
  EXPECT_GT(a1.size(), 1000u);
  EXPECT_EQ(a1, ReadFile(dir.file("a2.png")));
  EXPECT_NE(a1, ReadFile(dir.file("b.png")));
}

TEST(PlotRender, AnUnwritableFileIsAnErrorNotAnExit) {
  PlotSpec p = runtime::LayOutPlot(ThesisSineGraph(), SampleData(), "");
  std::string error;
  EXPECT_FALSE(runtime::RenderPlot(p, runtime::PlotFormat::Png, "/nonexistent-dir/x.png", error));
  EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos);
}

TEST(PlotRender, FormatNames) {
  runtime::PlotFormat f;
  EXPECT_TRUE(runtime::ParsePlotFormat("svg", f));
  EXPECT_EQ(f, runtime::PlotFormat::Svg);
  EXPECT_STREQ(runtime::PlotFormatExtension(f), "svg");
  EXPECT_FALSE(runtime::ParsePlotFormat("gif", f));
}

}  // namespace
}  // namespace intgrl::testing
