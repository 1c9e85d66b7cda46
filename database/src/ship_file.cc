#include "mmgkit/database/ship_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "mmgkit/database/input_error.h"
#include "mmgkit/database/units.h"
#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/environment.h"
#include "mmgkit/simulate/thruster_force.h"
#include "yaml_reader.h"

namespace mmgkit {
namespace {

constexpr const char* kFormat = "mmgkit-ship/1";

// Particulars visit (name, value, dimension, constraint); coefficients (name, value, constraint).
inline void Unpack(Dimension& d, Constraint& c, Dimension dd, Constraint cc) {
  d = dd;
  c = cc;
}
inline void Unpack(Dimension&, Constraint& c, Constraint cc) { c = cc; }

template <class Group>
void ReadGroup(const detail::YamlReader& rd, const YAML::Node& root, const std::string& name,
               Group& group, ShipFile& out) {
  const YAML::Node node = rd.Require(root, "", name);
  std::vector<std::string> keys;
  group.Visit([&](const char* key, auto&, auto...) { keys.push_back(key); });
  rd.CheckKeys(node, name, keys);
  group.Visit([&](const char* key, double& value, auto... info) {
    Dimension dim = Dimension::kRatio;
    Constraint constraint = Constraint::kNone;
    Unpack(dim, constraint, info...);
    value = rd.Entry(node, name, key, dim, constraint, out.sources);
  });
}

// An optional section: false if absent; if present, all of its keys are required.
template <class Group>
bool ReadOptionalGroup(const detail::YamlReader& rd, const YAML::Node& root,
                       const std::string& name, Group& group, ShipFile& out) {
  if (!root[name]) return false;
  ReadGroup(rd, root, name, group, out);
  return true;
}

// engine: type and rating; the rest of the engine model takes its documented defaults
// (docs/engines.md).
EngineParameters ReadEngine(const detail::YamlReader& rd, const YAML::Node& root, ShipFile& out) {
  const YAML::Node e = root["engine"];
  rd.CheckKeys(e, "engine",
               {"type", "rated_power", "rated_revolutions", "gear_ratio", "shaft_inertia"});
  const YAML::Node type_node = rd.Require(e, "engine", "type");
  const std::string type = rd.String(type_node, "engine.type");
  const std::optional<EngineType> t = ParseEngineType(type);
  if (!t)
    rd.Fail(type_node, "engine.type",
            "unknown engine type '" + type +
                "'; expected slow_speed_diesel, medium_speed_diesel, steam_turbine or electric");
  const double power =
      rd.Entry(e, "engine", "rated_power", Dimension::kPower, Constraint::kPositive, out.sources);
  const double n = rd.Entry(e, "engine", "rated_revolutions", Dimension::kRevolutionRate,
                            Constraint::kPositive, out.sources);
  const double gear = rd.OptionalEntry(e, "engine", "gear_ratio", Dimension::kRatio,
                                       Constraint::kPositive, out.sources)
                          .value_or(1.0);
  EngineParameters p = DefaultEngineParameters(*t, power, n, gear);
  p.inertia_shaft = rd.Entry(e, "engine", "shaft_inertia", Dimension::kMomentOfInertia,
                             Constraint::kPositive, out.sources);
  return p;
}

// speed_effect: {source, points: [[V'_T, force ratio, moment ratio], ...]}, V'_T strictly
// increasing from 0.
ThrusterSpeedEffect ReadSpeedEffect(const detail::YamlReader& rd, const YAML::Node& e,
                                    const std::string& field) {
  rd.CheckKeys(e, field, {"source", "points"});
  ThrusterSpeedEffect out;
  out.source = rd.String(rd.Require(e, field, "source"), field + ".source");
  const std::string pf = field + ".points";
  const YAML::Node points = rd.NonEmptyList(rd.Require(e, field, "points"), pf,
                                            "[V'_T, force_ratio, moment_ratio] points");
  if (points.size() > static_cast<std::size_t>(ThrusterSpeedEffect::kMaxPoints))
    rd.Fail(points, pf,
            "at most " + std::to_string(ThrusterSpeedEffect::kMaxPoints) + " points, got " +
                std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string f = rd.Item(pf, i);
    const YAML::Node p = points[i];
    if (!p.IsSequence() || p.size() != 3)
      rd.Fail(p, f, "expected [V'_T, force_ratio, moment_ratio]");
    const double v = rd.Number(p[0], f, Constraint::kNonNegative);
    if (i == 0 && v != 0) rd.Fail(p[0], f, "the first point must be at V'_T = 0");
    if (i > 0 && !(v > out.speed_ratio[i - 1]))
      rd.Fail(p[0], f, "V'_T must increase strictly from point to point");
    out.speed_ratio[i] = v;
    out.force_ratio[i] = rd.Number(p[1], f);
    out.moment_ratio[i] = rd.Number(p[2], f);
  }
  out.count = static_cast<int>(points.size());
  return out;
}

// lateral_thrusters: a list of bow and stern tunnel thrusters; sources under
// "lateral_thrusters[i].key".
void ReadThrusters(const detail::YamlReader& rd, const YAML::Node& list, ShipFile& out) {
  const std::string field = "lateral_thrusters";
  rd.NonEmptyList(list, field, "thrusters");
  if (list.size() > static_cast<std::size_t>(kMaxThrusters))
    rd.Fail(list, field,
            "at most " + std::to_string(kMaxThrusters) + " thrusters, got " +
                std::to_string(list.size()));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node t = list[i];
    const std::string f = rd.Item(field, i);
    rd.CheckKeys(
        t, f,
        {"name", "x", "z", "diameter", "bollard_thrust", "power", "time_to_full", "speed_effect"});
    LateralThruster th;
    const YAML::Node name = rd.Require(t, f, "name");
    th.name = rd.String(name, f + ".name");
    for (const LateralThruster& other : out.ship.thrusters)
      if (other.name == th.name)
        rd.Fail(name, f + ".name", "a second thruster named '" + th.name + "'");
    th.x = rd.Entry(t, f, "x", Dimension::kLength, Constraint::kNone, out.sources);
    if (t["z"]) {
      th.z = rd.Entry(t, f, "z", Dimension::kLength, Constraint::kNone, out.sources);
    } else {
      out.sources[f + ".z"] = "not given";
    }
    th.diameter =
        rd.Entry(t, f, "diameter", Dimension::kLength, Constraint::kPositive, out.sources);
    if (t["bollard_thrust"] && t["power"])
      rd.Fail(t["power"], f, "give bollard_thrust or power, not both");
    if (t["power"]) {
      const double power =
          rd.Entry(t, f, "power", Dimension::kPower, Constraint::kPositive, out.sources);
      th.bollard_thrust = BollardThrustFromPower(power, th.diameter);
      if (!std::isfinite(th.bollard_thrust))
        rd.Fail(t["power"], f + ".power", "too large: the thrust it gives is not finite");
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g kW", power * 1e-3);
      out.sources[f + ".bollard_thrust"] = std::string("from the power, ") + buf +
                                           " (BollardThrustFromPower), of " +
                                           out.sources[f + ".power"];
    } else if (t["bollard_thrust"]) {
      th.bollard_thrust =
          rd.Entry(t, f, "bollard_thrust", Dimension::kForce, Constraint::kPositive, out.sources);
    } else {
      rd.Fail(t, f, "missing key 'bollard_thrust' (or 'power')");
    }
    th.time_to_full =
        rd.Entry(t, f, "time_to_full", Dimension::kTime, Constraint::kPositive, out.sources);
    th.speed_effect = t["speed_effect"]
                          ? ReadSpeedEffect(rd, t["speed_effect"], f + ".speed_effect")
                          : DefaultThrusterSpeedEffect();
    out.ship.thrusters.push_back(th);
  }
}

// A plain integer in [lo, hi] (counts: masts).
int Integer(const detail::YamlReader& rd, const YAML::Node& n, const std::string& field, int lo,
            int hi) {
  const double v = rd.Number(n, field);
  if (v != std::floor(v) || v < lo || v > hi)
    rd.Fail(n, field,
            "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                ", got " + n.Scalar());
  return static_cast<int>(v);
}

// An angle node of a table from 0 to 180 deg: `v` in the file's unit, `factor` to radians. The
// first must be 0, each above the one before (`previous`, radians), the last pi (180 deg, or
// pi rad to 1e-4: a written 3.1416 is pi); returns radians, the last exactly pi.
double TableAngle(const detail::YamlReader& rd, const YAML::Node& at, const std::string& field,
                  double v, double factor, std::size_t i, std::size_t count, double previous) {
  const double a = v * factor;
  if (i == 0 && v != 0) rd.Fail(at, field, "the first angle must be 0");
  if (i > 0 && !(a > previous))
    rd.Fail(at, field, "the angles must increase strictly from one to the next");
  if (i + 1 == count) {
    if (!(std::abs(a - kPi) <= 1e-4)) rd.Fail(at, field, "the last angle must be 180 deg");
    return kPi;
  }
  if (!(a < kPi)) rd.Fail(at, field, "the angles must lie from 0 to 180 deg");
  return a;
}

// wind.coefficients: {source, angle_unit, points: [[angle, C_X, C_Y, C_N, C_K], ...]}.
void ReadWindTable(const detail::YamlReader& rd, const YAML::Node& t, const std::string& field,
                   WindLoad& w) {
  rd.CheckKeys(t, field, {"source", "angle_unit", "points"});
  w.source = rd.String(rd.Require(t, field, "source"), field + ".source");
  const double factor =
      rd.Unit(rd.Require(t, field, "angle_unit"), field + ".angle_unit", Dimension::kAngle);
  const std::string pf = field + ".points";
  const YAML::Node points =
      rd.NonEmptyList(rd.Require(t, field, "points"), pf, "[angle, C_X, C_Y, C_N, C_K] rows");
  if (points.size() < 2 || points.size() > static_cast<std::size_t>(WindLoad::kMaxAngles))
    rd.Fail(points, pf,
            "expected 2 to " + std::to_string(WindLoad::kMaxAngles) +
                " rows from 0 to 180 deg, got " + std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string f = rd.Item(pf, i);
    const YAML::Node p = points[i];
    if (!p.IsSequence() || p.size() != 5)
      rd.Fail(
          p, f,
          "expected [angle, C_X, C_Y, C_N, C_K]" +
              (p.IsSequence() ? ", got " + std::to_string(p.size()) + " numbers" : std::string()));
    w.angle[i] = TableAngle(rd, p[0], f, rd.Number(p[0], f), factor, i, points.size(),
                            i > 0 ? w.angle[i - 1] : 0);
    w.C_X[i] = rd.Number(p[1], f);
    w.C_Y[i] = rd.Number(p[2], f);
    w.C_N[i] = rd.Number(p[3], f);
    w.C_K[i] = rd.Number(p[4], f);
  }
  w.count = static_cast<int>(points.size());
}

// wind: the above-water areas (sources under "wind.key"), the method that builds the load table
// and/or the table itself.
void ReadWind(const detail::YamlReader& rd, const YAML::Node& w, ShipFile& out) {
  const std::string f = "wind";
  rd.CheckKeys(w, f,
               {"L_oa", "B", "A_F", "A_L", "x_mid", "A_SS", "S_P", "C", "H_mean", "A_OD", "H_BR",
                "H_C", "C_BR", "masts", "method", "coefficients"});
  Ship<double>& s = out.ship;
  WindAreas& a = s.wind_areas;
  using D = Dimension;
  using C = Constraint;
  a.L_oa = rd.Entry(w, f, "L_oa", D::kLength, C::kPositive, out.sources);
  a.B =
      rd.OptionalEntry(w, f, "B", D::kLength, C::kPositive, out.sources).value_or(s.particulars.B);
  a.A_F = rd.Entry(w, f, "A_F", D::kArea, C::kPositive, out.sources);
  a.A_L = rd.Entry(w, f, "A_L", D::kArea, C::kPositive, out.sources);
  const double x_mid =
      rd.OptionalEntry(w, f, "x_mid", D::kLength, C::kNone, out.sources).value_or(0);
  a.A_SS = rd.OptionalEntry(w, f, "A_SS", D::kArea, C::kNonNegative, out.sources).value_or(0);
  a.S_P = rd.OptionalEntry(w, f, "S_P", D::kLength, C::kPositive, out.sources).value_or(0);
  a.C = rd.OptionalEntry(w, f, "C", D::kLength, C::kPositive, out.sources).value_or(0);
  a.H_mean = rd.OptionalEntry(w, f, "H_mean", D::kLength, C::kPositive, out.sources).value_or(0);
  a.A_OD = rd.OptionalEntry(w, f, "A_OD", D::kArea, C::kNonNegative, out.sources).value_or(0);
  a.H_BR = rd.OptionalEntry(w, f, "H_BR", D::kLength, C::kPositive, out.sources).value_or(0);
  a.H_C = rd.OptionalEntry(w, f, "H_C", D::kLength, C::kPositive, out.sources).value_or(0);
  a.C_BR = rd.OptionalEntry(w, f, "C_BR", D::kLength, C::kNone, out.sources);
  if (const YAML::Node m = w["masts"]) a.M = Integer(rd, m, f + ".masts", 0, 100);
  if (a.A_SS > a.A_L) rd.Fail(w["A_SS"], f + ".A_SS", "the superstructure's area exceeds A_L");
  if (a.A_OD > a.A_L) rd.Fail(w["A_OD"], f + ".A_OD", "the area on deck exceeds A_L");
  if (a.C > a.L_oa) rd.Fail(w["C"], f + ".C", "the centroid lies beyond L_oa from the bow");
  if (const YAML::Node m = w["method"]) {
    const std::string method = rd.String(m, f + ".method");
    const std::string blendermann = "blendermann:";
    if (method != "isherwood" && method != "fujiwara" &&
        !(method.compare(0, blendermann.size(), blendermann) == 0 &&
          method.size() > blendermann.size()))
      rd.Fail(m, f + ".method",
              "unknown wind method '" + method +
                  "'; expected isherwood, blendermann:<ship type> or fujiwara");
    s.wind_method = method;
  }
  WindLoad& load = s.wind;
  load.A_F = a.A_F;
  load.A_L = a.A_L;
  load.L_oa = a.L_oa;
  load.x_mid = x_mid;
  if (const YAML::Node t = w["coefficients"]) ReadWindTable(rd, t, f + ".coefficients", load);
  if (s.wind_method.empty() && load.count == 0)
    rd.Fail(w, f,
            "give the method that builds the wind coefficients (method: isherwood, "
            "blendermann:<ship type> or fujiwara) or their table (coefficients)");
}

// One coefficient table of wave_drift: `rows` rows of `columns` finite numbers.
std::vector<double> ReadDriftMatrix(const detail::YamlReader& rd, const YAML::Node& n,
                                    const std::string& field, std::size_t rows,
                                    std::size_t columns) {
  rd.NonEmptyList(n, field, "rows (one per wavelength ratio)");
  if (n.size() != rows)
    rd.Fail(n, field,
            "expected " + std::to_string(rows) + " rows (one per wavelength ratio), got " +
                std::to_string(n.size()));
  std::vector<double> out;
  out.reserve(rows * columns);
  for (std::size_t i = 0; i < rows; ++i) {
    const std::string rf = rd.Item(field, i);
    const YAML::Node row = rd.NonEmptyList(n[i], rf, "coefficients (one per angle)");
    if (row.size() != columns)
      rd.Fail(row, rf,
              "expected " + std::to_string(columns) + " values (one per angle), got " +
                  std::to_string(row.size()));
    for (std::size_t j = 0; j < columns; ++j) out.push_back(rd.Number(row[j], rd.Item(rf, j)));
  }
  return out;
}

// wave_drift: the mean drift coefficients over wave length and encounter angle at one speed.
void ReadWaveDrift(const detail::YamlReader& rd, const YAML::Node& w, ShipFile& out) {
  const std::string f = "wave_drift";
  rd.CheckKeys(w, f, {"source", "speed", "wavelength_ratios", "angles", "C_X", "C_Y", "C_N"});
  WaveDriftTable& t = out.ship.wave_drift;
  t.source = rd.String(rd.Require(w, f, "source"), f + ".source");
  t.speed = rd.Quantity(w, f, "speed", Dimension::kSpeed, Constraint::kNonNegative);
  const std::string lf = f + ".wavelength_ratios";
  const YAML::Node ratios =
      rd.NonEmptyList(rd.Require(w, f, "wavelength_ratios"), lf, "wavelength ratios");
  if (ratios.size() < 2)
    rd.Fail(ratios, lf, "expected at least 2 wavelength ratios (lambda / L_pp)");
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    const std::string rf = rd.Item(lf, i);
    const double r = rd.Number(ratios[i], rf, Constraint::kPositive);
    if (i > 0 && !(r > t.wavelength_ratio.back()))
      rd.Fail(ratios[i], rf, "the wavelength ratios must increase strictly from one to the next");
    t.wavelength_ratio.push_back(r);
  }
  const std::string af = f + ".angles";
  const YAML::Node angles = rd.Require(w, f, "angles");
  rd.CheckKeys(angles, af, {"unit", "values"});
  const double factor = rd.Unit(rd.Require(angles, af, "unit"), af + ".unit", Dimension::kAngle);
  const std::string vf = af + ".values";
  const YAML::Node values = rd.NonEmptyList(rd.Require(angles, af, "values"), vf, "angles");
  if (values.size() < 2) rd.Fail(values, vf, "expected at least 2 angles, from 0 to 180 deg");
  for (std::size_t j = 0; j < values.size(); ++j) {
    const std::string jf = rd.Item(vf, j);
    t.angle.push_back(TableAngle(rd, values[j], jf, rd.Number(values[j], jf), factor, j,
                                 values.size(), j > 0 ? t.angle.back() : 0));
  }
  const std::size_t rows = t.wavelength_ratio.size(), columns = t.angle.size();
  t.C_X = ReadDriftMatrix(rd, rd.Require(w, f, "C_X"), f + ".C_X", rows, columns);
  t.C_Y = ReadDriftMatrix(rd, rd.Require(w, f, "C_Y"), f + ".C_Y", rows, columns);
  t.C_N = ReadDriftMatrix(rd, rd.Require(w, f, "C_N"), f + ".C_N", rows, columns);
}

// uncertainty: the standard errors of some of this ship's coefficients and their correlation,
// with a source (docs/ship_file.md).
CoefficientUncertainty ReadUncertainty(const detail::YamlReader& rd, const YAML::Node& u,
                                       const Ship<double>& ship) {
  const std::string f = "uncertainty";
  rd.CheckKeys(u, f, {"source", "names", "std_errors", "correlation"});
  CoefficientUncertainty out;
  out.source = rd.String(rd.Require(u, f, "source"), f + ".source");
  const std::vector<std::string> known = CoefficientKeys(ship);
  const std::string nf = f + ".names";
  const YAML::Node names = rd.NonEmptyList(rd.Require(u, f, "names"), nf, "coefficient names");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = rd.Item(nf, i);
    const std::string name = rd.String(names[i], field);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string hint;
      std::size_t best = 3;
      for (const std::string& k : known) {
        const std::size_t d = detail::EditDistance(name, k);
        if (d < best) {
          best = d;
          hint = k;
        }
      }
      rd.Fail(names[i], field,
              "unknown coefficient '" + name + "'" +
                  (!hint.empty() ? "; did you mean '" + hint + "'?"
                                 : "; expected a non-dimensional coefficient of this ship as "
                                   "group.name (hull.Y_v, interaction.gamma_R_pos, ...)"));
    }
    if (std::find(out.names.begin(), out.names.end(), name) != out.names.end())
      rd.Fail(names[i], field, "coefficient '" + name + "' named twice");
    out.names.push_back(name);
  }
  const std::size_t n = out.names.size();
  const std::string count = std::to_string(n);
  const std::string sf = f + ".std_errors";
  const YAML::Node std_errors =
      rd.NonEmptyList(rd.Require(u, f, "std_errors"), sf, "standard errors");
  if (std_errors.size() != n)
    rd.Fail(std_errors, sf,
            "expected " + count + " standard errors (one per name), got " +
                std::to_string(std_errors.size()));
  for (std::size_t i = 0; i < n; ++i)
    out.std_errors.push_back(rd.Number(std_errors[i], rd.Item(sf, i), Constraint::kNonNegative));
  const std::string cf = f + ".correlation";
  const YAML::Node rows =
      rd.NonEmptyList(rd.Require(u, f, "correlation"), cf, "rows (one per name)");
  if (rows.size() != n)
    rd.Fail(rows, cf,
            "expected " + count + " rows (one per name), got " + std::to_string(rows.size()) +
                ": the matrix must be square, " + count + " x " + count);
  out.correlation.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const std::string rf = rd.Item(cf, i);
    const YAML::Node row = rd.NonEmptyList(rows[i], rf, "correlations (one per name)");
    if (row.size() != n)
      rd.Fail(row, rf,
              "expected " + count + " values (one per name), got " + std::to_string(row.size()) +
                  ": the matrix must be square, " + count + " x " + count);
    for (std::size_t j = 0; j < n; ++j) {
      const std::string item = rd.Item(rf, j);
      const double c = rd.Number(row[j], item);
      std::ostringstream got;
      got << c;
      if (i == j && c != 1) rd.Fail(row[j], item, "the diagonal must be 1, got " + got.str());
      if (!(std::abs(c) <= 1))
        rd.Fail(row[j], item, "expected a correlation in [-1, 1], got " + got.str());
      if (j < i &&
          c != out.correlation(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i))) {
        std::ostringstream other;
        other << out.correlation(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
        rd.Fail(row[j], item,
                "the matrix is not symmetric: " + got.str() + " here but " + other.str() + " at " +
                    rd.Item(rd.Item(cf, j), i));
      }
      out.correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = c;
    }
  }
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(out.correlation, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .minCoeff();
  if (smallest < -1e-9) {
    std::ostringstream got;
    got << smallest;
    rd.Fail(rows, cf,
            "the matrix is not positive semi-definite (smallest eigenvalue " + got.str() +
                "): no set of coefficients has these correlations");
  }
  return out;
}

}  // namespace

