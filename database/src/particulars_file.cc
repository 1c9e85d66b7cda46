#include "mmgkit/database/particulars_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mmgkit/simulate/ship.h"
#include "yaml_reader.h"

namespace mmgkit {
namespace {

constexpr const char* kFormat = "mmgkit-particulars/1";
using D = Dimension;
using C = Constraint;

class Parser {
 public:
  Parser(const detail::YamlReader& rd, ParticularsFile& out) : rd_(rd), out_(out) {}

  double Get(const YAML::Node& g, const char* group, const char* key, D dim, C c) {
    return rd_.Entry(g, group, key, dim, c, out_.sources);
  }
  std::optional<double> Opt(const YAML::Node& g, const char* group, const char* key, D dim, C c) {
    return rd_.OptionalEntry(g, group, key, dim, c, out_.sources);
  }
  std::optional<int> OptInt(const YAML::Node& g, const char* group, const char* key) {
    const std::optional<double> v = Opt(g, group, key, D::kRatio, C::kPositive);
    if (!v) return std::nullopt;
    // Range first: casting a double outside int's range is undefined behaviour.
    if (!(*v <= 100) || *v != std::floor(*v))
      rd_.Fail(g[key]["value"], std::string(group) + "." + key,
               "expected a whole number from 1 to 100");
    return static_cast<int>(*v);
  }
  std::string Text(const YAML::Node& g, const char* group, const char* key) {
    return g[key] ? rd_.String(g[key], std::string(group) + "." + key) : std::string();
  }

