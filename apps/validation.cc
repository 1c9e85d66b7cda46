#include "mmgkit/app/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "format.h"
#include "mmgkit/app/svg_plot.h"
#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit::app {
namespace {

constexpr double kDegree = kPi / 180;
using format::Fixed;
using format::Opt;

struct Row {
  std::string key, name, unit;
  std::optional<double> value;
};

// Fills the measured or predicted side of out[i] from rows[i] (the rows are in the same order
// on both passes).
enum class Side { kMeasured, kPredicted, kReplayed };

std::optional<double>& Of(IndexPair& p, Side side) {
  return side == Side::kMeasured ? p.measured : side == Side::kPredicted ? p.predicted : p.replayed;
}

void Fill(const std::vector<Row>& rows, Side side, std::vector<IndexPair>& out) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (out.size() <= i) {
      IndexPair p;
      p.key = rows[i].key;
      p.name = rows[i].name;
      p.unit = rows[i].unit;
      out.push_back(p);
    }
    Of(out[i], side) = rows[i].value;
  }
}

void AddTurning(const TimeHistory& h, double L, Side side, std::vector<IndexPair>& out) {
  const TurningIndices t = AnalyzeTurning(h, L);
  const auto in_L = [L](const std::optional<double>& v) -> std::optional<double> {
    if (!v) return std::nullopt;
    return *v / L;
  };
  Fill({{"advance_L", "advance", "L", in_L(t.advance)},
        {"transfer_L", "transfer", "L", in_L(t.transfer)},
        {"tactical_diameter_L", "tactical diameter", "L", in_L(t.tactical_diameter)},
        {"time_to_90_s", "time to 90 deg", "s", t.time_to_90},
        {"time_to_180_s", "time to 180 deg", "s", t.time_to_180},
        {"steady_diameter_L", "steady turning diameter", "L", in_L(t.steady_diameter)},
        {"steady_speed_ratio", "steady speed U/U0", "", t.steady_speed_ratio}},
       side, out);
}

void AddZigZag(const TimeHistory& h, Side side, double check, std::vector<IndexPair>& out) {
  const ZigZagIndices z = AnalyzeZigZag(h, check);
  std::vector<Row> rows;
  // As many overshoots as the measured run has (the prediction is compared with those).
  const std::size_t count =
      side == Side::kMeasured
          ? z.overshoots.size()
          : static_cast<std::size_t>(std::count_if(out.begin(), out.end(), [](const auto& p) {
              return p.key.rfind("overshoot_", 0) == 0;
            }));
  for (std::size_t i = 0; i < count; ++i) {
    const std::string k = std::to_string(i + 1);
    const char* nth = i == 0 ? "1st" : i == 1 ? "2nd" : i == 2 ? "3rd" : nullptr;
    rows.push_back({"overshoot_" + k + "_deg", (nth ? std::string(nth) : k + "th") + " overshoot",
                    "deg",
                    i < z.overshoots.size() ? std::optional<double>(z.overshoots[i] / kDegree)
                                            : std::nullopt});
  }
  rows.push_back({"time_to_first_check_s", "time to 1st check", "s", z.time_to_first_check});
  rows.push_back({"period_s", "period (1st to 3rd reversal)", "s", z.period});
  Fill(rows, side, out);
}

// Drift angle beta = atan2(-v, u) [deg], NaN near rest where it means nothing.
double DriftDeg(const Sample& a, double floor) {
  return std::hypot(a.u, a.v) > floor ? std::atan2(-a.v, a.u) / kDegree : std::nan("");
}

// Several plots in one SVG document, `columns` wide, each w x h pixels.
std::string Compose(const std::vector<std::string>& panels, int columns, int w, int h,
                    const std::string& title) {
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const int top = 34;
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
     << "width=\"" << columns * w << "\" height=\"" << top + rows * h << "\" viewBox=\"0 0 "
     << columns * w << " " << top + rows * h << "\">\n<rect width=\"100%\" height=\"100%\" "
     << "fill=\"white\"/>\n<text x=\"" << columns * w / 2 << "\" y=\"22\" text-anchor=\"middle\" "
     << "font-family=\"sans-serif\" font-size=\"17\" font-weight=\"bold\">" << EscapeXml(title)
     << "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    std::string p = panels[i];
    if (p.rfind("<?xml", 0) == 0) p = p.substr(p.find("?>") + 2);
    os << "<g transform=\"translate(" << (i % columns) * w << "," << top + (i / columns) * h
       << ")\">" << p << "</g>\n";
  }
  os << "</svg>\n";
  return os.str();
}

