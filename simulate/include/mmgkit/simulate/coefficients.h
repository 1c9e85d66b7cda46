// The fitted coefficients of a ship by name: "group.name" as Ship::VisitCoefficients gives them
// ("hull.Y_v", "interaction.gamma_R_pos"), the names the identifier fits, the sensitivity table
// lists and the ship file's uncertainty section uses. Every one of them is non-dimensional.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mmgkit/simulate/ship.h"

namespace mmgkit {

// Every coefficient's name, in Visit order (the optional groups only when the ship has them).
std::vector<std::string> CoefficientKeys(const Ship<double>& ship);

// Where a named coefficient lives in `ship`, and what physics fixes about it.
struct CoefficientSlot {
  double* value = nullptr;  // null: no coefficient of that name in this ship
  Constraint constraint = Constraint::kNone;
};
CoefficientSlot FindCoefficient(Ship<double>& ship, const std::string& key);

// The value of a named coefficient; throws std::invalid_argument for an unknown name.
double CoefficientValue(const Ship<double>& ship, const std::string& key);

// True if `value` keeps the constraint (the ship-file reader's bounds: kPositive > 0,
// kNegative < 0, kNonNegative >= 0, kFraction in [0, 1)).
bool SatisfiesConstraint(double value, Constraint constraint);

// Coefficients by name ("hull.Y_v", ...) and the covariance of their values
// (non-dimensional, as the coefficients are), in the order of `names`.
struct CoefficientCovariance {
  std::vector<std::string> names;
  Eigen::MatrixXd covariance;
  // Names whose standard deviation was stated as a fraction of the value (not from a fit or a
  // ship file's uncertainty section), uncorrelated with every other.
  std::vector<std::string> assumed;
};

// C_ij = s_i s_j rho_ij. Throws std::invalid_argument (with the index) if the sizes differ, a
// standard deviation is negative or not finite, the correlation is not symmetric, has a
// diagonal other than 1, an entry outside [-1, 1], or is not positive semi-definite (smallest
// eigenvalue below -1e-9).
CoefficientCovariance CovarianceFromCorrelation(const std::vector<std::string>& names,
                                                const std::vector<double>& std_devs,
                                                const Eigen::MatrixXd& correlation);

}  // namespace mmgkit
