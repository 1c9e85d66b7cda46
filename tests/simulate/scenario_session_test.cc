// ScenarioSession (the interactive simulator's run): advanced in pieces it is the run of
// SimulateScenario, and an order given at its time t is the time order `at: t` of a run from
// the start. The expectations are exact (bit for bit, no tolerance): the session takes the same
// RK4 steps with the same controls as that run, by construction of the replay semantics
// (scenario_session.h), so any difference is a bug, not round-off.
#include "mmgkit/simulate/scenario_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/scenario_command.h"
#include "mmgkit/simulate/engine.h"
#include "tests/test_data.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

// A bundled scenario set up as `mmgkit run` sets it up (apps/scenario_command.cc).
app::cli::ScenarioSetup Bundled(const std::string& name) {
  namespace po = app::cli::po;
  po::variables_map vm;  // the estimation options at their defaults, as with no options given
  const char* argv[] = {"mmgkit"};
  po::store(po::parse_command_line(1, argv, app::cli::EstimationOptions()), vm);
  po::notify(vm);
  return app::cli::SetUpScenario(test::DataPath("scenarios/" + name + ".yaml"), nullptr, vm);
}

// Bit for bit: two doubles with the same bits (NaN included, -0 and +0 told apart).
bool Bits(double a, double b) {
  std::uint64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia == ib;
}

#define EXPECT_BITS(a, b, i) \
  EXPECT_TRUE(Bits(a, b)) << #a << " at sample " << i << ": " << (a) << " vs " << (b)

void ExpectSameSample(const Sample& a, const Sample& b, std::size_t i, bool event_too = true) {
  EXPECT_BITS(a.t, b.t, i);
  EXPECT_BITS(a.x, b.x, i);
  EXPECT_BITS(a.y, b.y, i);
  EXPECT_BITS(a.psi, b.psi, i);
  EXPECT_BITS(a.u, b.u, i);
  EXPECT_BITS(a.v, b.v, i);
  EXPECT_BITS(a.r, b.r, i);
  EXPECT_BITS(a.phi, b.phi, i);
  EXPECT_BITS(a.p, b.p, i);
  EXPECT_BITS(a.delta, b.delta, i);
  EXPECT_BITS(a.rudder_command, b.rudder_command, i);
  EXPECT_BITS(a.n, b.n, i);
  EXPECT_BITS(a.track, b.track, i);
  if (event_too) {
    EXPECT_EQ(a.event, b.event) << "at sample " << i << ", t = " << a.t;
  }
}

// `expected` (SimulateScenario) against `got` (the session's run), every field. `open_end`: the
// expected run is the replay of a session still running, with its duration set to the
// session's time: that replay's last sample is marked as the duration's end, which the running
// session's is not (it has not ended), and only the replay has an end reason.
void ExpectSameRun(const ScenarioRun& expected, const ScenarioRun& got, bool open_end) {
  const std::vector<Sample>& e = expected.history.samples;
  const std::vector<Sample>& g = got.history.samples;
  ASSERT_EQ(e.size(), g.size());
  ASSERT_EQ(expected.water.size(), e.size());
  ASSERT_EQ(got.water.size(), g.size());
  EXPECT_EQ(expected.history.name, got.history.name);
  for (std::size_t i = 0; i < e.size(); ++i) {
    const bool last = i + 1 == e.size();
    ExpectSameSample(e[i], g[i], i, !(open_end && last));
    const WaterSample &we = expected.water[i], &wg = got.water[i];
    EXPECT_BITS(we.depth, wg.depth, i);
    EXPECT_BITS(we.under_keel, wg.under_keel, i);
    EXPECT_BITS(we.squat, wg.squat, i);
    EXPECT_BITS(we.Fnh, wg.Fnh, i);
    EXPECT_BITS(we.bank_clearance, wg.bank_clearance, i);
    EXPECT_BITS(we.y_B, wg.y_B, i);
  }
  ASSERT_EQ(expected.events.size(), got.events.size());
  for (std::size_t i = 0; i < expected.events.size(); ++i) {
    EXPECT_BITS(expected.events[i].t, got.events[i].t, i);
    EXPECT_EQ(expected.events[i].what, got.events[i].what) << "event " << i;
  }
  ASSERT_EQ(expected.autopilot.size(), got.autopilot.size());
  for (std::size_t i = 0; i < expected.autopilot.size(); ++i) {
    const AutopilotSample &a = expected.autopilot[i], &b = got.autopilot[i];
    EXPECT_BITS(a.t, b.t, i);
    EXPECT_BITS(a.heading, b.heading, i);
    EXPECT_BITS(a.heading_order, b.heading_order, i);
    EXPECT_BITS(a.rudder, b.rudder, i);
    EXPECT_BITS(a.rudder_command, b.rudder_command, i);
    EXPECT_BITS(a.speed, b.speed, i);
    EXPECT_BITS(a.cross_track, b.cross_track, i);
    EXPECT_BITS(a.power, b.power, i);
  }
  if (open_end) {
    EXPECT_TRUE(e.back().event);  // the replay's end of duration
    EXPECT_EQ(expected.end_reason, "end of the scenario's duration");
    EXPECT_EQ(got.end_reason, "");
  } else {
    EXPECT_EQ(expected.end_reason, got.end_reason);
  }
}

