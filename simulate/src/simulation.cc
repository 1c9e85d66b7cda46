#include "mmgkit/simulate/simulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "mmgkit/simulate/integrator.h"
#include "mmgkit/simulate/scenario.h"
#include "mmgkit/simulate/scenario_session.h"

namespace mmgkit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = kPi / 180;

// What the orders of every manoeuvre share; a manoeuvre declares again what it does otherwise
// (the run loop is a template over the orders: no virtual calls).
class OrdersBase {
 public:
  const Controls& controls() const { return controls_; }
  bool done() const { return done_; }
  bool has_event() const { return false; }
  double switch_time() const { return switch_time_; }
  double Event(const State<double>&) const { return -1; }
  void OnEvent(double, const State<double>&) {}
  void BeginStep(double, const State<double>&) {}
  bool autopilot() const { return false; }
  bool Lost(const State<double>&) const { return false; }

 protected:
  Controls controls_;
  double switch_time_ = kInf;
  bool done_ = false;
};

// Orders of one manoeuvre: the controls in force, at most one armed event function g(x) that
// fires when it crosses from negative to >= 0, and an optional stop or switch time.
// A turning circle: the events are the 90 deg milestones of heading change.
class TurningOrders : public OrdersBase {
 public:
  TurningOrders(const TurningCircle& turn, const Approach& a, double pull_out_duration)
      : turn_(turn), psi0_(a.heading), pull_out_duration_(pull_out_duration) {
    controls_ = {turn.side * turn.rudder, a.n};
    switch_time_ = turn.duration > 0 ? turn.duration : kInf;
  }
  bool has_event() const { return turning_; }
  double Event(const State<double>& x) const {
    return turn_.side * (x[kPsi] - psi0_) - (milestone_ + 1) * (0.5 * kPi);
  }
  void OnEvent(double t, const State<double>&) {
    ++milestone_;
    if (milestone_ * 0.5 * kPi >= turn_.heading_change - 1e-9) EndTurning(t);
  }
  bool OnSwitchTime(double t) {
    if (turning_)
      EndTurning(t);
    else
      done_ = true;
    return false;
  }
  // Where the manoeuvre stands, for a run that did not finish.
  std::string Describe(const State<double>& x) const {
    std::ostringstream os;
    os.precision(3);
    os << "heading changed " << turn_.side * (x[kPsi] - psi0_) / kDeg << " deg of "
       << turn_.heading_change / kDeg << " deg";
    return os.str();
  }

 private:
  void EndTurning(double t) {
    turning_ = false;
    if (!turn_.pull_out) {
      done_ = true;
      return;
    }
    controls_.rudder_command = 0;
    switch_time_ = t + pull_out_duration_;
  }

  TurningCircle turn_;
  double psi0_, pull_out_duration_;
  int milestone_ = 0;
  bool turning_ = true;
};

// A zig-zag: events alternate between "heading deviation reaches the check angle" (reverse the
// rudder) and "yaw rate changes sign" (the heading extreme, where the overshoot is read).
class ZigZagOrders : public OrdersBase {
 public:
  ZigZagOrders(const ZigZag& z, const Approach& a) : z_(z), psi0_(a.heading), side_(z.first_side) {
    controls_ = {side_ * z.rudder, a.n};
  }
  bool has_event() const { return true; }
  double Event(const State<double>& x) const {
    if (seeking_extreme_) return -previous_side_ * x[kR];
    return side_ * (x[kPsi] - psi0_) - z_.check;
  }
  void OnEvent(double, const State<double>&) {
    if (seeking_extreme_) {
      seeking_extreme_ = false;
      done_ = reversals_ >= z_.reversals;
      return;
    }
    ++reversals_;
    previous_side_ = side_;
    side_ = -side_;
    controls_.rudder_command = side_ * z_.rudder;
    seeking_extreme_ = true;
  }
  bool OnSwitchTime(double) { return false; }
  // Half a turn away from the original course the rudder has lost the ship: no overshoot can be
  // read any more, so the run stops at once instead of running on to the time limit.
  bool Lost(const State<double>& x) const { return std::abs(x[kPsi] - psi0_) > kPi; }
  std::string Describe(const State<double>& x) const {
    std::ostringstream os;
    os.precision(3);
    os << "after " << reversals_ << " of " << z_.reversals << " rudder reversals, ";
    if (seeking_extreme_) {
      os << "the heading still swings " << (previous_side_ > 0 ? "to starboard" : "to port")
         << " against the reversed rudder (deviation " << previous_side_ * (x[kPsi] - psi0_) / kDeg
         << " deg): the rudder cannot check it";
    } else {
      os << "the heading deviation is " << side_ * (x[kPsi] - psi0_) / kDeg
         << " deg towards the check angle of " << z_.check / kDeg << " deg and "
         << (side_ * x[kR] > 0 ? "grows too slowly" : "no longer grows")
         << ": the rudder cannot turn the ship that far";
    }
    return os.str();
  }

 private:
  ZigZag z_;
  double psi0_;
  int side_, previous_side_ = 0, reversals_ = 0;
  bool seeking_extreme_ = false;
};

// A spiral (Dieudonne): the rudder held at each angle of a list for a fixed time, without a
// restart between holds, so an unstable ship shows its hysteresis loop. The sample at the end of
// each hold is marked as an event: the steady state the analysis reads.
class SpiralOrders : public OrdersBase {
 public:
  SpiralOrders(const Spiral& s, const Approach& a, double hold) : s_(s), hold_(hold) {
    controls_ = {s.rudders.front(), a.n};
    switch_time_ = hold;
  }
  bool OnSwitchTime(double t) {
    if (++index_ >= s_.rudders.size()) {
      done_ = true;
    } else {
      controls_.rudder_command = s_.rudders[index_];
      switch_time_ = t + hold_;
    }
    return true;
  }
  std::string Describe(const State<double>&) const {
    std::ostringstream os;
    os << "hold " << index_ + 1 << " of " << s_.rudders.size();
    return os.str();
  }

 private:
  Spiral s_;
  double hold_;
  std::size_t index_ = 0;
};

