// A complete model from particulars: KVLCC2 beside its captive-test coefficients and the MARIN
// measurements, and robustness over a grid of hull forms.
#include "mmgkit/estimators/estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "mmgkit/database/input_error.h"
#include "mmgkit/estimators/interaction.h"
#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "mmgkit/simulate/simulation.h"
#include "tests/test_data.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

ParticularsFile Kvlcc2() {
  return LoadParticularsFile(test::DataPath("ships/kvlcc2_particulars.yaml"));
}

// The written ship file reads back through the strict reader: every value finite, with its unit,
// its source, and the sign that physics fixes (the reader's checks).
TEST(EstimateShip, WritesAShipFileThatReadsBack) {
  const Estimate e = EstimateShip(Kvlcc2());
  std::ostringstream os;
  WriteShipFile(os, e.ship);
  const ShipFile back = ParseShipFile(os.str(), "estimated.yaml");
  Ship<double> a = e.ship.ship, b = back.ship;
  std::vector<double> va, vb;
  a.VisitCoefficients([&](const char*, const char*, double& v, Constraint) { va.push_back(v); });
  b.VisitCoefficients([&](const char*, const char*, double& v, Constraint) { vb.push_back(v); });
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) EXPECT_NEAR(va[i], vb[i], 1e-9 * std::abs(va[i]));
  EXPECT_NEAR(back.approach_speed, e.ship.approach_speed, 1e-9);
  for (const auto& [key, source] : back.sources) EXPECT_FALSE(source.empty()) << key;
  EXPECT_EQ(back.sources.at("hull.Y_v").rfind("estimated: Kijima", 0), 0u);
  EXPECT_EQ(back.sources.at("particulars.B"), "given: Y&Y2015 principal particulars");
}

TEST(EstimateShip, GivenCoefficientsOverrideEstimates) {
  ParticularsFile p = Kvlcc2();
  p.coefficients["hull.Y_v"] = -0.315;
  p.sources["coefficients.hull.Y_v"] = "captive test";
  const Estimate e = EstimateShip(p);
  EXPECT_EQ(e.ship.ship.hull.Y_v, -0.315);
  EXPECT_EQ(e.ship.sources.at("hull.Y_v"), "given: captive test");
  EXPECT_NE(EstimateShip(Kvlcc2()).ship.ship.hull.Y_v, -0.315);
}

// What follows from a given coefficient uses the given value: C_2 = 1/(1 - w_P0)
// (interaction.cc) with the given w_P0 = 0.30.
TEST(EstimateShip, GivenCoefficientsFeedWhatDependsOnThem) {
  ParticularsFile p = Kvlcc2();
  p.coefficients["interaction.w_P0"] = 0.30;
  p.sources["coefficients.interaction.w_P0"] = "measured";
  const Estimate e = EstimateShip(p);
  EXPECT_EQ(e.ship.ship.interaction.w_P0, 0.30);
  EXPECT_NEAR(e.ship.ship.interaction.C_2_pos, 1 / 0.7, 1e-12);
}

TEST(EstimateShip, LoadShipEstimatesAParticularsFile) {
  const ShipFile f = LoadShip(test::DataPath("ships/kvlcc2_particulars.yaml"));
  EXPECT_EQ(f.name, "KVLCC2 (particulars)");
  EXPECT_GT(f.ship.hull.R_0, 0);
  EXPECT_EQ(LoadShip(test::DataPath("ships/kvlcc2.yaml")).ship.hull.Y_v, -0.315);
}

// KVLCC2 is inside every formula's range: no warning at all (x_G is given).
TEST(EstimateShip, Kvlcc2IsInsideEveryRange) {
  const Estimate e = EstimateShip(Kvlcc2());
  for (const std::string& w : e.warnings) ADD_FAILURE() << w;
  EXPECT_TRUE(e.ship.warnings.empty());
}

