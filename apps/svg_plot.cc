#include "mmgkit/app/svg_plot.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mmgkit::app {
namespace {

constexpr double kFontPx = 12;   // tick labels and legend
constexpr double kCharPx = 7.0;  // rough mean glyph width at kFontPx; only used for layout
constexpr double kPadFraction = 0.04;
constexpr double kLegendRowPx = 18;

// matplotlib's "tab10": distinct, colour-blind tolerable, familiar to readers.
constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

struct Range {
  double lo = 0, hi = 0;
  bool valid = false;
  void Add(double v) {
    if (!valid) {
      lo = hi = v;
      valid = true;
    } else {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
};

}  // namespace

std::string EscapeXml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab/newline are not allowed in XML 1.0 at all.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

namespace {

// Estimated rendered width; counts UTF-8 code points, not bytes.
double TextWidth(const std::string& s, double char_px = kCharPx) {
  int n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n * char_px;
}

void AppendNum(std::string* out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", v);
  *out += buf;
}

// Appends ` name="v"` with v at the drawing precision.
void Attr(std::string* out, const char* name, double v) {
  *out += ' ';
  *out += name;
  *out += "=\"";
  AppendNum(out, v);
  *out += '"';
}

void DataRanges(const Plot& plot, Range* xr, Range* yr) {
  for (const Series& s : plot.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xr->Add(s.x[i]);
      yr->Add(s.y[i]);
    }
  }
}

// Pads by kPadFraction; a (near) zero span is widened around its value so ticks still make sense.
Range Padded(Range r) {
  if (!r.valid) return {0, 1, true};
  const double span = r.hi - r.lo;
  const double scale = std::max(std::fabs(r.lo), std::fabs(r.hi));
  if (!(span > scale * 1e-12)) {
    const double mid = 0.5 * (r.lo + r.hi);
    const double half = scale > 0 ? 0.1 * scale : 1.0;
    return {mid - half, mid + half, true};
  }
  return {r.lo - kPadFraction * span, r.hi + kPadFraction * span, true};
}

double TickStep(const std::vector<double>& ticks) {
  if (ticks.size() >= 2) return ticks[1] - ticks[0];
  if (ticks.size() == 1 && ticks[0] != 0) {
    return std::pow(10.0, std::floor(std::log10(std::fabs(ticks[0]))));
  }
  return 1;
}

double MaxLabelWidth(const std::vector<double>& ticks) {
  const double step = TickStep(ticks);
  double w = 0;
  for (double t : ticks) w = std::max(w, TextWidth(FormatTick(t, step)));
  return w;
}

// About one tick per 90 px (x) / 70 px (y), fewer if the labels would collide.
std::vector<double> ChooseTicks(double lo, double hi, double px, bool horizontal) {
  int target = std::clamp(static_cast<int>(px / (horizontal ? 90 : 70)), 2, 8);
  for (;; --target) {
    std::vector<double> ticks = NiceTicks(lo, hi, target);
    if (target <= 2 || ticks.size() < 2) return ticks;
    const double spacing = px * (ticks[1] - ticks[0]) / (hi - lo);
    const double needed = horizontal ? MaxLabelWidth(ticks) + 14 : 1.6 * kFontPx;
    if (spacing >= needed) return ticks;
  }
}

struct Mapper {
  const Layout& l;
  double X(double x) const {
    return std::clamp(l.left + (x - l.x_lo) / (l.x_hi - l.x_lo) * l.width, -1e5, 1e5);
  }
  double Y(double y) const {
    return std::clamp(l.top + l.height - (y - l.y_lo) / (l.y_hi - l.y_lo) * l.height, -1e5, 1e5);
  }
};

// Path data with one "M" subpath per run of finite points; identical consecutive pixels are
// dropped (long, dense series), lone points get a zero-length segment so the round cap shows.
std::string PathData(const Series& s, const Mapper& m) {
  std::string d;
  const size_t n = std::min(s.x.size(), s.y.size());
  d.reserve(n * 12);
  char prev[64] = "";
  int run = 0;  // points written in the current subpath
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      if (run == 1) d += "l0,0";
      run = 0;
      continue;
    }
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.1f,%.1f", m.X(s.x[i]), m.Y(s.y[i]));
    if (run > 0 && std::string_view(buf) == prev) continue;
    d += run == 0 ? 'M' : ' ';
    d += buf;
    std::copy(buf, buf + sizeof(buf), prev);
    ++run;
  }
  if (run == 1) d += "l0,0";
  return d;
}