ShipFile ParseShipFile(const std::string& text, const std::string& path) {
  const detail::YamlReader rd(path);
  const YAML::Node root = rd.LoadRoot(text);
  rd.CheckKeys(root, "",
               {"format",
                "name",
                "description",
                "references",
                "particulars",
                "hull",
                "inertia",
                "propeller",
                "rudder",
                "interaction",
                "service",
                "hull_model",
                "low_speed_hull",
                "propeller_torque",
                "propeller_lateral",
                "propeller_pitch",
                "engine",
                "roll",
                "roll_particulars",
                "arrangement",
                "telegraph",
                "lateral_thrusters",
                "wind",
                "wave_drift",
                "uncertainty"});
  ShipFile out;
  out.path = path;
  rd.CheckFormat(root, kFormat);
  out.name = rd.String(rd.Require(root, "", "name"), "name");
  if (root["description"]) out.description = rd.String(root["description"], "description");
  out.references = rd.References(root);

  Ship<double>& s = out.ship;
  ReadGroup(rd, root, "particulars", s.particulars, out);
  ReadGroup(rd, root, "hull", s.hull, out);
  ReadGroup(rd, root, "inertia", s.inertia, out);
  ReadGroup(rd, root, "propeller", s.propeller, out);
  ReadGroup(rd, root, "rudder", s.rudder, out);
  ReadGroup(rd, root, "interaction", s.interaction, out);
  s.low_speed_given = ReadOptionalGroup(rd, root, "low_speed_hull", s.low_speed, out);
  if (const YAML::Node hm = root["hull_model"]) {
    const std::string name = rd.String(hm, "hull_model");
    const std::optional<HullModel> m = ParseHullModel(name);
    if (!m)
      rd.Fail(hm, "hull_model",
              "unknown hull model '" + name + "'; expected all_speeds, standard or cross_flow");
    if (*m == HullModel::kCrossFlow && !s.low_speed_given)
      rd.Fail(hm, "hull_model", "cross_flow needs a low_speed_hull section with its coefficients");
    s.hull_model = *m;
  }
  s.torque_given = ReadOptionalGroup(rd, root, "propeller_torque", s.propeller_torque, out);
  s.lateral_given = ReadOptionalGroup(rd, root, "propeller_lateral", s.propeller_lateral, out);
  // Only Ueno's terms (n > 0 going astern, A_6..A_8, B_6..B_8) scale with the pitch; a section
  // holding the ahead walk alone (Y_T, N_T, e.g. fitted to trials) needs none.
  const PropellerLateralCoefficients<double>& lat = s.propeller_lateral;
  const bool pitch_terms =
      lat.A_6 != 0 || lat.A_7 != 0 || lat.A_8 != 0 || lat.B_6 != 0 || lat.B_7 != 0 || lat.B_8 != 0;
  if (s.lateral_given && pitch_terms && !root["propeller_pitch"])
    rd.Fail(root["propeller_lateral"], "propeller_lateral",
            "the lateral force going astern (A_6..A_8, B_6..B_8) scales with the pitch: add a "
            "propeller_pitch section (P_D)");
  if (const YAML::Node pitch = root["propeller_pitch"]) {
    rd.CheckKeys(pitch, "propeller_pitch", {"P_D"});
    s.P_D = rd.Entry(pitch, "propeller_pitch", "P_D", Dimension::kRatio, Constraint::kPositive,
                     out.sources);
  }
  if (const YAML::Node a = root["arrangement"]) {
    rd.CheckKeys(a, "arrangement", {"propellers", "rudders", "y_P", "y_R"});
    const auto count = [&](const char* key) {
      const YAML::Node n = rd.Require(a, "arrangement", key);
      const double v = rd.Number(n, std::string("arrangement.") + key);
      if (v != 1 && v != 2) rd.Fail(n, std::string("arrangement.") + key, "expected 1 or 2");
      return static_cast<int>(v);
    };
    Arrangement& arr = s.arrangement;
    arr.propellers = count("propellers");
    arr.rudders = count("rudders");
    if (arr.rudders == 2 && arr.propellers == 1)
      rd.Fail(a, "arrangement", "twin rudders behind a single propeller are not modelled");
    if (arr.propellers == 2)
      arr.y_P =
          rd.Entry(a, "arrangement", "y_P", Dimension::kLength, Constraint::kPositive, out.sources);
    if (arr.rudders == 2)
      arr.y_R =
          rd.Entry(a, "arrangement", "y_R", Dimension::kLength, Constraint::kPositive, out.sources);
    for (const char* key : {"y_P", "y_R"})
      if (a[key] && (std::string(key) == "y_P" ? arr.propellers : arr.rudders) == 1)
        rd.Fail(a[key], std::string("arrangement.") + key,
                "a single device is on the centre line; remove this key");
    if (arr.y_P > 0.5 * s.particulars.B || arr.y_R > 0.5 * s.particulars.B)
      rd.Fail(a, "arrangement", "a device lies outside the half-breadth B/2");
  }
  // telegraph: every order's revolutions as a fraction of the rated (ahead > 0, astern < 0).
  if (const YAML::Node tg = root["telegraph"]) {
    std::vector<std::string> keys;
    s.telegraph.Visit([&](const char* key, double&, bool) { keys.push_back(key); });
    rd.CheckKeys(tg, "telegraph", keys);
    s.telegraph.Visit([&](const char* key, double& v, bool ahead) {
      v = rd.Entry(tg, "telegraph", key, Dimension::kRatio,
                   ahead ? Constraint::kPositive : Constraint::kNegative, out.sources);
    });
  }
  if (const YAML::Node lt = root["lateral_thrusters"]) ReadThrusters(rd, lt, out);
  if (const YAML::Node w = root["wind"]) ReadWind(rd, w, out);
  if (const YAML::Node w = root["wave_drift"]) ReadWaveDrift(rd, w, out);
  // Roll: both sections or neither.
  const bool roll = ReadOptionalGroup(rd, root, "roll", s.roll, out);
  const bool roll_particulars =
      ReadOptionalGroup(rd, root, "roll_particulars", s.roll_particulars, out);
  if (roll != roll_particulars)
    rd.Fail(root[roll ? "roll" : "roll_particulars"], roll ? "roll" : "roll_particulars",
            "the roll model needs both sections, roll (coefficients) and roll_particulars (GM, "
            "z_G, k_xx)");
  s.roll_given = roll;
  if (root["engine"]) {
    if (!s.torque_given)
      rd.Fail(root["engine"], "engine",
              "an engine needs the propeller's torque: add a propeller_torque section (q_0, q_1, "
              "q_2 of K_Q)");
    s.engine = ReadEngine(rd, root, out);
  }
  // After every coefficient group: the names are those of this ship.
  if (const YAML::Node u = root["uncertainty"]) out.uncertainty = ReadUncertainty(rd, u, s);

  const YAML::Node service = rd.Require(root, "", "service");
  rd.CheckKeys(service, "service",
               {"approach_speed", "propeller_revolutions", "loading_condition"});
  out.approach_speed = rd.Entry(service, "service", "approach_speed", Dimension::kSpeed,
                                Constraint::kPositive, out.sources);
  if (service["propeller_revolutions"])
    out.propeller_revolutions =
        rd.Entry(service, "service", "propeller_revolutions", Dimension::kRevolutionRate,
                 Constraint::kPositive, out.sources);
  // The loading condition the coefficients belong to (text with its source), which the IMO
  // criteria ask for: "full load, even keel", "ballast, trimmed 2 m by the stern", ...
  if (const YAML::Node lc = service["loading_condition"]) {
    rd.CheckKeys(lc, "service.loading_condition", {"value", "source"});
    out.loading_condition = rd.String(rd.Require(lc, "service.loading_condition", "value"),
                                      "service.loading_condition");
    out.sources["service.loading_condition"] = rd.String(
        rd.Require(lc, "service.loading_condition", "source"), "service.loading_condition.source");
  }

  // Cross-field checks that a single value cannot make.
  const Particulars& p = s.particulars;
  if (p.D_P > p.H_R * 1.5)
    rd.Fail(root["particulars"]["D_P"], "particulars.D_P",
            "propeller diameter is more than 1.5 times the rudder span H_R; check both");
  return out;
}

