// The wheelhouse poster (IMO A.601(15), appendix 2): the simulations that fill PosterData and
// the one Cairo drawing that both the PDF and the SVG surface receive (docs/poster.md).
#include "poster.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mmgkit/app/output.h"
#include "mmgkit/estimators/shallow_water.h"
#include "mmgkit/simulate/bank_force.h"
#include "mmgkit/simulate/equilibrium.h"
#include "mmgkit/simulate/self_propulsion.h"

namespace mmgkit::app::cli {
namespace {

constexpr double kCable = 185.2;  // one cable = 0.1 nautical mile [m]

// ---------------------------------------------------------------------------------------------
// The simulations.

// Steady straight running at revolutions n (equilibrium.h), from the guess u0.
std::optional<double> SteadySpeed(const MmgModel<double>& m, double n, double u0,
                                  std::string* why) {
  const SteadyStraight st = SolveSteadyStraight(m, n, 0, u0);
  if (!st.found) {
    if (why) *why = st.why;
    return std::nullopt;
  }
  return st.u;
}

Integration StepFor(const MmgModel<double>& m, double speed) {
  Integration i;
  i.dt = DefaultTimeStep(m, speed);
  return i;
}

// The samples of a turn up to 360 deg of heading change (the drawn circle).
std::vector<Sample> FirstCircle(const TimeHistory& th) {
  std::vector<Sample> out;
  if (th.samples.empty()) return out;
  const double psi0 = th.samples.front().psi;
  for (const Sample& a : th.samples) {
    out.push_back(a);
    if (std::abs(a.psi - psi0) >= 2 * kPi) break;
  }
  return out;
}

PosterTurnSet TurnSet(const std::string& title, const MmgModel<double>& m, double depth,
                      const PosterApproach& a, const Approach& approach, const Integration& in,
                      double rudder) {
  PosterTurnSet set;
  set.title = title;
  set.depth = depth;
  set.approach = a;
  set.rudder = rudder;
  const double L = m.ship().particulars.L_pp;
  for (int i = 0; i < 2; ++i) {
    TurningCircle turn;  // as `mmgkit turn`: 720 deg of heading change, no pull-out
    turn.rudder = rudder;
    turn.side = i == 0 ? -1 : +1;
    try {
      const TimeHistory th = SimulateTurningCircle(m, approach, turn, in);
      set.turn[i] = AnalyzeTurning(th, L);
      set.track[i] = FirstCircle(th);
    } catch (const SimulationError& e) {
      set.failure[i] = e.what();
    }
  }
  return set;
}

PosterStop Stop(const std::string& title, const MmgModel<double>& m, const PosterApproach& a,
                const Approach& approach, const Integration& in, double order_n, bool coasting) {
  PosterStop st;
  st.title = title;
  st.approach = a;
  st.order_n = order_n;
  st.coasting = coasting;
  EngineOrder e;
  e.n = order_n;
  if (coasting) {
    e.end = EngineOrder::End::kSpeedFraction;
    e.speed_fraction = 0.25;  // `mmgkit coast`'s default end
  }
  try {
    const TimeHistory th = SimulateEngineOrder(m, approach, e, in);
    // The analyses of `mmgkit stop` and `mmgkit coast` (manoeuvre_commands.cc).
    if (coasting)
      st.coast = AnalyzeCoasting(th, {0.5, 0.25}, {}, 0);
    else
      st.stopping = AnalyzeStopping(th, StoppingOptions{0});
    st.track = th.samples;
    st.end_time = th.samples.empty() ? 0 : th.samples.back().t;
  } catch (const SimulationError& e) {
    st.failure = e.what();
  }
  return st;
}

// Linear interpolation of a sample field at time t (held at the ends).
template <typename F>
double At(const std::vector<Sample>& s, double t, F field) {
  if (s.empty()) return NAN;
  if (t <= s.front().t) return field(s.front());
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].t >= t) {
      const double f = (t - s[k - 1].t) / (s[k].t - s[k - 1].t);
      return field(s[k - 1]) + f * (field(s[k]) - field(s[k - 1]));
    }
  return field(s.back());
}

// A thruster order at full thrust from steady running at `speed`, rudder amidships, the
// propeller at the self-propulsion revolutions of that speed (stopped at rest).
PosterThrusterRow ThrusterRun(const MmgModel<double>& m, const std::string& what,
                              const std::vector<double>& fractions, double speed, double rated_n) {
  Scenario sc;
  sc.name = what;
  sc.initial.u = speed;
  const double n = speed > 0 ? SelfPropulsionRevolutions(m, speed) : 0;
  sc.initial.n = n;
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    if (fractions[i] == 0) continue;
    ScenarioOrder o;
    o.kind = ScenarioOrder::Kind::kThruster;
    o.device = static_cast<int>(i);
    o.value = fractions[i];
    sc.orders.push_back(o);
  }
  sc.duration = 180;  // three minutes: the first minute is what a pilot reads
  const ScenarioRun run = SimulateScenario(m, sc, n, rated_n);
  const std::vector<Sample>& s = run.history.samples;
  PosterThrusterRow row;
  row.what = what;
  row.speed = speed;
  row.duration = s.empty() ? 0 : s.back().t;
  row.heading_change = At(s, 60, [](const Sample& a) { return a.psi; }) - s.front().psi;
  row.rate_of_turn = At(s, 60, [](const Sample& a) { return a.r; });
  row.rate_of_turn_end = s.back().r;
  return row;
}

}  // namespace

