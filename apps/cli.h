// What every command of the command line shares (apps/ internal): common options, the ship and
// its approach condition, a run's outputs.
#pragma once

#include <boost/program_options.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mmgkit/app/output.h"
#include "mmgkit/app/report.h"
#include "mmgkit/database/captive_data.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/estimators/estimate.h"
#include "mmgkit/identify/captive.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit::app::cli {

namespace po = boost::program_options;

inline constexpr double kDeg = kPi / 180;
inline constexpr double kKnot = 1852.0 / 3600.0;

// A command line the program cannot act on (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run of a command inside another program (mmgkit batch, the Python package): while a Capture
// lives on a thread, the commands there print nothing. Their JSON summary and warnings are kept
// here (files asked for with --csv, --svg, --json FILE are still written), a ship file is read
// once per study (`ships`), and a scenario file's text can be given instead of its file.
struct ShipCache;
struct Capture {
  nlohmann::json summary;             // what --json would hold
  std::vector<std::string> warnings;  // what would have gone to standard error
  ShipCache* ships = nullptr;         // loads each ship file once (shared between threads)
  // Set in the ship taken from `ships` before the command sees it: coefficient (key, value).
  std::vector<std::pair<std::string, double>> coefficients;
  std::string scenario_path, scenario_text;  // `run` reads this text for this path
  // The ship the command runs instead of reading its SHIP argument (a ship built or changed in
  // memory; the argument then only names it in messages).
  const ShipFile* ship = nullptr;
  // With keep_history, the time history of the command's run (WriteRunOutputs; a scenario's),
  // and of each of its runs where it makes several (pullout: starboard, then port).
  bool keep_history = false;
  std::optional<TimeHistory> history;
  std::vector<TimeHistory> histories;
  Capture();
  ~Capture();
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
};
// The capture of this thread, or null.
Capture* CurrentCapture();
// A warning: to the capture, else to standard error ("warning: " + message).
void Warn(const std::string& message);
// Ship files read once: a ship loaded for the first time under `key` (its path and the estimate
// options) is kept, and every later request gets a copy. Thread-safe.
struct ShipCache {
  ShipFile Load(const std::string& path, const EstimateOptions& options);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const ShipFile>> ships_;
};

// A file path as given, else the bundled data/FOLDER/NAME.yaml (installed copy first).
std::string ResolveBundled(const std::string& name, const char* folder, const char* what);
std::string ResolveShip(const std::string& ship);
unsigned HelpWidth();
po::options_description EstimationOptions();
EstimateOptions EstimateOptionsFrom(const po::variables_map& vm);
ShipFile LoadShipFrom(const po::variables_map& vm, const char* key);
// The ship file or bundled ship `ship` (through the capture's cache when there is one).
ShipFile LoadShipFrom(const std::string& ship, const po::variables_map& vm);
po::options_description SimulationOptions();
po::options_description OutputOptions();
po::variables_map Parse(const std::vector<std::string>& args, const po::options_description& o,
                        const char* positional_name);
po::variables_map Parse(const std::vector<std::string>& args, const po::options_description& o,
                        const po::positional_options_description& pos);
// Comma-separated names, spaces trimmed, empty ones skipped.
std::vector<std::string> SplitNames(const std::string& list);
// UsageError for a number option that is infinite or NaN.
void RequireFiniteNumbers(const po::variables_map& vm);
// --uncertainty, --uncertain NAMES, --relative-std PCT, and the covariance they give for `file`
// (none when neither is given); UsageError for what cannot be propagated.
po::options_description CoefficientUncertaintyOptions();
std::optional<CoefficientCovariance> CoefficientCovarianceFrom(const po::variables_map& vm,
                                                               const ShipFile& file);
std::string PortableName(const std::string& name);
std::string Dump(const nlohmann::json& j);
// Adds the --json file to the set and commits it; prints the JSON (--json -) or else the text.
void CommitWithSummary(const po::variables_map& vm, OutputSet& out, const nlohmann::json& j,
                       const std::string& text);
int Side(const std::string& s, const char* option);
// Coefficient names to fit: at least one, none twice, each one the ship has; else a UsageError
// that names `option` ("--fit") and lists the known names.
void CheckFitNames(const Ship<double>& ship, const std::vector<std::string>& names,
                   const char* option);
// Whether captive data at `path` are of a model of 1:scale of `ship` (already scaled;
// SuggestCaptiveScale): the warnings of a mismatch when the scale was given; when it was not, a
// UsageError that tells how to give it (`scale_word`: "--scale " or "scale=").
std::vector<std::string> CheckCaptiveScale(const ShipFile& ship, const CaptiveData& data,
                                           const std::string& path, double scale, bool scale_given,
                                           const std::string& scale_word);
// The ship with a fit's values, each source saying where it was identified (`what`), with its
// standard error and the fit's status (`unusable_note` where the fit is not usable), and the
// fit's covariance as the uncertainty section (determined coefficients only).
ShipFile FittedShip(const ShipFile& ship, const FitResult& fit, const std::string& what,
                    const std::string& unusable_note);

// The ship, its model and the approach condition, from the common options.
struct Setup {
  ShipFile file;
  Environment environment;  // --depth
  std::optional<MmgModel<double>> model;
  RunContext context;
  Approach approach;
  Integration integration;
};

Setup Prepare(const po::variables_map& vm);
// A speed option [m/s]: a number in m/s or with a unit ("2kn", "1.5m/s").
double SpeedOption(const po::variables_map& vm, const char* option);
// Estimates the wave drift coefficients of a ship whose file gives none (with a warning).
void CompleteWaveDrift(ShipFile& f, double speed);
// A regular wave within the ship's drift table and not breaking, else UsageError naming `what`.
void CheckWaves(const Waves& w, const ShipFile& f, const std::string& what, double scale);
void WriteRunOutputs(const po::variables_map& vm, const Run& run, double L, const RunContext* c);
std::optional<po::variables_map> ParseOrHelp(const std::vector<std::string>& args,
                                             const po::options_description& o,
                                             const char* positional_name);
// The same with several positional arguments (SHIP LOG...).
std::optional<po::variables_map> ParseOrHelp(const std::vector<std::string>& args,
                                             const po::options_description& o,
                                             const po::positional_options_description& pos);
double RudderOrder(const po::variables_map& vm, const char* option, const char* side_option,
                   double max_rudder);

}  // namespace mmgkit::app::cli
