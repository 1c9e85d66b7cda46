#include "mmgkit/app/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "format.h"
#include "mmgkit/app/svg_plot.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/simulate/model.h"
#include "mmgkit/simulate/self_propulsion.h"

namespace mmgkit::app {
namespace {

constexpr double kDeg = kPi / 180;
constexpr double kKnot = 1852.0 / 3600.0;

using format::Fixed;
using format::Opt;

const char* SideName(int side) { return side > 0 ? "starboard" : "port"; }

}  // namespace

const char* const kInstantRevolutions =
    "the revolutions change at once to the order (no engine model): the stopping distance is "
    "optimistic; give an engine (ship file or --engine TYPE) for the crash-astern sequence";

Revolutions ApproachRevolutions(const ShipFile& file, const MmgModel<double>& model, double speed,
                                std::optional<double> given) {
  if (given) return {*given, "given"};
  // The file's revolutions are those of its approach speed in deep water.
  if (file.propeller_revolutions && model.environment().deep() &&
      std::abs(speed - file.approach_speed) <= 1e-9 * speed)
    return {*file.propeller_revolutions, "ship file"};
  return {SelfPropulsionRevolutions(model, speed), "self-propulsion"};
}

void AddEnvironmentToRun(Run& run, const RunContext& c) {
  const double lambda = c.scale > 0 ? c.scale : 1;  // notes in full-scale values
  if (std::isfinite(c.depth)) {
    double U = 0;
    for (const Sample& s : run.history.samples) U = std::max(U, std::hypot(s.u, s.v));
    const Squat sq = SquatAt(c.displacement, c.L, c.B, c.d, c.depth, U, BankDistances());
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "least under-keel clearance %.2f m: depth %.4g m less draught %.4g m and squat "
                  "%.2f m at the run's highest speed %.2f m/s (ICORELS, Fnh %.2f%s)%s",
                  lambda * (c.depth - c.d - sq.max_squat), lambda * c.depth, lambda * c.d,
                  lambda * sq.max_squat, U * std::sqrt(lambda), sq.Fnh,
                  sq.Fnh > 0.7 ? ", beyond the formula's 0.7" : "",
                  lambda != 1 ? " (full scale)" : "");
    run.notes.push_back(buf);
  }
  if (c.current_north != 0 || c.current_east != 0) {
    for (Sample& s : run.history.samples) {
      s.x += c.current_north * s.t;
      s.y += c.current_east * s.t;
    }
    run.notes.push_back(
        "in a uniform current: the indices are through the water (the motion relative to the "
        "water is that of calm water); the trajectory (CSV, SVG) is over ground");
  }
}

std::vector<Run> SimulateStandardSet(const MmgModel<double>& model, const Approach& approach,
                                     const Integration& integration, const RunContext& c) {
  std::vector<Run> runs;
  for (int side : {-1, +1}) {
    TurningCircle turn;
    turn.side = side;
    turn.pull_out = true;
    const std::string name = side > 0 ? "starboard" : "port";
    runs.push_back(AnalyzeRun("turn_35_" + name, "35 deg turn to " + name,
                              SimulateTurningCircle(model, approach, turn, integration), false, 0,
                              c.L, c.max_rudder, c.imo));
  }
  for (double angle : {10.0, 20.0})
    for (int side : {-1, +1}) {
      ZigZag z;
      z.rudder = z.check = angle * kDeg;
      z.first_side = side;
      const std::string name = side > 0 ? "starboard" : "port";
      const std::string a = std::to_string(static_cast<int>(angle));
      runs.push_back(AnalyzeRun("zigzag_" + a + "_" + name + "_first",
                                a + "/" + a + " zig-zag, " + name + " first",
                                SimulateZigZag(model, approach, z, integration), true, z.check, c.L,
                                c.max_rudder, c.imo));
    }
  // Crash stop: full astern by the telegraph table (of the engine's rated revolutions, or of
  // those the approach implies at 85 % MCR), rudder amidships.
  {
    EngineOrder e;
    const double rated = c.telegraph_n > 0 ? c.telegraph_n
                         : c.rated_n > 0   ? c.rated_n
                                           : c.n / std::cbrt(0.85);
    e.n = model.ship().telegraph.Order(Telegraph::kFullAstern, rated);
    Run run;
    run.id = "stop_full_astern";
    run.title = "crash stop, full astern";
    run.history = SimulateEngineOrder(model, approach, e, integration);
    run.stopping = AnalyzeStopping(run.history, StoppingOptions{0});
    if (!model.engine_driven()) run.notes.push_back(kInstantRevolutions);
    run.imo = ImoStopping(*run.stopping, c.L, true);
    ApplyConditions(c.imo, run.imo);
    runs.push_back(std::move(run));
  }
  // Spiral: directional stability, no IMO criterion of its own (MSC/Circ.1053).
  {
    Spiral s;
    s.rudders = DefaultSpiralRudders(std::min(25 * kDeg, c.max_rudder));
    Run run;
    run.id = "spiral";
    run.title = "spiral";
    run.history = SimulateSpiral(model, approach, s, integration);
    run.spiral = AnalyzeSpiral(run.history, c.L);
    runs.push_back(std::move(run));
  }
  for (Run& run : runs) AddEnvironmentToRun(run, c);
  return runs;
}