// A reverse spiral (Bech): a yaw-rate autopilot holds each ordered r' = r L/U of a list for a
// fixed time; the mean rudder it needs is the result. PI on r' (gains in rudder radians per unit
// r' and per unit r' L/U of time), updated at the start of each step.
class ReverseSpiralOrders : public OrdersBase {
 public:
  ReverseSpiralOrders(const ReverseSpiral& s, const Approach& a, double hold, double L,
                      double max_rudder)
      : s_(s), hold_(hold), L_(L), max_rudder_(max_rudder) {
    controls_ = {0, a.n};
    switch_time_ = hold;
  }
  bool OnSwitchTime(double t) {
    if (++index_ >= s_.yaw_rates.size())
      done_ = true;
    else
      switch_time_ = t + hold_;
    return true;
  }
  // The rudder order changes every step: ending steps where the rudder reaches it would split
  // the step without end, so the kink stays inside the step (RK4's order drops locally).
  bool autopilot() const { return true; }
  void BeginStep(double t, const State<double>& x) {
    const double U = std::max(std::hypot(x[kU], x[kV]), 1e-6);
    const double error = s_.yaw_rates[index_] - x[kR] * L_ / U;
    const double increment = t > last_t_ ? error * (t - last_t_) * U / L_ : 0;
    last_t_ = t;
    double command = s_.gain * error + s_.integral_gain * (integral_ + increment);
    // Anti-windup: while the rudder is at its limit the integral is held.
    if (std::abs(command) > max_rudder_)
      command = std::copysign(max_rudder_, command);
    else
      integral_ += increment;
    controls_.rudder_command = command;
  }
  std::string Describe(const State<double>&) const {
    std::ostringstream os;
    os << "yaw-rate order " << index_ + 1 << " of " << s_.yaw_rates.size();
    return os.str();
  }

 private:
  ReverseSpiral s_;
  double hold_, L_, max_rudder_;
  double integral_ = 0, last_t_ = 0;
  std::size_t index_ = 0;
};

// An engine order at t = 0 (stopping, coasting, speed change) with the rudder held: the run ends
// when the event fires (dead in water: u falls through zero; coasting: the speed falls to the
// given fraction) or, for a speed change, after the duration.
class EngineOrders : public OrdersBase {
 public:
  EngineOrders(const EngineOrder& e, const Approach& a) : e_(e), U0_(a.speed) {
    controls_ = {e.rudder, e.n};
    switch_time_ = e.duration > 0 ? e.duration : kInf;
  }
  bool has_event() const { return e_.end != EngineOrder::End::kDuration; }
  double Event(const State<double>& x) const {
    if (e_.end == EngineOrder::End::kDeadInWater) return -x[kU];
    return e_.speed_fraction * U0_ - std::hypot(x[kU], x[kV]);
  }
  void OnEvent(double, const State<double>&) { done_ = true; }
  bool OnSwitchTime(double) {
    done_ = true;
    return false;
  }
  std::string Describe(const State<double>& x) const {
    std::ostringstream os;
    os.precision(3);
    os << "surge speed " << x[kU] << " m/s after the engine order";
    return os.str();
  }

 private:
  EngineOrder e_;
  double U0_;
};

// A course change: rudder to `rudder` until the heading has changed by `course_change`, then
// counter-rudder until the yaw rate changes sign (the heading extreme: the overshoot), then
// midships for `settle` seconds.
class CourseChangeOrders : public OrdersBase {
 public:
  CourseChangeOrders(const CourseChange& c, const Approach& a, double settle)
      : c_(c), psi0_(a.heading), settle_(settle) {
    controls_ = {c.side * c.rudder, a.n};
  }
  bool has_event() const { return phase_ < 2; }
  double Event(const State<double>& x) const {
    if (phase_ == 0) return c_.side * (x[kPsi] - psi0_) - c_.course_change;
    return -c_.side * x[kR];
  }
  void OnEvent(double t, const State<double>&) {
    if (phase_ == 0) {
      controls_.rudder_command = -c_.side * c_.counter_rudder;
    } else {
      controls_.rudder_command = 0;
      switch_time_ = t + settle_;
    }
    ++phase_;
  }
  bool OnSwitchTime(double) {
    done_ = true;
    return false;
  }
  bool Lost(const State<double>& x) const { return std::abs(x[kPsi] - psi0_) > kPi; }
  std::string Describe(const State<double>& x) const {
    std::ostringstream os;
    os.precision(3);
    os << "heading changed " << c_.side * (x[kPsi] - psi0_) / kDeg << " deg of "
       << c_.course_change / kDeg << " deg"
       << (phase_ == 1 ? ", the counter-rudder has not yet stopped the swing" : "");
    return os.str();
  }

 private:
  CourseChange c_;
  double psi0_, settle_;
  int phase_ = 0;
};

