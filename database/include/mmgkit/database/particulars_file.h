// Particulars files (format mmgkit-particulars/1): the main dimensions of hull, propeller and
// rudder that a designer knows, from which the estimators build a complete model; optionally any
// subset of measured coefficients, which override their estimates. See docs/particulars_file.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mmgkit {

// Design data in SI units and radians. Optional values are empty when the file does not give
// them; the estimators then say what they assumed.
struct DesignParticulars {
  // Hull.
  double L_pp = 0;                     // [m]
  double B = 0;                        // [m]
  double d_fore = 0, d_aft = 0;        // draughts at the perpendiculars [m]
  std::optional<double> C_B;           // block coefficient (or from the displacement)
  std::optional<double> displacement;  // [m^3] (or from C_B)
  std::optional<double> x_G;           // centre of gravity from midship, + forward [m]
  std::optional<double> lcb;           // centre of buoyancy from midship, + forward [m]
  std::optional<double> C_M, C_P, C_WP;
  std::optional<double> L_wl;     // [m]
  double A_BT = 0, h_B = 0;       // bulb transverse area [m^2], its centroid above keel [m]
  double A_T = 0;                 // immersed transom area [m^2]
  double C_stern = 0;             // Holtrop's stern shape: -10 V, 0 normal, +10 U
  std::optional<double> k_zz;     // yaw radius of gyration over L_pp
  std::optional<double> KG, GM;   // [m]
  double water_density = 1025;    // [kg/m^3]
  double water_temperature = 15;  // [deg C] (for the viscosity)

  // Propeller (single screw).
  double D_P = 0;    // [m]
  double P_D = 0;    // pitch ratio (at 0.7 R)
  double Ae_A0 = 0;  // expanded blade area ratio
  int blades = 0;
  std::optional<double> x_P;  // position from midship, + forward [m]

  // Rudder.
  double A_R = 0;                     // movable area [m^2]
  double H_R = 0;                     // span [m]
  std::optional<double> x_R;          // rudder stock from midship, + forward [m]
  std::string rudder_type;            // free text: "semi-balanced horn", "spade", ...
  std::optional<double> rudder_rate;  // [rad/s]
  std::optional<double> rudder_max;   // [rad]

  // Above-water areas, for wind (Isherwood 1972 symbols).
  std::optional<double> L_oa, A_F, A_L, A_SS, wind_C, S_P;  // [m], [m^2], [m]
  std::optional<int> masts;

  // Engine and service.
  std::string engine_type;    // slow_speed_diesel, medium_speed_diesel, steam_turbine,
                              // electric (or empty)
  std::optional<double> MCR;  // [W]
  double approach_speed = 0;  // [m/s]
  std::optional<double> propeller_revolutions;  // [1/s] at the approach speed

  // Lateral thrusters: position from midship [m], + forward, and diameter [m].
  struct Thruster {
    double x = 0, D = 0;
  };
  std::vector<Thruster> thrusters;

  double d() const { return 0.5 * (d_fore + d_aft); }
  double trim() const { return d_aft - d_fore; }  // + by the stern [m]
};

struct ParticularsFile {
  std::string path, name, description;
  DesignParticulars particulars;
  std::map<std::string, std::string> sources;  // "hull.B" -> where the value came from
  // Measured or published coefficients that override their estimates, by "group.name" as in
  // ship files ("hull.Y_v", "interaction.t_P", ...), with their sources in `sources`.
  std::map<std::string, double> coefficients;
  std::map<std::string, std::string> references;
};

ParticularsFile LoadParticularsFile(const std::string& path);
ParticularsFile ParseParticularsFile(const std::string& text, const std::string& path);

// The `format:` of a YAML file ("mmgkit-ship/1", "mmgkit-particulars/1"), or "" if none.
std::string FileFormat(const std::string& path);
// A file's text and its format, read once (so that the caller parses it once, not twice).
struct FormattedText {
  std::string format, text;
};
FormattedText ReadFormattedFile(const std::string& path);

}  // namespace mmgkit