// The rudder's plateaus: runs of samples within 2 deg of the run's first angle.
struct Plateau {
  std::size_t first = 0, last = 0;
  double angle = 0, duration = 0;
};
std::vector<Plateau> Plateaus(const std::vector<Sample>& s) {
  std::vector<Plateau> out;
  for (std::size_t i = 0; i < s.size();) {
    std::size_t j = i;
    double sum = 0;
    while (j < s.size() && std::abs(s[j].delta - s[i].delta) <= 2 * kDegree) sum += s[j++].delta;
    out.push_back({i, j - 1, sum / (j - i), s[j - 1].t - s[i].t});
    i = j;
  }
  return out;
}

// The order's angle: the one the rudder is held at longest (at least 3 deg), signed; 0 if none.
double OrderAngle(const std::vector<Sample>& s) {
  double angle = 0, longest = -1;
  for (const Plateau& q : Plateaus(s))
    if (std::abs(q.angle) >= 3 * kDegree && q.duration > longest) {
      longest = q.duration;
      angle = q.angle;
    }
  return angle;
}

// The manoeuvre the log records, steered by the model itself from the measured execute: the
// speed, revolutions and heading there, the first rudder angle and side, a zig-zag's check
// angle and as many reversals as the log has; revolutions held (as the log's shaft, mostly).
// Moved into the log's time and frame. Empty, with a note, when the log has no execute.
TimeHistory OwnManoeuvre(const Ship<double>& ship, const TimeHistory& log, bool zigzag,
                         Comparison& c) {
  std::vector<std::string>& notes = c.notes;
  TimeHistory out;
  try {
    const Execute e = FindExecute(log);
    const std::vector<Sample>& s = log.samples;
    const Sample* at = &s.front();
    for (const Sample& a : s)
      if (a.t <= e.time) at = &a;
    Ship<double> held = ship;
    held.engine.reset();
    const MmgModel<double> model(held);
    Approach a;
    a.speed = e.speed;
    a.n = at->n;
    a.heading = e.heading;
    // Step and divergence limit from the log's highest speed: a model executing from rest (the
    // pond's zig-zags start at 0.01 m/s) would otherwise step by 0.2 L/U = 60 s.
    const double top = std::max(e.speed, TopSpeed(log));
    Integration step;
    step.dt = DefaultTimeStep(model, top);
    step.speed_limit = 5 * top;
    const double rest = s.back().t - e.time;
    // The order's angle: the one held longest (a helmsman may reach it in steps, whose first
    // plateau is the execute's).
    const double rudder = std::abs(OrderAngle(s));
    if (zigzag) {
      const ZigZagIndices z = AnalyzeZigZag(log);
      c.check = z.check;
      ZigZag order;
      order.rudder = rudder;
      order.check = z.check;
      order.first_side = e.side;
      order.reversals = std::max(2, static_cast<int>(z.reversal_times.size()));
      step.max_time = std::max(2 * rest, 50 * ship.particulars.L_pp / e.speed);
      c.own = ZigZagManoeuvre(order);
      out = SimulateZigZag(model, a, order, step);
    } else {
      TurningCircle order;
      order.rudder = rudder;
      order.side = e.side;
      order.heading_change = 4 * kPi;
      order.duration = rest;
      c.own = TurnManoeuvre(order);
      out = SimulateTurningCircle(model, a, order, step);
    }
    c.own_speed = a.speed;
    c.own_revolutions = a.n;
    c.own_dt = step.dt;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the model's own manoeuvre: %.1f deg rudder to %s first, from %.3g m/s at %.4g "
                  "rps, from t = %.1f s",
                  rudder / kDegree, e.side > 0 ? "starboard" : "port", a.speed, a.n, e.time);
    notes.push_back(buf);
    for (Sample& p : out.samples) {
      p.t += e.time;
      p.x += e.x;
      p.y += e.y;
      p.track += e.track;
    }
  } catch (const std::exception& ex) {
    notes.push_back(std::string("the model's own manoeuvre was not simulated: ") + ex.what());
    out.samples.clear();
    c.own.reset();
  }
  return out;
}

