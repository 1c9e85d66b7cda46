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
      for (const Sample& a : set.track[i])
        set.max_heel[i] = std::max(set.max_heel[i], std::abs(a.phi));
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

std::string PosterTurnGap(const PosterTurnSet& t, int side) {
  if (t.aground) return "\u2014 (aground by squat)";
  if (!t.not_run.empty()) return "\u2014 (not run)";
  if (!t.failure[side].empty()) return "\u2014 (ended early)";
  return "";
}

namespace {

std::string Printf(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// A poster run that cannot start: its title and why (the drawing prints a dash and the notes
// the reason).
PosterTurnSet NotRunTurns(const std::string& title, double depth, double rudder,
                          const std::string& why) {
  PosterTurnSet set;
  set.title = title;
  set.depth = depth;
  set.rudder = rudder;
  set.not_run = why;
  return set;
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
  d.engine_driven = deep.engine_driven();
  d.estimated_model = c.imo.estimated_model;
  d.caveat = ImoCaveat(c.imo);
  // The telegraph's fractions are of the engine's rated revolutions; without an engine, of those
  // the ship file's own service speed implies at 85 % MCR on the propeller curve (n ~ P^(1/3)),
  // as `mmgkit stop` and the standard set take them (manoeuvre_commands.cc
  // TelegraphRevolutions). The service speed, not --speed: a telegraph is a property of the ship.
  const Revolutions service = ApproachRevolutions(s.file, deep, s.file.approach_speed);
  const double rated = c.rated_n > 0 ? c.rated_n : service.n / std::cbrt(0.85);
  d.telegraph_rated_n = rated;
  d.telegraph_rated_source =
      c.rated_n > 0
          ? "the engine's MCR revolutions"
          : "no engine in the ship file: rated revolutions assumed from the service-speed "
            "revolutions at 85 % MCR (n_rated = n / 0.85^(1/3))";
  if (std::abs(c.approach_speed - s.file.approach_speed) > 1e-9 * s.file.approach_speed)
    d.notes.push_back(Printf(
        "sea speed is here the approach of --speed, %.4g kn with %.4g rpm; the telegraph's rpm are "
        "of the ship file's service speed %.4g kn with %.4g rpm",
        c.approach_speed / kKnot, c.n * 60, s.file.approach_speed / kKnot, service.n * 60));
  for (std::size_t i = 0; i < ship.thrusters.size(); ++i) {
    const LateralThruster& t = ship.thrusters[i];
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %.0f kN bollard, %.1f m %s of midship", t.name.c_str(),
                  t.bollard_thrust / 1e3, std::abs(t.x), t.x >= 0 ? "fwd" : "aft");
    d.thrusters.push_back(buf);
    // The ship file's sources of this thruster ("lateral_thrusters[i].x", ...).
    const std::string key = "lateral_thrusters[" + std::to_string(i) + "].";
    bool assumed = false;
    for (const auto& [k, source] : s.file.sources)
      if (k.rfind(key, 0) == 0 && source.find("assumed") != std::string::npos) assumed = true;
    d.thruster_assumed.push_back(assumed);
    if (assumed)
      d.notes.push_back("thruster " + t.name +
                        ": its data are assumed in the ship file, not the ship's own");
  }

  // Shallow water as `--depth` builds it (cli.cc Prepare): the estimators' factor table.
  Environment shallow_env = s.environment;
  shallow_env.depth_factors = ShallowWaterTable(p);
  shallow_env.depth = kPosterShallowDepthRatio * p.d;
  d.shallow_depth = shallow_env.depth;
  const MmgModel<double> shallow(ship, shallow_env);
  // ICORELS bow squat at a speed in the shallow water (SquatAt, bank_force.h), open water.
  auto squat_at = [&](double speed) {
    return SquatAt(p.displacement, p.L_pp, p.B, p.d, shallow_env.depth, speed, BankDistances{});
  };

  // The speed table: the ahead orders, then the sea speed (the ship file's approach).
  const Telegraph ahead[] = {Telegraph::kFullAhead, Telegraph::kHalfAhead, Telegraph::kSlowAhead,
                             Telegraph::kDeadSlowAhead};
  auto fill = [&](PosterSpeedRow& row) {
    const double u0 = c.approach_speed * std::abs(row.n / c.n);  // speed ~ revolutions
    row.speed = SteadySpeed(deep, row.n, u0, &row.why);
    row.speed_shallow = SteadySpeed(shallow, row.n, row.speed.value_or(u0), &row.why_shallow);
    if (row.speed_shallow) {
      const Squat q = squat_at(*row.speed_shallow);
      row.squat = q.max_squat;
      row.squat_Fnh = q.Fnh;
      row.ukc = shallow_env.depth - p.d - q.max_squat;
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
    // The sea-speed row shows the approach the sea-speed runs start from; where the model's
    // balance at those rpm differs (a file's rpm measured at trials), a note says by how much.
    PosterSpeedRow row;
    row.order = "sea speed";
    row.fraction = NAN;
    row.n = c.n;
    fill(row);
    row.steady = row.speed;
    row.speed = c.approach_speed;
    if (!row.steady)
      d.notes.push_back(
          Printf("sea speed: no steady straight running at %.4g rpm in this model", c.n * 60) +
          (row.why.empty() ? "" : " (" + row.why + ")"));
    else if (std::abs(*row.steady - c.approach_speed) > 0.005 * c.approach_speed)
      d.notes.push_back(Printf("sea speed: the runs start at %.4g kn with %.4g rpm (",
                               c.approach_speed / kKnot, c.n * 60) +
                        c.n_source +
                        Printf("); steady straight running at these rpm is %.4g kn in this model",
                               *row.steady / kKnot));
    d.speeds.push_back(row);
  }
  auto order_row = [&](const char* name) -> const PosterSpeedRow& {
    for (const PosterSpeedRow& r : d.speeds)
      if (r.order == name) return r;
    throw std::logic_error("poster: no speed row");
  };
  // The approach of a run at the steady speed of a row, or why there is none.
  auto approach_of = [&](const PosterSpeedRow& r, const char* order, bool in_shallow,
                         std::string* why) -> std::optional<PosterApproach> {
    const std::optional<double>& u = in_shallow ? r.speed_shallow : r.speed;
    if (u && *u > 0) return PosterApproach{order, *u, r.n};
    const std::string& reason = in_shallow ? r.why_shallow : r.why;
    *why = "no steady straight running ahead at " + std::string(order) +
           Printf(" (%.1f rpm)", r.n * 60) + (in_shallow ? " in the shallow water" : "") +
           (reason.empty() ? "" : ": " + reason);
    return std::nullopt;
  };

  const double rudder = std::min(35 * kDeg, c.max_rudder);
  const PosterSpeedRow& slow = order_row("slow_ahead");
  const PosterSpeedRow& half = order_row("half_ahead");
  const PosterSpeedRow& sea = d.speeds.back();
  // Full sea speed, deep water: the approach of every other command (`mmgkit turn SHIP`).
  const PosterApproach sea_a{"sea speed", c.approach_speed, c.n};
  d.turns.push_back(
      TurnSet("Deep water, sea speed", deep, INFINITY, sea_a, s.approach, s.integration, rudder));
  auto turns_from = [&](const std::string& title, const PosterSpeedRow& r, const char* order,
                        bool in_shallow) {
    const MmgModel<double>& m = in_shallow ? shallow : deep;
    const double depth = in_shallow ? shallow_env.depth : INFINITY;
    std::string why;
    const std::optional<PosterApproach> a = approach_of(r, order, in_shallow, &why);
    if (!a) return NotRunTurns(title, depth, rudder, why);
    std::optional<Squat> q;
    if (in_shallow) {
      // The approach is the run's highest speed (the turn slows the ship): its squat is the
      // largest of the run, as AddEnvironmentToRun takes it.
      q = squat_at(a->speed);
      const double ukc = depth - p.d - q->max_squat;
      if (q->Fnh > 0.7 || ukc <= 0) {
        PosterTurnSet set = NotRunTurns(
            title, depth, rudder,
            Printf("not run: at %.3g kn in %.3g m the ICORELS squat is %.3g m, under-keel "
                   "clearance %.3g m",
                   a->speed / kKnot, depth, q->max_squat, ukc) +
                Printf(" (Fnh %.2f", q->Fnh) +
                (q->Fnh > 0.7 ? ", beyond the formula's 0.7 and near the critical speed "
                                "Fnh 1: an extrapolation"
                              : "") +
                (ukc <= 0 ? "): the ship would touch bottom" : "): no safe clearance") +
                "; reduce the revolutions");
        set.aground = true;
        set.approach = *a;
        set.squat = q->max_squat;
        set.ukc = ukc;
        set.Fnh = q->Fnh;
        return set;
      }
    }
    PosterTurnSet set =
        TurnSet(title, m, depth, *a, {a->speed, a->n, 0}, StepFor(m, a->speed), rudder);
    if (q) {
      set.squat = q->max_squat;
      set.ukc = depth - p.d - q->max_squat;
      set.Fnh = q->Fnh;
    }
    return set;
  };
  d.turns.push_back(turns_from("Deep water, slow ahead", slow, "slow ahead", false));
  // Shallow water at the same orders: the steady speed the revolutions give in that depth.
  d.turns.push_back(
      turns_from(Printf("Shallow water h/d = %.1f, sea-speed rpm", kPosterShallowDepthRatio), sea,
                 "sea-speed rpm", true));
  d.turns.push_back(
      turns_from(Printf("Shallow water h/d = %.1f, slow ahead", kPosterShallowDepthRatio), slow,
                 "slow ahead", true));

  // Crash stop (full astern) and stop engine (coasting), from sea speed and from half ahead.
  const double astern = ship.telegraph.Order(Telegraph::kFullAstern, rated);
  const double stop = ship.telegraph.Order(Telegraph::kStop, rated);
  d.stops.push_back(
      Stop("Crash stop from sea speed", deep, sea_a, s.approach, s.integration, astern, false));
  std::string half_why;
  const std::optional<PosterApproach> half_a = approach_of(half, "half ahead", false, &half_why);
  auto from_half = [&](const char* title, double order_n, bool coasting) {
    if (half_a)
      return Stop(title, deep, *half_a, {half_a->speed, half_a->n, 0}, StepFor(deep, half_a->speed),
                  order_n, coasting);
    PosterStop st;
    st.title = title;
    st.approach = {"half ahead", 0, half.n};
    st.order_n = order_n;
    st.coasting = coasting;
    st.not_run = half_why;
    return st;
  };
  d.stops.push_back(from_half("Crash stop from half ahead", astern, false));
  d.stops.push_back(
      Stop("Stop engine from sea speed", deep, sea_a, s.approach, s.integration, stop, true));
  d.stops.push_back(from_half("Stop engine from half ahead", stop, true));

  // Why a run was not made or ended early: the panels say "see notes".
  for (const PosterTurnSet& t : d.turns) {
    if (!t.not_run.empty()) d.notes.push_back(t.title + ": " + t.not_run);
    for (int side = 0; side < 2; ++side)
      if (!t.failure[side].empty())
        d.notes.push_back(t.title + (side == 0 ? ", to port: " : ", to starboard: ") +
                          t.failure[side]);
  }
  for (const PosterStop& st : d.stops) {
    if (!st.not_run.empty()) d.notes.push_back(st.title + ": not run: " + st.not_run);
    if (!st.failure.empty()) d.notes.push_back(st.title + ": " + st.failure);
  }
  // The MMG model has no propeller side force astern: a symmetric (single-screw or twin)
  // model ship stops on its course, a real single-screw ship sheers (transverse thrust of the
  // reversed propeller; with a right-handed propeller usually bow to starboard).
  bool straight = false;
  for (const PosterStop& st : d.stops)
    if (st.stopping && st.stopping->lateral_deviation &&
        std::abs(*st.stopping->lateral_deviation) < 1e-6 * p.L_pp)
      straight = true;
  if (straight && ship.arrangement.propellers == 1)
    d.stop_notes.push_back(
        "Lateral deviation 0: the model has no side force of the propeller running astern, so "
        "the ship stops on her course; a single-screw ship sheers in a crash stop (with a "
        "right-handed propeller usually bow to starboard), by an amount not predicted here.");
  if (!deep.engine_driven())
    d.stop_notes.push_back(
        "* Optimistic: no engine model, the revolutions change at once to the order; a real "
        "engine takes time to stop and reverse the shaft.");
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
// Decimals of the speeds in knots: 0.1 kn for a ship, more for a model whose sea speed is a few
// knots or less (DrawPoster sets it from the sea speed), so that the rows stay apart.
thread_local int tl_knot_decimals = 1;
std::string Knots(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f kn", tl_knot_decimals, v / kKnot);
  return buf;
}
// Squat and clearance: two decimals more than the distances (centimetres for a ship); depths
// one more.
std::string SmallMetres(double v, int more = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f m", tl_decimals + more, v);
  return buf;
}
// Minutes and seconds; under a minute (a model's times) seconds alone, to 0.1 s under 10 s.
std::string MinSec(const std::optional<double>& t) {
  if (!t) return kNone;
  char buf[32];
  if (*t < 59.5) {
    std::snprintf(buf, sizeof buf, *t < 9.95 ? "%.1f s" : "%.0f s", *t);
    return buf;
  }
  const long s = std::lround(*t);
  std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  return buf;
}
std::string Rpm(double n) { return Fmt("%.1f", n * 60); }
// A heading change in whole degrees, signed (+ to starboard) unless it rounds to nothing.
std::string Heading(double rad) {
  return std::abs(rad / kDeg) < 0.5 ? std::string("0\u00b0") : Fmt("%+.0f\u00b0", rad / kDeg);
}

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
  // Cables only where they read as more than a fraction (a model's bar is a few metres).
  const double cables = metres / kCable;
  Text(cr, x + w + 4, y + 2.5,
       Metres(metres) +
           (cables >= 0.5 ? " = " + Fmt(cables < 10 ? "%.1f" : "%.0f", cables) + " cables" : ""),
       7);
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
  // A heel row for a ship with roll (4-DOF: the heel in the turn is a bridge number).
  bool heel = false;
  for (const PosterTurnSet& t : d.turns) heel = heel || t.max_heel[0] > 0 || t.max_heel[1] > 0;
  const double title_h = 30, table_h = heel ? 108 : 96, plot_h = area.h - title_h - table_h;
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
    const bool startable = t.approach.speed > 0;
    Text(cr, x + 6, y + 25,
         (startable ? Knots(t.approach.speed) + " at " : std::string()) + Rpm(t.approach.n) +
             " rpm, " + Fmt("%.0f", t.rudder / kDeg) + "\u00b0 rudder" +
             (std::isfinite(t.depth) ? ", depth " + SmallMetres(t.depth, 1) : "") +
             (t.ukc ? ", UKC " + SmallMetres(*t.ukc, 1) : ""),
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
      // and a dot each minute, both interpolated between the samples to the mark itself.
      Outline(cr, rel(tr.front()), d.L, d.B, map, ink);
      int next_quarter = 1;
      double next_minute = 60;
      for (std::size_t k = 1; k < tr.size(); ++k) {
        const Sample a = rel(tr[k - 1]), b = rel(tr[k]);
        const double ta = std::abs(a.psi - s0.psi), tb = std::abs(b.psi - s0.psi);
        while (next_quarter <= 4 && tb >= next_quarter * kPi / 2 - 1e-9) {
          const double mark = next_quarter * kPi / 2;
          const double f = tb > ta ? std::clamp((mark - ta) / (tb - ta), 0.0, 1.0) : 1.0;
          Outline(cr, Interpolate(a, b, f), d.L, d.B, map, ink);
          ++next_quarter;
        }
        while (b.t >= next_minute) {
          const Sample m = Interpolate(a, b, (next_minute - a.t) / (b.t - a.t));
          double px, py;
          map(m.x, m.y, px, py);
          cairo_arc(cr, px, py, 1.4, 0, 2 * kPi);
          SetInk(cr, ink);
          cairo_fill(cr);
          next_minute += 60;
        }
      }
    }
    bool minutes = false;  // a run longer than a minute (else no dots and no word of them)
    for (const auto& track : t.track) minutes = minutes || (!track.empty() && track.back().t > 60);
    // A run not made: the reason in the plot, not an empty grid.
    if (t.track[0].empty() && t.track[1].empty()) {
      const std::string gap = PosterTurnGap(t, 0);
      Text(cr, x + pw / 2, y + title_h + plot_h / 2, gap.empty() ? kNone : gap, 11, true, kCentre,
           t.aground ? kPort : kGrey);
      Text(cr, x + pw / 2, y + title_h + plot_h / 2 + 14, "see notes", 7.5, false, kCentre, kGrey);
    }
    cairo_restore(cr);
    ScaleBar(cr, x + 8, y + title_h + plot_h - 6, scale, RoundLength((e1 - e0) / 4));
    Text(cr, x + pw - 6, y + title_h + 10,
         minutes ? "dots: each minute; outline: each 90\u00b0" : "outline: each 90\u00b0", 6.5,
         false, kRight, kGrey);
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
    RowDef rows[6] = {{"advance", {}},           {"transfer", {}},
                      {"tactical diameter", {}}, {"time to 90\u00b0", {}},
                      {"time to 180\u00b0", {}}, {"max heel", {}}};
    for (int side = 0; side < 2; ++side) {
      const TurningIndices& ti = t.turn[side];
      const bool failed = !PosterTurnGap(t, side).empty();
      auto m = [&](const std::optional<double>& v) {
        return failed || !v ? std::string(kNone) : Metres(v) + Fmt(" (%.1f L)", std::abs(*v) / d.L);
      };
      rows[0].v[side] = m(ti.advance);
      rows[1].v[side] = m(ti.transfer);
      rows[2].v[side] = m(ti.tactical_diameter);
      rows[3].v[side] = failed ? kNone : MinSec(ti.time_to_90);
      rows[4].v[side] = failed ? kNone : MinSec(ti.time_to_180);
      rows[5].v[side] = failed ? kNone : Fmt("%.1f\u00b0", t.max_heel[side] / kDeg);
    }
    for (const RowDef& r : rows) {
      if (&r == &rows[5] && !heel) break;
      ty += 12.5;
      Text(cr, c1, ty, r.name, 8);
      Text(cr, c2, ty, r.v[0], 8, false, kRight);
      Text(cr, c3, ty, r.v[1], 8, false, kRight);
    }
    // The reason is in the notes (BuildPoster); here which side and where to look.
    const std::string gap0 = PosterTurnGap(t, 0), gap1 = PosterTurnGap(t, 1);
    if (!gap0.empty() || !gap1.empty()) {
      const std::string line = gap0 == gap1   ? gap0
                               : gap0.empty() ? gap1 + " to starboard"
                                              : gap0 + " to port";
      Text(cr, c1, ty + 12, line + " (see notes)", 7, false, kLeft, t.aground ? kPort : kGrey);
    }
  }
}

std::vector<std::string> Wrap(cairo_t* cr, const std::string& s, double size, double width,
                              bool bold = false);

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
    Text(cr, x0, base - row_h / 2 + 8,
         s.title + (s.not_run.empty() ? "" : ": \u2014 not run (see notes)"), 7, false, kLeft,
         kGrey);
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
           s->not_run.empty() ? Knots(s->approach.speed) + ", " + Rpm(s->approach.n) + " rpm"
                              : std::string(kNone) + " (not run)",
           7.5, false, kRight);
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
    // The star: the stopping distances are optimistic without an engine (footnote below).
    header("Crash stop: full astern (" + Rpm(cf.order_n) + " rpm)" + (d.engine_driven ? "" : " *"),
           &cf, &ch);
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
    // A deviation that rounds to nothing has no side (the model's symmetric stop, a note).
    auto lat = [&](const std::optional<double>& v) {
      if (!v) return std::string(kNone);
      const std::string m = Metres(v);
      if (std::abs(*v) < 0.5 * std::pow(10.0, -tl_decimals)) return m;
      return m + (*v >= 0 ? " to stbd" : " to port");
    };
    row("lateral deviation", st(cf, [&](auto& x) { return lat(x.lateral_deviation); }),
        st(ch, [&](auto& x) { return lat(x.lateral_deviation); }));
    row("heading change",
        st(cf,
           [&](auto& x) {
             return x.heading_change ? Heading(*x.heading_change) : std::string(kNone);
           }),
        st(ch, [&](auto& x) {
          return x.heading_change ? Heading(*x.heading_change) : std::string(kNone);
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
  // The crash stop's footnotes: the star, and the sheer the model cannot give.
  ty += 14;
  for (const std::string& n : d.stop_notes)
    for (const std::string& l : Wrap(cr, n, 6.5, area.x + area.w - 8 - tx)) {
      Text(cr, tx, ty, l, 6.5, false, kLeft, kGrey);
      ty += 8;
    }
}

void DrawSpeedTable(cairo_t* cr, const PosterData& d, Rect area) {
  Box(cr, area.x, area.y, area.w, area.h);
  Text(cr, area.x + 6, area.y + 13, "Speed table (steady straight running, calm)", 9.5, true);
  const double x = area.x + 6, c1 = x + area.w * 0.40, c2 = x + area.w * 0.58,
               c3 = x + area.w * 0.755, c4 = area.x + area.w - 6;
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
    // ICORELS is for Fnh <= 0.7 (bank_force.h): beyond it no squat is given, only the Fnh;
    // a squat that takes the whole clearance says so.
    std::string squat = kNone;
    Ink ink = kBlack;
    if (r.squat && *r.squat_Fnh > 0.7) {
      squat = Fmt("Fnh %.2f", *r.squat_Fnh);
      ink = kPort;
    } else if (r.squat && *r.ukc <= 0) {
      squat = "aground";
      ink = kPort;
    } else if (r.squat) {
      squat = SmallMetres(*r.squat);
    }
    Text(cr, c4, y, squat, 8, false, kRight, ink);
  }
  y += 14;
  const std::string lines[] = {
      "rpm: telegraph fraction x " + Rpm(d.telegraph_rated_n) + " rpm rated;",
      d.rated_n > 0 ? std::string("the engine's MCR revolutions.")
                    : std::string("no engine in the ship file: rated rpm assumed"),
      d.rated_n > 0 ? std::string() : std::string("from service-speed rpm at 85 % MCR."),
      "sea speed: the approach of the sea-speed runs.",
      Fmt("* ICORELS bow squat at h/d %.1f (", kPosterShallowDepthRatio) +
          SmallMetres(d.shallow_depth, 1) + "), open water;",
      "red Fnh: beyond the formula's 0.7, near the critical",
      "speed: not to be sailed; aground: squat >= UKC."};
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
  Text(cr, x, y, "bow to starboard; rudder amidships; at speed the propeller held at the", 7, false,
       kLeft, kGrey);
  y += 8.5;
  Text(cr, x, y, "self-propulsion rpm of that speed, at 0 kn stopped", 7, false, kLeft, kGrey);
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
  for (std::size_t i = 0; i < d.thrusters.size(); ++i) {
    const bool assumed = i < d.thruster_assumed.size() && d.thruster_assumed[i];
    Text(cr, x, y, d.thrusters[i] + (assumed ? " (ASSUMED data)" : ""), 6.5, false, kLeft,
         assumed ? kOrange : kGrey);
    y += 8.5;
  }
}

// Wraps `s` into lines of at most `width` points at `size`.
std::vector<std::string> Wrap(cairo_t* cr, const std::string& s, double size, double width,
                              bool bold) {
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
       "computed by the MMG model (mmgkit " + d.version + ")" +
           (d.estimated_model ? " with coefficients ESTIMATED from particulars" : "") +
           ", not measured at trials",
       8, false, kRight, d.estimated_model ? kOrange : kGrey);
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
  // The header's height holds seven lines; a longer text is cut, and marked so.
  std::vector<std::string> lines2;
  for (const std::string& item : col2)
    for (const std::string& l : Wrap(cr, item, 8.5, area.w * 0.35)) lines2.push_back(l);
  const std::size_t fit = 7;
  if (lines2.size() > fit) {
    lines2.resize(fit);
    lines2.back() += " \u2026";
  }
  for (std::size_t k = 0; k < lines2.size(); ++k)
    Text(cr, x + area.w * 0.30, top + k * lh, lines2[k], 8.5);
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
      "weather \u2014 wind 10 knots or less, calm sea; (2) no current; (3) deep water (no depth "
      "limit), shallow-water values as marked; (4) clean hull; "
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
  // The file's name, not the path of the machine that drew the poster.
  const std::size_t slash = d.ship_path.find_last_of('/');
  std::string s =
      "Source: " + (slash == std::string::npos ? d.ship_path : d.ship_path.substr(slash + 1)) +
      "; every number from a simulation of mmgkit " + d.version +
      Fmt(" (RK4, step %.2f s at sea speed", d.dt) + "); \u2014 = not defined within the run.";
  std::vector<std::string> notes;
  if (!d.caveat.empty()) notes.push_back("Data: " + d.caveat);
  notes.insert(notes.end(), d.notes.begin(), d.notes.end());
  for (std::string n : notes) {
    if (!n.empty()) n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
    s += " " + n + (n.empty() || n.back() == '.' ? "" : ".");
  }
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
  const double sea_kn = d.sea_speed / kKnot;
  tl_knot_decimals = sea_kn >= 5 ? 1 : sea_kn >= 0.5 ? 2 : 3;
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
               {"rudder_deg", t.rudder / kDeg},
               {"not_run", t.not_run},
               {"aground_by_squat", t.aground},
               {"squat_m", opt(t.squat)},
               {"under_keel_clearance_m", opt(t.ukc)},
               {"Fnh", opt(t.Fnh)}};
    for (int s = 0; s < 2; ++s) {
      const TurningIndices& ti = t.turn[s];
      tj[s == 0 ? "port" : "starboard"] = {{"advance_m", opt(ti.advance)},
                                           {"transfer_m", opt(ti.transfer)},
                                           {"tactical_diameter_m", opt(ti.tactical_diameter)},
                                           {"time_to_90_s", opt(ti.time_to_90)},
                                           {"time_to_180_s", opt(ti.time_to_180)},
                                           {"max_heel_deg", t.max_heel[s] / kDeg},
                                           {"failure", t.failure[s]}};
    }
    j["turns"].push_back(tj);
  }
  j["stops"] = json::array();
  for (const PosterStop& s : d.stops) {
    json sj = {{"title", s.title},         {"speed_kn", s.approach.speed / kKnot},
               {"rpm", s.approach.n * 60}, {"order_rpm", s.order_n * 60},
               {"failure", s.failure},     {"not_run", s.not_run}};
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
                           {"steady_kn", kn(r.steady)},
                           {"under_keel_clearance_m", opt(r.ukc)},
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
  j["caveat"] = d.caveat;
  j["notes"] = d.notes;
  j["stop_notes"] = d.stop_notes;
  return j;
}

}  // namespace mmgkit::app::cli