// A scenario's orders (scenario.h): time-tagged orders at their times (switch times), conditional
// orders, grounding and bank contact as located events, devices moving at their rate limits
// (their levels advanced at each step's start and held over the step), an optional PD heading
// autopilot. A condition is armed at the start of the first step at or after its `after` time:
// one that holds then is given at once; the others, and the hazards (grounding, bank contact),
// are event functions, each watched for its own crossing (the event function is the largest of
// those negative at the step's start, so one that holds cannot mask another).
class ScenarioOrders : public OrdersBase {
 public:
  ScenarioOrders(const MmgModel<double>& model, const Scenario& s, double initial_n, double rated_n,
                 ScenarioRun& run)
      : model_(model),
        s_(s),
        rated_n_(rated_n),
        run_(run),
        fired_(s.orders.size(), false),
        armed_(s.orders.size(), false),
        heading_lo_(s.orders.size(), 0) {
    controls_ = {s.initial.rudder, initial_n};
    const double U_ref = ScenarioReferenceSpeed(model, s);
    derivative_ = s.autopilot.derivative > 0 ? s.autopilot.derivative
                                             : 0.5 * model.ship().particulars.L_pp / U_ref;
    for (const ScenarioOrder& o : s.orders) Check(model, s, o);
    UpdateSwitchTime(0);  // the orders of time 0 are given in the first BeginStep
  }
  // Throws std::invalid_argument for an order the ship, environment or track cannot obey.
  static void Check(const MmgModel<double>& model, const Scenario& s, const ScenarioOrder& o) {
    if (o.kind == ScenarioOrder::Kind::kTrackKeeping && s.track.waypoints.size() < 2)
      throw std::invalid_argument("scenario order at line " + std::to_string(o.line) +
                                  ": track keeping needs at least two waypoints");
    const bool thruster = o.kind == ScenarioOrder::Kind::kThruster;
    const std::size_t devices =
        thruster ? model.ship().thrusters.size() : model.environment().external_forces.size();
    if ((thruster || o.kind == ScenarioOrder::Kind::kExternalForce) &&
        !(o.device >= 0 && static_cast<std::size_t>(o.device) < devices))
      throw std::invalid_argument("scenario order at line " + std::to_string(o.line) +
                                  ": no such thruster or external force (device index " +
                                  std::to_string(o.device) + ")");
  }
  // Room for the bookkeeping of n orders, so that Appended does not throw.
  void Reserve(std::size_t n) {
    fired_.reserve(n);
    armed_.reserve(n);
    heading_lo_.reserve(n);
  }
  // The scenario's orders grew by one (appended while running, checked by Check).
  void Appended() {
    fired_.push_back(false);
    armed_.push_back(false);
    heading_lo_.push_back(0);
  }
  // Whether the first step has begun (the orders of time 0 given).
  bool started() const { return started_; }
  bool has_event() const { return true; }
  // The largest of the watched functions (those negative at the step's start): >= 0 once any
  // of them crosses.
  double Event(const State<double>& x) const {
    double g = Hazard(x, nullptr);
    for (std::size_t i = 0; i < s_.orders.size(); ++i)
      if (Watched(i)) g = std::max(g, Condition(i, x));
    return g;
  }
  void OnEvent(double t, const State<double>& x) {
    std::string what;
    if (Hazard(x, &what) >= -1e-9) {
      run_.events.push_back({t, what});
      run_.end_reason = what;
      done_ = true;
      return;
    }
    for (std::size_t i = 0; i < s_.orders.size(); ++i)
      if (Watched(i) && Condition(i, x) >= -1e-9 * (1 + std::abs(x[kX]) + std::abs(x[kY])))
        Give(i, t);
    UpdateSwitchTime(t);
  }
  bool OnSwitchTime(double t) {
    if (t >= s_.duration - 1e-9) {
      done_ = true;
      run_.end_reason = "end of the scenario's duration";
      return true;
    }
    const std::size_t given = run_.events.size();
    for (std::size_t i = 0; i < s_.orders.size(); ++i)
      if (!fired_[i] && s_.orders[i].when.kind == OrderTrigger::Kind::kTime &&
          s_.orders[i].when.time <= t + 1e-9)
        Give(i, t);
    UpdateSwitchTime(t);
    return run_.events.size() > given;  // an event sample only where an order was given
  }
  bool autopilot() const { return autopilot_on_; }
  void BeginStep(double t, const State<double>& x) {
    const double dt = std::max(t - last_t_, 0.0);
    last_t_ = t;
    // Levels move over the step just taken towards the orders in force during it; orders
    // given from now on act over the coming step.
    const std::vector<LateralThruster>& th = model_.ship().thrusters;
    for (std::size_t i = 0; i < th.size(); ++i) {
      const double rate = th[i].time_to_full > 0 ? dt / th[i].time_to_full : kInf;
      controls_.thrust[i] = Toward(controls_.thrust[i], held_target_[i], rate);
    }
    const std::vector<ExternalForceDevice>& dev = model_.environment().external_forces;
    const double c = std::cos(x[kPsi]), sn = std::sin(x[kPsi]);
    for (std::size_t i = 0; i < dev.size(); ++i) {
      const double rate =
          dev[i].time_to_full > 0 ? dev[i].max_force * dt / dev[i].time_to_full : kInf;
      Controls::ExternalForce& now = controls_.external[i];
      const Controls::ExternalForce& to = held_ext_[i];
      if (now.earth_axes != to.earth_axes) {
        // The force in being, turned into the order's axes (ship <-> earth by the heading).
        const double a = now.a, b = now.b;
        if (to.earth_axes) {
          now.a = a * c - b * sn;
          now.b = a * sn + b * c;
        } else {
          now.a = a * c + b * sn;
          now.b = -a * sn + b * c;
        }
        now.earth_axes = to.earth_axes;
      }
      // The force vector moves towards its order at the rate.
      const double da = to.a - now.a, db = to.b - now.b;
      const double dist = std::hypot(da, db);
      const double f = dist <= rate ? 1 : rate / dist;
      now.a += f * da;
      now.b += f * db;
    }
    // Start of the run: already aground or against a bank; then the orders of time 0.
    if (!started_) {
      started_ = true;
      std::string what;
      if (Hazard(x, &what) >= 0) {
        run_.events.push_back({t, what + " at the start"});
        run_.end_reason = what + " at the start";
        done_ = true;
        return;
      }
      for (std::size_t i = 0; i < s_.orders.size(); ++i)
        if (s_.orders[i].when.kind == OrderTrigger::Kind::kTime && s_.orders[i].when.time <= t)
          Give(i, t);
    }
    // Arm the conditions whose time has come; one that holds now is given at once.
    for (std::size_t i = 0; i < s_.orders.size(); ++i) {
      const OrderTrigger& w = s_.orders[i].when;
      if (fired_[i] || armed_[i] || w.kind == OrderTrigger::Kind::kTime || t < w.after) continue;
      armed_[i] = true;
      if (w.kind == OrderTrigger::Kind::kHeading)
        heading_lo_[i] = w.heading + 2 * kPi * std::floor((x[kPsi] - w.heading) / (2 * kPi));
      if (Condition(i, x) >= 0) Give(i, t);
    }
    held_target_ = target_;
    held_ext_ = ext_target_;
    UpdateSwitchTime(t);
    if (done_) return;
    if (autopilot_on_) Steer(t, dt, x);
  }
  std::string Describe(const State<double>& x) const {
    std::ostringstream os;
    os.precision(4);
    os << "scenario at x = " << x[kX] << " m, y = " << x[kY] << " m";
    return os.str();
  }