// Where the manoeuvre of a log begins. The order is the angle the rudder is held at longest (at
// least 3 deg); the manoeuvre's first order is the first plateau at that angle, or for a zig-zag
// (plateaus at + and - that angle, alternating) the first at either; it begins where the rudder
// began to move to it from amidships, its own side or a small neutral angle on the other (a ramp,
// flat parts included). Rudder moved before (a helmsman's corrections, up to 30 deg in the pond,
// while a free-running model gathers way) is the approach. Returns the first sample to keep (0:
// the log starts with the manoeuvre).
std::size_t ManoeuvreStart(const std::vector<Sample>& s) {
  const std::vector<Plateau> p = Plateaus(s);
  const Plateau* held = nullptr;
  for (const Plateau& q : p)
    if (std::abs(q.angle) >= 3 * kDegree && (!held || q.duration > held->duration)) held = &q;
  if (!held) return 0;
  const double order = std::abs(held->angle);
  const auto at_order = [&](const Plateau& q) {
    return std::abs(std::abs(q.angle) - order) <= 2 * kDegree;
  };
  // A zig-zag: plateaus at the order's angle that change side at least twice.
  int changes = 0;
  const Plateau* previous = nullptr;
  const Plateau* first = nullptr;
  for (const Plateau& q : p) {
    if (!at_order(q)) continue;
    if (!first) first = &q;
    if (previous && (previous->angle > 0) != (q.angle > 0)) ++changes;
    previous = &q;
  }
  std::size_t big = held->first;
  if (changes >= 2) {
    big = first->first;
  } else {
    for (const Plateau& q : p)
      if (std::abs(q.angle - held->angle) <= 2 * kDegree) {
        big = q.first;
        break;
      }
  }
  const double way = s[big].delta > 0 ? 1 : -1;
  std::size_t start = big;
  while (start > 0 && way * (s[start].delta - s[start - 1].delta) >= 0 &&
         (way * s[start - 1].delta >= 0 || std::abs(s[start - 1].delta) <= 0.1 * order))
    --start;
  // A step onto the order within one sample: keep the sample before it (on the other side),
  // so that the execute has a rudder to move from.
  if (start > 0 && way * s[start].delta > 0.5 * order) --start;
  // Keep it only if the rudder moved before (else the log's own start is the approach).
  for (std::size_t i = 0; i < start; ++i)
    if (std::abs(s[i].delta - s.front().delta) > 0.5 * kDegree) return start;
  return 0;
}

}  // namespace

double StandardManoeuvreShare(const TimeHistory& log, bool zigzag) {
  const Execute e = FindExecute(log);
  const std::vector<Sample>& s = log.samples;
  const double order = std::abs(OrderAngle(s));
  const auto off = [&](const Sample& a) {
    return zigzag ? std::abs(std::abs(a.delta) - order) : std::abs(a.delta - e.side * order);
  };
  // To the last time at the order: a pull-out or the end of a run comes after.
  double end = e.time;
  for (const Sample& a : s)
    if (off(a) <= 2 * kDegree) end = a.t;
  double at = 0, total = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i].t <= e.time || s[i].t > end) continue;
    const double dt = s[i].t - s[i - 1].t;
    total += dt;
    if (off(s[i]) <= 2 * kDegree) at += dt;
  }
  // A manoeuvre is most of the log after its execute: a single plateau among many random orders
  // is not one (MARIN's turns with their pull-outs: 0.77 of the time after the execute).
  if (end - e.time < 0.5 * (s.back().t - e.time)) return 0;
  return total > 0 ? at / total : 0;
}

std::string NotStandardManoeuvre(const TimeHistory& log, bool zigzag) {
  const double share = StandardManoeuvreShare(log, zigzag);
  // A turn holds its rudder (the share is the time after the execute less the ramp); a zig-zag
  // also spends its reversals in transit (MARIN's 10/10: 0.86; the pond's: 0.7-0.9).
  if (share >= (zigzag ? 0.6 : 0.8)) return "";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "not a standard %s: the rudder is at the order's angle only %.0f %% of the time "
                "after the execute",
                zigzag ? "zig-zag" : "turn", 100 * share);
  return buf;
}

