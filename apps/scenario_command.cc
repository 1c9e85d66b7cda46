#include "scenario_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "cli.h"
#include "format.h"
#include "mmgkit/app/output.h"
#include "mmgkit/app/report.h"
#include "mmgkit/app/svg_plot.h"
#include "mmgkit/database/input_error.h"
#include "mmgkit/database/scenario_file.h"
#include "mmgkit/estimators/shallow_water.h"
#include "mmgkit/simulate/course_keeping.h"
#include "mmgkit/simulate/equilibrium.h"
#include "mmgkit/simulate/self_propulsion.h"

namespace mmgkit::app::cli {
namespace {

using format::Fixed;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Where the run came closest to the bottom and to a bank.
struct Extremes {
  double min_ukc = kInf, t_ukc = 0, max_squat = 0, min_clearance = kInf, t_clearance = 0;
  double max_Fnh = 0, max_heel = 0;
};

Extremes FindExtremes(const ScenarioRun& run) {
  Extremes e;
  for (std::size_t i = 0; i < run.water.size(); ++i) {
    const WaterSample& w = run.water[i];
    const double t = run.history.samples[i].t;
    if (w.under_keel < e.min_ukc) {
      e.min_ukc = w.under_keel;
      e.t_ukc = t;
    }
    if (w.bank_clearance < e.min_clearance) {
      e.min_clearance = w.bank_clearance;
      e.t_clearance = t;
    }
    e.max_squat = std::max(e.max_squat, w.squat);
    e.max_Fnh = std::max(e.max_Fnh, w.Fnh);
    e.max_heel = std::max(e.max_heel, std::abs(run.history.samples[i].phi));
  }
  return e;
}

// The contour as a series of segments broken by NaN points (plot axes: east, north).
Series DepthContour(const DepthGrid& g, double level) {
  Series s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::array<double, 4>& c : DepthContourSegments(g, level)) {
    s.x.insert(s.x.end(), {c[1], c[3], nan});
    s.y.insert(s.y.end(), {c[0], c[2], nan});
  }
  return s;
}

// Trajectory in metres over the channel: bank toe lines, the depth grids' outlines and their
// contours at the draught (aground) and at 1.2 times it, the track, the outline every minute.
// A grid's outline on the chart (east across, north up), dashed.
Series GridOutline(const GridPlacement& g, const char* label, const char* color) {
  Series box;
  box.label = label;
  box.color = color;
  box.dashed = true;
  const double x1 = g.x0 + g.dx * (g.nx - 1), y1 = g.y0 + g.dy * (g.ny - 1);
  box.x = {g.y0, g.y0, y1, y1, g.y0};
  box.y = {g.x0, x1, x1, g.x0, g.x0};
  return box;
}

std::string Svg(const ScenarioRun& run, const Scenario& sc, double L, double B,
                const std::string& title, double d) {
  Plot plot;
  plot.title = title;
  plot.x_label = "y east [m]";
  plot.y_label = "x north [m]";
  plot.equal_aspect = true;
  plot.legend_below = true;
  for (const DepthGrid& g : sc.environment.grids) {
    plot.series.push_back(GridOutline(g, "depth grid", "#9ecae1"));
    Series aground = DepthContour(g, d);
    aground.label = "depth = draught";
    aground.color = "#d62728";
    Series shallow = DepthContour(g, 1.2 * d);
    shallow.label = "depth = 1.2 draught";
    shallow.color = "#ff9896";
    shallow.dashed = true;
    for (Series* c : {&aground, &shallow})
      if (!c->x.empty()) plot.series.push_back(*c);
  }
  for (const Bank& b : sc.environment.banks) {
    Series s;
    s.label = b.name + (b.surface_piercing ? " (toe line)" : " (submerged, toe line)");
    s.color = "#8c6d31";
    for (const auto& p : b.line) {
      s.x.push_back(p[1]);
      s.y.push_back(p[0]);
    }
    plot.series.push_back(s);
  }
  if (sc.track.waypoints.size() >= 2) {
    Series legs;
    legs.label = "track to keep (waypoints)";
    legs.color = "#2ca02c";
    legs.dashed = true;
    for (const auto& w : sc.track.waypoints) {
      legs.x.push_back(w[1]);
      legs.y.push_back(w[0]);
    }
    plot.series.push_back(legs);
  }
  for (const CurrentGrid& g : sc.environment.current_grids)
    plot.series.push_back(GridOutline(g, "current grid", "#17becf"));
  Series track;
  track.label = "track of midship";
  track.color = "#1f77b4";
  for (const Sample& a : run.history.samples) {
    track.x.push_back(a.y);
    track.y.push_back(a.x);
  }
  plot.series.push_back(track);
  double next = 0;
  for (const Sample& a : run.history.samples) {
    if (a.t + 1e-9 < next && &a != &run.history.samples.back()) continue;
    Series o = ShipOutline(a, L, B);
    for (double& v : o.x) v *= L;
    for (double& v : o.y) v *= L;
    plot.series.push_back(o);
    next = a.t + 60;
  }
  return RenderSvg(plot, 900, 700);
}

// Time histories of the margins: under-keel clearance, bank clearance, speed.
std::string HistorySvg(const ScenarioRun& run, const std::string& title) {
  Plot plot;
  plot.title = title;
  plot.x_label = "time [s]";
  plot.y_label = "clearance [m], speed [kn]";
  plot.legend_below = true;
  Series ukc, bank, speed;
  ukc.label = "under-keel clearance [m]";
  bank.label = "bank clearance [m]";
  speed.label = "speed [kn]";
  speed.dashed = true;
  for (std::size_t i = 0; i < run.history.samples.size(); ++i) {
    const Sample& a = run.history.samples[i];
    const WaterSample& w = run.water[i];
    if (std::isfinite(w.under_keel)) {
      ukc.x.push_back(a.t);
      ukc.y.push_back(w.under_keel);
    }
    if (std::isfinite(w.bank_clearance)) {
      bank.x.push_back(a.t);
      bank.y.push_back(w.bank_clearance);
    }
    speed.x.push_back(a.t);
    speed.y.push_back(std::hypot(a.u, a.v) / kKnot);
  }
  for (Series* s : {&ukc, &bank, &speed})
    if (!s->x.empty()) plot.series.push_back(*s);
  return RenderSvg(plot, 900, 500);
}

// The disturbances of a scenario, for its JSON.
nlohmann::json EnvironmentJson(const Environment& env) {
  nlohmann::json j;
  j["current_grids"] = env.current_grids.size();
  if (!env.wind.calm()) {
    const Wind& w = env.wind;
    if (!w.history_time.empty()) {
      j["wind"] = {{"history_samples", w.history_time.size()}};
    } else {
      j["wind"] = {{"speed_m_s", w.speed},
                   {"from_deg", w.from / kDeg},
                   {"gusts", GustSpectrumName(w.gusts.kind)},
                   {"seed", w.seed}};
    }
  }
  if (!env.waves.calm()) {
    const Waves& w = env.waves;
    if (w.kind == Waves::Kind::kRegular) {
      j["waves"] = {
          {"regular_height_m", w.height}, {"period_s", w.period}, {"from_deg", w.from / kDeg}};
    } else {
      const char* names[] = {"ittc", "jonswap", "table"};
      j["waves"] = {{"spectrum", names[static_cast<int>(w.spectrum.kind)]},
                    {"significant_height_m", w.spectrum.Hs},
                    {"peak_period_s", w.spectrum.Tp},
                    {"from_deg", w.from / kDeg},
                    {"components", w.components},
                    {"seed", w.seed}};
    }
  }
  return j;
}

}  // namespace

