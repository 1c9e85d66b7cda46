// Free-running output-error fitting: a round trip on simulated trials with seeded noise.
#include "mmgkit/identify/trials.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "mmgkit/database/ship_file.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/identify/captive.h"
#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "mmgkit/simulate/simulation.h"
#include "tests/test_data.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

// Simulated trials of the published KVLCC2 (full scale): a 35 deg port turn and a 10/10
// zig-zag starting to port, sampled every 1 s, with seeded noise on every measured channel.
std::vector<TimeHistory> Trials(const Ship<double>& ship, unsigned seed) {
  const MmgModel<double> model(ship);
  const double U = 7.97, L = ship.particulars.L_pp;
  const Approach a{U, SelfPropulsionRevolutions(model, U), 0};
  const Integration fine{0.01 * L / U, 0};
  TurningCircle turn;
  turn.side = -1;
  turn.heading_change = 1.5 * kPi;
  ZigZag z;
  z.first_side = -1;
  std::vector<TimeHistory> out = {SimulateTurningCircle(model, a, turn, fine),
                                  SimulateZigZag(model, a, z, fine)};
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  for (TimeHistory& th : out) {
    TimeHistory sampled;
    double next = 0;
    for (const Sample& s : th.samples) {
      if (s.t + 1e-9 < next) continue;
      Sample m = s;
      // Noise as from a trial's sensors: heading 0.1 deg, yaw rate 0.005 deg/s, velocities
      // 0.01 m/s (a DGPS-Doppler log), rudder 0.1 deg.
      m.psi += 0.1 * kDeg * g(rng);
      m.r += 0.005 * kDeg * g(rng);
      m.u += 0.01 * g(rng);
      m.v += 0.01 * g(rng);
      m.delta += 0.1 * kDeg * g(rng);
      sampled.samples.push_back(m);
      next += 1.0;
    }
    out[&th - &out[0]] = sampled;
  }
  return out;
}

// Noise sigmas that are not positive, and a log with a NaN or time going back, are refused
// before the fit (Ceres would otherwise fail on infinite residuals, far from the cause).
TEST(FitTrials, RefusesNoiseAndLogsItCannotUse) {
  const Ship<double> ship = LoadShipFile(test::DataPath("ships/kvlcc2.yaml")).ship;
  std::vector<TimeHistory> logs = Trials(ship, 1);
  const auto message = [&](const TrialFitOptions& o, const std::vector<TimeHistory>& l) {
    try {
      FitTrials(ship, l, {"hull.N_r"}, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TrialFitOptions o;
  o.sigma_psi = 0;
  EXPECT_NE(message(o, logs).find("sigma_psi must be a positive number"), std::string::npos);
  o = TrialFitOptions();
  o.prior_relative_sigma = -1;
  EXPECT_NE(message(o, logs).find("prior"), std::string::npos);
  o = TrialFitOptions();
  logs[1].samples[5].psi = std::nan("");
  EXPECT_NE(message(o, logs).find("trial log 2, sample 5 has a value that is not finite"),
            std::string::npos);
}

// Issue 4 round trip: ten coefficients 20 % off at the start, recovered from the two noisy runs:
// the linear derivatives within 3 %, the non-linear ones within 15 % (noise above).
TEST(FitTrials, RoundTripRecoversTheCoefficients) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const Ship<double> truth = LoadShipFile(test::DataPath("ships/kvlcc2.yaml")).ship;
  const std::vector<TimeHistory> logs = Trials(truth, 20261214);
  const std::vector<std::string> linear = {"hull.Y_v", "hull.Y_r", "hull.N_v", "hull.N_r"};
  const std::vector<std::string> nonlinear = {"hull.Y_vvv",
                                              "hull.Y_vrr",
                                              "hull.N_vvr",
                                              "hull.N_rrr",
                                              "interaction.gamma_R_pos",
                                              "interaction.gamma_R_neg"};
  std::vector<std::string> names = linear;
  names.insert(names.end(), nonlinear.begin(), nonlinear.end());
  Ship<double> start = truth;
  start.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint) {
    if (std::find(names.begin(), names.end(), std::string(g) + "." + n) != names.end()) v *= 1.2;
  });
  TrialFitOptions o;
  o.sigma_psi = 0.1 * kDeg;
  o.sigma_r = 0.005 * kDeg;
  o.sigma_u = o.sigma_v = 0.01;
  const FitResult fit = FitTrials(start, logs, names, o);
  std::printf("  %s\n", fit.report.c_str());
  const std::vector<std::string> all = CoefficientNames(truth);
  Ship<double> t = truth;
  std::vector<double> tv;
  t.VisitCoefficients([&](const char*, const char*, double& v, Constraint) { tv.push_back(v); });
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double want = tv[std::find(all.begin(), all.end(), names[k]) - all.begin()];
    std::printf("  %-24s start %9.4f fitted %9.4f +- %.4f truth %9.4f\n", names[k].c_str(),
                fit.initial[k], fit.values[k], fit.std_errors[k], want);
    const bool is_linear = std::find(linear.begin(), linear.end(), names[k]) != linear.end();
    EXPECT_NEAR(fit.values[k] / want, 1, is_linear ? 0.03 : 0.15) << names[k];
    // The standard errors are honest: each estimate within 4 of them of the truth.
    EXPECT_LT(std::abs(fit.values[k] - want), 4 * fit.std_errors[k]) << names[k];
  }
  EXPECT_TRUE(fit.converged) << fit.report;
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

