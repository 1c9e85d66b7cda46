// `mmgkit run SCENARIO.yaml`: a scenario file's ship, environment and orders (apps/ internal).
// Its set-up (the scenario read, the ship loaded, the models and the initial revolutions) is
// shared with `mmgkit serve`, which runs the same scenario step by step.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "mmgkit/database/scenario_file.h"
#include "mmgkit/simulate/model.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit::app::cli {

int ScenarioCommand(const std::vector<std::string>& args);

// A scenario ready to run, as `mmgkit run` prepares it.
struct ScenarioSetup {
  ScenarioFile file;  // thrusters resolved, depth factors built for the ship
  ShipFile ship;
  std::unique_ptr<MmgModel<double>> model;  // the scenario's environment
  std::unique_ptr<MmgModel<double>> calm;   // the same without wind and waves
  double initial_n = 0;                     // [1/s]
  std::string initial_n_source;             // "given", "self-propulsion ...", "at rest: stopped"
  double rated_n = 0;  // the telegraph's reference [1/s]; 0: none (no telegraph orders)
  std::vector<std::string> warnings;  // the ship file's, then the set-up's
  std::size_t ship_warnings = 0;      // how many are the ship file's (LoadShipFrom warned them)
};

// Reads the scenario file `path` (from `text` instead where given, `path` then naming it), its
// ship (with the estimation options of `vm`), and checks and prepares it as `mmgkit run` does.
// Throws InputError or UsageError.
ScenarioSetup SetUpScenario(const std::string& path, const std::string* text,
                            const po::variables_map& vm);

// The --csv file of `mmgkit run`: six significant digits, or with `exact` the shortest text that
// reads back as the same double (std::to_chars), for byte comparisons; empty where none.
std::string ScenarioCsv(const ScenarioRun& run, bool exact);
// The shortest decimal text that reads back as exactly `v` (std::to_chars); v finite.
std::string ShortestNumber(double v);

// The contour depth = level of a depth grid by marching squares: segments (x0, y0, x1, y1),
// north and east [m].
std::vector<std::array<double, 4>> DepthContourSegments(const DepthGrid& g, double level);

}  // namespace mmgkit::app::cli