// The session's orders replayed by a run from the start that ends at the session's time, as
// `mmgkit run` replays the order log of `mmgkit serve`.
ScenarioRun Replay(const MmgModel<double>& model, const ScenarioSession& session, double n0,
                   double rated_n) {
  Scenario s = session.scenario();
  s.duration = session.time();
  return SimulateScenario(model, s, n0, rated_n);
}

ScenarioOrder Rudder(double deg) {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kRudder;
  o.value = deg * kDeg;
  return o;
}
ScenarioOrder Revolutions(double rpm) {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kRevolutions;
  o.value = rpm / 60;
  return o;
}
ScenarioOrder TelegraphOrder(Telegraph t) {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kTelegraph;
  o.telegraph = t;
  return o;
}
ScenarioOrder Thruster(int device, double fraction) {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kThruster;
  o.device = device;
  o.value = fraction;
  return o;
}
ScenarioOrder Tug(int device, double tonnes, double direction_deg, bool earth) {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kExternalForce;
  o.device = device;
  o.value = tonnes * 1000 * kStandardGravity;
  o.direction = direction_deg * kDeg;
  o.earth_axes = earth;
  return o;
}
ScenarioOrder Autopilot(double deg) {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kAutopilot;
  o.value = deg * kDeg;
  return o;
}
ScenarioOrder AutopilotOff() {
  ScenarioOrder o;
  o.kind = ScenarioOrder::Kind::kAutopilotOff;
  return o;
}

// Advances in pieces of uneven length (a person's real-time loop: frames of varying length).
void AdvanceUnevenly(ScenarioSession& s, double t_until) {
  const double pieces[] = {0.37, 3.1, 0.05, 17.3, 1.0, 0.61};
  for (int i = 0; s.time() < t_until; ++i)
    if (!s.AdvanceTo(std::min(t_until, s.time() + pieces[i % 6]))) return;
}

// (a) Without live orders the session is SimulateScenario's run: where the pieces end changes
// no step (the stepper rests between steps and resumes the same loop).
TEST(ScenarioSession, WithoutOrdersIsTheRunOfTheScenario) {
  for (const char* name : {"berthing", "canal_transit"}) {
    SCOPED_TRACE(name);
    const app::cli::ScenarioSetup setup = Bundled(name);
    const Scenario& sc = setup.file.scenario;
    const ScenarioRun expected = SimulateScenario(*setup.model, sc, setup.initial_n, setup.rated_n);
    ScenarioSession session(*setup.model, sc, setup.initial_n, setup.rated_n);
    AdvanceUnevenly(session, 1e9);
    EXPECT_TRUE(session.ended());
    EXPECT_FALSE(session.AdvanceTo(1e9));
    ExpectSameRun(expected, session.run(), false);
    EXPECT_FALSE(expected.end_reason.empty());
  }
}