std::string ShortestNumber(double v) {
  char b[32];
  const std::to_chars_result r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

std::string ScenarioCsv(const ScenarioRun& run, bool exact) {
  std::ostringstream os;
  os << "t_s,x_m,y_m,psi_deg,u_m_s,v_m_s,r_deg_s,delta_deg,rudder_command_deg,n_rpm,phi_deg,"
        "depth_m,under_keel_m,squat_m,Fnh,bank_clearance_m,y_B\n";
  // Deep water, no bank: empty.
  const auto num = [exact](double v) {
    if (!std::isfinite(v)) return std::string();
    if (exact) return ShortestNumber(v);
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return std::string(b);
  };
  for (std::size_t i = 0; i < run.history.samples.size(); ++i) {
    const Sample& s = run.history.samples[i];
    const WaterSample& w = run.water[i];
    for (double v : {s.t, s.x, s.y, s.psi / kDeg, s.u, s.v, s.r / kDeg, s.delta / kDeg,
                     s.rudder_command / kDeg, s.n * 60, s.phi / kDeg})
      os << num(v) << ",";
    os << num(w.depth) << "," << num(w.under_keel) << "," << num(w.squat) << "," << num(w.Fnh)
       << "," << num(w.bank_clearance) << "," << num(w.y_B) << "\n";
  }
  return os.str();
}

std::vector<std::array<double, 4>> DepthContourSegments(const DepthGrid& g, double level) {
  std::vector<std::array<double, 4>> s;
  const auto add = [&](double x0, double y0, double x1, double y1) {
    s.push_back({x0, y0, x1, y1});
  };
  for (int i = 0; i + 1 < g.nx; ++i) {
    for (int j = 0; j + 1 < g.ny; ++j) {
      // Corners counter-clockwise: (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1).
      const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
      double px[4], py[4];
      int n = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        const double ha = g.h[static_cast<std::size_t>(ci[a]) * g.ny + cj[a]] - level;
        const double hb = g.h[static_cast<std::size_t>(ci[b]) * g.ny + cj[b]] - level;
        if ((ha < 0) == (hb < 0)) continue;
        const double f = ha / (ha - hb);
        px[n] = g.x0 + g.dx * (ci[a] + f * (ci[b] - ci[a]));
        py[n] = g.y0 + g.dy * (cj[a] + f * (cj[b] - cj[a]));
        ++n;
      }
      if (n == 4) {
        // A saddle: the cell centre's side (the mean of the corners, as the bilinear depth
        // there) says which crossings join.
        double centre = 0;
        for (int e = 0; e < 4; ++e) centre += g.h[static_cast<std::size_t>(ci[e]) * g.ny + cj[e]];
        const bool c1_side = g.h[static_cast<std::size_t>(ci[1]) * g.ny + cj[1]] < level;
        if ((centre / 4 < level) == c1_side) {
          add(px[3], py[3], px[0], py[0]);
          add(px[1], py[1], px[2], py[2]);
        } else {
          add(px[0], py[0], px[1], py[1]);
          add(px[2], py[2], px[3], py[3]);
        }
      } else if (n == 2) {
        add(px[0], py[0], px[1], py[1]);
      }
    }
  }
  return s;
}