void AppendText(std::string* out, double x, double y, const char* anchor, const std::string& text,
                const char* extra = "") {
  *out += "<text";
  Attr(out, "x", x);
  Attr(out, "y", y);
  *out += " text-anchor=\"";
  *out += anchor;
  *out += '"';
  *out += extra;
  *out += '>';
  *out += EscapeXml(text);
  *out += "</text>\n";
}

struct Box {
  double x, y, w, h;
  bool Contains(double px, double py) const {
    return px >= x && px <= x + w && py >= y && py <= y + h;
  }
};

// Top-right as asked for, unless it hides data and another corner hides less.
Box PlaceLegend(const Plot& plot, const Layout& l, const Mapper& m, double w, double h) {
  constexpr double kInset = 8;
  const double left = l.left + kInset, right = l.left + l.width - kInset - w;
  const double top = l.top + kInset, bottom = l.top + l.height - kInset - h;
  const Box corners[4] = {
      {right, top, w, h}, {left, top, w, h}, {right, bottom, w, h}, {left, bottom, w, h}};
  long hidden[4] = {0, 0, 0, 0};
  for (const Series& s : plot.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double px = m.X(s.x[i]), py = m.Y(s.y[i]);
      for (int c = 0; c < 4; ++c) hidden[c] += corners[c].Contains(px, py);
    }
  }
  int best = 0;
  for (int c = 1; c < 4; ++c) {
    if (hidden[c] < hidden[best]) best = c;
  }
  return corners[best];
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (lo > hi) std::swap(lo, hi);
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return {lo};
  target = std::max(target, 2);
  const int e0 = static_cast<int>(std::floor(std::log10(span / (target - 1))));
  // Try the mantissas over three decades around the raw step; steps grow monotonically, so `<=`
  // breaks ties towards the larger (less crowded) step.
  double best_m = 0;
  int best_e = 0;
  long long best_first = 0, best_last = -1, best_miss = LLONG_MAX;
  for (int e = e0 - 1; e <= e0 + 1; ++e) {
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double step = m * std::pow(10.0, e);
      const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
      if (std::fabs(first) > 1e15 || std::fabs(last) > 1e15) continue;
      const long long count = static_cast<long long>(last - first) + 1;
      // A single tick gives an axis no scale: two at least, wherever the range allows.
      const long long miss = std::llabs(count - target) + (count < 2 ? 1000 : 0);
      if (miss <= best_miss) {
        best_miss = miss;
        best_m = m;
        best_e = e;
        best_first = static_cast<long long>(first);
        best_last = static_cast<long long>(last);
      }
    }
  }
  if (best_m == 0) return {lo, hi};  // span too small relative to the values for any step
  // Dividing by an exact power of ten keeps e.g. 3 x 0.1 at 0.3 instead of 0.30000000000000004.
  const double scale = std::pow(10.0, std::abs(best_e));
  std::vector<double> ticks;
  ticks.reserve(static_cast<size_t>(best_last - best_first + 1));
  for (long long i = best_first; i <= best_last; ++i) {
    const double im = static_cast<double>(i) * best_m;
    ticks.push_back(best_e < 0 ? im / scale : im * scale);
  }
  return ticks;
}

std::string FormatTick(double value, double step) {
  char buf[64];
  if (!std::isfinite(value)) {
    std::snprintf(buf, sizeof(buf), "%g", value);
    return buf;
  }
  step = std::fabs(step);
  if (!(step > 0) || !std::isfinite(step)) step = value != 0 ? std::fabs(value) : 1;
  if (std::fabs(value) < step * 1e-9) return "0";
  const double mag = std::max(std::fabs(value), step);
  std::string s;
  if (mag >= 1e6 || step < 1e-4) {
    const int digits = static_cast<int>(std::floor(std::log10(mag)) - std::floor(std::log10(step)));
    std::snprintf(buf, sizeof(buf), "%.*g", std::clamp(digits + 2, 1, 15), value);
    s = buf;
    // "1.5e+06" -> "1.5e6", "2e-05" -> "2e-5".
    const size_t e = s.find('e');
    if (e != std::string::npos) {
      std::string mant = s.substr(0, e), exp = s.substr(e + 1);
      std::string sign;
      if (!exp.empty() && (exp[0] == '+' || exp[0] == '-')) {
        if (exp[0] == '-') sign = "-";
        exp.erase(0, 1);
      }
      exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
      s = mant + "e" + sign + exp;
    }
  } else {
    int decimals = 0;
    for (; decimals < 10; ++decimals) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    }
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
    s = buf;
    if (s.find('.') != std::string::npos) {
      s.erase(s.find_last_not_of('0') + 1);
      if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
  }
  return s;
}

