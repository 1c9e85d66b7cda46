// mmgkit: the command line's commands and their dispatch. Parses, calls the library, writes
// outputs; no physics here. Exit status: 0 success, 1 runtime error (bad file, diverged
// simulation), 2 usage error.
#include "commands.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "batch_command.h"
#include "check_helm_command.h"
#include "cli.h"
#include "compare_command.h"
#include "manoeuvre_commands.h"
#include "mmgkit/app/output.h"
#include "mmgkit/app/report.h"
#include "mmgkit/app/validation.h"
#include "mmgkit/database/input_error.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/estimators/estimate.h"
#include "mmgkit/identify/captive.h"
#include "mmgkit/identify/trials.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "mmgkit/simulate/sensitivity.h"
#include "mmgkit/simulate/simulation.h"
#include "mmgkit/simulate/uncertainty.h"
#include "poster_command.h"
#include "scenario_command.h"
#include "serve_command.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace mmgkit::app {
namespace {

using namespace cli;

const char* const kUsage =
    "usage: mmgkit COMMAND [options]\n"
    "\n"
    "commands:\n"
    "  turn SHIP       turning circle (default 35 deg to starboard)\n"
    "  zigzag SHIP     zig-zag (default 10/10, starboard first)\n"
    "  standard SHIP   35 deg turns both ways, 10/10 and 20/20 zig-zags both ways, with a report\n"
    "  spiral SHIP     Dieudonne spiral (the hysteresis loop of a course-unstable ship)\n"
    "  reverse-spiral SHIP  Bech reverse spiral (autopilot on yaw rate)\n"
    "  pullout SHIP    pull-out from steady turns both ways (residual rates of turn)\n"
    "  stop SHIP       crash stop (default full astern): head, track reach, IMO verdict\n"
    "  coast SHIP      stop engine: coasting to a fraction of the speed\n"
    "  speed-change SHIP  acceleration or deceleration by a telegraph order\n"
    "  course-change SHIP  course change / initial turning with counter-rudder\n"
    "  run SCENARIO    a scenario file: shallow water, channel banks, thrusters, tugs, orders\n"
    "  checkhelm SHIP  check helm, drift and speed loss in steady wind; the limit wind speed\n"
    "  analyze LOG     indices of a measured or simulated time history (MARIN, mmgkit CSV, NMEA)\n"
    "  compare SHIP LOG...  replay measured logs through the model: indices and histories side "
    "by side\n"
    "  validate SHIP --log LOG... -o DIR  HTML validation report over many runs (and ships)\n"
    "  batch STUDY -o DIR  many runs of one command or scenario with parameters varied (grid, "
    "random), on every core or under mpirun: one table, percentiles, exceedance probabilities\n"
    "  poster SHIP -o FILE  wheelhouse poster and pilot card (IMO A.601(15)) as PDF or SVG\n"
    "  serve SCENARIO  interactive simulator in the browser: rudder, telegraph, thrusters, tugs\n"
    "  estimate FILE   a complete ship file from principal particulars, with the provenance table\n"
    "  sensitivity SHIP  change of tactical diameter and overshoot per 10 % change of each "
    "coefficient\n"
    "  identify captive DATA --ship SHIP --fit NAMES   fit coefficients to captive-model tests\n"
    "  identify trials SHIP --log FILE --fit NAMES     fit coefficients to free-running logs\n"
    "\n"
    "SHIP is a ship file, a particulars file (estimated on the fly) or the name of a bundled ship\n"
    "(kvlcc2, kvlcc2_particulars, s175 with roll, onrt twin screw, esso_osaka low speed, pcc\n"
    "with large windage).\n"
    "'mmgkit COMMAND --help' lists the options of a command; 'mmgkit --version' the version.\n";

po::options_description UncertaintyOptionsDescription() {
  po::options_description o = CoefficientUncertaintyOptions();
  o.add_options()("samples", po::value<int>()->default_value(0, "0"),
                  "also sample the coefficients this many times (0: linearised only)");
  return o;
}

// What --uncertainty asks for, checked before anything is simulated.
struct UncertaintyRequest {
  CoefficientCovariance coefficients;
  UncertaintyOptions options;
  double relative = 0;
};

std::optional<UncertaintyRequest> PrepareUncertainty(const po::variables_map& vm, const Setup& s) {
  std::optional<CoefficientCovariance> cov = CoefficientCovarianceFrom(vm, s.file);
  if (!cov) return std::nullopt;
  if (vm.count("json") && vm["json"].as<std::string>() == "-")
    throw UsageError("the uncertainty is printed as a table: write the JSON to a file (--json F)");
  if (!s.environment.wind.calm() || !s.environment.waves.calm())
    throw UsageError("--uncertainty is for calm water (no --wind or --wave-height)");
  UncertaintyRequest r;
  r.coefficients = std::move(*cov);
  r.relative = vm["relative-std"].as<double>() / 100;
  UncertaintyOptions& o = r.options;
  o.speed = s.approach.speed;
  // The run's own revolutions when they were given or are the ship file's (the nominal then
  // equals the run printed above); at a self-propulsion point each draw solves its own.
  if (s.context.n_source != "self-propulsion") o.revolutions = s.approach.n;
  o.environment = s.environment;
  o.dt = s.integration.dt;
  o.samples = vm["samples"].as<int>();
  if (o.samples < 0) throw UsageError("--samples must be >= 0");
  return r;
}

// The indices' standard deviations, linearised (and sampled with --samples), as a table.
void PrintUncertainty(const std::optional<UncertaintyRequest>& request, const Setup& s,
                      const UncertainManoeuvre& m) {
  if (!request) return;
  const UncertaintyRequest& q = *request;
  const UncertaintyOptions& o = q.options;
  const UncertaintyResult r = PredictionUncertainty(s.file.ship, q.coefficients, m, o);
  const double L = s.context.L;
  std::printf(
      "uncertainty of the indices (+-1 standard deviation) from %zu coefficient%s (%zu with an "
      "assumed %.3g %% relative standard deviation), %s:\n",
      q.coefficients.names.size(), q.coefficients.names.size() == 1 ? "" : "s",
      q.coefficients.assumed.size(), q.relative * 100,
      o.revolutions ? "revolutions held at the run's for every draw"
                    : "each draw at its own self-propulsion point");
  std::printf("  %-26s %11s %12s %22s\n", "index", "nominal", "sd (linear)",
              o.samples ? "sampled mean +- sd" : "");
  for (const IndexUncertainty& i : r.indices) {
    const double k = i.unit == "m" ? 1 / L : i.unit == "rad" ? 1 / kDeg : 1;
    const char* unit = i.unit == "m" ? "L" : i.unit == "rad" ? "deg" : i.unit.c_str();
    const auto f = [&](const std::optional<double>& v) {
      if (!v) return std::string("-");
      char b[32];
      std::snprintf(b, sizeof b, "%.4g", *v * k);
      return std::string(b);
    };
    std::string name = i.name;
    std::replace(name.begin(), name.end(), '_', ' ');
    std::string sampled;
    if (o.samples) sampled = f(i.mean) + " +- " + f(i.std);
    std::printf("  %-26s %11s %12s %22s  %s%s\n", (name + " [" + unit + "]").c_str(),
                f(i.nominal).c_str(), f(i.linear_std).c_str(), sampled.c_str(),
                i.linear_note.c_str(),
                i.missing ? (" (" + std::to_string(i.missing) + " draws without it)").c_str() : "");
  }
  if (o.samples)
    std::printf("  %d draws simulated, %d rejected outside a physical bound, %d failed\n",
                r.simulated, r.rejected, r.failed);
  // A coefficient no index moves with: most likely one this ship's model does not use (a
  // standard hull term of a cross-flow ship, say).
  for (std::size_t j = 0; j < q.coefficients.names.size(); ++j) {
    bool moves = false, known = false;
    for (const IndexUncertainty& i : r.indices)
      if (j < i.gradient.size()) {
        known = true;
        moves |= i.gradient[j] != 0;
      }
    if (known && !moves)
      std::printf("  warning: %s changes no index: this ship's model does not use it\n",
                  q.coefficients.names[j].c_str());
  }
  for (const std::string& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
}

int Turn(const std::vector<std::string>& args) {
  po::options_description o("mmgkit turn SHIP [options]\nturning circle", HelpWidth(),
                            HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship");
  add("rudder", po::value<double>()->default_value(35, "35"),
      "rudder angle [deg], positive, at most the gear's limit");
  add("side", po::value<std::string>()->default_value("starboard"), "port or starboard");
  add("heading-change", po::value<double>()->default_value(720, "720"),
      "end of the turn: heading change [deg]");
  add("duration", po::value<double>(), "end of the turn: time [s] (whichever comes first)");
  add("pull-out", "after the turn, put the rudder amidships and record the pull-out");
  o.add(SimulationOptions()).add(OutputOptions()).add(UncertaintyOptionsDescription());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  const std::optional<UncertaintyRequest> uncertainty = PrepareUncertainty(vm, s);
  TurningCircle turn;
  turn.rudder = RudderOrder(vm, "rudder", "--side", s.context.max_rudder);
  turn.side = Side(vm["side"].as<std::string>(), "side");
  turn.heading_change = vm["heading-change"].as<double>() * kDeg;
  if (vm.count("duration")) turn.duration = vm["duration"].as<double>();
  turn.pull_out = vm.count("pull-out") > 0;
  const TimeHistory th = SimulateTurningCircle(*s.model, s.approach, turn, s.integration);
  char title[96];
  std::snprintf(title, sizeof title, "%g deg turning circle to %s", turn.rudder / kDeg,
                turn.side > 0 ? "starboard" : "port");
  WriteRunOutputs(
      vm, AnalyzeRun("turn", title, th, false, 0, s.context.L, s.context.max_rudder, s.context.imo),
      s.context.L, &s.context);
  PrintUncertainty(uncertainty, s, TurnManoeuvre(turn));
  return 0;
}

int ZigZagCommand(const std::vector<std::string>& args) {
  po::options_description o("mmgkit zigzag SHIP [options]\nzig-zag manoeuvre", HelpWidth(),
                            HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship");
  add("rudder", po::value<double>()->default_value(10, "10"),
      "rudder angle [deg], positive, at most the gear's limit");
  add("check", po::value<double>(), "check angle of heading deviation [deg] (default: rudder)");
  add("first", po::value<std::string>()->default_value("starboard"), "port or starboard first");
  add("reversals", po::value<int>()->default_value(4), "number of rudder reversals");
  o.add(SimulationOptions()).add(OutputOptions()).add(UncertaintyOptionsDescription());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  const std::optional<UncertaintyRequest> uncertainty = PrepareUncertainty(vm, s);
  ZigZag z;
  z.rudder = RudderOrder(vm, "rudder", "--first", s.context.max_rudder);
  z.check = vm.count("check") ? vm["check"].as<double>() * kDeg : z.rudder;
  if (!(z.check > 0)) throw UsageError("--check must be > 0");
  z.first_side = Side(vm["first"].as<std::string>(), "first");
  z.reversals = vm["reversals"].as<int>();
  if (z.reversals < 1) throw UsageError("--reversals must be at least 1");
  const TimeHistory th = SimulateZigZag(*s.model, s.approach, z, s.integration);
  char title[96];
  std::snprintf(title, sizeof title, "%g/%g zig-zag, %s first", z.rudder / kDeg, z.check / kDeg,
                z.first_side > 0 ? "starboard" : "port");
  WriteRunOutputs(vm,
                  AnalyzeRun("zigzag", title, th, true, z.check, s.context.L, s.context.max_rudder,
                             s.context.imo),
                  s.context.L, &s.context);
  PrintUncertainty(uncertainty, s, ZigZagManoeuvre(z));
  return 0;
}

int Standard(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit standard SHIP [options]\n35 deg turning circles to port and starboard (with "
      "pull-out), 10/10 and 20/20 zig-zags starting each way; CSV, JSON, SVG and an HTML report",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship");
  add("output,o", po::value<std::string>(), "output folder (default mmgkit-output/SHIPNAME)");
  o.add(SimulationOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  RunContext c = s.context;
  c.file = &s.file;  // the report's particulars and coefficients with their provenance
  const fs::path dir = vm.count("output") ? fs::path(vm["output"].as<std::string>())
                                          : fs::path("mmgkit-output") / PortableName(s.file.name);

  std::cout << ConditionsText(c);
  const std::vector<Run> runs = SimulateStandardSet(*s.model, s.approach, s.integration, c);
  for (const Run& r : runs) std::cout << RunText(r, c.L, c.imo);
  fs::create_directories(dir);
  OutputSet out;
  const ImoOverall overall = AddStandardSetOutputs(runs, c, dir.string(), out);
  std::cout << "IMO MSC.137(76) overall: " << ImoOverallText(overall) << "\n";
  out.Commit();
  std::cout << "wrote " << (dir / "report.html").string() << " (open it in a browser)\n";
  return 0;
}

int Analyze(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit analyze LOG [options]\nindices of a time history: a MARIN free-running file "
      "(SIMMAN 2008), an mmgkit CSV or an NMEA 0183 log",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("log", po::value<std::string>(), "time history");
  add("length", po::value<double>(), "ship length L [m] (or --ship)");
  add("ship", po::value<std::string>(), "ship file or bundled ship, for L");
  add("type", po::value<std::string>()->default_value("auto"), "turn, zigzag or auto");
  add("check", po::value<double>(), "zig-zag check angle [deg] (default: the rudder angle)");
  add("json", po::value<std::string>(), "write the indices as JSON ('-' = standard output)");
  add("svg", po::value<std::string>(), "write a plot (trajectory or heading/rudder) as SVG");
  o.add(EstimationOptions());
  const auto parsed = ParseOrHelp(args, o, "log");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("log")) throw UsageError("missing LOG (a time-history file)");
  double L = 0;
  if (vm.count("length"))
    L = vm["length"].as<double>();
  else if (vm.count("ship"))
    L = LoadShipFrom(vm, "ship").ship.particulars.L_pp;
  else
    throw UsageError("give the ship length with --length M or --ship SHIP");
  if (!(L > 0)) throw UsageError("--length must be positive");
  const std::string type = vm["type"].as<std::string>();
  if (type != "auto" && type != "turn" && type != "zigzag")
    throw UsageError("--type must be turn, zigzag or auto, got '" + type + "'");

  const std::string path = vm["log"].as<std::string>();
  TimeHistory th = ReadTrialLog(path);
  for (const std::string& w : th.warnings) std::cerr << "warning: " << path << ": " << w << "\n";
  const bool looks_zigzag = LooksLikeZigZag(th);
  const bool zigzag = type == "auto" ? looks_zigzag : type == "zigzag";
  if (type == "zigzag" && !looks_zigzag)
    throw std::runtime_error(path +
                             ": the rudder never reverses in this log: not a zig-zag (analyse it "
                             "with --type turn or auto)");
  if (type == "turn" && looks_zigzag)
    throw std::runtime_error(path +
                             ": the rudder reverses in this log: a zig-zag, not a turn (analyse it "
                             "with --type zigzag or auto)");
  const double check = vm.count("check") ? vm["check"].as<double>() * kDeg : 0;
  // Random orders or a berthing are no turn or zig-zag: their indices would mean nothing.
  std::string caveat = NotStandardManoeuvre(th, zigzag);
  if (!caveat.empty()) {
    caveat += "; its indices are not those of the standard manoeuvre";
    std::cerr << "warning: " << path << ": " << caveat << "\n";
  }
  Run run = AnalyzeRun(fs::path(path).stem().string(),
                       fs::path(path).filename().string() + (zigzag ? " (zig-zag)" : " (turn)"),
                       std::move(th), zigzag, check, L, 35 * kDeg, MeasuredRunConditions());
  if (!caveat.empty()) run.notes.push_back(caveat);
  WriteRunOutputs(vm, run, L, nullptr);
  return 0;
}

int EstimateCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit estimate PARTICULARS [options]\na complete ship file from principal particulars; "
      "prints every coefficient with its provenance",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("particulars", po::value<std::string>(), "particulars file (format mmgkit-particulars/1)");
  add("output,o", po::value<std::string>(), "write the ship file here");
  add("compare", po::value<std::string>(), "a ship file to print beside the estimates");
  add("model-scale", po::value<double>(), "deprecated spelling of --scale");
  add("scale", po::value<double>()->default_value(1, "1"),
      "estimate R'_0, w_P0 and the propeller Rn at a model of 1:SCALE (fresh water, no C_A)");
  o.add(EstimationOptions());
  const auto parsed = ParseOrHelp(args, o, "particulars");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("particulars")) throw UsageError("missing PARTICULARS (a particulars file)");
  EstimateOptions options = EstimateOptionsFrom(vm);
  options.model_scale = vm["scale"].as<double>();
  if (vm.count("model-scale")) {
    std::cerr << "warning: --model-scale is deprecated; use --scale\n";
    options.model_scale = vm["model-scale"].as<double>();
  }
  const std::string path = ResolveShip(vm["particulars"].as<std::string>());
  if (FileFormat(path) != "mmgkit-particulars/1")
    throw InputError(path, 0, 0, "format", "expected a particulars file (mmgkit-particulars/1)");
  if (!(options.model_scale >= 1)) throw UsageError("--scale must be >= 1");
  const Estimate e = EstimateShip(LoadParticularsFile(path), options);
  std::optional<ShipFile> other;
  if (vm.count("compare")) other = LoadShip(ResolveShip(vm["compare"].as<std::string>()));
  std::cout << EstimateTable(e, other ? &*other : nullptr);
  if (vm.count("output")) {
    std::ostringstream os;
    WriteShipFile(os, e.ship);
    OutputSet out;
    out.Add(vm["output"].as<std::string>(), os.str());
    out.Commit();
  }
  return 0;
}

int SensitivityCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit sensitivity SHIP [options]\nchange of the 35 deg tactical diameter and advance and "
      "of the 10/10 first overshoot per relative change of each coefficient",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship");
  add("change", po::value<double>()->default_value(10, "10"),
      "relative change of each coefficient [%]");
  add("step", po::value<double>(), "deprecated spelling of --change");
  add("speed", po::value<double>(), "approach speed [kn] (default: the ship file's)");
  o.add(EstimationOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("ship")) throw UsageError("missing SHIP");
  const ShipFile f = LoadShipFrom(vm, "ship");
  const double speed = vm.count("speed") ? vm["speed"].as<double>() * kKnot : f.approach_speed;
  if (!(speed > 0)) throw UsageError("--speed must be positive");
  double percent = vm["change"].as<double>();
  if (vm.count("step")) {
    std::cerr << "warning: --step is deprecated; use --change (a relative change in %)\n";
    percent = vm["step"].as<double>();
  }
  const double step = percent / 100;
  if (!(step != 0 && std::abs(step) < 1))
    throw UsageError("--change must be in (-100, 100) %, not 0");
  std::cout << SensitivityTable(Sensitivity(f.ship, speed, step), step);
  return 0;
}

// --fit NAMES, each checked against the ship's coefficients (a usage error otherwise).
std::vector<std::string> FitNames(const Ship<double>& ship, const std::string& list) {
  const std::vector<std::string> names = SplitNames(list);
  CheckFitNames(ship, names, "--fit");
  return names;
}

std::string FitTable(const FitResult& fit) {
  std::ostringstream os;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-26s %11s %11s %11s\n", "coefficient", "initial", "fitted",
                "std error");
  os << buf;
  for (std::size_t k = 0; k < fit.names.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%-26s %11.5g %11.5g %11.3g\n", fit.names[k].c_str(),
                  fit.initial[k], fit.values[k], fit.std_errors[k]);
    os << buf;
  }
  os << "correlation:\n";
  for (int i = 0; i < fit.correlation.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "  %-24s", fit.names[i].c_str());
    os << buf;
    for (int j = 0; j < fit.correlation.cols(); ++j) {
      std::snprintf(buf, sizeof buf, " %6.2f", fit.correlation(i, j));
      os << buf;
    }
    os << "\n";
  }
  std::snprintf(buf, sizeof buf, "rms residual %.4g over %d residuals, %.3f s, %s\n", fit.rms,
                fit.residuals, fit.seconds, fit.Status().c_str());
  os << buf;
  if (fit.serial_correlation_factor != 1) {
    std::snprintf(buf, sizeof buf,
                  "standard errors include a factor %.3g for serially correlated residuals (about "
                  "%.0f residuals per independent one)\n",
                  fit.serial_correlation_factor,
                  fit.serial_correlation_factor * fit.serial_correlation_factor);
    os << buf;
  }
  for (const std::string& w : fit.warnings) os << "warning: " << w << "\n";
  if (!fit.usable())
    os << "\n*** THE FIT IS NOT A RESULT: " << fit.Status()
       << ". No ship file is written unless --accept-unconverged is given. ***\n";
  return os.str();
}