ImoOverall AddStandardSetOutputs(const std::vector<Run>& runs, const RunContext& c,
                                 const std::string& dir, OutputSet& out) {
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  nlohmann::json summary;
  summary["mmgkit_version"] = MMGKIT_VERSION;
  summary["conditions"] = ContextJson(c);
  summary["imo_conditions"] = ImoConditionsJson(c.imo);
  summary["runs"] = nlohmann::json::array();
  std::vector<const std::vector<ImoCriterion>*> verdicts;
  std::vector<const Run*> turns;
  std::vector<Figure> figures = {
      {"turning.svg",
       "35 deg turning circles: trajectory of midship to the pull-out (its track is in the CSV, "
       "its rate of turn in the histories), ship outline every 2 L over the first turn"}};
  for (const Run& r : runs) {
    std::ostringstream csv;
    WriteTimeHistoryCsv(csv, r.history);
    out.Add(base + r.id + ".csv", csv.str());
    summary["runs"].push_back(RunJson(r, c.L));
    verdicts.push_back(&r.imo);
    if (r.turning) {
      turns.push_back(&r);
      continue;
    }
    if (r.zigzag) {
      out.Add(base + r.id + ".svg", ZigZagSvg({&r}, c.ship + ": " + r.title));
      figures.push_back({r.id + ".svg", r.title + ": heading change and rudder angle"});
    } else if (r.stopping) {
      out.Add(base + r.id + ".svg", TrajectorySvg({&r}, c.L, c.ship + ": " + r.title, c.B));
      figures.push_back(
          {r.id + ".svg", r.title + ": track of midship, the ship outline every 2 L of track"});
    } else if (r.spiral) {
      out.Add(base + r.id + ".svg", SpiralSvg(r, c.ship + ": " + r.title));
      figures.push_back({r.id + ".svg", r.title + ": steady rate of turn against rudder angle"});
    }
  }
  // Speed, rate of turn, heel and revolutions of the turns and the stop, against time.
  std::vector<const Run*> histories = turns;
  for (const Run& r : runs)
    if (r.stopping) histories.push_back(&r);
  if (!histories.empty()) {
    out.Add(base + "histories.svg", HistoriesSvg(histories, c.ship));
    figures.push_back(
        {"histories.svg",
         "turns and crash stop: speed, rate of turn, heel (with a roll model) and propeller "
         "revolutions against time"});
  }
  const ImoOverall overall = ImoOverallVerdict(verdicts);
  summary["imo_overall"] = ImoOverallJson(overall);
  out.Add(base + "summary.json",
          summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  out.Add(base + "turning.svg",
          TrajectorySvg(turns, c.L, c.ship + ": 35 deg turning circles", c.B));
  out.Add(base + "report.html", HtmlReport(c, runs, figures, ImoOverallText(overall)));
  return overall;
}

ImoConditions MeasuredRunConditions() {
  ImoConditions c;
  c.items.push_back({"standard conditions of the trial", false, false,
                     "a log does not record depth, weather, loading or the speed at 85 % MCR"});
  return c;
}

Run AnalyzeRun(std::string id, std::string title, TimeHistory history, bool zigzag, double check,
               double L, double max_rudder, const ImoConditions& conditions) {
  Run run;
  run.id = std::move(id);
  run.title = std::move(title);
  run.history = std::move(history);
  if (zigzag) {
    run.zigzag = AnalyzeZigZag(run.history, check);
    run.imo = ImoZigZag(*run.zigzag, L, conditions.froude_scale);
  } else {
    run.turning = AnalyzeTurning(run.history, L);
    run.imo = ImoTurning(*run.turning, L, max_rudder);
  }
  ApplyConditions(conditions, run.imo);
  return run;
}

namespace {
nlohmann::json ImoJson(const std::vector<ImoCriterion>& criteria) {
  nlohmann::json imo = nlohmann::json::object();
  for (const ImoCriterion& c : criteria) {
    const bool v = c.evaluated();
    imo[c.name] = {
        {"status", ImoStatusName(c.status)},
        {"value", v ? nlohmann::json(c.value) : nlohmann::json(nullptr)},
        {"limit", c.limit},
        {"pass", v ? nlohmann::json(c.status == ImoStatus::kPass) : nlohmann::json(nullptr)},
        {"margin", v ? nlohmann::json(c.margin()) : nlohmann::json(nullptr)},
        {"unit", c.unit},
        {"reason", c.reason}};
  }
  return imo;
}
}  // namespace

nlohmann::json RunJson(const Run& run, double L) {
  nlohmann::json j;
  j["id"] = run.id;
  j["title"] = run.title;
  j["notes"] = run.notes;
  if (!run.turning && !run.zigzag) {
    j.update(ManoeuvreJson(run, L));
    j["imo"] = ImoJson(run.imo);
    return j;
  }
  const Execute& e = run.turning ? run.turning->execute : run.zigzag->execute;
  j["manoeuvre"] = run.turning ? "turning" : "zigzag";
  j["rudder_deg"] = e.rudder / kDeg;
  j["first_side"] = SideName(e.side);
  j["execute_time_s"] = e.time;
  j["approach_speed_m_s"] = e.speed;
  const std::optional<double> none;
  const TurningIndices* t = run.turning ? &*run.turning : nullptr;
  j["advance_L"] = Opt(t ? t->advance : none, 1 / L);
  j["transfer_L"] = Opt(t ? t->transfer : none, 1 / L);
  j["tactical_diameter_L"] = Opt(t ? t->tactical_diameter : none, 1 / L);
  j["time_to_90_s"] = Opt(t ? t->time_to_90 : none);
  j["time_to_180_s"] = Opt(t ? t->time_to_180 : none);
  j["steady_turning_diameter_L"] = Opt(t ? t->steady_diameter : none, 1 / L);
  j["steady_speed_ratio"] = Opt(t ? t->steady_speed_ratio : none);
  j["steady_r_prime"] = Opt(t ? t->steady_r_prime : none);
  j["pull_out_r_prime"] = Opt(t ? t->pull_out_r_prime : none);
  j["steady_heel_deg"] = Opt(t ? t->steady_heel : none, 1 / kDeg);
  j["max_outward_heel_deg"] = Opt(t ? t->max_outward_heel : none, 1 / kDeg);
  j["steady_revolutions_ratio"] = Opt(t ? t->steady_revolutions_ratio : none);
  const ZigZagIndices* z = run.zigzag ? &*run.zigzag : nullptr;
  nlohmann::json overshoots = nlohmann::json::array();
  if (z)
    for (double o : z->overshoots) overshoots.push_back(o / kDeg);
  j["overshoots_deg"] = overshoots;
  j["check_deg"] = z ? nlohmann::json(z->check / kDeg) : nlohmann::json(nullptr);
  nlohmann::json reversals = nlohmann::json::array();
  if (z)
    for (double r : z->reversal_times) reversals.push_back(r);
  j["reversal_times_s"] = reversals;
  j["time_to_first_check_s"] = Opt(z ? z->time_to_first_check : none);
  j["track_to_first_check_L"] = Opt(z ? z->track_to_first_check : none, 1 / L);
  j["period_s"] = Opt(z ? z->period : none);
  j["imo"] = ImoJson(run.imo);
  return j;
}

nlohmann::json ImoConditionsJson(const ImoConditions& c) {
  nlohmann::json items = nlohmann::json::array();
  for (const ImoCondition& i : c.items)
    items.push_back({{"condition", i.name},
                     {"met", i.known ? nlohmann::json(i.met) : nlohmann::json(nullptr)},
                     {"detail", i.detail}});
  return {{"conditions", items}, {"estimated_model", c.estimated_model}, {"caveat", ImoCaveat(c)}};
}

nlohmann::json ImoOverallJson(const ImoOverall& o) {
  return {{"given", o.given},
          {"pass", o.given ? nlohmann::json(o.pass) : nlohmann::json(nullptr)},
          {"not_evaluated", o.not_evaluated},
          {"failed", o.failed}};
}

std::string ImoOverallText(const ImoOverall& o) {
  std::string s;
  if (o.given) return o.pass ? "PASS: every criterion met" : "FAIL";
  s = "no overall verdict: not evaluated: ";
  for (std::size_t i = 0; i < o.not_evaluated.size(); ++i)
    s += (i ? "; " : "") + o.not_evaluated[i];
  if (!o.failed.empty()) {
    s += "; failed already: ";
    for (std::size_t i = 0; i < o.failed.size(); ++i) s += (i ? ", " : "") + o.failed[i];
  }
  return s;
}

nlohmann::json ContextJson(const RunContext& c) {
  return {
      {"ship", c.ship},
      {"ship_file", c.ship_path},
      {"L_m", c.L},
      {"scale", c.scale},
      {"approach_speed_m_s", c.approach_speed},
      {"approach_speed_kn", c.approach_speed / kKnot},
      {"propeller_rps", c.n},
      {"propeller_rpm", c.n * 60},
      {"propeller_revolutions_from", c.n_source},
      {"shaft", c.shaft},
      {"dt_s", c.dt},
      {"dt_L_over_U", c.dt * c.approach_speed / c.L},
      {"water_depth_m", std::isfinite(c.depth) ? nlohmann::json(c.depth) : nlohmann::json("deep")},
      {"current_north_m_s", c.current_north},
      {"current_east_m_s", c.current_east},
      {"disturbance", c.disturbance},
      {"warnings", c.warnings}};
}

std::string ConditionsText(const RunContext& c) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: L = %.4g m, U0 = %.4g m/s (%.2f kn), n = %.4g rps (%.1f rpm, %s), "
                "dt = %.3g s (%.3g L/U)\n",
                c.ship.c_str(), c.L, c.approach_speed, c.approach_speed / kKnot, c.n, c.n * 60,
                c.n_source.c_str(), c.dt, c.dt * c.approach_speed / c.L);
  std::string out = std::string(buf) + "  shaft: " + c.shaft + "\n";
  if (std::isfinite(c.depth)) {
    std::snprintf(buf, sizeof buf, "  water depth: %.4g m (h/d = %.3g), shallow-water factors\n",
                  c.depth, c.depth / c.d);
    out += buf;
  }
  if (c.current_north != 0 || c.current_east != 0) {
    std::snprintf(buf, sizeof buf,
                  "  current: %.3g m/s towards %.0f deg (uniform): positions over ground\n",
                  std::hypot(c.current_north, c.current_east),
                  std::fmod(std::atan2(c.current_east, c.current_north) / kDeg + 360, 360));
    out += buf;
  }
  if (!c.disturbance.empty()) out += "  " + c.disturbance + "\n";
  return out;
}