 private:
  // The autopilot's rudder order (scenario.h, HeadingAutopilot), after the line-of-sight
  // guidance's heading order when it keeps a track; logged for course-keeping statistics.
  void Steer(double t, double dt, const State<double>& x) {
    const HeadingAutopilot& ap = s_.autopilot;
    double cross_track = std::numeric_limits<double>::quiet_NaN();
    if (tracking_) heading_order_ = TrackHeading(x, dt, cross_track);
    const double error = std::remainder(heading_order_ - x[kPsi], 2 * kPi);
    const double limit = ap.rudder_limit > 0
                             ? std::min(ap.rudder_limit, model_.steering_gear().max_angle)
                             : model_.steering_gear().max_angle;
    // Integral of the error over the step just taken, held while the order is at its limit
    // (anti-windup) or the error inside the dead band.
    if (ap.integral > 0 && std::abs(controls_.rudder_command) < limit &&
        std::abs(error) >= ap.dead_band)
      integral_ += error * dt;
    if (!autopilot_started_ && ap.integral > 0) {
      // Bumpless engagement: the integral starts where it gives the rudder in place now (a run
      // starting at its check helm starts in balance).
      integral_ = ap.integral * (x[kDelta] / ap.gain - error + derivative_ * x[kR]);
    }
    if (std::abs(error) >= ap.dead_band || !autopilot_started_) {
      const double command =
          ap.gain * (error - derivative_ * x[kR] + (ap.integral > 0 ? integral_ / ap.integral : 0));
      controls_.rudder_command = std::clamp(command, -limit, limit);
    }
    autopilot_started_ = true;
    // Shaft power at the step's start, for the added power in disturbances (NaN without K_Q).
    double power = std::numeric_limits<double>::quiet_NaN();
    if (model_.ship().torque_given) {
      const ForceBreakdown<double> f = model_.Forces(x, controls_);
      power = 0;
      for (int shaft = 0; shaft < (model_.ship().arrangement.twin_screw() ? 2 : 1); ++shaft)
        power += 2 * kPi * model_.Revolutions(x, controls_, shaft) * f.propeller_torque[shaft];
    }
    // The order logged near psi (the heading is unwrapped): the error is the one steered on.
    run_.autopilot.push_back({t, x[kPsi], x[kPsi] + error, x[kDelta], controls_.rudder_command,
                              std::hypot(x[kU], x[kV]), cross_track, power});
  }
  // Integral line-of-sight heading order along the track's current leg (scenario.h,
  // TrackKeeping); `cross_track` gets the error, + to starboard of the leg.
  double TrackHeading(const State<double>& x, double dt, double& cross_track) {
    const std::vector<std::array<double, 2>>& w = s_.track.waypoints;
    const double L = model_.ship().particulars.L_pp;
    const double lookahead = s_.track.lookahead > 0 ? s_.track.lookahead : 2 * L;
    const double acceptance = s_.track.acceptance > 0 ? s_.track.acceptance : L;
    // Next leg once within the acceptance circle of the leg's end or past its normal there.
    while (leg_ + 2 < w.size()) {
      const auto& a = w[leg_];
      const auto& b = w[leg_ + 1];
      const double ln = b[0] - a[0], le = b[1] - a[1];
      const double along = ((x[kX] - b[0]) * ln + (x[kY] - b[1]) * le) / std::hypot(ln, le);
      if (std::hypot(x[kX] - b[0], x[kY] - b[1]) > acceptance && along < 0) break;
      ++leg_;
      track_integral_ = 0;  // the drift taken up on the last leg is in that leg's frame
      char buf[120];
      std::snprintf(buf, sizeof buf, "track: waypoint %zu reached, leg %zu to waypoint %zu", leg_,
                    leg_ + 1, leg_ + 1);
      run_.events.push_back({last_t_, buf});
    }
    const auto& a = w[leg_];
    const auto& b = w[leg_ + 1];
    if (!past_last_ && leg_ + 2 == w.size()) {
      const double along = ((x[kX] - b[0]) * (b[0] - a[0]) + (x[kY] - b[1]) * (b[1] - a[1])) /
                           std::hypot(b[0] - a[0], b[1] - a[1]);
      if (along >= 0 || std::hypot(x[kX] - b[0], x[kY] - b[1]) <= acceptance) {
        past_last_ = true;
        run_.events.push_back(
            {last_t_, "track: last waypoint reached; the last leg's line is held beyond it"});
      }
    }
    const double chi_leg = std::atan2(b[1] - a[1], b[0] - a[0]);
    cross_track = -(x[kX] - a[0]) * std::sin(chi_leg) + (x[kY] - a[1]) * std::cos(chi_leg);
    // The integral of the error (Borhaug, Pavlov & Pettersen 2008) takes up the steady drift.
    const double kappa = s_.track.integral;
    const double U = std::hypot(x[kU], x[kV]);
    const double e = cross_track + kappa * track_integral_;
    if (kappa > 0)
      track_integral_ += dt * U * lookahead * cross_track / (lookahead * lookahead + e * e);
    const double chi = chi_leg - std::atan((cross_track + kappa * track_integral_) / lookahead);
    return x[kPsi] + std::remainder(chi - x[kPsi], 2 * kPi);
  }
  static double Toward(double from, double to, double step) {
    return to > from ? std::min(to, from + step) : std::max(to, from - step);
  }
  // A large negative value for "cannot happen" (finite: the event location interpolates).
  static constexpr double kNever = -1e9;
  bool Watched(std::size_t i) const { return armed_[i] && !fired_[i]; }
  // Grounding (keel plus squat at the bottom) and bank contact: >= 0 when either happens.
  double Hazard(const State<double>& x, std::string* what) const {
    const Particulars& p = model_.ship().particulars;
    const BankDistances b = model_.BanksAt(x);
    double g = kNever;
    const double h = model_.DepthAt(x);
    if (std::isfinite(h)) {
      const double squat = model_.SquatAtState(x, b).max_squat;
      const double ukc = h - p.d - squat;
      // The shallow-water factors end at h = 1.0101 d: touching bottom for the model.
      const double floor = p.d / model_.environment().depth_factors.max_d_over_h() - p.d;
      g = std::max(-ukc, floor - (h - p.d));
      if (what && g >= -1e-9) {
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "grounded at x = %.1f m, y = %.1f m: water depth %.2f m under a draught of "
                      "%.2f m plus squat %.2f m%s",
                      x[kX], x[kY], h, p.d, squat,
                      -ukc >= floor - (h - p.d)
                          ? ""
                          : " (within 1 % of the draught, where the shallow-water factors end: "
                            "the model's bottom)");
        *what = buf;
        return g;
      }
    }
    if (std::isfinite(b.clearance)) {
      const double gc = -b.clearance;
      if (what && gc >= -1e-9) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "bank contact at x = %.1f m, y = %.1f m, heading %.1f deg, at %.2f m/s "
                      "(surge %.2f, sway %.2f m/s)",
                      x[kX], x[kY], x[kPsi] / kDeg, std::hypot(x[kU], x[kV]), x[kU], x[kV]);
        *what = buf;
      }
      g = std::max(g, gc);
    }
    return g;
  }
  double Condition(std::size_t i, const State<double>& x) const {
    const OrderTrigger& w = s_.orders[i].when;
    switch (w.kind) {
      case OrderTrigger::Kind::kNear:
        return w.radius - std::hypot(x[kX] - w.x, x[kY] - w.y);
      case OrderTrigger::Kind::kHeading:
        // The heading at arming lies in [lo, lo + 2 pi) with lo the ordered heading: the
        // condition holds when the heading reaches either end (the order passed either way).
        return std::max(x[kPsi] - (heading_lo_[i] + 2 * kPi), heading_lo_[i] - x[kPsi]);
      case OrderTrigger::Kind::kSpeedBelow:
        return w.speed - std::hypot(x[kU], x[kV]);
      case OrderTrigger::Kind::kSpeedAbove:
        return std::hypot(x[kU], x[kV]) - w.speed;
      case OrderTrigger::Kind::kTime:
        break;
    }
    return kNever;
  }
  void Give(std::size_t i, double t) {
    fired_[i] = true;
    const ScenarioOrder& o = s_.orders[i];
    char buf[200];
    switch (o.kind) {
      case ScenarioOrder::Kind::kRudder:
        autopilot_on_ = false;
        tracking_ = false;
        controls_.rudder_command = o.value;
        std::snprintf(buf, sizeof buf, "rudder %.1f deg", o.value / kDeg);
        break;
      case ScenarioOrder::Kind::kRevolutions:
        controls_.n = o.value;
        std::snprintf(buf, sizeof buf, "revolutions %.1f rpm", o.value * 60);
        break;
      case ScenarioOrder::Kind::kTelegraph:
        controls_.n = model_.ship().telegraph.Order(o.telegraph, rated_n_);
        std::snprintf(buf, sizeof buf, "telegraph %s (%.1f rpm)", TelegraphName(o.telegraph),
                      controls_.n * 60);
        break;
      case ScenarioOrder::Kind::kThruster:
        target_[o.device] = o.value;
        std::snprintf(buf, sizeof buf, "thruster %s %.0f %%",
                      model_.ship().thrusters[o.device].name.c_str(), 100 * o.value);
        break;
      case ScenarioOrder::Kind::kExternalForce: {
        Controls::ExternalForce& e = ext_target_[o.device];
        e.a = o.value * std::cos(o.direction);
        e.b = o.value * std::sin(o.direction);
        e.earth_axes = o.earth_axes;
        std::snprintf(buf, sizeof buf, "%s %.0f kN towards %.0f deg (%s axes)",
                      model_.environment().external_forces[o.device].name.c_str(), o.value / 1e3,
                      o.direction / kDeg, o.earth_axes ? "earth" : "ship");
        break;
      }
      case ScenarioOrder::Kind::kAutopilot:
        autopilot_on_ = true;
        autopilot_started_ = false;
        tracking_ = false;
        heading_order_ = o.value;
        std::snprintf(buf, sizeof buf, "autopilot heading %.1f deg", o.value / kDeg);
        break;
      case ScenarioOrder::Kind::kTrackKeeping:
        autopilot_on_ = true;
        autopilot_started_ = false;
        tracking_ = true;
        leg_ = 0;
        past_last_ = false;
        track_integral_ = 0;
        std::snprintf(buf, sizeof buf, "track keeping over %zu waypoints",
                      s_.track.waypoints.size());
        break;
      case ScenarioOrder::Kind::kAutopilotOff:
        autopilot_on_ = false;
        tracking_ = false;
        std::snprintf(buf, sizeof buf, "autopilot off");
        break;
      case ScenarioOrder::Kind::kEnd:
        done_ = true;
        run_.end_reason = "end order (scenario line " + std::to_string(o.line) + ")";
        std::snprintf(buf, sizeof buf, "end");
        break;
    }
    run_.events.push_back({t, buf});
  }
  void UpdateSwitchTime(double t) {
    switch_time_ = s_.duration;
    for (std::size_t i = 0; i < s_.orders.size(); ++i) {
      const OrderTrigger& w = s_.orders[i].when;
      if (fired_[i]) continue;
      if (w.kind == OrderTrigger::Kind::kTime) {
        switch_time_ = std::min(switch_time_, std::max(w.time, t));
      } else if (w.after > t) {
        switch_time_ = std::min(switch_time_, w.after);  // arm the condition on time
      }
    }
    if (!(switch_time_ > t)) switch_time_ = std::nextafter(t, kInf);
  }

  const MmgModel<double>& model_;
  const Scenario& s_;
  double rated_n_;
  ScenarioRun& run_;
  std::vector<bool> fired_, armed_;
  std::vector<double> heading_lo_;
  std::array<double, kMaxThrusters> target_{}, held_target_{};
  std::array<Controls::ExternalForce, kMaxExternalForces> ext_target_{}, held_ext_{};
  bool autopilot_on_ = false, started_ = false, tracking_ = false, autopilot_started_ = false;
  double heading_order_ = 0, derivative_ = 0, last_t_ = 0, integral_ = 0, track_integral_ = 0;
  std::size_t leg_ = 0;  // track keeping: the leg from waypoint leg_ to leg_ + 1
  bool past_last_ = false;
};

