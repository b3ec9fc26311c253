// The PLplot renderer: PlotSpec -> PNG / SVG / PDF through PLplot's cairo
// drivers (pngcairo, svgcairo, pdfcairo). Built as the module intgrl_plot.so,
// which the intgrl executable loads at its first plot (plplot_render.h), and
// linked in directly by the tests and the Python module.
//
// The page is measured in inches: the axes are as long as the card's LE
// asks, and margins are added around them for numbers, titles, the legend
// and the caption. PNG pages have 100 pixels per inch, SVG and PDF pages 72
// points per inch. PLplot's cairo drivers measure millimetres at 72 device
// units per inch whatever spage says, so every length given to PLplot in mm
// (viewports, characters, ticks) is multiplied by the page's dpi / 72: the
// three formats then have the same proportions.
//
// Y axes: the first on the left, the second on the right, further ones
// outside those, alternating. A curve on a shared axis (AX=OMIT) takes the
// colour of its own curve, and an axis title names every variable drawn
// against it, in the colour of the first.
#include "runtime/plot/plplot_render.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <plplot/plstream.h>

namespace intgrl::runtime {
namespace {

constexpr double kMmPerIn = 25.4;
// Margins, inches.
constexpr double kAxisBandIn = 0.95;   // numbers and title of one Y axis
constexpr double kRightPadIn = 0.35;   // right edge when no axis is there
constexpr double kTopPadIn = 0.25;
constexpr double kCaptionLineIn = 0.3;
constexpr double kBottomIn = 1.25;     // X numbers and title, one legend row, footer
constexpr double kLegendRowIn = 0.28;  // each further legend row
constexpr int kLegendColumns = 5;
// Character height and tick lengths, mm at 72 dpi.
constexpr double kCharMm = 3.4;
constexpr double kMajorTickMm = 2.2;
constexpr double kMinorTickMm = 1.1;
constexpr double kCurveWidth = 1.6;

// cmap0: 0 background, 1 axes and text, 2 grid, then one colour per curve.
struct Rgb {
  int r, g, b;
};
constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kGrid{215, 215, 215};
constexpr Rgb kCurveColours[] = {
    {0, 0, 0},     {200, 30, 30},  {30, 80, 200},  {20, 130, 50},
    {220, 120, 0}, {130, 50, 160}, {140, 90, 40},  {0, 140, 140},
};
constexpr int kCurveColourBase = 3;
constexpr int kCurveColourCount = sizeof kCurveColours / sizeof kCurveColours[0];

// LI on the card -> PLplot's predefined line style (pllsty): 1 solid,
// 2 short dashes, 3 long dashes, 4 long dashes with short gaps, 5 long and
// short dashes alternating, 6-8 other mixtures. The thesis draws TH solid
// (LI=1), its error long-dashed (LI=2), the torque in "medium length dash
// lines" (LI=3) and the command in short dashes (LI=4). PLplot's eight
// styles, the only ones its legend can show, have no medium dash; LI=3 gets
// style 5, which cannot be mistaken for LI=2 or LI=4.
constexpr int kLineStyles[] = {1, 3, 5, 2, 4, 6, 7, 8};

int PlplotStyle(int li) { return kLineStyles[(std::max(li, 1) - 1) % 8]; }
int CurveColour(int index) { return kCurveColourBase + index % kCurveColourCount; }

const char* Device(PlotFormat f) {
  switch (f) {
    case PlotFormat::Png: return "pngcairo";
    case PlotFormat::Svg: return "svgcairo";
    case PlotFormat::Pdf: return "pdfcairo";
  }
  return "pngcairo";
}

// '#' starts a PLplot text escape; the caption's own '#' must stay a '#'.
std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

// Where everything goes on the page, inches from the bottom-left corner.
struct Page {
  double mm_per_in = kMmPerIn;  // PLplot millimetres per inch of this page
  double width_in = 0, height_in = 0;
  double left_in = 0, right_in = 0, bottom_in = 0, top_in = 0;  // the plot frame
  int left_axes = 1, right_axes = 0;
};

Page MeasurePage(const PlotSpec& p, double dpi) {
  Page g;
  g.mm_per_in = kMmPerIn * dpi / 72.0;
  int n = static_cast<int>(std::max<std::size_t>(p.y_axes.size(), 1));
  g.left_axes = (n + 1) / 2;
  g.right_axes = n / 2;
  double y_len = p.y_axes.empty() ? kDefaultYLengthIn : p.y_axes.front().length_in;
  g.left_in = kAxisBandIn * g.left_axes;
  g.right_in = g.left_in + p.x_axis.length_in;
  int rows = (static_cast<int>(p.curves.size()) + kLegendColumns - 1) / kLegendColumns;
  g.bottom_in = kBottomIn + kLegendRowIn * std::max(rows - 1, 0);
  g.top_in = g.bottom_in + y_len;
  g.width_in = g.right_in + (g.right_axes > 0 ? kAxisBandIn * g.right_axes : kRightPadIn);
  g.height_in = g.top_in + kTopPadIn + kCaptionLineIn * static_cast<double>(p.caption.size());
  return g;
}


// Device units per point: lengths PLplot takes in mm or pen widths are scaled by it.
double Zoom(const Page& g) { return g.mm_per_in / kMmPerIn; }

void SetPalette(plstream& pls) {
  pls.scmap0n(kCurveColourBase + kCurveColourCount);
  pls.scol0(0, kBackground.r, kBackground.g, kBackground.b);
  pls.scol0(1, kInk.r, kInk.g, kInk.b);
  pls.scol0(2, kGrid.r, kGrid.g, kGrid.b);
  for (int i = 0; i < kCurveColourCount; ++i) {
    pls.scol0(kCurveColourBase + i, kCurveColours[i].r, kCurveColours[i].g, kCurveColours[i].b);
  }
}

// Sets the viewport to the plot frame, widened by `left_in`/`right_in`, and
// the world coordinates to the X axis and the given Y axis.
void Frame(plstream& pls, const Page& g, const PlotSpec& p, const PlotAxis& y, double left_in = 0,
           double right_in = 0) {
  double k = g.mm_per_in;
  pls.svpa(k * (g.left_in - left_in), k * (g.right_in + right_in), k * g.bottom_in, k * g.top_in);
  pls.wind(p.x_axis.low, p.x_axis.high(), y.low, y.high());
}

// The first axis with the X axis, the grid and the frame.
void DrawMainAxes(plstream& pls, const Page& g, const PlotSpec& p) {
  const PlotAxis& y = p.y_axes.front();
  Frame(pls, g, p, y);
  // A logarithmic X axis ("l"): labels 10^k at the decades, minor ticks
  // and grid lines at 2..9 times them.
  const bool log = p.x_axis.logarithmic;
  pls.col0(2);
  pls.box(log ? "ghl" : "g", p.x_axis.step, 0, "g", y.step, 0);
  pls.col0(1);
  bool right = p.y_axes.size() > 1;
  pls.box(log ? "bcnstl" : "bcnst", p.x_axis.step, 0, right ? "bnstv" : "bcnstv", y.step, 0);
  if (!right) pls.box("", 0, 0, "c", 0, 0);
  pls.mtex("b", 2.8, 0.5, 0.5, Escape(p.x_axis.title).c_str());
}

// Axis k >= 1: odd ones to the right, even ones to the left, outward.
void DrawExtraAxis(plstream& pls, const Page& g, const PlotSpec& p, std::size_t k, int colour) {
  const PlotAxis& y = p.y_axes[k];
  double offset = kAxisBandIn * static_cast<double>((k - 1) / 2 + (k % 2 == 0 ? 1 : 0));
  if (k % 2 == 1) {
    Frame(pls, g, p, y, 0, offset);
    pls.col0(1);
    pls.box("", 0, 0, "cmstv", y.step, 0);
    pls.col0(colour);
    pls.mtex("r", 4.6, 0.5, 0.5, Escape(y.title).c_str());
  } else {
    Frame(pls, g, p, y, offset, 0);
    pls.col0(1);
    pls.box("", 0, 0, "bnstv", y.step, 0);
    pls.col0(colour);
    pls.mtex("l", 4.6, 0.5, 0.5, Escape(y.title).c_str());
  }
}

int FirstCurveColour(const PlotSpec& p, std::size_t axis) {
  for (const PlotCurve& c : p.curves) {
    if (c.axis == static_cast<int>(axis)) return CurveColour(c.colour);
  }
  return 1;
}

void DrawAxes(plstream& pls, const Page& g, const PlotSpec& p) {
  DrawMainAxes(pls, g, p);
  bool several = p.y_axes.size() > 1;
  pls.col0(several ? FirstCurveColour(p, 0) : 1);
  pls.mtex("l", 4.6, 0.5, 0.5, Escape(p.y_axes.front().title).c_str());
  for (std::size_t k = 1; k < p.y_axes.size(); ++k) DrawExtraAxis(pls, g, p, k, FirstCurveColour(p, k));
}

// The curve as polylines between values that are not finite.
std::vector<std::size_t> DrawCurve(plstream& pls, const Page& g, const PlotSpec& p, const PlotCurve& c) {
  Frame(pls, g, p, p.y_axes[c.axis]);
  pls.col0(CurveColour(c.colour));
  pls.lsty(PlplotStyle(c.line_style));
  pls.width(kCurveWidth * Zoom(g));
  std::vector<std::size_t> segments;
  std::size_t n = std::min(c.x.size(), c.y.size());
  std::size_t start = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    bool finite = k < n && std::isfinite(c.x[k]) && std::isfinite(c.y[k]);
    if (finite) continue;
    if (k > start) {
      pls.line(static_cast<PLINT>(k - start), &c.x[start], &c.y[start]);
      segments.push_back(k - start);
    }
    start = k + 1;
  }
  pls.lsty(1);
  pls.width(Zoom(g));
  return segments;
}

void DrawLegend(plstream& pls, const Page& g, const PlotSpec& p) {
  std::size_t n = p.curves.size();
  if (n == 0) return;
  Frame(pls, g, p, p.y_axes.front());
  std::vector<PLINT> opts(n, PL_LEGEND_LINE), colours(n), styles(n), text_colours(n, 1);
  std::vector<PLFLT> widths(n, kCurveWidth * Zoom(g));
  std::vector<std::string> names(n);
  std::vector<const char*> text(n);
  for (std::size_t i = 0; i < n; ++i) {
    colours[i] = CurveColour(p.curves[i].colour);
    styles[i] = PlplotStyle(p.curves[i].line_style);
    names[i] = Escape(p.curves[i].name);
    text[i] = names[i].c_str();
  }
  PLFLT w = 0, h = 0;
  PLINT columns = static_cast<PLINT>(std::min<std::size_t>(n, kLegendColumns));
  PLINT rows = (static_cast<PLINT>(n) + columns - 1) / columns;
  double below = 0.65 / (g.top_in - g.bottom_in);  // under the X numbers and title
  pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | PL_LEGEND_ROW_MAJOR,
             PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.0, below, 0.06, 0, 1, 1,
             rows, columns, static_cast<PLINT>(n), opts.data(), 1.0, 0.9, 2.0, 0.0, text_colours.data(), text.data(),
             nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(), nullptr,
             nullptr, nullptr, nullptr);
}