Comparison CompareLog(const Ship<double>& ship, const std::string& ship_name,
                      const std::string& ship_path, TimeHistory log, const std::string& log_path,
                      const Environment& environment, const ReplayOptions& options,
                      Analysis analysis) {
  Comparison c;
  c.ship = ship_name;
  c.ship_path = ship_path;
  c.L = ship.particulars.L_pp;
  c.log_path = log_path;
  c.id = log.name;
  const std::size_t start = log.samples.empty() ? 0 : ManoeuvreStart(log.samples);
  if (start > 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "compared from t = %.1f s, where the rudder began to move to the manoeuvre's "
                  "first order (the angle held longest); the %.0f s before (the approach, with "
                  "rudder corrections) are left out",
                  log.samples[start].t, log.samples[start].t - log.samples.front().t);
    c.notes.push_back(buf);
    log.samples.erase(log.samples.begin(), log.samples.begin() + start);
  }
  c.measured = std::move(log);
  c.replay = ReplayLog(ship, c.measured, environment, options);
  c.errors = CompareHistories(c.measured, c.replay.simulated, c.L);
  if (!c.replay.complete) c.notes.push_back(c.replay.stopped);
  if (!c.measured.wind_time.empty() && !c.replay.used_wind)
    c.notes.push_back(options.measured_wind
                          ? "the log has a measured wind but the ship file has no wind data: "
                            "replayed in still air"
                          : "the log's measured wind was not applied (--no-wind)");
  if (c.replay.used_wind) c.notes.push_back("replayed in the log's measured true wind");
  if (options.rudder_offset != 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "rudder offset %.3f deg subtracted from the measured rudder",
                  options.rudder_offset / kDegree);
    c.notes.push_back(buf);
  }
  c.analysed = analysis != Analysis::kNone;
  c.zigzag = analysis == Analysis::kZigZag;
  if (analysis == Analysis::kAuto) {
    try {
      c.zigzag = LooksLikeZigZag(c.measured);
      const std::string reason = NotStandardManoeuvre(c.measured, c.zigzag);
      if (!reason.empty()) {
        c.analysed = false;
        c.notes.push_back(reason +
                          "; replay errors only (--type turn or zigzag to analyse it all the "
                          "same)");
      }
    } catch (const std::exception& e) {
      c.analysed = false;
      c.notes.push_back(std::string("no execute: ") + e.what() + "; replay errors only");
    }
  }
  // The measured run over the span the replay covered.
  TimeHistory measured_span = c.measured;
  measured_span.samples.resize(c.replay.simulated.samples.size());
  if (!c.analysed) return c;
  c.manoeuvre = OwnManoeuvre(ship, c.measured, c.zigzag, c);
  const char* what = c.zigzag ? "a zig-zag" : "a turn";
  // The measured run first: it decides which indices there are.
  for (const auto& [side, h, label] : {std::tuple{Side::kMeasured, &measured_span, "measured run"},
                                       {Side::kPredicted, &c.manoeuvre, "model's own manoeuvre"},
                                       {Side::kReplayed, &c.replay.simulated, "replay"}}) {
    if (h->samples.empty()) continue;
    try {
      // Every analysis at the measured run's check angle (the measured one first sets it).
      if (c.zigzag)
        AddZigZag(*h, side, c.check.value_or(0), c.indices);
      else
        AddTurning(*h, c.L, side, c.indices);
    } catch (const std::exception& e) {
      c.notes.push_back(std::string(label) + " not analysed as " + what + ": " + e.what());
    }
  }
  return c;
}

void AddPredictionUncertainty(Comparison& c, const Ship<double>& ship,
                              const CoefficientCovariance& coefficients) {
  if (!c.own) return;
  Ship<double> held = ship;
  held.engine.reset();
  UncertaintyOptions o;
  o.speed = c.own_speed;
  o.revolutions = c.own_revolutions;
  o.samples = 0;
  try {
    const UncertaintyResult r = PredictionUncertainty(held, coefficients, *c.own, o);
    // simulate/uncertainty.h's names (SI) -> this table's keys (L, deg, s).
    const std::pair<const char*, const char*> keys[] = {
        {"advance", "advance_L"},
        {"transfer", "transfer_L"},
        {"tactical_diameter", "tactical_diameter_L"},
        {"steady_diameter", "steady_diameter_L"},
        {"time_to_90", "time_to_90_s"},
        {"time_to_180", "time_to_180_s"},
        {"first_overshoot", "overshoot_1_deg"},
        {"second_overshoot", "overshoot_2_deg"},
        {"overshoot_3", "overshoot_3_deg"},
        {"overshoot_4", "overshoot_4_deg"},
        {"time_to_first_check", "time_to_first_check_s"},
        {"period", "period_s"}};
    for (const auto& [name, key] : keys) {
      const IndexUncertainty* u = r.Find(name);
      if (!u || !u->linear_std) continue;
      for (IndexPair& i : c.indices)
        if (i.key == key)
          i.predicted_sd = *u->linear_std * (i.unit == "L"     ? 1 / c.L
                                             : i.unit == "deg" ? 1 / kDegree
                                                               : 1);
    }
    for (const std::string& w : r.warnings) c.notes.push_back("uncertainty: " + w);
  } catch (const std::exception& e) {
    c.notes.push_back(std::string("the prediction's uncertainty was not computed: ") + e.what());
  }
}

