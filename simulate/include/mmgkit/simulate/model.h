// The MMG standard 3-DOF model (Y&Y 2015, see ship.h), written dimensionally so that zero speed,
// astern speed and zero revolutions are ordinary points. Templated on the scalar type: double
// in the simulator, ceres::Jet in the identifier (instantiated in identify/src/model_jet.cc).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "mmgkit/simulate/bank_force.h"
#include "mmgkit/simulate/constants.h"
#include "mmgkit/simulate/engine.h"
#include "mmgkit/simulate/environment.h"
#include "mmgkit/simulate/force.h"
#include "mmgkit/simulate/hull_force.h"
#include "mmgkit/simulate/hull_low_speed.h"
#include "mmgkit/simulate/kinematics.h"
#include "mmgkit/simulate/propeller_force.h"
#include "mmgkit/simulate/roll_force.h"
#include "mmgkit/simulate/ship.h"
#include "mmgkit/simulate/spectra.h"
#include "mmgkit/simulate/thruster_force.h"
#include "mmgkit/simulate/time_history.h"
#include "mmgkit/simulate/wave_drift_force.h"
#include "mmgkit/simulate/wind_force.h"

namespace mmgkit {

// State layout. Earth axes: x north, y east (starboard of a ship heading north), psi from north,
// positive turning to starboard. Body axes: u forward, v (at midship) to starboard, r to starboard,
// p and phi starboard side down. A ship without roll keeps phi = p = 0; a shaft whose revolutions
// are ordered directly (no engine model) keeps kN and kFuel constant and takes n from the
// controls, so the 3-DOF MMG standard results are those of the 8-state model.
enum StateIndex : int {
  kX = 0,  // [m]
  kY,      // [m]
  kPsi,    // heading [rad]
  kU,      // surge velocity [m/s]
  kV,      // sway velocity at midship [m/s]
  kR,      // yaw rate [rad/s]
  kDelta,  // actual rudder angle, + turns the ship to starboard [rad]
  kTrack,  // distance run along the track [m]
  kPhi,    // roll (heel) angle, starboard down [rad]
  kP,      // roll rate [rad/s]
  kN,      // propeller revolutions [1/s] (a state when an engine drives the shaft)
  kFuel,   // engine's continuous state (fuel rack / governor), see engine.h
  kN2,     // twin screw: the port shaft's revolutions [1/s] (kN is the starboard one's)
  kFuel2,  // and its engine's state
  kStateSize
};

template <typename T>
using State = Eigen::Matrix<T, kStateSize, 1>;

// The time-history sample of a state (its rudder angle as ordered, its revolutions n).
inline Sample SampleOf(double t, const State<double>& x, double n) {
  Sample s;
  s.t = t;
  s.x = x[kX];
  s.y = x[kY];
  s.psi = x[kPsi];
  s.u = x[kU];
  s.v = x[kV];
  s.r = x[kR];
  s.phi = x[kPhi];
  s.p = x[kP];
  s.delta = s.rudder_command = x[kDelta];
  s.n = n;
  s.track = x[kTrack];
  return s;
}

// Orders the ship obeys during a step.
struct Controls {
  Controls() = default;
  Controls(double rudder, double revolutions) : rudder_command(rudder), n(revolutions) {}
  double rudder_command = 0;  // ordered rudder angle [rad], clamped to the gear limit
  // Propeller revolutions [1/s]: the revolutions themselves for a shaft without an engine model,
  // the governor's set-point for one with.
  double n = 0;
  // Engine-driven shaft: the engine's discrete state (phase of the crash-astern sequence; its
  // `fuel` is the state's kFuel) and the time at the start of the step [s].
  EngineState engine, engine2;  // engine2: the port shaft of a twin-screw ship
  double t = 0;
  // Time into the step of this evaluation [s] (the integrator's stage); wind gusts, waves and
  // a current that varies in time are read at t + stage.
  double stage = 0;
  // Twin screw: the shaft given no revolutions (0 starboard, 1 port; -1 none): "one shaft
  // stopped". Its propeller is held still (trailed shafts would windmill; not modelled).
  int stopped_shaft = -1;
  // Each lateral thruster's thrust as a fraction of its bollard thrust, + pushing to starboard
  // (ship.h, LateralThruster; the ship's order).
  std::array<double, kMaxThrusters> thrust{};
  // Each external force (environment.h, the environment's order): its components [N], in ship
  // axes (forward, starboard) or earth axes (north, east).
  struct ExternalForce {
    double a = 0, b = 0;
    bool earth_axes = false;
  };
  std::array<ExternalForce, kMaxExternalForces> external{};
};

template <typename T>
struct ForceBreakdown {
  Force<T> hull, propeller, rudder;
  Force<T> thrusters, external, bank;  // lateral thrusters, tugs and other forces, banks
  Force<T> wind, waves;                // wind and wave drift
  // Open-water torque of each propeller [N m] (index 0: the only or the starboard one), which
  // the shaft equation needs.
  T propeller_torque[2] = {T(0), T(0)};
  Force<T> Total() const {
    Force<T> f = hull;
    f += propeller;
    f += rudder;
    f += thrusters;
    f += external;
    f += bank;
    f += wind;
    f += waves;
    return f;
  }
};

// Steering gear: the rudder moves towards the order at the rate limit (Y&Y 2015, sec. 3.6).
// Advance() is the exact solution over a time interval, so the integrator never overshoots.
struct SteeringGear {
  double rate = 0;       // [rad/s]
  double max_angle = 0;  // [rad]