int LegendRows(const Plot& plot) {
  int n = 0;
  for (const Series& s : plot.series) n += !s.label.empty();
  return n;
}

Layout ComputeLayout(const Plot& plot, int width, int height) {
  Range xr, yr;
  DataRanges(plot, &xr, &yr);
  xr = Padded(xr);
  yr = Padded(yr);

  Layout l;
  const double top = plot.title.empty() ? 16 : 40;
  const double bottom = 8 + 20 + (plot.x_label.empty() ? 0 : 22) + 6 +
                        (plot.legend_below ? 10 + LegendRows(plot) * kLegendRowPx + 10 : 0);
  const double right = 22;
  // The left margin depends on the y tick labels, which with equal_aspect depend on the plot
  // area again; a couple of passes settle it.
  double ytick_w = 3 * kCharPx;
  for (int pass = 0; pass < 3; ++pass) {
    const double left = 10 + (plot.y_label.empty() ? 0 : 22) + ytick_w + 10;
    l.left = left;
    l.top = top;
    l.width = std::max(width - left - right, 10.0);
    l.height = std::max(height - top - bottom, 10.0);
    l.x_lo = xr.lo;
    l.x_hi = xr.hi;
    l.y_lo = yr.lo;
    l.y_hi = yr.hi;
    if (plot.equal_aspect) {
      // The coarser data-per-pixel scale wins; the other axis is widened about its centre.
      const double s = std::max((l.x_hi - l.x_lo) / l.width, (l.y_hi - l.y_lo) / l.height);
      const double cx = 0.5 * (l.x_lo + l.x_hi), cy = 0.5 * (l.y_lo + l.y_hi);
      l.x_lo = cx - 0.5 * s * l.width;
      l.x_hi = cx + 0.5 * s * l.width;
      l.y_lo = cy - 0.5 * s * l.height;
      l.y_hi = cy + 0.5 * s * l.height;
    }
    l.y_ticks = ChooseTicks(l.y_lo, l.y_hi, l.height, false);
    const double w = MaxLabelWidth(l.y_ticks);
    if (w == ytick_w) break;
    ytick_w = w;
  }
  l.x_ticks = ChooseTicks(l.x_lo, l.x_hi, l.width, true);
  return l;
}