// A fit that did not converge, or left a coefficient on its bound, fails the command (exit 1)
// and writes nothing, unless the user accepts it; the written file then records its status.
void RequireUsable(const FitResult& fit, const po::variables_map& vm) {
  if (fit.usable() || vm.count("accept-unconverged")) return;
  throw std::runtime_error("the fit is not usable (" + fit.Status() +
                           "); give --accept-unconverged to write the file anyway");
}

// The ship file with the fitted values, each recording "identified from <what>" and its standard
// error; `scale` undoes the Froude scaling the fit ran at.
void WriteFittedShip(const std::string& path, const ShipFile& ship, const FitResult& fit,
                     const std::string& what, double scale) {
  ShipFile out = FittedShip(ship, fit, what, "accepted with --accept-unconverged");
  if (scale != 1) FroudeScale(out, 1 / scale);
  std::ostringstream os;
  WriteShipFile(os, out);
  OutputSet files;
  files.Add(path, os.str());
  files.Commit();
}

int IdentifyCaptive(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit identify captive DATA --ship SHIP --fit NAMES [options]\nfit coefficients to "
      "captive-model tests (SIMMAN captive.csv or mmgkit captive CSV, see docs/identify.md)",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("data", po::value<std::string>(), "captive-test data");
  add("ship", po::value<std::string>(), "ship (or particulars) file: the model and start values");
  add("fit", po::value<std::string>(), "comma-separated names, e.g. hull.Y_v,hull.N_v");
  add("scale", po::value<double>()->default_value(1.0, "1"),
      "Froude scale of the tested model, 1:SCALE (the data's revolutions are the model's)");
  add("no-rudder-forces", "fit the total forces only, not the measured rudder forces");
  add("accept-unconverged",
      "write the ship file even if the fit did not converge or a coefficient is on its bound");
  add("output,o", po::value<std::string>(), "write the fitted ship file here");
  o.add(EstimationOptions());
  const auto parsed = ParseOrHelp(args, o, "data");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("data") || !vm.count("ship") || !vm.count("fit"))
    throw UsageError("give DATA, --ship SHIP and --fit NAMES");
  ShipFile ship = LoadShipFrom(vm, "ship");
  const double scale = vm["scale"].as<double>();
  if (!(scale > 0)) throw UsageError("--scale must be positive");
  if (scale != 1) FroudeScale(ship, scale);
  const std::vector<std::string> names = FitNames(ship.ship, vm["fit"].as<std::string>());
  const std::string path = vm["data"].as<std::string>();
  const Particulars& p = ship.ship.particulars;
  const CaptiveData data = ReadCaptiveData(path, p.L_pp / p.d);
  for (const std::string& w : data.warnings) std::cout << "warning: " << path << ": " << w << "\n";
  for (const std::string& w :
       CheckCaptiveScale(ship, data, path, scale, !vm["scale"].defaulted(), "--scale "))
    std::cout << "warning: " << w << "\n";
  CaptiveFitOptions options;
  options.use_rudder_forces = !vm.count("no-rudder-forces");
  options.progress = [](int it, double cost, double step, double t) {
    std::printf("iteration %3d  cost %.6e  step %.3e  %.3f s\n", it, cost, step, t);
  };
  const FitResult fit = FitCaptive(ship.ship, data, names, options);
  std::cout << FitTable(fit);
  RequireUsable(fit, vm);
  if (vm.count("output"))
    WriteFittedShip(vm["output"].as<std::string>(), ship, fit,
                    path + ", captive regression of " + std::to_string(data.rows.size()) + " rows",
                    scale);
  return 0;
}