  double Order(double command) const {
    return command > max_angle ? max_angle : (command < -max_angle ? -max_angle : command);
  }
  template <typename T>
  T Rate(const T& delta, double command) const {
    const double order = Order(command);
    return delta < T(order) ? T(rate) : (delta > T(order) ? T(-rate) : T(0));
  }
  // Time until the rudder reaches the order [s] (0 if it is there).
  double TimeToReach(double delta, double command) const {
    return std::abs(Order(command) - delta) / rate;
  }
  template <typename T>
  T Advance(const T& delta, double command, double dt) const {
    const T order(Order(command));
    const double step = rate * dt;
    if (delta < order) return delta + step < order ? T(delta + step) : order;
    return delta - step > order ? T(delta - step) : order;
  }
};

// The coefficients that change with the water depth (environment.h, DepthFactors) and the mass
// terms built from them: computed once for deep or uniformly deep water, per evaluation over a
// depth grid.
template <typename T>
struct DepthDependent {
  HullCoefficients<T> hull;
  LowSpeedHullCoefficients<T> low_speed;
  InteractionCoefficients<T> interaction;
  T m_plus_mx{}, m_plus_my{}, inv_vv{}, inv_vr{}, inv_rr{};
  Eigen::Matrix<T, 3, 3> inv_vpr;  // 4-DOF sway-roll-yaw inverse mass matrix
  T K_ur{};
};

namespace detail {
template <typename T>
double ValueOf(const T& x) {
  if constexpr (std::is_same_v<T, double>)
    return x;
  else
    return x.a;
}
}  // namespace detail

template <typename T>
class MmgModel {
 public:
  // `environment`: depth, banks and external forces (deep, open water by default). Throws
  // std::invalid_argument if the water is not deep and has no depth factors, a uniform depth is
  // beyond the factors' table (at or below the keel), or there are more devices than the
  // controls hold (kMaxThrusters, kMaxExternalForces).
  explicit MmgModel(const Ship<T>& ship, const Environment& environment = Environment())
      : ship_(ship), environment_(environment) {
    const Particulars& p = ship.particulars;
    L_ = p.L_pp;
    half_rho_L_d_ = 0.5 * p.rho * p.L_pp * p.d;
    mass_ = p.rho * p.displacement;
    // Speed below which the polynomial's 1/U is held: 1e-4 sqrt(gL), so forces at service
    // speed change by less than 1e-7 relative and U = 0 gives finite values.
    speed_floor_sq_ = 1e-8 * kStandardGravity * p.L_pp;
    gear_ = SteeringGear{p.rudder_rate, p.rudder_max};
    open_water_.D = p.D_P;
    open_water_.P_D = ship.P_D;
    open_water_.k_0 = ship.propeller.k_0;
    open_water_.k_1 = ship.propeller.k_1;
    open_water_.k_2 = ship.propeller.k_2;
    open_water_.q_0 = ship.propeller_torque.q_0;
    open_water_.q_1 = ship.propeller_torque.q_1;
    open_water_.q_2 = ship.propeller_torque.q_2;
    PolynomialJoin(ship, open_water_);
    // Only the double model runs an engine: the identifier takes measured revolutions.
    engine_driven_ = std::is_same_v<T, double> && ship.engine.has_value() && ship.torque_given;
    if (engine_driven_) shaft_inertia_ = ShaftPolarInertia(*ship.engine);
    roll_ = ship.roll_given;

    const Environment& env = environment_;
    if (ship.thrusters.size() > static_cast<std::size_t>(kMaxThrusters))
      throw std::invalid_argument("a ship has at most 4 lateral thrusters");
    if (env.external_forces.size() > static_cast<std::size_t>(kMaxExternalForces))
      throw std::invalid_argument("an environment has at most 6 tugs and external forces");
    if (!env.deep() && env.depth_factors.empty())
      throw std::invalid_argument(
          "the water is not deep but the environment has no shallow-water factors "
          "(ShallowWaterTable)");
    if (!env.depth_factors.empty() &&
        (env.depth_factors.nodes.size() < 2 || !(env.depth_factors.step > 0)))
      throw std::invalid_argument("a shallow-water factor table needs two nodes and a step > 0");
    varying_depth_ = !env.grids.empty();
    DepthFactors factors = DeepWaterFactors();
    if (env.uniform() && std::isfinite(env.depth)) {
      const double d_over_h = p.d / env.depth;
      if (!(d_over_h <= env.depth_factors.max_d_over_h()))
        throw std::invalid_argument(
            "the water depth is at or below the keel (d/h beyond the "
            "shallow-water factors' table)");
      factors = env.depth_factors.At(d_over_h);
    }
    hydro_ = MakeDepthDependent(factors);
    bank_hull_ = BankHull{p.L_pp, p.B, p.d, p.displacement / (p.L_pp * p.B * p.d), p.D_P, p.rho};
    for (const CurrentGrid& g : env.current_grids) {
      const std::size_t frames = g.times.size(),
                        nodes = static_cast<std::size_t>(std::max(g.nx, 0)) * std::max(g.ny, 0);
      bool increasing = true;
      for (std::size_t k = 1; k < frames; ++k) increasing &= g.times[k] > g.times[k - 1];
      if (g.nx < 2 || g.ny < 2 || !(g.dx > 0) || !(g.dy > 0) || frames == 0 || !increasing ||
          g.north.size() != frames * nodes || g.east.size() != frames * nodes)
        throw std::invalid_argument(
            "a current grid needs 2 x 2 nodes, spacings > 0, increasing frame times and a north "
            "and east velocity per node and frame");
    }
    PrepareWind();
    PrepareWaves();
  }

  // Wind: the ship needs a load table; gusts are realised once from their seed.
  void PrepareWind() {
    const Wind& w = environment_.wind;
    if (w.calm()) return;
    if (!ship_.wind.given())
      throw std::invalid_argument(
          "the environment has wind but the ship has no wind-load table (the ship file's "
          "`wind` section)");
    if (!w.history_time.empty()) {
      if (w.history_speed.size() != w.history_time.size() ||
          w.history_from.size() != w.history_time.size())
        throw std::invalid_argument("a wind history needs a speed and a direction per time");
      return;
    }
    if (w.gusts.kind != GustSpectrum::Kind::kNone) gust_ = RealiseGust(w.gusts, w.speed, w.seed);
  }

