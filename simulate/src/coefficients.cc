#include "mmgkit/simulate/coefficients.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace mmgkit {
namespace {

std::string Index(std::size_t i) { return "[" + std::to_string(i) + "]"; }

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("uncertainty: " + message);
}

}  // namespace

std::vector<std::string> CoefficientKeys(const Ship<double>& ship) {
  Ship<double> s = ship;  // Visit needs a mutable object
  std::vector<std::string> keys;
  s.VisitCoefficients([&](const char* g, const char* n, double&, Constraint) {
    keys.push_back(std::string(g) + "." + n);
  });
  return keys;
}

CoefficientSlot FindCoefficient(Ship<double>& ship, const std::string& key) {
  CoefficientSlot slot;
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos) return slot;
  const std::string group = key.substr(0, dot), name = key.substr(dot + 1);
  ship.VisitCoefficients([&](const char* g, const char* n, double& v, Constraint c) {
    if (slot.value == nullptr && group == g && name == n) slot = {&v, c};
  });
  return slot;
}

double CoefficientValue(const Ship<double>& ship, const std::string& key) {
  Ship<double> s = ship;
  const CoefficientSlot slot = FindCoefficient(s, key);
  if (!slot.value) throw std::invalid_argument("unknown coefficient '" + key + "'");
  return *slot.value;
}

bool SatisfiesConstraint(double value, Constraint constraint) {
  switch (constraint) {
    case Constraint::kPositive:
      return value > 0;
    case Constraint::kNegative:
      return value < 0;
    case Constraint::kNonNegative:
      return value >= 0;
    case Constraint::kFraction:
      return value >= 0 && value < 1;
    case Constraint::kNone:
      break;
  }
  return true;
}

CoefficientCovariance CovarianceFromCorrelation(const std::vector<std::string>& names,
                                                const std::vector<double>& std_devs,
                                                const Eigen::MatrixXd& correlation) {
  const std::size_t n = names.size();
  Require(std_devs.size() == n, std::to_string(n) + " names but " +
                                    std::to_string(std_devs.size()) + " standard deviations");
  Require(correlation.rows() == correlation.cols(), "the correlation matrix is not square");
  Require(static_cast<std::size_t>(correlation.rows()) == n,
          std::to_string(n) + " names but a " + std::to_string(correlation.rows()) + " x " +
              std::to_string(correlation.cols()) + " correlation matrix");
  for (std::size_t i = 0; i < n; ++i)
    Require(std::isfinite(std_devs[i]) && std_devs[i] >= 0,
            "standard deviation" + Index(i) + " of " + names[i] + " must be finite and >= 0");
  const auto at = [&](std::size_t i, std::size_t j) {
    return correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  };
  for (std::size_t i = 0; i < n; ++i) {
    Require(at(i, i) == 1, "correlation" + Index(i) + Index(i) + " must be 1");
    for (std::size_t j = 0; j < n; ++j) {
      Require(std::isfinite(at(i, j)) && std::abs(at(i, j)) <= 1,
              "correlation" + Index(i) + Index(j) + " must lie in [-1, 1]");
      Require(at(i, j) == at(j, i),
              "the correlation matrix is not symmetric at " + Index(i) + Index(j));
    }
  }
  if (n > 0) {
    const double smallest =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(correlation, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .minCoeff();
    Require(smallest >= -1e-9,
            "the correlation matrix is not positive semi-definite (smallest "
            "eigenvalue " +
                std::to_string(smallest) + ")");
  }
  CoefficientCovariance out;
  out.names = names;
  Eigen::VectorXd s(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) s[static_cast<Eigen::Index>(i)] = std_devs[i];
  out.covariance = s.asDiagonal() * correlation * s.asDiagonal();
  return out;
}

}  // namespace mmgkit
