// Comparisons of a measured run with its prediction (apps/validation.cc), on a "measured" log
// the model itself made, so that the expected values are known exactly.
#include "mmgkit/app/validation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mmgkit/simulate/analysis.h"
#include "tests/simulate/kvlcc2_fixture.h"

namespace mmgkit::app {
namespace {

constexpr double kDeg = kPi / 180;

// A free-running-model log: 100 s of straight running with a helmsman's corrections (one of
// -30 deg and back, beyond 0.8 of the order, and a falling one on the turn's own side), 220 s
// of steady running, then 35 deg to starboard at the gear's rate, held; made by replaying these
// inputs through KVLCC2 itself (1 s samples).
TimeHistory HandSteeredTurn(const test::Kvlcc2& k) {
  TimeHistory inputs;
  inputs.name = "synthetic";
  const double rate = k.file.ship.particulars.rudder_rate;
  for (int i = 0; i <= 1100; ++i) {
    Sample s;
    s.t = i;
    s.delta = i < 20   ? 0
              : i < 25 ? -30 * kDeg
              : i < 30 ? 30 * kDeg
              : i < 40 ? 0
              : i < 60 ? 5 * kDeg
              : i < 70 ? 4 * kDeg
              : i < 80 ? 2 * kDeg
                       : 0;
    if (i >= 300) s.delta = std::min(35 * kDeg, rate * (i - 300));
    s.n = k.approach.n;
    if (i == 0) s.u = k.U;
    inputs.samples.push_back(s);
  }
  return ReplayLog(k.file.ship, inputs).simulated;
}

TEST(CompareLog, LeavesTheHandSteeredApproachOutAndReplaysExactly) {
  const test::Kvlcc2 k;
  const TimeHistory log = HandSteeredTurn(k);
  const Comparison c =
      CompareLog(k.file.ship, "KVLCC2", "", log, "synthetic", Environment(), ReplayOptions());
  EXPECT_FALSE(c.zigzag);
  ASSERT_FALSE(c.notes.empty());
  // The ramp starts at t = 300 s from the neutral rudder held since the last correction ended
  // at 80 s: the comparison starts there (flat parts before a ramp belong to it; the falling
  // correction on the same side before does not).
  EXPECT_NE(c.notes.front().find("compared from t = 80.0 s"), std::string::npos) << c.notes[0];
  ASSERT_FALSE(c.measured.samples.empty());
  EXPECT_EQ(c.measured.samples.front().t, 80);
  for (const IndexPair& i : c.indices) {
    if (i.key != "tactical_diameter_L" && i.key != "advance_L") continue;
    ASSERT_TRUE(i.measured && i.replayed && i.predicted) << i.key;
    // The replay integrates the same inputs at the same samples as the log was made with.
    EXPECT_NEAR(*i.replayed, *i.measured, 1e-9) << i.key;
    // The model's own turn starts from a steady straight approach; this log's approach is not
    // steady (KVLCC2 is marginally course-unstable and still yaws slowly after the
    // corrections), so it is not compared here: Cli.CompareASimulatedLogWithItsOwnModel
    // compares it on a log with a steady approach.
  }
  EXPECT_LT(c.errors.rms_heading, 1e-9);
}

// A log without a manoeuvre (no rudder order at all): no indices, and the comparison says why;
// the replay errors stand.
TEST(CompareLog, AStraightRunHasNoIndicesOnlyReplayErrors) {
  const test::Kvlcc2 k;
  TimeHistory inputs;
  for (int i = 0; i <= 50; ++i) {
    Sample s;
    s.t = i;
    s.n = k.approach.n;
    s.u = i == 0 ? k.U : 0;
    inputs.samples.push_back(s);
  }
  const TimeHistory log = ReplayLog(k.file.ship, inputs).simulated;
  const Comparison c =
      CompareLog(k.file.ship, "KVLCC2", "", log, "straight", Environment(), ReplayOptions());
  EXPECT_FALSE(c.analysed);
  EXPECT_TRUE(c.manoeuvre.samples.empty());
  EXPECT_TRUE(c.indices.empty());
  bool said = false;
  for (const std::string& n : c.notes) said |= n.find("no execute") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_LT(c.errors.rms_heading, 1e-9);  // the replay errors are still there
}

// Orders that are neither a held turn nor a +-angle zig-zag (random orders, berthing) are not
// analysed in auto mode: no index is printed for them.
TEST(CompareLog, RandomOrdersAreNotAnalysedAsAManoeuvre) {
  const test::Kvlcc2 k;
  TimeHistory inputs;
  const double angles[] = {0, 12, -4, 25, 8, -18, 3, 30, -9, 15};
  for (int i = 0; i <= 900; ++i) {
    Sample s;
    s.t = i;
    s.delta = angles[(i / 90) % 10] * kDeg;
    s.n = k.approach.n;
    s.u = i == 0 ? k.U : 0;
    inputs.samples.push_back(s);
  }
  const TimeHistory log = ReplayLog(k.file.ship, inputs).simulated;
  EXPECT_LT(StandardManoeuvreShare(log, LooksLikeZigZag(log)), 0.6);
  const Comparison c =
      CompareLog(k.file.ship, "KVLCC2", "", log, "random", Environment(), ReplayOptions());
  EXPECT_FALSE(c.analysed);
  EXPECT_TRUE(c.indices.empty());
  // Forced, it is analysed all the same.
  const Comparison forced = CompareLog(k.file.ship, "KVLCC2", "", log, "random", Environment(),
                                       ReplayOptions(), Analysis::kZigZag);
  EXPECT_TRUE(forced.analysed);
}

}  // namespace
}  // namespace mmgkit::app