 private:
  const detail::YamlReader& rd_;
  ParticularsFile& out_;
};

void ReadHull(const detail::YamlReader& rd, Parser& p, const YAML::Node& g, ParticularsFile& f) {
  rd.CheckKeys(g, "hull",
               {"L_pp",
                "B",
                "d",
                "d_fore",
                "d_aft",
                "C_B",
                "displacement",
                "x_G",
                "lcb",
                "C_M",
                "C_P",
                "C_WP",
                "L_wl",
                "A_BT",
                "h_B",
                "A_T",
                "C_stern",
                "k_zz",
                "KG",
                "GM",
                "water_density",
                "water_temperature"});
  DesignParticulars& d = f.particulars;
  d.L_pp = p.Get(g, "hull", "L_pp", D::kLength, C::kPositive);
  d.B = p.Get(g, "hull", "B", D::kLength, C::kPositive);
  if (g["d"]) {
    if (g["d_fore"] || g["d_aft"])
      rd.Fail(g["d"], "hull.d", "give either d (even keel) or d_fore and d_aft, not both");
    d.d_fore = d.d_aft = p.Get(g, "hull", "d", D::kLength, C::kPositive);
  } else {
    if (!g["d_fore"] || !g["d_aft"])
      rd.Fail(g, "hull", "missing draught: give d (even keel) or d_fore and d_aft");
    d.d_fore = p.Get(g, "hull", "d_fore", D::kLength, C::kPositive);
    d.d_aft = p.Get(g, "hull", "d_aft", D::kLength, C::kPositive);
  }
  d.C_B = p.Opt(g, "hull", "C_B", D::kRatio, C::kFraction);
  d.displacement = p.Opt(g, "hull", "displacement", D::kVolume, C::kPositive);
  if (!d.C_B && !d.displacement)
    rd.Fail(g, "hull", "missing C_B: give C_B or displacement (volume)");
  if (d.C_B && d.displacement)
    rd.Fail(g["displacement"], "hull.displacement",
            "give C_B or displacement, not both (one follows from the other)");
  d.x_G = p.Opt(g, "hull", "x_G", D::kLength, C::kNone);
  d.lcb = p.Opt(g, "hull", "lcb", D::kLength, C::kNone);
  d.C_M = p.Opt(g, "hull", "C_M", D::kRatio, C::kPositive);
  d.C_P = p.Opt(g, "hull", "C_P", D::kRatio, C::kPositive);
  d.C_WP = p.Opt(g, "hull", "C_WP", D::kRatio, C::kPositive);
  d.L_wl = p.Opt(g, "hull", "L_wl", D::kLength, C::kPositive);
  d.A_BT = p.Opt(g, "hull", "A_BT", D::kArea, C::kNonNegative).value_or(0);
  d.h_B = p.Opt(g, "hull", "h_B", D::kLength, C::kNonNegative).value_or(0);
  d.A_T = p.Opt(g, "hull", "A_T", D::kArea, C::kNonNegative).value_or(0);
  d.C_stern = p.Opt(g, "hull", "C_stern", D::kRatio, C::kNone).value_or(0);
  d.k_zz = p.Opt(g, "hull", "k_zz", D::kRatio, C::kPositive);
  d.KG = p.Opt(g, "hull", "KG", D::kLength, C::kPositive);
  d.GM = p.Opt(g, "hull", "GM", D::kLength, C::kNone);
  d.water_density = p.Opt(g, "hull", "water_density", D::kDensity, C::kPositive).value_or(1025);
  d.water_temperature =
      p.Opt(g, "hull", "water_temperature", D::kTemperature, C::kNone).value_or(15);
  for (const char* key : {"C_M", "C_P", "C_WP"})
    if (g[key] && !(*p.Opt(g, "hull", key, D::kRatio, C::kPositive) <= 1))
      rd.Fail(g[key]["value"], std::string("hull.") + key, "expected a coefficient <= 1");
  if (d.C_stern < -10 || d.C_stern > 10)
    rd.Fail(g["C_stern"]["value"], "hull.C_stern",
            "expected -10 (V-shaped) to +10 (U-shaped) (Holtrop & Mennen 1982)");
}

void ReadPropeller(const detail::YamlReader& rd, Parser& p, const YAML::Node& g,
                   DesignParticulars& d) {
  rd.CheckKeys(g, "propeller", {"D_P", "P_D", "Ae_A0", "blades", "x_P"});
  d.D_P = p.Get(g, "propeller", "D_P", D::kLength, C::kPositive);
  d.P_D = p.Get(g, "propeller", "P_D", D::kRatio, C::kPositive);
  d.Ae_A0 = p.Get(g, "propeller", "Ae_A0", D::kRatio, C::kPositive);
  rd.Require(g, "propeller", "blades");
  d.blades = *p.OptInt(g, "propeller", "blades");
  d.x_P = p.Opt(g, "propeller", "x_P", D::kLength, C::kNone);
}

void ReadRudder(const detail::YamlReader& rd, Parser& p, const YAML::Node& g,
                DesignParticulars& d) {
  rd.CheckKeys(g, "rudder", {"A_R", "H_R", "x_R", "type", "rate", "max_angle"});
  d.A_R = p.Get(g, "rudder", "A_R", D::kArea, C::kPositive);
  d.H_R = p.Get(g, "rudder", "H_R", D::kLength, C::kPositive);
  d.x_R = p.Opt(g, "rudder", "x_R", D::kLength, C::kNegative);
  d.rudder_type = p.Text(g, "rudder", "type");
  d.rudder_rate = p.Opt(g, "rudder", "rate", D::kAngularRate, C::kPositive);
  d.rudder_max = p.Opt(g, "rudder", "max_angle", D::kAngle, C::kPositive);
}

void ReadWind(const detail::YamlReader& rd, Parser& p, const YAML::Node& g, DesignParticulars& d) {
  rd.CheckKeys(g, "wind", {"L_oa", "A_F", "A_L", "A_SS", "C", "S_P", "masts"});
  d.L_oa = p.Opt(g, "wind", "L_oa", D::kLength, C::kPositive);
  d.A_F = p.Opt(g, "wind", "A_F", D::kArea, C::kPositive);
  d.A_L = p.Opt(g, "wind", "A_L", D::kArea, C::kPositive);
  d.A_SS = p.Opt(g, "wind", "A_SS", D::kArea, C::kNonNegative);
  d.wind_C = p.Opt(g, "wind", "C", D::kLength, C::kPositive);
  d.S_P = p.Opt(g, "wind", "S_P", D::kLength, C::kPositive);
  d.masts = p.OptInt(g, "wind", "masts");
}

void ReadEngine(const detail::YamlReader& rd, Parser& p, const YAML::Node& g,
                DesignParticulars& d) {
  rd.CheckKeys(g, "engine", {"type", "MCR"});
  d.engine_type = p.Text(g, "engine", "type");
  static const char* kTypes[] = {"slow_speed_diesel", "medium_speed_diesel", "steam_turbine",
                                 "electric"};
  bool known = d.engine_type.empty();
  for (const char* t : kTypes) known = known || d.engine_type == t;
  if (!known)
    rd.Fail(g["type"], "engine.type",
            "unknown engine type '" + d.engine_type +
                "'; expected slow_speed_diesel, medium_speed_diesel, steam_turbine or electric");
  d.MCR = p.Opt(g, "engine", "MCR", D::kPower, C::kPositive);
}

void ReadThrusters(const detail::YamlReader& rd, Parser& p, const YAML::Node& g,
                   DesignParticulars& d) {
  if (!g.IsSequence()) rd.Fail(g, "thrusters", "expected a list of {x: ..., D: ...}");
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::string name = "thrusters[" + std::to_string(i) + "]";
    rd.CheckKeys(g[i], name, {"x", "D"});
    DesignParticulars::Thruster t;
    t.x = p.Get(g[i], name.c_str(), "x", D::kLength, C::kNone);
    t.D = p.Get(g[i], name.c_str(), "D", D::kLength, C::kPositive);
    d.thrusters.push_back(t);
  }
}

// Measured coefficients: any subset of each ship-file group, checked against its names.
template <class Group>
void ReadCoefficients(const detail::YamlReader& rd, const YAML::Node& coefficients,
                      const std::string& name, Group group, ParticularsFile& out) {
  const YAML::Node g = coefficients[name];
  if (!g) return;
  std::vector<std::string> keys;
  group.Visit([&](const char* key, auto&, auto...) { keys.push_back(key); });
  rd.CheckKeys(g, "coefficients." + name, keys);
  group.Visit([&](const char* key, double&, Constraint c) {
    if (g[key])
      out.coefficients[name + "." + key] =
          rd.Entry(g, "coefficients." + name, key, D::kRatio, c, out.sources);
  });
}

}  // namespace