std::string RenderSvg(const Plot& plot, int width, int height) {
  width = std::max(width, 50);
  height = std::max(height, 50);
  const Layout l = ComputeLayout(plot, width, height);
  const Mapper m{l};
  const double x0 = l.left, x1 = l.left + l.width, y0 = l.top, y1 = l.top + l.height;

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) +
         " " + std::to_string(height) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out += "<defs><clipPath id=\"plot-area\"><rect";
  Attr(&out, "x", x0);
  Attr(&out, "y", y0);
  Attr(&out, "width", l.width);
  Attr(&out, "height", l.height);
  out += "/></clipPath></defs>\n";

  // Grid and tick marks, each as one path to keep the file small.
  std::string grid, marks;
  for (double t : l.x_ticks) {
    const double px = m.X(t);
    grid += 'M';
    AppendNum(&grid, px);
    grid += ',';
    AppendNum(&grid, y0);
    grid += 'V';
    AppendNum(&grid, y1);
    marks += 'M';
    AppendNum(&marks, px);
    marks += ',';
    AppendNum(&marks, y1);
    marks += "v5";
  }
  for (double t : l.y_ticks) {
    const double py = m.Y(t);
    grid += 'M';
    AppendNum(&grid, x0);
    grid += ',';
    AppendNum(&grid, py);
    grid += 'H';
    AppendNum(&grid, x1);
    marks += 'M';
    AppendNum(&marks, x0);
    marks += ',';
    AppendNum(&marks, py);
    marks += "h-5";
  }
  if (!grid.empty()) out += "<path stroke=\"#e3e3e3\" stroke-width=\"1\" d=\"" + grid + "\"/>\n";

  // Data.
  out +=
      "<g clip-path=\"url(#plot-area)\" fill=\"none\" stroke-width=\"1.8\" "
      "stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const std::string d = PathData(s, m);
    if (d.empty()) continue;
    out += "<path stroke=\"" + SeriesColor(plot, i) + "\"";
    if (s.dashed) out += " stroke-dasharray=\"7,5\"";
    out += " d=\"" + d + "\"/>\n";
  }
  out += "</g>\n";

  // Markers: a ring at the point, its label beside it.
  if (!plot.markers.empty()) {
    out += "<g clip-path=\"url(#plot-area)\">\n";
    for (const Marker& k : plot.markers) {
      if (!std::isfinite(k.x) || !std::isfinite(k.y)) continue;
      const double px = m.X(k.x), py = m.Y(k.y);
      out += "<circle fill=\"white\" stroke=\"#222\" stroke-width=\"1.5\" r=\"4\"";
      Attr(&out, "cx", px);
      Attr(&out, "cy", py);
      out += "/>\n";
      const bool left = k.side < 0 || (k.side == 0 && px > x0 + 0.6 * l.width);
      AppendText(&out, px + (left ? -7 : 7), py - 7, left ? "end" : "start", k.label,
                 " fill=\"#222\" font-size=\"11\"");
    }
    out += "</g>\n";
  }

  // Frame, ticks, labels.
  out += "<rect fill=\"none\" stroke=\"#444\" stroke-width=\"1\"";
  Attr(&out, "x", x0);
  Attr(&out, "y", y0);
  Attr(&out, "width", l.width);
  Attr(&out, "height", l.height);
  out += "/>\n";
  if (!marks.empty()) out += "<path stroke=\"#444\" stroke-width=\"1\" d=\"" + marks + "\"/>\n";
  out += "<g fill=\"#222\">\n";
  const double x_step = TickStep(l.x_ticks), y_step = TickStep(l.y_ticks);
  for (double t : l.x_ticks) AppendText(&out, m.X(t), y1 + 19, "middle", FormatTick(t, x_step));
  for (double t : l.y_ticks) {
    AppendText(&out, x0 - 8, m.Y(t) + 4, "end", FormatTick(t, y_step));
  }
  if (!plot.x_label.empty()) {
    AppendText(&out, x0 + 0.5 * l.width, y1 + 44, "middle", plot.x_label, " font-size=\"13\"");
  }
  if (!plot.y_label.empty()) {
    const double cy = y0 + 0.5 * l.height;
    char rot[96];
    std::snprintf(rot, sizeof(rot), " font-size=\"13\" transform=\"rotate(-90 %.1f %.1f)\"", 20.0,
                  cy);
    AppendText(&out, 20, cy, "middle", plot.y_label, rot);
  }
  if (!plot.title.empty()) {
    AppendText(&out, 0.5 * width, 26, "middle", plot.title,
               " font-size=\"15\" font-weight=\"bold\"");
  }
  out += "</g>\n";

  // Legend.
  std::vector<size_t> entries;
  double label_w = 0;
  for (size_t i = 0; i < plot.series.size(); ++i) {
    if (plot.series[i].label.empty()) continue;
    entries.push_back(i);
    label_w = std::max(label_w, TextWidth(plot.series[i].label));
  }
  if (!entries.empty()) {
    const double w = 10 + 26 + 8 + label_w + 10, h = 6 + entries.size() * kLegendRowPx + 4;
    const double below_y = y1 + 8 + 20 + (plot.x_label.empty() ? 0 : 22) + 10;
    const Box b = plot.legend_below ? Box{x0, below_y, w, h} : PlaceLegend(plot, l, m, w, h);
    out += "<g>\n<rect fill=\"white\" fill-opacity=\"0.88\" stroke=\"#999\" rx=\"3\"";
    Attr(&out, "x", b.x);
    Attr(&out, "y", b.y);
    Attr(&out, "width", b.w);
    Attr(&out, "height", b.h);
    out += "/>\n";
    for (size_t k = 0; k < entries.size(); ++k) {
      const Series& s = plot.series[entries[k]];
      const double cy = b.y + 6 + (k + 0.5) * kLegendRowPx;
      out +=
          "<path fill=\"none\" stroke-width=\"2\" stroke=\"" + SeriesColor(plot, entries[k]) + "\"";
      if (s.dashed) out += " stroke-dasharray=\"7,5\"";
      out += " d=\"M";
      AppendNum(&out, b.x + 10);
      out += ',';
      AppendNum(&out, cy);
      out += "h26\"/>\n";
      AppendText(&out, b.x + 44, cy + 4, "start", s.label, " fill=\"#222\"");
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

std::string SeriesColor(const Plot& plot, size_t index) {
  const Series& s = plot.series[index];
  if (!s.color.empty()) return EscapeXml(s.color);
  size_t k = 0;
  for (size_t i = 0; i < index; ++i) k += plot.series[i].color.empty() ? 1 : 0;
  return kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

}  // namespace mmgkit::app
