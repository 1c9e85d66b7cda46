// Ship files: the bundled KVLCC2 reads to the published values, and each kind of bad input
// gets its exact message with file, line, column and field.
#include "mmgkit/database/ship_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mmgkit/database/input_error.h"
#include "mmgkit/database/units.h"
#include "mmgkit/simulate/model.h"
#include "tests/test_data.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

std::string Kvlcc2Text() {
  std::ifstream in(test::DataPath("ships/kvlcc2.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The bundled KVLCC2 without its (assumed) wind section, for the tests that append their own.
std::string Kvlcc2TextWithoutWind() {
  std::string s = Kvlcc2Text();
  const std::size_t a = s.find("\nwind:\n"), b = s.find("\nservice:\n");
  if (a != std::string::npos && b != std::string::npos && a < b) s.erase(a + 1, b - a);
  return s;
}

// Replaces the first `from` (which must occur) and returns the 1-based line and column of the
// replacement, for the expected message.
struct Edit {
  std::string text;
  int line = 0, column = 0;
};
Edit Replace(const std::string& from, const std::string& to, int offset = 0) {
  Edit e;
  e.text = Kvlcc2Text();
  const std::size_t at = e.text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  e.text.replace(at, from.size(), to);
  const std::size_t pos = at + offset;
  e.line = 1 + static_cast<int>(std::count(e.text.begin(), e.text.begin() + pos, '\n'));
  e.column = static_cast<int>(pos - e.text.rfind('\n', pos - 1));
  return e;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseShipFile(text, "ship.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string Where(const Edit& e) {
  return "ship.yaml:" + std::to_string(e.line) + ":" + std::to_string(e.column) + ": ";
}

TEST(ShipFile, Kvlcc2ReadsThePublishedValues) {
  const ShipFile f = LoadShipFile(test::DataPath("ships/kvlcc2.yaml"));
  const Ship<double>& s = f.ship;
  EXPECT_EQ(f.name, "KVLCC2");
  EXPECT_EQ(s.particulars.L_pp, 320.0);
  EXPECT_EQ(s.particulars.displacement, 312600.0);
  EXPECT_NEAR(s.particulars.rudder_rate, 2.34 * kDeg, 1e-15);
  EXPECT_NEAR(s.particulars.rudder_max, 35 * kDeg, 1e-15);
  EXPECT_NEAR(f.approach_speed, 15.5 * 1852 / 3600, 1e-12);  // 15.5 kn
  EXPECT_FALSE(f.propeller_revolutions);
  EXPECT_EQ(s.hull.Y_v, -0.315);
  EXPECT_EQ(s.hull.N_vvr, -0.294);
  EXPECT_EQ(s.propeller.k_2, -0.1385);
  EXPECT_EQ(s.interaction.gamma_R_neg, 0.395);
  EXPECT_EQ(s.inertia.J_z, 0.011);
  // Every coefficient records where it came from.
  Ship<double> copy = s;
  int count = 0;
  copy.VisitCoefficients([&](const char* group, const char* name, double&, Constraint) {
    ++count;
    const std::string key = std::string(group) + "." + name;
    ASSERT_TRUE(f.sources.count(key)) << key;
    // The MMG set is the paper's; K_Q (propeller_torque) is fitted to the SIMMAN 2008 data.
    const char* origin = std::string(group) == "propeller_torque" ? "SIMMAN2008" : "Y&Y2015";
    EXPECT_NE(f.sources.at(key).find(origin), std::string::npos) << key;
  });
  EXPECT_EQ(count, 17 + 3 + 4 + 2 + 13 + 3);
  EXPECT_EQ(f.sources.at("particulars.L_pp"), "Y&Y2015 principal particulars");
}

TEST(ShipFile, FroudeScaleKeepsNonDimensionalValues) {
  ShipFile f = LoadShipFile(test::DataPath("ships/kvlcc2.yaml"));
  FroudeScale(f, 45.714);
  EXPECT_NEAR(f.ship.particulars.L_pp, 7.0, 0.001);                // kvlcc2_mmg.md: 7.00 m
  EXPECT_NEAR(f.ship.particulars.displacement, 3.27, 0.01);        // 3.27 m3
  EXPECT_NEAR(f.approach_speed, 1.179, 0.001);                     // 1.179 m/s
  EXPECT_NEAR(f.ship.particulars.rudder_rate / kDeg, 15.8, 0.05);  // 15.8 deg/s
  EXPECT_EQ(f.ship.hull.Y_v, -0.315);
}

TEST(ShipFile, UnknownKeySuggestsTheNearestOne) {
  const Edit e = Replace("  Y_vvr:", "  Y_vvrr:", 2);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "hull: unknown key 'Y_vvrr'; did you mean 'Y_vvr'?");
}

TEST(ShipFile, UnknownTopLevelKeyListsTheKnownOnes) {
  const Edit e = Replace("inertia:\n", "inertias:\n");
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "unknown key 'inertias'; did you mean 'inertia'?");
}

TEST(ShipFile, MissingKeyNamesIt) {
  Edit e = Replace("  N_rrr: {value: -0.013, source: \"Y&Y2015 hull coefficients\"}\n", "");
  // Reported at the group (its first key).
  const std::size_t at = e.text.find("hull:\n") + 6;
  e.line = 1 + static_cast<int>(std::count(e.text.begin(), e.text.begin() + at, '\n'));
  e.column = 3;
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "hull: missing key 'N_rrr'");
}

TEST(ShipFile, WrongDimensionOfUnit) {
  const Edit e = Replace("value: 58.0, unit: m,", "value: 58.0, unit: kn,", 19);
  EXPECT_EQ(ErrorOf(e.text), Where(e) +
                                 "particulars.B: unit 'kn' is a unit of speed; expected a length "
                                 "unit (m, cm, mm, ft)");
}

TEST(ShipFile, UnknownUnit) {
  const Edit e = Replace("value: 20.8, unit: m,", "value: 20.8, unit: mtr,", 19);
  EXPECT_EQ(ErrorOf(e.text),
            Where(e) + "particulars.d: unknown unit 'mtr'; expected a length unit (m, cm, mm, ft)");
}

TEST(ShipFile, MissingUnit) {
  const Edit e = Replace("H_R: {value: 15.80, unit: m,", "H_R: {value: 15.80,", 5);
  EXPECT_EQ(ErrorOf(e.text),
            Where(e) + "particulars.H_R: missing unit; expected a length unit (m, cm, mm, ft)");
}

TEST(ShipFile, UnitOnADimensionlessValue) {
  const Edit e = Replace("Y_v: {value: -0.315,", "Y_v: {value: -0.315, unit: m,", 27);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "hull.Y_v: is dimensionless; remove unit 'm'");
}

TEST(ShipFile, NonPositiveLength) {
  const Edit e = Replace("L_pp: {value: 320.0", "L_pp: {value: -320.0", 14);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "particulars.L_pp: expected a positive value, got -320");
}