std::string RunText(const Run& run, double L, const ImoConditions& conditions) {
  std::ostringstream os;
  os << run.title << "\n";
  if (!run.turning && !run.zigzag) os << ManoeuvreText(run, L);
  for (const std::string& n : run.notes) os << "  note: " << n << "\n";
  if (const TurningIndices* t = run.turning ? &*run.turning : nullptr) {
    os << "  advance            " << Fixed(t->advance, 1 / L, 3) << " L\n"
       << "  transfer           " << Fixed(t->transfer, 1 / L, 3) << " L\n"
       << "  tactical diameter  " << Fixed(t->tactical_diameter, 1 / L, 3) << " L\n"
       << "  time to 90 / 180   " << Fixed(t->time_to_90, 1, 1) << " / "
       << Fixed(t->time_to_180, 1, 1) << " s\n"
       << "  steady diameter    " << Fixed(t->steady_diameter, 1 / L, 3) << " L\n"
       << "  steady U/U0, r'    " << Fixed(t->steady_speed_ratio, 1, 3) << ", "
       << Fixed(t->steady_r_prime, 1, 3) << "\n";
    if (t->pull_out_r_prime)
      os << "  pull-out r'        " << Fixed(t->pull_out_r_prime, 1, 4) << "\n";
    if (t->steady_heel || t->max_outward_heel)
      os << "  heel steady, max   " << Fixed(t->steady_heel, 1 / kDeg, 2) << " deg (+ stbd down), "
         << Fixed(t->max_outward_heel, 1 / kDeg, 2) << " deg outward\n";
    if (t->steady_revolutions_ratio)
      os << "  steady n/n0        " << Fixed(t->steady_revolutions_ratio, 1, 3) << "\n";
  }
  if (const ZigZagIndices* z = run.zigzag ? &*run.zigzag : nullptr) {
    os << "  overshoots         ";
    for (std::size_t i = 0; i < z->overshoots.size(); ++i)
      os << (i ? ", " : "") << Fixed(z->overshoots[i], 1 / kDeg, 2);
    os << " deg\n"
       << "  time to 1st check  " << Fixed(z->time_to_first_check, 1, 1) << " s\n"
       << "  track to 1st check " << Fixed(z->track_to_first_check, 1 / L, 3) << " L\n"
       << "  period             " << Fixed(z->period, 1, 1) << " s\n";
  }
  for (const ImoCriterion& c : run.imo) {
    char buf[160];
    if (c.evaluated())
      std::snprintf(buf, sizeof buf, "  IMO %-24s %7.3f %-3s limit %6.2f  %s (margin %.3f)\n",
                    c.name.c_str(), c.value, c.unit.c_str(), c.limit,
                    c.status == ImoStatus::kPass ? "PASS" : "FAIL", c.margin());
    else
      std::snprintf(buf, sizeof buf, "  IMO %-24s %s: ", c.name.c_str(), ImoStatusName(c.status));
    os << buf << (c.evaluated() ? "" : c.reason + "\n");
  }
  const std::string caveat = ImoCaveat(conditions);
  if (!run.imo.empty() && !caveat.empty()) os << "  IMO verdicts conditional: " << caveat << "\n";
  return os.str();
}

