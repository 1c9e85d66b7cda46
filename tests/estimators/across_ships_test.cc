// Estimators across ships: every bundled ship with a published MMG-form coefficient set
// (data/ships/<ship>.yaml) beside the estimate from its particulars (<ship>_particulars.yaml):
// the ratio estimated/published per coefficient, and the turning and zig-zag indices of both
// models, and from them the automatic method choices of EstimateShip (estimate.cc). The tables
// are printed; docs/estimators_across_ships.md holds them with the sources and the reasoning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "mmgkit/database/ship_file.h"
#include "mmgkit/estimators/estimate.h"
#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "mmgkit/simulate/simulation.h"
#include "tests/test_data.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

struct ShipCase {
  const char* name;
  const char* published;    // ship file with the published set
  const char* particulars;  // the same ship by its particulars
  // Whether the manoeuvres of estimate and published set are comparable, and so enter the
  // index metric. ONRT: no (twin screw and twin rudders; a particulars file is single screw).
  bool indices;
  // ONRT's particulars lie outside the epsilon estimates' range: estimated with
  // allow_extrapolation (only its hull and added masses are compared).
  bool allow_extrapolation;
};

// KVLCC2: captive tests (Y&Y 2015). KCS: Yoshimura's SIMMAN 2008 set as publicly coded. S-175:
// Son & Nomoto 1981 in MMG primes (run 3-DOF here: the estimate has no roll). Esso Osaka: the
// 3 m model's low-speed set of Miyauchi et al. 2022 (cross-flow hull). ONRT: ONRT.m (low).
const std::vector<ShipCase>& Ships() {
  static const std::vector<ShipCase> ships = {
      {"KVLCC2", "kvlcc2.yaml", "kvlcc2_particulars.yaml", true, false},
      {"KCS", "kcs.yaml", "kcs_particulars.yaml", true, false},
      {"S-175", "s175.yaml", "s175_particulars.yaml", true, false},
      {"EssoOsaka", "esso_osaka.yaml", "esso_osaka_particulars.yaml", true, false},
      {"ONRT", "onrt.yaml", "onrt_particulars.yaml", false, true},
  };
  return ships;
}

ShipFile Published(const ShipCase& c) {
  ShipFile f = LoadShipFile(test::DataPath(std::string("ships/") + c.published));
  f.ship.roll_given = false;  // 3-DOF, as the estimate (S-175, ONRT)
  return f;
}

Estimate Estimated(const ShipCase& c, EstimateOptions o) {
  o.allow_extrapolation = o.allow_extrapolation || c.allow_extrapolation;
  return EstimateShip(LoadParticularsFile(test::DataPath(std::string("ships/") + c.particulars)),
                      o);
}

// A published value enters the ratio table only when its source says it was published: not
// assumed, approximated, estimated, or absent from the set (written as 0).
bool IsPublished(const ShipFile& f, const std::string& key, double value) {
  if (value == 0) return false;
  const auto it = f.sources.find(key);
  if (it == f.sources.end()) return false;
  for (const char* word : {"assumed", "approximate", "estimated", "not in", "irrelevant"})
    if (it->second.find(word) != std::string::npos) return false;
  return true;
}

struct Indices {
  double advance = NAN, tactical = NAN;  // [L]
  double os1 = NAN, os2 = NAN;           // [deg]
};

// 35 deg turn to starboard (advance, tactical diameter) and 10/10 zig-zag starting to starboard
// (first and second overshoot), each model at the published set's approach speed and at its own
// self-propulsion revolutions there, as `mmgkit turn` and `mmgkit zigzag` run a ship without
// service revolutions. The step is the default (accuracy: simulation_test.cc).
Indices Manoeuvre(const Ship<double>& ship, double U) {
  const MmgModel<double> model(ship);
  const double L = ship.particulars.L_pp;
  const Approach a{U, SelfPropulsionRevolutions(model, U), 0};
  const Integration step{DefaultTimeStep(model, U), 0};
  TurningCircle turn;
  turn.heading_change = kPi;
  const TurningIndices t = AnalyzeTurning(SimulateTurningCircle(model, a, turn, step), L);
  const ZigZagIndices z = AnalyzeZigZag(SimulateZigZag(model, a, ZigZag{}, step));
  Indices out;
  if (t.advance) out.advance = *t.advance / L;
  if (t.tactical_diameter) out.tactical = *t.tactical_diameter / L;
  if (z.overshoots.size() >= 2) {
    out.os1 = z.overshoots[0] / kDeg;
    out.os2 = z.overshoots[1] / kDeg;
  }
  return out;
}

