#include "mmgkit/app/svg_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mmgkit/app/report.h"

namespace mmgkit::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

void ExpectWellFormed(const std::string& svg) {
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_TRUE(EndsWith(svg, "</svg>\n"));
  EXPECT_EQ(Count(svg, "<g"), Count(svg, "</g>"));
  EXPECT_EQ(Count(svg, "<text"), Count(svg, "</text>"));
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

// The d attribute of the path drawn with `color`.
std::string PathOf(const std::string& svg, const std::string& color) {
  const size_t p = svg.find("<path stroke=\"" + color + "\"");
  if (p == std::string::npos) return "";
  const size_t d = svg.find(" d=\"", p) + 4;
  return svg.substr(d, svg.find('"', d) - d);
}

Series Circle(double radius, int n) {
  Series s;
  s.label = "track";
  for (int i = 0; i <= n; ++i) {
    s.x.push_back(radius * std::cos(2 * kPi * i / n));
    s.y.push_back(radius * std::sin(2 * kPi * i / n));
  }
  return s;
}

// True if step is 1, 2, 2.5 or 5 times a power of ten.
bool IsNiceStep(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (std::fabs(mantissa - m) < 1e-9) return true;
  }
  return false;
}

TEST(NiceTicks, ZeroToTen) {
  const std::vector<double> ticks = NiceTicks(0, 10, 6);
  const std::vector<double> expected = {0, 2, 4, 6, 8, 10};
  ASSERT_EQ(ticks.size(), expected.size());
  for (size_t i = 0; i < ticks.size(); ++i) EXPECT_NEAR(ticks[i], expected[i], 1e-12);
}

TEST(NiceTicks, OffsetRangeIncludesZero) {
  const std::vector<double> ticks = NiceTicks(-0.37, 3.2, 6);
  ASSERT_GE(ticks.size(), 4u);
  const double step = ticks[1] - ticks[0];
  EXPECT_TRUE(std::fabs(step - 0.5) < 1e-12 || std::fabs(step - 1) < 1e-12) << step;
  EXPECT_TRUE(std::any_of(ticks.begin(), ticks.end(), [](double t) { return t == 0; }));
  EXPECT_GE(ticks.front(), -0.37);
  EXPECT_LE(ticks.back(), 3.2);
}

TEST(NiceTicks, ManyRangesGiveNiceStepsAndSensibleCounts) {
  const double ranges[][2] = {{0, 1},      {-1, 1},     {0, 0.003},    {1000, 1e6},
                              {-250, -10}, {3.7, 3.71}, {0, 7},        {-1e-6, 4e-6},
                              {1e9, 3e9},  {-105, 105}, {99.5, 100.5}, {0.1, 0.9}};
  for (const auto& r : ranges) {
    const std::vector<double> ticks = NiceTicks(r[0], r[1], 6);
    ASSERT_GE(ticks.size(), 2u) << r[0] << " " << r[1];
    EXPECT_GE(ticks.size(), 4u) << r[0] << " " << r[1];
    EXPECT_LE(ticks.size(), 9u) << r[0] << " " << r[1];
    const double step = ticks[1] - ticks[0];
    EXPECT_TRUE(IsNiceStep(step)) << step;
    for (size_t i = 0; i < ticks.size(); ++i) {
      const double eps = 1e-9 * step;
      EXPECT_GE(ticks[i], r[0] - eps);
      EXPECT_LE(ticks[i], r[1] + eps);
      if (i > 0) {
        EXPECT_NEAR(ticks[i] - ticks[i - 1], step, 1e-6 * step);
      }
    }
  }
}

TEST(NiceTicks, ReversedAndDegenerateInput) {
  const std::vector<double> reversed = NiceTicks(10, 0, 6);
  EXPECT_EQ(reversed.size(), 6u);
  EXPECT_EQ(NiceTicks(5, 5, 6), std::vector<double>{5});
  EXPECT_TRUE(NiceTicks(kNaN, 1, 6).empty());
  EXPECT_TRUE(NiceTicks(0, std::numeric_limits<double>::infinity(), 6).empty());
}

TEST(NiceTicks, ExactDecimalValues) {
  // 0.1-steps must come out as 0.3, not 0.30000000000000004, so labels stay short.
  const std::vector<double> ticks = NiceTicks(0, 0.5, 6);
  ASSERT_EQ(ticks.size(), 6u);
  EXPECT_EQ(ticks[3], 0.3);
}