std::string ComparisonSvg(const Comparison& c) {
  const std::vector<Sample>& m = c.measured.samples;
  const std::vector<Sample>& p = c.replay.simulated.samples;
  double mean_speed = 0;
  for (const Sample& a : m) mean_speed += std::hypot(a.u, a.v) / m.size();
  const auto series = [](const std::vector<Sample>& s, const std::string& label, bool dashed,
                         const std::string& color, auto f) {
    Series out;
    out.label = label;
    out.dashed = dashed;
    out.color = color;
    for (const Sample& a : s) {
      out.x.push_back(a.t);
      out.y.push_back(f(a));
    }
    return out;
  };
  const std::vector<Sample>& q = c.manoeuvre.samples;
  const std::string measured_color = "#222222", predicted_color = "#1f77b4",
                    replay_color = "#d62728";
  std::vector<std::string> panels;
  {
    Plot plot;
    plot.title = "trajectory of midship";
    plot.x_label = "y / L (east)";
    plot.y_label = "x / L (north)";
    plot.equal_aspect = true;
    plot.legend_below = true;
    for (const auto& [s, label, color] :
         {std::tuple{&m, "measured", measured_color},
          {&q, "model's own manoeuvre from the execute", predicted_color},
          {&p, "replay of the measured inputs", replay_color}}) {
      if (s->empty()) continue;
      Series t;
      t.label = label;
      t.color = color;
      t.dashed = s != &m;
      for (const Sample& a : *s) {
        t.x.push_back((a.y - m.front().y) / c.L);
        t.y.push_back((a.x - m.front().x) / c.L);
      }
      plot.series.push_back(std::move(t));
    }
    panels.push_back(RenderSvg(plot, 560, 400));
  }
  struct Channel {
    const char* title;
    const char* axis;
    double (*f)(const Sample&, double);
    bool input;  // the replay's input: drawn once
  };
  const Channel channels[] = {
      {"heading", "heading [deg]", [](const Sample& a, double) { return a.psi / kDegree; }, false},
      {"rate of turn", "r [deg/s]", [](const Sample& a, double) { return a.r / kDegree; }, false},
      {"speed", "U [m/s]", [](const Sample& a, double) { return std::hypot(a.u, a.v); }, false},
      {"drift angle at midship", "beta [deg]",
       [](const Sample& a, double f) { return DriftDeg(a, f); }, false},
      {"rudder angle (the replay's input)", "delta [deg]",
       [](const Sample& a, double) { return a.delta / kDegree; }, true},
      {"propeller revolutions (the replay's input)", "n [rpm]",
       [](const Sample& a, double) { return a.n * 60; }, true}};
  for (const Channel& ch : channels) {
    Plot plot;
    plot.title = ch.title;
    plot.x_label = "time [s]";
    plot.y_label = ch.axis;
    plot.legend_below = true;
    const double floor = 0.1 * mean_speed;
    plot.series.push_back(series(m, "measured", false, measured_color,
                                 [&](const Sample& a) { return ch.f(a, floor); }));
    if (!q.empty())
      plot.series.push_back(series(q, "model's own manoeuvre", true, predicted_color,
                                   [&](const Sample& a) { return ch.f(a, floor); }));
    if (!ch.input)
      plot.series.push_back(
          series(p, "replay", true, replay_color, [&](const Sample& a) { return ch.f(a, floor); }));
    panels.push_back(RenderSvg(plot, 560, 400));
  }
  return Compose(panels, 2, 560, 400, c.ship + " against " + c.id);
}

std::string ComparisonCsv(const Comparison& c) {
  std::ostringstream os;
  os << "t_s,x_m,y_m,psi_deg,r_deg_s,u_m_s,v_m_s,x_pred_m,y_pred_m,psi_pred_deg,r_pred_deg_s,"
        "u_pred_m_s,v_pred_m_s,delta_deg,n_rps\n";
  const std::vector<Sample>& m = c.measured.samples;
  const std::vector<Sample>& p = c.replay.simulated.samples;
  char buf[512];
  for (std::size_t i = 0; i < m.size(); ++i) {
    const bool have = i < p.size();
    const double nan = std::nan("");
    const Sample& a = m[i];
    std::snprintf(buf, sizeof buf,
                  "%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                  a.t, a.x, a.y, a.psi / kDegree, a.r / kDegree, a.u, a.v, have ? p[i].x : nan,
                  have ? p[i].y : nan, have ? p[i].psi / kDegree : nan,
                  have ? p[i].r / kDegree : nan, have ? p[i].u : nan, have ? p[i].v : nan,
                  a.delta / kDegree, a.n);
    os << buf;
  }
  return os.str();
}

