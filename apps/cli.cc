// What every command shares: the common options, loading the ship, the approach condition and
// writing a run's outputs. Internal to the command line.
#include "cli.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <sstream>

#include "mmgkit/database/input_error.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/estimators/shallow_water.h"
#include "mmgkit/estimators/wave_drift.h"
#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/equilibrium.h"
#include "mmgkit/simulate/self_propulsion.h"

namespace fs = std::filesystem;

namespace mmgkit::app::cli {

// A bundled ship name resolves to ships/NAME.yaml in the data folder beside the running binary
// (<prefix>/share/mmgkit for an installed one: its own ships first), then the source tree's (a
// binary in the build folder), then the configured install prefix's.
std::string ResolveBundled(const std::string& name, const char* folder, const char* what) {
  if (fs::exists(name)) return name;
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "mmgkit");
  dirs.push_back(MMGKIT_SOURCE_DATA_DIR);
  dirs.push_back(MMGKIT_INSTALL_DATA_DIR);
  for (const fs::path& dir : dirs) {
    const fs::path p = dir / folder / (name + ".yaml");
    if (fs::exists(p)) return p.string();
  }
  throw InputError(
      name, 0, 0, "",
      std::string("no such ") + what + " file, and no bundled " + what + " of that name");
}

std::string ResolveShip(const std::string& ship) { return ResolveBundled(ship, "ships", "ship"); }

// Help texts wrap to the terminal (80 columns when not a terminal).
unsigned HelpWidth() {
  struct winsize w;
  if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col >= 40) return w.ws_col;
  return 80;
}

// How a particulars file is estimated; every command that takes a SHIP takes these.
po::options_description EstimationOptions() {
  po::options_description o("estimation (when SHIP is a particulars file)", HelpWidth(),
                            HelpWidth() / 2);
  auto add = o.add_options();
  add("hull", po::value<std::string>()->default_value("auto"),
      "hull derivatives: auto, kijima1990, yoshimura2012");
  add("added-mass", po::value<std::string>()->default_value("zhou1983"), "zhou1983 or clarke1983");
  add("friction", po::value<std::string>()->default_value("schoenherr"), "schoenherr or ittc1957");
  add("residual", po::value<std::string>()->default_value("holtrop"),
      "holtrop or guldhammer_harvald");
  add("wake", po::value<std::string>()->default_value("holtrop1984"),
      "holtrop1984, taylor or kristensen2012");
  add("epsilon", po::value<std::string>()->default_value("auto"),
      "rudder wake ratio: auto, kijima1990, lee_shin1998");
  add("allow-extrapolation",
      "use a formula beyond its validity range (with a warning) instead of refusing the estimate");
  return o;
}

EstimateOptions EstimateOptionsFrom(const po::variables_map& vm) {
  const auto one_of = [&](const char* option, std::initializer_list<const char*> allowed) {
    const std::string value = vm[option].as<std::string>();
    std::string list;
    for (const char* a : allowed) {
      if (value == a) return value;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    throw UsageError(std::string("--") + option + " must be one of " + list + ", got '" + value +
                     "'");
  };
  EstimateOptions o;
  o.hull = one_of("hull", {"auto", "kijima1990", "yoshimura2012"});
  o.added_mass = one_of("added-mass", {"zhou1983", "clarke1983"});
  o.friction = one_of("friction", {"schoenherr", "ittc1957"}) == "ittc1957"
                   ? FrictionLine::kIttc1957
                   : FrictionLine::kSchoenherr;
  o.residual = one_of("residual", {"holtrop", "guldhammer_harvald"});
  o.wake = one_of("wake", {"holtrop1984", "taylor", "kristensen2012"});
  o.epsilon = one_of("epsilon", {"auto", "kijima1990", "lee_shin1998"});
  o.allow_extrapolation = vm.count("allow-extrapolation") > 0;
  return o;
}

namespace {
thread_local Capture* current_capture = nullptr;

const char* ConstraintText(Constraint c) {
  switch (c) {
    case Constraint::kPositive:
      return "must be > 0";
    case Constraint::kNegative:
      return "must be < 0";
    case Constraint::kNonNegative:
      return "must be >= 0";
    case Constraint::kFraction:
      return "must be in [0, 1)";
    case Constraint::kNone:
      break;
  }
  return "none";
}
}  // namespace

// The ship named by option `key`, estimated with the options given if it is a particulars file;
// the estimate's warnings are printed (standard error) and kept in ShipFile::warnings.
ShipFile LoadShipFrom(const po::variables_map& vm, const char* key) {
  return LoadShipFrom(vm[key].as<std::string>(), vm);
}

ShipFile LoadShipFrom(const std::string& ship, const po::variables_map& vm) {
  Capture* capture = CurrentCapture();
  ShipFile f = capture && capture->ship ? *capture->ship
               : capture && capture->ships
                   ? capture->ships->Load(ResolveShip(ship), EstimateOptionsFrom(vm))
                   : LoadShip(ResolveShip(ship), EstimateOptionsFrom(vm));
  for (const std::string& w : f.warnings) Warn(f.path + ": " + w);
  if (!capture) return f;
  for (const auto& [key, value] : capture->coefficients) {
    const CoefficientSlot slot = FindCoefficient(f.ship, key);
    if (!slot.value) throw UsageError("the ship " + f.path + " has no coefficient '" + key + "'");
    if (!SatisfiesConstraint(value, slot.constraint))
      throw UsageError("coefficient " + key + " = " + std::to_string(value) +
                       " breaks its physical constraint (" + ConstraintText(slot.constraint) + ")");
    *slot.value = value;
    f.sources[key] = "set by the study";
  }
  return f;
}

Capture::Capture() { current_capture = this; }
Capture::~Capture() { current_capture = nullptr; }
Capture* CurrentCapture() { return current_capture; }

void Warn(const std::string& message) {
  if (current_capture)
    current_capture->warnings.push_back(message);
  else
    std::cerr << "warning: " << message << "\n";
}

ShipFile ShipCache::Load(const std::string& path, const EstimateOptions& o) {
  // The estimate options that change a particulars file's estimate are part of the key.
  std::ostringstream key;
  key << path << '|' << o.hull << '|' << o.added_mass << '|' << static_cast<int>(o.friction) << '|'
      << o.residual << '|' << o.wake << '|' << o.epsilon << '|' << o.allow_extrapolation << '|'
      << o.model_scale;
  std::shared_ptr<const ShipFile> ship;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = ships_.find(key.str());
    if (it != ships_.end()) ship = it->second;
  }
  if (!ship) {
    // Read outside the lock; two threads may both read a new ship once, one copy is kept.
    auto loaded = std::make_shared<const ShipFile>(LoadShip(path, o));
    std::lock_guard<std::mutex> lock(mutex_);
    ship = ships_.emplace(key.str(), loaded).first->second;
  }
  return *ship;
}