namespace {

struct DisplayUnit {
  const char* name;
  double factor;  // SI value x factor = displayed value
};

DisplayUnit UnitFor(Dimension d) {
  switch (d) {
    case Dimension::kLength:
      return {"m", 1};
    case Dimension::kArea:
      return {"m2", 1};
    case Dimension::kVolume:
      return {"m3", 1};
    case Dimension::kDensity:
      return {"kg/m3", 1};
    case Dimension::kSpeed:
      return {"m/s", 1};
    case Dimension::kAngle:
      return {"deg", 1 / kDeg};
    case Dimension::kAngularRate:
      return {"deg/s", 1 / kDeg};
    case Dimension::kRevolutionRate:
      return {"rpm", 60};
    case Dimension::kTime:
      return {"s", 1};
    case Dimension::kPower:
      return {"kW", 1e-3};
    case Dimension::kTemperature:
      return {"degC", 1};
    case Dimension::kMomentOfInertia:
      return {"kg m2", 1};
    case Dimension::kForce:
      return {"kN", 1e-3};
    case Dimension::kRatio:
      break;
  }
  return {"-", 1};
}

}  // namespace

std::string EstimateTable(const Estimate& e, const ShipFile* other) {
  std::ostringstream os;
  char buf[512];
  os << e.ship.name << ": estimated model\n";
  if (other)
    std::snprintf(buf, sizeof buf, "%-24s %12s %12s %-6s %7s  %s\n", "coefficient", "estimate",
                  "compare", "unit", "ratio", "source");
  else
    std::snprintf(buf, sizeof buf, "%-24s %12s %-6s  %s\n", "coefficient", "value", "unit",
                  "source");
  os << buf;
  Ship<double> s = e.ship.ship;
  Ship<double> o = other ? other->ship : s;
  std::vector<double> theirs;
  o.particulars.Visit([&](const char*, double& v, Dimension, Constraint) { theirs.push_back(v); });
  o.VisitCoefficients(
      [&](const char*, const char*, double& v, Constraint) { theirs.push_back(v); });
  std::size_t i = 0;
  // Printed in the units people use, as ship files state them (angles in degrees).
  const auto row = [&](const std::string& key, double v, Dimension dim) {
    const auto it = e.ship.sources.find(key);
    const std::string src = it == e.ship.sources.end() ? "" : it->second;
    const DisplayUnit u = UnitFor(dim);
    double w = i < theirs.size() ? theirs[i] : 0;
    v *= u.factor;
    w *= u.factor;
    if (other) {
      std::snprintf(buf, sizeof buf, "%-24s %12.5g %12.5g %-6s %7s  %s\n", key.c_str(), v, w,
                    u.name, w != 0 ? Fixed(v / w, 1, 2).c_str() : "-", src.c_str());
    } else {
      std::snprintf(buf, sizeof buf, "%-24s %12.5g %-6s  %s\n", key.c_str(), v, u.name,
                    src.c_str());
    }
    ++i;
    os << buf;
  };
  s.particulars.Visit([&](const char* n, double& v, Dimension dim, Constraint) {
    row(std::string("particulars.") + n, v, dim);
  });
  s.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
    row(std::string(g) + "." + n, v, Dimension::kRatio);
  });
  os << "\nstraight-running resistance (" << e.ship.sources.at("hull.R_0") << ")\n";
  for (const ResistancePoint& p : e.resistance) {
    std::snprintf(buf, sizeof buf, "  %6.2f kn  R_T %10.1f kN  R'_0 %.5f\n", p.speed / kKnot,
                  p.R_T / 1000, p.R_0_prime);
    os << buf;
  }
  for (const std::string& w : e.warnings) os << "warning: " << w << "\n";
  return os.str();
}

std::string SensitivityTable(const SensitivityResult& r, double step) {
  std::vector<SensitivityRow> rows = r.rows;
  const auto size = [](const SensitivityRow& a) {
    return std::max(std::abs(a.delta.tactical_diameter[0]), std::abs(a.delta.tactical_diameter[1]));
  };
  std::sort(rows.begin(), rows.end(),
            [&](const SensitivityRow& a, const SensitivityRow& b) { return size(a) > size(b); });
  const SensitivityIndices& b = r.baseline;
  std::ostringstream os;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "baseline (port / starboard): tactical diameter %.3f / %.3f L, advance %.3f / "
                "%.3f L; 10/10 overshoots, port first %.2f, %.2f deg, starboard first %.2f, "
                "%.2f deg\nper %+.0f %% change of each coefficient (p: port, s: starboard; "
                "zig-zags by their first side):\n"
                "%-24s %10s %8s %8s %8s %8s %8s %8s %8s %8s\n",
                b.tactical_diameter[0], b.tactical_diameter[1], b.advance[0], b.advance[1],
                b.first_overshoot[0], b.second_overshoot[0], b.first_overshoot[1],
                b.second_overshoot[1], step * 100, "coefficient", "value", "dTD p", "dTD s",
                "dAdv p", "dAdv s", "dOS1 p", "dOS1 s", "dOS2 p", "dOS2 s");
  os << buf << std::string(24, ' ') << std::string(11, ' ')
     << "   [L]      [L]      [L]      [L]    [deg]    [deg]    [deg]    [deg]\n";
  for (const SensitivityRow& row : rows) {
    const SensitivityIndices& d = row.delta;
    std::snprintf(buf, sizeof buf,
                  "%-24s %10.4g %+8.4f %+8.4f %+8.4f %+8.4f %+8.3f %+8.3f %+8.3f %+8.3f\n",
                  row.name.c_str(), row.value, d.tactical_diameter[0], d.tactical_diameter[1],
                  d.advance[0], d.advance[1], d.first_overshoot[0], d.first_overshoot[1],
                  d.second_overshoot[0], d.second_overshoot[1]);
    os << buf;
  }
  return os.str();
}

namespace {

// The first sample at which the heading has changed by `change` towards `side` from `psi0`
// (linearly interpolated), or nothing.
std::optional<Sample> HeadingCrossing(const std::vector<Sample>& s, double psi0, int side,
                                      double change) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double a = side * (s[i - 1].psi - psi0), b = side * (s[i].psi - psi0);
    if (a < change && b >= change) {
      const double f = b > a ? (change - a) / (b - a) : 1;
      Sample p = s[i - 1];
      p.x += f * (s[i].x - p.x);
      p.y += f * (s[i].y - p.y);
      p.t += f * (s[i].t - p.t);
      return p;
    }
  }
  return std::nullopt;
}

}  // namespace

