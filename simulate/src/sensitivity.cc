#include "mmgkit/simulate/sensitivity.h"

#include <string>

#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit {
namespace {

SensitivityIndices Run(const Ship<double>& ship, double speed) {
  const MmgModel<double> model(ship);
  const double L = ship.particulars.L_pp;
  const Approach a{speed, SelfPropulsionRevolutions(model, speed), 0};
  const Integration step{DefaultTimeStep(L, speed), 0};
  SensitivityIndices out;
  for (int k = 0; k < 2; ++k) {
    const int side = k == 0 ? -1 : +1;
    TurningCircle turn;
    turn.side = side;
    turn.heading_change = kPi;
    const TurningIndices t = AnalyzeTurning(SimulateTurningCircle(model, a, turn, step), L);
    ZigZag z;
    z.first_side = side;
    z.reversals = 2;
    const ZigZagIndices zz = AnalyzeZigZag(SimulateZigZag(model, a, z, step), z.check);
    out.tactical_diameter[k] = t.tactical_diameter.value_or(0) / L;
    out.advance[k] = t.advance.value_or(0) / L;
    out.first_overshoot[k] = zz.overshoots.size() > 0 ? zz.overshoots[0] * 180 / kPi : 0;
    out.second_overshoot[k] = zz.overshoots.size() > 1 ? zz.overshoots[1] * 180 / kPi : 0;
  }
  return out;
}

SensitivityIndices Difference(const SensitivityIndices& a, const SensitivityIndices& b) {
  SensitivityIndices d;
  for (int k = 0; k < 2; ++k) {
    d.tactical_diameter[k] = a.tactical_diameter[k] - b.tactical_diameter[k];
    d.advance[k] = a.advance[k] - b.advance[k];
    d.first_overshoot[k] = a.first_overshoot[k] - b.first_overshoot[k];
    d.second_overshoot[k] = a.second_overshoot[k] - b.second_overshoot[k];
  }
  return d;
}

}  // namespace

SensitivityResult Sensitivity(const Ship<double>& ship, double speed, double relative_step) {
  SensitivityResult out;
  out.baseline = Run(ship, speed);
  for (const std::string& key : CoefficientKeys(ship)) {
    const double value = CoefficientValue(ship, key);
    if (value == 0) continue;
    Ship<double> changed = ship;
    *FindCoefficient(changed, key).value *= 1 + relative_step;
    out.rows.push_back({key, value, Difference(Run(changed, speed), out.baseline)});
  }
  return out;
}

}  // namespace mmgkit
