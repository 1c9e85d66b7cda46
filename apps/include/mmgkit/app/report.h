// What the command line shows and writes about a run: JSON indices, text tables, SVG plots and
// the HTML report of a standard set. Presentation only; the numbers come from simulate/.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mmgkit/app/output.h"
#include "mmgkit/app/svg_plot.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/estimators/estimate.h"
#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/imo.h"
#include "mmgkit/simulate/manoeuvre_analysis.h"
#include "mmgkit/simulate/sensitivity.h"
#include "mmgkit/simulate/simulation.h"
#include "mmgkit/simulate/time_history.h"

namespace mmgkit::app {

// The conditions of the runs (one ship, one approach).
struct RunContext {
  std::string ship;           // ship name
  std::string ship_path;      // ship file
  double L = 0;               // [m]
  double B = 0;               // beam [m], for the ship outline in trajectories
  double d = 0;               // draught [m]
  double displacement = 0;    // [m^3]
  double scale = 1;           // Froude scale ratio applied (1 = as in the file)
  double approach_speed = 0;  // [m/s]
  double n = 0;               // propeller revolutions [1/s]
  std::string n_source;       // "given" or "self-propulsion"
  // How the shaft turns: "revolutions held at the order", or the engine that drives it.
  std::string shaft = "revolutions held at the order";
  double rated_n = 0;  // the engine's rated (MCR) revolutions [1/s]; 0 without an engine
  // The revolutions the telegraph table's fractions multiply [1/s]: the engine's rating, else
  // those of the ship file's service point taken as 85 % MCR; 0: from the approach (c.n).
  double telegraph_n = 0;
  double dt = 0;                                           // [s]
  double max_rudder = 0;                                   // [rad]
  double depth = std::numeric_limits<double>::infinity();  // uniform water depth [m]
  double current_north = 0, current_east = 0;              // uniform current over ground [m/s]
  std::string disturbance;            // wind and waves, and the approach in them (empty: calm)
  ImoConditions imo;                  // the MSC.137(76) standard conditions these runs meet
  std::vector<std::string> warnings;  // of the ship file or its estimate (validity ranges, ...)
  // The ship file, for the report's particulars and coefficient tables with each value's
  // provenance; null: the tables are left out. Must outlive the report's writing.
  const ShipFile* file = nullptr;
};

// One analysed manoeuvre.
struct Run {
  std::string id;     // file stem, e.g. "turn_35_starboard"
  std::string title;  // e.g. "35 deg turning circle to starboard"
  TimeHistory history;
  std::optional<TurningIndices> turning;
  std::optional<ZigZagIndices> zigzag;
  // The other standard manoeuvres (one of these, or turning, or zigzag, is set).
  std::optional<SpiralIndices> spiral;
  std::optional<ReverseSpiralIndices> reverse_spiral;
  std::optional<StoppingIndices> stopping;
  std::optional<CoastingIndices> coasting;
  std::optional<SpeedChangeIndices> speed_change;
  std::optional<CourseChangeIndices> course_change;
  std::vector<ImoCriterion> imo;
  std::vector<std::string> notes;  // what qualifies the numbers (printed beside them)
};

// The note of an engine order run with the revolutions set at once (no engine model).
extern const char* const kInstantRevolutions;

// JSON and text of a run that is none of turning and zig-zag (RunJson, RunText call these).
nlohmann::json ManoeuvreJson(const Run& run, double L);
std::string ManoeuvreText(const Run& run, double L);

// Propeller revolutions of an approach: `given` if set; else the ship file's
// service.propeller_revolutions when the approach is at the file's own speed; else the
// self-propulsion point at `speed`. `source` says which ("given", "ship file",
// "self-propulsion").
struct Revolutions {
  double n = 0;  // [1/s]
  std::string source;
};
Revolutions ApproachRevolutions(const ShipFile& file, const MmgModel<double>& model, double speed,
                                std::optional<double> given = std::nullopt);

// Analyses `history` as a turn or a zig-zag and applies the IMO criteria under `conditions`.
Run AnalyzeRun(std::string id, std::string title, TimeHistory history, bool zigzag, double check,
               double L, double max_rudder, const ImoConditions& conditions);

// The conditions of a measured run: unknown (a log records neither depth, weather nor loading).
ImoConditions MeasuredRunConditions();

// Indices with the keys advance_L, transfer_L, tactical_diameter_L, steady_speed_ratio,
// overshoots_deg, imo, ... (null where a run does not define a value).
nlohmann::json RunJson(const Run& run, double L);
nlohmann::json ImoConditionsJson(const ImoConditions& c);
nlohmann::json ImoOverallJson(const ImoOverall& o);
// The overall verdict in words (given, or why not).
std::string ImoOverallText(const ImoOverall& o);
nlohmann::json ContextJson(const RunContext& c);

// One line: ship, approach speed, propeller revolutions (and where they came from), step.
std::string ConditionsText(const RunContext& c);

// A few readable lines of the indices and IMO verdicts (with their caveat).
std::string RunText(const Run& run, double L, const ImoConditions& conditions);

// Trajectories of turning runs in ship lengths (east to the right, north up), the advance and
// tactical-diameter points marked, and with `beam` > 0 the ship's outline every 2 L of track.
// What the water adds to an analysed run: in shallow water a note of the least under-keel
// clearance (ICORELS squat at the run's highest speed); in a uniform current the positions moved
// over ground (the run was simulated and analysed through the water) and a note saying so.
void AddEnvironmentToRun(Run& run, const RunContext& c);

// The waterline outline of a ship of length L and beam B at a sample, in plot axes (east / L,
// north / L), as one closed polyline.
Series ShipOutline(const Sample& a, double L, double B);

std::string TrajectorySvg(const std::vector<const Run*>& runs, double L, const std::string& title,
                          double beam = 0);
// Heading deviation and rudder angle against time of zig-zag runs, the +/- check-angle lines
// and each overshoot marked; the legend below the plot.
std::string ZigZagSvg(const std::vector<const Run*>& runs, const std::string& title);

// The spiral's steady rate of turn r' against the rudder angle, each branch in the order run,
// the hysteresis loop (if any) shaded between the branches' jumps.
std::string SpiralSvg(const Run& spiral, const std::string& title);
// Time histories of `runs`, one panel per name of `panels` ("speed", "heading", "rate of turn",
// "rudder", "roll", "propeller"; roll left out where nothing heels), stacked in one SVG.
std::string HistoriesSvg(const std::vector<const Run*>& runs, const std::string& title,
                         const std::vector<std::string>& panels = {"speed", "rate of turn", "roll",
                                                                   "propeller"});
// The start of a standalone HTML page of the reports (head, the one style sheet, <body>).
std::string HtmlPageStart(const std::string& title);
// HTML tables of the ship's particulars and every coefficient, each with its value in the units
// people use and where it came from (given, estimated by which formula, identified from which
// data), and the file's references; table ids "particulars" and "coefficients".
std::string ProvenanceHtml(const ShipFile& f);
// Several standalone SVG documents stacked top to bottom in one (each keeps its own size).
std::string StackSvg(const std::vector<std::string>& documents);

// Every coefficient of an estimate with its provenance; with `other`, its value and the ratio.
std::string EstimateTable(const Estimate& e, const ShipFile* other);
// Sensitivity rows, largest effect on the tactical diameter first.
std::string SensitivityTable(const SensitivityResult& r, double step);

struct Figure {
  std::string file, caption;
};

// The standard set: 35 deg turns to port and starboard with pull-out, 10/10 and 20/20 zig-zags
// starting each way, analysed under c.imo.
std::vector<Run> SimulateStandardSet(const MmgModel<double>& model, const Approach& approach,
                                     const Integration& integration, const RunContext& c);
// Adds the set's files to `out` in `dir` (a CSV per run, summary.json, the SVG figures and
// report.html); returns the overall IMO verdict written there.
ImoOverall AddStandardSetOutputs(const std::vector<Run>& runs, const RunContext& c,
                                 const std::string& dir, OutputSet& out);
// A standalone HTML page: conditions, a table of indices and IMO verdicts, the figures.
// `overall`: the overall IMO verdict in words (ImoOverallText).
std::string HtmlReport(const RunContext& c, const std::vector<Run>& runs,
                       const std::vector<Figure>& figures, const std::string& overall);

}  // namespace mmgkit::app