po::options_description SimulationOptions() {
  po::options_description o("ship and conditions", HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("speed", po::value<double>(), "approach speed [kn, full scale] (default: the ship file's)");
  add("rps", po::value<double>(),
      "propeller revolutions [1/s, full scale] (default: the ship file's, else the "
      "self-propulsion point)");
  add("rpm", po::value<double>(), "propeller revolutions [1/min, full scale]");
  add("scale", po::value<double>()->default_value(1.0, "1"),
      "run the Froude-scaled model of 1:SCALE; --speed, --rps and --rpm stay full-scale values "
      "and are converted (speed / sqrt(SCALE), revolutions x sqrt(SCALE))");
  add("dt", po::value<double>(),
      "RK4 time step [s] (default 0.2 L/U, at most a twentieth of a 4-DOF ship's roll period)");
  add("depth", po::value<double>(),
      "uniform water depth [m, full scale] (default: deep water); the hull, propeller and rudder "
      "coefficients take the shallow-water factors of the estimators (docs/restricted_waters.md)");
  add("current", po::value<std::string>(),
      "uniform current [m/s, or with a unit: 2kn; full scale]: the ship moves through the water, "
      "her track over ground drifts with it");
  add("current-from", po::value<double>()->default_value(0, "0"),
      "direction the current comes from [deg from north] (a mariner's set is this + 180)");
  add("wind", po::value<std::string>(),
      "true wind speed at 10 m [m/s, or with a unit: 40kn; full scale]; the ship file needs a "
      "wind section (docs/environment.md)");
  add("wind-from", po::value<double>()->default_value(0, "0"),
      "direction the wind comes from [deg from north]");
  add("gusts", po::value<std::string>(),
      "gust spectrum: davenport, harris, npd or api (default: steady wind)");
  add("wave-height", po::value<double>(),
      "waves [m, full scale]: the height of a regular wave, or the significant height with "
      "--wave-spectrum; only their mean and slowly varying drift forces act (docs/environment.md)");
  add("wave-period", po::value<double>(),
      "wave period [s, full scale]: a regular wave's period, or the spectrum's peak period");
  add("wave-from", po::value<double>()->default_value(0, "0"),
      "direction the waves come from [deg from north]");
  add("wave-spectrum", po::value<std::string>(),
      "irregular long-crested sea: jonswap or ittc (default: a regular wave)");
  add("seed", po::value<std::string>()->default_value("1"),
      "seed of the gusts' and the sea's random phases (the same seed, the same run)");
  add("stopped-shaft", po::value<std::string>(),
      "twin screw: stop the port or starboard shaft at the execute (its propeller held still)");
  add("engine", po::value<std::string>(),
      "what turns the propeller: 'fixed' (revolutions held at the order, the MMG standard "
      "method), or an engine sized from the approach (85 % MCR): slow_speed_diesel, "
      "medium_speed_diesel, steam_turbine, electric (default: the ship file's engine, else "
      "fixed)");
  o.add(EstimationOptions());
  return o;
}

po::options_description OutputOptions() {
  po::options_description o("output", HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("csv", po::value<std::string>(), "write the time history as CSV");
  add("json", po::value<std::string>(), "write the indices as JSON ('-' = standard output)");
  add("svg", po::value<std::string>(), "write a plot (trajectory or heading/rudder) as SVG");
  return o;
}

po::variables_map Parse(const std::vector<std::string>& args, const po::options_description& o,
                        const char* positional_name) {
  po::positional_options_description pos;
  if (positional_name) pos.add(positional_name, 1);
  return Parse(args, o, pos);
}

po::variables_map Parse(const std::vector<std::string>& args, const po::options_description& o,
                        const po::positional_options_description& pos) {
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(o).positional(pos).run(), vm);
  po::notify(vm);
  RequireFiniteNumbers(vm);
  return vm;
}

// No quantity on the command line may be infinite or NaN ("--length inf" would make every
// index 0).
void RequireFiniteNumbers(const po::variables_map& vm) {
  for (const auto& [name, value] : vm) {
    const double* d = boost::any_cast<double>(&value.value());
    if (d && !std::isfinite(*d))
      throw UsageError("--" + name + " must be a finite number, got " + std::to_string(*d));
  }
}

std::vector<std::string> SplitNames(const std::string& list) {
  std::vector<std::string> out;
  std::string name;
  std::istringstream in(list);
  while (std::getline(in, name, ',')) {
    const std::size_t a = name.find_first_not_of(' '), b = name.find_last_not_of(' ');
    if (a != std::string::npos) out.push_back(name.substr(a, b - a + 1));
  }
  return out;
}

po::options_description CoefficientUncertaintyOptions() {
  po::options_description o("uncertainty of the predicted indices (docs/uncertainty.md)");
  auto add = o.add_options();
  add("uncertainty",
      "propagate the ship file's coefficient uncertainty (its uncertainty section, as identify "
      "trials -o writes it) to the indices");
  add("uncertain", po::value<std::string>(),
      "comma-separated coefficients with an assumed relative standard deviation (estimated "
      "ones), beside the file's section");
  add("relative-std", po::value<double>()->default_value(10, "10"),
      "the assumed relative standard deviation of --uncertain coefficients [%]");
  return o;
}

std::optional<CoefficientCovariance> CoefficientCovarianceFrom(const po::variables_map& vm,
                                                               const ShipFile& file) {
  if (!vm.count("uncertainty") && !vm.count("uncertain")) return std::nullopt;
  std::vector<std::string> names;
  if (vm.count("uncertainty")) {
    if (!file.uncertainty)
      throw UsageError("--uncertainty: " + file.path +
                       " has no uncertainty section (a file written by identify trials -o has "
                       "one); without it, name coefficients with --uncertain alone");
    names = file.uncertainty->names;
  }
  if (vm.count("uncertain"))
    for (const std::string& n : SplitNames(vm["uncertain"].as<std::string>()))
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  const double relative = vm["relative-std"].as<double>() / 100;
  if (!(relative >= 0 && relative < 1)) throw UsageError("--relative-std must be in [0, 100) %");
  try {
    return UncertaintyCovariance(file, names, relative);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--uncertain: ") + e.what());
  }
}

// A folder or file name from a ship name: letters, digits, '.', '-' and '_' only ("KVLCC2
// (particulars)" -> "KVLCC2_particulars"), so that it needs no quoting in a shell.
std::string PortableName(const std::string& name) {
  std::string out;
  for (char ch : name) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_';
    if (ok)
      out += ch;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "ship" : out;
}

// JSON text; a byte that is not UTF-8 (a log's title in Latin-1, say) becomes U+FFFD rather than
// failing the whole output.
std::string Dump(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void CommitWithSummary(const po::variables_map& vm, OutputSet& out, const nlohmann::json& j,
                       const std::string& text) {
  const bool json_stdout = vm.count("json") && vm["json"].as<std::string>() == "-";
  if (vm.count("json") && !json_stdout) out.Add(vm["json"].as<std::string>(), Dump(j));
  out.Commit();
  if (Capture* capture = CurrentCapture())
    capture->summary = j;
  else
    std::cout << (json_stdout ? Dump(j) : text);
}

int Side(const std::string& s, const char* option) {
  if (s == "starboard" || s == "stbd" || s == "s") return +1;
  if (s == "port" || s == "p") return -1;
  throw UsageError(std::string("--") + option + " must be port or starboard, got '" + s + "'");
}

// A speed option [m/s]: a number in m/s, or with a unit: "2kn", "1.5 m/s", "3 knots".
double SpeedOption(const po::variables_map& vm, const char* option) {
  const std::string text = vm[option].as<std::string>();
  std::size_t used = 0;
  double value = 0;
  try {
    // Decimal numbers only (std::stod would read "0x10" as 16).
    if (text.find_first_of("xXpP") == std::string::npos) value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  unit.erase(0, unit.find_first_not_of(' '));
  double factor = 0;
  if (unit.empty() || unit == "m/s") factor = 1;
  if (unit == "kn" || unit == "kt" || unit == "knots") factor = kKnot;
  if (used == 0 || factor == 0 || !std::isfinite(value) || value < 0)
    throw UsageError(std::string("--") + option +
                     " must be a speed >= 0 in m/s, or with a unit (2kn, 1.5m/s), got '" + text +
                     "'");
  return value * factor;
}

// A ship without drift coefficients gets the estimate of estimators/wave_drift.h from her
// particulars at the approach speed, with a warning that says so.
void CompleteWaveDrift(ShipFile& f, double speed) {
  Ship<double>& ship = f.ship;
  if (!ship.wave_drift.empty()) return;
  const WaveDriftHull h = WaveDriftHullOf(ship.particulars);
  try {
    // lambda/L from 0.05: the short waves of a sea's spectrum meet a long ship too.
    std::vector<double> ratios = {0.05, 0.1, 0.15};
    for (double r : DefaultWaveDriftWavelengthRatios()) ratios.push_back(r);
    ship.wave_drift = EstimateWaveDrift(h, speed, ratios);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("the wave drift coefficients cannot be estimated: ") + e.what());
  }
  f.sources["wave_drift"] = ship.wave_drift.source;
  const std::string w = "wave drift coefficients estimated from the particulars (" +
                        ship.wave_drift.source + "); the ship file gives none";
  f.warnings.push_back(w);
}

// A regular wave must lie within the drift table's wave lengths and not break (H / lambda at
// most 1/7, Michell 1893); `what` names the option or field in messages.
void CheckWaves(const Waves& w, const ShipFile& f, const std::string& what, double scale) {
  if (w.kind != Waves::Kind::kRegular) return;
  const WaveDriftTable& t = f.ship.wave_drift;
  const double L = f.ship.particulars.L_pp;
  const double lambda = kStandardGravity * w.period * w.period / (2 * kPi);
  const double lo = t.wavelength_ratio.front(), hi = t.wavelength_ratio.back();
  if (lambda / L < lo || lambda / L > hi) {
    const auto period = [&](double ratio) {
      return std::sqrt(2 * kPi * ratio * L / kStandardGravity) * std::sqrt(scale);
    };
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "%s: a regular wave of %.3g s is %.3g L_pp long, outside the ship's wave drift "
                  "table (lambda/L %.3g to %.3g: periods %.3g to %.3g s)",
                  what.c_str(), w.period * std::sqrt(scale), lambda / L, lo, hi, period(lo),
                  period(hi));
    throw UsageError(buf);
  }
  if (w.height > lambda / 7) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%s: a wave %.3g m high and %.3g m long breaks (steepness above 1/7)",
                  what.c_str(), w.height * scale, lambda * scale);
    throw UsageError(buf);
  }
}

