#include "check_helm_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "format.h"
#include "mmgkit/app/output.h"
#include "mmgkit/app/svg_plot.h"
#include "mmgkit/simulate/equilibrium.h"

namespace mmgkit::app::cli {
namespace {

using format::Fixed;

std::vector<double> RatioList(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(v > 0) || !std::isfinite(v))
      throw UsageError("--ratios must be a comma-separated list of positive numbers, got '" + text +
                       "'");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("--ratios is empty");
  return out;
}

struct Case {
  double direction = 0, ratio = 0;
  bool thrusters = false;
  SteadyStraight result;
};

}  // namespace

int CheckHelmCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit checkhelm SHIP [options]\nsteady straight running in a steady wind: check helm, "
      "drift angle, speed and heel against the wind direction (from the bow) for wind/ship "
      "speed ratios K = V_wind / V0 at the approach revolutions, and the limit wind speed "
      "above which the course cannot be held (the Mitsui paper's Figs. 18, 25)",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship (with a wind section)");
  add("ratios", po::value<std::string>()->default_value("2,3,4,5,6"),
      "wind/ship speed ratios K (true wind speed over the calm-water approach speed)");
  add("step", po::value<double>()->default_value(10, "10"),
      "step of the true wind direction from the bow [deg], 0 to 180");
  add("thrusters", "also with the lateral thrusters helping (they take the yaw moment first)");
  add("max-drift", po::value<double>()->default_value(30, "30"),
      "largest drift angle of a course held [deg]: beyond it the ship is blown sideways (and the "
      "hull coefficients are beyond the drift angles of captive tests)");
  o.add(SimulationOptions()).add(OutputOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  for (const char* key : {"wind", "wave-height", "wave-period", "wave-spectrum", "current", "gusts",
                          "stopped-shaft", "engine", "dt"})
    if (vm.count(key))
      throw UsageError(std::string("--") + key +
                       " does not apply: checkhelm solves steady balances in a steady wind it sets "
                       "itself (--ratios, --step)");
  for (const char* key : {"wind-from", "wave-from", "current-from", "seed"})
    if (!vm[key].defaulted())
      throw UsageError(std::string("--") + key + " does not apply to checkhelm");
  std::vector<double> ratios = RatioList(vm["ratios"].as<std::string>());
  std::sort(ratios.begin(), ratios.end());
  ratios.erase(std::unique(ratios.begin(), ratios.end()), ratios.end());
  const double step = vm["step"].as<double>();
  const double max_drift = vm["max-drift"].as<double>() * kDeg;
  if (!(max_drift > 0) || max_drift > kPi / 2)
    throw UsageError("--max-drift must be in (0, 90] deg");
  if (!(step > 0) || step > 180) throw UsageError("--step must be in (0, 180] deg");
  Setup s = Prepare(vm);
  for (const std::string& w : s.context.warnings) Warn(w);
  const Ship<double>& ship = s.file.ship;
  if (!ship.wind.given())
    throw UsageError(s.file.path + " has no wind section (the ship's above-water areas)");
  const bool with_thrusters = vm.count("thrusters") > 0;
  if (with_thrusters && ship.thrusters.empty())
    throw UsageError("--thrusters: " + s.file.path + " has no lateral thrusters");
  const RunContext& c = s.context;
  const double V0 = c.approach_speed, n = c.n;
  const double sq = std::sqrt(c.scale);

  // One model per wind: the wind is part of the environment.
  const auto solve = [&](double direction, double ratio, bool thrusters,
                         const SteadyStraight* guess) {
    Environment env = s.environment;
    env.wind.speed = ratio * V0;
    env.wind.from = direction;
    const MmgModel<double> model(ship, env);
    SteadyStraight st = SolveSteadyStraight(model, n, 0, V0, thrusters, guess);
    // Blown sideways at a large drift the ship holds her heading but not her course.
    if (st.found && std::abs(st.drift()) > max_drift) {
      st.found = false;
      char buf[160];
      std::snprintf(buf, sizeof buf, "the drift angle (%.1f deg) exceeds --max-drift %.0f deg",
                    st.drift() / kDeg, max_drift / kDeg);
      st.why = buf;
    }
    return st;
  };
  std::vector<double> directions;
  for (int i = 0; i * step <= 180 + 1e-9; ++i) directions.push_back(i * step * kDeg);
  if (directions.back() < kPi - 1e-9) directions.push_back(kPi);
  std::vector<double> targets = ratios;
  std::sort(targets.begin(), targets.end());
  // Continuation in K from calm water: each balance starts from the one at the K below (strong
  // winds may have several balances; this follows the one the ship reaches as the wind rises).
  // The limit is where the continuation fails, refined by bisection to 1e-3.
  struct Limit {
    double direction = 0, K = 0;
    bool thrusters = false, capped = false;
    std::string why;  // what fails just above the limit
  };
  std::vector<Case> cases;
  std::vector<Limit> limits;
  const double K_cap = std::max(20.0, ratios.back()), dK = 0.1;
  for (int pass = 0; pass < (with_thrusters ? 2 : 1); ++pass)
    for (double dir : directions) {
      const bool thr = pass == 1;
      Limit l;
      l.direction = dir;
      l.thrusters = thr;
      SteadyStraight prev = solve(dir, 0, thr, nullptr);
      double K = 0;
      std::size_t next_target = 0;
      bool failed = !prev.found;
      l.why = prev.why;
      while (!failed && K < K_cap) {
        double next = std::min(K + dK, K_cap);
        if (next_target < targets.size() && targets[next_target] <= next + 1e-12)
          next = targets[next_target];
        const SteadyStraight st = solve(dir, next, thr, &prev);
        if (!st.found) {
          double lo = K, hi = next;
          while (hi - lo > 1e-3) {
            const double mid = 0.5 * (lo + hi);
            const SteadyStraight m = solve(dir, mid, thr, &prev);
            if (m.found) {
              lo = mid;
              prev = m;
            } else {
              hi = mid;
              l.why = m.why;
            }
          }
          if (l.why.empty()) l.why = st.why;
          K = lo;
          failed = true;
          break;
        }
        prev = st;
        K = next;
        while (next_target < targets.size() && std::abs(targets[next_target] - K) < 1e-12)
          cases.push_back({dir, targets[next_target++], thr, st});
      }
      for (; next_target < targets.size(); ++next_target) {
        SteadyStraight none;
        none.why = l.why;
        cases.push_back({dir, targets[next_target], thr, none});
      }
      l.K = K;
      l.capped = !failed;
      limits.push_back(l);
    }

  std::ostringstream text;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "%s: check helm in steady wind at %.2f kn (%.1f rpm), rudder limit %.0f deg\n",
                c.ship.c_str(), V0 * sq / kKnot, n * 60 / sq, c.max_rudder / kDeg);
  text << buf
       << "  wind from [deg off the bow], K = V_wind/V0: rudder [deg] / drift [deg] / V/V0 / "
          "heel [deg]; '-' = the course cannot be held (rudder beyond its limit, drift beyond "
       << Fixed(max_drift / kDeg, 1, 0) << " deg, or no balance)\n";
  for (int pass = 0; pass < (with_thrusters ? 2 : 1); ++pass) {
    text << (pass ? "  with the lateral thrusters\n" : "  rudder alone\n");
    for (double dir : directions) {
      std::snprintf(buf, sizeof buf, "  %5.0f", dir / kDeg);
      text << buf;
      for (const Case& k : cases) {
        if (k.thrusters != (pass == 1) || k.direction != dir) continue;
        if (!k.result.found) {
          text << "   K " << Fixed(k.ratio, 1, 1) << ": -";
          continue;
        }
        std::snprintf(buf, sizeof buf, "   K %.1f: %5.1f/%5.1f/%.3f/%4.1f", k.ratio,
                      k.result.rudder / kDeg, k.result.drift() / kDeg, k.result.speed() / V0,
                      k.result.heel / kDeg);
        text << buf;
      }
      for (const Limit& l : limits)
        if (l.thrusters == (pass == 1) && l.direction == dir) {
          const char* reason = l.capped                                   ? ""
                               : l.why.find("drift") != std::string::npos ? ", drift"
                               : l.why.find("beyond its limit") != std::string::npos
                                   ? ", rudder"
                                   : ", no balance found";
          std::snprintf(buf, sizeof buf, "   limit K %s%.2f (%.1f m/s%s)", l.capped ? ">= " : "",
                        l.K, l.K * V0 * sq, reason);
          text << buf;
        }
      text << "\n";
    }
  }

  nlohmann::json j;
  j["mmgkit_version"] = MMGKIT_VERSION;
  j["ship"] = c.ship;
  j["ship_file"] = c.ship_path;
  j["approach_speed_kn"] = V0 * sq / kKnot;
  j["revolutions_rpm"] = n * 60 / sq;
  j["rudder_limit_deg"] = c.max_rudder / kDeg;
  j["wind_load_source"] = ship.wind.source;
  j["definition"] =
      "steady straight running (r = 0) in a steady true wind of K V0 from the given direction "
      "off the bow, propeller at the approach revolutions; drift beta = atan2(-v, u); a course is "
      "held with the rudder within its limit and the drift within max_drift_deg";
  j["max_drift_deg"] = max_drift / kDeg;
  nlohmann::json rows = nlohmann::json::array();
  for (const Case& k : cases) {
    nlohmann::json r = {{"wind_from_deg", k.direction / kDeg},
                        {"K", k.ratio},
                        {"thrusters", k.thrusters},
                        {"found", k.result.found}};
    if (k.result.found) {
      r["rudder_deg"] = k.result.rudder / kDeg;
      r["drift_deg"] = k.result.drift() / kDeg;
      r["speed_ratio"] = k.result.speed() / V0;
      r["heel_deg"] = k.result.heel / kDeg;
      r["thrust_fraction"] = k.result.thrust;
    } else {
      r["why"] = k.result.why;
    }
    rows.push_back(r);
  }
  j["cases"] = rows;
  nlohmann::json lim = nlohmann::json::array();
  for (const Limit& l : limits)
    lim.push_back({{"wind_from_deg", l.direction / kDeg},
                   {"thrusters", l.thrusters},
                   {"limit_K", l.K},
                   {"limit_wind_m_s", l.K * V0 * sq},
                   {"at_least", l.capped},
                   {"above_it", l.capped ? std::string() : l.why}});
  j["limits"] = lim;

  OutputSet out;
  if (vm.count("csv")) {
    std::ostringstream os;
    os << "wind_from_deg,K,thrusters,found,rudder_deg,drift_deg,speed_ratio,heel_deg,"
          "thrust_fraction\n";
    for (const Case& k : cases) {
      os << k.direction / kDeg << "," << k.ratio << "," << (k.thrusters ? 1 : 0) << ","
         << (k.result.found ? 1 : 0);
      if (k.result.found)
        os << "," << k.result.rudder / kDeg << "," << k.result.drift() / kDeg << ","
           << k.result.speed() / V0 << "," << k.result.heel / kDeg << "," << k.result.thrust;
      else
        os << ",,,,,";
      os << "\n";
    }
    out.Add(vm["csv"].as<std::string>(), os.str());
  }
  if (vm.count("svg")) {
    Plot plot;
    plot.title = c.ship + ": check helm in steady wind";
    plot.x_label = "true wind from, off the bow [deg]";
    plot.y_label = "check helm [deg] (+ starboard)";
    plot.legend_below = true;
    for (int pass = 0; pass < (with_thrusters ? 2 : 1); ++pass)
      for (double K : ratios) {
        Series sr;
        sr.label = "K = " + Fixed(K, 1, 1) + (pass ? ", with thrusters" : "");
        sr.dashed = pass == 1;
        for (const Case& k : cases)
          if (k.ratio == K && k.thrusters == (pass == 1)) {
            sr.x.push_back(k.direction / kDeg);
            sr.y.push_back(k.result.found ? k.result.rudder / kDeg : std::nan(""));
          }
        plot.series.push_back(sr);
      }
    out.Add(vm["svg"].as<std::string>(), RenderSvg(plot, 900, 560));
  }
  CommitWithSummary(vm, out, j, text.str());
  return 0;
}

}  // namespace mmgkit::app::cli