// Longest RK4 step for an engine-driven shaft [s]: a third of the governor's time constant
// 2 pi I n_MCR / (K Q_MCR) (RK4's stability limit is 2.8 of it), and at most 1 s for the
// governor's integral and tracking times of a few seconds (engine.h).
double EngineSubstep(const MmgModel<double>& model) {
  const EngineParameters& e = *model.ship().engine;
  const double tau =
      2 * kPi * ShaftPolarInertia(e) * e.rated_n / (e.governor.gain * RatedShaftTorque(e));
  return std::min(1.0, tau / 3);
}

// A bound on the steps of one run, so that a tiny time step fails at once with a reason instead
// of running for minutes and filling the memory (the default step takes a few thousand).
constexpr std::size_t kMaxSteps = 1000000;

// Why a run did not finish: where its orders stand, its speed and rate of turn.
template <class Orders>
std::string NotFinished(const char* name, const Orders& orders, const State<double>& x,
                        const Approach& a, double L, double max_time) {
  const double U = std::hypot(x[kU], x[kV]);
  std::ostringstream os;
  os.precision(3);
  char head[160];
  std::snprintf(head, sizeof head, "%s did not finish within %.0f s (%.0f L/U): ", name, max_time,
                max_time * a.speed / L);
  if (orders.Lost(x))
    std::snprintf(head, sizeof head,
                  "%s abandoned at t = %.0f s (%.0f L/U), the heading half a turn off the "
                  "original course: ",
                  name, max_time, max_time * a.speed / L);
  os << head << orders.Describe(x) << "; speed " << U << " m/s (" << 100 * U / a.speed
     << " % of the approach speed), rate of turn " << x[kR] / kDeg << " deg/s";
  if (U < 0.05 * a.speed) os << ": the ship has almost stopped";
  return os.str();
}

void Record(TimeHistory& th, double t, const State<double>& x, const Controls& c,
            const MmgModel<double>& model, bool event) {
  Sample s = SampleOf(t, x, model.Revolutions(x, c));
  s.rudder_command = c.rudder_command;
  s.event = event;
  th.samples.push_back(s);
}

void CheckHealthy(const State<double>& x, double t, double speed_limit) {
  const double U = std::hypot(x[kU], x[kV]);
  if (x.allFinite() && U <= speed_limit) return;
  std::ostringstream os;
  os << "simulation diverged at t = " << t << " s (u = " << x[kU] << " m/s, v = " << x[kV]
     << " m/s, r = " << x[kR] << " rad/s); try a smaller time step";
  throw SimulationError(os.str());
}

// Time within (0, h] at which g crosses zero along the RK4 step from x: Illinois method on
// g(Rk4Step(x, tau)), so the event lies on the same solution the integrator follows.
template <class Orders>
double LocateEvent(const MmgModel<double>& model, const Orders& orders, const State<double>& x,
                   const Controls& c, double g0, double h, double g1) {
  double a = 0, ga = g0, b = h, gb = g1;
  int side = 0;
  for (int i = 0; i < 60 && b - a > 1e-12 * h; ++i) {
    const double tau = (a * gb - b * ga) / (gb - ga);
    const double g = orders.Event(Rk4Step(model, x, c, tau));
    if (g >= 0) {
      b = tau;
      gb = g;
      if (side == +1) ga *= 0.5;
      side = +1;
    } else {
      a = tau;
      ga = g;
      if (side == -1) gb *= 0.5;
      side = -1;
    }
    if (g == 0) break;
  }
  return b;
}

