// A time history of a manoeuvre, simulated or measured, in SI units and radians.
#pragma once

#include <string>
#include <vector>

namespace mmgkit {

struct Sample {
  double t = 0;               // time [s]
  double x = 0, y = 0;        // midship position, north and east [m]
  double psi = 0;             // heading, unwrapped [rad]
  double u = 0, v = 0;        // body-axis velocities at midship [m/s]
  double r = 0;               // yaw rate [rad/s]
  double phi = 0, p = 0;      // roll angle, starboard down [rad], and roll rate [rad/s]
  double delta = 0;           // actual rudder angle, + to starboard [rad]
  double rudder_command = 0;  // ordered rudder angle [rad] (= delta where not recorded)
  double n = 0;               // propeller revolutions [1/s]
  double track = 0;           // distance run since the start [m]
  bool event = false;         // sample placed at a located event (reversal, 90/180 deg, ...)
};

// The sample a fraction f of the way from a to b (linear in every field; the ordered rudder, a
// step, from the nearer one; not an event).
inline Sample Interpolate(const Sample& a, const Sample& b, double f) {
  const auto lerp = [f](double x, double y) { return x + f * (y - x); };
  Sample s;
  s.t = lerp(a.t, b.t);
  s.x = lerp(a.x, b.x);
  s.y = lerp(a.y, b.y);
  s.psi = lerp(a.psi, b.psi);
  s.u = lerp(a.u, b.u);
  s.v = lerp(a.v, b.v);
  s.r = lerp(a.r, b.r);
  s.phi = lerp(a.phi, b.phi);
  s.p = lerp(a.p, b.p);
  s.delta = lerp(a.delta, b.delta);
  s.rudder_command = f < 0.5 ? a.rudder_command : b.rudder_command;
  s.n = lerp(a.n, b.n);
  s.track = lerp(a.track, b.track);
  return s;
}

struct TimeHistory {
  std::string name;
  std::vector<Sample> samples;
  std::vector<std::string> warnings;  // what a reader changed or doubts (with a count of rows)
  // The true wind measured with a log, in the log's earth frame (time [s], speed [m/s], the
  // direction it comes from [rad from the x axis, clockwise]); empty where none was measured.
  // Replays feed it to the model as Wind::history_*.
  std::vector<double> wind_time, wind_speed, wind_from;
};

}  // namespace mmgkit