TEST(ShipFile, NaNIsRejected) {
  const Edit e = Replace("X_vv: {value: -0.040", "X_vv: {value: .nan", 14);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "hull.X_vv: expected a finite number, got '.nan'");
}

TEST(ShipFile, NotANumber) {
  const Edit e = Replace("X_rr: {value: 0.011", "X_rr: {value: small", 14);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "hull.X_rr: expected a number, got 'small'");
}

TEST(ShipFile, WrongSignWherePhysicsFixesIt) {
  const Edit e = Replace("Y_v: {value: -0.315", "Y_v: {value: 0.315", 13);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "hull.Y_v: expected a negative value, got 0.315");
  const Edit f = Replace("t_P: {value: 0.220", "t_P: {value: 1.22", 13);
  EXPECT_EQ(ErrorOf(f.text), Where(f) + "interaction.t_P: expected a fraction in [0, 1), got 1.22");
}

TEST(ShipFile, MissingSource) {
  const Edit e = Replace("J_z: {value: 0.011, source: \"Y&Y2015 hull coefficients\"}",
                         "J_z: {value: 0.011}", 5);
  EXPECT_EQ(ErrorOf(e.text), Where(e) +
                                 "inertia.J_z: missing 'source': every value records where it "
                                 "came from (paper and table, 'estimated by ...' or 'identified "
                                 "from ...')");
}

TEST(ShipFile, WrongFormat) {
  const Edit e = Replace("format: mmgkit-ship/1", "format: mmgkit-ship/9", 8);
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "format: expected 'mmgkit-ship/1', got 'mmgkit-ship/9'");
}