TEST(FormatTick, Compact) {
  EXPECT_EQ(FormatTick(2.0, 0.5), "2");
  EXPECT_EQ(FormatTick(2.5, 0.5), "2.5");
  EXPECT_EQ(FormatTick(0.75, 0.25), "0.75");
  EXPECT_EQ(FormatTick(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(FormatTick(-0.0, 1), "0");
  EXPECT_EQ(FormatTick(1e-17, 0.1), "0");
  EXPECT_EQ(FormatTick(-40, 20), "-40");
  EXPECT_EQ(FormatTick(1000, 250), "1000");
  EXPECT_EQ(FormatTick(1.5e6, 5e5), "1.5e6");
  EXPECT_EQ(FormatTick(2e-5, 1e-5), "2e-5");
  EXPECT_EQ(FormatTick(1.00002, 1e-5), "1.00002");
}

TEST(RenderSvg, WellFormedAndCompactLabels) {
  Plot plot;
  plot.title = "Turning circle";
  plot.x_label = "x [m]";
  plot.y_label = "y [m]";
  plot.series.push_back(Circle(100, 360));
  const std::string svg = RenderSvg(plot);
  ExpectWellFormed(svg);
  EXPECT_NE(svg.find("width=\"760\""), std::string::npos);
  EXPECT_NE(svg.find("height=\"560\""), std::string::npos);
  EXPECT_NE(svg.find(">Turning circle</text>"), std::string::npos);
  EXPECT_NE(svg.find(">track</text>"), std::string::npos);
  EXPECT_EQ(svg.find(".000"), std::string::npos);  // neither coordinates nor labels padded
}

TEST(RenderSvg, EscapesAllUserText) {
  Plot plot;
  plot.title = "a<b & \"c\">";
  plot.x_label = "x & y";
  plot.y_label = "<y>";
  Series s;
  s.label = "\"quoted\" <tag>";
  s.x = {0, 1};
  s.y = {0, 1};
  s.color = "red\"/><script";
  plot.series.push_back(s);
  const std::string svg = RenderSvg(plot);
  ExpectWellFormed(svg);
  EXPECT_NE(svg.find("a&lt;b &amp; &quot;c&quot;&gt;"), std::string::npos);
  EXPECT_NE(svg.find("x &amp; y"), std::string::npos);
  EXPECT_NE(svg.find("&lt;y&gt;"), std::string::npos);
  EXPECT_NE(svg.find("&quot;quoted&quot; &lt;tag&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  EXPECT_EQ(svg.find("<tag>"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
}

TEST(RenderSvg, NanSplitsPathIntoTwoSegments) {
  Plot plot;
  Series s;
  s.x = {0, 1, 2, 3, 4, 5};
  s.y = {0, 1, kNaN, 3, 4, 5};
  s.color = "#123456";
  plot.series.push_back(s);
  const std::string d = PathOf(RenderSvg(plot), "#123456");
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(Count(d, "M"), 2u) << d;
}

TEST(RenderSvg, LonePointIsStillDrawn) {
  Plot plot;
  Series s;
  s.x = {0, 1, 2};
  s.y = {0, kNaN, 2};
  s.color = "#123456";
  plot.series.push_back(s);
  const std::string d = PathOf(RenderSvg(plot), "#123456");
  EXPECT_EQ(Count(d, "M"), 2u) << d;
  EXPECT_EQ(Count(d, "l0,0"), 2u) << d;
}

TEST(RenderSvg, EmptyPlotDoesNotCrash) {
  ExpectWellFormed(RenderSvg(Plot{}));
  Plot plot;
  plot.series.emplace_back();  // a series without points
  plot.series.back().label = "nothing";
  ExpectWellFormed(RenderSvg(plot, 200, 100));
  ExpectWellFormed(RenderSvg(plot, 0, 0));  // silly sizes are clamped, not fatal
}

TEST(RenderSvg, MismatchedLengthsUseCommonPrefix) {
  Plot plot;
  Series s;
  s.x = {0, 1, 2, 3};
  s.y = {0, 1};
  plot.series.push_back(s);
  ExpectWellFormed(RenderSvg(plot));
  const Layout l = ComputeLayout(plot, 760, 560);
  EXPECT_LT(l.x_hi, 2);
}

TEST(RenderSvg, PaletteColoursDifferPerSeries) {
  Plot plot;
  for (int i = 0; i < 3; ++i) {
    Series s;
    s.x = {0, 1};
    s.y = {double(i), double(i + 1)};
    plot.series.push_back(s);
  }
  const std::string svg = RenderSvg(plot);
  EXPECT_NE(PathOf(svg, "#1f77b4"), "");
  EXPECT_NE(PathOf(svg, "#ff7f0e"), "");
  EXPECT_NE(PathOf(svg, "#2ca02c"), "");
  EXPECT_EQ(Count(svg, "<rect fill=\"white\" fill-opacity"), 0u);  // no labels, no legend
}

TEST(Layout, PadsDataRangeByAboutFourPercent) {
  Plot plot;
  plot.series.push_back(Circle(100, 360));
  const Layout l = ComputeLayout(plot, 760, 560);
  EXPECT_NEAR(l.x_lo, -108, 1e-9);
  EXPECT_NEAR(l.x_hi, 108, 1e-9);
  EXPECT_NEAR(l.y_lo, -108, 1e-6);
  EXPECT_NEAR(l.y_hi, 108, 1e-6);
  EXPECT_GE(l.x_ticks.size(), 5u);
  EXPECT_LE(l.x_ticks.size(), 9u);
  EXPECT_GE(l.y_ticks.size(), 4u);
  EXPECT_LE(l.y_ticks.size(), 9u);
}

TEST(Layout, EqualAspectUsesOneScale) {
  Plot plot;
  plot.equal_aspect = true;
  plot.series.push_back(Circle(100, 360));
  const Layout l = ComputeLayout(plot, 760, 560);
  const double sx = (l.x_hi - l.x_lo) / l.width, sy = (l.y_hi - l.y_lo) / l.height;
  EXPECT_NEAR(sx, sy, 1e-12 * sx);
  // The plot area is wider than tall, so y keeps its padded range and x is widened about 0.
  EXPECT_NEAR(l.y_lo, -108, 1e-6);
  EXPECT_NEAR(l.y_hi, 108, 1e-6);
  EXPECT_NEAR(l.x_lo + l.x_hi, 0, 1e-9);
  EXPECT_GT(l.x_hi, 108);
}

TEST(Layout, EqualAspectWidensTheNarrowAxisAboutItsCentre) {
  Plot plot;
  plot.equal_aspect = true;
  Series s;
  s.x = {0, 1000};
  s.y = {40, 60};
  plot.series.push_back(s);
  const Layout l = ComputeLayout(plot, 760, 560);
  const double sx = (l.x_hi - l.x_lo) / l.width, sy = (l.y_hi - l.y_lo) / l.height;
  EXPECT_NEAR(sx, sy, 1e-12 * sx);
  EXPECT_NEAR(l.x_lo, -40, 1e-9);
  EXPECT_NEAR(l.x_hi, 1040, 1e-9);
  EXPECT_NEAR(0.5 * (l.y_lo + l.y_hi), 50, 1e-9);
  EXPECT_GT(l.y_hi - l.y_lo, 20);
}

TEST(Layout, DegenerateRangesStillGiveAnAxis) {
  Plot one_point;
  Series p;
  p.x = {3};
  p.y = {0};
  one_point.series.push_back(p);
  Plot flat;
  Series f;
  f.x = {0, 1, 2, 3};
  f.y = {7.5, 7.5, 7.5, 7.5};
  flat.series.push_back(f);
  for (const Plot* plot : {&one_point, &flat}) {
    const Layout l = ComputeLayout(*plot, 760, 560);
    EXPECT_LT(l.x_lo, l.x_hi);
    EXPECT_LT(l.y_lo, l.y_hi);
    EXPECT_GE(l.x_ticks.size(), 3u);
    EXPECT_GE(l.y_ticks.size(), 3u);
    ExpectWellFormed(RenderSvg(*plot));
  }
  const Layout l = ComputeLayout(flat, 760, 560);
  EXPECT_LT(l.y_lo, 7.5);
  EXPECT_GT(l.y_hi, 7.5);
}

TEST(Layout, XTickLabelsDoNotOverlap) {
  Plot plot;
  Series s;
  s.x = {1234567.0, 1234567.9};  // long labels
  s.y = {0, 1};
  plot.series.push_back(s);
  const Layout l = ComputeLayout(plot, 400, 300);
  ASSERT_GE(l.x_ticks.size(), 2u);
  const double step = l.x_ticks[1] - l.x_ticks[0];
  size_t longest = 0;
  for (double t : l.x_ticks) longest = std::max(longest, FormatTick(t, step).size());
  const double spacing_px = step / (l.x_hi - l.x_lo) * l.width;
  EXPECT_GT(spacing_px, longest * 7.0) << spacing_px;
}

TEST(RenderSvg, LargeSeriesIsCompact) {
  Plot plot;
  Series s;
  s.label = "big";
  for (int i = 0; i < 10000; ++i) {
    s.x.push_back(i * 0.01);
    s.y.push_back(std::sin(i * 0.001) * 50);
  }
  plot.series.push_back(s);
  const std::string svg = RenderSvg(plot);  // its time is a benchmark matter, not a test's
  ExpectWellFormed(svg);
  EXPECT_LT(svg.size(), 10000u * 16);  // "%.1f,%.1f " per point at most
}

// A legend below the plot area cannot hide data: its box starts under the area (and under the
// x-axis label), and the area shrinks by its rows.
TEST(RenderSvg, LegendBelowThePlotArea) {
  Plot plot;
  plot.x_label = "time [s]";
  for (int k = 0; k < 3; ++k) {
    Series s;
    s.label = "series " + std::to_string(k);
    s.x = {0, 1};
    s.y = {0, 1.0 * k};
    plot.series.push_back(s);
  }
  const Layout inside = ComputeLayout(plot, 760, 560);
  plot.legend_below = true;
  const Layout below = ComputeLayout(plot, 760, 560);
  EXPECT_LT(below.height, inside.height - 3 * 18 + 1);
  const std::string svg = RenderSvg(plot, 760, 560);
  const std::size_t rect = svg.find("<rect fill=\"white\" fill-opacity");
  ASSERT_NE(rect, std::string::npos);
  const std::size_t y = svg.find(" y=\"", rect);
  EXPECT_GT(std::stod(svg.substr(y + 4)), below.top + below.height + 20);
}

// A marker is drawn at its data point, with its label.
TEST(RenderSvg, MarkerAtItsPoint) {
  Plot plot;
  Series s;
  s.x = {0, 10};
  s.y = {0, 10};
  plot.series.push_back(s);
  plot.markers.push_back({5, 5, "overshoot 1: 5.0 deg"});
  const Layout l = ComputeLayout(plot, 760, 560);
  const std::string svg = RenderSvg(plot, 760, 560);
  const std::size_t c = svg.find("<circle");
  ASSERT_NE(c, std::string::npos);
  const double cx = std::stod(svg.substr(svg.find(" cx=\"", c) + 5));
  const double cy = std::stod(svg.substr(svg.find(" cy=\"", c) + 5));
  EXPECT_NEAR(cx, l.left + (5 - l.x_lo) / (l.x_hi - l.x_lo) * l.width, 0.1);
  EXPECT_NEAR(cy, l.top + (l.y_hi - 5) / (l.y_hi - l.y_lo) * l.height, 0.1);
  EXPECT_NE(svg.find("overshoot 1: 5.0 deg"), std::string::npos);
}

// --- Geometry of the drawing: what the SVG's coordinates say about the data -------------------

// RenderSvg prints every coordinate with "%.1f", so a printed pixel is within 0.05 px of the exact
// mapping (plus the last bit of the decimal conversion). SVG coordinates are not snapped to the
// pixel grid (that happens, antialiased, only when a viewer rasterises), so no half-pixel
// allowance is due here: the printed precision is the whole error.
constexpr double kPrinted = 0.05 + 1e-9;

using Point = std::pair<double, double>;

// The points of RenderSvg's path data: "M" subpaths of "x,y" pairs separated by spaces, and
// "l0,0" after a lone point (relative, so it adds the same point again).
std::vector<Point> PathPoints(const std::string& d) {
  std::vector<Point> pts;
  const char* p = d.c_str();
  while (*p != '\0') {
    const bool relative = *p == 'l';
    if (*p == 'M' || *p == ' ' || relative) ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p || *end != ',') {
      ADD_FAILURE() << "unexpected path data at \"" << p << "\"";
      break;
    }
    const char* q = end + 1;
    const double y = std::strtod(q, &end);
    if (end == q) {
      ADD_FAILURE() << "unexpected path data at \"" << q << "\"";
      break;
    }
    if (relative && !pts.empty()) {
      pts.emplace_back(pts.back().first + x, pts.back().second + y);
    } else {
      pts.emplace_back(x, y);
    }
    p = end;
  }
  return pts;
}

// The number in attribute `name` of the element starting at `from`.
double AttrOf(const std::string& svg, std::size_t from, const std::string& name) {
  const std::size_t close = svg.find('>', from);
  const std::size_t a = svg.find(" " + name + "=\"", from);
  if (a == std::string::npos || a > close) {
    ADD_FAILURE() << "no " << name << " in " << svg.substr(from, close - from);
    return kNaN;
  }
  return std::stod(svg.substr(a + name.size() + 3));
}

// The centres of the marker rings, in drawing order.
std::vector<Point> MarkerCentres(const std::string& svg) {
  std::vector<Point> out;
  for (std::size_t c = svg.find("<circle"); c != std::string::npos; c = svg.find("<circle", c + 1))
    out.emplace_back(AttrOf(svg, c, "cx"), AttrOf(svg, c, "cy"));
  return out;
}

// The centre of the ring of the marker whose label starts with `label` (the ring is drawn just
// before its label).
std::optional<Point> MarkerOf(const std::string& svg, const std::string& label) {
  const std::size_t t = svg.find(">" + label);
  if (t == std::string::npos) return std::nullopt;
  const std::size_t c = svg.rfind("<circle", t);
  if (c == std::string::npos) return std::nullopt;
  return Point{AttrOf(svg, c, "cx"), AttrOf(svg, c, "cy")};
}

// The tick labels of one axis read back from the SVG: (printed pixel position, value). x tick
// labels are the texts anchored "middle" with no other attribute, at the tick's x; y tick labels
// those anchored "end", 4 px below the tick (RenderSvg's baseline offset).
std::vector<Point> TickLabels(const std::string& svg, bool x_axis) {
  std::vector<Point> out;
  const std::string tail = x_axis ? "\" text-anchor=\"middle\">" : "\" text-anchor=\"end\">";
  for (std::size_t t = svg.find("<text x=\""); t != std::string::npos;
       t = svg.find("<text x=\"", t + 1)) {
    const std::size_t gt = svg.find('>', t);
    const std::size_t a = svg.find(tail, t);
    if (a == std::string::npos || a + tail.size() - 1 != gt) continue;
    const std::string label = svg.substr(gt + 1, svg.find('<', gt) - gt - 1);
    const double px = x_axis ? AttrOf(svg, t, "x") : AttrOf(svg, t, "y") - 4;
    out.emplace_back(px, std::stod(label));
  }
  return out;
}

// The pixel of data value `v` from the outermost tick labels of an axis, and the bound on its
// error from their printed positions (kPrinted each, weighted as the linear interpolation or
// extrapolation weights them).
std::pair<double, double> PixelFromTicks(const std::vector<Point>& ticks, double v) {
  if (ticks.size() < 2) return {kNaN, kNaN};
  const Point a = ticks.front(), b = ticks.back();
  const double w = (v - a.second) / (b.second - a.second);
  return {a.first + w * (b.first - a.first), kPrinted * (std::fabs(1 - w) + std::fabs(w))};
}

// A circle drawn with equal_aspect keeps its radius in pixels in both directions: every printed
// point lies at radius x (the data-to-pixel scale of ComputeLayout) from the centre, and the
// extents across and up are both twice that. Several canvas shapes, so that either axis is the
// one widened.
TEST(SvgPlotGeometry, EqualAspectCircleHasItsRadiusInPixelsBothWays) {
  constexpr double kRadius = 250;
  for (const auto& [w, h] : {std::pair{760, 560}, {400, 700}, {1200, 300}}) {
    Plot plot;
    plot.equal_aspect = true;
    plot.title = "circle";
    plot.x_label = "x [m]";
    plot.y_label = "y [m]";
    Series c = Circle(kRadius, 720);  // 0.5 deg apart: the four extremes are samples
    c.color = "#123456";
    plot.series.push_back(c);
    const Layout l = ComputeLayout(plot, w, h);
    const double kx = l.width / (l.x_hi - l.x_lo), ky = l.height / (l.y_hi - l.y_lo);
    ASSERT_NEAR(kx, ky, 1e-12 * kx) << w << "x" << h;
    const double r_px = kRadius * kx;
    // The circle fills the shorter side but for the 4 % padding (Padded in svg_plot.cc).
    EXPECT_NEAR(2 * r_px, std::min(l.width, l.height) / 1.08, 1e-9) << w << "x" << h;
    const double cx = l.left - l.x_lo * kx, cy = l.top + l.height + l.y_lo * ky;

    const std::vector<Point> pts = PathPoints(PathOf(RenderSvg(plot, w, h), "#123456"));
    ASSERT_GE(pts.size(), 360u) << w << "x" << h;  // consecutive equal pixels are dropped only
    double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9, worst = 0;
    for (const auto& [px, py] : pts) {
      // Both coordinates within kPrinted: the distance within sqrt(2) kPrinted.
      worst = std::max(worst, std::fabs(std::hypot(px - cx, py - cy) - r_px));
      x_lo = std::min(x_lo, px);
      x_hi = std::max(x_hi, px);
      y_lo = std::min(y_lo, py);
      y_hi = std::max(y_hi, py);
    }
    EXPECT_LE(worst, std::sqrt(2.0) * kPrinted) << w << "x" << h << ": radius " << r_px << " px";
    // Each extent's two ends printed within kPrinted: half the extent within kPrinted.
    EXPECT_NEAR(0.5 * (x_hi - x_lo), r_px, kPrinted) << w << "x" << h;
    EXPECT_NEAR(0.5 * (y_hi - y_lo), r_px, kPrinted) << w << "x" << h;
  }
}

// Equal aspect for data far wider than tall, far taller than wide, tiny and offset: one scale,
// the data inside, the limiting axis at its padded data range, and a step d east and a step d
// north the same length on screen (markers, which do not move the layout, mark the steps).
TEST(SvgPlotGeometry, EqualAspectHoldsForWideTallTinyAndOffsetData) {
  struct Case {
    const char* name;
    double x0, x1, y0, y1;
  };
  const Case cases[] = {{"wide", 0, 1000, 0, 1},        {"tall", 0, 1, 0, 1000},
                        {"tiny", 0, 2e-6, 0, 3e-6},     {"offset", -5e4, -4e4, 2e3, 2.5e3},
                        {"very wide", -1e5, 1e5, 7, 8}, {"very tall", 3, 3.001, -20, 20}};
  for (const Case& k : cases) {
    for (const auto& [w, h] : {std::pair{760, 560}, {300, 800}}) {
      Plot plot;
      plot.equal_aspect = true;
      Series s;
      s.x = {k.x0, k.x1, k.x1, k.x0, k.x0};
      s.y = {k.y0, k.y0, k.y1, k.y1, k.y0};
      plot.series.push_back(s);
      const double cx = 0.5 * (k.x0 + k.x1), cy = 0.5 * (k.y0 + k.y1);
      const double d = 0.3 * std::max(k.x1 - k.x0, k.y1 - k.y0);
      plot.markers = {{cx, cy, "c"}, {cx + d, cy, "e"}, {cx, cy + d, "n"}};
      const Layout l = ComputeLayout(plot, w, h);
      const double sx = (l.x_hi - l.x_lo) / l.width, sy = (l.y_hi - l.y_lo) / l.height;
      EXPECT_NEAR(sx, sy, 1e-9 * sx) << k.name << " " << w << "x" << h;
      EXPECT_LE(l.x_lo, k.x0) << k.name;
      EXPECT_GE(l.x_hi, k.x1) << k.name;
      EXPECT_LE(l.y_lo, k.y0) << k.name;
      EXPECT_GE(l.y_hi, k.y1) << k.name;
      // The coarser axis keeps its padded range (4 % each side), the other is widened: had
      // both been widened, the data would not fill the plot.
      const double px = 1.08 * (k.x1 - k.x0) / l.width, py = 1.08 * (k.y1 - k.y0) / l.height;
      EXPECT_NEAR(sx, std::max(px, py), 1e-9 * sx) << k.name << " " << w << "x" << h;

      const std::vector<Point> m = MarkerCentres(RenderSvg(plot, w, h));
      ASSERT_EQ(m.size(), 3u) << k.name;
      const double east = m[1].first - m[0].first, north = m[0].second - m[2].second;
      EXPECT_NEAR(east, d / sx, 2 * kPrinted) << k.name << " " << w << "x" << h;
      EXPECT_NEAR(north, d / sx, 2 * kPrinted) << k.name << " " << w << "x" << h;
      EXPECT_NEAR(m[1].second, m[0].second, 2 * kPrinted) << k.name;  // due east: same row
      EXPECT_NEAR(m[2].first, m[0].first, 2 * kPrinted) << k.name;    // due north: same column
    }
  }
}

// Ticks of one axis: at least two, inside the range, a nice step, evenly spaced. A tick may lie
// up to 1e-9 of a step outside (NiceTicks' allowance for a tick that is on the bound but for
// rounding; 1e-9 of a step is far below a pixel); spacing and bounds also allow the rounding of
// values computed as i x step (a few ulp of the largest tick).
void ExpectGoodTicks(const std::vector<double>& ticks, double lo, double hi,
                     const std::string& what) {
  ASSERT_GE(ticks.size(), 2u) << what << ": range [" << lo << ", " << hi << "]";
  const double step = ticks[1] - ticks[0];
  EXPECT_GT(step, 0) << what;
  double big = 0;
  for (double t : ticks) big = std::max(big, std::fabs(t));
  const double ulps = 4 * std::numeric_limits<double>::epsilon() * std::max(big, std::fabs(lo));
  // The step read off two ticks carries their rounding: nice within that.
  double nice = 0;
  const double decade = std::pow(10.0, std::floor(std::log10(step)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (std::fabs(m * decade - step) < std::fabs(nice - step)) nice = m * decade;
  }
  EXPECT_NEAR(step, nice, 2 * ulps + 1e-12 * step) << what << ": step not 1, 2, 2.5 or 5 x 10^k";
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_GE(ticks[i], lo - 1e-9 * step - ulps) << what << " tick " << i;
    EXPECT_LE(ticks[i], hi + 1e-9 * step + ulps) << what << " tick " << i;
    if (i > 0) {
      EXPECT_NEAR(ticks[i] - ticks[i - 1], step, 2 * ulps + 1e-12 * step) << what;
    }
  }
}

void ExpectLayoutHoldsData(const Plot& plot, int w, int h, const std::string& what) {
  const Layout l = ComputeLayout(plot, w, h);
  ASSERT_TRUE(std::isfinite(l.x_lo) && std::isfinite(l.x_hi) && std::isfinite(l.y_lo) &&
              std::isfinite(l.y_hi))
      << what;
  EXPECT_LT(l.x_lo, l.x_hi) << what;
  EXPECT_LT(l.y_lo, l.y_hi) << what;
  for (const Series& s : plot.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      // RenderSvg draws a point only where both coordinates are finite (a break otherwise).
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      EXPECT_GE(s.x[i], l.x_lo) << what << " point " << i;
      EXPECT_LE(s.x[i], l.x_hi) << what << " point " << i;
      EXPECT_GE(s.y[i], l.y_lo) << what << " point " << i;
      EXPECT_LE(s.y[i], l.y_hi) << what << " point " << i;
    }
  }
  ExpectGoodTicks(l.x_ticks, l.x_lo, l.x_hi, what + " x");
  ExpectGoodTicks(l.y_ticks, l.y_lo, l.y_hi, what + " y");
}

// Hand-picked awkward data: one point (at zero and away from it), a flat line, all NaN, a point
// among NaN breaks, infinities, negative and tiny ranges.
TEST(SvgPlotGeometry, AxesHoldAllFiniteDataInAwkwardCases) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::vector<double>, std::vector<double>>> cases = {
      {{0}, {0}},
      {{-3e-7}, {2.5e9}},
      {{1, 2, 3}, {-4, -4, -4}},
      {{kNaN, kNaN}, {kNaN, 1}},
      {{kNaN, 5, kNaN}, {1, -2, kNaN}},
      {{0, inf, 1, -inf}, {0, 1, 2, 3}},
      {{-1e-9, -2e-9, -1.5e-9}, {-7e-12, -6e-12, -6.5e-12}},
      {{-250, -10}, {-0.001, -0.0005}},
      {{1e6, 1e6 + 1e-3}, {0, 1}},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    for (bool equal : {false, true}) {
      Plot plot;
      plot.equal_aspect = equal;
      Series s;
      s.x = cases[k].first;
      s.y = cases[k].second;
      plot.series.push_back(s);
      ExpectLayoutHoldsData(plot, 760, 560,
                            "case " + std::to_string(k) + (equal ? " equal aspect" : ""));
    }
  }
}

// Random series (several decades of offset and span, either sign, NaN and infinite breaks,
// single points, random canvas sizes, with and without equal aspect and a legend below).
TEST(SvgPlotGeometry, AxesHoldAllFiniteDataOfRandomSeries) {
  std::mt19937 rng(20261216);  // fixed: a failure reproduces
  std::uniform_real_distribution<double> u(0, 1);
  const auto magnitude = [&](double lo_exp, double hi_exp) {
    return std::pow(10.0, lo_exp + (hi_exp - lo_exp) * u(rng));
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 3000; ++trial) {
    Plot plot;
    plot.equal_aspect = trial % 2 == 1;
    plot.legend_below = trial % 3 == 0;
    plot.y_label = trial % 5 == 0 ? "" : "y";
    const int n_series = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n_series; ++k) {
      const double cx = u(rng) < 0.3 ? 0 : (u(rng) < 0.5 ? -1 : 1) * magnitude(-6, 6);
      const double cy = u(rng) < 0.3 ? 0 : (u(rng) < 0.5 ? -1 : 1) * magnitude(-6, 6);
      const double wx = magnitude(-9, 5), wy = magnitude(-9, 5);
      Series s;
      if (u(rng) < 0.5) s.label = "series " + std::to_string(k);
      const int n = 1 + static_cast<int>(rng() % 40);
      for (int i = 0; i < n; ++i) {
        s.x.push_back(cx + wx * (u(rng) - 0.5));
        s.y.push_back(cy + wy * (u(rng) - 0.5));
        const double r = u(rng);
        if (r < 0.08) s.x.back() = kNaN;
        if (r > 0.92) s.y.back() = kNaN;
        if (r > 0.5 && r < 0.52) s.y.back() = -inf;
      }
      plot.series.push_back(std::move(s));
    }
    const int w = 200 + static_cast<int>(rng() % 1200), h = 150 + static_cast<int>(rng() % 850);
    ExpectLayoutHoldsData(plot, w, h, "trial " + std::to_string(trial));
    if (HasFailure()) return;  // the first failing trial says enough
  }
}

