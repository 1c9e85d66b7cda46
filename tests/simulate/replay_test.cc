#include "mmgkit/simulate/replay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mmgkit/estimators/estimate.h"
#include "mmgkit/simulate/analysis.h"
#include "tests/simulate/kvlcc2_fixture.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

// A simulated 10/10 zig-zag replayed with its own recorded rudder and revolutions must come back:
// the replay integrates the same equations at the same step; it differs only where the steering
// gear's ramp has a corner between two samples (the replay interpolates the rudder linearly), a
// rudder error below rate x step / 2 = 1.2 deg for well under one step at each of the 5 corners.
TEST(Replay, ReproducesASimulatedZigZagFromItsOwnInputs) {
  const test::Kvlcc2 k;
  const TimeHistory sim = SimulateZigZag(k.model, k.approach, ZigZag{}, k.Step(1.0));
  ReplayOptions o;
  o.dt = 1.0;
  const Replay r = ReplayLog(k.file.ship, sim, Environment(), o);
  ASSERT_TRUE(r.complete) << r.stopped;
  ASSERT_EQ(r.simulated.samples.size(), sim.samples.size());
  const ReplayErrors e = CompareHistories(sim, r.simulated, k.L);
  // Bound: the zig-zag's own heading amplitude is 20 deg; a corner error of 1 deg x 1 s in the
  // rudder moves the heading by well under 0.01 deg (the yaw rate changes by about 0.01 deg/s per
  // deg of rudder over a second at this speed).
  EXPECT_LT(e.rms_heading, 0.01 * kDeg);
  EXPECT_LT(e.max_heading, 0.03 * kDeg);
  EXPECT_LT(e.position_at_L[2], 1e-3 * k.L);
  // The replay's analysis finds the same overshoots (same definition, same reversal times).
  // The last extreme is the run's last sample: the replay, a hair off, may not reach it, so the
  // overshoots before it are compared.
  const ZigZagIndices a = AnalyzeZigZag(sim), b = AnalyzeZigZag(r.simulated);
  ASSERT_GE(b.overshoots.size(), 3u);
  ASSERT_GE(a.overshoots.size(), b.overshoots.size());
  for (std::size_t i = 0; i < b.overshoots.size(); ++i)
    EXPECT_NEAR(a.overshoots[i], b.overshoots[i], 0.01 * kDeg);
}

// The log's measured wind is applied when the ship has wind data, at each stage's time: a turn
// in a wind that veers and freshens (simulated with that history) replays onto itself, and
// without the wind it does not.
TEST(Replay, AppliesTheLogsMeasuredWind) {
  const test::Kvlcc2 k;
  // LoadShip builds the wind table from the file's (assumed) windage and method.
  const Ship<double> ship = LoadShip(test::DataPath("ships/kvlcc2.yaml")).ship;
  ASSERT_TRUE(ship.wind.given());
  Environment env;
  env.wind.history_time = {0, 300};
  env.wind.history_speed = {10, 25};
  env.wind.history_from = {60 * kDeg, 120 * kDeg};
  const MmgModel<double> windy(ship, env);
  TurningCircle t;
  t.duration = 300;
  t.heading_change = 10;
  const TimeHistory sim = SimulateTurningCircle(windy, k.approach, t, k.Step(1.0));
  TimeHistory log = sim;
  log.wind_time = env.wind.history_time;
  log.wind_speed = env.wind.history_speed;
  log.wind_from = env.wind.history_from;
  ReplayOptions o;
  o.dt = 1.0;
  const Replay with = ReplayLog(ship, log, Environment(), o);
  EXPECT_TRUE(with.used_wind);
  o.measured_wind = false;
  const Replay without = ReplayLog(ship, log, Environment(), o);
  EXPECT_FALSE(without.used_wind);
  const double e_with = CompareHistories(log, with.simulated, k.L).rms_position;
  const double e_without = CompareHistories(log, without.simulated, k.L).rms_position;
  EXPECT_LT(e_with, 1e-3 * k.L);
  EXPECT_GT(e_without, 100 * e_with);
}

// Errors of known offsets: the heading 1 deg off everywhere, the position 10 m east.
TEST(Replay, ErrorsOfKnownOffsets) {
  const test::Kvlcc2 k;
  const TimeHistory m = SimulateZigZag(k.model, k.approach, ZigZag{}, k.Step(2.0));
  TimeHistory p = m;
  for (Sample& s : p.samples) {
    s.psi += 1 * kDeg;
    s.y += 10;
  }
  const ReplayErrors e = CompareHistories(m, p, k.L);
  EXPECT_NEAR(e.rms_heading, 1 * kDeg, 1e-12);
  EXPECT_NEAR(e.max_heading, 1 * kDeg, 1e-12);
  EXPECT_NEAR(e.rms_position, 10, 1e-9);
  for (double d : e.position_at_L) EXPECT_NEAR(d, 10, 1e-9);
  EXPECT_NEAR(e.rms_speed, 0, 1e-12);
  // A shorter log has no position error at 5 L.
  TimeHistory shortm = m;
  shortm.samples.resize(20);
  EXPECT_TRUE(std::isnan(CompareHistories(shortm, p, k.L).position_at_L[2]));
}

// A model that blows up stops the replay and says when; the samples up to there are kept.
TEST(Replay, DivergenceStopsAndSaysSo) {
  const test::Kvlcc2 k;
  const TimeHistory sim = SimulateZigZag(k.model, k.approach, ZigZag{}, k.Step(1.0));
  Ship<double> bad = k.file.ship;
  bad.hull.N_r = 5;  // yaw damping of the wrong sign, 300 times too large
  const Replay r = ReplayLog(bad, sim);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.stopped.find("the replay diverged at t = "), std::string::npos) << r.stopped;
  EXPECT_LT(r.simulated.samples.size(), sim.samples.size());
}

}  // namespace
}  // namespace mmgkit