// --wind, --gusts and the wave options into the environment (full-scale values Froude-scaled).
void AddWindAndWaves(const po::variables_map& vm, Setup& s) {
  const double scale = vm["scale"].as<double>();
  Environment& env = s.environment;
  const std::string seed_text = vm["seed"].as<std::string>();
  if (seed_text.empty() || seed_text.size() > 19 ||
      seed_text.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError("--seed must be a whole number from 0 to 10^19 - 1, got '" + seed_text + "'");
  const std::uint64_t seed = std::stoull(seed_text);
  if (vm.count("wind")) {
    if (!s.file.ship.wind.given())
      throw UsageError(
          s.file.ship.wind_areas.L_oa > 0
              ? "--wind needs a wind-load table: " + s.file.path +
                    " gives the areas but no table or method (Isherwood needs S_P and C too; "
                    "docs/ship_file.md)"
              : "--wind needs the ship's above-water areas: " + s.file.path +
                    " has no wind section (docs/ship_file.md)");
    env.wind.speed = SpeedOption(vm, "wind") / std::sqrt(scale);
    env.wind.from = vm["wind-from"].as<double>() * kDeg;
    env.wind.seed = seed;
    if (vm.count("gusts")) {
      const std::string g = vm["gusts"].as<std::string>();
      using K = GustSpectrum::Kind;
      K kind = K::kNone;
      for (K k : {K::kDavenport, K::kHarris, K::kNpd, K::kApi})
        if (g == GustSpectrumName(k)) kind = k;
      if (kind == K::kNone)
        throw UsageError("--gusts must be davenport, harris, npd or api, got '" + g + "'");
      if (scale != 1)
        throw UsageError("--gusts runs at full scale only (a gust spectrum is not Froude-scaled)");
      env.wind.gusts.kind = kind;
    }
    // A uniform current then sets the relative wind too; the track stays through the water and
    // moves over ground afterwards as without wind.
    env.current_north = s.context.current_north;
    env.current_east = s.context.current_east;
    env.track_through_water = true;
  } else if (!vm["wind-from"].defaulted() || vm.count("gusts")) {
    throw UsageError("--wind-from and --gusts need --wind");
  }
  if (vm.count("wave-height") != vm.count("wave-period"))
    throw UsageError("waves need both --wave-height and --wave-period");
  if (vm.count("wave-height")) {
    Waves& w = env.waves;
    const double H = vm["wave-height"].as<double>() / scale;
    const double T = vm["wave-period"].as<double>() / std::sqrt(scale);
    if (!(H > 0) || !(T > 0)) throw UsageError("--wave-height and --wave-period must be positive");
    w.from = vm["wave-from"].as<double>() * kDeg;
    w.seed = seed;
    if (vm.count("wave-spectrum")) {
      const std::string name = vm["wave-spectrum"].as<std::string>();
      if (name != "jonswap" && name != "ittc")
        throw UsageError("--wave-spectrum must be jonswap or ittc, got '" + name + "'");
      w.kind = Waves::Kind::kIrregular;
      w.spectrum.kind = name == "ittc" ? WaveSpectrum::Kind::kIttc : WaveSpectrum::Kind::kJonswap;
      w.spectrum.Hs = H;
      w.spectrum.Tp = T;
    } else {
      w.kind = Waves::Kind::kRegular;
      w.height = H;
      w.period = T;
    }
    // At the ship file's approach speed (Prepare reads --speed later; the table's speed is
    // recorded in it).
    const bool estimate = s.file.ship.wave_drift.empty();
    // At the run's approach speed (--speed, else the ship file's).
    const double speed = vm.count("speed") ? vm["speed"].as<double>() * kKnot / std::sqrt(scale)
                                           : s.file.approach_speed;
    CompleteWaveDrift(s.file, speed);
    if (estimate) Warn(s.file.path + ": " + s.file.warnings.back());
    CheckWaves(w, s.file, "--wave-period", scale);
  } else if (!vm["wave-from"].defaulted() || vm.count("wave-spectrum")) {
    throw UsageError("--wave-from and --wave-spectrum need --wave-height and --wave-period");
  }
}

// In wind or waves the approach is the steady straight run in them at the approach revolutions
// (check helm, drift, heel, speed lost), gusts and the irregular sea's drift left out.
void ApproachInDisturbance(Setup& s) {
  const Environment& env = s.environment;
  if (env.wind.calm() && env.waves.calm()) return;
  const SteadyStraight st =
      SolveSteadyStraightIn(s.file.ship, env, s.approach.n, s.approach.heading, s.approach.speed);
  if (!st.found)
    throw UsageError("the ship cannot hold a straight course before the execute: " + st.why);
  s.approach.speed = st.u;
  s.approach.v = st.v;
  s.approach.rudder = st.rudder;
  s.approach.heel = st.heel;
  RunContext& c = s.context;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "approach in the wind and waves: check helm %.2f deg, drift %.2f deg, heel %.2f "
                "deg, speed %.2f kn (calm: %.2f kn)",
                st.rudder / kDeg, st.drift() / kDeg, st.heel / kDeg,
                st.speed() * std::sqrt(c.scale) / kKnot,
                c.approach_speed * std::sqrt(c.scale) / kKnot);
  c.disturbance = buf;
  char item[200];
  std::snprintf(item, sizeof item, "%s%s%s", env.wind.calm() ? "" : "wind",
                !env.wind.calm() && !env.waves.calm() ? " and " : "",
                env.waves.calm() ? "" : "waves");
  // A current's note (Prepare) stays.
  const std::string before = c.imo.items[1].met ? std::string() : c.imo.items[1].detail + ", ";
  c.imo.items[1] = {"calm environment", true, false, before + item};
}