std::string Marin(const char* name) {
  return test::SharedPath(std::string("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_") + name +
                          "_m.dat");
}

struct Predicted {
  double advance, tactical, os1, os2;
};

// The starboard 35 deg turn and the 10/10 zig-zag starting to starboard, at MARIN's approach
// speed and 91.7 rpm, in ship lengths and degrees.
Predicted Predict(const Ship<double>& ship, double U) {
  const MmgModel<double> model(ship);
  const Approach a{U, 91.7 / 60, 0};
  const Integration step{DefaultTimeStep(320, U), 0};
  TurningCircle turn;
  turn.heading_change = kPi;
  const TurningIndices t = AnalyzeTurning(SimulateTurningCircle(model, a, turn, step), 320);
  const ZigZagIndices z = AnalyzeZigZag(SimulateZigZag(model, a, ZigZag{}, step));
  return {*t.advance / 320, *t.tactical_diameter / 320, z.overshoots[0] / kDeg,
          z.overshoots[1] / kDeg};
}

// Held-out validation (issues 4 and 10): fit on the MARIN 35 deg port turn and the 10/10
// zig-zag starting to port, predict the starboard turn and the 10/10 starting to starboard,
// which were not used. The ship's asymmetry is fitted as the propeller's ahead yaw moment N_T
// (carried into predictions) instead of a neutral rudder offset per log (which is not): with
// offsets, the unseen second overshoot came out at 35.2 deg against 22.0 measured (start 14.7).
// Printed before and after (the note has the table). Asserted: the fit converges, lowers the
// cost tenfold, finds the asymmetry on the side the fitted offsets showed (a port neutral rudder,
// i.e. a moment to starboard), and predicts both unseen overshoots closer than the start model.
// Not asserted, because it is not so: the unseen turn's tactical diameter, which the fit
// predicts worse (MARIN's ship turns 8 % tighter to port than to starboard, an asymmetry no
// fitted term reproduces on the other side; docs/validation.md).
TEST(FitTrials, MarinFitPredictsTheUnseenRuns) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  Ship<double> start = LoadShipFile(test::DataPath("ships/kvlcc2.yaml")).ship;
  start.lateral_given = true;  // the ahead walk alone (Y_T = N_T = 0 to start with)
  const std::vector<TimeHistory> logs = {ReadMarinFreeRunning(Marin("tc_35")),
                                         ReadMarinFreeRunning(Marin("zz_10"))};
  const std::vector<std::string> names = {"hull.Y_v",
                                          "hull.Y_r",
                                          "hull.N_v",
                                          "hull.N_r",
                                          "hull.Y_vvv",
                                          "hull.Y_vrr",
                                          "hull.N_vvr",
                                          "hull.N_rrr",
                                          "interaction.gamma_R_pos",
                                          "interaction.gamma_R_neg",
                                          "hull.R_0",
                                          "interaction.epsilon",
                                          "propeller_lateral.N_T"};
  TrialFitOptions o;
  o.max_iterations = 200;
  const FitResult fit = FitTrials(start, logs, names, o);
  EXPECT_TRUE(fit.converged) << fit.report;
  EXPECT_LT(fit.cost, 0.1 * fit.initial_cost);
  EXPECT_GT(fit.values.back(), 0);  // N_T: bow to starboard
  const TurningIndices mt = AnalyzeTurning(ReadMarinFreeRunning(Marin("tc_-35")), 320);
  const ZigZagIndices mz = AnalyzeZigZag(ReadMarinFreeRunning(Marin("zz_-10")));
  const double U = mt.execute.speed;
  const Predicted before = Predict(start, U), after = Predict(ApplyFit(start, fit), U);
  const Predicted measured{*mt.advance / 320, *mt.tactical_diameter / 320, mz.overshoots[0] / kDeg,
                           mz.overshoots[1] / kDeg};
  std::printf("  %s, %.2f s, N_T %.4f\n", fit.report.c_str(), fit.seconds, fit.values.back());
  std::printf("  unseen runs   advance  TD     1st OS  2nd OS\n");
  for (const auto& [label, p] : {std::pair<const char*, Predicted>{"measured", measured},
                                 {"before", before},
                                 {"after", after}})
    std::printf("  %-12s %6.2f L %5.2f L %5.1f  %5.1f deg\n", label, p.advance, p.tactical, p.os1,
                p.os2);
  EXPECT_LT(std::abs(after.os1 - measured.os1), std::abs(before.os1 - measured.os1));
  EXPECT_LT(std::abs(after.os2 - measured.os2), std::abs(before.os2 - measured.os2));
}

}  // namespace
}  // namespace mmgkit