nlohmann::json ComparisonJson(const Comparison& c) {
  nlohmann::json j;
  j["log"] = c.log_path;
  j["ship"] = c.ship;
  j["ship_file"] = c.ship_path;
  j["type"] = !c.analysed ? "none" : c.zigzag ? "zigzag" : "turn";
  j["complete"] = c.replay.complete;
  j["measured_wind_applied"] = c.replay.used_wind;
  nlohmann::json idx = nlohmann::json::array();
  for (const IndexPair& i : c.indices)
    idx.push_back({{"key", i.key},
                   {"name", i.name},
                   {"unit", i.unit},
                   {"measured", Opt(i.measured)},
                   {"predicted", Opt(i.predicted)},
                   {"difference", Opt(i.difference())},
                   {"replayed", Opt(i.replayed)},
                   {"predicted_sd", Opt(i.predicted_sd)}});
  j["indices"] = idx;
  const ReplayErrors& e = c.errors;
  const auto finite = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  j["errors"] = {{"compared_s", e.duration},
                 {"rms_heading_deg", e.rms_heading / kDegree},
                 {"max_heading_deg", e.max_heading / kDegree},
                 {"rms_yaw_rate_deg_s", e.rms_yaw_rate / kDegree},
                 {"rms_speed_m_s", e.rms_speed},
                 {"rms_drift_deg", finite(e.rms_drift / kDegree)},
                 {"rms_position_L", e.rms_position / c.L},
                 {"position_at_1L_L", finite(e.position_at_L[0] / c.L)},
                 {"position_at_2L_L", finite(e.position_at_L[1] / c.L)},
                 {"position_at_5L_L", finite(e.position_at_L[2] / c.L)}};
  j["notes"] = c.notes;
  return j;
}

std::string ComparisonText(const Comparison& c) {
  std::ostringstream os;
  os << c.id << " ("
     << (!c.analysed ? "replay only"
         : c.zigzag  ? "zig-zag"
                     : "turn")
     << "), " << c.ship << ":\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-30s %10s %14s %10s %10s\n", "index", "measured", "predicted",
                "difference", "replayed");
  os << buf;
  for (const IndexPair& i : c.indices) {
    const int dec = i.decimals();
    const std::string name = i.name + (i.unit.empty() ? "" : " [" + i.unit + "]");
    std::string pred = Fixed(i.predicted, 1, dec);
    if (i.predicted_sd) pred += " +- " + Fixed(i.predicted_sd, 1, dec);
    std::snprintf(buf, sizeof buf, "  %-30s %10s %14s %10s %10s\n", name.c_str(),
                  Fixed(i.measured, 1, dec).c_str(), pred.c_str(),
                  Fixed(i.difference(), 1, dec).c_str(), Fixed(i.replayed, 1, dec).c_str());
    os << buf;
  }
  os << "  predicted: the model steering the manoeuvre itself from the measured execute; "
        "replayed: the log's own rudder and revolutions\n";
  const ReplayErrors& e = c.errors;
  const auto at = [&](int k) {
    return std::isfinite(e.position_at_L[k]) ? Fixed(e.position_at_L[k], 1 / c.L, 2) : "-";
  };
  std::snprintf(
      buf, sizeof buf,
      "  replay over %.0f s: heading error RMS %.2f deg (largest %.2f), rate of turn RMS %.3f "
      "deg/s, speed RMS %.3f m/s, drift RMS %s deg\n  position error %s / %s / %s L "
      "after 1 / 2 / 5 L of track (RMS %.2f L)\n",
      e.duration, e.rms_heading / kDegree, e.max_heading / kDegree, e.rms_yaw_rate / kDegree,
      e.rms_speed, std::isfinite(e.rms_drift) ? Fixed(e.rms_drift, 1 / kDegree, 2).c_str() : "-",
      at(0).c_str(), at(1).c_str(), at(2).c_str(), e.rms_position / c.L);
  os << buf;
  for (const std::string& n : c.notes) os << "  note: " << n << "\n";
  return os.str();
}