// (b) Berthing (S-175, thrusters, a tug, a depth grid and a quay): orders given live, each
// replayed as a time order at the session's time. Every hard path of the loop: an order at
// t = 0 before the first step, a rudder order while the rudder is still moving, the autopilot
// on and off, two orders at the same time, thruster and tug ramps in both axes, revolutions,
// and an order right after a conditional order fired at a located event.
TEST(ScenarioSession, LiveOrdersReplayBitForBitBerthing) {
  const app::cli::ScenarioSetup setup = Bundled("berthing");
  const MmgModel<double>& model = *setup.model;
  Scenario sc = setup.file.scenario;
  sc.duration = 1e6;  // a live session runs open-ended
  ScenarioSession s(model, sc, setup.initial_n, setup.rated_n);
  s.Give(Thruster(0, 0.2));  // at t = 0, given in the first step's start as `at: 0` is
  AdvanceUnevenly(s, 20);
  s.Give(Rudder(10));  // the autopilot (at: 0) gives way to the hand rudder
  s.AdvanceTo(s.time() + 1);
  const Sample& moving = s.run().history.samples.back();
  ASSERT_NE(moving.delta, moving.rudder_command);  // the rudder still moving to 10 deg
  s.Give(Rudder(-10));
  AdvanceUnevenly(s, 60);
  s.Give(Autopilot(2));
  AdvanceUnevenly(s, 90);
  s.Give(AutopilotOff());  // two orders at one time
  s.Give(Rudder(0));
  s.Give(Tug(0, 10, 45, true));  // earth axes
  AdvanceUnevenly(s, 110);
  s.Give(Tug(0, 5, 90, false));  // ship axes: the force in being turned into them
  s.Give(Thruster(1, -0.5));
  s.Give(Autopilot(0));
  // Until the conditional order at x = 500 m (revolutions -30 rpm, scenario line 60) fires at
  // its located event, then at once an order: the session rests only past that step's planned
  // end, where a replay's step plan is the same.
  const std::size_t events = s.run().events.size();
  while (s.run().events.size() == events) ASSERT_TRUE(s.AdvanceTo(s.time() + 0.01));
  ASSERT_EQ(s.run().events.back().what, "revolutions -30.0 rpm");
  EXPECT_GT(s.time(), s.run().events.back().t);
  EXPECT_LT(s.time(), s.run().events.back().t + sc.dt + 1e-9);
  s.Give(Revolutions(20));
  AdvanceUnevenly(s, s.time() + 30);
  ASSERT_FALSE(s.ended());
  ExpectSameRun(Replay(model, s, setup.initial_n, setup.rated_n), s.run(), true);
  EXPECT_EQ(s.scenario().orders.size(), setup.file.scenario.orders.size() + 11);
}

// (b) Orders given at the time of the scenario's own time orders (berthing, at 600 s: bow
// thruster 25 %, stern thruster 0, tug 0): the session's step ending at 600 s gave those, the
// live ones follow in the order the replay's one switch there gives them (by index).
TEST(ScenarioSession, LiveOrdersAtTheTimeOfScenarioOrders) {
  const app::cli::ScenarioSetup setup = Bundled("berthing");
  const MmgModel<double>& model = *setup.model;
  Scenario sc = setup.file.scenario;
  sc.duration = 1e6;
  ScenarioSession s(model, sc, setup.initial_n, setup.rated_n);
  ASSERT_TRUE(s.AdvanceTo(600));
  ASSERT_EQ(s.time(), 600);  // a switch time: a step ends on it
  ASSERT_TRUE(s.run().history.samples.back().event);
  ASSERT_EQ(s.run().events.back().t, 600);
  s.Give(Tug(0, 3, 90, false));
  s.Give(Thruster(0, 0.5));
  EXPECT_EQ(s.run().events.back().what, "thruster bow 50 %");
  AdvanceUnevenly(s, 700);
  ASSERT_FALSE(s.ended());
  ExpectSameRun(Replay(model, s, setup.initial_n, setup.rated_n), s.run(), true);
}