// The waterline outline (pointed bow, parallel body, square stern) of a ship of length L and
// beam B at a sample, in plot axes (east / L, north / L), as one closed polyline.
Series ShipOutline(const Sample& a, double L, double B) {
  static const double kShape[][2] = {{0.5, 0},      {0.3, 0.5},    {-0.45, 0.5}, {-0.5, 0.35},
                                     {-0.5, -0.35}, {-0.45, -0.5}, {0.3, -0.5},  {0.5, 0}};
  Series s;
  s.color = "#777";
  const double c = std::cos(a.psi), sn = std::sin(a.psi);
  for (const auto& p : kShape) {
    const double fwd = p[0] * L, stbd = p[1] * B;
    s.x.push_back((a.y + fwd * sn + stbd * c) / L);  // east
    s.y.push_back((a.x + fwd * c - stbd * sn) / L);  // north
  }
  return s;
}

std::string TrajectorySvg(const std::vector<const Run*>& runs, double L, const std::string& title,
                          double beam) {
  Plot plot;
  plot.title = title;
  plot.x_label = "y / L (east)";
  plot.y_label = "x / L (north)";
  plot.equal_aspect = true;
  // A straight stopping track: the legend below, where it hides neither the track's end nor
  // its label.
  plot.legend_below =
      std::none_of(runs.begin(), runs.end(), [](const Run* r) { return r->turning.has_value(); });
  for (const Run* run : runs) {
    Series s;
    s.label = run->title;
    // A turn up to its pull-out (the rudder back amidships after the turn): the pull-out runs
    // off for many ship lengths and would shrink the circles, which are what is read here.
    bool turning = false;
    for (const Sample& a : run->history.samples) {
      turning = turning || (run->turning && a.rudder_command != 0);
      if (turning && a.rudder_command == 0) break;
      s.x.push_back(a.y / L);
      s.y.push_back(a.x / L);
    }
    plot.series.push_back(std::move(s));
    if (!run->turning) {
      const std::vector<Sample>& h = run->history.samples;
      // A stopping track: the outline every 2 L of track from the order, and where she lies
      // dead in the water with the reaches.
      if (beam > 0 && !h.empty()) {
        const double from = run->stopping ? run->stopping->order_time : h.front().t;
        double next = -1;
        for (const Sample& a : h) {
          if (a.t < from) continue;
          if (next < 0) next = a.track;
          if (a.track < next) continue;
          plot.series.push_back(ShipOutline(a, L, beam));
          next = a.track + 2 * L;
        }
      }
      if (run->stopping && run->stopping->time_to_dead_in_water && !h.empty()) {
        const StoppingIndices& st = *run->stopping;
        const double t_dead = st.order_time + *st.time_to_dead_in_water;
        const Sample* dead = &h.back();
        for (const Sample& a : h)
          if (a.t >= t_dead) {
            dead = &a;
            break;
          }
        char buf[128];
        std::snprintf(buf, sizeof buf, "dead in water: head reach %.2f L, track reach %.2f L",
                      st.head_reach.value_or(0) / L, st.track_reach.value_or(0) / L);
        plot.markers.push_back({dead->y / L, dead->x / L, buf});
      }
      continue;
    }
    const TurningIndices& t = *run->turning;
    const Execute& e = t.execute;
    const std::vector<Sample>& h = run->history.samples;
    char buf[96];
    if (const auto p90 = HeadingCrossing(h, e.heading, e.side, 0.5 * kPi); p90 && t.advance) {
      std::snprintf(buf, sizeof buf, "advance %.2f L, transfer %.2f L", *t.advance / L,
                    t.transfer.value_or(0) / L);
      plot.markers.push_back({p90->y / L, p90->x / L, buf, e.side});
    }
    if (const auto p180 = HeadingCrossing(h, e.heading, e.side, kPi); p180 && t.tactical_diameter) {
      std::snprintf(buf, sizeof buf, "tactical diameter %.2f L", *t.tactical_diameter / L);
      plot.markers.push_back(
          {p180->y / L, p180->x / L, buf, 0});  // away from the edge: at the widest point
    }
    // The outline every 2 L of track over the first full turn.
    if (beam > 0) {
      double next = e.track;
      for (const Sample& a : h) {
        if (e.side * (a.psi - e.heading) > 2 * kPi) break;
        if (a.track < next) continue;
        plot.series.push_back(ShipOutline(a, L, beam));
        next = a.track + 2 * L;
      }
    }
  }
  return RenderSvg(plot);
}

std::string ZigZagSvg(const std::vector<const Run*>& runs, const std::string& title) {
  Plot plot;
  plot.title = title;
  plot.x_label = "time [s]";
  plot.y_label = "heading change, rudder angle [deg]";
  plot.legend_below = true;  // over the plot it would hide an overshoot, the value judged
  double t_end = 0, check = 0;
  for (const Run* run : runs) {
    const double psi0 = run->zigzag ? run->zigzag->execute.heading : 0;
    Series heading, rudder;
    heading.label = run->title + ": heading change";
    rudder.label = run->title + ": rudder angle";
    rudder.dashed = true;
    for (const Sample& a : run->history.samples) {
      heading.x.push_back(a.t);
      heading.y.push_back((a.psi - psi0) / kDeg);
      rudder.x.push_back(a.t);
      rudder.y.push_back(a.delta / kDeg);
    }
    if (!run->history.samples.empty()) t_end = std::max(t_end, run->history.samples.back().t);
    plot.series.push_back(std::move(heading));
    plot.series.push_back(std::move(rudder));
    if (!run->zigzag) continue;
    // Each overshoot marked at its heading extreme (between a reversal and the next).
    const ZigZagIndices& z = *run->zigzag;
    check = std::max(check, z.check);
    const std::vector<Sample>& h = run->history.samples;
    int side = z.execute.side;
    for (std::size_t k = 0; k < z.overshoots.size() && k < z.reversal_times.size(); ++k) {
      const double from = z.reversal_times[k];
      const double to = k + 1 < z.reversal_times.size() ? z.reversal_times[k + 1] : t_end + 1;
      const Sample* best = nullptr;
      for (const Sample& a : h)
        if (a.t >= from && a.t <= to && (!best || side * a.psi > side * best->psi)) best = &a;
      if (best) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "overshoot %zu: %.1f deg", k + 1, z.overshoots[k] / kDeg);
        plot.markers.push_back({best->t, (best->psi - psi0) / kDeg, buf});
      }
      side = -side;
    }
  }
  // The check angle each way, the lines the overshoots are measured from.
  if (check > 0)
    for (int sign : {+1, -1}) {
      Series line;
      line.color = "#999";
      line.dashed = true;
      line.label = sign > 0 ? "check angle +/-" + Fixed(check, 1 / kDeg, 0) + " deg" : "";
      line.x = {0, t_end};
      line.y = {sign * check / kDeg, sign * check / kDeg};
      plot.series.push_back(std::move(line));
    }
  return RenderSvg(plot);
}

