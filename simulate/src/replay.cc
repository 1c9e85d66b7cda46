// Replay of a measured log: RK4 with the measured rudder, revolutions and wind at the stage times.
#include "mmgkit/simulate/replay.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mmgkit/simulate/model.h"

namespace mmgkit {
namespace {

// The measured inputs at time t, linear between samples and held outside the log.
struct Inputs {
  double delta = 0, n = 0;
};

class InputTrack {
 public:
  explicit InputTrack(const std::vector<Sample>& s) : s_(s) {}
  Inputs At(double t) const {
    if (t <= s_.front().t) return {s_.front().delta, s_.front().n};
    if (t >= s_.back().t) return {s_.back().delta, s_.back().n};
    const auto it = std::lower_bound(s_.begin(), s_.end(), t,
                                     [](const Sample& a, double tt) { return a.t < tt; });
    const Sample& b = *it;
    const Sample& a = *(it - 1);
    const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1;
    return {a.delta + f * (b.delta - a.delta), a.n + f * (b.n - a.n)};
  }

 private:
  const std::vector<Sample>& s_;
};

// The rudder of a replay is the measured one, not a state.
Sample Record(double t, const State<double>& x, double delta, double n) {
  Sample s = SampleOf(t, x, n);
  s.delta = s.rudder_command = delta;
  return s;
}

}  // namespace

Replay ReplayLog(const Ship<double>& ship, const TimeHistory& log, const Environment& environment,
                 const ReplayOptions& o) {
  const std::vector<Sample>& s = log.samples;
  if (s.size() < 2) throw std::invalid_argument(log.name + ": a log to replay needs two samples");
  Ship<double> replayed = ship;
  replayed.engine.reset();  // the log gives the revolutions
  Environment env = environment;
  Replay out;
  if (o.measured_wind && !log.wind_time.empty() && ship.wind.given()) {
    env.wind.history_time = log.wind_time;
    env.wind.history_speed = log.wind_speed;
    env.wind.history_from = log.wind_from;
    out.used_wind = true;
  }
  const MmgModel<double> model(replayed, env);
  const InputTrack inputs(s);

  const double L = ship.particulars.L_pp;
  const double top = TopSpeed(log);
  const double limit = o.speed_limit > 0 ? o.speed_limit : std::max(5 * top, 1.0);
  const double U0 = std::hypot(s.front().u, s.front().v);
  // 0.05 L/U at the initial speed: the identifier's default step (trials.h), well inside RK4's
  // accuracy for these time constants; a log from rest has no such scale and steps by its samples.
  const double h_max = o.dt > 0 ? o.dt : (U0 > 0 ? 0.05 * L / U0 : 1e300);

  State<double> x = State<double>::Zero();
  x[kX] = s.front().x;
  x[kY] = s.front().y;
  x[kPsi] = s.front().psi;
  x[kU] = s.front().u;
  x[kV] = s.front().v;
  x[kR] = s.front().r;
  x[kPhi] = s.front().phi;
  x[kP] = s.front().p;
  x[kTrack] = s.front().track;
  out.simulated.name = log.name;
  {
    const Inputs in = inputs.At(s.front().t);
    out.simulated.samples.push_back(Record(s.front().t, x, in.delta, in.n));
  }
  const auto derivative = [&](const State<double>& xs, double t, double stage) {
    const Inputs in = inputs.At(t + stage);
    State<double> y = xs;
    y[kDelta] = in.delta - o.rudder_offset;
    Controls c(in.delta - o.rudder_offset, in.n);
    c.t = t;
    c.stage = stage;
    State<double> d = model.Derivative(y, c);
    d[kDelta] = 0;  // the rudder is the measured one, not a state the gear moves
    return d;
  };
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double t0 = s[i - 1].t, span = s[i].t - t0;
    const int steps = std::max(1, static_cast<int>(std::ceil(span / h_max - 1e-9)));
    const double h = span / steps;
    for (int k = 0; k < steps; ++k) {
      const double t = t0 + k * h;
      const State<double> k1 = derivative(x, t, 0);
      const State<double> k2 = derivative(x + (0.5 * h) * k1, t, 0.5 * h);
      const State<double> k3 = derivative(x + (0.5 * h) * k2, t, 0.5 * h);
      const State<double> k4 = derivative(x + h * k3, t, h);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const double U = std::hypot(x[kU], x[kV]);
    if (!x.allFinite() || U > limit) {
      std::ostringstream os;
      os << "the replay diverged at t = " << s[i].t << " s (u = " << x[kU] << " m/s, v = " << x[kV]
         << " m/s, r = " << x[kR] << " rad/s); compared up to t = " << s[i - 1].t << " s";
      out.complete = false;
      out.stopped = os.str();
      break;
    }
    const Inputs in = inputs.At(s[i].t);
    out.simulated.samples.push_back(Record(s[i].t, x, in.delta, in.n));
  }
  return out;
}

double TopSpeed(const TimeHistory& history) {
  double top = 0;
  for (const Sample& a : history.samples) top = std::max(top, std::hypot(a.u, a.v));
  return top;
}

ReplayErrors CompareHistories(const TimeHistory& measured, const TimeHistory& simulated, double L) {
  const std::vector<Sample>& m = measured.samples;
  const std::vector<Sample>& p = simulated.samples;
  const std::size_t n = std::min(m.size(), p.size());
  ReplayErrors e;
  for (double& d : e.position_at_L) d = std::nan("");
  if (n == 0) return e;
  double mean_speed = 0;
  for (std::size_t i = 0; i < n; ++i) mean_speed += std::hypot(m[i].u, m[i].v) / n;
  double heading = 0, yaw = 0, speed = 0, drift = 0, position = 0;
  int drift_count = 0;
  int next = 0;  // next entry of kPositionCheckLengths
  for (std::size_t i = 0; i < n; ++i) {
    // Distance run from the start: the log's track (integrated from its speed by the readers),
    // not chords of its positions, which GNSS noise and held fixes lengthen by 2-9 %.
    const double run = m[i].track - m[0].track;
    const double dpsi = p[i].psi - m[i].psi;
    heading += dpsi * dpsi;
    e.max_heading = std::max(e.max_heading, std::abs(dpsi));
    yaw += (p[i].r - m[i].r) * (p[i].r - m[i].r);
    const double Um = std::hypot(m[i].u, m[i].v), Up = std::hypot(p[i].u, p[i].v);
    speed += (Up - Um) * (Up - Um);
    if (Um > 0.1 * mean_speed && Up > 0.1 * mean_speed) {
      // Drift angle beta = atan2(-v, u), differences taken on the circle.
      const double db =
          std::remainder(std::atan2(-p[i].v, p[i].u) - std::atan2(-m[i].v, m[i].u), 2 * kPi);
      drift += db * db;
      ++drift_count;
    }
    const double dr = std::hypot(p[i].x - m[i].x, p[i].y - m[i].y);
    position += dr * dr;
    while (next < 3 && run >= kPositionCheckLengths[next] * L) e.position_at_L[next++] = dr;
  }
  e.duration = m[n - 1].t - m[0].t;
  e.rms_heading = std::sqrt(heading / n);
  e.rms_yaw_rate = std::sqrt(yaw / n);
  e.rms_speed = std::sqrt(speed / n);
  e.rms_drift = drift_count ? std::sqrt(drift / drift_count) : std::nan("");
  e.rms_position = std::sqrt(position / n);
  return e;
}

}  // namespace mmgkit