ScenarioSetup SetUpScenario(const std::string& scenario_path, const std::string* scenario_text,
                            const po::variables_map& vm) {
  ScenarioSetup setup;
  setup.file = scenario_text ? ParseScenarioFile(*scenario_text, scenario_path)
                             : ReadScenarioFile(scenario_path);
  ScenarioFile& sf = setup.file;
  setup.ship = LoadShipFrom(sf.scenario.ship, vm);
  ShipFile& ship = setup.ship;
  ResolveThrusters(sf, ship.ship);
  Scenario& sc = sf.scenario;
  const Particulars& p = ship.ship.particulars;
  Environment& env = sc.environment;
  std::vector<std::string>& warnings = setup.warnings;
  warnings = ship.warnings;
  setup.ship_warnings = warnings.size();
  if (!env.deep()) {
    env.depth_factors = ShallowWaterTable(p);
    double shallowest = env.depth;
    for (const DepthGrid& g : env.grids)
      for (double h : g.h) shallowest = std::min(shallowest, h);
    if (std::isfinite(env.depth) && !(p.d / env.depth <= env.depth_factors.max_d_over_h()))
      throw InputError(sf.path, 0, 0, "environment.depth",
                       "the water depth " + std::to_string(env.depth) +
                           " m is less than 1.01 times the ship's draught " + std::to_string(p.d) +
                           " m: she would be aground");
    if (p.d / shallowest > kShallowWaterMaxDraughtDepthRatio)
      warnings.push_back(
          "shallow water: somewhere h/d < 1.2, beyond the shallow-water factors' "
          "data: extrapolated there");
  }
  try {
    if (!env.waves.calm() && ship.ship.wave_drift.empty()) {
      CompleteWaveDrift(ship, sc.initial.u > 0 ? sc.initial.u : ship.approach_speed);
      warnings.push_back(ship.warnings.back());
    }
    if (!env.waves.calm()) CheckWaves(env.waves, ship, "environment.waves", 1);
  } catch (const UsageError& e) {
    throw InputError(sf.path, 0, 0, "environment.waves", e.what());
  }
  if (!env.wind.calm() && !ship.ship.wind.given())
    throw InputError(sf.path, 0, 0, "environment.wind",
                     "the scenario has wind but the ship file " + ship.path +
                         " has no wind section (the ship's above-water areas)");
  setup.model = std::make_unique<MmgModel<double>>(ship.ship, env);
  const MmgModel<double>& model = *setup.model;
  // Calm water (depth and current kept) for the revolutions of the initial speed and the
  // course-keeping reference.
  Environment calm_env = env;
  calm_env.wind = Wind();
  calm_env.waves = Waves();
  setup.calm = std::make_unique<MmgModel<double>>(ship.ship, calm_env);
  const MmgModel<double>& calm = *setup.calm;
  if (!env.waves.calm() && model.wave_energy_outside_table() > 0.05)
    warnings.push_back("waves: " + Fixed(100 * model.wave_energy_outside_table(), 1, 1) +
                       " % of the sea's variance lies outside the drift table's wave lengths "
                       "(coefficients held at the table's ends)");
  if (!env.banks.empty()) {
    const BankHull& bh = model.bank_hull();
    // The depth where she starts (deep water is beyond the tests' h/T <= 2 too).
    State<double> x0 = State<double>::Zero();
    x0[kX] = sc.initial.x;
    x0[kY] = sc.initial.y;
    if (!bh.InRange(model.DepthAt(x0)))
      warnings.push_back(
          "bank effect: the ship is outside the range of Vantorre et al. (2003)'s tests "
          "(0.56 < C_B < 0.84, 6.0 < L/B < 7.3, 2.6 < B/T < 3.0, 17.8 < L/T < 21.5, "
          "1.07 < h/T <= 2): its coefficients are those of the nearest tested hull");
  }
  // Revolutions at the start: given, else those that hold the initial surge speed.
  double& n0 = setup.initial_n;
  std::string& n0_source = setup.initial_n_source;
  n0_source = "given";
  if (sc.initial.n) {
    n0 = *sc.initial.n;
  } else if (sc.initial.u > 0) {
    n0 = SelfPropulsionRevolutions(calm, sc.initial.u, sc.initial.x, sc.initial.y);
    n0_source = "self-propulsion at the initial speed";
  } else {
    n0_source = "at rest: stopped";
  }
  // The revolutions the telegraph's fractions refer to: the engine's rated, else the ship file's
  // service revolutions taken as full ahead.
  double& rated_n = setup.rated_n;
  if (model.engine_driven())
    rated_n = ship.ship.engine->rated_n;
  else if (ship.propeller_revolutions)
    rated_n = *ship.propeller_revolutions / ship.ship.telegraph.full_ahead;
  for (const ScenarioOrder& order : sc.orders)
    if (order.kind == ScenarioOrder::Kind::kTelegraph && !(rated_n > 0))
      throw InputError(sf.path, order.line, 0, "telegraph",
                       "a telegraph order needs the ship's rated revolutions: give the ship an "
                       "engine or service.propeller_revolutions, or order revolutions");
  // A waypoint is found where a step ends inside it: one smaller than half a step's run can be
  // passed through unseen.
  {
    const double U_ref = ScenarioReferenceSpeed(model, sc);
    const double dt = ScenarioTimeStep(model, sc);
    for (const ScenarioOrder& order : sc.orders)
      if (order.when.kind == OrderTrigger::Kind::kNear && order.when.radius < 0.5 * U_ref * dt)
        warnings.push_back("the waypoint radius at scenario line " + std::to_string(order.line) +
                           " is less than half a step's run (" + std::to_string(U_ref * dt) +
                           " m): it may be passed unseen; give a larger radius or time_step");
  }
  if (!model.engine_driven() && !sc.orders.empty())
    warnings.push_back("the revolutions change at once to each order (no engine model)");
  return setup;
}