  // Waves: the ship needs drift coefficients; each component's coefficients at its wave length
  // are read from the table once (per angle node), so a step only interpolates in the angle.
  void PrepareWaves() {
    const Waves& w = environment_.waves;
    if (w.calm()) return;
    const WaveDriftTable& t = ship_.wave_drift;
    if (t.empty())
      throw std::invalid_argument(
          "the environment has waves but the ship has no wave drift coefficients (the ship "
          "file's `wave_drift` section)");
    const std::size_t nl = t.wavelength_ratio.size(), na = t.angle.size();
    if (nl < 2 || na < 2 || t.C_X.size() != nl * na || t.C_Y.size() != nl * na ||
        t.C_N.size() != nl * na)
      throw std::invalid_argument("a wave drift table needs 2 x 2 nodes and one value per node");
    const Particulars& p = ship_.particulars;
    const double g = kStandardGravity;
    if (w.kind == Waves::Kind::kRegular) {
      if (!(w.height > 0) || !(w.period > 0))
        throw std::invalid_argument("a regular wave needs a height and a period > 0");
      WaveComponent c;
      c.amplitude = 0.5 * w.height;
      c.omega = 2 * kPi / w.period;
      c.k = c.omega * c.omega / g;
      const double ratio = 2 * kPi / c.k / p.L_pp;
      if (ratio < t.wavelength_ratio.front() || ratio > t.wavelength_ratio.back())
        throw std::invalid_argument(
            "the regular wave's length over L_pp is outside the ship's wave drift table");
      sea_.push_back(c);
    } else {
      sea_ = RealiseSea(w.spectrum, w.components, w.seed);
    }
    wave_from_ = w.from;
    wave_scale_ = p.rho * g * p.B * p.B / p.L_pp;
    drift_.resize(sea_.size() * na * 3);
    double outside = 0, total = 0;
    for (std::size_t i = 0; i < sea_.size(); ++i) {
      const double ratio = 2 * kPi / sea_[i].k / p.L_pp;
      const double a2 = sea_[i].amplitude * sea_[i].amplitude;
      total += a2;
      if (ratio < t.wavelength_ratio.front() || ratio > t.wavelength_ratio.back()) outside += a2;
      // Held at the table's ends outside it (docs/environment.md).
      const double r = std::clamp(ratio, t.wavelength_ratio.front(), t.wavelength_ratio.back());
      std::size_t l = 0;
      while (l + 2 < nl && r >= t.wavelength_ratio[l + 1]) ++l;
      const double f =
          (r - t.wavelength_ratio[l]) / (t.wavelength_ratio[l + 1] - t.wavelength_ratio[l]);
      for (std::size_t j = 0; j < na; ++j) {
        const std::size_t a = l * na + j, b = a + na;
        double* out = &drift_[(i * na + j) * 3];
        out[0] = t.C_X[a] + f * (t.C_X[b] - t.C_X[a]);
        out[1] = t.C_Y[a] + f * (t.C_Y[b] - t.C_Y[a]);
        out[2] = p.L_pp * (t.C_N[a] + f * (t.C_N[b] - t.C_N[a]));  // N scales with B^2, not B^2/L
      }
    }
    wave_energy_outside_ = total > 0 ? outside / total : 0;
  }

  // The depth-dependent coefficients with the factors f (deep water: all 1).
  DepthDependent<T> MakeDepthDependent(const DepthFactors& f) const {
    const Ship<T>& ship = ship_;
    const Particulars& p = ship.particulars;
    DepthDependent<T> dd;
    dd.hull = ship.hull;
    HullCoefficients<T>& h = dd.hull;
    h.R_0 *= f[kDfR0];
    h.X_vv *= f[kDfXvv];
    h.X_vr *= f[kDfXvr];
    h.X_rr *= f[kDfXrr];
    h.X_vvvv *= f[kDfXvvvv];
    h.Y_v *= f[kDfYv];
    h.Y_r *= f[kDfYr];
    h.Y_vvv *= f[kDfYvvv];
    h.Y_vvr *= f[kDfYvvr];
    h.Y_vrr *= f[kDfYvrr];
    h.Y_rrr *= f[kDfYrrr];
    h.N_v *= f[kDfNv];
    h.N_r *= f[kDfNr];
    h.N_vvv *= f[kDfNvvv];
    h.N_vvr *= f[kDfNvvr];
    h.N_vrr *= f[kDfNvrr];
    h.N_rrr *= f[kDfNrrr];
    if (ship.low_speed_given) {
      // Given cross-flow coefficients take the factors of the terms they stand for: the linear
      // derivatives theirs, the resistance R_0's, the cross-flow drag the cubic sway term's
      // (its large-drift limit) (docs/restricted_waters.md).
      dd.low_speed = ship.low_speed;
      LowSpeedHullCoefficients<T>& c = dd.low_speed;
      c.X_0F *= f[kDfR0];
      c.X_0A *= f[kDfR0];
      c.X_vr *= f[kDfXvr];
      c.Y_v *= f[kDfYv];
      c.Y_r *= f[kDfYr];
      c.N_v *= f[kDfNv];
      c.N_r *= f[kDfNr];
      c.C_D *= f[kDfYvvv];
    } else {
      dd.low_speed = LowSpeedFromStandard(h, p.B, p.d);
    }
    dd.interaction = ship.interaction;
    InteractionCoefficients<T>& in = dd.interaction;
    in.w_P0 = T(1) - (T(1) - in.w_P0) * f[kDfOneMinusWP0];
    in.t_P = T(1) - (T(1) - in.t_P) * f[kDfOneMinusTP];
    in.gamma_R_pos *= f[kDfGammaR];
    in.gamma_R_neg *= f[kDfGammaR];
    in.a_H *= f[kDfAH];
    in.x_H *= f[kDfXH];

    // Y&Y 2015 eq. (4), midship origin: M [du dv dr]^T = forces + centripetal terms.
    const T half_rho_L2_d = T(half_rho_L_d_ * L_);
    const T m_x = ship.inertia.m_x * f[kDfMx], m_y = ship.inertia.m_y * f[kDfMy];
    dd.m_plus_mx = mass_ + m_x * half_rho_L2_d;
    dd.m_plus_my = mass_ + m_y * half_rho_L2_d;
    const T I_z = T(mass_ * (p.k_zz * L_) * (p.k_zz * L_) + p.x_G * p.x_G * mass_) +
                  ship.inertia.J_z * f[kDfJz] * half_rho_L2_d * T(L_ * L_);
    const T mxg = T(mass_ * p.x_G);
    if (roll_) {
      // Sway-roll-yaw mass matrix about O (roll_force.h, RollInertia), inverted once.
      const RollInertiaTerms<T> ri = RollInertia(ship.roll, ship.roll_particulars, mass_, m_x, m_y,
                                                 p.rho, p.L_pp, p.d, p.B, p.x_G);
      Eigen::Matrix<T, 3, 3> M;
      M << dd.m_plus_my, ri.M_vp, mxg, ri.M_vp, ri.M_pp, ri.M_pr, mxg, ri.M_pr, I_z;
      dd.inv_vpr = M.inverse();
      dd.K_ur = ri.K_ur;
    }
    // Inverse of the sway-yaw block [[m+m_y, m x_G], [m x_G, I_z]].
    const T det = dd.m_plus_my * I_z - mxg * mxg;
    dd.inv_vv = I_z / det;
    dd.inv_vr = -mxg / det;
    dd.inv_rr = dd.m_plus_my / det;
    return dd;
  }