int IdentifyTrials(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit identify trials SHIP --log FILE [--log FILE ...] --fit NAMES [options]\nfit "
      "coefficients to free-running trial logs (MARIN .dat, mmgkit CSV, NMEA 0183) by output "
      "error with multiple shooting, the measured rudder and revolutions as inputs",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship (or particulars) file: the model and start values");
  add("log", po::value<std::vector<std::string>>(), "a trial log (repeat for several)");
  add("fit", po::value<std::string>(), "comma-separated names, e.g. hull.Y_v,hull.N_r");
  add("segment", po::value<double>()->default_value(10, "10"), "multiple-shooting segment [L/U]");
  add("dt", po::value<double>(), "RK4 time step [s] (default 0.05 L/U at each log's mean speed)");
  add("step", po::value<double>(), "deprecated: RK4 step in L/U (use --dt in seconds)");
  add("prior", po::value<double>()->default_value(0, "0"),
      "Gaussian prior on each fitted coefficient: relative standard deviation (0: none)");
  add("rudder-offset",
      "also estimate each log's neutral rudder offset (not carried into the fitted ship file; "
      "--asymmetry is)");
  add("asymmetry",
      "also fit the propeller's ahead yaw moment propeller_lateral.N_T (the asymmetry that makes "
      "a single-screw ship need a neutral rudder angle), carried into the fitted ship file");
  add("validate", po::value<std::vector<std::string>>(),
      "a held-out log (repeat): after the fit, its indices predicted with the start and the "
      "fitted coefficients beside the measured ones");
  add("sigma-psi", po::value<double>()->default_value(0.2, "0.2"), "heading noise [deg]");
  add("sigma-r", po::value<double>()->default_value(0.01, "0.01"), "yaw-rate noise [deg/s]");
  add("sigma-uv", po::value<double>()->default_value(0.02, "0.02"), "velocity noise [m/s]");
  add("max-iterations", po::value<int>()->default_value(200), "Levenberg-Marquardt iterations");
  add("accept-unconverged",
      "write the ship file even if the fit did not converge or a coefficient is on its bound");
  add("output,o", po::value<std::string>(), "write the fitted ship file here");
  o.add(EstimationOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("ship") || !vm.count("log") || !vm.count("fit"))
    throw UsageError("give SHIP, --log FILE and --fit NAMES");
  ShipFile ship = LoadShipFrom(vm, "ship");
  std::string fit_list = vm["fit"].as<std::string>();
  if (vm.count("asymmetry")) {
    if (!ship.ship.lateral_given) {
      // A propeller_lateral section with the ahead walk alone; its other terms stay 0.
      ship.ship.lateral_given = true;
      ship.ship.propeller_lateral = PropellerLateralCoefficients<double>();
      ship.ship.propeller_lateral.Visit([&](const char* n, double&, Constraint) {
        ship.sources[std::string("propeller_lateral.") + n] =
            "not given: 0 (section added by identify trials --asymmetry for N_T)";
      });
    }
    const std::vector<std::string> listed = SplitNames(fit_list);
    if (std::find(listed.begin(), listed.end(), "propeller_lateral.N_T") == listed.end())
      fit_list += ",propeller_lateral.N_T";
  }
  std::vector<TimeHistory> logs;
  const std::vector<std::string> paths = vm["log"].as<std::vector<std::string>>();
  // What the fit's outputs need, checked before the fit: the held-out logs read, not training
  // logs, and the output's folder there.
  std::vector<std::pair<std::string, TimeHistory>> held_out;
  if (vm.count("validate"))
    for (const std::string& v : vm["validate"].as<std::vector<std::string>>()) {
      held_out.emplace_back(v, ReadTrialLog(v));
      for (const std::string& w : held_out.back().second.warnings)
        std::cerr << "warning: " << v << ": " << w << "\n";
      std::error_code ec;
      for (const std::string& p : paths)
        if (fs::equivalent(v, p, ec))
          throw UsageError("--validate " + v +
                           " is also a --log: a held-out log must not be fitted");
    }
  if (vm.count("output")) {
    const fs::path parent = fs::absolute(vm["output"].as<std::string>()).parent_path();
    if (!fs::is_directory(parent))
      throw UsageError("-o " + vm["output"].as<std::string>() + ": the folder " + parent.string() +
                       " does not exist");
  }
  for (const std::string& path : paths) {
    logs.push_back(ReadTrialLog(path));
    for (const std::string& w : logs.back().warnings)
      std::cout << "warning: " << path << ": " << w << "\n";
  }
  TrialFitOptions options;
  options.segment_length = vm["segment"].as<double>();
  if (vm.count("step")) {
    std::cerr << "warning: --step is deprecated; use --dt (seconds)\n";
    options.step = vm["step"].as<double>();
  }
  if (vm.count("dt")) {
    options.dt = vm["dt"].as<double>();
    if (!(options.dt > 0)) throw UsageError("--dt must be positive");
  }
  options.prior_relative_sigma = vm["prior"].as<double>();
  options.fit_rudder_offset = vm.count("rudder-offset") > 0;
  options.sigma_psi = vm["sigma-psi"].as<double>() * kDeg;
  options.sigma_r = vm["sigma-r"].as<double>() * kDeg;
  options.sigma_u = options.sigma_v = vm["sigma-uv"].as<double>();
  options.max_iterations = vm["max-iterations"].as<int>();
  if (!(options.segment_length > 0 && options.step > 0 && options.step < options.segment_length))
    throw UsageError("--segment and the step must be positive, the step smaller");
  options.progress = [](int it, double cost, double step, double t) {
    std::printf("iteration %3d  cost %.6e  step %.3e  %.3f s\n", it, cost, step, t);
  };
  const FitResult fit = FitTrials(ship.ship, logs, FitNames(ship.ship, fit_list), options);
  std::cout << FitTable(fit);
  for (std::size_t i = 0; i < fit.rudder_offsets.size(); ++i)
    std::printf("rudder offset of %s: %.3f deg\n", paths[i].c_str(), fit.rudder_offsets[i] / kDeg);
  if (!fit.rudder_offsets.empty())
    std::printf(
        "note: the rudder offsets belong to these logs and are not in the fitted ship file; its "
        "predictions assume a symmetric ship (--asymmetry fits the propeller's yaw moment "
        "instead)\n");
  if (vm.count("validate")) {
    if (!fit.usable())
      std::cout << "(the fit is not a result: " << fit.Status()
                << "; the held-out figures show what it would predict)\n";
    std::cout << HeldOutTable(ship.ship, ApplyFit(ship.ship, fit), ship.name, held_out);
  }
  std::fflush(stdout);
  RequireUsable(fit, vm);
  if (vm.count("output")) {
    std::string from;
    for (const std::string& p : paths) from += (from.empty() ? "" : ", ") + p;
    WriteFittedShip(vm["output"].as<std::string>(), ship, fit, from + ", free-running output error",
                    1);
  }
  return 0;
}

