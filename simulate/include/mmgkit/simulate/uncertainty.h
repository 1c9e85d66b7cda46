// Uncertainty of a prediction: the covariance of some coefficients propagated to the indices of
// a turning circle or a zig-zag, by linearisation (a Jacobian from central differences) and by
// sampling (draws from the multivariate normal). docs/uncertainty.md gives the methods, their
// assumptions and limits, and the KVLCC2 figures.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/environment.h"
#include "mmgkit/simulate/ship.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit {

// The manoeuvre whose indices are propagated: a turning circle or a zig-zag, as the commands
// `mmgkit turn` and `mmgkit zigzag` give them (their defaults: 35 deg to starboard for 720 deg,
// so that the steady diameter is found; 10/10 with 4 reversals).
struct UncertainManoeuvre {
  enum class Kind { kTurn, kZigZag };
  Kind kind = Kind::kTurn;
  TurningCircle turn;
  ZigZag zigzag;
};
UncertainManoeuvre TurnManoeuvre(const TurningCircle& turn);
UncertainManoeuvre ZigZagManoeuvre(const ZigZag& zigzag);

struct UncertaintyOptions {
  double speed = 0;  // approach speed [m/s], > 0
  // Revolutions held for every draw [1/s] (`--rps`); without them each ship, the nominal and
  // every perturbed one, runs at its own self-propulsion point at `speed`, solved again as
  // Sensitivity() and the manoeuvre commands do (SelfPropulsionRevolutions).
  std::optional<double> revolutions;
  // Depth, banks, tugs as for the commands; wind and waves must be calm (the approach in them is
  // a balance the draws would each need solved; not done).
  Environment environment;
  double dt = 0;  // step [s]; 0: DefaultTimeStep(nominal model, speed), kept for every run
  // Half-step of the central differences in standard deviations of each coefficient (see
  // docs/uncertainty.md), shrunk to stay within half the distance to a physical bound.
  double step_in_std = 1;
  int samples = 300;       // draws (0: linearised only)
  std::uint64_t seed = 1;  // of the draws (SeededStream)
  // Draws outside a physical bound are rejected and drawn again (a truncated normal); after
  // max_attempts_per_sample * samples attempts the sampling stops short (reported).
  int max_attempts_per_sample = 20;
};

// One index: the nominal value and its standard deviation by both methods.
struct IndexUncertainty {
  std::string name;               // "tactical_diameter", "first_overshoot", ...
  std::string unit;               // "m", "s", "rad" (SI)
  std::optional<double> nominal;  // the plain run's index (none: the nominal run has none)
  // Linearised: dI/dtheta_j (empty when not available) and sqrt(g^T C g).
  std::vector<double> gradient;
  std::optional<double> linear_std;
  std::string linear_note;  // why linear_std is missing (a perturbed run failed or lacked it)
  // Sampled: over the successful draws that gave the index.
  int count = 0;                    // draws that gave it
  int missing = 0;                  // successful draws without it (no second overshoot found, ...)
  std::optional<double> mean, std;  // sample mean and (N - 1) standard deviation; need count >= 2
};

struct UncertaintyResult {
  CoefficientCovariance coefficients;
  std::vector<double> nominal_values;  // the coefficients' values in the ship
  std::vector<double> steps;           // half-steps of the central differences
  double dt = 0;                       // the step every run used [s]
  std::optional<double> revolutions;   // held revolutions, if any [1/s]
  double nominal_revolutions = 0;      // of the nominal run [1/s]
  std::vector<IndexUncertainty> indices;
  // Sampling, each draw counted once: simulated (accepted and run), rejected (outside a bound,
  // drawn again), failed (the run threw: diverged, no self-propulsion point, ...; its indices
  // count in no statistic).
  int requested = 0, simulated = 0, rejected = 0, failed = 0;
  std::vector<std::string> failures;  // the first messages of failed runs
  std::vector<std::string> warnings;
  double seconds_linear = 0, seconds_sampling = 0;
  const IndexUncertainty* Find(const std::string& name) const;
};

// The indices of one run of `ship` (nominal or perturbed): what both methods evaluate. Names in
// the order of the result's indices; a missing value is an index the analysis did not find.
struct ManoeuvreIndexValues {
  std::vector<std::string> names, units;
  std::vector<std::optional<double>> values;
  double revolutions = 0;  // of the approach [1/s]
};
// Throws what the run throws (SimulationError, std::runtime_error from the self-propulsion
// point).
ManoeuvreIndexValues EvaluateManoeuvreIndices(const Ship<double>& ship,
                                              const UncertainManoeuvre& manoeuvre,
                                              const UncertaintyOptions& options);

// Both methods. Throws std::invalid_argument for an unknown or repeated name, a covariance not
// square or of another size than the names, or bad options; what the nominal run throws.
UncertaintyResult PredictionUncertainty(const Ship<double>& ship,
                                        const CoefficientCovariance& coefficients,
                                        const UncertainManoeuvre& manoeuvre,
                                        const UncertaintyOptions& options);

}  // namespace mmgkit
