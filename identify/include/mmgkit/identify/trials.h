// Free-running output-error fitting: the coefficients chosen by name fitted to measured trial
// logs by simulating the model with the measured rudder angle and propeller revolutions as
// inputs. Multiple shooting: each log is cut into segments whose initial states are estimated
// too, joined by continuity residuals, so that long or unstable runs converge; Ceres solves the
// sparse problem (SuiteSparse Cholesky).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mmgkit/identify/fit.h"
#include "mmgkit/simulate/ship.h"
#include "mmgkit/simulate/time_history.h"

namespace mmgkit {

struct TrialFitOptions {
  double segment_length = 10;  // segment duration in L/U (U: each log's mean speed)
  double step = 0.05;          // RK4 step in L/U (residuals at every step)
  double dt = 0;               // > 0: the RK4 step in seconds instead, for every log
  // Standard deviations of the measurement channels (residual weights).
  double sigma_psi = 0.2 * 3.14159265358979323846 / 180;  // [rad]
  double sigma_r = 0.01 * 3.14159265358979323846 / 180;   // [rad/s]
  double sigma_u = 0.02, sigma_v = 0.02;                  // [m/s]
  // Gaussian priors: each fitted coefficient's start value with this relative standard
  // deviation (0: no priors).
  double prior_relative_sigma = 0;
  double continuity_weight = 10;  // continuity residuals weigh this much more than data
  // Estimate each log's neutral rudder offset too (the rudder angle a slightly asymmetric ship
  // needs to run straight); the model sees the measured rudder minus it.
  bool fit_rudder_offset = false;
  // Apply each log's measured true wind (TimeHistory::wind_*) when the ship has wind data.
  bool measured_wind = true;
  int max_iterations = 50;
  std::function<void(int, double, double, double)> progress;  // (iteration, cost, step, s)
};

// Fits `names` of `ship` (at the scale of the logs) to the logs. Each log must carry body
// velocities u, v, yaw rate, heading, rudder angle and revolutions (mmgkit conventions).
FitResult FitTrials(const Ship<double>& ship, const std::vector<TimeHistory>& logs,
                    const std::vector<std::string>& names, const TrialFitOptions& options = {});

}  // namespace mmgkit