Setup Prepare(const po::variables_map& vm) {
  if (!vm.count("ship")) throw UsageError("missing SHIP (a ship file or a bundled ship name)");
  Setup s;
  s.file = LoadShipFrom(vm, "ship");
  const double scale = vm["scale"].as<double>();
  if (!(scale > 0)) throw UsageError("--scale must be positive");
  if (scale != 1) FroudeScale(s.file, scale);
  const Particulars& p = s.file.ship.particulars;
  if (vm.count("depth")) {
    const double h = vm["depth"].as<double>() / scale;
    if (!(h > 0) || !std::isfinite(h))
      throw UsageError("--depth must be a positive number of metres");
    s.environment.depth_factors = ShallowWaterTable(p);
    if (!(p.d / h <= s.environment.depth_factors.max_d_over_h())) {
      std::ostringstream os;
      os << "--depth " << vm["depth"].as<double>() << " m is less than 1.01 times the draught "
         << p.d * scale << " m: the ship would be aground (the shallow-water factors end at h/d = "
         << "1.0101)";
      throw UsageError(os.str());
    }
    s.environment.depth = h;
  }
  if (vm.count("current")) {
    const double speed = SpeedOption(vm, "current") / std::sqrt(scale);
    const std::string given = vm["current"].as<std::string>();
    if (given.find_first_not_of("0123456789.eE+-") == std::string::npos && speed > 0)
      Warn("--current " + given +
           " is read as m/s (it was knots before wind came in); give a unit, e.g. " + given +
           "kn, to be sure");
    // Not in the model: a uniform current leaves the motion through the water as it is, so the
    // run is simulated and analysed through the water and its track drifts over ground in the
    // outputs (AddEnvironmentToRun).
    const double from = vm["current-from"].as<double>() * kDeg;
    s.context.current_north = -speed * std::cos(from);
    s.context.current_east = -speed * std::sin(from);
  } else if (!vm["current-from"].defaulted()) {
    throw UsageError("--current-from needs --current");
  }
  AddWindAndWaves(vm, s);
  // Calm water (the depth kept) for the approach revolutions and the ship's own speed.
  Environment calm_water = s.environment;
  calm_water.wind = Wind();
  calm_water.waves = Waves();
  s.model.emplace(s.file.ship, calm_water);

  RunContext& c = s.context;
  std::ostringstream name;
  name << s.file.name;
  if (scale != 1) name << " (model 1:" << scale << ")";
  c.ship = name.str();
  c.ship_path = s.file.path;
  c.warnings = s.file.warnings;
  c.L = p.L_pp;
  c.B = p.B;
  c.d = p.d;
  c.displacement = p.displacement;
  c.scale = s.file.scale;
  c.max_rudder = p.rudder_max;
  c.approach_speed = s.file.approach_speed;
  if (vm.count("speed")) {
    c.approach_speed = vm["speed"].as<double>() * kKnot / std::sqrt(scale);
    if (!(c.approach_speed > 0)) throw UsageError("--speed must be positive");
  }
  if (vm.count("rps") && vm.count("rpm")) throw UsageError("give --rps or --rpm, not both");
  std::optional<double> given;
  if (vm.count("rps") || vm.count("rpm")) {
    given =
        (vm.count("rps") ? vm["rps"].as<double>() : vm["rpm"].as<double>() / 60) * std::sqrt(scale);
    if (!(*given >= 0)) throw UsageError("propeller revolutions must be >= 0");
  }
  const Revolutions n = ApproachRevolutions(s.file, *s.model, c.approach_speed, given);
  c.n = n.n;
  // The telegraph's reference without an engine: the service point, whatever this run's speed.
  const double service_n = vm.count("speed") || given
                               ? ApproachRevolutions(s.file, *s.model, s.file.approach_speed).n
                               : c.n;
  c.n_source = given && scale != 1 ? "given at full scale" : n.source;
  // The IMO standard conditions this run meets: the ship file's approach speed is its test
  // speed (service speed), against which the run's approach speed is judged.
  int estimated = 0;
  for (const auto& [key, source] : s.file.sources) estimated += source.rfind("estimated", 0) == 0;
  c.imo = SimulationConditions(c.approach_speed, s.file.approach_speed,
                               "the ship file's approach speed, taken as the test speed",
                               s.file.loading_condition, estimated > 0);
  c.imo.froude_scale = s.file.scale;
  c.depth = s.environment.depth;
  if (c.current_north != 0 || c.current_east != 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "current %.2f kn from %.0f deg",
                  std::hypot(c.current_north, c.current_east) * std::sqrt(scale) / kKnot,
                  std::fmod(std::fmod(vm["current-from"].as<double>(), 360) + 360, 360));
    c.imo.items[1] = {"calm environment", true, false, buf};
  }
  if (std::isfinite(c.depth)) {
    // IMO MSC/Circ.1053 (explanatory notes to MSC.137(76)): deep water is at least four times
    // the mean draught.
    const double h_d = c.depth / p.d;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "water depth %.4g m, h/d = %.3g (deep water: h/d >= 4, "
                  "MSC/Circ.1053)",
                  c.depth * scale, h_d);
    c.imo.items[0] = {"deep unrestricted water", true, h_d >= 4, buf};
    ShallowWaterInput in{p.L_pp, p.B, p.d, p.displacement / (p.L_pp * p.B * p.d), c.depth};
    for (const std::string& w : ShallowWaterCorrections(in).warnings)
      c.warnings.push_back("shallow water: " + w);
  }
  if (vm.count("speed") && scale != 1 && vm["speed"].as<double>() < 3)
    Warn("--speed " + std::to_string(vm["speed"].as<double>()) +
         " kn is read at full scale (the model then runs at " + std::to_string(c.approach_speed) +
         " m/s); give the full-scale speed");
  c.dt = vm.count("dt") ? vm["dt"].as<double>() : DefaultTimeStep(*s.model, c.approach_speed);
  // Gusts and an irregular sea vary on periods of seconds: at most 1 s (full scale) per step,
  // the scenarios' limit, so that RK4 follows the forcing the ship responds to.
  if (!vm.count("dt") && (s.environment.wind.gusts.kind != GustSpectrum::Kind::kNone ||
                          s.environment.waves.kind == Waves::Kind::kIrregular))
    c.dt = std::min(c.dt, 1.0 / std::sqrt(scale));
  if (!(c.dt > 0)) throw UsageError("--dt must be positive");
  // The shaft: the ship file's engine, none, or one sized from the approach.
  Ship<double>& ship = s.file.ship;
  const std::string engine = vm.count("engine") ? vm["engine"].as<std::string>() : "";
  if (engine == "fixed") {
    ship.engine.reset();
  } else if (!engine.empty()) {
    const std::optional<EngineType> type = ParseEngineType(engine);
    if (!type)
      throw UsageError(
          "--engine must be fixed, slow_speed_diesel, medium_speed_diesel, "
          "steam_turbine or electric, got '" +
          engine + "'");
    if (!ship.torque_given)
      throw UsageError(
          "--engine needs the propeller's torque: the ship file has no "
          "propeller_torque section (K_Q)");
    State<double> x = State<double>::Zero();
    x[kU] = c.approach_speed;
    const double torque = s.model->PropellerLoad(x, Controls{0, c.n}).torque;
    ship.engine = EngineForApproach(*type, 2 * kPi * c.n * torque, c.n);
    for (const char* key : {"engine.rated_power", "engine.rated_revolutions", "engine.gear_ratio",
                            "engine.shaft_inertia"})
      s.file.sources[key] =
          "assumed: sized from the approach (85 % MCR, EngineForApproach, docs/engines.md)";
  }
  s.model.emplace(ship, s.environment);
  if (s.model->wave_energy_outside_table() > 0.05) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "waves: %.1f %% of the sea's variance lies outside the drift table's wave "
                  "lengths (coefficients held at the table's ends)",
                  100 * s.model->wave_energy_outside_table());
    c.warnings.push_back(buf);
    Warn(buf);
  }
  if (s.model->engine_driven()) {
    const EngineParameters& e = *ship.engine;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s, %.4g MW at %.4g rpm%s", EngineTypeName(e.type),
                  e.rated_power / 1e6, e.rated_n * 60,
                  engine.empty() ? " (the ship file's)" : " (sized from the approach: 85 % MCR)");
    c.shaft = buf;
    c.rated_n = e.rated_n;
    c.telegraph_n = e.rated_n;
  } else if (ship.engine) {
    c.shaft = "revolutions held at the order (the ship file's engine needs propeller_torque)";
  }
  if (c.telegraph_n == 0) c.telegraph_n = service_n / std::cbrt(0.85);
  s.approach = {c.approach_speed, c.n, 0};
  if (vm.count("stopped-shaft")) {
    if (!ship.arrangement.twin_screw())
      throw UsageError("--stopped-shaft needs a twin-screw ship (arrangement.propellers: 2)");
    s.approach.stopped_shaft =
        Side(vm["stopped-shaft"].as<std::string>(), "stopped-shaft") > 0 ? 0 : 1;
    c.shaft += std::string(", ") + (s.approach.stopped_shaft == 0 ? "starboard" : "port") +
               " shaft stopped";
  }
  ApproachInDisturbance(s);
  s.integration.dt = c.dt;
  return s;
}

