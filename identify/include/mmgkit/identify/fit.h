// What a fit returns: estimates with standard errors, their correlation, the fit quality, and
// warnings for parameters the data do not determine.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mmgkit {

struct FitResult {
  std::vector<std::string> names;  // "hull.Y_v", ...
  std::vector<double> initial, values, std_errors;
  Eigen::MatrixXd correlation;        // of the estimates
  int residuals = 0;                  // number of residuals
  double initial_cost = 0, cost = 0;  // 0.5 sum of squared residuals
  double rms = 0;                     // root mean square residual at the solution
  int iterations = 0;
  double seconds = 0;
  bool converged = false;
  std::string report;                  // Ceres' brief report
  std::vector<double> rudder_offsets;  // free-running fits: each log's estimated offset [rad]
  int measured_wind = 0;               // free-running fits: logs fitted in their measured wind
  // Free-running fits: the standard errors are multiplied by this, the square root of the
  // residuals' integrated autocorrelation time (trials.cc); 1 for independent residuals.
  double serial_correlation_factor = 1;
  // Standard error above |value|, or |correlation| above 0.95 with another parameter, or in a
  // direction the data do not see at all (then also listed in `undetermined`, with an infinite
  // standard error).
  std::vector<std::string> warnings;
  std::vector<int> undetermined;
  std::vector<std::string> at_bound;  // names of the coefficients that ended on a physical bound
  // Converged, with no coefficient on a bound: a result to use as it stands.
  bool usable() const { return converged && at_bound.empty(); }
  // One line: "converged in 12 iterations" or what is wrong with it.
  std::string Status() const;
};

// (J^T J)^-1 from the residual Jacobian at the solution, by eigen-decomposition with the columns
// scaled to unit norm; parameters in a direction with a near-zero eigenvalue (1e-12 of the
// largest) go into fit.undetermined.
Eigen::MatrixXd CovarianceFromJacobian(const Eigen::MatrixXd& J, FitResult& fit);

// Fills std_errors (scaled by the residual variance 2 cost / (m - estimated), `estimated` all
// parameters of the problem, segment states included), correlation and warnings from the
// covariance of the coefficients; shared by the captive and free-running fits.
void FinishFit(const Eigen::MatrixXd& covariance, int estimated, FitResult& fit);

}  // namespace mmgkit