// The index errors of one set of method options over the comparable ships.
struct Score {
  std::map<std::string, Indices> estimated;
  double td = 0, advance = 0;  // mean |estimate/published - 1|
  double os1 = 0, os2 = 0;     // mean |estimate - published| [deg]
  int ships = 0;
  // The stated metric: the mean relative tactical-diameter error over 10 % plus the mean
  // first-overshoot error over 3 deg (the standing goal's tolerances for KVLCC2, so one "goal
  // width" of either counts alike); the advance and second overshoot are printed beside it. A
  // run without the index makes it NaN, which no comparison below counts as better.
  double Metric() const { return td / 0.10 + os1 / 3.0; }
};

const std::map<std::string, Indices>& PublishedIndices() {
  static const std::map<std::string, Indices> out = [] {
    std::map<std::string, Indices> m;
    for (const ShipCase& c : Ships()) {
      if (!c.indices) continue;
      const ShipFile f = Published(c);
      m[c.name] = Manoeuvre(f.ship, f.approach_speed);
    }
    return m;
  }();
  return out;
}

Score Evaluate(const EstimateOptions& o) {
  Score s;
  for (const ShipCase& c : Ships()) {
    if (!c.indices) continue;
    const ShipFile pub = Published(c);
    const Indices p = PublishedIndices().at(c.name);
    const Indices e = Manoeuvre(Estimated(c, o).ship.ship, pub.approach_speed);
    s.estimated[c.name] = e;
    s.td += std::abs(e.tactical / p.tactical - 1);
    s.advance += std::abs(e.advance / p.advance - 1);
    s.os1 += std::abs(e.os1 - p.os1);
    s.os2 += std::abs(e.os2 - p.os2);
    ++s.ships;
  }
  s.td /= s.ships;
  s.advance /= s.ships;
  s.os1 /= s.ships;
  s.os2 /= s.ships;
  return s;
}

// The coefficient evidence of one set of options against another: the mean relative error
// |estimate - published| / |published| of the published coefficients (all five ships) whose
// estimate differs between the two, each capped at 3 so that one wild term (a sign flip counts
// 2 and more) does not outweigh the rest. Returns {error with a, error with b, terms}.
struct CoefficientEvidence {
  double a = 0, b = 0;
  int terms = 0;
};
CoefficientEvidence CompareCoefficients(const EstimateOptions& a, const EstimateOptions& b) {
  CoefficientEvidence out;
  for (const ShipCase& c : Ships()) {
    ShipFile pub = Published(c);
    std::map<std::string, double> published, with_b;
    pub.ship.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
      published[std::string(g) + "." + n] = v;
    });
    Estimate eb = Estimated(c, b);
    eb.ship.ship.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
      with_b[std::string(g) + "." + n] = v;
    });
    Estimate ea = Estimated(c, a);
    ea.ship.ship.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
      const std::string key = std::string(g) + "." + n;
      const auto p = published.find(key);
      if (p == published.end() || !IsPublished(pub, key, p->second)) return;
      const double vb = with_b.at(key);
      if (std::abs(v - vb) <= 1e-12 * std::abs(p->second)) return;
      out.a += std::min(3.0, std::abs(v - p->second) / std::abs(p->second));
      out.b += std::min(3.0, std::abs(vb - p->second) / std::abs(p->second));
      ++out.terms;
    });
  }
  if (out.terms > 0) {
    out.a /= out.terms;
    out.b /= out.terms;
  }
  return out;
}

