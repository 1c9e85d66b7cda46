// Ships: load_ship (ship file, particulars file or bundled name), estimate, and the Ship class
// over ShipFile with its particulars, coefficients by name and their provenance.
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common.h"
#include "mmgkit/database/input_error.h"
#include "mmgkit/database/particulars_file.h"
#include "mmgkit/estimators/estimate.h"
#include "mmgkit/simulate/coefficients.h"

namespace mmgkit::python {
namespace {

const char* ConstraintText(Constraint c) {
  switch (c) {
    case Constraint::kPositive:
      return "must be positive (> 0)";
    case Constraint::kNegative:
      return "must be negative (< 0)";
    case Constraint::kNonNegative:
      return "must be >= 0";
    case Constraint::kFraction:
      return "must be a fraction in [0, 1)";
    case Constraint::kNone:
      break;
  }
  return "";
}

// The command line's estimation options (apps/cli.h EstimationOptions, EstimateOptionsFrom: the
// same names, checks and messages).
EstimateOptions Options(const std::string& hull, const std::string& added_mass,
                        const std::string& friction, const std::string& residual,
                        const std::string& wake, const std::string& epsilon,
                        bool allow_extrapolation, double model_scale) {
  std::vector<std::string> args = {"--hull",     hull,     "--added-mass", added_mass,
                                   "--friction", friction, "--residual",   residual,
                                   "--wake",     wake,     "--epsilon",    epsilon};
  if (allow_extrapolation) args.push_back("--allow-extrapolation");
  EstimateOptions o =
      app::cli::EstimateOptionsFrom(app::cli::Parse(args, app::cli::EstimationOptions(), nullptr));
  o.model_scale = model_scale;
  return o;
}

// The Ship's dicts and lists are built afresh at every access: they are handed out read-only
// (types.MappingProxyType, tuple), so that writing to one raises TypeError instead of changing a
// copy nobody sees; set_coefficient changes a coefficient.
py::object ReadOnly(const py::dict& d) {
  return py::module_::import("types").attr("MappingProxyType")(d);
}

py::object Particulars(const ShipFile& f) {
  mmgkit::Particulars p = f.ship.particulars;  // Visit is non-const
  py::dict d;
  p.Visit([&](const char* name, double& value, Dimension, Constraint) { d[name] = value; });
  return ReadOnly(d);
}

py::object Coefficients(const ShipFile& f) {
  py::dict d;
  for (const std::string& key : CoefficientKeys(f.ship))
    d[py::str(key)] = CoefficientValue(f.ship, key);
  return ReadOnly(d);
}

py::object Sources(const ShipFile& f) {
  py::dict d;
  for (const auto& [key, source] : f.sources) d[py::str(key)] = source;
  return ReadOnly(d);
}

py::tuple Warnings(const ShipFile& f) { return py::tuple(py::cast(f.warnings)); }

// A value in an error message as the double it is (std::to_string shows 1e-7 as 0.000000): the
// shortest of %.15g, %.16g, %.17g that reads back to it, as Python's repr.
std::string Number(double v) {
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v || std::isnan(v)) break;
  }
  return buf;
}

void SetCoefficient(ShipFile& f, const std::string& key, double value) {
  const CoefficientSlot slot = FindCoefficient(f.ship, key);
  if (!slot.value)
    throw UsageError("no coefficient '" + key + "' in " + f.name +
                     " (Ship.coefficients lists them; optional groups only where the ship file "
                     "has them)");
  if (!std::isfinite(value))
    throw UsageError(key + " must be a finite number, got " + Number(value));
  if (!SatisfiesConstraint(value, slot.constraint))
    throw UsageError(key + " " + ConstraintText(slot.constraint) + " (as the ship-file reader " +
                     "requires), got " + Number(value));
  *slot.value = value;
  f.sources[key] = "set from Python (set_coefficient)";
}

const char* const kLoadDoc = R"(Load a ship: a ship file, a particulars file or a bundled ship name.

See mmgkit.load_ship for the arguments.)";

}  // namespace