// A turning run drawn as a circle of radius R = 1.5 L to starboard from heading north (Sample:
// x north, y east): after turning 90 deg the ship is R ahead and R across, after 180 deg 2 R
// across, so advance = transfer = 1.50 L and tactical diameter 3.00 L (the definitions of
// AnalyzeTurning, from the position at the execute). One sample per degree of heading, so both
// headings are samples and the markers sit on them.
TEST(SvgPlotGeometry, TrajectoryMarksTheTacticalDiameterInShipLengths) {
  constexpr double L = 320, R = 1.5 * L, U = 8, kDegree = kPi / 180;
  const double dt = R * kDegree / U;
  TimeHistory th;
  for (int k = -10; k <= 540; ++k) {
    Sample a;
    a.t = k * dt;
    const double turned = std::max(k, 0) * kDegree;
    a.x = k < 0 ? U * a.t : R * std::sin(turned);
    a.y = k < 0 ? 0 : R * (1 - std::cos(turned));
    a.psi = turned;
    a.u = U;
    a.r = k > 0 ? U / R : 0;
    a.delta = a.rudder_command = k > 0 ? 35 * kDegree : 0;  // the execute at t = 0
    a.n = 1;
    a.track = U * (a.t + 10 * dt);
    th.samples.push_back(a);
  }
  app::Run run;  // qualified: inside a TEST, Run names testing::Test::Run
  run.title = "35 deg turn to starboard";
  run.history = th;
  run.turning = AnalyzeTurning(th, L);
  ASSERT_TRUE(run.turning->tactical_diameter && run.turning->advance);
  ASSERT_NEAR(*run.turning->tactical_diameter, 2 * R, 1e-6);  // the synthetic run is as meant
  ASSERT_NEAR(*run.turning->advance, R, 1e-6);

  const std::string svg = TrajectorySvg({&run}, L, "turning circle");
  ExpectWellFormed(svg);
  const std::vector<Point> xt = TickLabels(svg, true), yt = TickLabels(svg, false);
  ASSERT_GE(xt.size(), 2u);
  ASSERT_GE(yt.size(), 2u);
  const std::vector<Point> track = PathPoints(PathOf(svg, "#1f77b4"));  // first palette colour
  ASSERT_GT(track.size(), 100u);

  struct Expected {
    const char* label;
    double east, north;  // [L]
  };
  for (const Expected& e : {Expected{"tactical diameter 3.00 L", 2 * R / L, 0},
                            Expected{"advance 1.50 L, transfer 1.50 L", R / L, R / L}}) {
    const std::optional<Point> m = MarkerOf(svg, e.label);
    ASSERT_TRUE(m) << "no marker labelled \"" << e.label << "\" in\n" << svg;
    // Where the axes' own labels put (east, north) in ship lengths: a figure in metres, or with
    // x and y swapped, puts the marker elsewhere. Error: the ticks' and the marker's printing.
    const auto [px, ex] = PixelFromTicks(xt, e.east);
    const auto [py, ey] = PixelFromTicks(yt, e.north);
    EXPECT_NEAR(m->first, px, ex + kPrinted) << e.label;
    EXPECT_NEAR(m->second, py, ey + kPrinted) << e.label;
    // And on the drawn track: the sample at that heading is printed from the same point.
    double nearest = 1e9;
    for (const Point& p : track) {
      nearest = std::min(nearest,
                         std::max(std::fabs(p.first - m->first), std::fabs(p.second - m->second)));
    }
    EXPECT_LE(nearest, 2 * kPrinted) << e.label;
  }
}

}  // namespace
}  // namespace mmgkit::app
