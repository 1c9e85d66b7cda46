// Minimal dependency-free SVG line plots for the command-line tools (trajectories, time series).
// Output is a standalone SVG document that browsers and rsvg-convert display directly.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mmgkit::app {

// One polyline of a plot.
struct Series {
  std::string label;         // shown in the legend; empty = no legend entry
  std::vector<double> x, y;  // same length; non-finite points break the line
  std::string color;         // any SVG colour; empty = picked from a fixed palette by index
  bool dashed = false;
};

// A labelled point (an index read off the curve: an overshoot, the advance point).
struct Marker {
  double x = 0, y = 0;
  std::string label;
  int side = 0;  // label to the right (+1) or left (-1) of the point; 0: away from the edge
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::vector<Marker> markers;
  bool equal_aspect = false;  // same data scale on both axes (trajectories)
  bool legend_below = false;  // legend under the plot area, where it can hide no data
};

// A complete standalone SVG document (with XML header), width x height pixels.
std::string RenderSvg(const Plot& plot, int width = 760, int height = 560);

// The colour RenderSvg draws series `index` of `plot` in: its own, else the next of a fixed
// palette counted over the series without a colour of their own (so that drawn shapes, a ship
// outline say, take none).
std::string SeriesColor(const Plot& plot, std::size_t index);

// Text made safe for XML and HTML: & < > " ' escaped, control characters dropped.
std::string EscapeXml(const std::string& s);

// Helpers below are used by RenderSvg and exposed so they can be tested on their own.

// Tick values inside [lo, hi] with a step of 1, 2, 2.5 or 5 x 10^k, the count as close to
// `target` as possible. Empty for non-finite input, {lo} for an empty range.
std::vector<double> NiceTicks(double lo, double hi, int target);

// Compact tick label: `value` printed with just enough decimals for `step`, no trailing zeros,
// exponent form for very large or very small magnitudes.
std::string FormatTick(double value, double step);

// Where RenderSvg draws: the plot area in pixels and the data range mapped onto it.
struct Layout {
  double left = 0, top = 0, width = 0, height = 0;  // plot area [px]
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;    // data range of the plot area
  std::vector<double> x_ticks, y_ticks;
};
Layout ComputeLayout(const Plot& plot, int width, int height);

// Rows of the legend (series with a label), for the space a legend below the plot takes.
int LegendRows(const Plot& plot);

}  // namespace mmgkit::app