std::string ProvenanceHtml(const ShipFile& f) {
  std::ostringstream os;
  const auto source = [&](const std::string& key) {
    const auto it = f.sources.find(key);
    return it == f.sources.end() ? std::string("not stated") : it->second;
  };
  char buf[64];
  os << "<h2>Particulars</h2>\n";
  if (!f.loading_condition.empty())
    os << "<p>Loading condition: " << EscapeXml(f.loading_condition) << ".</p>\n";
  os << "<table id=\"particulars\"><tr><th>particular</th><th>value</th><th>unit</th>"
        "<th>source</th></tr>\n";
  Ship<double> ship = f.ship;  // Visit takes mutable references
  ship.particulars.Visit([&](const char* name, double& v, Dimension dim, Constraint) {
    const DisplayUnit u = UnitFor(dim);
    std::snprintf(buf, sizeof buf, "%.6g", v * u.factor);
    os << "<tr><td>" << EscapeXml(name) << "</td><td>" << buf << "</td><td>" << u.name
       << "</td><td style=\"text-align:left\">"
       << EscapeXml(source(std::string("particulars.") + name)) << "</td></tr>\n";
  });
  os << "</table>\n<h2>Coefficients</h2>\n<p>Non-dimensional as in the MMG standard method "
        "(Yasukawa &amp; Yoshimura 2015); each with where its value came from.</p>\n"
        "<table id=\"coefficients\"><tr><th>coefficient</th><th>value</th><th>source</th></tr>\n";
  ship.VisitCoefficients([&](const char* group, const char* name, double& v, Constraint) {
    const std::string key = std::string(group) + "." + name;
    std::snprintf(buf, sizeof buf, "%.6g", v);
    os << "<tr><td>" << EscapeXml(key) << "</td><td>" << buf
       << "</td><td style=\"text-align:left\">" << EscapeXml(source(key)) << "</td></tr>\n";
  });
  os << "</table>\n";
  if (!f.references.empty()) {
    os << "<p><b>References</b></p>\n<ul>\n";
    for (const auto& [key, citation] : f.references)
      os << "<li>" << EscapeXml(key) << ": " << EscapeXml(citation) << "</li>\n";
    os << "</ul>\n";
  }
  return os.str();
}

std::string SpiralSvg(const Run& spiral, const std::string& title) {
  // The whole spiral, and where a loop exists a second panel near midships, where the loop (a
  // degree or so wide) can be read.
  const auto panel = [&](double half_width, const std::string& panel_title) {
    Plot plot;
    plot.title = panel_title;
    plot.x_label = "rudder angle [deg] (+ starboard)";
    plot.y_label = "steady rate of turn r' = r L / U [-]";
    plot.legend_below = true;
    if (!spiral.spiral) return RenderSvg(plot);
    const SpiralIndices& si = *spiral.spiral;
    const auto branch = [&](const std::optional<SpiralBranch>& b, const char* label,
                            const char* color, bool dashed) {
      if (!b) return;
      Series s;
      s.label = label;
      s.color = color;
      s.dashed = dashed;  // the branches coincide away from the loop: both stay visible
      std::vector<const SteadyPoint*> shown;
      for (const SteadyPoint& p : b->points)
        if (std::abs(p.delta) <= half_width * (1 + 1e-9)) shown.push_back(&p);
      double r_span = 0;
      for (const SteadyPoint* p : shown) r_span = std::max(r_span, std::abs(p->r_prime));
      for (const SteadyPoint* p : shown) {
        s.x.push_back(p->delta / kDeg);
        s.y.push_back(p->r_prime);
      }
      plot.series.push_back(std::move(s));
      // Each steady point as a cross, so the rudder steps show.
      const double dx = 0.006 * 2 * half_width / kDeg, dy = 0.015 * std::max(r_span, 1e-3);
      for (const SteadyPoint* p : shown) {
        Series dot;
        dot.color = color;
        const double x = p->delta / kDeg;
        dot.x = {x - dx, x + dx, std::nan(""), x, x};
        dot.y = {p->r_prime, p->r_prime, std::nan(""), p->r_prime - dy, p->r_prime + dy};
        plot.series.push_back(std::move(dot));
      }
    };
    branch(si.descending, "rudder angles decreasing (starboard to port)", "#1f77b4", false);
    branch(si.ascending, "rudder angles increasing (port to starboard)", "#d62728", true);
    char buf[128];
    if (si.hysteresis && si.loop_width && si.loop_centre) {
      std::snprintf(buf, sizeof buf, "loop width %.2f deg, height %.3f in r'",
                    *si.loop_width / kDeg, si.loop_height.value_or(0));
      plot.markers.push_back({*si.loop_centre / kDeg, 0, buf, -1});
    } else if (si.descending && si.ascending) {
      plot.markers.push_back({0, 0, "no hysteresis loop: course-stable", -1});
    }
    return RenderSvg(plot);
  };
  double widest = 0;
  if (spiral.spiral)
    for (const SteadyPoint& p : spiral.spiral->points) widest = std::max(widest, std::abs(p.delta));
  std::vector<std::string> panels = {panel(widest, title)};
  if (spiral.spiral && spiral.spiral->hysteresis && spiral.spiral->loop_width) {
    // Near midships: three loop widths either side, at least 2 deg.
    const double half =
        std::max(3 * *spiral.spiral->loop_width + std::abs(spiral.spiral->loop_centre.value_or(0)),
                 2 * kDeg);
    panels.push_back(panel(half, title + ", near midships"));
  }
  return StackSvg(panels);
}