ShipFile LoadShipFile(const std::string& path) {
  return ParseShipFile(detail::ReadWholeFile(path, "ship file"), path);
}

CoefficientCovariance UncertaintyCovariance(const ShipFile& file,
                                            const std::vector<std::string>& names,
                                            double relative_std) {
  if (!(relative_std >= 0) || !std::isfinite(relative_std))
    throw std::invalid_argument("the relative standard deviation must be finite and >= 0");
  const CoefficientUncertainty none;
  const CoefficientUncertainty& section = file.uncertainty ? *file.uncertainty : none;
  const std::vector<std::string>& wanted = names.empty() ? section.names : names;
  const std::size_t n = wanted.size();
  // Position of each wanted name in the section (-1: not there, the value's fraction).
  std::vector<int> at(n, -1);
  std::vector<double> s(n, 0);
  CoefficientCovariance out;
  out.names = wanted;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < i; ++k)
      if (wanted[k] == wanted[i])
        throw std::invalid_argument("coefficient '" + wanted[i] + "' given twice");
    const double value = CoefficientValue(file.ship, wanted[i]);  // throws for an unknown name
    for (std::size_t k = 0; k < section.names.size(); ++k)
      if (section.names[k] == wanted[i]) at[i] = static_cast<int>(k);
    if (at[i] >= 0) {
      s[i] = section.std_errors[static_cast<std::size_t>(at[i])];
    } else {
      s[i] = relative_std * std::abs(value);
      out.assumed.push_back(wanted[i]);
    }
  }
  const Eigen::Index N = static_cast<Eigen::Index>(n);
  out.covariance = Eigen::MatrixXd::Zero(N, N);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      double rho = i == j ? 1 : 0;
      if (i != j && at[i] >= 0 && at[j] >= 0) rho = section.correlation(at[i], at[j]);
      out.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          s[i] * s[j] * rho;
    }
  return out;
}