  const Environment& environment() const { return environment_; }
  // Water depth under midship at a state [m].
  double DepthAt(const State<T>& x) const {
    return environment_.DepthAt(detail::ValueOf(x[kX]), detail::ValueOf(x[kY]));
  }
  // Shallow-water factors at a depth h [m]; d/h beyond the table is held at its end (a run
  // stops there as grounded, simulation.h).
  DepthFactors FactorsAtDepth(double h) const {
    if (!std::isfinite(h)) return DeepWaterFactors();
    const DepthFactorTable& t = environment_.depth_factors;
    return t.At(std::min(ship_.particulars.d / std::max(h, 1e-9), t.max_d_over_h()));
  }
  // The banks from the ship at a state (none: all infinite).
  BankDistances BanksAt(const State<T>& x) const {
    if (environment_.banks.empty()) return BankDistances();
    const Particulars& p = ship_.particulars;
    return DistancesToBanks(environment_.banks, detail::ValueOf(x[kX]), detail::ValueOf(x[kY]),
                            detail::ValueOf(x[kPsi]), p.L_pp, p.B, p.d, DepthAt(x));
  }
  // Squat at a state (zero in deep water).
  Squat SquatAtState(const State<T>& x, const BankDistances& banks) const {
    const Particulars& p = ship_.particulars;
    const double u = detail::ValueOf(x[kU]), v = detail::ValueOf(x[kV]);
    return SquatAt(p.displacement, p.L_pp, p.B, p.d, DepthAt(x), std::hypot(u, v), banks);
  }
  const BankHull& bank_hull() const { return bank_hull_; }
  // Share of the sea's variance in components whose wave length lies outside the ship's drift
  // table (their coefficients held at the table's ends).
  double wave_energy_outside_table() const { return wave_energy_outside_; }
  const std::vector<WaveComponent>& sea() const { return sea_; }
  const GustSeries& gusts() const { return gust_; }

  // The true wind's velocity (where the air goes) north and east at time t [m/s].
  void WindVelocity(double t, double& north, double& east) const {
    const Wind& w = environment_.wind;
    double speed = w.speed, from = w.from;
    if (!w.history_time.empty()) {
      const std::vector<double>& ts = w.history_time;
      if (t <= ts.front()) {
        speed = w.history_speed.front();
        from = w.history_from.front();
      } else if (t >= ts.back()) {
        speed = w.history_speed.back();
        from = w.history_from.back();
      } else {
        std::size_t i = 0;
        while (i + 2 < ts.size() && t >= ts[i + 1]) ++i;
        const double f = (t - ts[i]) / (ts[i + 1] - ts[i]);
        speed = w.history_speed[i] + f * (w.history_speed[i + 1] - w.history_speed[i]);
        // Direction along the shorter arc.
        from = w.history_from[i] +
               f * std::remainder(w.history_from[i + 1] - w.history_from[i], 2 * kPi);
      }
    } else if (!gust_.empty()) {
      speed += gust_.At(t);
    }
    north = -speed * std::cos(from);
    east = -speed * std::sin(from);
  }

  // Wave drift force about midship at an earth position, heading and time (wave_drift_force.h).
  Force<double> WaveDriftForce(double x, double y, double psi, double t) const {
    Force<double> f;
    if (sea_.empty()) return f;
    const std::vector<double>& angles = ship_.wave_drift.angle;
    const std::size_t na = angles.size();
    // Encounter angle from the bow to where the waves come from; port mirrored.
    const double chi = std::remainder(wave_from_ - psi, 2 * kPi);
    const double side = chi < 0 ? -1.0 : 1.0;
    const double a = std::abs(chi);
    std::size_t j = 0;
    while (j + 2 < na && a >= angles[j + 1]) ++j;
    const double s = (a - angles[j]) / (angles[j + 1] - angles[j]);
    const double cf = std::cos(wave_from_), sf = std::sin(wave_from_);
    // Newman: F = Re[(sum zeta_i T_i e^{i theta_i}) conj(sum zeta_j e^{i theta_j})].
    double q_re = 0, q_im = 0, p_re[3] = {0, 0, 0}, p_im[3] = {0, 0, 0};
    for (std::size_t i = 0; i < sea_.size(); ++i) {
      const WaveComponent& c = sea_[i];
      const double theta = c.omega * t + c.k * (x * cf + y * sf) + c.phase;
      const double re = c.amplitude * std::cos(theta), im = c.amplitude * std::sin(theta);
      q_re += re;
      q_im += im;
      const double* d0 = &drift_[(i * na + j) * 3];
      const double* d1 = d0 + 3;
      for (int k = 0; k < 3; ++k) {
        const double T_i = d0[k] + s * (d1[k] - d0[k]);
        p_re[k] += T_i * re;
        p_im[k] += T_i * im;
      }
    }
    double F[3] = {p_re[0] * q_re + p_im[0] * q_im, p_re[1] * q_re + p_im[1] * q_im,
                   p_re[2] * q_re + p_im[2] * q_im};
    if (environment_.waves.mean_drift_only) {
      // The mean of Newman's sum: sum zeta_i^2 T_i.
      F[0] = F[1] = F[2] = 0;
      for (std::size_t i = 0; i < sea_.size(); ++i) {
        const double a2 = sea_[i].amplitude * sea_[i].amplitude;
        const double* d0 = &drift_[(i * na + j) * 3];
        const double* d1 = d0 + 3;
        for (int k = 0; k < 3; ++k) F[k] += a2 * (d0[k] + s * (d1[k] - d0[k]));
      }
    }
    f.X = wave_scale_ * F[0];
    f.Y = side * wave_scale_ * F[1];
    f.N = side * wave_scale_ * F[2];
    return f;
  }