// The integration of one run, resumable: AdvanceTo steps until a step ends at or after a given
// time, so that a run can be advanced in real time with orders given between calls (the
// scenario session), and Run is one call to the end. Steps are RK4, cut where the rudder
// reaches its order, at the orders' switch times and into the engine's sub-steps; events are
// located inside a step by bisection on the same RK4 step.
template <class Orders>
class Stepper {
 public:
  // Samples go to `th` (which must outlive the stepper); the first is recorded here. Room is
  // reserved for the samples of `reserve_time` at most.
  Stepper(const MmgModel<double>& model, const Approach& a, Orders& orders,
          const Integration& integration, const char* name, const State<double>* initial,
          TimeHistory& th, double reserve_time = kInf)
      : model_(model), a_(a), orders_(orders), name_(name), th_(th) {
    L_ = model.ship().particulars.L_pp;
    if (!(integration.dt > 0)) throw std::invalid_argument("time step must be positive");
    if (!(a.speed > 0)) throw std::invalid_argument("approach speed must be positive");
    h_ = integration.dt;
    max_time_ = integration.max_time > 0 ? integration.max_time : 500 * L_ / a.speed;
    speed_limit_ = integration.speed_limit > 0 ? integration.speed_limit : 5 * a.speed;

    x_ = State<double>::Zero();
    x_[kPsi] = a.heading;
    x_[kU] = a.speed;
    x_[kV] = a.v;
    x_[kDelta] = a.rudder;
    x_[kPhi] = a.heel;
    x_[kN] = a.n;
    x_[kN2] = a.n;
    if (initial) x_ = *initial;
    // An engine-driven shaft starts in equilibrium at the approach revolutions; its governor is
    // faster than the ship, so the step is split to keep RK4 stable (EngineSubstep).
    if (model.engine_driven()) {
      const EngineParameters& e = *model.ship().engine;
      engine_ = SteadyEngineState(e, a.n, model.PropellerLoad(x_, Controls{0, a.n}).torque);
      x_[kFuel] = engine_.fuel;
      engine2_ = SteadyEngineState(e, a.n, model.PropellerLoad(x_, Controls{0, a.n}, 1).torque);
      x_[kFuel2] = engine2_.fuel;
      h_engine_ = EngineSubstep(model);
      // A governor thousands of times faster than the step means an implausible engine (a shaft
      // inertia near zero, say): refuse it rather than take millions of sub-steps.
      if (!(h_engine_ >= 1e-3 * h_)) {
        std::ostringstream os;
        os << name << ": the engine's governor needs sub-steps of " << h_engine_
           << " s, less than 1/1000 of the step " << h_
           << " s; check engine.shaft_inertia and the rating (time constant 2 pi I n_MCR / (K "
              "Q_MCR))";
        throw SimulationError(os.str());
      }
    }
    th_.name = name;
    // At most 200 L/U of samples (a longer run grows the history as it goes).
    th_.samples.reserve(static_cast<std::size_t>(
                            std::min(std::min({max_time_, 200 * L_ / a.speed, reserve_time}) / h_,
                                     static_cast<double>(kMaxSteps))) +
                        64);
    t_grid_ = h_;
    Record(th_, t_, x_, orders_.controls(), model_, false);
  }

  // Steps until the time reaches `t_until` or the orders are done. It stops only where an
  // order given next acts as the time order `at: time()` would in a run from the start
  // (Resting()), so it may step a little beyond `t_until`. Throws SimulationError (divergence,
  // the time limit, too many steps).
  void AdvanceTo(double t_until) {
    while (!orders_.done() && (t_ < t_until || !Resting())) {
      if (t_ >= max_time_ || orders_.Lost(x_))
        throw SimulationError(
            NotFinished(name_, orders_, x_, a_, L_, t_ >= max_time_ ? max_time_ : t_));
      if (++steps_ > kMaxSteps) {
        std::ostringstream os;
        os << name_ << " stopped after " << kMaxSteps << " steps at t = " << t_
           << " s: the time step " << h_ << " s is too small for this run (the default is "
           << DefaultTimeStep(model_, a_.speed) << " s)";
        throw SimulationError(os.str());
      }
      orders_.BeginStep(t_, x_);
      if (orders_.done()) {  // ended at the step's start (already aground, an end order)
        th_.samples.back().event = true;
        break;
      }
      Controls c = orders_.controls();
      c.stopped_shaft = a_.stopped_shaft;
      c.t = t_;  // the engine's sequence, gusts, the sea and current frames read it
      if (model_.engine_driven()) {
        const EngineParameters& e = *model_.ship().engine;
        engine_.fuel = x_[kFuel];
        if (UpdateEnginePhase(e, engine_, x_[kN], c.n, t_)) x_[kFuel] = engine_.fuel;
        c.engine = engine_;
        if (model_.ship().arrangement.twin_screw()) {
          engine2_.fuel = x_[kFuel2];
          if (UpdateEnginePhase(e, engine2_, x_[kN2], c.n, t_)) x_[kFuel2] = engine2_.fuel;
          c.engine2 = engine2_;
        }
      }
      // The rudder reaching its order is a kink in the forces: end the step there, so that RK4
      // integrates smooth functions only and keeps its fourth order.
      const double t_rudder = t_ + model_.steering_gear().TimeToReach(x_[kDelta], c.rudder_command);
      const double t_next =
          std::min({t_grid_, orders_.switch_time(),
                    t_rudder > t_ && !orders_.autopilot() ? t_rudder : kInf, t_ + h_engine_});
      const bool substep = t_next < t_grid_ - 1e-9 * h_ && t_next == t_ + h_engine_;
      const double step = t_next - t_;
      const State<double> x1 = Rk4Step(model_, x_, c, step);
      CheckHealthy(x1, t_next, speed_limit_);
      if (orders_.has_event()) {
        const double g0 = orders_.Event(x_), g1 = orders_.Event(x1);
        if (g0 < 0 && g1 >= 0) {
          const double tau = LocateEvent(model_, orders_, x_, c, g0, step, g1);
          x_ = tau < step ? Rk4Step(model_, x_, c, tau) : x1;
          t_ += tau;
          orders_.OnEvent(t_, x_);
          Record(th_, t_, x_, orders_.controls(), model_, true);
          if (t_ >= t_grid_ - 1e-9 * h_) t_grid_ += h_;
          // A time order at or before the end planned for this step would have cut it there
          // and moved the event (or put it after a step of one ulp, at the event's time).
          settled_ = std::max({settled_, t_next, std::nextafter(t_, kInf)});
          continue;
        }
      }
      x_ = x1;
      t_ = t_next;
      if (t_ >= t_grid_ - 1e-9 * h_) t_grid_ += h_;
      const bool marked = t_ >= orders_.switch_time() && orders_.OnSwitchTime(t_);
      if (!substep || marked) Record(th_, t_, x_, orders_.controls(), model_, marked);
    }
  }

  // Where an order may be given as a time order at time(): past every step end an event cut
  // short (a time order there would have planned that step differently) and at a recorded
  // sample (not an engine sub-step's end).
  bool Resting() const { return t_ >= settled_ && th_.samples.back().t == t_; }

  // After the orders switched at time() (orders given there by OnSwitchTime, `marked`: an event
  // sample): the sample at time() as a run from the start records it, once, with the controls
  // now in force.
  void Rerecord(bool marked) {
    if (th_.samples.back().t == t_) {
      marked = marked || th_.samples.back().event;
      th_.samples.pop_back();
    } else if (!marked) {
      return;
    }
    Record(th_, t_, x_, orders_.controls(), model_, marked);
  }