std::string ScatterSvg(const std::vector<Comparison>& runs, const std::vector<std::string>& keys,
                       const std::string& title, double band, bool relative) {
  Plot plot;
  plot.title = title;
  plot.legend_below = true;
  double lo = 1e300, hi = -1e300;
  std::string unit;
  int k = 0, points = 0;
  // First the extent, for the size of the crosses.
  for (const Comparison& c : runs)
    for (const IndexPair& i : c.indices)
      if (std::find(keys.begin(), keys.end(), i.key) != keys.end() && i.measured && i.predicted) {
        lo = std::min({lo, *i.measured, *i.predicted - i.predicted_sd.value_or(0)});
        hi = std::max({hi, *i.measured, *i.predicted + i.predicted_sd.value_or(0)});
        ++points;
      }
  if (points == 0) return "";
  const double arm = 0.012 * std::max(hi - lo, 1e-9);
  for (const std::string& key : keys) {
    // One colour and one legend entry per index: a cross per run (one series, broken by NaN),
    // its error bar of +-1 sd, and the run's number (the report's # column) beside it.
    Series crosses;
    crosses.color = k == 0 ? "#1f77b4" : k == 1 ? "#ff7f0e" : "#2ca02c";
    const double nan = std::nan("");
    int number = 0;
    for (const Comparison& c : runs) {
      ++number;
      for (const IndexPair& i : c.indices) {
        if (i.key != key || !i.measured || !i.predicted) continue;
        unit = i.unit;
        crosses.label = i.name + (i.predicted_sd ? " (+-1 sd bars)" : "");
        const double x = *i.measured, y = *i.predicted;
        crosses.x.insert(crosses.x.end(), {x - arm, x + arm, nan, x, x, nan});
        crosses.y.insert(crosses.y.end(), {y, y, nan, y - arm, y + arm, nan});
        if (i.predicted_sd) {
          crosses.x.insert(crosses.x.end(), {x - 0.4 * arm, x + 0.4 * arm, nan, x, x, nan,
                                             x - 0.4 * arm, x + 0.4 * arm, nan});
          const double a = y - *i.predicted_sd, b = y + *i.predicted_sd;
          crosses.y.insert(crosses.y.end(), {a, a, nan, a, b, nan, b, b, nan});
        }
        Marker m;
        m.x = x;
        m.y = y;
        m.label = std::to_string(number);
        plot.markers.push_back(m);
      }
    }
    if (!crosses.x.empty()) plot.series.push_back(std::move(crosses));
    ++k;
  }
  if (!(hi >= lo)) {
    lo = 0;
    hi = 1;
  }
  const double pad = 0.1 * (hi - lo) + 1e-9;
  lo -= pad;
  hi += pad;
  Series one;
  one.label = "predicted = measured";
  one.color = "#444";
  one.x = {lo, hi};
  one.y = {lo, hi};
  plot.series.push_back(one);
  for (const int s : {-1, +1}) {
    Series b;
    char buf[64];
    std::snprintf(buf, sizeof buf, relative ? "+-%g %%" : "+-%g", relative ? band * 100 : band);
    b.label = s > 0 ? std::string(buf) + (relative ? "" : " " + unit) : "";
    b.color = "#888";
    b.dashed = true;
    b.x = {lo, hi};
    b.y = relative ? std::vector<double>{lo * (1 + s * band), hi * (1 + s * band)}
                   : std::vector<double>{lo + s * band, hi + s * band};
    plot.series.push_back(b);
  }
  plot.x_label = "measured" + (unit.empty() ? "" : " [" + unit + "]");
  plot.y_label = "predicted" + (unit.empty() ? "" : " [" + unit + "]");
  plot.equal_aspect = true;
  return RenderSvg(plot, 560, 560);
}