PosterData BuildPoster(const Setup& s) {
  const RunContext& c = s.context;
  const MmgModel<double>& deep = *s.model;
  const Ship<double>& ship = deep.ship();
  const Particulars& p = ship.particulars;
  if (std::isfinite(s.environment.depth))
    throw UsageError("poster: the runs are in deep and in shallow water of their own; no --depth");
  PosterData d;
  d.ship = c.ship;
  d.ship_path = c.ship_path;
  d.description = s.file.description;
  d.loading_condition = s.file.loading_condition;
  d.version = MMGKIT_VERSION;
  d.L = p.L_pp;
  d.B = p.B;
  d.d = p.d;
  d.displacement = p.displacement;
  d.rho = p.rho;
  d.scale = c.scale;
  d.propellers = ship.arrangement.propellers;
  d.rudders = ship.arrangement.rudders;
  d.D_P = p.D_P;
  d.A_R = p.A_R;
  d.rudder_max = p.rudder_max;
  d.rudder_rate = p.rudder_rate;
  d.shaft = c.shaft;
  d.sea_speed = c.approach_speed;
  d.sea_n = c.n;
  d.sea_n_source = c.n_source;
  d.rated_n = c.rated_n;
  d.dt = c.dt;
  // The telegraph's fractions are of the engine's rated revolutions; without an engine, of those
  // the approach implies at 85 % MCR on the propeller curve (n ~ P^(1/3)), as `mmgkit stop` and
  // the standard set take them (manoeuvre_commands.cc TelegraphRevolutions).
  const double rated = c.rated_n > 0 ? c.rated_n : c.n / std::cbrt(0.85);
  d.telegraph_rated_n = rated;
  d.telegraph_rated_source =
      c.rated_n > 0 ? "the engine's MCR revolutions"
                    : "no engine in the ship file: rated revolutions assumed from the sea-speed "
                      "revolutions at 85 % MCR (n_rated = n / 0.85^(1/3))";
  for (const LateralThruster& t : ship.thrusters) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %.0f kN bollard, %.1f m %s of midship", t.name.c_str(),
                  t.bollard_thrust / 1e3, std::abs(t.x), t.x >= 0 ? "fwd" : "aft");
    d.thrusters.push_back(buf);
  }

  // Shallow water as `--depth` builds it (cli.cc Prepare): the estimators' factor table.
  Environment shallow_env = s.environment;
  shallow_env.depth_factors = ShallowWaterTable(p);
  shallow_env.depth = kPosterShallowDepthRatio * p.d;
  d.shallow_depth = shallow_env.depth;
  const MmgModel<double> shallow(ship, shallow_env);

  // The speed table: the ahead orders, then the sea speed (the ship file's approach).
  const Telegraph ahead[] = {Telegraph::kFullAhead, Telegraph::kHalfAhead, Telegraph::kSlowAhead,
                             Telegraph::kDeadSlowAhead};
  auto fill = [&](PosterSpeedRow& row) {
    const double u0 = c.approach_speed * std::abs(row.n / c.n);  // speed ~ revolutions
    row.speed = SteadySpeed(deep, row.n, u0, &row.why);
    row.speed_shallow = SteadySpeed(shallow, row.n, row.speed.value_or(u0), nullptr);
    if (row.speed_shallow) {
      const Squat q = SquatAt(p.displacement, p.L_pp, p.B, p.d, shallow_env.depth,
                              *row.speed_shallow, BankDistances{});
      row.squat = q.max_squat;
      row.squat_Fnh = q.Fnh;
    }
  };
  for (Telegraph t : ahead) {
    PosterSpeedRow row;
    row.order = TelegraphName(t);
    row.fraction = ship.telegraph.Fraction(t);
    row.n = ship.telegraph.Order(t, rated);
    fill(row);
    d.speeds.push_back(row);
  }
  {
    PosterSpeedRow row;
    row.order = "sea speed";
    row.fraction = NAN;
    row.n = c.n;
    fill(row);
    d.speeds.push_back(row);
  }
  auto order_row = [&](const char* name) -> const PosterSpeedRow& {
    for (const PosterSpeedRow& r : d.speeds)
      if (r.order == name) return r;
    throw std::logic_error("poster: no speed row");
  };
  auto need = [&](const PosterSpeedRow& r, bool in_shallow) {
    const std::optional<double>& u = in_shallow ? r.speed_shallow : r.speed;
    if (!u || !(*u > 0))
      throw std::runtime_error("poster: no steady straight running at " + r.order + " (" +
                               std::to_string(r.n * 60) + " rpm)" +
                               (in_shallow ? " in the shallow water" : "") + ": " + r.why);
    return *u;
  };

  const double rudder = std::min(35 * kDeg, c.max_rudder);
  const PosterSpeedRow& slow = order_row("slow_ahead");
  const PosterSpeedRow& half = order_row("half_ahead");
  const PosterSpeedRow& sea = d.speeds.back();
  char title[160];
  // Full sea speed, deep water: the approach of every other command (`mmgkit turn SHIP`).
  const PosterApproach sea_a{"sea speed", c.approach_speed, c.n};
  std::snprintf(title, sizeof title, "Deep water, sea speed");
  d.turns.push_back(TurnSet(title, deep, INFINITY, sea_a, s.approach, s.integration, rudder));
  {
    const PosterApproach a{"slow ahead", need(slow, false), slow.n};
    d.turns.push_back(TurnSet("Deep water, slow ahead", deep, INFINITY, a, {a.speed, a.n, 0},
                              StepFor(deep, a.speed), rudder));
  }
  // Shallow water at the same orders: the steady speed the revolutions give in that depth.
  {
    const PosterApproach a{"sea speed", need(sea, true), sea.n};
    std::snprintf(title, sizeof title, "Shallow water h/d = %.1f, sea-speed rpm",
                  kPosterShallowDepthRatio);
    d.turns.push_back(TurnSet(title, shallow, shallow_env.depth, a, {a.speed, a.n, 0},
                              StepFor(shallow, a.speed), rudder));
  }
  {
    const PosterApproach a{"slow ahead", need(slow, true), slow.n};
    std::snprintf(title, sizeof title, "Shallow water h/d = %.1f, slow ahead",
                  kPosterShallowDepthRatio);
    d.turns.push_back(TurnSet(title, shallow, shallow_env.depth, a, {a.speed, a.n, 0},
                              StepFor(shallow, a.speed), rudder));
  }

  // Crash stop (full astern) and stop engine (coasting), from sea speed and from half ahead.
  const double astern = ship.telegraph.Order(Telegraph::kFullAstern, rated);
  const double stop = ship.telegraph.Order(Telegraph::kStop, rated);
  const PosterApproach half_a{"half ahead", need(half, false), half.n};
  const Approach half_approach{half_a.speed, half_a.n, 0};
  d.stops.push_back(
      Stop("Crash stop from sea speed", deep, sea_a, s.approach, s.integration, astern, false));
  d.stops.push_back(Stop("Crash stop from half ahead", deep, half_a, half_approach,
                         StepFor(deep, half_a.speed), astern, false));
  d.stops.push_back(
      Stop("Stop engine from sea speed", deep, sea_a, s.approach, s.integration, stop, true));
  d.stops.push_back(Stop("Stop engine from half ahead", deep, half_a, half_approach,
                         StepFor(deep, half_a.speed), stop, true));

  // 10/10 zig-zag, starboard first, at sea speed (`mmgkit zigzag SHIP`).
  try {
    ZigZag z;
    d.zigzag = AnalyzeZigZag(SimulateZigZag(deep, s.approach, z, s.integration), z.check);
    d.zigzag_speed = c.approach_speed;
  } catch (const SimulationError& e) {
    d.notes.push_back(std::string("10/10 zig-zag: ") + e.what());
  }

  // Thrusters: the most forward one alone, and all turning the ship the same way (bow to
  // starboard), from rest and at low speeds.
  if (!ship.thrusters.empty()) {
    std::size_t bow = 0;
    for (std::size_t i = 1; i < ship.thrusters.size(); ++i)
      if (ship.thrusters[i].x > ship.thrusters[bow].x) bow = i;
    std::vector<double> bow_only(ship.thrusters.size(), 0.0), all(ship.thrusters.size(), 0.0);
    bow_only[bow] = ship.thrusters[bow].x >= 0 ? 1 : -1;
    for (std::size_t i = 0; i < ship.thrusters.size(); ++i)
      all[i] = ship.thrusters[i].x >= 0 ? 1 : -1;
    for (double f : {0.0, 0.125, 0.25, 0.375})
      d.thruster_rows.push_back(ThrusterRun(deep, ship.thrusters[bow].name + " thruster", bow_only,
                                            f * c.approach_speed, rated));
    if (ship.thrusters.size() > 1)
      d.thruster_rows.push_back(ThrusterRun(deep, "all thrusters", all, 0, rated));
  }
  if (!deep.engine_driven()) d.notes.push_back(kInstantRevolutions);
  for (const std::string& w : c.warnings) d.notes.push_back(w);
  return d;
}