  double time() const { return t_; }

 private:
  const MmgModel<double>& model_;
  const Approach a_;
  Orders& orders_;
  const char* name_;
  TimeHistory& th_;
  double L_ = 0, h_ = 0, max_time_ = 0, speed_limit_ = 0, h_engine_ = kInf;
  State<double> x_;
  double t_ = 0, t_grid_ = 0, settled_ = 0;
  std::size_t steps_ = 0;
  EngineState engine_, engine2_;
};

template <class Orders>
TimeHistory Run(const MmgModel<double>& model, const Approach& a, Orders& orders,
                const Integration& integration, const char* name,
                const State<double>* initial = nullptr) {
  TimeHistory th;
  Stepper<Orders> stepper(model, a, orders, integration, name, initial, th);
  stepper.AdvanceTo(kInf);
  return th;
}

}  // namespace

double DefaultTimeStep(double L, double speed) { return 0.2 * L / speed; }

double DefaultTimeStep(const MmgModel<double>& model, double speed) {
  const double h = DefaultTimeStep(model.ship().particulars.L_pp, speed);
  const double roll = model.RollPeriod();
  return roll > 0 ? std::min(h, roll / 20) : h;
}

TimeHistory SimulateTurningCircle(const MmgModel<double>& model, const Approach& approach,
                                  const TurningCircle& turn, const Integration& integration) {
  const double L = model.ship().particulars.L_pp;
  const double pull_out =
      turn.pull_out_duration > 0 ? turn.pull_out_duration : 20 * L / approach.speed;
  TurningOrders orders(turn, approach, pull_out);
  return Run(model, approach, orders, integration, "turning circle");
}

TimeHistory SimulateZigZag(const MmgModel<double>& model, const Approach& approach,
                           const ZigZag& zigzag, const Integration& integration) {
  if (!(zigzag.check > 0) || zigzag.reversals < 1)
    throw std::invalid_argument("zig-zag needs a positive check angle and at least one reversal");
  ZigZagOrders orders(zigzag, approach);
  return Run(model, approach, orders, integration, "zig-zag");
}

std::vector<double> DefaultSpiralRudders(double max_angle) {
  // ITTC 7.5-04-02-01: steps of about 5 deg at large angles, 1-2 deg near midships, where an
  // unstable ship's loop lies.
  std::vector<double> down;
  for (double a = max_angle / kDeg; a > 5.5; a -= 5) down.push_back(a);
  for (double a : {5.0, 4.0, 3.0, 2.0, 1.0, 0.5, 0.0, -0.5, -1.0, -2.0, -3.0, -4.0, -5.0})
    down.push_back(a);
  for (double a = -10; a >= -max_angle / kDeg - 1e-9; a -= 5) down.push_back(a);
  std::vector<double> all;
  for (double a : down) all.push_back(a * kDeg);
  for (auto it = down.rbegin() + 1; it != down.rend(); ++it) all.push_back(*it * kDeg);
  return all;
}

TimeHistory SimulateSpiral(const MmgModel<double>& model, const Approach& approach,
                           const Spiral& spiral, const Integration& integration) {
  if (spiral.rudders.empty()) throw std::invalid_argument("spiral needs at least one rudder angle");
  const double L = model.ship().particulars.L_pp;
  const double hold = spiral.hold > 0 ? spiral.hold : 40 * L / approach.speed;
  SpiralOrders orders(spiral, approach, hold);
  Integration in = integration;
  if (!(in.max_time > 0)) in.max_time = hold * spiral.rudders.size() * 1.01;
  return Run(model, approach, orders, in, "spiral");
}

TimeHistory SimulateReverseSpiral(const MmgModel<double>& model, const Approach& approach,
                                  const ReverseSpiral& spiral, const Integration& integration) {
  if (spiral.yaw_rates.empty())
    throw std::invalid_argument("reverse spiral needs at least one yaw-rate order");
  const double L = model.ship().particulars.L_pp;
  const double hold = spiral.hold > 0 ? spiral.hold : 40 * L / approach.speed;
  ReverseSpiralOrders orders(spiral, approach, hold, L, model.steering_gear().max_angle);
  Integration in = integration;
  if (!(in.max_time > 0)) in.max_time = hold * spiral.yaw_rates.size() * 1.01;
  return Run(model, approach, orders, in, "reverse spiral");
}

TimeHistory SimulateEngineOrder(const MmgModel<double>& model, const Approach& approach,
                                const EngineOrder& order, const Integration& integration) {
  if (order.end == EngineOrder::End::kDuration && !(order.duration > 0))
    throw std::invalid_argument("a speed change needs a positive duration");
  if (order.end == EngineOrder::End::kSpeedFraction &&
      !(order.speed_fraction > 0 && order.speed_fraction < 1))
    throw std::invalid_argument("the coasting end speed must be a fraction in (0, 1)");
  EngineOrders orders(order, approach);
  const char* name = order.end == EngineOrder::End::kDeadInWater     ? "stopping"
                     : order.end == EngineOrder::End::kSpeedFraction ? "coasting"
                                                                     : "speed change";
  return Run(model, approach, orders, integration, name);
}

TimeHistory SimulateCourseChange(const MmgModel<double>& model, const Approach& approach,
                                 const CourseChange& change, const Integration& integration) {
  if (!(change.course_change > 0) || !(change.rudder > 0))
    throw std::invalid_argument("course change needs a positive course change and rudder");
  const double L = model.ship().particulars.L_pp;
  const double settle = change.settle > 0 ? change.settle : 10 * L / approach.speed;
  CourseChangeOrders orders(change, approach, settle);
  return Run(model, approach, orders, integration, "course change");
}

namespace {
// A state with position and motion set, the rest zero.
State<double> MotionState(double x, double y, double psi, double u, double v, double r) {
  State<double> s = State<double>::Zero();
  s[kX] = x;
  s[kY] = y;
  s[kPsi] = psi;
  s[kU] = u;
  s[kV] = v;
  s[kR] = r;
  return s;
}
}  // namespace

double ScenarioReferenceSpeed(const MmgModel<double>& model, const Scenario& s) {
  if (s.reference_speed > 0) return s.reference_speed;
  return std::max(std::hypot(s.initial.u, s.initial.v),
                  0.02 * std::sqrt(kStandardGravity * model.ship().particulars.L_pp));
}

double ScenarioTimeStep(const MmgModel<double>& model, const Scenario& s) {
  return s.dt > 0 ? s.dt : std::min(DefaultTimeStep(model, ScenarioReferenceSpeed(model, s)), 1.0);
}