// KVLCC2's text with the approach speed raised: at 28 kn Fn 0.257 lies 7 % beyond the 0.24 of
// the tankers of Holtrop & Mennen (1982) Table 1 (a mild extrapolation, warned of); at 40 kn
// (Fn 0.367) the nearest ship types of the sample (container ships, ro-ro ships) are 22 % away
// in C_P (refused unless allowed). In between, 30 kn is 9 % beyond the C_P 0.75 of the cargo
// liners (Fn <= 0.30), the nearest type then: mild again.
std::string Kvlcc2AtSpeed(double knots) {
  std::ifstream in(test::DataPath("ships/kvlcc2_particulars.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "approach_speed: {value: 15.5,";
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos);
  return s.replace(at, from.size(), "approach_speed: {value: " + std::to_string(knots) + ",");
}

TEST(EstimateShip, MildExtrapolationWarnsAndLoadShipCarriesTheWarning) {
  const std::string path = ::testing::TempDir() + "kvlcc2_28kn.yaml";
  {
    std::ofstream out(path);
    out << Kvlcc2AtSpeed(28);
  }
  const ShipFile f = LoadShip(path);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("Holtrop & Mennen (1982)"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("Fn = 0.257 above 0.24"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("(extrapolated)"), std::string::npos) << f.warnings[0];
  EXPECT_TRUE(LoadShip(test::DataPath("ships/kvlcc2.yaml")).warnings.empty());
}

TEST(EstimateShip, FarExtrapolationIsRefusedUnlessAllowed) {
  const ParticularsFile p = ParseParticularsFile(Kvlcc2AtSpeed(40), "fast_tanker.yaml");
  try {
    EstimateShip(p);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "fast_tanker.yaml");
    EXPECT_EQ(e.field(), "hull.displacement");  // C_P = C_B / C_M, C_B from the displacement
    const std::string m = e.message();
    EXPECT_NE(m.find("Holtrop & Mennen (1982)"), std::string::npos) << m;
    EXPECT_NE(m.find("C_P = 0.815 outside 0.55-0.67"), std::string::npos) << m;
    EXPECT_NE(m.find("hull.R_0, interaction.w_P0 and interaction.t_P under coefficients:"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("allow_extrapolation"), std::string::npos) << m;
  }
  EstimateOptions allow;
  allow.allow_extrapolation = true;
  const Estimate e = EstimateShip(p, allow);
  ASSERT_EQ(e.warnings.size(), 1u);
  EXPECT_NE(e.warnings[0].find("accepted by allow_extrapolation"), std::string::npos);
  // Given the coefficients the estimate would extrapolate, nothing is extrapolated.
  ParticularsFile given = p;
  given.coefficients["hull.R_0"] = 0.022;
  given.coefficients["interaction.w_P0"] = 0.40;
  given.coefficients["interaction.t_P"] = 0.22;
  EXPECT_TRUE(EstimateShip(given).warnings.empty());
}

// A full hull with its centre of buoyancy aft: Holtrop's (1984) wake has no value (C_P1 >= 1 or
// w_P0 >= 1), whatever the options; the error says which field and what to do instead.
TEST(EstimateShip, HoltropWakeWithoutAValueIsAnInputError) {
  ParticularsFile p = Kvlcc2();
  p.particulars.displacement = 0.87 * 320 * 58 * 20.8;
  p.particulars.x_G = -0.02 * 320;
  EstimateOptions allow;
  allow.allow_extrapolation = true;
  try {
    EstimateShip(p, allow);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "hull.x_G");
    const std::string m = e.message();
    EXPECT_NE(m.find("Holtrop (1984) wake fraction"), std::string::npos) << m;
    EXPECT_NE(m.find("interaction.w_P0 and interaction.t_P under coefficients:"), std::string::npos)
        << m;
    EXPECT_NE(m.find("taylor or kristensen2012"), std::string::npos) << m;
  }
  allow.wake = "taylor";
  EXPECT_NO_THROW(EstimateShip(p, allow));
}

// Holtrop & Mennen take the centre of buoyancy, not the centre of gravity, when both are given.
TEST(EstimateShip, HoltropUsesTheGivenLcb) {
  ParticularsFile a = Kvlcc2(), b = Kvlcc2();
  b.particulars.lcb = -0.01 * 320;  // x_G stays 11.2 m forward
  const Estimate ea = EstimateShip(a), eb = EstimateShip(b);
  EXPECT_EQ(ea.ship.ship.particulars.x_G, eb.ship.ship.particulars.x_G);
  EXPECT_NE(ea.ship.ship.hull.R_0, eb.ship.ship.hull.R_0);
  EXPECT_NE(ea.ship.ship.interaction.w_P0, eb.ship.ship.interaction.w_P0);
}

// The slender fine hulls of the issue: epsilon by Lee & Shin (1998), not Kijima's parabola, which
// fell to 0.1-0.3 there and with it the rudder force to a tenth (tactical diameters of 15-77 L).
TEST(EstimateShip, SlenderFineHullGetsLeeShinEpsilon) {
  ParticularsFile p = Kvlcc2();
  DesignParticulars& d = p.particulars;
  d.L_pp = 200;
  d.B = 200 / 8.0;
  d.d_fore = d.d_aft = d.B / 4;
  d.displacement.reset();
  d.C_B = 0.55;
  d.x_G = -0.01 * 200;
  d.D_P = 0.7 * d.d_aft;
  d.H_R = 0.75 * d.d_aft;
  d.A_R = 200 * d.d_aft / 55;
  d.approach_speed = 0.2 * std::sqrt(9.80665 * 200);
  const Estimate e = EstimateShip(p);
  EXPECT_NEAR(e.ship.ship.interaction.epsilon, LeeShinEpsilon(0.55, d.d_aft / 200), 1e-12);
  EXPECT_EQ(e.ship.sources.at("interaction.epsilon").rfind("estimated: Lee & Shin (1998)", 0), 0u);
  EXPECT_LT(KijimaEpsilon(0.55, 1 / 8.0), 0.5);
  const MmgModel<double> model(e.ship.ship);
  const double U = d.approach_speed;
  const Approach a{U, SelfPropulsionRevolutions(model, U), 0};
  const TurningIndices t = AnalyzeTurning(
      SimulateTurningCircle(model, a, TurningCircle{}, {DefaultTimeStep(200, U), 0}), 200);
  ASSERT_TRUE(t.tactical_diameter);
  // The collapse this test guards against gave 15-77 L. The bound follows the automatic hull
  // choice: with Kijima's hull derivatives (automatic for every C_B since the comparison across
  // ships, docs/estimators_across_ships.md) this hull turns at 5.3 L; the nearest hull with a
  // published set, S-175 (L/B 6.9, C_B 0.57), turns at 4.5 L with it and 5.1 L estimated. Up to
  // 6 L: a working rudder on a slender hull, not the IMO limit of 5 L (which it was, with
  // Yoshimura & Masumoto's derivatives, 41-50 % small on KCS and S-175).
  EXPECT_LT(*t.tactical_diameter / 200, 6);
}

TEST(EstimateShip, UnknownMethodIsAnInvalidArgument) {
  EstimateOptions o;
  o.epsilon = "nonsense";
  EXPECT_THROW(EstimateShip(Kvlcc2(), o), std::invalid_argument);
}

// KVLCC2 from particulars against what was measured (issue 3 validation; the goal, tactical
// diameter within 10 % and 10/10 first overshoot within 3 deg of MARIN, is reported in the
// issue note whether met or not). At the model's Reynolds number (MARIN's tests: 1:45.714):
// - the self-propulsion revolutions combine the resistance, wake, thrust deduction and B-series
//   estimates; MARIN ran at 91.7 rpm (the files' rev column). Holtrop & Mennen claim resistance
//   to about 5 %, so n (about as the square root of R) to 3 %;
// - the indices are printed beside MARIN's (kvlcc2_mmg.md) and only bounded to 50 %: a band
//   that catches a broken estimator (sign or factor errors), not a validation of it (today's
//   estimate is 26 % and 29 % above MARIN's tactical diameter and advance: see the issue note).
TEST(EstimateShip, Kvlcc2BesideMarinMeasurements) {
  EstimateOptions options;
  options.model_scale = 45.714;
  const Estimate e = EstimateShip(Kvlcc2(), options);
  const MmgModel<double> model(e.ship.ship);
  const double U = e.ship.approach_speed, L = 320;
  const double n = SelfPropulsionRevolutions(model, U);
  EXPECT_NEAR(n * 60 / 91.7, 1, 0.03) << "self-propulsion " << n * 60 << " rpm";
  const Approach a{U, n, 0};
  const Integration step{DefaultTimeStep(L, U), 0};
  TurningCircle turn;
  turn.side = -1;  // MARIN tc_35 is a port turn: TD 3.07 L, advance 3.02 L
  const TurningIndices t = AnalyzeTurning(SimulateTurningCircle(model, a, turn, step), L);
  ZigZag z;
  z.first_side = -1;  // MARIN zz_10: port first, overshoots 9.3 and 15.2 deg
  const ZigZagIndices zz = AnalyzeZigZag(SimulateZigZag(model, a, z, step));
  std::printf(
      "estimated KVLCC2: n %.1f rpm (MARIN 91.7); port turn advance %.2f L (3.02), TD %.2f L"
      " (3.07); 10/10 port first overshoots %.1f, %.1f deg (9.3, 15.2)\n",
      n * 60, *t.advance / L, *t.tactical_diameter / L, zz.overshoots[0] / kDeg,
      zz.overshoots[1] / kDeg);
  // Every estimated coefficient beside the captive-test value (printed for the record; the
  // per-formula checks are in hull_test.cc and the other estimator tests).
  Ship<double> est = e.ship.ship, pub = LoadShipFile(test::DataPath("ships/kvlcc2.yaml")).ship;
  std::vector<double> published;
  pub.VisitCoefficients(
      [&](const char*, const char*, double& v, Constraint) { published.push_back(v); });
  std::size_t i = 0;
  est.VisitCoefficients([&](const char* g, const char* name, double& v, Constraint) {
    const double w = published[i++];
    std::printf("  %-12s %-12s estimate %10.5f published %10.5f ratio %6.2f\n", g, name, v, w,
                w != 0 ? v / w : 0.0);
    EXPECT_TRUE(std::isfinite(v)) << g << "." << name;
  });
  EXPECT_NEAR(*t.tactical_diameter / L / 3.07, 1, 0.5);
  EXPECT_NEAR(*t.advance / L / 3.02, 1, 0.5);
}

// Robustness (issue 3): over C_B 0.55-0.85, L/B 4.5-8, B/d 2-4, even keel and 2 % trim by the
// stern, every estimate is either refused with an InputError (a formula outside its range, see
// docs/estimator_validity.md) or passes the ship-file checks (finite, required signs), and then
// the 35 deg turn and the 10/10 zig-zag complete. The wider random sweep is random_hulls_test.cc.
TEST(EstimateShip, GridOfHullFormsGivesValidModelsThatManoeuvre) {
  int ships = 0, refused = 0;
  std::set<std::string> accepted;  // "C_B L/B B/d" of the even-keel hulls estimated
  for (const double C_B : {0.55, 0.65, 0.75, 0.85})
    for (const double LB : {4.5, 6.0, 8.0})
      for (const double Bd : {2.0, 3.0, 4.0})
        for (const double trim : {0.0, 0.02}) {
          ParticularsFile p = Kvlcc2();
          DesignParticulars& d = p.particulars;
          d.L_pp = 200;
          d.B = d.L_pp / LB;
          const double T = d.B / Bd;
          d.d_fore = T * (1 - trim / 2);
          d.d_aft = T * (1 + trim / 2);
          d.C_B = C_B;
          d.displacement.reset();
          d.x_G = 0.02 * d.L_pp * (C_B - 0.7) / 0.15;  // fuller hulls carry LCB forward
          d.D_P = 0.65 * T;
          d.H_R = 0.75 * T;
          d.A_R = 0.018 * d.L_pp * T;  // the usual 1/55 of L d
          d.approach_speed = 0.16 * std::sqrt(9.80665 * d.L_pp) * (1.6 - C_B);  // Fn 0.12-0.17
          const std::string what = "C_B " + std::to_string(C_B) + " L/B " + std::to_string(LB) +
                                   " B/d " + std::to_string(Bd) + " trim " + std::to_string(trim);
          ++ships;
          Estimate e;
          try {
            e = EstimateShip(p);
          } catch (const InputError&) {
            ++refused;
            continue;
          }
          if (trim == 0) {
            char key[32];
            std::snprintf(key, sizeof key, "%.2f %.1f %.1f", C_B, LB, Bd);
            accepted.insert(key);
          }
          std::ostringstream os;
          WriteShipFile(os, e.ship);
          ASSERT_NO_THROW(ParseShipFile(os.str(), "grid.yaml")) << what;
          const MmgModel<double> model(e.ship.ship);
          const double U = d.approach_speed;
          const Approach a{U, SelfPropulsionRevolutions(model, U), 0};
          const Integration step{DefaultTimeStep(d.L_pp, U), 0};
          TurningCircle turn;
          turn.heading_change = kPi;
          ZigZag z;
          EXPECT_NO_THROW(SimulateTurningCircle(model, a, turn, step)) << what;
          EXPECT_NO_THROW(SimulateZigZag(model, a, z, step)) << what;
        }
  EXPECT_EQ(ships, 72);
  std::printf("grid of hull forms: %d of %d refused (outside a formula's range)\n", refused, ships);
  // The ordinary hulls of the grid, inside every range: a cargo liner, a coaster, a tanker.
  EXPECT_EQ(accepted.count("0.65 6.0 3.0"), 1u);
  EXPECT_EQ(accepted.count("0.75 6.0 3.0"), 1u);
  EXPECT_EQ(accepted.count("0.85 6.0 3.0"), 1u);
}

}  // namespace
}  // namespace mmgkit