// Writes what the options ask for; `c` is the simulated conditions (none for a measured log).
void WriteRunOutputs(const po::variables_map& vm, const Run& given, double L, const RunContext* c) {
  Run run = given;
  if (c) AddEnvironmentToRun(run, *c);
  OutputSet out;
  const std::string title = (c ? c->ship + ": " : std::string()) + run.title;
  if (vm.count("csv")) {
    std::ostringstream os;
    WriteTimeHistoryCsv(os, run.history);
    out.Add(vm["csv"].as<std::string>(), os.str());
  }
  if (vm.count("svg"))
    out.Add(vm["svg"].as<std::string>(),
            run.zigzag ? ZigZagSvg({&run}, title) : TrajectorySvg({&run}, L, title, c ? c->B : 0));
  const bool json_to_stdout = vm.count("json") && vm["json"].as<std::string>() == "-";
  Capture* capture = CurrentCapture();
  if (vm.count("json") || capture) {
    nlohmann::json j = RunJson(run, L);
    j["mmgkit_version"] = MMGKIT_VERSION;
    if (c) j["conditions"] = ContextJson(*c);
    j["imo_conditions"] = ImoConditionsJson(c ? c->imo : MeasuredRunConditions());
    if (vm.count("json") && !(capture && json_to_stdout))
      out.Add(vm["json"].as<std::string>(), Dump(j));
    if (capture) capture->summary = std::move(j);
  }
  if (capture && capture->keep_history) capture->history = run.history;
  if (!json_to_stdout && !capture)
    std::cout << (c ? ConditionsText(*c) : std::string())
              << RunText(run, L, c ? c->imo : MeasuredRunConditions());
  out.Commit();
}

