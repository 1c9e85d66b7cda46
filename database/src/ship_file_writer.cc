#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mmgkit/database/ship_file.h"
#include "mmgkit/database/units.h"
#include "mmgkit/simulate/model.h"
#include "mmgkit/simulate/thruster_force.h"

namespace mmgkit {
namespace {

// A YAML double-quoted string. Control characters are escaped: a raw line break would be folded
// into a space when the file is read back.
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The shortest of 10 to 17 significant digits that reads back to `v` exactly, so that a value
// just inside a bound (t_P = 0.99999999999) is not rounded onto it.
std::string Number(double v) {
  char buf[32];
  for (int digits = 10; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// The unit a dimension is written in, and the factor from SI to it.
std::pair<const char*, double> OutputUnit(Dimension dim) {
  switch (dim) {
    case Dimension::kLength:
      return {"m", 1};
    case Dimension::kArea:
      return {"m2", 1};
    case Dimension::kVolume:
      return {"m3", 1};
    case Dimension::kDensity:
      return {"kg/m3", 1};
    case Dimension::kSpeed:
      return {"kn", 3600 / 1852.0};
    case Dimension::kAngle:
      return {"deg", 180 / kPi};
    case Dimension::kAngularRate:
      return {"deg/s", 180 / kPi};
    case Dimension::kRevolutionRate:
      return {"rpm", 60};
    case Dimension::kPower:
      return {"kW", 1e-3};
    case Dimension::kMomentOfInertia:
      return {"kg m2", 1};
    case Dimension::kForce:
      return {"kN", 1e-3};
    case Dimension::kTime:
      return {"s", 1};
    default:
      return {"", 1};
  }
}

const char* SiUnit(Dimension dim) {
  switch (dim) {
    case Dimension::kSpeed:
      return "m/s";
    case Dimension::kAngle:
      return "rad";
    case Dimension::kAngularRate:
      return "rad/s";
    case Dimension::kRevolutionRate:
      return "1/s";
    default:
      return OutputUnit(dim).first;
  }
}

std::string Source(const ShipFile& f, const std::string& key) {
  const auto it = f.sources.find(key);
  return it != f.sources.end() ? it->second : "unknown";
}

void Entry(std::ostream& out, const ShipFile& f, const std::string& group, const char* name,
           double value, Dimension dim, const char* indent = "  ") {
  auto [unit, factor] = OutputUnit(dim);
  // A value near the largest double overflows in kn or deg: write it in SI units.
  if (!std::isfinite(value * factor)) {
    unit = SiUnit(dim);
    factor = 1;
  }
  out << indent << name << ": {value: " << Number(value * factor);
  if (*unit) out << ", unit: " << unit;
  out << ", source: " << Quote(Source(f, group + "." + name)) << "}\n";
}

bool SameSpeedEffect(const ThrusterSpeedEffect& a, const ThrusterSpeedEffect& b) {
  if (a.count != b.count || a.source != b.source) return false;
  for (int i = 0; i < a.count; ++i)
    if (a.speed_ratio[i] != b.speed_ratio[i] || a.force_ratio[i] != b.force_ratio[i] ||
        a.moment_ratio[i] != b.moment_ratio[i])
      return false;
  return true;
}

// lateral_thrusters: bollard_thrust is written (also when the file gave the power); the speed
// effect only when it is not the default.
void WriteThrusters(std::ostream& out, const ShipFile& f) {
  if (f.ship.thrusters.empty()) return;
  out << "\nlateral_thrusters:\n";
  const ThrusterSpeedEffect standard = DefaultThrusterSpeedEffect();
  for (std::size_t i = 0; i < f.ship.thrusters.size(); ++i) {
    const LateralThruster& t = f.ship.thrusters[i];
    const std::string g = "lateral_thrusters[" + std::to_string(i) + "]";
    out << "  - name: " << Quote(t.name) << "\n";
    Entry(out, f, g, "x", t.x, Dimension::kLength, "    ");
    Entry(out, f, g, "z", t.z, Dimension::kLength, "    ");
    Entry(out, f, g, "diameter", t.diameter, Dimension::kLength, "    ");
    Entry(out, f, g, "bollard_thrust", t.bollard_thrust, Dimension::kForce, "    ");
    Entry(out, f, g, "time_to_full", t.time_to_full, Dimension::kTime, "    ");
    const ThrusterSpeedEffect& e = t.speed_effect;
    if (e.count == 0 || SameSpeedEffect(e, standard)) continue;
    out << "    speed_effect:\n      source: " << Quote(e.source) << "\n      points: [";
    for (int k = 0; k < e.count; ++k)
      out << (k ? ", [" : "[") << Number(e.speed_ratio[k]) << ", " << Number(e.force_ratio[k])
          << ", " << Number(e.moment_ratio[k]) << "]";
    out << "]\n";
  }
}

// The angles of a 0..180 deg table in degrees when each reads back exactly (the last is read as
// pi whatever its rounding), else in radians.
template <class Angles>
bool AnglesInDegrees(const Angles& angle, std::size_t count) {
  for (std::size_t i = 0; i + 1 < count; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", angle[i] * (180 / kPi));
    if (std::strtod(buf, nullptr) * (kPi / 180) != angle[i]) return false;
  }
  return true;
}

std::string Angle(double a, bool degrees, bool last) {
  if (last) return degrees ? "180" : Number(kPi);
  if (!degrees) return Number(a);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", a * (180 / kPi));
  return buf;
}

std::string TextOr(const std::string& s, const char* otherwise) {
  return s.empty() ? otherwise : s;
}

// wind: the areas (optional ones when given), the method and the table when there is one.
void WriteWind(std::ostream& out, const ShipFile& f) {
  const Ship<double>& s = f.ship;
  const WindAreas& a = s.wind_areas;
  const WindLoad& w = s.wind;
  if (s.wind_method.empty() && w.count == 0 && a.L_oa == 0) return;
  out << "\nwind:\n";
  const auto given = [&](const char* key, double v) {
    return v != 0 || f.sources.count(std::string("wind.") + key);
  };
  Entry(out, f, "wind", "L_oa", a.L_oa > 0 ? a.L_oa : w.L_oa, Dimension::kLength);
  if (f.sources.count("wind.B") || (a.B != 0 && a.B != s.particulars.B))
    Entry(out, f, "wind", "B", a.B, Dimension::kLength);
  Entry(out, f, "wind", "A_F", a.A_F > 0 ? a.A_F : w.A_F, Dimension::kArea);
  Entry(out, f, "wind", "A_L", a.A_L > 0 ? a.A_L : w.A_L, Dimension::kArea);
  if (given("x_mid", w.x_mid)) Entry(out, f, "wind", "x_mid", w.x_mid, Dimension::kLength);
  const struct {
    const char* key;
    double value;
    Dimension dim;
  } optional[] = {{"A_SS", a.A_SS, Dimension::kArea}, {"S_P", a.S_P, Dimension::kLength},
                  {"C", a.C, Dimension::kLength},     {"H_mean", a.H_mean, Dimension::kLength},
                  {"A_OD", a.A_OD, Dimension::kArea}, {"H_BR", a.H_BR, Dimension::kLength},
                  {"H_C", a.H_C, Dimension::kLength}};
  for (const auto& o : optional)
    if (given(o.key, o.value)) Entry(out, f, "wind", o.key, o.value, o.dim);
  if (a.C_BR) Entry(out, f, "wind", "C_BR", *a.C_BR, Dimension::kLength);
  if (a.M > 0) out << "  masts: " << a.M << "\n";
  if (!s.wind_method.empty()) out << "  method: " << Quote(s.wind_method) << "\n";
  if (w.count == 0) return;
  const std::size_t n = static_cast<std::size_t>(w.count);
  const bool degrees = AnglesInDegrees(w.angle, n);
  out << "  coefficients:\n    source: " << Quote(TextOr(w.source, "unknown"))
      << "\n    angle_unit: " << (degrees ? "deg" : "rad") << "\n    points:\n";
  for (std::size_t i = 0; i < n; ++i)
    out << "      - [" << Angle(w.angle[i], degrees, i + 1 == n) << ", " << Number(w.C_X[i]) << ", "
        << Number(w.C_Y[i]) << ", " << Number(w.C_N[i]) << ", " << Number(w.C_K[i]) << "]\n";
}

void WriteDriftMatrix(std::ostream& out, const char* name, const std::vector<double>& c,
                      std::size_t rows, std::size_t columns) {
  out << "  " << name << ":\n";
  for (std::size_t i = 0; i < rows; ++i) {
    out << "    - [";
    for (std::size_t j = 0; j < columns; ++j) out << (j ? ", " : "") << Number(c[i * columns + j]);
    out << "]\n";
  }
}

void WriteWaveDrift(std::ostream& out, const ShipFile& f) {
  const WaveDriftTable& t = f.ship.wave_drift;
  if (t.empty()) return;
  auto [unit, factor] = OutputUnit(Dimension::kSpeed);
  if (!std::isfinite(t.speed * factor)) {  // as Entry: too large in knots
    unit = SiUnit(Dimension::kSpeed);
    factor = 1;
  }
  out << "\nwave_drift:\n  source: " << Quote(TextOr(t.source, "unknown"))
      << "\n  speed: {value: " << Number(t.speed * factor) << ", unit: " << unit
      << "}\n  wavelength_ratios: [";
  for (std::size_t i = 0; i < t.wavelength_ratio.size(); ++i)
    out << (i ? ", " : "") << Number(t.wavelength_ratio[i]);
  const std::size_t n = t.angle.size();
  const bool degrees = AnglesInDegrees(t.angle, n);
  out << "]\n  angles: {unit: " << (degrees ? "deg" : "rad") << ", values: [";
  for (std::size_t j = 0; j < n; ++j)
    out << (j ? ", " : "") << Angle(t.angle[j], degrees, j + 1 == n);
  out << "]}\n";
  WriteDriftMatrix(out, "C_X", t.C_X, t.wavelength_ratio.size(), n);
  WriteDriftMatrix(out, "C_Y", t.C_Y, t.wavelength_ratio.size(), n);
  WriteDriftMatrix(out, "C_N", t.C_N, t.wavelength_ratio.size(), n);
}

// uncertainty: names, standard errors and the correlation, each number exact.
void WriteUncertainty(std::ostream& out, const ShipFile& f) {
  if (!f.uncertainty) return;
  const CoefficientUncertainty& u = *f.uncertainty;
  out << "\nuncertainty:\n  source: " << Quote(TextOr(u.source, "unknown")) << "\n  names: [";
  for (std::size_t i = 0; i < u.names.size(); ++i) out << (i ? ", " : "") << Quote(u.names[i]);
  out << "]\n  std_errors: [";
  for (std::size_t i = 0; i < u.std_errors.size(); ++i)
    out << (i ? ", " : "") << Number(u.std_errors[i]);
  out << "]\n  correlation:\n";
  for (Eigen::Index i = 0; i < u.correlation.rows(); ++i) {
    out << "    - [";
    for (Eigen::Index j = 0; j < u.correlation.cols(); ++j)
      out << (j ? ", " : "") << Number(u.correlation(i, j));
    out << "]\n";
  }
}

}  // namespace

void WriteShipFile(std::ostream& out, const ShipFile& f) {
  out << "# Written by mmgkit. Every value names its source.\n"
      << "format: mmgkit-ship/1\nname: " << Quote(f.name) << "\n";
  if (!f.description.empty()) out << "description: " << Quote(f.description) << "\n";
  if (!f.references.empty()) {
    out << "references:\n";
    for (const auto& [key, text] : f.references)
      out << "  " << Quote(key) << ": " << Quote(text) << "\n";
  }
  Ship<double> s = f.ship;  // Visit needs a mutable object
  out << "\nparticulars:\n";
  s.particulars.Visit([&](const char* name, double& v, Dimension dim, Constraint) {
    Entry(out, f, "particulars", name, v, dim);
  });
  if (s.arrangement.propellers != 1 || s.arrangement.rudders != 1) {
    out << "\narrangement:\n  propellers: " << s.arrangement.propellers
        << "\n  rudders: " << s.arrangement.rudders << "\n";
    if (s.arrangement.propellers == 2)
      Entry(out, f, "arrangement", "y_P", s.arrangement.y_P, Dimension::kLength);
    if (s.arrangement.rudders == 2)
      Entry(out, f, "arrangement", "y_R", s.arrangement.y_R, Dimension::kLength);
  }
  if (f.sources.count("telegraph.full_ahead")) {
    out << "\ntelegraph:\n";
    s.telegraph.Visit([&](const char* name, double& v, bool) {
      Entry(out, f, "telegraph", name, v, Dimension::kRatio);
    });
  }
  WriteThrusters(out, f);
  WriteWind(out, f);
  WriteWaveDrift(out, f);
  if (s.roll_given) {
    out << "\nroll_particulars:\n";
    s.roll_particulars.Visit([&](const char* name, double& v, Dimension dim, Constraint) {
      Entry(out, f, "roll_particulars", name, v, dim);
    });
  }
  std::string group;
  s.VisitCoefficients([&](const char* g, const char* name, double& v, Constraint) {
    if (group != g) {
      group = g;
      out << "\n" << group << ":\n";
    }
    Entry(out, f, group, name, v, Dimension::kRatio);
  });
  if (s.hull_model != HullModel::kAllSpeeds)
    out << "\nhull_model: " << HullModelName(s.hull_model) << "\n";
  if (s.P_D > 0) {
    out << "\npropeller_pitch:\n";
    Entry(out, f, "propeller_pitch", "P_D", s.P_D, Dimension::kRatio);
  }
  if (s.engine) {
    const EngineParameters& e = *s.engine;
    out << "\nengine:\n  type: " << EngineTypeName(e.type) << "\n";
    Entry(out, f, "engine", "rated_power", e.rated_power, Dimension::kPower);
    Entry(out, f, "engine", "rated_revolutions", e.rated_n, Dimension::kRevolutionRate);
    Entry(out, f, "engine", "gear_ratio", e.gear_ratio, Dimension::kRatio);
    Entry(out, f, "engine", "shaft_inertia", ShaftPolarInertia(e), Dimension::kMomentOfInertia);
  }
  out << "\nservice:\n";
  Entry(out, f, "service", "approach_speed", f.approach_speed, Dimension::kSpeed);
  if (f.propeller_revolutions)
    Entry(out, f, "service", "propeller_revolutions", *f.propeller_revolutions,
          Dimension::kRevolutionRate);
  if (!f.loading_condition.empty()) {
    const auto it = f.sources.find("service.loading_condition");
    out << "  loading_condition: {value: " << Quote(f.loading_condition)
        << ", source: " << Quote(it == f.sources.end() ? "not recorded" : it->second) << "}\n";
  }
  WriteUncertainty(out, f);
}

}  // namespace mmgkit