ParticularsFile ParseParticularsFile(const std::string& text, const std::string& path) {
  const detail::YamlReader rd(path);
  const YAML::Node root = rd.LoadRoot(text);
  rd.CheckKeys(root, "",
               {"format", "name", "description", "references", "hull", "propeller", "rudder",
                "wind", "engine", "service", "thrusters", "coefficients"});
  ParticularsFile out;
  out.path = path;
  rd.CheckFormat(root, kFormat);
  out.name = rd.String(rd.Require(root, "", "name"), "name");
  if (root["description"]) out.description = rd.String(root["description"], "description");
  out.references = rd.References(root);

  Parser p(rd, out);
  DesignParticulars& d = out.particulars;
  ReadHull(rd, p, rd.Require(root, "", "hull"), out);
  ReadPropeller(rd, p, rd.Require(root, "", "propeller"), d);
  ReadRudder(rd, p, rd.Require(root, "", "rudder"), d);
  // The ship-file reader's cross-check: D_P and H_R go into the estimated ship as given.
  if (d.D_P > d.H_R * 1.5)
    rd.Fail(root["propeller"]["D_P"], "propeller.D_P",
            "propeller diameter is more than 1.5 times the rudder span H_R; check both");
  if (root["wind"]) ReadWind(rd, p, root["wind"], d);
  if (root["engine"]) ReadEngine(rd, p, root["engine"], d);
  if (root["thrusters"]) ReadThrusters(rd, p, root["thrusters"], d);
  const YAML::Node service = rd.Require(root, "", "service");
  rd.CheckKeys(service, "service", {"approach_speed", "propeller_revolutions"});
  d.approach_speed = p.Get(service, "service", "approach_speed", D::kSpeed, C::kPositive);
  d.propeller_revolutions =
      p.Opt(service, "service", "propeller_revolutions", D::kRevolutionRate, C::kPositive);

  if (const YAML::Node c = root["coefficients"]) {
    rd.CheckKeys(c, "coefficients", {"hull", "inertia", "propeller", "rudder", "interaction"});
    ReadCoefficients(rd, c, "hull", HullCoefficients<double>{}, out);
    ReadCoefficients(rd, c, "inertia", InertiaCoefficients<double>{}, out);
    ReadCoefficients(rd, c, "propeller", PropellerCoefficients<double>{}, out);
    ReadCoefficients(rd, c, "rudder", RudderCoefficients<double>{}, out);
    ReadCoefficients(rd, c, "interaction", InteractionCoefficients<double>{}, out);
  }
  return out;
}

ParticularsFile LoadParticularsFile(const std::string& path) {
  return ParseParticularsFile(detail::ReadWholeFile(path, "particulars file"), path);
}

std::string FileFormat(const std::string& path) { return ReadFormattedFile(path).format; }

FormattedText ReadFormattedFile(const std::string& path) {
  FormattedText f;
  f.text = detail::ReadWholeFile(path, "ship or particulars file");
  // A top-level "format: NAME" line, as every mmgkit file writes it, is read without parsing
  // the document (a ship file's YAML parse is most of the time a short run takes); anything
  // else (flow style, a quoted key) goes through the parser.
  std::size_t start = 0;
  while (start < f.text.size()) {
    std::size_t end = f.text.find('\n', start);
    if (end == std::string::npos) end = f.text.size();
    const std::string line = f.text.substr(start, end - start);
    if (line.rfind("format:", 0) == 0) {
      std::string v = line.substr(7);
      v = v.substr(0, v.find(" #"));
      const auto first = v.find_first_not_of(" \t"), last = v.find_last_not_of(" \t\r");
      if (first != std::string::npos) v = v.substr(first, last - first + 1);
      if (!v.empty() && v.find_first_of("\"'{}[],&*!|>%@`") == std::string::npos) {
        f.format = v;
        return f;
      }
      break;
    }
    start = end + 1;
  }
  try {
    const YAML::Node root = YAML::Load(f.text);
    if (root.IsMap() && root["format"] && root["format"].IsScalar())
      f.format = root["format"].as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return f;
}

}  // namespace mmgkit
