// Replaying a measured log through the model: what the model predicts for the inputs the ship
// really had. The basis of `mmgkit compare` and of held-out validation of identified models.
#pragma once

#include <string>

#include "mmgkit/simulate/environment.h"
#include "mmgkit/simulate/ship.h"
#include "mmgkit/simulate/time_history.h"

namespace mmgkit {

struct ReplayOptions {
  // RK4 step [s]; 0: the log's sample intervals, split so that no step exceeds 0.05 L/U0
  // (U0 the log's initial speed; a log from rest steps by its samples).
  double dt = 0;
  double rudder_offset = 0;   // subtracted from the measured rudder (a fitted neutral angle) [rad]
  bool measured_wind = true;  // apply the log's measured true wind (when the ship has wind data)
  // A faster ship than this has diverged [m/s]; 0: 5 times the log's highest speed, at least
  // 1 m/s.
  double speed_limit = 0;
};

struct Replay {
  TimeHistory simulated;  // at the log's sample times, up to where the replay stopped
  bool complete = true;   // false: diverged before the log's end (`stopped` says when, why)
  std::string stopped;
  bool used_wind = false;  // the log's wind was applied
};

// From the log's first sample (position, heading, u, v, r, roll), with the measured rudder angle
// as the rudder's actual angle (the steering gear is bypassed: the log records what the rudder
// did), the measured revolutions on the shaft (an engine model, if any, is not run: the log gives
// n), and, with options.measured_wind and a ship with wind data, the log's true wind on top of
// `environment`. Inputs are linear between samples at each RK4 stage time, as in identify trials.
Replay ReplayLog(const Ship<double>& ship, const TimeHistory& log,
                 const Environment& environment = Environment(), const ReplayOptions& options = {});

// The highest speed U = hypot(u, v) of a history [m/s].
double TopSpeed(const TimeHistory& history);

// Time-series errors of a replay against its log, over the samples both have (simulated minus
// measured).
struct ReplayErrors {
  double duration = 0;      // compared span [s]
  double rms_heading = 0;   // [rad]
  double max_heading = 0;   // largest |heading error| [rad]
  double rms_yaw_rate = 0;  // [rad/s]
  double rms_speed = 0;     // of the speed U [m/s]
  double rms_drift = 0;     // of the drift angle, where both move faster than 10 % of the
                            // log's mean speed (the angle means little near rest) [rad]
  double rms_position = 0;  // [m]
  // Distance between the simulated and measured positions when the measured ship has run 1, 2
  // and 5 ship lengths from the start (by the log's track) [m]; NaN where the log (or the
  // replay) is shorter.
  double position_at_L[3] = {0, 0, 0};
};
inline constexpr double kPositionCheckLengths[3] = {1, 2, 5};

ReplayErrors CompareHistories(const TimeHistory& measured, const TimeHistory& simulated, double L);

}  // namespace mmgkit