void PrintScore(const char* label, const Score& s) {
  std::printf("%-34s", label);
  for (const auto& [name, e] : s.estimated)
    std::printf(" | %-9s %4.2f %4.2f %5.1f %5.1f", name.c_str(), e.advance, e.tactical, e.os1,
                e.os2);
  std::printf(" | mean err TD %4.1f %% adv %4.1f %% os1 %4.1f os2 %4.1f deg | metric %5.2f\n",
              100 * s.td, 100 * s.advance, s.os1, s.os2, s.Metric());
}

// Every published ship file loads and turns: the 35 deg turn reaches 180 deg and the 10/10
// zig-zag its second overshoot, with finite indices (the published sets are the references of
// everything below, so a broken one must fail here, not silently in a ratio).
TEST(AcrossShips, EveryPublishedSetLoadsAndManoeuvres) {
  std::printf(
      "\nIndices of the published sets (35 deg starboard turn, 10/10 starboard first, 3-DOF,\n"
      "self-propulsion at the approach speed):\n");
  std::printf("%-10s %9s %9s %8s %8s\n", "ship", "advance", "TD [L]", "os1", "os2 [deg]");
  for (const auto& [name, p] : PublishedIndices()) {
    std::printf("%-10s %9.2f %9.2f %8.1f %8.1f\n", name.c_str(), p.advance, p.tactical, p.os1,
                p.os2);
    EXPECT_TRUE(std::isfinite(p.advance) && std::isfinite(p.tactical)) << name;
    EXPECT_TRUE(std::isfinite(p.os1) && std::isfinite(p.os2)) << name;
    // Plausible merchant-ship values, wide: a factor error in a conversion (L/d, sign) lands
    // far outside (TD 1.5-6 L, first overshoot 0.5-30 deg).
    EXPECT_GT(p.tactical, 1.5) << name;
    EXPECT_LT(p.tactical, 6.0) << name;
    EXPECT_GT(p.os1, 0.5) << name;
    EXPECT_LT(p.os1, 30) << name;
  }
  EXPECT_EQ(PublishedIndices().size(), 4u);
  // ONRT (twin screw, twin rudder; not in the metric) loads and manoeuvres too.
  for (const ShipCase& c : Ships()) {
    if (c.indices) continue;
    const ShipFile f = Published(c);
    Indices p;
    ASSERT_NO_THROW(p = Manoeuvre(f.ship, f.approach_speed)) << c.name;
    std::printf("%-10s %9.2f %9.2f %8.1f %8.1f  (not compared: twin screw)\n", c.name, p.advance,
                p.tactical, p.os1, p.os2);
    EXPECT_TRUE(std::isfinite(p.tactical) && std::isfinite(p.os2)) << c.name;
  }
}

// The ratio estimated/published of every published coefficient, per ship, with the automatic
// method choices; printed as one table (rows coefficients, columns ships). Asserted: every
// particulars file estimates, and every ratio is finite. Not asserted: the ratios themselves
// (they are the evidence, and many are far from 1; the doc discusses them).
TEST(AcrossShips, RatioTableOfTheAutomaticEstimate) {
  std::vector<std::string> keys;
  std::map<std::string, std::map<std::string, double>> ratio;  // key -> ship -> ratio
  for (const ShipCase& c : Ships()) {
    ShipFile pub = Published(c);
    Estimate est;
    ASSERT_NO_THROW(est = Estimated(c, EstimateOptions{})) << c.name;
    std::map<std::string, double> published;
    pub.ship.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
      published[std::string(g) + "." + n] = v;
    });
    est.ship.ship.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
      const std::string key = std::string(g) + "." + n;
      if (key.rfind("roll.", 0) == 0 || key.rfind("low_speed_hull.", 0) == 0) return;
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
      const auto it = published.find(key);
      if (it == published.end() || !IsPublished(pub, key, it->second)) return;
      ratio[key][c.name] = v / it->second;
      EXPECT_TRUE(std::isfinite(v / it->second)) << c.name << " " << key;
    });
  }
  std::printf("\nRatio estimated/published (automatic method choices; '-' not published):\n");
  std::printf("%-22s", "coefficient");
  for (const ShipCase& c : Ships()) std::printf(" %9s", c.name);
  std::printf("\n");
  for (const std::string& key : keys) {
    std::printf("%-22s", key.c_str());
    for (const ShipCase& c : Ships()) {
      const auto it = ratio[key].find(c.name);
      if (it == ratio[key].end())
        std::printf(" %9s", "-");
      else
        std::printf(" %9.2f", it->second);
    }
    std::printf("\n");
  }
}