// Parses a command's arguments; nothing (after printing the options) if help was asked for.
std::optional<po::variables_map> ParseOrHelp(const std::vector<std::string>& args,
                                             const po::options_description& o,
                                             const char* positional_name) {
  po::positional_options_description pos;
  if (positional_name) pos.add(positional_name, 1);
  return ParseOrHelp(args, o, pos);
}

std::optional<po::variables_map> ParseOrHelp(const std::vector<std::string>& args,
                                             const po::options_description& o,
                                             const po::positional_options_description& pos) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << o;
      return std::nullopt;
    }
  return Parse(args, o, pos);
}

// A rudder order [rad]: positive, the side given by its own option, within the steering gear's
// limit (an order the gear cannot give is refused, not clipped under the order's name).
double RudderOrder(const po::variables_map& vm, const char* option, const char* side_option,
                   double max_rudder) {
  const double deg = vm[option].as<double>();
  if (!(deg > 0))
    throw UsageError(std::string("--") + option + " must be a positive angle" +
                     (*side_option ? std::string("; choose the side with ") + side_option : "") +
                     " (got " + std::to_string(deg) + ")");
  if (deg * kDeg > max_rudder * (1 + 1e-9)) {
    char buf[160];
    std::snprintf(
        buf, sizeof buf,
        "--%s %g deg exceeds the steering gear's limit of %g deg (particulars.rudder_max)", option,
        deg, max_rudder / kDeg);
    throw UsageError(buf);
  }
  return deg * kDeg;
}

}  // namespace mmgkit::app::cli