std::string HistoriesSvg(const std::vector<const Run*>& runs, const std::string& title,
                         const std::vector<std::string>& panels) {
  struct Panel {
    const char* name;
    const char* y_label;
    double (*value)(const Sample&);
  };
  static const Panel kPanels[] = {
      {"speed", "speed through the water [kn]",
       [](const Sample& a) { return std::hypot(a.u, a.v) / kKnot; }},
      {"heading", "heading [deg]", [](const Sample& a) { return a.psi / kDeg; }},
      {"rate of turn", "rate of turn [deg/min] (+ starboard)",
       [](const Sample& a) { return a.r / kDeg * 60; }},
      {"rudder", "rudder angle [deg] (+ starboard)",
       [](const Sample& a) { return a.delta / kDeg; }},
      {"roll", "heel [deg] (+ starboard down)", [](const Sample& a) { return a.phi / kDeg; }},
      {"propeller", "propeller revolutions [rpm]", [](const Sample& a) { return a.n * 60; }},
  };
  std::vector<const Panel*> chosen;
  for (const std::string& name : panels) {
    const Panel* p = nullptr;
    for (const Panel& q : kPanels)
      if (name == q.name) p = &q;
    if (!p) throw std::invalid_argument("HistoriesSvg: no panel '" + name + "'");
    // A ship without a roll model heels nothing: no panel of zeros.
    bool any = false;
    for (const Run* run : runs)
      for (const Sample& a : run->history.samples) any = any || p->value(a) != 0;
    if (any || name != "roll") chosen.push_back(p);
  }
  std::vector<std::string> drawn;
  for (const Panel* p : chosen) {
    Plot plot;
    plot.title = title + ": " + p->name;
    plot.x_label = "time [s]";
    plot.y_label = p->y_label;
    plot.legend_below = p == chosen.back();
    for (const Run* run : runs) {
      Series s;
      s.label = plot.legend_below ? run->title : "";  // one legend, under the last panel
      for (const Sample& a : run->history.samples) {
        s.x.push_back(a.t);
        s.y.push_back(p->value(a));
      }
      plot.series.push_back(std::move(s));
    }
    drawn.push_back(RenderSvg(plot, 760, plot.legend_below ? 390 : 320));
  }
  return StackSvg(drawn);
}

std::string StackSvg(const std::vector<std::string>& documents) {
  const auto attribute = [](const std::string& d, const char* name) {
    const std::string key = std::string(" ") + name + "=\"";
    const std::size_t at = d.find(key, d.find("<svg"));
    return at == std::string::npos ? 0 : std::atoi(d.c_str() + at + key.size());
  };
  int width = 0, height = 0;
  std::string body;
  for (std::size_t i = 0; i < documents.size(); ++i) {
    std::string d = documents[i];
    const std::size_t svg = d.find("<svg");
    if (svg == std::string::npos) continue;
    d.erase(0, svg);  // the XML declaration may only start a document
    // Each panel's ids made unique: the document shares one id space.
    const std::string suffix = "-" + std::to_string(i);
    for (std::size_t at = d.find(" id=\""); at != std::string::npos;
         at = d.find(" id=\"", at + 5)) {
      const std::size_t end = d.find('"', at + 5);
      d.insert(end, suffix);
    }
    for (std::size_t at = d.find("url(#"); at != std::string::npos; at = d.find("url(#", at + 5)) {
      const std::size_t end = d.find(')', at);
      d.insert(end, suffix);
    }
    d.insert(4, " y=\"" + std::to_string(height) + "\"");
    width = std::max(width, attribute(d, "width"));
    height += attribute(d, "height");
    body += d;
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "width=\"" +
         std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
         std::to_string(width) + " " + std::to_string(height) + "\">\n" + body + "</svg>\n";
}

std::string HtmlPageStart(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
         EscapeXml(title) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}\n"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px "
         "8px;text-align:right}th{background:#eee}td:first-child,th:first-child{text-align:"
         "left}\n.pass{color:#1a7f37;font-weight:bold}.fail{color:#c62828;font-weight:bold}\n"
         "figure{display:inline-block;margin:0.5em}img{max-width:100%}pre{white-space:pre-wrap}"
         "</style></head>"
         "<body>\n";
}