void RegisterShip(py::module_& m) {
  py::class_<ShipFile>(m, "Ship", "A ship: particulars, coefficients and their provenance.")
      .def_readonly("name", &ShipFile::name)
      .def_readonly("description", &ShipFile::description)
      .def_readonly("path", &ShipFile::path, "the file the ship was read from")
      .def_readonly("approach_speed", &ShipFile::approach_speed,
                    "service approach speed [m/s], the default speed of every manoeuvre "
                    "(read-only: another speed is the manoeuvre's speed=, which sets the "
                    "revolutions for it)")
      .def_readonly("propeller_revolutions", &ShipFile::propeller_revolutions,
                    "service propeller revolutions [1/s], or None")
      .def_readonly("loading_condition", &ShipFile::loading_condition)
      .def_readonly("scale", &ShipFile::scale, "Froude scale applied (1: as in the file)")
      .def_property_readonly("particulars", &Particulars,
                             "read-only mapping: L_pp [m], B [m], d [m], displacement [m^3], "
                             "x_G [m], k_zz [-], water_density [kg/m^3], D_P [m], A_R [m^2], "
                             "H_R [m], rudder_rate [rad/s], rudder_max [rad]")
      .def_property_readonly("coefficients", &Coefficients,
                             "read-only mapping: every non-dimensional coefficient by name "
                             "('hull.N_r', ...); set_coefficient changes one")
      .def_property_readonly("sources", &Sources,
                             "read-only mapping: where each value came from ('given: ...', "
                             "'estimated: ...')")
      .def_readonly("references", &ShipFile::references)
      .def_property_readonly("warnings", &Warnings,
                             "tuple: what the reader or the estimator warned of (validity "
                             "ranges, ...)")
      .def(
          "coefficient",
          [](const ShipFile& f, const std::string& key) { return CoefficientValue(f.ship, key); },
          py::arg("name"), "The value of one coefficient by name; ValueError if unknown.")
      .def("set_coefficient", &SetCoefficient, py::arg("name"), py::arg("value"),
           "Set a coefficient by name in place; ValueError (mmgkit.UsageError) for an unknown "
           "name or a value its constraint forbids (the reason in the message).")
      .def(
          "save",
          [](const ShipFile& f, const std::string& path) {
            std::ostringstream os;
            WriteShipFile(os, f);
            std::ofstream out(path);
            if (!(out << os.str()))
              throw InputError(path, 0, 0, "", "cannot write the ship file here");
          },
          py::arg("path"), "Write the ship file (format mmgkit-ship/1).")
      .def(
          "copy", [](const ShipFile& f) { return ShipFile(f); }, "An independent copy.")
      .def(
          "froude_scaled",
          [](const ShipFile& f, double scale) {
            if (!(scale > 0) || !std::isfinite(scale)) throw UsageError("scale must be positive");
            ShipFile out = f;
            FroudeScale(out, scale);
            return out;
          },
          py::arg("scale"),
          "A copy scaled to a model of 1:scale (lengths / scale, speeds and times by "
          "sqrt(scale); the non-dimensional coefficients kept).")
      .def("__copy__", [](const ShipFile& f) { return ShipFile(f); })
      .def("__deepcopy__", [](const ShipFile& f, py::dict) { return ShipFile(f); })
      .def("__repr__", [](const ShipFile& f) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "<mmgkit.Ship %s, L_pp %.4g m, approach %.4g m/s>",
                      f.name.c_str(), f.ship.particulars.L_pp, f.approach_speed);
        return std::string(buf);
      });

  m.def(
      "load_ship",
      [](const std::string& name, const std::vector<std::string>& dirs, const std::string& hull,
         const std::string& added_mass, const std::string& friction, const std::string& residual,
         const std::string& wake, const std::string& epsilon, bool allow_extrapolation) {
        const EstimateOptions o =
            Options(hull, added_mass, friction, residual, wake, epsilon, allow_extrapolation, 1);
        py::gil_scoped_release release;
        return LoadShip(ResolveShip(name, dirs), o);
      },
      py::arg("name_or_path"), py::arg("data_dirs"), py::arg("hull"), py::arg("added_mass"),
      py::arg("friction"), py::arg("residual"), py::arg("wake"), py::arg("epsilon"),
      py::arg("allow_extrapolation"), kLoadDoc);

  m.def(
      "estimate",
      [](const std::string& name, const std::vector<std::string>& dirs, const std::string& hull,
         const std::string& added_mass, const std::string& friction, const std::string& residual,
         const std::string& wake, const std::string& epsilon, bool allow_extrapolation,
         double model_scale) {
        const EstimateOptions o = Options(hull, added_mass, friction, residual, wake, epsilon,
                                          allow_extrapolation, model_scale);
        if (!(model_scale >= 1)) throw UsageError("model_scale must be >= 1");
        py::gil_scoped_release release;
        const std::string path = ResolveShip(name, dirs);
        if (FileFormat(path) != "mmgkit-particulars/1")
          throw InputError(path, 0, 0, "format",
                           "expected a particulars file (mmgkit-particulars/1)");
        Estimate e = EstimateShip(LoadParticularsFile(path), o);
        return std::move(e.ship);
      },
      py::arg("particulars_path"), py::arg("data_dirs"), py::arg("hull"), py::arg("added_mass"),
      py::arg("friction"), py::arg("residual"), py::arg("wake"), py::arg("epsilon"),
      py::arg("allow_extrapolation"), py::arg("model_scale"),
      "Estimate a ship from a particulars file (see mmgkit.estimate).");
}

}  // namespace mmgkit::python
