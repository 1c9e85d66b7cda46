// A complete MMG model from principal particulars: every coefficient estimated by a named
// formula, unless the particulars file gives it (then it is used as given).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mmgkit/database/particulars_file.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/estimators/resistance.h"

namespace mmgkit {

struct EstimateOptions {
  // Hull derivatives: "kijima1990" (regressed on full hulls), "yoshimura2012" (medium/high-speed
  // merchant ships and fishing vessels), or "auto": Kijima for every hull, the choice nearer the
  // published sets across ships (docs/estimators_across_ships.md; Y&M's set gave tactical
  // diameters 41-50 % small on the fine hulls KCS and S-175).
  std::string hull = "auto";
  std::string added_mass = "zhou1983";  // or "clarke1983"
  FrictionLine friction = FrictionLine::kSchoenherr;
  std::string residual = "holtrop";  // or "guldhammer_harvald"
  std::string wake = "holtrop1984";  // or "taylor", "kristensen2012"
  // Rudder wake ratio epsilon: "kijima1990" (full hulls), "lee_shin1998" (fine hulls), or "auto":
  // Kijima for C_B >= 0.7, else the one of the two nearer the published captive-test values
  // (interaction.h).
  std::string epsilon = "auto";
  // Every formula checks the particulars against its validity range (docs/estimator_validity.md).
  // Inside: silent. Outside by at most 10 % of a limit (kMildExtrapolation): a warning, and the
  // extrapolated value is used. Further outside: an InputError that names the formula, the
  // range, the value and what to do (another method, or the coefficient under `coefficients:`),
  // unless allow_extrapolation, which accepts it with a warning. Where a formula has no value at
  // all (a singular or unphysical result) it is an InputError either way.
  bool allow_extrapolation = false;
  // > 1: the Reynolds-dependent values (R'_0, w_P0, the propeller's Rn) of a Froude-scaled model
  // of scale 1:model_scale in fresh water without the correlation allowance, for comparison
  // with model tests. The ship file stays full scale (simulate the model with --scale).
  double model_scale = 1;
};

// One point of the straight-running resistance curve.
struct ResistancePoint {
  double speed = 0;  // [m/s]
  double R_T = 0;    // [N]
  double R_0_prime = 0;
};

struct Estimate {
  ShipFile ship;                            // sources say "given" or "estimated by ..."
  std::vector<ResistancePoint> resistance;  // 40 % to 120 % of the approach speed
  // Inputs outside a formula's validity (formula, parameter, range, value) and what was assumed;
  // also in ship.warnings.
  std::vector<std::string> warnings;
};

// Throws InputError (naming the particulars file, the field, the formula, its range, the value
// and the remedy) where the estimate is refused (see EstimateOptions::allow_extrapolation), and
// std::invalid_argument for an unknown method name in `options`.
Estimate EstimateShip(const ParticularsFile& file, const EstimateOptions& options = {});

// A ship file or a particulars file, by its `format:`; a particulars file is estimated with
// `options`, and the estimate's warnings are in ShipFile::warnings.
ShipFile LoadShip(const std::string& path, const EstimateOptions& options = {});

}  // namespace mmgkit
