// Identification: free-running output-error fits to trial logs and captive-test regression, as
// `mmgkit identify trials` / `identify captive` run them; the fits run without the GIL.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "cli.h"
#include "common.h"
#include "mmgkit/database/captive_data.h"
#include "mmgkit/identify/captive.h"
#include "mmgkit/identify/trials.h"
#include "mmgkit/simulate/self_propulsion.h"

namespace mmgkit::python {
namespace {

py::dict FitDict(const FitResult& fit) {
  py::dict estimates;
  for (std::size_t k = 0; k < fit.names.size(); ++k) {
    py::dict e;
    e["initial"] = fit.initial[k];
    e["value"] = fit.values[k];
    e["std_error"] = fit.std_errors[k];
    estimates[py::str(fit.names[k])] = e;
  }
  std::vector<std::string> undetermined;
  for (int k : fit.undetermined) undetermined.push_back(fit.names[k]);
  std::vector<double> offsets_deg;
  for (double o : fit.rudder_offsets) offsets_deg.push_back(o / kDeg);
  py::dict d;
  d["estimates"] = estimates;
  d["names"] = fit.names;
  d["correlation"] = Eigen::MatrixXd(fit.correlation);
  d["converged"] = fit.converged;
  d["usable"] = fit.usable();
  d["status"] = fit.Status();
  d["iterations"] = fit.iterations;
  d["residuals"] = fit.residuals;
  d["initial_cost"] = fit.initial_cost;
  d["cost"] = fit.cost;
  d["rms"] = fit.rms;
  d["seconds"] = fit.seconds;
  d["serial_correlation_factor"] = fit.serial_correlation_factor;
  d["warnings"] = fit.warnings;
  d["undetermined"] = undetermined;
  d["at_bound"] = fit.at_bound;
  d["rudder_offsets_deg"] = offsets_deg;
  d["measured_wind"] = fit.measured_wind;
  d["report"] = fit.report;
  return d;
}

py::tuple IdentifyTrials(const ShipFile& given, const std::vector<TimeHistory>& logs,
                         const std::vector<std::string>& names, const std::string& what,
                         double segment, std::optional<double> dt, double prior, bool rudder_offset,
                         double sigma_psi_deg, double sigma_r_deg_s, double sigma_uv,
                         int max_iterations, bool measured_wind) {
  if (logs.empty()) throw UsageError("logs needs at least one log");
  // A copy, taken with the GIL held: `given` is the Python object's, which another thread may
  // change (set_coefficient) while the fit runs without the GIL.
  const ShipFile ship = given;
  app::cli::CheckFitNames(ship.ship, names, "fit");
  TrialFitOptions o;
  o.segment_length = segment;
  if (dt) {
    if (!(*dt > 0)) throw UsageError("dt must be positive [s]");
    o.dt = *dt;
  }
  o.prior_relative_sigma = prior;
  o.fit_rudder_offset = rudder_offset;
  o.sigma_psi = sigma_psi_deg * kDeg;
  o.sigma_r = sigma_r_deg_s * kDeg;
  o.sigma_u = o.sigma_v = sigma_uv;
  o.max_iterations = max_iterations;
  o.measured_wind = measured_wind;
  if (!(o.segment_length > 0 && o.step < o.segment_length))
    throw UsageError("segment must be positive [L/U] and longer than the step");
  if (!(max_iterations > 0)) throw UsageError("max_iterations must be positive");
  ShipFile fitted;
  FitResult fit;
  {
    py::gil_scoped_release release;
    fit = FitTrials(ship.ship, logs, names, o);
    fitted = app::cli::FittedShip(ship, fit, what + ", free-running output error",
                                  "not usable as it stands");
  }
  return py::make_tuple(std::move(fitted), FitDict(fit));
}

// At the tests' scale 1:scale (the data's revolutions are the model's; None: 1, with the
// command line's check of the data's scale); the fitted ship is returned at the ship's own
// scale, as `identify captive --scale -o` writes it.
py::tuple IdentifyCaptive(const ShipFile& given, const std::string& path,
                          const std::vector<std::string>& names, std::optional<double> scale_arg,
                          bool use_rudder_forces, int max_iterations) {
  const double scale = scale_arg.value_or(1.0);
  if (!(scale > 0) || !std::isfinite(scale)) throw UsageError("scale must be positive");
  ShipFile ship = given;
  if (scale != 1) FroudeScale(ship, scale);
  app::cli::CheckFitNames(ship.ship, names, "fit");
  CaptiveFitOptions o;
  o.use_rudder_forces = use_rudder_forces;
  o.max_iterations = max_iterations;
  ShipFile fitted;
  FitResult fit;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    const Particulars& p = ship.ship.particulars;
    const CaptiveData data = ReadCaptiveData(path, p.L_pp / p.d);
    for (const std::string& w : data.warnings) warnings.push_back(path + ": " + w);
    for (const std::string& w :
         app::cli::CheckCaptiveScale(ship, data, path, scale, scale_arg.has_value(), "scale="))
      warnings.push_back(w);
    fit = FitCaptive(ship.ship, data, names, o);
    fitted = app::cli::FittedShip(
        ship, fit, path + ", captive regression of " + std::to_string(data.rows.size()) + " rows",
        "not usable as it stands");
    if (scale != 1) FroudeScale(fitted, 1 / scale);
  }
  py::dict d = FitDict(fit);
  // In the command line's order: the data's and the scale check's, then the fit's.
  warnings.insert(warnings.end(), fit.warnings.begin(), fit.warnings.end());
  d["warnings"] = warnings;
  return py::make_tuple(std::move(fitted), d);
}

}  // namespace

void RegisterIdentify(py::module_& m) {
  m.def("identify_trials", &IdentifyTrials, py::arg("ship"), py::arg("logs"), py::arg("fit"),
        py::arg("what"), py::arg("segment"), py::arg("dt") = py::none(), py::arg("prior"),
        py::arg("rudder_offset"), py::arg("sigma_psi_deg"), py::arg("sigma_r_deg_s"),
        py::arg("sigma_uv"), py::arg("max_iterations"), py::arg("measured_wind"));
  m.def("identify_captive", &IdentifyCaptive, py::arg("ship"), py::arg("data"), py::arg("fit"),
        py::arg("scale") = py::none(), py::arg("use_rudder_forces"), py::arg("max_iterations"));
}

}  // namespace mmgkit::python