  // The current at a state and time in body axes (forward, starboard) [m/s].
  template <typename S>
  void CurrentInBody(const State<S>& x, double t, S& u_c, S& v_c) const {
    using std::cos;
    using std::sin;
    const CurrentAt c =
        environment_.CurrentAtPoint(detail::ValueOf(x[kX]), detail::ValueOf(x[kY]), t);
    const S cos_psi = cos(x[kPsi]), sin_psi = sin(x[kPsi]);
    u_c = c.north * cos_psi + c.east * sin_psi;
    v_c = -c.north * sin_psi + c.east * cos_psi;
  }

  const Ship<T>& ship() const { return ship_; }
  bool engine_driven() const { return engine_driven_; }
  // Undamped roll period 2 pi sqrt(M_pp / (rho g nabla GM)) [s] of a 4-DOF model (the roll
  // inertia with added inertia, about O); 0 without roll.
  double RollPeriod() const {
    if (!roll_) return 0;
    const Particulars& p = ship_.particulars;
    const double c44 = p.rho * kStandardGravity * p.displacement * ship_.roll_particulars.GM;
    double m_pp = 0;
    if constexpr (std::is_same_v<T, double>) m_pp = 1 / hydro_.inv_vpr(1, 1);  // M_pp less coupling
    return 2 * kPi * std::sqrt(std::max(m_pp, 0.0) / c44);
  }
  // Propeller open-water thrust and torque at a state (for the shaft and the engine's start).
  ThrustTorque<T> PropellerLoad(const State<T>& x, const Controls& c, int shaft = 0) const {
    const double y =
        ship_.arrangement.twin_screw() ? (shaft == 0 ? 1 : -1) * ship_.arrangement.y_P : 0.0;
    std::optional<DepthDependent<T>> local;
    const PropellerOutput prop =
        PropellerForce(KinematicsAt(x), Revolutions(x, c, shaft), y, Hydro(x, local));
    return {prop.thrust, prop.torque};
  }

  // Where the ship's own K_T, K_Q polynomials hand over to the four-quadrant series: 90 % of
  // the J where K_T (or K_Q, if given) reaches zero (StretchedJoin, propeller_force.h).
  static void PolynomialJoin(const Ship<T>& ship, PropellerOpenWater<T>& ow) {
    // First positive root of a + b J + c J^2 (a > 0: thrust and torque at the bollard), at most
    // 4 (beyond any propeller's range).
    const auto zero = [](double a, double b, double c) {
      double J = 4;
      if (c == 0) {
        if (b < 0) J = -a / b;
      } else if (const double disc = b * b - 4 * a * c; disc >= 0) {
        const double q = -0.5 * (b + (b < 0 ? -1 : 1) * std::sqrt(disc));
        for (const double root : {q / c, q != 0 ? a / q : -1.0})
          if (root > 0 && root < J) J = root;
      }
      return std::min(J, 4.0);
    };
    const auto val = [](const T& x) {
      if constexpr (std::is_same_v<T, double>)
        return x;
      else
        return x.a;
    };
    const double J0_T =
        zero(val(ship.propeller.k_0), val(ship.propeller.k_1), val(ship.propeller.k_2));
    const double J0_Q = ship.torque_given
                            ? zero(val(ship.propeller_torque.q_0), val(ship.propeller_torque.q_1),
                                   val(ship.propeller_torque.q_2))
                            : J0_T;
    StretchedJoin(ow, J0_T, J0_Q);
  }
  const SteeringGear& steering_gear() const { return gear_; }

  // Revolutions the propeller turns at: the state for an engine-driven shaft, else the order.
  T Revolutions(const State<T>& x, const Controls& c, int shaft = 0) const {
    if (shaft == c.stopped_shaft) return T(0);
    if (engine_driven_) return shaft == 0 ? x[kN] : x[kN2];
    return T(c.n);
  }

  Kinematics<T> KinematicsAt(const State<T>& x) const {
    return MakeKinematics(x[kU], x[kV], x[kR], x[kP], x[kPhi], L_, speed_floor_sq_);
  }

  // What the propeller passes to the rudder in its slipstream.
  struct PropellerOutput {
    Force<T> force;
    T thrust{};  // open-water thrust [N]
    T torque{};  // open-water torque [N m], + resisting ahead rotation
    T u_P{};     // axial inflow to the propeller [m/s]
  };

  // Propeller, Y&Y 2015 eqs. (13)-(16), in all four quadrants: the ship's K_T (and K_Q) in the
  // first, the scaled B4-70 series elsewhere (propeller_force.h); T = rho n^2 D^4 K_T(J) with
  // J = u (1 - w_P)/(n D) multiplied out, so n = 0 and u < 0 stay finite. Going astern the
  // propeller works in the hull's undisturbed flow (1 - w_P = 1, notes/07 section 2, as the
  // NAOE low-speed model).
  PropellerOutput PropellerForce(const Kinematics<T>& k, const T& n, double y = 0) const {
    return PropellerForce(k, n, y, hydro_);
  }
  PropellerOutput PropellerForce(const Kinematics<T>& k, const T& n, double y,
                                 const DepthDependent<T>& dd) const {
    using std::abs;
    using std::exp;
    const Particulars& p = ship_.particulars;
    const PropellerCoefficients<T>& pr = ship_.propeller;
    const InteractionCoefficients<T>& in = dd.interaction;
    const T beta_P = (k.U * k.beta - pr.x_P * k.rL) * k.inv_U;
    const T C_2 = beta_P > T(0) ? in.C_2_pos : in.C_2_neg;
    const T one_minus_wP =
        (T(1) - in.w_P0) * (T(1) + (T(1) - exp(-in.C_1 * abs(beta_P))) * (C_2 - T(1)));
    PropellerOutput out;
    // A propeller off the centre line meets the yaw's axial velocity too: u - r y.
    const T u_local = y == 0 ? k.u : T(k.u - k.r * y);
    out.u_P = u_local >= T(0) ? T(u_local * one_minus_wP) : u_local;
    const ThrustTorque<T> tq = PropellerThrustTorque(open_water_, p.rho, n, out.u_P);
    out.thrust = tq.thrust;
    out.torque = tq.torque;
    // Thrust deduction for the ahead-turning propeller; reversed, its wash hits the hull
    // differently and the NAOE low-speed model drops (1 - t_P) (notes/07 section 2).
    out.force.X = n >= T(0) ? T((T(1) - in.t_P) * out.thrust) : out.thrust;
    if (ship_.lateral_given) {
      const Force<T> lateral = PropellerLateralForce(ship_.propeller_lateral, p.rho, L_, p.d, p.D_P,
                                                     ship_.P_D, n, k.u, out.thrust);
      out.force.Y = lateral.Y;
      out.force.N = lateral.N;
    }
    out.force.N -= y * out.force.X;  // thrust off the centre line turns the ship
    return out;
  }