namespace mmgkit::app::cli {

void CheckFitNames(const Ship<double>& ship, const std::vector<std::string>& names,
                   const char* option) {
  const std::string o = option;
  if (names.empty()) throw UsageError(o + " needs at least one coefficient name");
  const std::vector<std::string> known = CoefficientNames(ship);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(names.begin() + i + 1, names.end(), names[i]) != names.end())
      throw UsageError(o + " names " + names[i] + " twice");
    if (std::find(known.begin(), known.end(), names[i]) == known.end()) {
      std::string all;
      for (const std::string& k : known) all += (all.empty() ? "" : ", ") + k;
      throw UsageError(o + ": unknown coefficient '" + names[i] + "'; known: " + all);
    }
  }
}

std::vector<std::string> CheckCaptiveScale(const ShipFile& ship, const CaptiveData& data,
                                           const std::string& path, double scale, bool scale_given,
                                           const std::string& scale_word) {
  std::vector<std::string> warnings;
  // Advisory: start values without a self-propulsion point (R_0 still to be fitted, say) skip
  // the check, with a warning.
  std::optional<double> ship_n = ship.propeller_revolutions;
  if (!ship_n) {
    try {
      ship_n = SelfPropulsionRevolutions(MmgModel<double>(ship.ship), ship.approach_speed);
    } catch (const std::runtime_error& e) {
      warnings.push_back(std::string("the scale of the data was not checked: ") + e.what());
    }
  }
  if (!ship_n) return warnings;
  const CaptiveScale c = SuggestCaptiveScale(data, ship.approach_speed, *ship_n);
  if (!c.mismatch) return warnings;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "the data look like a model of scale 1:%.3g of this ship (1:%.3g from the "
                "speeds, 1:%.3g from the propeller revolutions), but the fit runs at 1:%g",
                c.suggested * scale, c.from_speed * scale, c.from_revolutions * scale, scale);
  if (!scale_given)
    throw UsageError(path + ": " + buf + "; give " + scale_word +
                     "LAMBDA (the tested model's scale), or " + scale_word +
                     "1 to fit at this scale anyway");
  warnings.push_back(path + ": " + buf);
  return warnings;
}