// ---------------------------------------------------------------------------------------------
// The drawing.
namespace {

enum Align { kLeft, kCentre, kRight };
const char* const kFont = "DejaVu Sans";

struct Ink {
  double r, g, b;
};
constexpr Ink kBlack{0, 0, 0}, kGrey{0.45, 0.45, 0.45}, kLight{0.86, 0.86, 0.86},
    kPort{0.80, 0.05, 0.05}, kStarboard{0.0, 0.50, 0.12}, kBlue{0.05, 0.25, 0.65},
    kOrange{0.85, 0.45, 0.0};

void SetInk(cairo_t* cr, Ink k) { cairo_set_source_rgb(cr, k.r, k.g, k.b); }

double Text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false,
            Align align = kLeft, Ink ink = kBlack) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double w = e.x_advance;
  const double x0 = align == kLeft ? x : align == kCentre ? x - w / 2 : x - w;
  SetInk(cr, ink);
  cairo_move_to(cr, x0, y);
  cairo_show_text(cr, s.c_str());
  return w;
}

std::string Fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
const char* const kNone = "\u2014";  // an em dash: not defined within the run
// Decimals of the distances: whole metres for a ship, more for a model (DrawPoster sets it).
thread_local int tl_decimals = 0;
std::string Metres(const std::optional<double>& v) {
  if (!v) return kNone;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f m", tl_decimals, std::abs(*v));
  return buf;
}
std::string Knots(double v) { return Fmt("%.1f kn", v / kKnot); }
std::string MinSec(const std::optional<double>& t) {
  if (!t) return kNone;
  const long s = std::lround(*t);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  return buf;
}
std::string Rpm(double n) { return Fmt("%.1f", n * 60); }

void Line(cairo_t* cr, double x0, double y0, double x1, double y1, double w, Ink k) {
  SetInk(cr, k);
  cairo_set_line_width(cr, w);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void Box(cairo_t* cr, double x, double y, double w, double h, double lw = 0.8) {
  SetInk(cr, kBlack);
  cairo_set_line_width(cr, lw);
  cairo_rectangle(cr, x, y, w, h);
  cairo_stroke(cr);
}

// The ship's waterline outline at a sample (ShipOutline's shape, report.cc), mapped by `map`.
template <typename Map>
void Outline(cairo_t* cr, const Sample& a, double L, double B, Map map, Ink ink) {
  const Series s = ShipOutline(a, L, B);
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    double px, py;
    map(s.y[k] * L, s.x[k] * L, px, py);  // north, east [m]
    if (k == 0)
      cairo_move_to(cr, px, py);
    else
      cairo_line_to(cr, px, py);
  }
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, ink.r, ink.g, ink.b, 0.25);
  cairo_fill_preserve(cr);
  SetInk(cr, ink);
  cairo_set_line_width(cr, 0.6);
  cairo_stroke(cr);
}

// A scale bar of `metres` at (x, y), `scale` points per metre, in metres and cables.
void ScaleBar(cairo_t* cr, double x, double y, double scale, double metres) {
  const double w = metres * scale;
  SetInk(cr, kBlack);
  cairo_set_line_width(cr, 1.2);
  cairo_move_to(cr, x, y - 3);
  cairo_line_to(cr, x, y);
  cairo_line_to(cr, x + w, y);
  cairo_line_to(cr, x + w, y - 3);
  cairo_stroke(cr);
  const double cables = metres / kCable;
  Text(cr, x + w + 4, y + 2.5,
       Metres(metres) + " = " + Fmt(cables < 10 ? "%.1f" : "%.0f", cables) + " cables", 7);
}