namespace {

// The report of one scenario run: what happened, its figures, the ship's model.
std::string ScenarioHtml(const ScenarioSetup& setup, const ScenarioRun& run,
                         const std::vector<Figure>& figures, const std::string& summary_text,
                         const std::vector<std::string>& warnings) {
  const Scenario& sc = setup.file.scenario;
  std::ostringstream os;
  os << HtmlPageStart(setup.ship.name + ": " + sc.name) << "<h1>" << EscapeXml(sc.name)
     << "</h1>\n<p>" << EscapeXml(sc.description) << "</p>\n<p>Scenario file <code>"
     << EscapeXml(setup.file.path) << "</code>, ship <b>" << EscapeXml(setup.ship.name)
     << "</b> (<code>" << EscapeXml(setup.ship.path) << "</code>); initial revolutions "
     << Fixed(setup.initial_n, 60, 1) << " rpm (" << EscapeXml(setup.initial_n_source)
     << "). End: <b>" << EscapeXml(run.end_reason)
     << "</b> at t = " << Fixed(run.history.samples.back().t, 1, 1) << " s.</p>\n";
  if (!warnings.empty()) {
    os << "<p><b>Warnings</b> (formulas beyond their validity, assumptions):</p>\n<ul>\n";
    for (const std::string& w : warnings) os << "<li>" << EscapeXml(w) << "</li>\n";
    os << "</ul>\n";
  }
  os << "<h2>Summary</h2>\n<pre>" << EscapeXml(summary_text) << "</pre>\n";
  os << "<h2>Events</h2>\n<table id=\"events\"><tr><th>t [s]</th><th>what</th></tr>\n";
  for (const ScenarioEvent& ev : run.events)
    os << "<tr><td>" << Fixed(ev.t, 1, 1) << "</td><td style=\"text-align:left\">"
       << EscapeXml(ev.what) << "</td></tr>\n";
  os << "</table>\n<h2>Figures</h2>\n";
  for (const Figure& f : figures)
    os << "<figure><img src=\"" << EscapeXml(f.file) << "\" alt=\"" << EscapeXml(f.caption)
       << "\"><figcaption>" << EscapeXml(f.caption) << "</figcaption></figure>\n";
  os << ProvenanceHtml(setup.ship)
     << "<p>Time history: history.csv beside this page; indices: summary.json. mmgkit "
     << MMGKIT_VERSION << ".</p>\n</body></html>\n";
  return os.str();
}

}  // namespace

int ScenarioCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit run SCENARIO [options]\nrun a scenario file: a ship in shallow water, channels, with "
      "thrusters, tugs and timed or conditional orders (docs/scenario_file.md)",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("scenario", po::value<std::string>(),
      "scenario file (YAML, mmgkit-scenario/1) or a bundled one: canal_transit, berthing, "
      "car_carrier_beam_wind, tanker_course_keeping, tanker_port_entry");
  add("history-svg", po::value<std::string>(),
      "write the under-keel and bank clearances and the speed against time as SVG");
  add("statistics-from", po::value<double>(),
      "start of the course-keeping statistics [s] (default: the autopilot's first step plus a "
      "tenth of the window, to leave out the transient)");
  add("statistics-to", po::value<double>(),
      "end of the course-keeping statistics [s] (default: the first order after the autopilot's "
      "that changes the engine, thrusters or tugs, else the end of the run)");
  add("report", po::value<std::string>(),
      "write an HTML report into this folder (created): the chart, the time histories, the "
      "clearances, the events and the ship's coefficients with their provenance");
  add("exact",
      "write the --csv numbers as the shortest text that reads back as the same double, for "
      "byte comparisons (a replayed `mmgkit serve` log against its /api/history.csv)");
  o.add(OutputOptions()).add(EstimationOptions());
  const auto parsed = ParseOrHelp(args, o, "scenario");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("scenario")) throw UsageError("missing SCENARIO (a scenario file)");
  const std::string scenario_path =
      ResolveBundled(vm["scenario"].as<std::string>(), "scenarios", "scenario");
  const bool has_from = vm.count("statistics-from") > 0, has_to = vm.count("statistics-to") > 0;
  if (has_from && has_to &&
      !(vm["statistics-from"].as<double>() < vm["statistics-to"].as<double>()))
    throw UsageError("--statistics-from must come before --statistics-to");
  const Capture* capture = CurrentCapture();
  ScenarioSetup setup = SetUpScenario(
      scenario_path,
      capture && capture->scenario_path == scenario_path ? &capture->scenario_text : nullptr, vm);
  const ScenarioFile& sf = setup.file;
  const ShipFile& ship = setup.ship;
  const Scenario& sc = sf.scenario;
  const Particulars& p = ship.ship.particulars;
  const Environment& env = sc.environment;
  const MmgModel<double>& model = *setup.model;
  const MmgModel<double>& calm = *setup.calm;
  const double n0 = setup.initial_n, rated_n = setup.rated_n;
  const std::string& n0_source = setup.initial_n_source;
  std::vector<std::string> warnings = setup.warnings;

  const ScenarioRun run = SimulateScenario(model, sc, n0, rated_n);
  if (Capture* c = CurrentCapture(); c && c->keep_history) c->history = run.history;
  const Extremes e = FindExtremes(run);
  const Sample& last = run.history.samples.back();

  nlohmann::json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sf.path;
  j["ship"] = ship.name;
  j["ship_file"] = ship.path;
  j["end"] = run.end_reason;
  j["duration_s"] = last.t;
  j["initial_revolutions_rpm"] = n0 * 60;
  j["initial_revolutions_from"] = n0_source;
  j["current_north_m_s"] = env.current_north;
  j["current_east_m_s"] = env.current_east;
  nlohmann::json events = nlohmann::json::array();
  for (const ScenarioEvent& ev : run.events) events.push_back({{"t_s", ev.t}, {"what", ev.what}});
  j["events"] = events;
  // A value, or null where there is none (deep water, no bank). Not the C library's finite(),
  // which a name looked up before a lambda of that name would find: it printed 0 or 1 here.
  const auto finite = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  j["min_under_keel_clearance_m"] = finite(e.min_ukc);
  j["min_under_keel_clearance_t_s"] =
      std::isfinite(e.min_ukc) ? nlohmann::json(e.t_ukc) : nlohmann::json(nullptr);
  j["max_squat_m"] = e.max_squat;
  j["max_depth_froude_number"] = e.max_Fnh;
  j["min_bank_clearance_m"] = finite(e.min_clearance);
  j["min_bank_clearance_t_s"] =
      std::isfinite(e.min_clearance) ? nlohmann::json(e.t_clearance) : nlohmann::json(nullptr);
  j["max_heel_deg"] = e.max_heel / kDeg;
  j["final"] = {{"x_m", last.x},
                {"y_m", last.y},
                {"heading_deg", last.psi / kDeg},
                {"speed_m_s", std::hypot(last.u, last.v)}};
  j["environment"] = EnvironmentJson(env);
  std::string keeping_text;
  if (run.autopilot.size() >= 2) {
    const double t0 = run.autopilot.front().t;
    // The operating point holds until the engine, a thruster or a tug is ordered again.
    double t1 = run.autopilot.back().t;
    for (const ScenarioEvent& ev : run.events)
      if (ev.t > t0 && ev.what.rfind("autopilot", 0) != 0 && ev.what.rfind("track", 0) != 0) {
        t1 = std::min(t1, ev.t);
        break;
      }
    const double to = vm.count("statistics-to") ? vm["statistics-to"].as<double>() : t1;
    const double from =
        vm.count("statistics-from") ? vm["statistics-from"].as<double>() : t0 + 0.1 * (to - t0);
    CourseKeepingStatistics k;
    bool ok = true;
    try {
      k = AnalyzeCourseKeeping(run.autopilot, from, to, 0.2 * kDeg);
    } catch (const std::invalid_argument& e) {
      ok = false;
      warnings.push_back(std::string("no course-keeping statistics: ") + e.what() +
                         " (--statistics-from, --statistics-to)");
    }
    // Reference: straight running in calm water at the window's start: its revolutions, heading
    // and place (depth and current there).
    const Sample* at = &run.history.samples.front();
    for (const Sample& smp : run.history.samples)
      if (smp.t <= from) at = &smp;
    const double n_ref = at->n;
    const SteadyStraight ref =
        ok ? SolveSteadyStraight(calm, n_ref, at->psi, std::max(std::hypot(at->u, at->v), 0.1),
                                 false, nullptr, at->x, at->y)
           : SteadyStraight();
    if (ok) {
      double ref_power = std::numeric_limits<double>::quiet_NaN();
      if (ref.found && ship.ship.torque_given) {
        State<double> x = State<double>::Zero();
        x[kX] = at->x;
        x[kY] = at->y;
        x[kPsi] = at->psi;
        x[kU] = ref.u;
        x[kV] = ref.v;
        x[kDelta] = ref.rudder;
        x[kN] = x[kN2] = n_ref;
        const Controls c(ref.rudder, n_ref);
        const ForceBreakdown<double> f = calm.Forces(x, c);
        ref_power = 0;
        for (int shaft = 0; shaft < (ship.ship.arrangement.twin_screw() ? 2 : 1); ++shaft)
          ref_power += 2 * kPi * n_ref * f.propeller_torque[shaft];
      }
      nlohmann::json ck = {{"from_s", from},
                           {"to_s", from + k.duration},
                           {"mean_heading_error_deg", k.mean_heading_error / kDeg},
                           {"rms_heading_error_deg", k.rms_heading_error / kDeg},
                           {"max_heading_error_deg", k.max_heading_error / kDeg},
                           {"mean_rudder_deg", k.mean_rudder / kDeg},
                           {"rms_rudder_deg", k.rms_rudder / kDeg},
                           {"rudder_movements_per_hour", k.rudder_movements_per_hour},
                           {"rudder_movement_threshold_deg", 0.2},
                           {"mean_speed_kn", k.mean_speed / kKnot},
                           {"mean_power_kW", finite(k.mean_power / 1e3)}};
      char buf[400];
      std::snprintf(buf, sizeof buf,
                    "  course keeping from t = %.0f to %.0f s: heading error mean %.2f, rms %.2f, "
                    "max %.2f deg; rudder mean %.2f, rms %.2f deg, %.0f movements/h; mean speed "
                    "%.2f kn\n",
                    from, from + k.duration, k.mean_heading_error / kDeg,
                    k.rms_heading_error / kDeg, k.max_heading_error / kDeg, k.mean_rudder / kDeg,
                    k.rms_rudder / kDeg, k.rudder_movements_per_hour, k.mean_speed / kKnot);
      keeping_text = buf;
      if (ref.found && n_ref > 0) {
        ck["calm_speed_kn"] = ref.speed() / kKnot;
        ck["speed_loss_kn"] = (ref.speed() - k.mean_speed) / kKnot;
        std::snprintf(buf, sizeof buf,
                      "  against calm water at the revolutions, place and heading of the window's "
                      "start (%.1f rpm, %.2f kn): speed loss %.2f kn\n",
                      n_ref * 60, ref.speed() / kKnot, (ref.speed() - k.mean_speed) / kKnot);
        keeping_text += buf;
        if (std::isfinite(ref_power) && std::isfinite(k.mean_power)) {
          ck["calm_power_kW"] = ref_power / 1e3;
          ck["added_power_percent"] = 100 * (k.mean_power / ref_power - 1);
          std::snprintf(buf, sizeof buf,
                        "  propeller power %.0f kW against %.0f kW in calm water: %+.1f %%\n",
                        k.mean_power / 1e3, ref_power / 1e3, 100 * (k.mean_power / ref_power - 1));
          keeping_text += buf;
        } else {
          ck["added_power_percent"] = nullptr;
          ck["power_note"] = "the ship file has no propeller_torque (K_Q): power not known";
          keeping_text += "  power not known: the ship file has no propeller_torque (K_Q)\n";
        }
      } else {
        ck["calm_reference"] =
            "none: " + (n_ref > 0 ? ref.why : std::string("the shaft is stopped"));
      }
      if (!std::isnan(k.rms_cross_track)) {
        ck["mean_cross_track_m"] = k.mean_cross_track;
        ck["rms_cross_track_m"] = k.rms_cross_track;
        ck["max_cross_track_m"] = k.max_cross_track;
        std::snprintf(buf, sizeof buf, "  cross-track error mean %.1f, rms %.1f, max %.1f m\n",
                      k.mean_cross_track, k.rms_cross_track, k.max_cross_track);
        keeping_text += buf;
      }
      j["course_keeping"] = ck;
    }
  }
  if (e.max_Fnh > 0.7)
    warnings.push_back("depth Froude number above 0.7: the squat formulas are outside their range");
  j["warnings"] = warnings;

  std::ostringstream text;
  text << sc.name << " (" << ship.name << ")\n";
  for (const ScenarioEvent& ev : run.events)
    text << "  " << Fixed(ev.t, 1, 1) << " s  " << ev.what << "\n";
  text << "  end: " << run.end_reason << " at t = " << Fixed(last.t, 1, 1) << " s\n";
  if (std::isfinite(e.min_ukc))
    text << "  minimum under-keel clearance " << Fixed(e.min_ukc, 1, 2)
         << " m at t = " << Fixed(e.t_ukc, 1, 0) << " s (squat up to " << Fixed(e.max_squat, 1, 2)
         << " m)\n";
  if (std::isfinite(e.min_clearance))
    text << "  minimum bank clearance " << Fixed(e.min_clearance, 1, 1)
         << " m at t = " << Fixed(e.t_clearance, 1, 0) << " s\n";
  text << keeping_text;
  for (const std::string& w : warnings) text << "  warning: " << w << "\n";

  OutputSet out;
  if (vm.count("csv"))
    out.Add(vm["csv"].as<std::string>(), ScenarioCsv(run, vm.count("exact") > 0));
  if (vm.count("svg"))
    out.Add(vm["svg"].as<std::string>(),
            Svg(run, sc, p.L_pp, p.B, ship.name + ": " + sc.name, p.d));
  if (vm.count("history-svg"))
    out.Add(vm["history-svg"].as<std::string>(),
            HistorySvg(run, ship.name + ": " + sc.name + ", clearances"));
  if (vm.count("report")) {
    const std::string dir = vm["report"].as<std::string>() + "/";
    std::filesystem::create_directories(dir);
    const std::string title = ship.name + ": " + sc.name;
    std::vector<Figure> figures = {
        {"chart.svg", "the track of midship with the ship's outline, banks and depth contours"}};
    out.Add(dir + "chart.svg", Svg(run, sc, p.L_pp, p.B, title, p.d));
    Run as_run;  // the history in the report's time-history figure
    as_run.title = sc.name;
    as_run.history = run.history;
    out.Add(dir + "histories.svg",
            HistoriesSvg({&as_run}, ship.name,
                         {"speed", "heading", "rate of turn", "rudder", "roll", "propeller"}));
    figures.push_back({"histories.svg",
                       "speed, heading, rate of turn, rudder angle, heel (with a roll model) "
                       "and propeller revolutions against time"});
    if (std::isfinite(e.min_ukc) || std::isfinite(e.min_clearance)) {
      out.Add(dir + "clearances.svg", HistorySvg(run, title + ", clearances"));
      figures.push_back({"clearances.svg", "under-keel and bank clearances against time"});
    }
    out.Add(dir + "history.csv", ScenarioCsv(run, false));
    out.Add(dir + "summary.json",
            j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    out.Add(dir + "report.html", ScenarioHtml(setup, run, figures, text.str(), warnings));
  }
  CommitWithSummary(vm, out, j, text.str());
  const bool json_out = vm.count("json") && vm["json"].as<std::string>() == "-";
  if (vm.count("report") && !json_out && !CurrentCapture())
    std::cout << "wrote " << vm["report"].as<std::string>() << "/report.html\n";
  return 0;
}

}  // namespace mmgkit::app::cli