int Identify(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: mmgkit identify captive DATA --ship SHIP --fit NAMES [-o FITTED.yaml]\n"
                 "       mmgkit identify trials SHIP --log FILE ... --fit NAMES [-o FITTED.yaml]\n"
                 "'mmgkit identify captive --help' and 'mmgkit identify trials --help' for more\n";
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "captive") return IdentifyCaptive({args.begin() + 1, args.end()});
  if (args[0] == "trials") return IdentifyTrials({args.begin() + 1, args.end()});
  throw UsageError("unknown identify mode '" + args[0] + "'; expected captive or trials");
}

}  // namespace

namespace cli {

int Dispatch(const std::string& command, const std::vector<std::string>& args) {
  if (command == "turn") return Turn(args);
  if (command == "zigzag") return ZigZagCommand(args);
  if (command == "standard") return Standard(args);
  if (command == "spiral") return SpiralCommand(args);
  if (command == "reverse-spiral") return ReverseSpiralCommand(args);
  if (command == "pullout") return PullOutCommand(args);
  if (command == "stop") return EngineOrderCommand(args, mmgkit::EngineOrder::End::kDeadInWater);
  if (command == "coast") return EngineOrderCommand(args, mmgkit::EngineOrder::End::kSpeedFraction);
  if (command == "speed-change")
    return EngineOrderCommand(args, mmgkit::EngineOrder::End::kDuration);
  if (command == "course-change") return CourseChangeCommand(args);
  if (command == "analyze") return Analyze(args);
  if (command == "estimate") return EstimateCommand(args);
  if (command == "sensitivity") return SensitivityCommand(args);
  if (command == "run") return ScenarioCommand(args);
  if (command == "checkhelm") return CheckHelmCommand(args);
  if (command == "compare") return CompareCommand(args);
  if (command == "validate") return ValidateCommand(args);
  if (command == "identify") return Identify(args);
  if (command == "batch") return BatchCommand(args);
  if (command == "poster") return PosterCommand(args);
  if (command == "serve") return ServeCommand(args);
  throw UnknownCommand(command);
}

int Main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  InstallOutputCleanup();
  try {
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "--version" || command == "version") {
      std::cout << "mmgkit " << MMGKIT_VERSION << "\n";
      return 0;
    }
    return Dispatch(command, args);
  } catch (const UnknownCommand&) {
    std::cerr << "mmgkit: unknown command '" << command << "'\n\n" << kUsage;
    return 2;
  } catch (const po::error& e) {
    std::cerr << "mmgkit " << command << ": " << e.what() << "\n(see mmgkit " << command
              << " --help)\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "mmgkit " << command << ": " << e.what() << "\n(see mmgkit " << command
              << " --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "mmgkit " << command
              << ": error: out of memory (an input far larger than any ship's data?)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mmgkit " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace cli
}  // namespace mmgkit::app
