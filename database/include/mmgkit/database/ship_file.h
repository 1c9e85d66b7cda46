// Ship files: YAML with explicit units and a source for every value (format mmgkit-ship/1, see
// docs/ship_file.md). Reading validates strictly; every error names file, line, field and what
// was expected.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/ship.h"

namespace mmgkit {

// The optional `uncertainty` section: standard deviations of some coefficients and their
// correlation (a fit's FitResult::std_errors and correlation), with where they came from. The
// names are coefficient names (coefficients.h), all non-dimensional, so Froude scaling keeps them.
struct CoefficientUncertainty {
  std::string source;
  std::vector<std::string> names;
  std::vector<double> std_errors;
  Eigen::MatrixXd correlation;  // symmetric, unit diagonal, positive semi-definite
};

struct ShipFile {
  std::string path;  // where it was read from (for messages)
  std::string name, description;
  Ship<double> ship;
  double approach_speed = 0;                      // service.approach_speed [m/s]
  std::optional<double> propeller_revolutions;    // service.propeller_revolutions [1/s]
  std::map<std::string, std::string> sources;     // "hull.Y_v" -> where the value came from
  std::map<std::string, std::string> references;  // short key -> full citation
  double scale = 1;                               // Froude scale applied after reading
  // What the reader or estimator warns of; carried into every command's output.
  std::vector<std::string> warnings;
  // service.loading_condition, e.g. "full load, even keel" (empty: not stated); the IMO
  // criteria apply at full load and even keel.
  std::string loading_condition;
  std::optional<CoefficientUncertainty> uncertainty;
};

ShipFile LoadShipFile(const std::string& path);
// Same, from text; `path` is only used in messages.
ShipFile ParseShipFile(const std::string& text, const std::string& path);

// Writes `file` as a ship file (format mmgkit-ship/1) that ParseShipFile reads back to the same
// values (exact in the units written: 10 significant digits where they suffice, up to 17),
// texts and sources.
void WriteShipFile(std::ostream& out, const ShipFile& file);

// The covariance of `names` for a prediction's uncertainty (PredictionUncertainty): the file's
// uncertainty section where it names a coefficient (its standard errors and correlations), and
// for every other name `relative_std` times the coefficient's magnitude, uncorrelated (listed in
// `assumed`: the estimated ones). Empty `names`: the section's names. Throws
// std::invalid_argument for an unknown or repeated name, or relative_std negative or not finite.
CoefficientCovariance UncertaintyCovariance(const ShipFile& file,
                                            const std::vector<std::string>& names,
                                            double relative_std);

// Froude scaling to a model of scale 1:lambda (lengths / lambda, speeds and times by
// sqrt(lambda)); the non-dimensional coefficients are kept, as in model-basin practice, and so
// is the uncertainty section (it names only those).
void FroudeScale(ShipFile& file, double lambda);

}  // namespace mmgkit