void FroudeScale(ShipFile& file, double lambda) {
  if (!(lambda > 0)) throw std::invalid_argument("scale ratio must be positive");
  Particulars& p = file.ship.particulars;
  const double root = std::sqrt(lambda);
  p.L_pp /= lambda;
  p.B /= lambda;
  p.d /= lambda;
  p.displacement /= lambda * lambda * lambda;
  p.x_G /= lambda;
  p.D_P /= lambda;
  p.A_R /= lambda * lambda;
  p.H_R /= lambda;
  p.rudder_rate *= root;  // Froude time scales with sqrt(lambda)
  file.approach_speed /= root;
  if (file.propeller_revolutions) *file.propeller_revolutions *= root;
  Ship<double>& s = file.ship;
  s.arrangement.y_P /= lambda;
  s.arrangement.y_R /= lambda;
  s.roll_particulars.GM /= lambda;
  s.roll_particulars.z_G /= lambda;
  for (int i = 0; i < s.roll_particulars.gz.count; ++i) s.roll_particulars.gz.gz[i] /= lambda;
  if (s.engine) {
    // Froude: power as lambda^3.5, revolutions as 1/sqrt(lambda), polar inertia as lambda^5.
    EngineParameters& e = *s.engine;
    e.rated_power /= std::pow(lambda, 3.5);
    e.rated_n *= root;
    e.inertia_engine /= std::pow(lambda, 5);
    e.inertia_shaft /= std::pow(lambda, 5);
    e.inertia_entrained /= std::pow(lambda, 5);
  }
  for (LateralThruster& t : s.thrusters) {
    // Force as lambda^3; the speed effect's V'_T is a Froude number of the jet and is kept.
    t.x /= lambda;
    t.z /= lambda;
    t.diameter /= lambda;
    t.bollard_thrust /= lambda * lambda * lambda;
    t.time_to_full /= root;
  }
  // Wind: areas as lambda^2, lengths as lambda; the coefficients are kept.
  WindAreas& a = s.wind_areas;
  const double area = lambda * lambda;
  for (double* length : {&a.L_oa, &a.B, &a.S_P, &a.C, &a.H_mean, &a.H_BR, &a.H_C})
    *length /= lambda;
  for (double* ar : {&a.A_F, &a.A_L, &a.A_SS, &a.A_OD}) *ar /= area;
  if (a.C_BR) *a.C_BR /= lambda;
  s.wind.A_F /= area;
  s.wind.A_L /= area;
  s.wind.L_oa /= lambda;
  s.wind.x_mid /= lambda;
  // Wave drift: the coefficients and lambda / L_pp are non-dimensional; the speed is Froude's.
  s.wave_drift.speed /= root;
  // The uncertainty section names only non-dimensional coefficients: kept, as they are.
  file.scale *= lambda;
}

}  // namespace mmgkit