// A round length for a scale bar or grid of about `about` metres.
double RoundLength(double about) {
  const double p = std::pow(10, std::floor(std::log10(about)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= about) return m * p;
  return 10 * p;
}

struct Rect {
  double x, y, w, h;
};

// The turning panels: one scale for all four (the shallow circles compare at sight).
void DrawTurns(cairo_t* cr, const PosterData& d, Rect area) {
  const int n = static_cast<int>(d.turns.size());
  if (n == 0) return;
  const double gap = 10, pw = (area.w - gap * (n - 1)) / n;
  const double title_h = 30, table_h = 96, plot_h = area.h - title_h - table_h;
  // Extent of every track about its own start, north and east [m].
  double e0 = -d.B, e1 = d.B, n0 = -0.5 * d.L, n1 = d.L;
  for (const PosterTurnSet& t : d.turns)
    for (const auto& track : t.track)
      for (const Sample& a : track) {
        e0 = std::min(e0, a.y - track.front().y);
        e1 = std::max(e1, a.y - track.front().y);
        n0 = std::min(n0, a.x - track.front().x);
        n1 = std::max(n1, a.x - track.front().x);
      }
  const double pad = 0.6 * d.L;
  e0 -= pad, e1 += pad, n0 -= pad, n1 += pad;
  const double scale = std::min((pw - 12) / (e1 - e0), (plot_h - 24) / (n1 - n0));
  for (int i = 0; i < n; ++i) {
    const PosterTurnSet& t = d.turns[i];
    const double x = area.x + i * (pw + gap), y = area.y;
    Box(cr, x, y, pw, area.h);
    Text(cr, x + 6, y + 13, t.title, 9.5, true);
    Text(cr, x + 6, y + 25,
         Knots(t.approach.speed) + " at " + Rpm(t.approach.n) + " rpm, rudder " +
             Fmt("%.0f", t.rudder / kDeg) + "\u00b0 each way" +
             (std::isfinite(t.depth) ? ", depth " + Fmt("%.1f m", t.depth) : ""),
         7.5);
    // The plot: east to the right, north (the original heading) up; the start at the origin.
    const double ox = x + 6 + (-e0) * scale + ((pw - 12) - (e1 - e0) * scale) / 2;
    // Centred vertically in the plot (the scale is set by the width or the height).
    const double oy = y + title_h + (plot_h - (n1 - n0) * scale) / 2 + n1 * scale;
    auto map = [&](double north, double east, double& px, double& py) {
      px = ox + east * scale;
      py = oy - north * scale;
    };
    // Grid every round distance of about 1/5 of the largest extent.
    const double grid = RoundLength((n1 - n0) / 6);
    cairo_save(cr);
    cairo_rectangle(cr, x + 1, y + title_h, pw - 2, plot_h);
    cairo_clip(cr);
    for (double g = std::ceil(e0 / grid) * grid; g <= e1; g += grid)
      Line(cr, ox + g * scale, y + title_h, ox + g * scale, y + title_h + plot_h, 0.3, kLight);
    for (double g = std::ceil(n0 / grid) * grid; g <= n1; g += grid)
      Line(cr, x, oy - g * scale, x + pw, oy - g * scale, 0.3, kLight);
    for (int side = 0; side < 2; ++side) {
      const std::vector<Sample>& tr = t.track[side];
      if (tr.empty()) continue;
      const Ink ink = side == 0 ? kPort : kStarboard;
      const Sample& s0 = tr.front();
      auto rel = [&](const Sample& a) {
        Sample b = a;
        b.x -= s0.x;
        b.y -= s0.y;
        return b;
      };
      SetInk(cr, ink);
      cairo_set_line_width(cr, 1.3);
      for (std::size_t k = 0; k < tr.size(); ++k) {
        double px, py;
        const Sample b = rel(tr[k]);
        map(b.x, b.y, px, py);
        if (k == 0)
          cairo_move_to(cr, px, py);
        else
          cairo_line_to(cr, px, py);
      }
      cairo_stroke(cr);
      // The outline at every 90 deg of heading change (start, advance, tactical diameter, ...),
      // and a dot each minute.
      int next_quarter = 0;
      double next_minute = 60;
      for (std::size_t k = 0; k < tr.size(); ++k) {
        const Sample b = rel(tr[k]);
        const double turned = std::abs(b.psi - s0.psi);
        if (turned >= next_quarter * kPi / 2 - 1e-9 && next_quarter <= 4) {
          Outline(cr, b, d.L, d.B, map, ink);
          ++next_quarter;
        }
        if (b.t >= next_minute) {
          double px, py;
          map(b.x, b.y, px, py);
          cairo_arc(cr, px, py, 1.4, 0, 2 * kPi);
          SetInk(cr, ink);
          cairo_fill(cr);
          next_minute += 60;
        }
      }
    }
    cairo_restore(cr);
    ScaleBar(cr, x + 8, y + title_h + plot_h - 6, scale, RoundLength((e1 - e0) / 4));
    Text(cr, x + pw - 6, y + title_h + 10, "dots: each minute; outline: each 90\u00b0", 6.5, false,
         kRight, kGrey);
    // The table beside: port and starboard.
    double ty = y + title_h + plot_h + 14;
    const double c1 = x + 6, c2 = x + pw * 0.60, c3 = x + pw - 6;
    Line(cr, x, y + title_h + plot_h, x + pw, y + title_h + plot_h, 0.5, kBlack);
    Text(cr, c2, ty, "to port", 8, true, kRight, kPort);
    Text(cr, c3, ty, "to starboard", 8, true, kRight, kStarboard);
    struct RowDef {
      const char* name;
      std::string v[2];
    };
    RowDef rows[5] = {{"advance", {}},
                      {"transfer", {}},
                      {"tactical diameter", {}},
                      {"time to 90\u00b0", {}},
                      {"time to 180\u00b0", {}}};
    for (int side = 0; side < 2; ++side) {
      const TurningIndices& ti = t.turn[side];
      const bool failed = !t.failure[side].empty();
      auto m = [&](const std::optional<double>& v) {
        return failed || !v ? std::string(kNone) : Metres(v) + Fmt(" (%.1f L)", std::abs(*v) / d.L);
      };
      rows[0].v[side] = m(ti.advance);
      rows[1].v[side] = m(ti.transfer);
      rows[2].v[side] = m(ti.tactical_diameter);
      rows[3].v[side] = failed ? kNone : MinSec(ti.time_to_90);
      rows[4].v[side] = failed ? kNone : MinSec(ti.time_to_180);
    }
    for (const RowDef& r : rows) {
      ty += 12.5;
      Text(cr, c1, ty, r.name, 8);
      Text(cr, c2, ty, r.v[0], 8, false, kRight);
      Text(cr, c3, ty, r.v[1], 8, false, kRight);
    }
    if (!t.failure[0].empty() || !t.failure[1].empty())
      Text(cr, c1, ty + 12, "\u2014 the run ended early (see notes)", 7, false, kLeft, kGrey);
  }
}

// Stopping: each run on its own baseline, head reach to the right, starboard down, one scale.
void DrawStops(cairo_t* cr, const PosterData& d, Rect area) {
  Box(cr, area.x, area.y, area.w, area.h);
  Text(cr, area.x + 6, area.y + 13, "Stopping (deep water, rudder amidships)", 9.5, true);
  const double plot_w = area.w * 0.46, x0 = area.x + 8 + 0.5 * d.L * 0;
  double reach = d.L, lateral = d.B;
  for (const PosterStop& s : d.stops)
    for (const Sample& a : s.track) {
      const Sample& b = s.track.front();
      reach = std::max(reach, a.x - b.x + d.L);
      lateral = std::max(lateral, std::abs(a.y - b.y) + d.B);
    }
  const int rows = static_cast<int>(d.stops.size());
  const double row_h = (area.h - 44) / std::max(rows, 1);
  const double scale = std::min((plot_w - 16) / reach, (row_h / 2 - 4) / lateral);
  const Ink inks[] = {kPort, kOrange, kBlue, kStarboard};
  for (int i = 0; i < rows; ++i) {
    const PosterStop& s = d.stops[i];
    const double base = area.y + 24 + row_h * (i + 0.5);
    Line(cr, x0, base, x0 + plot_w - 8, base, 0.3, kLight);
    Text(cr, x0, base - row_h / 2 + 8, s.title, 7, false, kLeft, kGrey);
    if (s.track.empty()) continue;
    const Sample& b = s.track.front();
    auto map = [&](double north, double east, double& px, double& py) {
      px = x0 + 0.5 * d.L * scale + north * scale;
      py = base + east * scale;
    };
    SetInk(cr, inks[i % 4]);
    cairo_set_line_width(cr, 1.3);
    if (s.coasting) {
      const double dash[] = {4, 2};
      cairo_set_dash(cr, dash, 2, 0);
    }
    for (std::size_t k = 0; k < s.track.size(); ++k) {
      double px, py;
      map(s.track[k].x - b.x, s.track[k].y - b.y, px, py);
      if (k == 0)
        cairo_move_to(cr, px, py);
      else
        cairo_line_to(cr, px, py);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    // The outline at the order and at the end (turned so that the bow points right).
    for (const Sample* a : {&s.track.front(), &s.track.back()}) {
      Sample r = *a;
      r.x -= b.x;
      r.y -= b.y;
      Outline(cr, r, d.L, d.B, map, inks[i % 4]);
    }
  }
  ScaleBar(cr, x0, area.y + area.h - 10, scale, RoundLength(reach / 4));
  // The table.
  const double tx = area.x + plot_w + 14, cw = (area.x + area.w - 8 - tx) / 4;
  double ty = area.y + 30;
  const char* head[] = {"", "from sea speed", "from half ahead"};
  auto header = [&](const std::string& what, const PosterStop* a, const PosterStop* b) {
    Text(cr, tx, ty, what, 8.5, true);
    ty += 11;
    Text(cr, tx + 2.6 * cw, ty, head[1], 7.5, true, kRight);
    Text(cr, tx + 4 * cw, ty, head[2], 7.5, true, kRight);
    ty += 11;
    Text(cr, tx, ty, "approach", 7.5);
    for (int k = 0; k < 2; ++k) {
      const PosterStop* s = k == 0 ? a : b;
      Text(cr, tx + (k == 0 ? 2.6 : 4) * cw, ty,
           Knots(s->approach.speed) + ", " + Rpm(s->approach.n) + " rpm", 7.5, false, kRight);
    }
  };
  auto row = [&](const std::string& name, const std::string& a, const std::string& b) {
    ty += 11;
    Text(cr, tx, ty, name, 7.5);
    Text(cr, tx + 2.6 * cw, ty, a, 7.5, false, kRight);
    Text(cr, tx + 4 * cw, ty, b, 7.5, false, kRight);
  };
  if (d.stops.size() >= 4) {
    const PosterStop &cf = d.stops[0], &ch = d.stops[1], &sf = d.stops[2], &sh = d.stops[3];
    header("Crash stop: full astern (" + Rpm(cf.order_n) + " rpm)", &cf, &ch);
    auto st = [](const PosterStop& s, auto f) -> std::string {
      if (!s.stopping) return kNone;
      return f(*s.stopping);
    };
    row("time to dead in water", st(cf, [](auto& x) { return MinSec(x.time_to_dead_in_water); }),
        st(ch, [](auto& x) { return MinSec(x.time_to_dead_in_water); }));
    auto reach_l = [&](const std::optional<double>& v) {
      return v ? Metres(v) + Fmt(" (%.1f L)", *v / d.L) : std::string(kNone);
    };
    row("track reach", st(cf, [&](auto& x) { return reach_l(x.track_reach); }),
        st(ch, [&](auto& x) { return reach_l(x.track_reach); }));
    row("head reach", st(cf, [&](auto& x) { return reach_l(x.head_reach); }),
        st(ch, [&](auto& x) { return reach_l(x.head_reach); }));
    auto lat = [&](const std::optional<double>& v) {
      return v ? Metres(v) + (*v >= 0 ? " to stbd" : " to port") : std::string(kNone);
    };
    row("lateral deviation", st(cf, [&](auto& x) { return lat(x.lateral_deviation); }),
        st(ch, [&](auto& x) { return lat(x.lateral_deviation); }));
    row("heading change",
        st(cf,
           [&](auto& x) {
             return x.heading_change ? Fmt("%+.0f\u00b0", *x.heading_change / kDeg)
                                     : std::string(kNone);
           }),
        st(ch, [&](auto& x) {
          return x.heading_change ? Fmt("%+.0f\u00b0", *x.heading_change / kDeg)
                                  : std::string(kNone);
        }));
    ty += 16;
    header("Stop engine (coasting)", &sf, &sh);
    for (int target = 0; target < 2; ++target) {
      auto c = [&](const PosterStop& s, bool time) -> std::string {
        if (!s.coast || s.coast->targets.size() <= static_cast<std::size_t>(target)) return kNone;
        const SpeedTarget& g = s.coast->targets[target];
        if (!g.reached) return "not reached";
        return time ? MinSec(g.time) : Metres(g.distance);
      };
      const char* pct = target == 0 ? "50 %" : "25 %";
      row(std::string("time to ") + pct + " of the speed", c(sf, true), c(sh, true));
      row(std::string("distance run to ") + pct, c(sf, false), c(sh, false));
    }
  }
}

void DrawSpeedTable(cairo_t* cr, const PosterData& d, Rect area) {
  Box(cr, area.x, area.y, area.w, area.h);
  Text(cr, area.x + 6, area.y + 13, "Speed table (steady straight running, calm)", 9.5, true);
  const double x = area.x + 6, c1 = x + area.w * 0.43, c2 = x + area.w * 0.62,
               c3 = x + area.w * 0.80, c4 = area.x + area.w - 6;
  double y = area.y + 30;
  Text(cr, x, y, "order", 7.5, true);
  Text(cr, c1, y, "rpm", 7.5, true, kRight);
  Text(cr, c2, y, "deep", 7.5, true, kRight);
  Text(cr, c3, y, Fmt("h/d %.1f", kPosterShallowDepthRatio), 7.5, true, kRight);
  Text(cr, c4, y, "squat*", 7.5, true, kRight);
  for (const PosterSpeedRow& r : d.speeds) {
    y += 12;
    std::string name = r.order;
    std::replace(name.begin(), name.end(), '_', ' ');
    Text(cr, x, y, name, 8);
    Text(cr, c1, y, Rpm(r.n), 8, false, kRight);
    Text(cr, c2, y, r.speed ? Knots(*r.speed) : std::string(kNone), 8, false, kRight);
    Text(cr, c3, y, r.speed_shallow ? Knots(*r.speed_shallow) : std::string(kNone), 8, false,
         kRight);
    // ICORELS is for Fnh <= 0.7 (bank_force.h): beyond it no number is given.
    Text(cr, c4, y,
         r.squat && *r.squat_Fnh <= 0.7 ? Fmt(*r.squat < 0.1 ? "%.3f m" : "%.2f m", *r.squat)
                                        : std::string(kNone),
         8, false, kRight);
  }
  y += 14;
  const std::string lines[] = {
      "rpm: telegraph fraction x " + Rpm(d.telegraph_rated_n) + " rpm rated;",
      d.rated_n > 0 ? std::string("the engine's MCR revolutions.")
                    : std::string("no engine in the ship file: rated rpm assumed"),
      d.rated_n > 0 ? std::string() : std::string("from sea-speed rpm at 85 % MCR."),
      Fmt("* ICORELS bow squat at h/d %.1f (", kPosterShallowDepthRatio) +
          Fmt("%.1f m), open water;", d.shallow_depth),
      "\u2014 where Fnh > 0.7 (outside the formula)."};
  for (const std::string& l : lines) {
    if (l.empty()) continue;
    Text(cr, x, y, l, 6.5, false, kLeft, kGrey);
    y += 8.5;
  }
}

void DrawOthers(cairo_t* cr, const PosterData& d, Rect area) {
  Box(cr, area.x, area.y, area.w, area.h);
  const double x = area.x + 6, cr_ = area.x + area.w - 6;
  double y = area.y + 13;
  Text(cr, x, y, "10/10 zig-zag (sea speed, deep, stbd first)", 9.5, true);
  auto row = [&](const std::string& a, const std::string& b) {
    y += 11.5;
    Text(cr, x, y, a, 8);
    Text(cr, cr_, y, b, 8, false, kRight);
  };
  if (d.zigzag) {
    const ZigZagIndices& z = *d.zigzag;
    row("1st overshoot",
        z.overshoots.size() > 0 ? Fmt("%.1f\u00b0", z.overshoots[0] / kDeg) : std::string(kNone));
    row("2nd overshoot",
        z.overshoots.size() > 1 ? Fmt("%.1f\u00b0", z.overshoots[1] / kDeg) : std::string(kNone));
    row("time to 1st 10\u00b0 heading change", MinSec(z.time_to_first_check));
    row("distance run to it", Metres(z.track_to_first_check));
  } else {
    row("not run to its end (see notes)", "");
  }
  y += 18;
  if (d.thruster_rows.empty()) {
    Text(cr, x, y, "Thrusters", 9.5, true);
    y += 12;
    Text(cr, x, y, "none in the ship file", 8);
    return;
  }
  Text(cr, x, y, "Thrusters at full thrust (deep, calm)", 9.5, true);
  y += 12;
  Text(cr, x, y, "rudder amidships; engine holding the speed", 7, false, kLeft, kGrey);
  y += 11;
  const double c1 = x + area.w * 0.44, c2 = x + area.w * 0.70;
  Text(cr, x, y, "order, speed", 7.5, true);
  Text(cr, c1, y, "turned in 1 min", 7.5, true, kRight);
  Text(cr, c2, y, "ROT at 1 min", 7.5, true, kRight);
  Text(cr, cr_, y, "ROT at 3 min", 7.5, true, kRight);
  for (const PosterThrusterRow& r : d.thruster_rows) {
    y += 11.5;
    Text(cr, x, y, r.what + ", " + Knots(r.speed), 7.5);
    Text(cr, c1, y, Fmt("%.1f\u00b0", r.heading_change / kDeg), 7.5, false, kRight);
    Text(cr, c2, y, Fmt("%.0f\u00b0/min", r.rate_of_turn / kDeg * 60), 7.5, false, kRight);
    Text(cr, cr_, y, Fmt("%.0f\u00b0/min", r.rate_of_turn_end / kDeg * 60), 7.5, false, kRight);
  }
  y += 11;
  for (const std::string& t : d.thrusters) {
    Text(cr, x, y, t, 6.5, false, kLeft, kGrey);
    y += 8.5;
  }
}

// Wraps `s` into lines of at most `width` points at `size`.
std::vector<std::string> Wrap(cairo_t* cr, const std::string& s, double size, double width,
                              bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  std::vector<std::string> lines;
  std::string line, word;
  auto fits = [&](const std::string& t) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    return e.x_advance <= width;
  };
  std::size_t i = 0;
  while (i <= s.size()) {
    const std::size_t j = std::min(s.find(' ', i), s.size());
    word = s.substr(i, j - i);
    const std::string next = line.empty() ? word : line + " " + word;
    if (!line.empty() && !fits(next)) {
      lines.push_back(line);
      line = word;
    } else {
      line = next;
    }
    i = j + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void DrawHeader(cairo_t* cr, const PosterData& d, Rect area) {
  const double x = area.x, y = area.y;
  Text(cr, x, y + 20, "WHEELHOUSE POSTER \u2014 " + d.ship, 20, true);
  Text(cr, x + area.w, y + 12, "Manoeuvring characteristics after IMO Resolution A.601(15)", 9,
       true, kRight);
  Text(cr, x + area.w, y + 23,
       "computed by the MMG model (mmgkit " + d.version + "), not measured at trials", 8, false,
       kRight, kGrey);
  // Particulars, three columns.
  const double top = y + 38, lh = 12;
  const double cb = d.displacement / (d.L * d.B * d.d);
  const std::string col1[] = {
      "Length between perpendiculars  " + Fmt("%.2f m", d.L),
      "Breadth  " + Fmt("%.2f m", d.B),
      "Draught  " + Fmt("%.2f m", d.d) + " mean (the model has no trim)",
      "Displacement  " + Fmt("%.6g m\u00b3", d.displacement) + " = " +
          Fmt("%.6g t", d.displacement * d.rho / 1000),
      "Block coefficient  " + Fmt("%.3f", cb),
  };
  std::string propeller = std::to_string(d.propellers) +
                          (d.propellers == 1 ? " propeller" : " propellers") +
                          Fmt(", D = %.2f m", d.D_P) + ", " + Rpm(d.sea_n) + " rpm at sea speed " +
                          Knots(d.sea_speed) + " (" + d.sea_n_source + ")";
  std::string rudder = std::to_string(d.rudders) + (d.rudders == 1 ? " rudder" : " rudders") +
                       Fmt(", %.3g m\u00b2", d.A_R) + Fmt(", max %.0f\u00b0", d.rudder_max / kDeg) +
                       Fmt(", gear %.1f\u00b0/s", d.rudder_rate / kDeg);
  const std::string col2[] = {
      "Loading condition  " + (d.loading_condition.empty()
                                   ? std::string("not stated in the ship file")
                                   : d.loading_condition),
      propeller,
      d.rated_n > 0 ? "Engine  " + d.shaft + Fmt(", MCR %.1f rpm", d.rated_n * 60)
                    : "Engine  none in the ship file: " + d.shaft,
      rudder,
      d.thrusters.empty() ? std::string("Thrusters  none")
                          : "Thrusters  " + std::to_string(d.thrusters.size()) + ": " +
                                d.thrusters.front() + (d.thrusters.size() > 1 ? "; ..." : ""),
  };
  for (int k = 0; k < 5; ++k) Text(cr, x, top + k * lh, col1[k], 8.5);
  double y2 = top;
  for (const std::string& item : col2)
    for (const std::string& l : Wrap(cr, item, 8.5, area.w * 0.35)) {
      if (y2 > top + 6 * lh) break;  // the header's height; a longer text is cut
      Text(cr, x + area.w * 0.30, y2, l, 8.5);
      y2 += lh;
    }
  // Conditions and the caveat, right.
  const double cx = x + area.w * 0.66, cw = area.w * 0.34;
  const std::string conditions =
      "Conditions of the data: deep unrestricted water (no depth limit) unless marked "
      "shallow: h/d = " +
      Fmt("%.1f", kPosterShallowDepthRatio) + " (" + Fmt("%.1f m", d.shallow_depth) +
      "); calm: no wind, waves or current; ship's loading condition as above, clean hull.";
  // A.601(15) appendix 2 (the wheelhouse poster) asks for this caveat; wording after it.
  const std::string caveat =
      "The response of the ship may be different from that listed here if any of the following "
      "conditions, upon which the manoeuvring information is based, are varied: (1) calm "
      "weather \u2014 wind 10 knots or less, calm sea; (2) no current; (3) water depth twice the "
      "ship's draught or greater (shallow-water values as marked); (4) clean hull; "
      "(5) intermediate draughts or unusual trim.";
  double yy = top - 2;
  for (const std::string& l : Wrap(cr, conditions, 7.5, cw)) {
    Text(cr, cx, yy, l, 7.5);
    yy += 9;
  }
  yy += 2;
  for (const std::string& l : Wrap(cr, caveat, 7.5, cw, true)) {
    Text(cr, cx, yy, l, 7.5, true);
    yy += 9;
  }
}

void DrawFooter(cairo_t* cr, const PosterData& d, Rect area) {
  std::string s = "Source: " + d.ship_path + "; every number from a simulation of mmgkit " +
                  d.version + Fmt(" (RK4, step %.2f s at sea speed", d.dt) +
                  "); \u2014 = not defined within the run.";
  for (const std::string& n : d.notes) s += " " + n + ".";
  double y = area.y;
  for (const std::string& l : Wrap(cr, s, 6.5, area.w)) {
    if (y > area.y + area.h) break;
    Text(cr, area.x, y, l, 6.5, false, kLeft, kGrey);
    y += 8;
  }
}

cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void DrawPoster(cairo_t* cr, const PosterData& d) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  tl_decimals = d.L >= 50 ? 0 : d.L >= 5 ? 1 : 2;
  const double m = 22, W = kPosterWidth - 2 * m;
  DrawHeader(cr, d, {m, m, W, 120});
  DrawTurns(cr, d, {m, m + 122, W, 350});
  const double by = m + 480, bh = kPosterHeight - m - 30 - by;
  const double w1 = W * 0.50, w2 = W * 0.22, w3 = W - w1 - w2 - 20;
  DrawStops(cr, d, {m, by, w1, bh});
  DrawSpeedTable(cr, d, {m + w1 + 10, by, w2, bh});
  DrawOthers(cr, d, {m + w1 + w2 + 20, by, w3, bh});
  DrawFooter(cr, d, {m, kPosterHeight - m - 22, W, 26});
}

std::string PosterFormat(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "pdf" || ext == "svg") return ext;
  throw UsageError("-o " + path +
                   ": the poster is written as .pdf or .svg (by the extension), got '" +
                   (dot == std::string::npos ? std::string("no extension") : "." + ext) + "'");
}

std::string RenderPoster(const PosterData& data, const std::string& format) {
  std::string bytes;
  cairo_surface_t* surface =
      format == "pdf"
          ? cairo_pdf_surface_create_for_stream(AppendBytes, &bytes, kPosterWidth, kPosterHeight)
          : cairo_svg_surface_create_for_stream(AppendBytes, &bytes, kPosterWidth, kPosterHeight);
  if (format == "svg") cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
  cairo_t* cr = cairo_create(surface);
  DrawPoster(cr, data);
  cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("poster: Cairo failed: ") +
                             cairo_status_to_string(status));
  return bytes;
}

