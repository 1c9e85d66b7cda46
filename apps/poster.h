// The wheelhouse poster and pilot card after IMO A.601(15) (apps/ internal; docs/poster.md):
// the manoeuvres of one ship in one loading condition, simulated (BuildPoster), then drawn once
// with Cairo (DrawPoster) onto a PDF or an SVG surface (WritePoster).
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/manoeuvre_analysis.h"
#include "mmgkit/simulate/time_history.h"

// Cairo's context, declared as cairo.h does, so that this header needs no Cairo include path.
typedef struct _cairo cairo_t;

namespace mmgkit::app::cli {

// Shallow water of the poster: h/d = 1.2, the depth at which A.601(15)-style posters and most
// pilot cards give the shallow-water turning circle (a ratio, not a rule of the resolution).
inline constexpr double kPosterShallowDepthRatio = 1.2;

// One approach: speed and revolutions (of the order named), steady straight running.
struct PosterApproach {
  std::string order;  // "sea speed" (the ship file's approach) or a telegraph order
  double speed = 0;   // [m/s]
  double n = 0;       // [1/s]
};

// A 35 deg (or the gear's maximum) turn each way from one approach in one depth.
struct PosterTurnSet {
  std::string title;
  double depth = std::numeric_limits<double>::infinity();  // [m]
  PosterApproach approach;
  double rudder = 0;  // [rad]
  // [0] port, [1] starboard: the indices and the track up to 360 deg of heading change.
  TurningIndices turn[2];
  std::vector<Sample> track[2];
  std::string failure[2];       // why a run ended without its indices (empty: it did not)
  double max_heel[2] = {0, 0};  // largest |roll| within the first circle [rad] (0: no roll)
  // Why neither run was made (empty: they were): no steady approach, or aground by squat.
  std::string not_run;
  bool aground = false;  // not run: ICORELS Fnh > 0.7 or under-keel clearance <= 0
  // Shallow water: ICORELS bow squat, under-keel clearance [m] and depth Froude number at the
  // approach speed (the run's highest), as AddEnvironmentToRun (report.cc) notes them.
  std::optional<double> squat, ukc, Fnh;
};

// A crash stop (engine order astern) or a stop engine (coasting) from one approach.
struct PosterStop {
  std::string title;
  PosterApproach approach;
  double order_n = 0;  // [1/s]
  bool coasting = false;
  std::optional<StoppingIndices> stopping;  // crash stop
  std::optional<CoastingIndices> coast;     // stop engine: to 50 % and 25 % of the speed
  std::vector<Sample> track;
  double end_time = 0;  // [s], of the run
  std::string failure;  // why the run ended without reaching its end (empty: it did not)
  std::string not_run;  // why the run was not made (no steady approach; empty: it was)
};

// A row of the speed table: telegraph order, revolutions, steady speed ahead.
struct PosterSpeedRow {
  std::string order;
  double fraction = 0;  // of the rated revolutions (NaN for the sea-speed row)
  double n = 0;         // [1/s]
  // Steady straight running [m/s] (none: no balance found); the sea-speed row gives the
  // approach speed of the sea-speed runs instead, and its balance in `steady`.
  std::optional<double> speed;
  std::optional<double> steady;         // sea-speed row: steady straight running at its rpm
  std::optional<double> speed_shallow;  // steady at h/d = kPosterShallowDepthRatio
  std::string why, why_shallow;         // why a speed is missing
  // ICORELS bow squat at the steady speed in water of h/d = kPosterShallowDepthRatio [m], and
  // the depth Froude number it belongs to (the formula is for Fnh <= 0.7).
  std::optional<double> squat, squat_Fnh, ukc;  // ukc: depth - draught - squat [m]
};

// A lateral thruster (or all of them turning the ship together) at full thrust from a steady
// approach: heading change and rate of turn a minute after the order.
struct PosterThrusterRow {
  std::string what;
  double speed = 0;             // approach [m/s]
  double heading_change = 0;    // at 60 s [rad]
  double rate_of_turn = 0;      // at 60 s [rad/s]
  double rate_of_turn_end = 0;  // at the end of the run [rad/s]
  double duration = 0;          // [s]
};

struct PosterData {
  std::string ship, ship_path, description, loading_condition, version;
  double L = 0, B = 0, d = 0, displacement = 0, rho = 0;  // [m], [m^3], [kg/m^3]
  double scale = 1;                                       // Froude scale of the ship file
  int propellers = 1, rudders = 1;
  double D_P = 0, A_R = 0, rudder_max = 0, rudder_rate = 0;  // [m], [m^2], [rad], [rad/s]
  std::string shaft;                // how the shaft turns (RunContext::shaft)
  double sea_speed = 0, sea_n = 0;  // the approach at sea speed [m/s], [1/s]
  std::string sea_n_source;         // where its revolutions came from (RunContext::n_source)
  double rated_n = 0;               // the engine's MCR revolutions [1/s]; 0 without an engine
  double telegraph_rated_n = 0;     // the revolutions the telegraph fractions refer to [1/s]
  std::string telegraph_rated_source;
  bool engine_driven = false;          // an engine model turns the shaft (else n set at once)
  bool estimated_model = false;        // coefficients estimated from particulars
  std::string caveat;                  // ImoCaveat of the runs' conditions (empty: none)
  std::vector<bool> thruster_assumed;  // per thruster: its ship-file data say "assumed"
  std::vector<std::string> thrusters;  // "bow: 165 kN at x = 75 m"
  double dt = 0;                       // time step [s]
  double shallow_depth = 0;            // [m]
  std::vector<PosterTurnSet> turns;    // deep full, deep slow, shallow full, shallow slow
  std::vector<PosterStop> stops;       // crash stop full, half; coasting full, half
  std::vector<PosterSpeedRow> speeds;  // the telegraph's ahead orders, then the sea speed
  std::vector<PosterThrusterRow> thruster_rows;
  std::optional<ZigZagIndices> zigzag;  // 10/10, starboard first, at sea speed, deep water
  double zigzag_speed = 0;
  std::vector<std::string> notes;  // what qualifies the numbers
  // Crash-stop notes printed in the stopping box (the footer repeats none of them).
  std::vector<std::string> stop_notes;
};

// The text of a turning-table cell or a panel's plot for a run that was not made or failed:
// "\u2014 (aground by squat)", "\u2014 (not run)", "\u2014 (ended early)"; empty for a run
// with its indices.
std::string PosterTurnGap(const PosterTurnSet& t, int side);

// Runs every manoeuvre of the poster for the ship of `s` (Prepare: its model is the calm water
// one; deep unless --depth was given, which the poster refuses).
PosterData BuildPoster(const Setup& s);

// A3 landscape in points (420 x 297 mm).
inline constexpr double kPosterWidth = 420 / 25.4 * 72, kPosterHeight = 297 / 25.4 * 72;

void DrawPoster(cairo_t* cr, const PosterData& data);
// The poster as PDF or SVG bytes ("pdf" or "svg"); throws std::runtime_error if Cairo fails.
std::string RenderPoster(const PosterData& data, const std::string& format);
// "pdf" or "svg" from the path's extension (case-insensitive), else a UsageError.
std::string PosterFormat(const std::string& path);
// Renders, then writes all-or-nothing (OutputSet): a failure leaves no file.
void WritePoster(const std::string& path, const PosterData& data);
// The poster's numbers (the --json summary).
nlohmann::json PosterJson(const PosterData& data);

}  // namespace mmgkit::app::cli