void DrawCaptionAndFooter(plstream& pls, const Page& g, const PlotSpec& p) {
  pls.col0(1);
  pls.svpa(0, g.mm_per_in * g.width_in, 0, g.mm_per_in * g.height_in);
  pls.wind(0, 1, 0, 1);
  double line = kCaptionLineIn / g.height_in;
  for (std::size_t i = 0; i < p.caption.size(); ++i) {
    pls.schr(0, i == 0 ? 1.15 : 0.95);
    double y = 1.0 - (kTopPadIn * 0.5) / g.height_in - line * (static_cast<double>(i) + 0.7);
    pls.ptex(0.5, y, 1, 0, 0.5, Escape(p.caption[i]).c_str());
  }
  pls.schr(0, 0.7);
  pls.ptex(1.0 - 0.1 / g.width_in, 0.08 / g.height_in, 1, 0, 1.0, Escape(p.footer).c_str());
  pls.schr(0, 1.0);
}

void Render(const PlotSpec& plot, PlotFormat format, const std::string& path, RenderLog& log) {
  double dpi = format == PlotFormat::Png ? 100.0 : 72.0;
  Page g = MeasurePage(plot, dpi);
  int width = static_cast<int>(std::lround(g.width_in * dpi));
  int height = static_cast<int>(std::lround(g.height_in * dpi));
  log.width = width;
  log.height = height;
  {
    plstream pls;
    pls.sdev(Device(format));
    pls.sfnam(path.c_str());
    pls.spage(dpi, dpi, width, height, 0, 0);
    SetPalette(pls);
    pls.init();
    pls.adv(0);
    pls.schr(kCharMm * Zoom(g), 1.0);
    pls.smaj(kMajorTickMm * Zoom(g), 1.0);
    pls.smin(kMinorTickMm * Zoom(g), 1.0);
    pls.width(Zoom(g));
    if (!plot.y_axes.empty()) {
      DrawAxes(pls, g, plot);
      for (const PlotCurve& c : plot.curves) log.curve_segments.push_back(DrawCurve(pls, g, plot, c));
      DrawLegend(pls, g, plot);
    }
    DrawCaptionAndFooter(pls, g, plot);
  }  // ~plstream ends the stream and closes the file
}

}  // namespace

}  // namespace intgrl::runtime

extern "C" void intgrl_plot_render_v1(const intgrl::runtime::PlotSpec& plot, intgrl::PlotFormat format,
                                      const std::string& path, intgrl::runtime::RenderLog& log) {
  intgrl::runtime::Render(plot, format, path, log);
}
