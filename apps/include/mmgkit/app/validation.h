// Prediction beside measurement: a measured log replayed through a model (simulate/replay.h),
// the indices of both, the time-series errors, and the figures, tables and HTML report of
// `mmgkit compare` and `mmgkit validate`. Presentation only; the numbers come from simulate/.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mmgkit/simulate/replay.h"
#include "mmgkit/simulate/time_history.h"
#include "mmgkit/simulate/uncertainty.h"

namespace mmgkit::app {

// One index of a run (in the unit shown: L, deg, s or a ratio): measured; predicted, by the
// model steering the same manoeuvre itself (the rudder reversed when its own heading reaches the
// check angle) from the log's execute; and replayed, the replay of the log's own inputs (a
// zig-zag's rudder then reverses when the measured ship's did).
struct IndexPair {
  std::string key;   // "tactical_diameter_L", "overshoot_1_deg", ...
  std::string name;  // "tactical diameter"
  std::string unit;  // "L", "deg", "s", ""
  std::optional<double> measured, predicted, replayed;
  std::optional<double> predicted_sd;  // standard deviation of the prediction, where known
  int decimals() const { return unit == "L" ? 2 : unit.empty() ? 3 : 1; }  // as printed
  std::optional<double> difference() const {
    if (!measured || !predicted) return std::nullopt;
    return *predicted - *measured;
  }
};

struct Comparison {
  std::string id;        // file stem of the log
  std::string log_path;  // as given
  std::string ship;      // ship name
  std::string ship_path;
  double L = 0;          // [m]
  bool zigzag = false;   // analysed as a zig-zag (the rudder reverses), else as a turn
  bool analysed = true;  // indices and the own manoeuvre made (else replay errors only)
  TimeHistory measured;
  Replay replay;
  ReplayErrors errors;
  // The model's own manoeuvre from the measured execute (speed, revolutions, heading, rudder
  // angle and side; a zig-zag's check angle), in the log's time and frame; empty if the log has
  // no execute the analysis finds.
  TimeHistory manoeuvre;
  // That manoeuvre's order and approach (speed [m/s], revolutions [1/s]), for its uncertainty.
  std::optional<UncertainManoeuvre> own;
  double own_speed = 0, own_revolutions = 0, own_dt = 0;
  std::optional<double> check;  // the measured zig-zag's check angle, for every analysis [rad]
  std::vector<IndexPair> indices;
  std::vector<std::string> notes;  // what qualifies the numbers: analysis failures, wind, ...
};

// How a log is analysed: as a turn, a zig-zag, not at all (replay errors only: random orders,
// berthing), or by its rudder (kAuto: a zig-zag if the rudder reverses; neither if after the
// execute the rudder does not stay at one angle, or switch between +- one angle, most of the
// time: StandardManoeuvreShare).
enum class Analysis { kAuto, kTurn, kZigZag, kNone };

// The share of the time from the execute to the last time at the order (a pull-out or the end
// of a run comes after) the rudder spends within 2 deg of the order: the angle held longest (on
// its side for a turn, at +- that angle for a zig-zag); 0 when that span is less than half
// the time after the execute.
double StandardManoeuvreShare(const TimeHistory& log, bool zigzag);
// Why `log` is not a standard turn (zig-zag) by that share, or "" if it is one.
std::string NotStandardManoeuvre(const TimeHistory& log, bool zigzag);

// Replays `log` through the ship (of length L) and analyses both as `analysis` says.
Comparison CompareLog(const Ship<double>& ship, const std::string& ship_name,
                      const std::string& ship_path, TimeHistory log, const std::string& log_path,
                      const Environment& environment, const ReplayOptions& options,
                      Analysis analysis = Analysis::kAuto);

// Fills each predicted index's standard deviation (IndexPair::predicted_sd) by propagating
// `coefficients` through the model's own manoeuvre, linearised (simulate/uncertainty.h); a note
// says what could not be done.
void AddPredictionUncertainty(Comparison& c, const Ship<double>& ship,
                              const CoefficientCovariance& coefficients);

// The run's figure: trajectory (north up, in L), and heading, rate of turn, speed, drift
// angle, rudder angle and revolutions against time: measured, replayed and the model's own
// manoeuvre.
std::string ComparisonSvg(const Comparison& c);
// t and both histories side by side, SI units, angles in degrees.
std::string ComparisonCsv(const Comparison& c);
nlohmann::json ComparisonJson(const Comparison& c);
std::string ComparisonText(const Comparison& c);

// Predicted against measured over many runs (the Mitsui paper's Figs. 6-7): one point per run
// with an error bar where the prediction's standard deviation is known, the 1:1 line and a band
// of +-`band` (relative when `relative`, else in the index's unit).
std::string ScatterSvg(const std::vector<Comparison>& runs, const std::vector<std::string>& keys,
                       const std::string& title, double band, bool relative);

// A standalone HTML validation report: per-run figures (file names `figure_of(run)`), the index
// table, the error table and the scatter plots (file names given).
std::string ValidationHtml(const std::vector<Comparison>& runs,
                           const std::vector<std::pair<std::string, std::string>>& scatters,
                           const std::string& title);

}  // namespace mmgkit::app