  // Rudder, Y&Y 2015 eqs. (17)-(27). The slipstream speed u_P sqrt(1 + 8 K_T/(pi J^2)) is
  // written as sqrt(u_P^2 + 8 T/(pi rho D^2)) (momentum theory), finite at J -> 0.
  // `y`: the rudder's transverse position; `in_slipstream` false for a centreline rudder between
  // twin propellers (its inflow is the wake, u_R = epsilon u_P).
  Force<T> RudderForce(const Kinematics<T>& k, const T& delta, const PropellerOutput& prop,
                       double y = 0, bool in_slipstream = true) const {
    return RudderForce(k, delta, prop, y, in_slipstream, hydro_);
  }
  Force<T> RudderForce(const Kinematics<T>& k, const T& delta, const PropellerOutput& prop,
                       double y, bool in_slipstream, const DepthDependent<T>& dd) const {
    using std::abs;
    using std::cos;
    using std::sin;
    const Particulars& p = ship_.particulars;
    const RudderCoefficients<T>& rd = ship_.rudder;
    const InteractionCoefficients<T>& in = dd.interaction;
    const double D = p.D_P;
    const double eta = D / p.H_R;
    const T& u_P = prop.u_P;
    const T flow_sq = prop.thrust * (8.0 / (kPi * p.rho * D * D));  // (u_slip,inf^2 - u_P^2)
    T u_R;
    if (!in_slipstream) {
      u_R = in.epsilon * u_P;
    } else if (prop.thrust >= T(0)) {
      const T slip = detail::SafeSqrt(u_P * u_P + flow_sq);
      const T u_slip = u_P + in.kappa * (slip - u_P);
      const T Q = eta * u_slip * abs(u_slip) + (1.0 - eta) * u_P * abs(u_P);
      u_R = in.epsilon * (Q >= T(0) ? detail::SafeSqrt(Q) : T(-detail::SafeSqrt(T(-Q))));
    } else if (k.u >= T(0)) {
      // Braking or reversed propeller going ahead (Kitagawa's model, notes/07 section 3): the
      // part of the rudder in the race sees the inflow less the reversed jet, k_x,rev = kappa
      // epsilon / 2 (the Esso Osaka 3 m ratio, 0.144/0.288; no general estimate found) and
      // C_PR = 0 (the Esso Osaka -0.176 would make u_R jump where the thrust changes sign).
      const T u_inflow = in.epsilon * u_P;
      const T u_pr1 = u_inflow - (0.5 * in.kappa * in.epsilon) * detail::SafeSqrt(T(-flow_sq));
      const T Q = eta * u_pr1 * abs(u_pr1) + (1.0 - eta) * u_inflow * u_inflow;
      u_R = Q >= T(0) ? detail::SafeSqrt(Q) : T(-detail::SafeSqrt(T(-Q)));
    } else {
      u_R = k.u;  // going astern with astern thrust: the rudder sees the ship's own speed
    }
    const T U_beta_R = k.U * k.beta - in.l_R * k.rL;  // U beta_R, beta_R = beta - l'_R r'
    const T v_R = (U_beta_R > T(0) ? in.gamma_R_pos : in.gamma_R_neg) * U_beta_R;
    const T U_R = detail::SafeSqrt(u_R * u_R + v_R * v_R);
    // U_R^2 sin(alpha_R) with alpha_R = delta - atan2(v_R, u_R), without the atan2.
    const T sin_d = sin(delta), cos_d = cos(delta);
    const T F_N = (0.5 * p.rho * p.A_R) * rd.f_alpha * U_R * (u_R * sin_d - v_R * cos_d);
    Force<T> f;
    f.X = -(T(1) - in.t_R) * F_N * sin_d;
    f.Y = -(T(1) + in.a_H) * F_N * cos_d;
    f.N = -(rd.x_R + in.a_H * in.x_H) * L_ * F_N * cos_d - y * f.X;
    return f;
  }

  // Hull force by the ship's hull model (ship.h).
  Force<T> HullForce(const Kinematics<T>& k) const { return HullForce(k, hydro_); }
  Force<T> HullForce(const Kinematics<T>& k, const DepthDependent<T>& dd) const {
    const Particulars& p = ship_.particulars;
    switch (ship_.hull_model) {
      case HullModel::kStandard:
        return StandardHullForce(dd.hull, k, half_rho_L_d_, L_);
      case HullModel::kCrossFlow:
        return LowSpeedHullForce(dd.low_speed, k.u, k.v, k.r, p.rho, L_, p.d);
      case HullModel::kAllSpeeds:
        break;
    }
    // The blend returns the standard force unchanged where its weight is 1, before computing
    // the cross-flow part.
    return AllSpeedHullForce(StandardHullForce(dd.hull, k, half_rho_L_d_, L_), dd.low_speed, k.u,
                             k.v, k.r, p.rho, L_, p.d);
  }

  // The depth-dependent coefficients at a state: the model's own unless a depth grid varies
  // them, then built into `local`.
  const DepthDependent<T>& Hydro(const State<T>& x, std::optional<DepthDependent<T>>& local) const {
    if (!varying_depth_) return hydro_;
    local.emplace(MakeDepthDependent(FactorsAtDepth(DepthAt(x))));
    return *local;
  }