ShipFile FittedShip(const ShipFile& ship, const FitResult& fit, const std::string& what,
                    const std::string& unusable_note) {
  ShipFile out = ship;
  out.ship = ApplyFit(ship.ship, fit);
  for (std::size_t k = 0; k < fit.names.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (std error %.3g; fit ", fit.std_errors[k]);
    out.sources[fit.names[k]] = "identified from " + what + buf + fit.Status() +
                                (fit.usable() ? ")" : ", " + unusable_note + ")");
  }
  // The fit's covariance, so that `turn --uncertainty` can propagate it (determined ones only).
  CoefficientUncertainty u;
  u.source = "identified from " + what + " (covariance of the fit, " + fit.Status() + ")";
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < fit.names.size(); ++k)
    if (std::isfinite(fit.std_errors[k]) && fit.std_errors[k] > 0) kept.push_back(k);
  if (!kept.empty()) {
    u.correlation.resize(kept.size(), kept.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      u.names.push_back(fit.names[kept[i]]);
      u.std_errors.push_back(fit.std_errors[kept[i]]);
      for (std::size_t j = 0; j < kept.size(); ++j)
        u.correlation(i, j) =  // symmetric to the last bit (the reader checks it exactly)
            i == j ? 1.0
                   : 0.5 * (fit.correlation(kept[i], kept[j]) + fit.correlation(kept[j], kept[i]));
    }
    out.uncertainty = u;
  }
  return out;
}

}  // namespace mmgkit::app::cli