// The automatic choices against the alternatives, by the index errors across the comparable
// ships (KVLCC2, KCS, S-175, Esso Osaka; Metric() above). Asserted: the automatic choice of
// each method option is no worse than each alternative by the metric. This can fail: a change
// to a formula, a ship file or an automatic rule that makes another choice better across the
// ships fails it, and then the automatic choice should move (docs/estimators_across_ships.md).
TEST(AcrossShips, AutomaticChoicesAreNoWorseThanTheAlternatives) {
  const Score automatic = Evaluate(EstimateOptions{});
  ASSERT_TRUE(std::isfinite(automatic.Metric()));  // every estimate turns and zig-zags
  std::printf(
      "\nIndex errors of the estimate against the published sets (per ship: advance, TD [L],"
      " os1, os2 [deg]):\n");
  for (const auto& [name, p] : PublishedIndices())
    std::printf("  published %-9s %4.2f %4.2f %5.1f %5.1f\n", name.c_str(), p.advance, p.tactical,
                p.os1, p.os2);
  PrintScore("automatic (EstimateOptions{})", automatic);
  struct Alternative {
    const char* label;
    EstimateOptions options;
  };
  std::vector<Alternative> alternatives;
  const auto add = [&](const char* label, auto&& set) {
    EstimateOptions o;
    set(o);
    alternatives.push_back({label, o});
  };
  add("hull kijima1990 for all", [](EstimateOptions& o) { o.hull = "kijima1990"; });
  add("hull yoshimura2012 for all", [](EstimateOptions& o) { o.hull = "yoshimura2012"; });
  add("epsilon kijima1990 for all", [](EstimateOptions& o) { o.epsilon = "kijima1990"; });
  add("epsilon lee_shin1998 for all", [](EstimateOptions& o) { o.epsilon = "lee_shin1998"; });
  add("added mass clarke1983", [](EstimateOptions& o) { o.added_mass = "clarke1983"; });
  add("wake taylor", [](EstimateOptions& o) { o.wake = "taylor"; });
  add("wake kristensen2012", [](EstimateOptions& o) { o.wake = "kristensen2012"; });
  for (const Alternative& a : alternatives) {
    Score s;
    try {
      s = Evaluate(a.options);
    } catch (const std::exception& e) {
      // An alternative that refuses one of the ships (outside its range) cannot be better.
      std::printf("%-34s refused: %.100s\n", a.label, e.what());
      continue;
    }
    PrintScore(a.label, s);
    const CoefficientEvidence ce = CompareCoefficients(EstimateOptions{}, a.options);
    std::printf("%-34s coefficients it changes: %2d, mean relative error %.3f (automatic %.3f)\n",
                "", ce.terms, ce.b, ce.a);
    // An alternative replaces the automatic choice only if it is better by both kinds of
    // evidence: the coefficients it estimates lie nearer the published ones AND the index
    // metric is lower. (One alone can mislead: a coefficient further off can lower the index
    // error by cancelling another's error, as Clarke's added masses do, 10-22 % above the
    // published m'_y on four of five ships, where Zhou's are within 2 % on four.) 1e-9: an
    // alternative identical to the automatic choice on every ship scores the same.
    const bool better_indices = s.Metric() < automatic.Metric() - 1e-9;
    const bool better_coefficients = ce.terms > 0 && ce.b < ce.a;
    EXPECT_FALSE(better_indices && better_coefficients)
        << a.label << ": better indices (metric " << s.Metric() << " against " << automatic.Metric()
        << ") and better coefficients (" << ce.b << " against " << ce.a
        << "): it should be the automatic choice";
  }
}

}  // namespace
}  // namespace mmgkit