std::string ValidationHtml(const std::vector<Comparison>& runs,
                           const std::vector<std::pair<std::string, std::string>>& scatters,
                           const std::string& title) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
     << EscapeXml(title) << "</title>\n<style>\n"
     << "body{font-family:sans-serif;max-width:1160px;margin:2em auto;color:#222}\n"
     << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
        "text-align:right}th{background:#eee}td:first-child,td:nth-child(2){text-align:left}\n"
     << "figure{display:inline-block;margin:0.5em}img{max-width:100%}</style></head><body>\n"
     << "<h1>" << EscapeXml(title)
     << "</h1>\n<p>Each measured log is replayed through the model "
        "from its first sample, with the measured rudder angle, propeller revolutions and (where "
        "the log has it and the ship file has wind data) the measured true wind as inputs "
        "(<i>replayed</i>; its time-series errors below). <i>Predicted</i> is the model steering "
        "the same manoeuvre itself from the measured execute (speed, revolutions, rudder angle, "
        "check angle), as a prediction for a new ship is made; the scatter plots show it. "
        "Lengths in ship lengths L, angles in degrees. Differences are predicted minus "
        "measured.</p>\n";
  os << "<h2>Indices</h2>\n<table><tr><th>#</th><th>run</th><th>ship</th><th>index</"
        "th><th>measured</th>"
        "<th>predicted</th><th>difference</th><th>replayed</th></tr>\n";
  for (std::size_t n = 0; n < runs.size(); ++n) {
    const Comparison& c = runs[n];
    if (c.indices.empty())
      os << "<tr><td>" << n + 1 << "</td><td>" << EscapeXml(c.id) << "</td><td>"
         << EscapeXml(c.ship) << "</td><td colspan=\"5\">no indices: see the notes</td></tr>\n";
    for (const IndexPair& i : c.indices) {
      const int dec = i.decimals();
      std::string pred = Fixed(i.predicted, 1, dec);
      if (i.predicted_sd) pred += " &plusmn; " + Fixed(i.predicted_sd, 1, dec);
      os << "<tr><td>" << n + 1 << "</td><td>" << EscapeXml(c.id) << "</td><td>"
         << EscapeXml(c.ship) << "</td><td>"
         << EscapeXml(i.name + (i.unit.empty() ? "" : " [" + i.unit + "]")) << "</td><td>"
         << Fixed(i.measured, 1, dec) << "</td><td>" << pred << "</td><td>"
         << Fixed(i.difference(), 1, dec) << "</td><td>" << Fixed(i.replayed, 1, dec)
         << "</td></tr>\n";
    }
  }
  os << "</table>\n<p>&plusmn;: one standard deviation of the prediction, linearised through "
        "the model from the coefficients' covariance (the ship file's uncertainty section and "
        "any --uncertain coefficients at their stated relative standard deviation; "
        "docs/uncertainty.md).</p>\n<h2>Time-series errors</h2>\n<table><tr><th>#</th><th>run</th>"
        "<th>ship</th>"
        "<th>compared [s]</th><th>heading RMS [deg]</th><th>heading max [deg]</th><th>r RMS "
        "[deg/s]</th><th>U RMS [m/s]</th><th>drift RMS [deg]</th><th>position at 1 / 2 / 5 L "
        "[L]</th></tr>\n";
  for (std::size_t n = 0; n < runs.size(); ++n) {
    const Comparison& c = runs[n];
    const ReplayErrors& e = c.errors;
    std::string at;
    for (int k = 0; k < 3; ++k)
      at += (k ? " / " : "") +
            (std::isfinite(e.position_at_L[k]) ? Fixed(e.position_at_L[k], 1 / c.L, 2) : "-");
    os << "<tr><td>" << n + 1 << "</td><td>" << EscapeXml(c.id)
       << (c.replay.complete ? "" : " (replay diverged)") << "</td><td>" << EscapeXml(c.ship)
       << "</td><td>" << Fixed(e.duration, 1, 0) << "</td><td>"
       << Fixed(e.rms_heading, 1 / kDegree, 2) << "</td><td>"
       << Fixed(e.max_heading, 1 / kDegree, 2) << "</td><td>"
       << Fixed(e.rms_yaw_rate, 1 / kDegree, 3) << "</td><td>" << Fixed(e.rms_speed, 1, 3)
       << "</td><td>"
       << (std::isfinite(e.rms_drift) ? Fixed(e.rms_drift, 1 / kDegree, 2) : std::string("-"))
       << "</td><td>" << at << "</td></tr>\n";
  }
  os << "</table>\n";
  for (const Comparison& c : runs)
    for (const std::string& n : c.notes)
      os << "<p><b>" << EscapeXml(c.id) << ":</b> " << EscapeXml(n) << "</p>\n";
  if (!scatters.empty()) {
    os << "<h2>Predicted against measured</h2>\n";
    for (const auto& [file, caption] : scatters)
      os << "<figure><img src=\"" << EscapeXml(file) << "\" alt=\"" << EscapeXml(caption)
         << "\"><figcaption>" << EscapeXml(caption) << "</figcaption></figure>\n";
  }
  os << "<h2>Runs</h2>\n";
  for (const Comparison& c : runs)
    os << "<figure><img src=\"" << EscapeXml(c.id) << ".compare.svg\" alt=\"" << EscapeXml(c.id)
       << "\"><figcaption>" << EscapeXml(c.ship + " against " + c.log_path)
       << ": measured (black), the model's own manoeuvre (blue, dashed) and the replay of the "
          "measured inputs (red, dashed)</figcaption></figure>\n";
  os << "</body></html>\n";
  return os.str();
}

}  // namespace mmgkit::app