TEST(ShipFile, YamlSyntaxError) {
  const Edit e = Replace("R_0: {value: 0.022,", "R_0: {value: 0.022,,]", 0);
  const std::string message = ErrorOf(e.text);
  EXPECT_EQ(message.rfind("ship.yaml:" + std::to_string(e.line) + ":", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(ShipFile, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadShipFile("/nonexistent/ship.yaml"), InputError);
}

std::string LoadError(const std::string& path) {
  try {
    LoadShipFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Not a file: said as such, not "expected a YAML mapping" (a directory reads as empty) and no
// endless read of a device.
TEST(ShipFile, DirectoryDeviceAndMissingFileAreNamed) {
  const std::string dir = ::testing::TempDir() + "ship_dir.yaml";
  mkdir(dir.c_str(), 0755);
  EXPECT_EQ(LoadError(dir), dir + ": is a directory, not a ship file");
  EXPECT_EQ(LoadError("/dev/zero"), "/dev/zero: not a regular file; expected a ship file");
  EXPECT_EQ(LoadError("/nonexistent/ship.yaml"),
            "/nonexistent/ship.yaml: cannot open the ship file: No such file or directory");
}

// A list or mapping where a text belongs: an InputError at its position, not yaml-cpp's "bad
// conversion" without file or field.
TEST(ShipFile, ListOrMappingWhereATextBelongs) {
  const Edit name = Replace("name: KVLCC2\n", "name: [KVLCC2]\n", 6);
  EXPECT_EQ(ErrorOf(name.text), Where(name) + "name: expected a non-empty text, got a list");
  const Edit unit = Replace("Y_v: {value: -0.315,", "Y_v: {value: -0.315, unit: {a: 1},", 27);
  EXPECT_EQ(ErrorOf(unit.text), Where(unit) + "hull.Y_v: expected a text, got a mapping");
  const Edit source = Replace("X_rr: {value: 0.011, source: \"Y&Y2015 hull coefficients\"}",
                              "X_rr: {value: 0.011, source: [a, b]}", 29);
  EXPECT_EQ(ErrorOf(source.text),
            Where(source) + "hull.X_rr.source: expected a non-empty text, got a list");
  const Edit note = Replace("X_vr: {value: 0.002,", "X_vr: {value: 0.002, note: {a: b},", 27);
  EXPECT_EQ(ErrorOf(note.text), Where(note) + "hull.X_vr.note: expected a text, got a mapping");
  const Edit ref =
      Replace("  SIMMAN2008: SIMMAN 2008 workshop, KVLCC2 particulars (www.simman2008.dk)",
              "  SIMMAN2008: [SIMMAN 2008]", 14);
  EXPECT_EQ(ErrorOf(ref.text),
            Where(ref) + "references.SIMMAN2008: expected a non-empty text, got a list");
  const Edit key = Replace("inertia:\n", "? [inertia]\n: 1\ninertia:\n", 2);
  EXPECT_EQ(ErrorOf(key.text), Where(key) + "expected a text as key, got a list");
  const Edit format = Replace("format: mmgkit-ship/1", "format: {mmgkit-ship: 1}", 8);
  EXPECT_EQ(ErrorOf(format.text),
            Where(format) + "format: expected a non-empty text, got a mapping");
  const Edit value = Replace("Y_r: {value: 0.083", "Y_r: {value: [0.083]", 13);
  EXPECT_EQ(ErrorOf(value.text), Where(value) + "hull.Y_r: expected a number, got a list");
}

// Finite as written, infinite in SI units.
TEST(ShipFile, ValueThatOverflowsInSiUnits) {
  const Edit e = Replace("water_density: {value: 1025, unit: kg/m3,",
                         "water_density: {value: 1e306, unit: t/m3,", 23);
  EXPECT_EQ(ErrorOf(e.text), Where(e) +
                                 "particulars.water_density: expected a finite number, got '1e306' "
                                 "t/m3, which is too large in SI units");
}

// A Latin-1 byte (or any malformed UTF-8) in a text would make the JSON output fail later.
TEST(ShipFile, TextThatIsNotUtf8) {
  const Edit e = Replace("name: KVLCC2\n", "name: KVLCC2 \xE9t\xE9\n", 6);
  EXPECT_EQ(ErrorOf(e.text), Where(e) +
                                 "name: expected UTF-8 text (byte 8 of the text is 0xE9; "
                                 "save the file as UTF-8)");
  const Edit s = Replace("source: \"Y&Y2015 hull coefficients\"}", "source: \"Y&Y2015 \xFC\"}", 8);
  EXPECT_EQ(ErrorOf(s.text), Where(s) +
                                 "hull.R_0.source: expected UTF-8 text (byte 9 of the text "
                                 "is 0xFC; save the file as UTF-8)");
  // Overlong, surrogate, above U+10FFFF, truncated; and well-formed 2-, 3- and 4-byte ones pass.
  for (const char* bad : {"\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80",
                          "\xE2\x82", "\x80", "\xF8\x88\x80\x80\x80"}) {
    const Edit b = Replace("name: KVLCC2\n", std::string("name: A") + bad + "\n", 6);
    const std::string message = ErrorOf(b.text);
    EXPECT_EQ(message.rfind(Where(b) + "name: expected UTF-8 text (byte 2 of the text", 0), 0u)
        << message;
  }
  const Edit good =
      Replace("name: KVLCC2\n", "name: \"Caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\xA2\"\n");
  EXPECT_EQ(ParseShipFile(good.text, "ship.yaml").name,
            "Caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\xA2");
}

// The writer's output reads back to the same values and texts, also at the edges: a fraction
// just below 1, a speed that overflows in knots, control characters in a name.
TEST(ShipFile, WriterRoundTripAtTheEdges) {
  ShipFile f = LoadShipFile(test::DataPath("ships/kvlcc2.yaml"));
  f.ship.interaction.t_P = 0.99999999999;
  f.approach_speed = 1e308;
  f.ship.particulars.rudder_max = 1e308;
  f.name = "line\nbreak\ttab \"quoted\" back\\slash \x7F";
  f.loading_condition = "full load: even keel";
  f.sources["service.loading_condition"] = "trim and stability booklet";
  std::ostringstream out;
  WriteShipFile(out, f);
  const ShipFile back = ParseShipFile(out.str(), "written.yaml");
  EXPECT_EQ(back.ship.interaction.t_P, 0.99999999999);
  EXPECT_EQ(back.approach_speed, 1e308);
  EXPECT_EQ(back.ship.particulars.rudder_max, 1e308);
  EXPECT_EQ(back.name, f.name);
  EXPECT_EQ(back.loading_condition, f.loading_condition);
  EXPECT_EQ(back.sources.at("service.loading_condition"), "trim and stability booklet");
  EXPECT_EQ(back.ship.hull.Y_v, -0.315);
  EXPECT_NE(out.str().find("Y_v: {value: -0.315,"), std::string::npos);  // still short
}

// The loading condition (for the IMO criteria) is read with its source and written back.
TEST(ShipFile, LoadingConditionRoundTrip) {
  const ShipFile f = LoadShipFile(test::DataPath("ships/kvlcc2.yaml"));
  EXPECT_EQ(f.loading_condition, "full load, even keel");
  EXPECT_NE(f.sources.at("service.loading_condition").find("Y&Y2015"), std::string::npos);
  std::ostringstream os;
  WriteShipFile(os, f);
  const ShipFile back = ParseShipFile(os.str(), "written.yaml");
  EXPECT_EQ(back.loading_condition, f.loading_condition);
  EXPECT_EQ(back.sources.at("service.loading_condition"),
            f.sources.at("service.loading_condition"));
}

// Speeds accept the common spellings of the knot.
TEST(Units, KnotSpellings) {
  for (const char* u : {"kn", "kt", "knot", "knots"})
    EXPECT_DOUBLE_EQ(*UnitFactor(Dimension::kSpeed, u), 1852.0 / 3600.0) << u;
  EXPECT_FALSE(UnitFactor(Dimension::kLength, "kt"));
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

// The optional sections of the full-dynamics model: a telegraph table is read, checked for the
// side of each order and written back; an engine needs the propeller's torque; twin rudders need
// twin screws; roll needs both of its sections.
TEST(ShipFileOptional, TelegraphTableReadCheckedAndWrittenBack) {
  std::string text = Kvlcc2Text();
  std::string table = "\ntelegraph:\n";
  for (const char* key : {"full_ahead", "half_ahead", "slow_ahead", "dead_slow_ahead"})
    table += std::string("  ") + key + ": {value: 0.7, source: \"test\"}\n";
  for (const char* key : {"dead_slow_astern", "slow_astern", "half_astern", "full_astern"})
    table += std::string("  ") + key + ": {value: -0.55, source: \"test\"}\n";
  const ShipFile f = ParseShipFile(text + table, "ship.yaml");
  EXPECT_EQ(f.ship.telegraph.full_astern, -0.55);
  EXPECT_EQ(f.ship.telegraph.Order(Telegraph::kFullAhead, 2.0), 1.4);
  std::ostringstream os;
  WriteShipFile(os, f);
  EXPECT_EQ(ParseShipFile(os.str(), "back.yaml").ship.telegraph.full_astern, -0.55);
  std::string wrong = table;
  wrong.replace(wrong.find("full_astern: {value: -0.55"), 26, "full_astern: {value: +0.55");
  EXPECT_NE(ErrorOf(text + wrong).find("telegraph.full_astern"), std::string::npos)
      << ErrorOf(text + wrong);
}

TEST(ShipFileOptional, SectionsThatNeedOthers) {
  std::string text = Kvlcc2Text();
  const std::size_t torque = text.find("\npropeller_torque:");
  ASSERT_NE(torque, std::string::npos);
  const std::string no_torque = text.substr(0, torque) + text.substr(text.find("\nservice:"));
  const std::string engine =
      "\nengine:\n  type: slow_speed_diesel\n"
      "  rated_power: {value: 27000, unit: kW, source: t}\n"
      "  rated_revolutions: {value: 76, unit: rpm, source: t}\n"
      "  shaft_inertia: {value: 1e6, unit: kg m2, source: t}\n";
  EXPECT_NE(ErrorOf(no_torque + engine).find("an engine needs the propeller's torque"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(text + engine), "no error");
  const std::string twin_rudders =
      "\narrangement:\n  propellers: 1\n  rudders: 2\n  y_R: {value: 10, unit: m, source: t}\n";
  EXPECT_NE(ErrorOf(text + twin_rudders).find("twin rudders behind a single propeller"),
            std::string::npos);
  const std::string outside =
      "\narrangement:\n  propellers: 2\n  rudders: 1\n  y_P: {value: 40, unit: m, source: t}\n";
  EXPECT_NE(ErrorOf(text + outside).find("outside the half-breadth"), std::string::npos);
  const std::string roll_only =
      "\nroll_particulars:\n  GM: {value: 1, unit: m, source: t}\n"
      "  z_G: {value: 0, unit: m, source: t}\n"
      "  k_xx: {value: 0.4, source: t}\n";
  EXPECT_NE(ErrorOf(text + roll_only).find("needs both sections"), std::string::npos);
}

}  // namespace
}  // namespace mmgkit

#include "mmgkit/simulate/thruster_force.h"

namespace mmgkit {
namespace {

// lateral_thrusters: bow and stern tunnel thrusters with their sources; power instead of thrust;
// the checks; the writer's round trip.
const char kThrusters[] = R"(
lateral_thrusters:
  - name: bow
    x: {value: 140, unit: m, source: "GA plan"}
    z: {value: 15, unit: m, source: "GA plan, tunnel axis"}
    diameter: {value: 2.5, unit: m, source: "maker"}
    bollard_thrust: {value: 20, unit: t, source: "maker's data sheet"}
    time_to_full: {value: 8, unit: s, source: "assumed"}
    speed_effect:
      source: "test table"
      points: [[0, 1, 1], [0.5, 0.6, 0.4], [1.2, 0.9, 0.95]]
  - name: stern
    x: {value: -150, unit: m, source: "GA plan"}
    diameter: {value: 2.0, unit: m, source: "maker"}
    power: {value: 1119, unit: kW, source: "maker: 1 500 hp"}
    time_to_full: {value: 10, unit: s, source: "assumed"}
)";

TEST(ShipFileThrusters, ReadWithSourcesAndDefaults) {
  const ShipFile f = ParseShipFile(Kvlcc2Text() + kThrusters, "ship.yaml");
  ASSERT_EQ(f.ship.thrusters.size(), 2u);
  const LateralThruster& bow = f.ship.thrusters[0];
  EXPECT_EQ(bow.name, "bow");
  EXPECT_EQ(bow.x, 140);
  EXPECT_EQ(bow.z, 15);
  EXPECT_EQ(bow.diameter, 2.5);
  EXPECT_DOUBLE_EQ(bow.bollard_thrust, 20 * 9806.65);
  EXPECT_EQ(bow.time_to_full, 8);
  ASSERT_EQ(bow.speed_effect.count, 3);
  EXPECT_EQ(bow.speed_effect.source, "test table");
  EXPECT_EQ(bow.speed_effect.speed_ratio[1], 0.5);
  EXPECT_EQ(bow.speed_effect.force_ratio[1], 0.6);
  EXPECT_EQ(bow.speed_effect.moment_ratio[2], 0.95);
  EXPECT_EQ(f.sources.at("lateral_thrusters[0].x"), "GA plan");
  EXPECT_EQ(f.sources.at("lateral_thrusters[0].bollard_thrust"), "maker's data sheet");
  EXPECT_EQ(f.sources.at("lateral_thrusters[0].time_to_full"), "assumed");

  // Power instead of thrust; z and the speed effect take their defaults.
  const LateralThruster& stern = f.ship.thrusters[1];
  EXPECT_EQ(stern.x, -150);
  EXPECT_EQ(stern.z, 0);
  EXPECT_EQ(f.sources.at("lateral_thrusters[1].z"), "not given");
  EXPECT_DOUBLE_EQ(stern.bollard_thrust, BollardThrustFromPower(1119e3, 2.0));
  EXPECT_EQ(f.sources.at("lateral_thrusters[1].power"), "maker: 1 500 hp");
  EXPECT_EQ(f.sources.at("lateral_thrusters[1].bollard_thrust"),
            "from the power, 1119 kW (BollardThrustFromPower), of maker: 1 500 hp");
  const ThrusterSpeedEffect standard = DefaultThrusterSpeedEffect();
  EXPECT_EQ(stern.speed_effect.count, standard.count);
  EXPECT_EQ(stern.speed_effect.source, standard.source);
  EXPECT_EQ(stern.speed_effect.moment_ratio[1], standard.moment_ratio[1]);

  // Without the section: no thrusters.
  EXPECT_TRUE(ParseShipFile(Kvlcc2Text(), "ship.yaml").ship.thrusters.empty());
}

TEST(ShipFileThrusters, WriterRoundTrip) {
  const ShipFile f = ParseShipFile(Kvlcc2Text() + kThrusters, "ship.yaml");
  std::ostringstream out;
  WriteShipFile(out, f);
  const ShipFile back = ParseShipFile(out.str(), "written.yaml");
  ASSERT_EQ(back.ship.thrusters.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const LateralThruster &a = f.ship.thrusters[i], &b = back.ship.thrusters[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_DOUBLE_EQ(b.x, a.x);
    EXPECT_DOUBLE_EQ(b.z, a.z);
    EXPECT_DOUBLE_EQ(b.diameter, a.diameter);
    EXPECT_DOUBLE_EQ(b.bollard_thrust, a.bollard_thrust);
    EXPECT_DOUBLE_EQ(b.time_to_full, a.time_to_full);
    EXPECT_EQ(b.speed_effect.count, a.speed_effect.count);
    EXPECT_EQ(b.speed_effect.source, a.speed_effect.source);
    for (int k = 0; k < a.speed_effect.count; ++k) {
      EXPECT_EQ(b.speed_effect.speed_ratio[k], a.speed_effect.speed_ratio[k]);
      EXPECT_EQ(b.speed_effect.force_ratio[k], a.speed_effect.force_ratio[k]);
      EXPECT_EQ(b.speed_effect.moment_ratio[k], a.speed_effect.moment_ratio[k]);
    }
    for (const char* key : {"x", "z", "diameter", "bollard_thrust", "time_to_full"}) {
      const std::string k = "lateral_thrusters[" + std::to_string(i) + "]." + key;
      EXPECT_EQ(back.sources.at(k), f.sources.at(k)) << k;
    }
  }
  // The default speed effect is not written out; a given one is.
  EXPECT_EQ(out.str().find("speed_effect:"), out.str().rfind("speed_effect:"));
  EXPECT_NE(out.str().find("points: [[0, 1, 1], [0.5, 0.6, 0.4], [1.2, 0.9, 0.95]]"),
            std::string::npos);
  // Froude scaling: lengths by lambda, thrust by lambda^3, time by sqrt(lambda).
  ShipFile model = f;
  FroudeScale(model, 4);
  EXPECT_EQ(model.ship.thrusters[0].x, 35);
  EXPECT_DOUBLE_EQ(model.ship.thrusters[0].bollard_thrust, 20 * 9806.65 / 64);
  EXPECT_EQ(model.ship.thrusters[0].time_to_full, 4);
}

TEST(ShipFileThrusters, Errors) {
  const std::string base = Kvlcc2Text();
  const auto where = [&](const std::string& section, const std::string& at) {
    const std::string text = base + section;
    const std::size_t pos = text.find(at, base.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
    const int column = static_cast<int>(pos - text.rfind('\n', pos - 1));
    return "ship.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  };
  const auto edit = [](const std::string& from, const std::string& to) {
    std::string s = kThrusters;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // Both the thrust and the power.
  const std::string both = edit("    time_to_full: {value: 10",
                                "    bollard_thrust: {value: 1, unit: kN, source: x}\n"
                                "    time_to_full: {value: 10");
  EXPECT_EQ(ErrorOf(base + both), where(both, "{value: 1119") +
                                      "lateral_thrusters[1]: give bollard_thrust or power, not "
                                      "both");
  // Neither.
  const std::string neither =
      edit("    power: {value: 1119, unit: kW, source: \"maker: 1 500 hp\"}\n", "");
  EXPECT_EQ(ErrorOf(base + neither), where(neither, "name: stern") +
                                         "lateral_thrusters[1]: missing key 'bollard_thrust' (or "
                                         "'power')");
  // The speed effect's V'_T must increase from 0.
  const std::string down = edit("[1.2, 0.9, 0.95]", "[0.4, 0.9, 0.95]");
  EXPECT_EQ(ErrorOf(base + down), where(down, "0.4, 0.9") +
                                      "lateral_thrusters[0].speed_effect.points[2]: V'_T must "
                                      "increase strictly from point to point");
  const std::string start = edit("[[0, 1, 1]", "[[0.1, 1, 1]");
  EXPECT_EQ(ErrorOf(base + start), where(start, "0.1, 1, 1") +
                                       "lateral_thrusters[0].speed_effect.points[0]: the first "
                                       "point must be at V'_T = 0");
  // Names unique; units of force; positive diameter; at most kMaxThrusters.
  const std::string twice = edit("name: stern", "name: bow");
  EXPECT_EQ(ErrorOf(base + twice), where(twice, "bow\n    x: {value: -150") +
                                       "lateral_thrusters[1].name: a second thruster named 'bow'");
  const std::string unit = edit("{value: 20, unit: t,", "{value: 20, unit: kW,");
  EXPECT_EQ(ErrorOf(base + unit), where(unit, "kW, source: \"maker's") +
                                      "lateral_thrusters[0].bollard_thrust: unit 'kW' is a unit "
                                      "of power; expected a force unit (N, kN, MN, t, tf)");
  const std::string thin = edit("{value: 2.0, unit: m", "{value: 0, unit: m");
  EXPECT_EQ(ErrorOf(base + thin), where(thin, "0, unit: m, source: \"maker\"") +
                                      "lateral_thrusters[1].diameter: expected a positive value, "
                                      "got 0");
  const std::string all = kThrusters;
  const std::string item = all.substr(all.find("  - name: stern"));
  const std::string five = all + item + item + item;
  EXPECT_EQ(ErrorOf(base + five),
            where(five, "- name: bow") + "lateral_thrusters: at most 4 thrusters, got 5");
  const std::string typo = edit("time_to_full: {value: 8", "time_to_ful: {value: 8");
  EXPECT_EQ(ErrorOf(base + typo), where(typo, "time_to_ful:") +
                                      "lateral_thrusters[0]: unknown key 'time_to_ful'; did you "
                                      "mean 'time_to_full'?");
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

// wind and wave_drift: the above-water areas with their sources, the method and the load table;
// the wave drift table; the checks; the writer's round trip and Froude scaling.
const char kWind[] = R"(
wind:
  L_oa: {value: 325, unit: m, source: "GA plan"}
  A_F: {value: 1200, unit: m2, source: "GA plan, frontal"}
  A_L: {value: 5200, unit: m2, source: "GA plan, lateral"}
  x_mid: {value: 6, unit: m, source: "GA plan"}
  A_SS: {value: 900, unit: m2, source: "GA plan, superstructure"}
  S_P: {value: 700, unit: m, source: "GA plan"}
  C: {value: 170, unit: m, source: "GA plan"}
  H_BR: {value: 35, unit: m, source: "GA plan"}
  H_C: {value: 12, unit: m, source: "GA plan"}
  masts: 2
  method: isherwood
  coefficients:
    source: "wind tunnel, test table"
    angle_unit: deg
    points:
      - [0, -0.6, 0, 0, 0]
      - [90, 0.05, 0.8, 0.02, 0.1]
      - [180, 0.5, 0, 0, 0]
)";

const char kWaveDrift[] = R"(
wave_drift:
  source: "model tests, test table"
  speed: {value: 15, unit: kn}
  wavelength_ratios: [0.3, 0.5, 1.0]
  angles: {unit: deg, values: [0, 90, 180]}
  C_X: [[-0.5, -0.1, 0.1], [-1.0, -0.2, 0.2], [-0.3, 0, 0.05]]
  C_Y: [[0, -1.5, 0], [0, -2.0, 0], [0, -0.8, 0]]
  C_N: [[0, 0.1, 0], [0, 0.2, 0], [0, 0.05, 0]]
)";

TEST(ShipFileWind, ReadWithSourcesAndTable) {
  const ShipFile f = ParseShipFile(Kvlcc2TextWithoutWind() + kWind + kWaveDrift, "ship.yaml");
  const Ship<double>& s = f.ship;
  const WindAreas& a = s.wind_areas;
  EXPECT_EQ(a.L_oa, 325);
  EXPECT_EQ(a.B, s.particulars.B);  // not given: the particulars'
  EXPECT_EQ(a.A_F, 1200);
  EXPECT_EQ(a.A_L, 5200);
  EXPECT_EQ(a.A_SS, 900);
  EXPECT_EQ(a.S_P, 700);
  EXPECT_EQ(a.C, 170);
  EXPECT_EQ(a.H_mean, 0);
  EXPECT_EQ(a.A_OD, 0);
  EXPECT_EQ(a.H_BR, 35);
  EXPECT_EQ(a.H_C, 12);
  EXPECT_EQ(a.M, 2);
  EXPECT_EQ(s.wind_method, "isherwood");
  EXPECT_EQ(f.sources.at("wind.L_oa"), "GA plan");
  EXPECT_EQ(f.sources.at("wind.A_F"), "GA plan, frontal");
  EXPECT_EQ(f.sources.at("wind.A_SS"), "GA plan, superstructure");
  EXPECT_FALSE(f.sources.count("wind.B"));
  const WindLoad& w = s.wind;
  EXPECT_TRUE(w.given());
  ASSERT_EQ(w.count, 3);
  EXPECT_EQ(w.source, "wind tunnel, test table");
  EXPECT_EQ(w.A_F, 1200);
  EXPECT_EQ(w.A_L, 5200);
  EXPECT_EQ(w.L_oa, 325);
  EXPECT_EQ(w.x_mid, 6);
  EXPECT_EQ(w.angle[0], 0);
  EXPECT_DOUBLE_EQ(w.angle[1], kPi / 2);
  EXPECT_EQ(w.angle[2], kPi);
  EXPECT_EQ(w.C_X[0], -0.6);
  EXPECT_EQ(w.C_Y[1], 0.8);
  EXPECT_EQ(w.C_N[1], 0.02);
  EXPECT_EQ(w.C_K[1], 0.1);
  EXPECT_EQ(w.C_X[2], 0.5);

  const WaveDriftTable& d = s.wave_drift;
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d.source, "model tests, test table");
  EXPECT_DOUBLE_EQ(d.speed, 15 * 1852.0 / 3600);
  EXPECT_EQ(d.wavelength_ratio, (std::vector<double>{0.3, 0.5, 1.0}));
  ASSERT_EQ(d.angle.size(), 3u);
  EXPECT_EQ(d.angle[0], 0);
  EXPECT_DOUBLE_EQ(d.angle[1], kPi / 2);
  EXPECT_EQ(d.angle[2], kPi);
  ASSERT_EQ(d.C_X.size(), 9u);
  EXPECT_EQ(d.C_X[1 * 3 + 1], -0.2);  // lambda/L 0.5, 90 deg
  EXPECT_EQ(d.C_Y[1 * 3 + 1], -2.0);
  EXPECT_EQ(d.C_N[2 * 3 + 1], 0.05);

  // The method alone (the apps build the table), B given; without the sections: nothing.
  const std::string method_only =
      std::string(kWind).substr(0, std::string(kWind).find("  coefficients:"));
  const ShipFile m = ParseShipFile(
      Kvlcc2TextWithoutWind() + method_only + "  B: {value: 60, unit: m, source: \"GA plan\"}\n",
      "ship.yaml");
  EXPECT_EQ(m.ship.wind_areas.B, 60);
  EXPECT_FALSE(m.ship.wind.given());
  EXPECT_EQ(m.ship.wind.A_L, 5200);
  EXPECT_TRUE(m.ship.wave_drift.empty());
  const ShipFile none = ParseShipFile(Kvlcc2TextWithoutWind(), "ship.yaml");
  EXPECT_TRUE(none.ship.wind_method.empty());
  EXPECT_FALSE(none.ship.wind.given());
  EXPECT_EQ(none.ship.wind_areas.L_oa, 0);
  EXPECT_TRUE(none.ship.wave_drift.empty());
}

void ExpectSameWind(const ShipFile& a, const ShipFile& b) {
  const WindAreas &x = a.ship.wind_areas, &y = b.ship.wind_areas;
  const std::vector<std::pair<double, double>> areas = {
      {x.L_oa, y.L_oa}, {x.B, y.B},       {x.A_F, y.A_F}, {x.A_L, y.A_L},
      {x.A_SS, y.A_SS}, {x.S_P, y.S_P},   {x.C, y.C},     {x.H_mean, y.H_mean},
      {x.A_OD, y.A_OD}, {x.H_BR, y.H_BR}, {x.H_C, y.H_C}};
  for (const auto& [p, q] : areas) EXPECT_EQ(p, q);
  EXPECT_EQ(x.M, y.M);
  EXPECT_EQ(a.ship.wind_method, b.ship.wind_method);
  const WindLoad &v = a.ship.wind, &w = b.ship.wind;
  EXPECT_EQ(v.count, w.count);
  EXPECT_EQ(v.source, w.source);
  EXPECT_EQ(v.x_mid, w.x_mid);
  for (int i = 0; i < v.count; ++i) {
    EXPECT_EQ(v.angle[i], w.angle[i]) << i;
    EXPECT_EQ(v.C_X[i], w.C_X[i]);
    EXPECT_EQ(v.C_Y[i], w.C_Y[i]);
    EXPECT_EQ(v.C_N[i], w.C_N[i]);
    EXPECT_EQ(v.C_K[i], w.C_K[i]);
  }
  for (const auto& [key, source] : a.sources)
    if (key.rfind("wind.", 0) == 0) {
      EXPECT_EQ(b.sources.count(key) ? b.sources.at(key) : "absent", source) << key;
    }
}

TEST(ShipFileWind, WriterRoundTripAndFroudeScale) {
  const ShipFile f = ParseShipFile(Kvlcc2TextWithoutWind() + kWind + kWaveDrift, "ship.yaml");
  std::ostringstream out;
  WriteShipFile(out, f);
  const ShipFile back = ParseShipFile(out.str(), "written.yaml");
  ExpectSameWind(f, back);
  EXPECT_NE(out.str().find("  method: \"isherwood\"\n  coefficients:\n"), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("angle_unit: deg"), std::string::npos);
  EXPECT_EQ(out.str().find("  B: ", out.str().find("\nwind:")),
            std::string::npos);  // the particulars' B is not repeated
  const WaveDriftTable &d = f.ship.wave_drift, &e = back.ship.wave_drift;
  EXPECT_EQ(e.source, d.source);
  EXPECT_DOUBLE_EQ(e.speed, d.speed);
  EXPECT_EQ(e.wavelength_ratio, d.wavelength_ratio);
  EXPECT_EQ(e.angle, d.angle);
  EXPECT_EQ(e.C_X, d.C_X);
  EXPECT_EQ(e.C_Y, d.C_Y);
  EXPECT_EQ(e.C_N, d.C_N);

  // Angles that are not round in degrees are written in radians, exactly.
  ShipFile odd = f;
  odd.ship.wind.angle[1] = 1.2345678901234567;
  odd.ship.wave_drift.angle[1] = 0.1;
  odd.ship.wind_method.clear();
  std::ostringstream os;
  WriteShipFile(os, odd);
  const ShipFile odd_back = ParseShipFile(os.str(), "written.yaml");
  ExpectSameWind(odd, odd_back);
  EXPECT_EQ(odd_back.ship.wave_drift.angle, odd.ship.wave_drift.angle);
  EXPECT_EQ(os.str().find("method:"), std::string::npos);

  // Froude scaling: areas as lambda^2, lengths as lambda, the drift table's speed as
  // sqrt(lambda); the coefficients are kept.
  ShipFile model = f;
  FroudeScale(model, 4);
  EXPECT_EQ(model.ship.wind_areas.A_F, 1200.0 / 16);
  EXPECT_EQ(model.ship.wind_areas.A_SS, 900.0 / 16);
  EXPECT_EQ(model.ship.wind_areas.L_oa, 325.0 / 4);
  EXPECT_EQ(model.ship.wind_areas.B, f.ship.wind_areas.B / 4);
  EXPECT_EQ(model.ship.wind_areas.H_C, 3);
  EXPECT_EQ(model.ship.wind.A_L, 5200.0 / 16);
  EXPECT_EQ(model.ship.wind.L_oa, 325.0 / 4);
  EXPECT_EQ(model.ship.wind.x_mid, 1.5);
  EXPECT_EQ(model.ship.wind.C_Y[1], 0.8);
  EXPECT_DOUBLE_EQ(model.ship.wave_drift.speed, f.ship.wave_drift.speed / 2);
  EXPECT_EQ(model.ship.wave_drift.C_X, f.ship.wave_drift.C_X);
}

TEST(ShipFileWind, Errors) {
  const std::string base = Kvlcc2TextWithoutWind();
  const auto where = [&](const std::string& section, const std::string& at) {
    const std::string text = base + section;
    const std::size_t pos = text.find(at, base.size());
    EXPECT_NE(pos, std::string::npos) << at;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
    const int column = static_cast<int>(pos - text.rfind('\n', pos - 1));
    return "ship.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  };
  const auto edit = [](const char* section, const std::string& from, const std::string& to) {
    std::string s = section;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    return s;
  };
  // A required area missing (reported at the section's first key).
  const std::string no_length =
      edit(kWind, "  L_oa: {value: 325, unit: m, source: \"GA plan\"}\n", "");
  EXPECT_EQ(ErrorOf(base + no_length), where(no_length, "A_F:") + "wind: missing key 'L_oa'");
  const std::string zero = edit(kWind, "{value: 1200, unit: m2", "{value: 0, unit: m2");
  EXPECT_EQ(ErrorOf(base + zero),
            where(zero, "0, unit: m2") + "wind.A_F: expected a positive value, got 0");
  // The table: angles increasing from 0 to 180 deg, five numbers a row.
  const std::string down = edit(kWind, "[180, 0.5", "[60, 0.5");
  EXPECT_EQ(ErrorOf(base + down), where(down, "60, 0.5") +
                                      "wind.coefficients.points[2]: the angles must increase "
                                      "strictly from one to the next");
  const std::string short_of = edit(kWind, "[180, 0.5", "[170, 0.5");
  EXPECT_EQ(ErrorOf(base + short_of), where(short_of, "170, 0.5") +
                                          "wind.coefficients.points[2]: the last angle must be "
                                          "180 deg");
  const std::string start = edit(kWind, "[0, -0.6", "[5, -0.6");
  EXPECT_EQ(ErrorOf(base + start),
            where(start, "5, -0.6") + "wind.coefficients.points[0]: the first angle must be 0");
  const std::string row = edit(kWind, "[90, 0.05, 0.8, 0.02, 0.1]", "[90, 0.05, 0.8, 0.02]");
  EXPECT_EQ(ErrorOf(base + row), where(row, "[90, 0.05") +
                                     "wind.coefficients.points[1]: expected [angle, C_X, C_Y, "
                                     "C_N, C_K], got 4 numbers");
  const std::string rad = edit(kWind, "angle_unit: deg", "angle_unit: m");
  EXPECT_EQ(ErrorOf(base + rad),
            where(rad, "m\n    points") +
                "wind.coefficients.angle_unit: unit 'm' is a unit of length; "
                "expected a angle unit (deg, rad)");  // sic: yaml_reader.h's "a"
  // Neither the method nor the table.
  std::string neither = std::string(kWind).substr(0, std::string(kWind).find("  method:"));
  EXPECT_EQ(ErrorOf(base + neither), where(neither, "L_oa:") +
                                         "wind: give the method that builds the wind coefficients "
                                         "(method: isherwood, blendermann:<ship type> or "
                                         "fujiwara) or their table (coefficients)");
  const std::string method = edit(kWind, "method: isherwood", "method: hughes");
  EXPECT_EQ(ErrorOf(base + method), where(method, "hughes") +
                                        "wind.method: unknown wind method 'hughes'; expected "
                                        "isherwood, blendermann:<ship type> or fujiwara");
  EXPECT_EQ(ErrorOf(base + edit(kWind, "method: isherwood", "method: blendermann:tanker")),
            "no error");
  const std::string typo = edit(kWind, "  H_C:", "  H_CC:");
  EXPECT_EQ(ErrorOf(base + typo),
            where(typo, "H_CC:") + "wind: unknown key 'H_CC'; did you mean 'H_C'?");
  const std::string masts = edit(kWind, "masts: 2", "masts: 1.5");
  EXPECT_EQ(ErrorOf(base + masts),
            where(masts, "1.5") + "wind.masts: expected an integer from 0 to 100, got 1.5");

  // wave_drift: the rows and columns match the ratios and angles; the angles run 0..180 deg.
  const std::string rows = edit(kWaveDrift, ", [0, 0.05, 0]]", "]");
  EXPECT_EQ(ErrorOf(base + rows), where(rows, "[[0, 0.1") +
                                      "wave_drift.C_N: expected 3 rows (one per wavelength "
                                      "ratio), got 2");
  const std::string columns = edit(kWaveDrift, "[0, -2.0, 0]", "[0, -2.0]");
  EXPECT_EQ(ErrorOf(base + columns), where(columns, "[0, -2.0]") +
                                         "wave_drift.C_Y[1]: expected 3 values (one per angle), "
                                         "got 2");
  const std::string same = edit(kWaveDrift, "values: [0, 90, 180]", "values: [0, 90, 90]");
  EXPECT_EQ(ErrorOf(base + same), where(same, "90]") +
                                      "wave_drift.angles.values[2]: the angles must increase "
                                      "strictly from one to the next");
  const std::string last = edit(kWaveDrift, "values: [0, 90, 180]", "values: [0, 90, 150]");
  EXPECT_EQ(ErrorOf(base + last),
            where(last, "150") + "wave_drift.angles.values[2]: the last angle must be 180 deg");
  const std::string ratio = edit(kWaveDrift, "[0.3, 0.5, 1.0]", "[0.3, 0.3, 1.0]");
  EXPECT_EQ(ErrorOf(base + ratio), where(ratio, "0.3, 1.0") +
                                       "wave_drift.wavelength_ratios[1]: the wavelength ratios "
                                       "must increase strictly from one to the next");
  const std::string no_source = edit(kWaveDrift, "  source: \"model tests, test table\"\n", "");
  EXPECT_EQ(ErrorOf(base + no_source),
            where(no_source, "speed:") + "wave_drift: missing key 'source'");
  const std::string key = edit(kWaveDrift, "  C_N:", "  C_NN:");
  EXPECT_EQ(ErrorOf(base + key),
            where(key, "C_NN:") + "wave_drift: unknown key 'C_NN'; did you mean 'C_N'?");
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

// The optional uncertainty section: the standard errors of some coefficients and their
// correlation, read strictly, kept, written back exactly, and unchanged by Froude scaling.
const char* const kUncertainty =
    "\nuncertainty:\n"
    "  source: \"identified from the captive tests (covariance of the fit)\"\n"
    "  names: [hull.Y_v, hull.N_r, hull.N_v]\n"
    "  std_errors: [0.01, 0.002, 0.004]\n"
    "  correlation:\n"
    "    - [1, 0.9, 0.3]\n"
    "    - [0.9, 1, 0.2]\n"
    "    - [0.3, 0.2, 1]\n";

// The Kvlcc2 text with the section, `from` (which must occur in it) replaced by `to`; the
// position is that of the replacement plus `offset`.
Edit WithUncertainty(const std::string& from, const std::string& to, int offset = 0) {
  Edit e;
  e.text = Kvlcc2Text() + kUncertainty;
  const std::size_t at = e.text.find(from, e.text.find("\nuncertainty:"));
  EXPECT_NE(at, std::string::npos) << from;
  e.text.replace(at, from.size(), to);
  const std::size_t pos = at + offset;
  e.line = 1 + static_cast<int>(std::count(e.text.begin(), e.text.begin() + pos, '\n'));
  e.column = static_cast<int>(pos - e.text.rfind('\n', pos - 1));
  return e;
}

TEST(ShipFileUncertainty, ReadWrittenBackAndKeptByFroudeScaling) {
  const ShipFile f = ParseShipFile(Kvlcc2Text() + kUncertainty, "ship.yaml");
  ASSERT_TRUE(f.uncertainty);
  const CoefficientUncertainty& u = *f.uncertainty;
  EXPECT_EQ(u.source, "identified from the captive tests (covariance of the fit)");
  EXPECT_EQ(u.names, (std::vector<std::string>{"hull.Y_v", "hull.N_r", "hull.N_v"}));
  EXPECT_EQ(u.std_errors, (std::vector<double>{0.01, 0.002, 0.004}));
  ASSERT_EQ(u.correlation.rows(), 3);
  EXPECT_EQ(u.correlation(0, 1), 0.9);
  EXPECT_EQ(u.correlation(2, 1), 0.2);
  EXPECT_FALSE(LoadShipFile(test::DataPath("ships/kvlcc2.yaml")).uncertainty);

  ShipFile odd = f;  // numbers that need all their digits
  odd.uncertainty->std_errors[1] = 0.0021234567890123456;
  odd.uncertainty->correlation(0, 2) = odd.uncertainty->correlation(2, 0) = 1 / 3.0;
  std::ostringstream out;
  WriteShipFile(out, odd);
  const ShipFile back = ParseShipFile(out.str(), "written.yaml");
  ASSERT_TRUE(back.uncertainty);
  EXPECT_EQ(back.uncertainty->source, u.source);
  EXPECT_EQ(back.uncertainty->names, u.names);
  EXPECT_EQ(back.uncertainty->std_errors, odd.uncertainty->std_errors);
  EXPECT_EQ(back.uncertainty->correlation, odd.uncertainty->correlation);

  ShipFile model = f;
  FroudeScale(model, 45.714);
  EXPECT_EQ(model.uncertainty->std_errors, u.std_errors);  // non-dimensional: kept
  EXPECT_EQ(model.uncertainty->correlation, u.correlation);
}

TEST(ShipFileUncertainty, EachBadInputHasItsExactMessage) {
  const struct {
    const char *from, *to;
    int offset;
    std::string message;
  } cases[] = {
      {"hull.N_r, hull.N_v]", "hull.Nr, hull.N_v]", 0,
       "uncertainty.names[1]: unknown coefficient 'hull.Nr'; did you mean 'hull.N_r'?"},
      {"hull.N_r, hull.N_v]", "particulars.x_G, hull.N_v]", 0,
       "uncertainty.names[1]: unknown coefficient 'particulars.x_G'; expected a "
       "non-dimensional coefficient of this ship as group.name (hull.Y_v, "
       "interaction.gamma_R_pos, ...)"},
      {"hull.N_r, hull.N_v]", "hull.N_r, hull.Y_v]", 10,
       "uncertainty.names[2]: coefficient 'hull.Y_v' named twice"},
      {"[0.01, 0.002, 0.004]", "[0.01, 0.002]", 0,
       "uncertainty.std_errors: expected 3 standard errors (one per name), got 2"},
      {"0.002, 0.004]", "-0.002, 0.004]", 0,
       "uncertainty.std_errors[1]: expected a value >= 0, got -0.002"},
      {"    - [1, 0.9, 0.3]\n    - [0.9, 1, 0.2]\n    - [0.3, 0.2, 1]\n",
       "    - [1, 0.9, 0.3]\n    - [0.9, 1, 0.2]\n", 4,
       "uncertainty.correlation: expected 3 rows (one per name), got 2: the matrix must be "
       "square, 3 x 3"},
      {"[0.9, 1, 0.2]", "[0.9, 1]", 0,
       "uncertainty.correlation[1]: expected 3 values (one per name), got 2: the matrix must "
       "be square, 3 x 3"},
      {"[0.9, 1, 0.2]", "[0.9, 0.99, 0.2]", 6,
       "uncertainty.correlation[1][1]: the diagonal must be 1, got 0.99"},
      {"[1, 0.9, 0.3]", "[1, 0.9, 1.3]", 9,
       "uncertainty.correlation[0][2]: expected a correlation in [-1, 1], got 1.3"},
      {"[0.9, 1, 0.2]", "[0.8, 1, 0.2]", 1,
       "uncertainty.correlation[1][0]: the matrix is not symmetric: 0.8 here but 0.9 at "
       "uncertainty.correlation[0][1]"},
      {"  std_errors:", "  std_error:", 2,
       "uncertainty: unknown key 'std_error'; did you mean 'std_errors'?"},
  };
  for (const auto& c : cases) {
    const Edit e = WithUncertainty(c.from, c.to, c.offset);
    EXPECT_EQ(ErrorOf(e.text), Where(e) + c.message) << c.from << " -> " << c.to;
  }
  // Correlations each possible in pairs, impossible together.
  Edit e = WithUncertainty("    - [1, 0.9, 0.3]\n    - [0.9, 1, 0.2]\n    - [0.3, 0.2, 1]\n",
                           "    - [1, 0.9, 0.9]\n    - [0.9, 1, -0.9]\n    - [0.9, -0.9, 1]\n", 4);
  EXPECT_EQ(ErrorOf(e.text), Where(e) +
                                 "uncertainty.correlation: the matrix is not positive "
                                 "semi-definite (smallest eigenvalue -0.8): no set of "
                                 "coefficients has these correlations");
  e = WithUncertainty("  source: \"identified from the captive tests (covariance of the fit)\"\n",
                      "");
  e.column = 3;  // reported at the section's first key
  EXPECT_EQ(ErrorOf(e.text), Where(e) + "uncertainty: missing key 'source'");
}

// The covariance for a prediction: the section's values where it names a coefficient, a stated
// fraction of the value for the others (uncorrelated, listed as assumed).
TEST(ShipFileUncertainty, CovarianceFromTheSectionAndAStatedFraction) {
  const ShipFile f = ParseShipFile(Kvlcc2Text() + kUncertainty, "ship.yaml");
  const CoefficientCovariance c =
      UncertaintyCovariance(f, {"hull.N_r", "hull.Y_r", "hull.Y_v"}, 0.1);
  EXPECT_EQ(c.names, (std::vector<std::string>{"hull.N_r", "hull.Y_r", "hull.Y_v"}));
  EXPECT_EQ(c.assumed, std::vector<std::string>{"hull.Y_r"});
  ASSERT_EQ(c.covariance.rows(), 3);
  EXPECT_EQ(c.covariance(0, 0), 0.002 * 0.002);
  EXPECT_DOUBLE_EQ(c.covariance(1, 1), 0.0083 * 0.0083);  // 10 % of Y_r = 0.083
  EXPECT_EQ(c.covariance(2, 2), 0.01 * 0.01);
  EXPECT_EQ(c.covariance(0, 2), 0.002 * 0.01 * 0.9);
  EXPECT_EQ(c.covariance(2, 0), c.covariance(0, 2));
  EXPECT_EQ(c.covariance(0, 1), 0);
  EXPECT_EQ(c.covariance(1, 2), 0);
  // No names: the section's own.
  const CoefficientCovariance all = UncertaintyCovariance(f, {}, 0.1);
  EXPECT_EQ(all.names, f.uncertainty->names);
  EXPECT_TRUE(all.assumed.empty());
  EXPECT_EQ(all.covariance(1, 2), 0.002 * 0.004 * 0.2);
  // Without a section every name is assumed.
  const ShipFile plain = LoadShipFile(test::DataPath("ships/kvlcc2.yaml"));
  const CoefficientCovariance est = UncertaintyCovariance(plain, {"hull.Y_v"}, 0.05);
  EXPECT_EQ(est.assumed, std::vector<std::string>{"hull.Y_v"});
  EXPECT_DOUBLE_EQ(est.covariance(0, 0), 0.05 * 0.315 * 0.05 * 0.315);
  EXPECT_THROW(UncertaintyCovariance(plain, {"hull.Y_x"}, 0.05), std::invalid_argument);
  EXPECT_THROW(UncertaintyCovariance(plain, {"hull.Y_v", "hull.Y_v"}, 0.05), std::invalid_argument);
  EXPECT_THROW(UncertaintyCovariance(plain, {"hull.Y_v"}, -0.05), std::invalid_argument);
}

}  // namespace
}  // namespace mmgkit