  // Hull, propeller and rudder forces at a state, Y&Y 2015 eqs. (5)-(27), each about midship.
  ForceBreakdown<T> Forces(const State<T>& x, const Controls& c) const {
    std::optional<DepthDependent<T>> local;
    return Forces(x, c, Hydro(x, local));
  }
  ForceBreakdown<T> Forces(const State<T>& x, const Controls& c,
                           const DepthDependent<T>& dd) const {
    const Kinematics<T> k = KinematicsAt(x);
    ForceBreakdown<T> f;
    f.hull = HullForce(k, dd);
    const Arrangement& a = ship_.arrangement;
    T thrust(0);
    if (!a.twin_screw()) {
      const PropellerOutput prop = PropellerForce(k, Revolutions(x, c), 0, dd);
      f.propeller = prop.force;
      f.propeller_torque[0] = prop.torque;
      f.rudder = RudderForce(k, x[kDelta], prop, 0, true, dd);
      thrust = prop.thrust;
    } else {
      const PropellerOutput stbd = PropellerForce(k, Revolutions(x, c, 0), a.y_P, dd);
      const PropellerOutput port = PropellerForce(k, Revolutions(x, c, 1), -a.y_P, dd);
      f.propeller = stbd.force;
      f.propeller += port.force;
      f.propeller_torque[0] = stbd.torque;
      f.propeller_torque[1] = port.torque;
      if (a.rudders == 2) {
        f.rudder = RudderForce(k, x[kDelta], stbd, a.y_R, true, dd);
        f.rudder += RudderForce(k, x[kDelta], port, -a.y_R, true, dd);
      } else {
        PropellerOutput wake = stbd;
        wake.u_P = 0.5 * (stbd.u_P + port.u_P);
        f.rudder = RudderForce(k, x[kDelta], wake, 0, false, dd);
      }
      thrust = stbd.thrust + port.thrust;
    }
    if (roll_) AddRollMoments(k, f);
    for (std::size_t i = 0; i < ship_.thrusters.size(); ++i)
      f.thrusters +=
          LateralThrusterForce(ship_.thrusters[i], c.thrust[i], k, ship_.particulars.rho);
    if (!environment_.external_forces.empty()) f.external = ExternalForces(x, c);
    if (!environment_.banks.empty()) {
      // Not differentiated: identification runs in open water.
      const Force<double> b = BankForceAt(x, detail::ValueOf(thrust));
      f.bank.Y = T(b.Y);
      f.bank.N = T(b.N);
    }
    const double t = c.t + c.stage;
    if (ship_.wind.given() && !environment_.wind.calm()) {
      // The relative wind from the velocity over ground: through the water plus the current.
      T u_c(0), v_c(0);
      if (!environment_.uniform_current() || environment_.current_north != 0 ||
          environment_.current_east != 0)
        CurrentInBody(x, t, u_c, v_c);
      double wn = 0, we = 0;
      WindVelocity(t, wn, we);
      const T u_g = x[kU] + u_c, v_g = x[kV] + v_c;
      // The load of the relative wind less that of the ship's own motion through still air:
      // the calm-water model stands for still air (ISO 15016:2015's wind correction, R_AA of the
      // relative wind less R_AA at the ship's speed), so a vanishing wind adds nothing.
      f.wind = WindForce(ship_.wind, u_g, v_g, x[kPsi], wn, we);
      const Force<T> still = WindForce(ship_.wind, u_g, v_g, x[kPsi], 0.0, 0.0);
      f.wind.X -= still.X;
      f.wind.Y -= still.Y;
      f.wind.N -= still.N;
      f.wind.K = roll_ ? T(f.wind.K - still.K) : T(0);
    }
    if (!sea_.empty()) {
      const Force<double> w = WaveDriftForce(detail::ValueOf(x[kX]), detail::ValueOf(x[kY]),
                                             detail::ValueOf(x[kPsi]), t);
      f.waves.X = T(w.X);
      f.waves.Y = T(w.Y);
      f.waves.N = T(w.N);
    }
    return f;
  }

  // Tugs and other external forces about midship (environment.h).
  Force<T> ExternalForces(const State<T>& x, const Controls& c) const {
    using std::cos;
    using std::sin;
    Force<T> f;
    const T cos_psi = cos(x[kPsi]), sin_psi = sin(x[kPsi]);
    for (std::size_t i = 0; i < environment_.external_forces.size(); ++i) {
      const Controls::ExternalForce& e = c.external[i];
      if (e.a == 0 && e.b == 0) continue;
      const ExternalForceDevice& dev = environment_.external_forces[i];
      // Earth (north, east) to body (forward, starboard) axes.
      const T fx = e.earth_axes ? T(e.a * cos_psi + e.b * sin_psi) : T(e.a);
      const T fy = e.earth_axes ? T(-e.a * sin_psi + e.b * cos_psi) : T(e.b);
      f.X += fx;
      f.Y += fy;
      f.N += dev.x * fy - dev.y * fx;
      f.K -= dev.z * fy;  // a lateral force below the waterline heels to port (roll_force.h)
    }
    return f;
  }

  // Bank force at a state with the propellers' total thrust (bank_force.h).
  Force<double> BankForceAt(const State<T>& x, double thrust) const {
    const BankDistances b = BanksAt(x);
    const double y_B = BankDistanceParameter(b, ship_.particulars.B);
    if (y_B == 0) return Force<double>();
    const double h_eff = DepthAt(x) - SquatAtState(x, b).mean_sinkage;
    return BankForce(bank_hull_, y_B, h_eff, detail::ValueOf(x[kU]), thrust);
  }

  // 4-DOF: the heel terms of the hull and every roll moment about O (roll_force.h): the hull's
  // polynomial (or its lateral force at z_H), the rudder's and the propeller's lateral forces at
  // their depths, restoring and speed-independent damping. The hull's part holds the last two.
  void AddRollMoments(const Kinematics<T>& k, ForceBreakdown<T>& f) const {
    const Particulars& p = ship_.particulars;
    const RollCoefficients<T>& c = ship_.roll;
    Force<T> heel = HeelHullForce(c, k.u, k.v, k.r, k.p, k.phi, p.rho, L_, p.d);
    // The heel and roll polynomial belongs to the standard hull: it takes the standard force's
    // blend weight (its cubic terms grow as 1/U at rest: a 4-DOF ship turning on the spot with
    // thrusters would diverge).
    if (ship_.hull_model != HullModel::kStandard) {
      const T w = StandardHullWeight(k.u, k.v, k.r, L_);
      heel.X *= w;
      heel.Y *= w;
      heel.N *= w;
      heel.K *= w;
    }
    f.hull.X += heel.X;
    f.hull.Y += heel.Y;
    f.hull.N += heel.N;
    f.hull.K = heel.K + RollMomentOfLateralForce(f.hull.Y, c.z_H * L_) +
               RollRestoringMoment(ship_.roll_particulars, k.phi, p.rho, p.displacement) +
               RollDampingMoment(c, k.p, p.rho, p.displacement, p.B);
    f.rudder.K = RollMomentOfLateralForce(f.rudder.Y, c.z_R * L_);
    f.propeller.K = RollMomentOfLateralForce(f.propeller.Y, c.z_P * L_);
  }