// (b) The tanker entering port (KVLCC2 in wind with gusts, waves, a current that changes with
// time, track keeping): the step's time enters the forces, and the autopilot keeps a track.
TEST(ScenarioSession, LiveOrdersReplayBitForBitTankerPortEntry) {
  const app::cli::ScenarioSetup setup = Bundled("tanker_port_entry");
  const MmgModel<double>& model = *setup.model;
  Scenario sc = setup.file.scenario;
  sc.duration = 1e6;
  ScenarioSession s(model, sc, setup.initial_n, setup.rated_n);
  s.Give(Revolutions(40));  // at t = 0, with the track keeping of `at: 0`
  AdvanceUnevenly(s, 100.5);
  s.Give(Autopilot(10));  // the track keeping replaced by a heading
  AdvanceUnevenly(s, 180);
  s.Give(Rudder(-20));
  s.AdvanceTo(s.time() + 2);
  s.Give(Rudder(5));  // while the rudder still moves
  AdvanceUnevenly(s, 260);
  s.Give(Autopilot(0));
  s.Give(Revolutions(50));
  AdvanceUnevenly(s, 400);
  ASSERT_FALSE(s.ended());
  ExpectSameRun(Replay(model, s, setup.initial_n, setup.rated_n), s.run(), true);
}

// (b) An engine-driven ship (none of the bundled files has an engine: one sized from the
// canal transit's start as docs/engines.md sizes it, EngineForApproach) with a step of 2 s,
// longer than the governor's sub-step (at most 1 s, EngineSubstep): the session rests only at
// recorded samples, and telegraph orders reach the engine's set-point.
TEST(ScenarioSession, LiveOrdersReplayBitForBitEngineShip) {
  app::cli::ScenarioSetup setup = Bundled("canal_transit");
  Ship<double> ship = setup.ship.ship;
  {
    const MmgModel<double> plain(ship, setup.file.scenario.environment);
    State<double> x0 = State<double>::Zero();
    x0[kU] = setup.file.scenario.initial.u;
    x0[kN] = x0[kN2] = setup.initial_n;
    const double torque = plain.PropellerLoad(x0, Controls{0, setup.initial_n}).torque;
    ship.engine = EngineForApproach(EngineType::kSlowSpeedDiesel,
                                    2 * kPi * setup.initial_n * torque, setup.initial_n);
  }
  const MmgModel<double> model(ship, setup.file.scenario.environment);
  ASSERT_TRUE(model.engine_driven());
  Scenario sc = setup.file.scenario;
  sc.duration = 1e6;
  sc.dt = 2;
  const double rated_n = ship.engine->rated_n;
  ScenarioSession s(model, sc, setup.initial_n, rated_n);
  AdvanceUnevenly(s, 41.3);
  s.Give(TelegraphOrder(Telegraph::kHalfAhead));
  AdvanceUnevenly(s, 90);
  s.Give(Rudder(15));
  s.Give(TelegraphOrder(Telegraph::kSlowAstern));
  AdvanceUnevenly(s, 150);
  s.Give(Autopilot(0));
  s.Give(Revolutions(0.5 * rated_n * 60));
  AdvanceUnevenly(s, 250);
  ASSERT_FALSE(s.ended());
  // Every rest was at a recorded sample (sub-step ends are not recorded).
  EXPECT_EQ(s.run().history.samples.back().t, s.time());
  ExpectSameRun(Replay(model, s, setup.initial_n, rated_n), s.run(), true);
}

// (c) An order for a thruster or tug the ship or harbour does not have is refused, and the
// session is as before: the same orders, history and events, and it runs on as the scenario.
TEST(ScenarioSession, UnknownDeviceIsRefusedAndChangesNothing) {
  const app::cli::ScenarioSetup setup = Bundled("berthing");
  const Scenario& sc = setup.file.scenario;
  ScenarioSession s(*setup.model, sc, setup.initial_n, setup.rated_n);
  EXPECT_THROW(s.Give(Thruster(2, 0.5)), std::invalid_argument);  // before the first step
  s.AdvanceTo(50);
  const std::size_t samples = s.run().history.samples.size(), events = s.run().events.size();
  const Sample last = s.run().history.samples.back();
  EXPECT_THROW(s.Give(Thruster(2, 0.5)), std::invalid_argument);  // two thrusters: 0, 1
  EXPECT_THROW(s.Give(Thruster(-1, 0.5)), std::invalid_argument);
  EXPECT_THROW(s.Give(Tug(1, 10, 0, false)), std::invalid_argument);  // one tug: 0
  // No rated revolutions (the S-175 file has no engine nor service revolutions): `mmgkit run`
  // refuses a telegraph order in the log, so the session does too.
  ASSERT_EQ(setup.rated_n, 0);
  EXPECT_THROW(s.Give(TelegraphOrder(Telegraph::kHalfAhead)), std::invalid_argument);
  EXPECT_EQ(s.scenario().orders.size(), sc.orders.size());
  EXPECT_EQ(s.run().history.samples.size(), samples);
  EXPECT_EQ(s.run().events.size(), events);
  ExpectSameSample(last, s.run().history.samples.back(), samples - 1);
  AdvanceUnevenly(s, 1e9);
  ExpectSameRun(SimulateScenario(*setup.model, sc, setup.initial_n, setup.rated_n), s.run(), false);
}