namespace {
// A scenario's run set up: its approach (the reference speed, the initial revolutions), step,
// time limit, divergence limit and initial state.
struct ScenarioStart {
  Approach a;
  Integration in;
  State<double> x;
};

ScenarioStart StartOf(const MmgModel<double>& model, const Scenario& scenario, double initial_n) {
  const Particulars& p = model.ship().particulars;
  if (!(scenario.duration > 0)) throw std::invalid_argument("a scenario needs a positive duration");
  const ScenarioInitial& i = scenario.initial;
  const double U_ref = ScenarioReferenceSpeed(model, scenario);
  ScenarioStart st{Approach{U_ref, initial_n, i.heading}, Integration{}, State<double>::Zero()};
  st.in.dt = ScenarioTimeStep(model, scenario);
  st.in.max_time = scenario.duration * (1 + 1e-9) + st.in.dt;
  // Divergence: faster than Fn = 0.5 (beyond any displacement ship) or 5 times the reference.
  st.in.speed_limit = std::max(5 * U_ref, 0.5 * std::sqrt(kStandardGravity * p.L_pp));
  st.x = MotionState(i.x, i.y, i.heading, i.u, i.v, i.r);
  st.x[kDelta] = std::clamp(i.rudder, -p.rudder_max, p.rudder_max);
  st.x[kN] = initial_n;
  st.x[kN2] = initial_n;
  return st;
}

// Restricted-water quantities at a recorded state.
WaterSample WaterAt(const MmgModel<double>& model, const Sample& s) {
  const Particulars& p = model.ship().particulars;
  const State<double> xs = MotionState(s.x, s.y, s.psi, s.u, s.v, s.r);
  const BankDistances b = model.BanksAt(xs);
  const double h = model.DepthAt(xs);
  const Squat sq = model.SquatAtState(xs, b);
  return {h,
          std::isfinite(h) ? h - p.d - sq.max_squat : kInf,
          sq.max_squat,
          sq.Fnh,
          b.clearance,
          BankDistanceParameter(b, p.B)};
}
}  // namespace

ScenarioRun SimulateScenario(const MmgModel<double>& model, const Scenario& scenario,
                             double initial_n, double rated_n) {
  const ScenarioStart st = StartOf(model, scenario, initial_n);
  ScenarioRun run;
  ScenarioOrders orders(model, scenario, initial_n, rated_n, run);
  run.history = Run(model, st.a, orders, st.in, "scenario", &st.x);
  run.history.name = scenario.name;
  // Restricted-water quantities along the track, from the recorded states.
  for (const Sample& s : run.history.samples) run.water.push_back(WaterAt(model, s));
  return run;
}

// The session is a scenario run whose stepper is advanced in pieces. An order given at time()
// is appended to the scenario as `at: time()` and given as a run from the start gives it: that
// run's steps end where the session's did (the stepper rests only where no step was planned
// beyond time(), Stepper::Resting), its step ending at time() is followed by OnSwitchTime, which
// gives the order, and its sample there is recorded once, with the new controls and marked.
struct ScenarioSession::Impl {
  Impl(const MmgModel<double>& m, Scenario s, double initial_n, double rated_n)
      : model(m),
        rated_n(rated_n),
        scenario(std::move(s)),
        start(StartOf(model, scenario, initial_n)),
        orders(model, scenario, initial_n, rated_n, run),
        // An hour of samples at first: a live session's duration is long, its end unknown.
        stepper(model, start.a, orders, start.in, "scenario", &start.x, run.history, 3600) {
    run.history.name = scenario.name;
    SyncWater();
  }
  // The water at the samples recorded since the last call.
  void SyncWater() {
    const std::vector<Sample>& samples = run.history.samples;
    for (std::size_t i = run.water.size(); i < samples.size(); ++i)
      run.water.push_back(WaterAt(model, samples[i]));
  }
  bool ended() const { return failed || orders.done(); }
  // Why it ended, for a refused order.
  std::string EndReason() const {
    return failed                   ? "it failed: " + *failed
           : run.end_reason.empty() ? std::string("its orders are done")
                                    : run.end_reason;
  }

  const MmgModel<double>& model;
  double rated_n;
  Scenario scenario;
  ScenarioStart start;
  ScenarioRun run;
  ScenarioOrders orders;
  Stepper<ScenarioOrders> stepper;
  std::optional<std::string> failed;  // the error that ended it (divergence)
};

ScenarioSession::ScenarioSession(const MmgModel<double>& model, Scenario scenario, double initial_n,
                                 double rated_n)
    : impl_(std::make_unique<Impl>(model, std::move(scenario), initial_n, rated_n)) {}

ScenarioSession::~ScenarioSession() = default;

bool ScenarioSession::AdvanceTo(double t_until) {
  Impl& s = *impl_;
  if (s.ended()) return false;
  try {
    s.stepper.AdvanceTo(t_until);
  } catch (const std::exception& e) {
    s.failed = e.what();
    s.SyncWater();
    throw;
  }
  s.SyncWater();
  return !s.ended();
}

void ScenarioSession::Give(ScenarioOrder order) {
  Impl& s = *impl_;
  if (s.ended()) throw std::invalid_argument("the scenario has ended (" + s.EndReason() + ")");
  const double t = s.stepper.time();
  order.when = OrderTrigger{};
  order.when.kind = OrderTrigger::Kind::kTime;
  order.when.time = t;
  ScenarioOrders::Check(s.model, s.scenario, order);
  // As `mmgkit run` refuses one in the order log (apps/scenario_command.cc).
  if (order.kind == ScenarioOrder::Kind::kTelegraph && !(s.rated_n > 0))
    throw std::invalid_argument(
        "a telegraph order needs the ship's rated revolutions (an engine or the service "
        "revolutions); order revolutions instead");
  // Capacity first: nothing below throws, so a failure leaves the session as it was.
  s.scenario.orders.reserve(s.scenario.orders.size() + 1);
  s.orders.Reserve(s.scenario.orders.size() + 1);
  s.run.events.reserve(s.run.events.size() + 1);
  s.scenario.orders.push_back(order);
  s.orders.Appended();
  // Before the first step the order is one of time 0, given in the first BeginStep as in a run
  // from the start. Later a run from the start ends a step at t (its switch time) and gives it
  // in OnSwitchTime(t), with any other time order due then; the session's step ending at t may
  // have called OnSwitchTime(t) already (for orders due then): those are fired, so this call
  // gives this order only, as the one call of that run gives all of them in their order.
  if (!s.orders.started()) return;
  const bool marked = s.orders.OnSwitchTime(t);
  s.stepper.Rerecord(marked);
  // The sample at t re-recorded (the same state: the same water) or recorded now.
  s.run.water.resize(std::min(s.run.water.size(), s.run.history.samples.size() - 1));
  s.SyncWater();
}

double ScenarioSession::time() const { return impl_->stepper.time(); }
bool ScenarioSession::ended() const { return impl_->ended(); }
const Scenario& ScenarioSession::scenario() const { return impl_->scenario; }
const Controls& ScenarioSession::controls() const { return impl_->orders.controls(); }
const ScenarioRun& ScenarioSession::run() const { return impl_->run; }

}  // namespace mmgkit