  // Time derivative of the state, Y&Y 2015 eq. (4) plus kinematics and the steering gear.
  State<T> Derivative(const State<T>& x, const Controls& c) const {
    using std::cos;
    using std::sin;
    std::optional<DepthDependent<T>> local;
    const DepthDependent<T>& dd = Hydro(x, local);
    const ForceBreakdown<T> breakdown = Forces(x, c, dd);
    const Force<T> F = breakdown.Total();
    const T& u = x[kU];
    const T& v = x[kV];
    const T& r = x[kR];
    const double xG = ship_.particulars.x_G;
    const T fy = F.Y - dd.m_plus_mx * u * r;
    const T fn = F.N - (mass_ * xG) * u * r;
    State<T> dx = State<T>::Zero();
    const T cos_psi = cos(x[kPsi]), sin_psi = sin(x[kPsi]);
    dx[kU] = (F.X + dd.m_plus_my * v * r + (mass_ * xG) * r * r) / dd.m_plus_mx;
    if (roll_) {
      // Heel turns the body axes: the sway velocity and the yaw rate project by cos(phi).
      const T cos_phi = cos(x[kPhi]);
      dx[kX] = u * cos_psi - v * cos_phi * sin_psi;
      dx[kY] = u * sin_psi + v * cos_phi * cos_psi;
      dx[kPsi] = r * cos_phi;
      const Eigen::Matrix<T, 3, 1> rhs(fy, F.K + dd.K_ur * u * r, fn);
      const Eigen::Matrix<T, 3, 1> acc = dd.inv_vpr * rhs;
      dx[kV] = acc[0];
      dx[kP] = acc[1];
      dx[kR] = acc[2];
      dx[kPhi] = x[kP];
    } else {
      dx[kX] = u * cos_psi - v * sin_psi;
      dx[kY] = u * sin_psi + v * cos_psi;
      dx[kPsi] = r;
      dx[kV] = dd.inv_vv * fy + dd.inv_vr * fn;
      dx[kR] = dd.inv_vr * fy + dd.inv_rr * fn;
    }
    // The current carries the ship over ground (environment.h).
    if (environment_.track_through_water && environment_.uniform_current()) {
      // positions through the water
    } else if (environment_.uniform_current()) {
      dx[kX] += environment_.current_north;
      dx[kY] += environment_.current_east;
    } else {
      // A current field: the motion relative to the water also changes by -(V_r . grad) V_c,
      // the relative velocity's passage through the gradient (docs/environment.md): the
      // over-ground velocity is kept as the ship crosses into different water.
      const CurrentAt cur = environment_.CurrentAtPoint(detail::ValueOf(x[kX]),
                                                        detail::ValueOf(x[kY]), c.t + c.stage);
      dx[kX] += cur.north;
      dx[kY] += cur.east;
      // Heel turns the sway axis: v projects on the water plane by cos(phi), as above.
      const T cos_phi = roll_ ? T(cos(x[kPhi])) : T(1);
      const T v_h = v * cos_phi;
      const T vr_n = u * cos_psi - v_h * sin_psi, vr_e = u * sin_psi + v_h * cos_psi;
      const T a_n = vr_n * cur.dn_dx + vr_e * cur.dn_dy;
      const T a_e = vr_n * cur.de_dx + vr_e * cur.de_dy;
      dx[kU] -= a_n * cos_psi + a_e * sin_psi;
      dx[kV] -= cos_phi * (-a_n * sin_psi + a_e * cos_psi);
    }
    dx[kDelta] = gear_.Rate(x[kDelta], c.rudder_command);
    dx[kTrack] = detail::SafeSqrt(u * u + v * v);
    if constexpr (std::is_same_v<T, double>) {
      if (engine_driven_) {
        // Shaft, Mitsui eq. (1): 2 pi (I_pp + J_pp) dn/dt = Q_E - Q_P; each shaft of a twin.
        const EngineParameters& e = *ship_.engine;
        const int shafts = ship_.arrangement.twin_screw() ? 2 : 1;
        for (int i = 0; i < shafts; ++i) {
          const int in = i == 0 ? kN : kN2, fuel = i == 0 ? kFuel : kFuel2;
          if (i == c.stopped_shaft) continue;  // held still: dn/dt = 0
          EngineState s = i == 0 ? c.engine : c.engine2;
          s.fuel = x[fuel];
          const double Q_P = breakdown.propeller_torque[i];
          dx[in] = (EngineTorque(e, s, x[in], c.n, c.t) - Q_P) / (2 * kPi * shaft_inertia_);
          dx[fuel] = EngineStateDerivative(e, s, x[in], c.n, c.t);
        }
      }
    }
    return dx;
  }

 private:
  Ship<T> ship_;
  Environment environment_;
  DepthDependent<T> hydro_;  // at the uniform depth (deep water: the ship's own coefficients)
  bool varying_depth_ = false;
  BankHull bank_hull_;
  PropellerOpenWater<T> open_water_;
  double shaft_inertia_ = 0;
  SteeringGear gear_;
  double L_ = 0, half_rho_L_d_ = 0, mass_ = 0, speed_floor_sq_ = 0;
  bool engine_driven_ = false;
  bool roll_ = false;
  GustSeries gust_;                 // realised gusts (empty: steady or historical wind)
  std::vector<WaveComponent> sea_;  // wave components (one for a regular wave)
  std::vector<double> drift_;       // per component and angle node: C_X, C_Y, L C_N
  double wave_from_ = 0, wave_scale_ = 0, wave_energy_outside_ = 0;
};

extern template class MmgModel<double>;

}  // namespace mmgkit