// (d) Once ended (the duration, an end order, bank contact) the session advances no more and
// refuses orders.
TEST(ScenarioSession, EndedSessionRefusesOrders) {
  const app::cli::ScenarioSetup setup = Bundled("berthing");
  const MmgModel<double>& model = *setup.model;
  {
    Scenario sc = setup.file.scenario;
    sc.duration = 100;
    ScenarioSession s(model, sc, setup.initial_n, setup.rated_n);
    EXPECT_FALSE(s.AdvanceTo(1e9));
    EXPECT_TRUE(s.ended());
    EXPECT_EQ(s.run().end_reason, "end of the scenario's duration");
    EXPECT_EQ(s.time(), 100);  // the duration is a switch time: the last step ends on it
    EXPECT_THROW(s.Give(Rudder(5)), std::invalid_argument);
    EXPECT_FALSE(s.AdvanceTo(2e9));
  }
  {
    Scenario sc = setup.file.scenario;
    sc.duration = 1e6;
    ScenarioSession s(model, sc, setup.initial_n, setup.rated_n);
    s.AdvanceTo(30);
    ScenarioOrder end;
    end.kind = ScenarioOrder::Kind::kEnd;
    s.Give(end);
    EXPECT_TRUE(s.ended());
    EXPECT_FALSE(s.AdvanceTo(1e9));
    EXPECT_THROW(s.Give(Rudder(5)), std::invalid_argument);
    // A run from the start with the end order at that time ends there the same way.
    ExpectSameRun(SimulateScenario(model, s.scenario(), setup.initial_n, setup.rated_n), s.run(),
                  false);
    EXPECT_EQ(s.run().end_reason, "end order (scenario line 0)");
  }
  {
    // Hard to starboard at full revolutions onto the quay 150 m to starboard.
    Scenario sc = setup.file.scenario;
    sc.duration = 1e6;
    ScenarioSession s(model, sc, setup.initial_n, setup.rated_n);
    s.AdvanceTo(10);
    s.Give(Rudder(35));
    s.Give(Revolutions(60));
    while (s.AdvanceTo(s.time() + 5)) ASSERT_LT(s.time(), 3000);
    EXPECT_NE(s.run().end_reason.find("bank contact"), std::string::npos) << s.run().end_reason;
    EXPECT_THROW(s.Give(Rudder(0)), std::invalid_argument);
    // The contact is an event of the run itself: a replay with the session's own (long)
    // duration meets it at the same time.
    ExpectSameRun(SimulateScenario(model, s.scenario(), setup.initial_n, setup.rated_n), s.run(),
                  false);
  }
}

// Divergence (a step far beyond RK4's stability) throws SimulationError and ends the session.
TEST(ScenarioSession, DivergenceEndsTheSession) {
  const app::cli::ScenarioSetup setup = Bundled("berthing");
  Scenario sc = setup.file.scenario;
  sc.dt = 400;
  ScenarioSession s(*setup.model, sc, setup.initial_n, setup.rated_n);
  EXPECT_THROW(s.AdvanceTo(1e6), SimulationError);
  EXPECT_TRUE(s.ended());
  EXPECT_FALSE(s.AdvanceTo(1e6));
  try {
    s.Give(Rudder(5));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mmgkit