void WritePoster(const std::string& path, const PosterData& data) {
  const std::string format = PosterFormat(path);
  OutputSet out;
  out.Add(path, RenderPoster(data, format));
  out.Commit();
}

nlohmann::json PosterJson(const PosterData& d) {
  using nlohmann::json;
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json j;
  j["ship"] = d.ship;
  j["ship_file"] = d.ship_path;
  j["mmgkit_version"] = d.version;
  j["particulars"] = {{"L_pp_m", d.L},
                      {"B_m", d.B},
                      {"draught_m", d.d},
                      {"displacement_m3", d.displacement},
                      {"block_coefficient", d.displacement / (d.L * d.B * d.d)},
                      {"loading_condition", d.loading_condition}};
  j["telegraph_rated_rpm"] = d.telegraph_rated_n * 60;
  j["telegraph_rated_source"] = d.telegraph_rated_source;
  j["shallow_depth_m"] = d.shallow_depth;
  j["turns"] = json::array();
  for (const PosterTurnSet& t : d.turns) {
    json tj = {{"title", t.title},
               {"depth_m", std::isfinite(t.depth) ? json(t.depth) : json(nullptr)},
               {"speed_kn", t.approach.speed / kKnot},
               {"rpm", t.approach.n * 60},
               {"rudder_deg", t.rudder / kDeg}};
    for (int s = 0; s < 2; ++s) {
      const TurningIndices& ti = t.turn[s];
      tj[s == 0 ? "port" : "starboard"] = {{"advance_m", opt(ti.advance)},
                                           {"transfer_m", opt(ti.transfer)},
                                           {"tactical_diameter_m", opt(ti.tactical_diameter)},
                                           {"time_to_90_s", opt(ti.time_to_90)},
                                           {"time_to_180_s", opt(ti.time_to_180)},
                                           {"failure", t.failure[s]}};
    }
    j["turns"].push_back(tj);
  }
  j["stops"] = json::array();
  for (const PosterStop& s : d.stops) {
    json sj = {{"title", s.title},
               {"speed_kn", s.approach.speed / kKnot},
               {"rpm", s.approach.n * 60},
               {"order_rpm", s.order_n * 60},
               {"failure", s.failure}};
    if (s.stopping)
      sj["crash_stop"] = {{"time_s", opt(s.stopping->time_to_dead_in_water)},
                          {"track_reach_m", opt(s.stopping->track_reach)},
                          {"head_reach_m", opt(s.stopping->head_reach)},
                          {"lateral_deviation_m", opt(s.stopping->lateral_deviation)}};
    if (s.coast)
      for (const SpeedTarget& g : s.coast->targets)
        sj["coasting"].push_back({{"fraction", opt(g.fraction)},
                                  {"reached", g.reached},
                                  {"time_s", opt(g.time)},
                                  {"distance_m", opt(g.distance)}});
    j["stops"].push_back(sj);
  }
  j["speeds"] = json::array();
  for (const PosterSpeedRow& r : d.speeds) {
    const auto kn = [](const std::optional<double>& v) {
      return v ? json(*v / kKnot) : json(nullptr);
    };
    j["speeds"].push_back({{"order", r.order},
                           {"rpm", r.n * 60},
                           {"speed_kn", kn(r.speed)},
                           {"speed_shallow_kn", kn(r.speed_shallow)},
                           {"squat_m", opt(r.squat)},
                           {"squat_Fnh", opt(r.squat_Fnh)}});
  }
  if (d.zigzag) {
    const ZigZagIndices& z = *d.zigzag;
    json o = json::array();
    for (double v : z.overshoots) o.push_back(v / kDeg);
    j["zigzag_10_10"] = {{"overshoots_deg", o},
                         {"time_to_first_check_s", opt(z.time_to_first_check)}};
  }
  j["thrusters"] = json::array();
  for (const PosterThrusterRow& r : d.thruster_rows)
    j["thrusters"].push_back({{"what", r.what},
                              {"speed_kn", r.speed / kKnot},
                              {"heading_change_60s_deg", r.heading_change / kDeg},
                              {"rate_of_turn_60s_deg_min", r.rate_of_turn / kDeg * 60},
                              {"rate_of_turn_end_deg_min", r.rate_of_turn_end / kDeg * 60},
                              {"duration_s", r.duration}});
  j["notes"] = d.notes;
  return j;
}

}  // namespace mmgkit::app::cli