std::string HtmlReport(const RunContext& c, const std::vector<Run>& runs,
                       const std::vector<Figure>& figures, const std::string& overall) {
  std::ostringstream os;
  const double L = c.L;
  os << HtmlPageStart(c.ship + " standard manoeuvres");
  os << "<h1>" << EscapeXml(c.ship) << ": standard manoeuvres</h1>\n<p>Ship file <code>"
     << EscapeXml(c.ship_path) << "</code>";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                ", L = %.3f m (scale 1:%g). Approach %.3f m/s (%.2f kn), propeller %.4f rps "
                "(%.2f rpm, %s), RK4 step %.4g s (%.3f L/U).",
                L, c.scale, c.approach_speed, c.approach_speed / kKnot, c.n, c.n * 60,
                c.n_source.c_str(), c.dt, c.dt * c.approach_speed / L);
  os << EscapeXml(buf);
  if (std::isfinite(c.depth)) {
    std::snprintf(buf, sizeof buf, " Water depth %.4g m (h/d = %.3g): shallow-water factors.",
                  c.depth, c.depth / c.d);
    os << EscapeXml(buf);
  }
  os << "</p>\n";
  if (!c.warnings.empty()) {
    os << "<p><b>Warnings of the ship's model</b> (formulas used beyond their validity, "
          "assumptions):</p>\n<ul>\n";
    for (const std::string& w : c.warnings) os << "<li>" << EscapeXml(w) << "</li>\n";
    os << "</ul>\n";
  }
  std::string water = std::isfinite(c.depth) ? "shallow water (the depth above)" : "deep water";
  if (c.current_north != 0 || c.current_east != 0) water += " in a uniform current";
  const std::string weather = c.disturbance.empty() ? "calm" : c.disturbance;
  os << "<p>Model: MMG standard method (Yasukawa &amp; Yoshimura 2015) with the cross-flow hull at "
        "large drift and low speed and the four-quadrant propeller; "
     << EscapeXml(water) << "; " << EscapeXml(weather) << "; shaft: " << EscapeXml(c.shaft)
     << ". Criteria: IMO MSC.137(76). Lengths in ship lengths L, angles in degrees.</p>\n";

  os << "<h2>Turning</h2>\n<table id=\"turning\"><tr><th>run</th><th>advance [L]</th><th>transfer "
        "[L]</th>"
        "<th>tactical diameter [L]</th><th>time to 90 / 180 deg [s]</th><th>steady diameter "
        "[L]</th>"
        "<th>steady U/U0</th><th>steady r'</th><th>steady heel [deg]</th><th>steady n/n0</th>"
        "</tr>\n";
  for (const Run& r : runs) {
    if (!r.turning) continue;
    const TurningIndices& t = *r.turning;
    os << "<tr><td>" << EscapeXml(r.title) << "</td><td>" << Fixed(t.advance, 1 / L, 3)
       << "</td><td>" << Fixed(t.transfer, 1 / L, 3) << "</td><td>"
       << Fixed(t.tactical_diameter, 1 / L, 3) << "</td><td>" << Fixed(t.time_to_90, 1, 0) << " / "
       << Fixed(t.time_to_180, 1, 0) << "</td><td>" << Fixed(t.steady_diameter, 1 / L, 3)
       << "</td><td>" << Fixed(t.steady_speed_ratio, 1, 3) << "</td><td>"
       << Fixed(t.steady_r_prime, 1, 3) << "</td><td>" << Fixed(t.steady_heel, 1 / kDeg, 2)
       << "</td><td>" << Fixed(t.steady_revolutions_ratio, 1, 3) << "</td></tr>\n";
  }
  os << "</table>\n<h2>Zig-zag</h2>\n<table id=\"zigzag\"><tr><th>run</th><th>overshoots [deg]</th>"
        "<th>time to 1st check [s]</th><th>track to 1st check [L]</th><th>period [s]</th></tr>\n";
  for (const Run& r : runs) {
    if (!r.zigzag) continue;
    const ZigZagIndices& z = *r.zigzag;
    std::string o;
    for (std::size_t i = 0; i < z.overshoots.size(); ++i)
      o += (i ? ", " : "") + Fixed(z.overshoots[i], 1 / kDeg, 2);
    os << "<tr><td>" << EscapeXml(r.title) << "</td><td>" << o << "</td><td>"
       << Fixed(z.time_to_first_check, 1, 1) << "</td><td>"
       << Fixed(z.track_to_first_check, 1 / L, 3) << "</td><td>" << Fixed(z.period, 1, 1)
       << "</td></tr>\n";
  }
  os << "</table>\n<h2>Stopping</h2>\n<table id=\"stopping\"><tr><th>run</th><th>head "
        "reach [L]</th><th>track reach [L]</th><th>lateral deviation [L]</th><th>time to dead in "
        "water [s]</th><th>heading "
        "change [deg]</th></tr>\n";
  for (const Run& r : runs) {
    if (!r.stopping) continue;
    const StoppingIndices& t = *r.stopping;
    os << "<tr><td>" << EscapeXml(r.title) << "</td><td>" << Fixed(t.head_reach, 1 / L, 2)
       << "</td><td>" << Fixed(t.track_reach, 1 / L, 2) << "</td><td>"
       << Fixed(t.lateral_deviation, 1 / L, 2) << "</td><td>"
       << Fixed(t.time_to_dead_in_water, 1, 0) << "</td><td>"
       << Fixed(t.heading_change, 1 / kDeg, 1) << "</td></tr>\n";
  }
  os << "</table>\n";
  for (const Run& r : runs)
    for (const std::string& n : r.notes)
      os << "<p><b>" << EscapeXml(r.title) << ":</b> " << EscapeXml(n) << "</p>\n";
  os << "<h2>Spiral</h2>\n<table id=\"spiral\"><tr><th>run</th><th>hysteresis loop</th><th>loop "
        "width "
        "[deg]</th><th>loop height [r']</th></tr>\n";
  for (const Run& r : runs) {
    if (!r.spiral) continue;
    os << "<tr><td>" << EscapeXml(r.title) << "</td><td>"
       << (r.spiral->hysteresis ? "yes: course-unstable" : "none") << "</td><td>"
       << Fixed(r.spiral->loop_width, 1 / kDeg, 2) << "</td><td>"
       << Fixed(r.spiral->loop_height, 1, 3) << "</td></tr>\n";
  }
  os << "</table>\n<h2>IMO MSC.137(76)</h2>\n<table id=\"imo\"><tr><th>run</th><th>criterion</th>"
        "<th>value</th><th>limit</th><th>margin</th><th>verdict</th></tr>\n";
  for (const Run& r : runs)
    for (const ImoCriterion& c : r.imo) {
      os << "<tr><td>" << EscapeXml(r.title) << "</td><td>" << EscapeXml(c.name) << "</td>";
      if (c.evaluated()) {
        std::snprintf(buf, sizeof buf, "<td>%.3f %s</td><td>%.2f %s</td><td>%.3f</td>", c.value,
                      c.unit.c_str(), c.limit, c.unit.c_str(), c.margin());
        os << buf << "<td class=\""
           << (c.status == ImoStatus::kPass ? "pass\">PASS" : "fail\">FAIL") << "</td></tr>\n";
      } else {
        os << "<td colspan=\"3\">" << EscapeXml(c.reason) << "</td><td>" << ImoStatusName(c.status)
           << "</td></tr>\n";
      }
    }
  os << "</table>\n";
  os << "<p><b>Overall verdict:</b> " << EscapeXml(overall) << "</p>\n";
  if (!ImoCaveat(c.imo).empty())
    os << "<p><b>Every verdict above is conditional:</b> " << EscapeXml(ImoCaveat(c.imo))
       << ".</p>\n";
  os << "<table><tr><th>standard condition (MSC.137(76) 4.2)</th><th>met</th><th>how "
        "decided</th></tr>\n";
  for (const ImoCondition& i : c.imo.items)
    os << "<tr><td>" << EscapeXml(i.name) << "</td><td>"
       << (i.known ? (i.met ? "yes" : "<b>no</b>") : "not known") << "</td><td>"
       << EscapeXml(i.detail) << "</td></tr>\n";
  os << "</table>\n<h2>Figures</h2>\n";
  for (const Figure& f : figures)
    os << "<figure><img src=\"" << EscapeXml(f.file) << "\" alt=\"" << EscapeXml(f.caption)
       << "\"><figcaption>" << EscapeXml(f.caption) << "</figcaption></figure>\n";
  if (c.file) os << ProvenanceHtml(*c.file);
  os << "<p>Time histories: one CSV per run beside this page; indices: summary.json. mmgkit "
     << MMGKIT_VERSION << ".</p>\n"
     << "</body></html>\n";
  return os.str();
}

}  // namespace mmgkit::app
