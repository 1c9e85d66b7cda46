#include "compare_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

#include "cli.h"
#include "format.h"
#include "mmgkit/app/output.h"
#include "mmgkit/app/validation.h"
#include "mmgkit/database/trial_log.h"

namespace mmgkit::app::cli {
namespace {

namespace fs = std::filesystem;
using format::Fixed;

po::options_description ReplayOptionsDescription() {
  po::options_description o("replay");
  auto add = o.add_options();
  add("dt", po::value<double>(), "RK4 step [s] (default: the log's samples, at most 0.05 L/U)");
  add("rudder-offset", po::value<double>()->default_value(0, "0"),
      "neutral rudder angle subtracted from the measured rudder [deg] (e.g. a fitted offset)");
  add("no-wind", "do not apply the log's measured wind");
  add("type", po::value<std::string>()->default_value("auto"),
      "turn, zigzag, none (replay errors only) or auto (a zig-zag if the rudder reverses, none if "
      "it is not held at the order): how every log is analysed");
  return o;
}

ReplayOptions ReplayOptionsFrom(const po::variables_map& vm) {
  ReplayOptions o;
  if (vm.count("dt")) {
    o.dt = vm["dt"].as<double>();
    if (!(o.dt > 0)) throw UsageError("--dt must be positive");
  }
  o.rudder_offset = vm["rudder-offset"].as<double>() * kDeg;
  if (std::abs(o.rudder_offset) > 10 * kDeg)
    throw UsageError("--rudder-offset must be within +-10 deg (a neutral angle, not an order)");
  o.measured_wind = vm.count("no-wind") == 0;
  return o;
}

// The ship and logs of one command line: positional SHIP LOG..., or SHIP --log LOG ...
po::variables_map ParseShipAndLogs(const std::vector<std::string>& args,
                                   const po::options_description& o) {
  po::positional_options_description pos;
  pos.add("ship", 1).add("log", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(o).positional(pos).run(), vm);
  po::notify(vm);
  for (const auto& [name, value] : vm) {
    const double* d = boost::any_cast<double>(&value.value());
    if (d && !std::isfinite(*d))
      throw UsageError("--" + name + " must be a finite number, got " + std::to_string(*d));
  }
  if (!vm.count("ship")) throw UsageError("missing SHIP (a ship file or bundled ship)");
  if (!vm.count("log")) throw UsageError("missing LOG (one or more measured logs)");
  return vm;
}

bool WantsHelp(const std::vector<std::string>& args, const po::options_description& o) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << o;
      return true;
    }
  return false;
}

Analysis TypeFrom(const po::variables_map& vm) {
  const std::string t = vm["type"].as<std::string>();
  if (t == "auto") return Analysis::kAuto;
  if (t == "turn") return Analysis::kTurn;
  if (t == "zigzag") return Analysis::kZigZag;
  if (t == "none") return Analysis::kNone;
  throw UsageError("--type must be turn, zigzag, none or auto, got '" + t + "'");
}

std::vector<Comparison> CompareAll(const ShipFile& ship, const std::string& ship_path,
                                   const std::vector<std::string>& logs,
                                   const ReplayOptions& options, Analysis analysis) {
  std::vector<Comparison> out;
  for (const std::string& path : logs) {
    TimeHistory log = ReadTrialLog(path);
    for (const std::string& w : log.warnings) std::cerr << "warning: " << path << ": " << w << "\n";
    out.push_back(CompareLog(ship.ship, ship.name, ship_path, std::move(log), path, Environment(),
                             options, analysis));
    out.back().id = PortableName(fs::path(path).stem().string());
    // Two logs of the same name (from different folders) keep distinct figure files.
    int copy = 1;
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].id == out.back().id)
        out.back().id = PortableName(fs::path(path).stem().string()) + "_" + std::to_string(++copy);
  }
  return out;
}

}  // namespace

int CompareCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit compare SHIP LOG [LOG ...] [options]\nreplay measured logs (MARIN .dat, mmgkit CSV, "
      "NMEA 0183, Esso Osaka pond CSV) through the ship's model from each log's first sample, "
      "with the measured rudder, revolutions and wind as inputs; indices measured, predicted and "
      "their difference, and time-series errors",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship (at the scale of the logs)");
  add("log", po::value<std::vector<std::string>>(), "a measured log (repeat, or list after SHIP)");
  add("output,o", po::value<std::string>(),
      "folder for each run's figure (RUN.svg) and side-by-side history (RUN.csv), and "
      "compare.json");
  add("json", po::value<std::string>(), "write the comparison as JSON ('-' = standard output)");
  o.add(ReplayOptionsDescription());
  o.add(EstimationOptions());
  if (WantsHelp(args, o)) return 0;
  const po::variables_map vm = ParseShipAndLogs(args, o);
  const ShipFile ship = LoadShipFrom(vm, "ship");
  const std::vector<Comparison> runs =
      CompareAll(ship, vm["ship"].as<std::string>(), vm["log"].as<std::vector<std::string>>(),
                 ReplayOptionsFrom(vm), TypeFrom(vm));
  nlohmann::json j;
  j["mmgkit"] = MMGKIT_VERSION;
  j["runs"] = nlohmann::json::array();
  std::string text;
  for (const Comparison& c : runs) {
    j["runs"].push_back(ComparisonJson(c));
    text += ComparisonText(c);
  }
  OutputSet out;
  if (vm.count("output")) {
    const fs::path dir = vm["output"].as<std::string>();
    fs::create_directories(dir);
    for (const Comparison& c : runs) {
      out.Add((dir / (c.id + ".svg")).string(), ComparisonSvg(c));
      out.Add((dir / (c.id + ".csv")).string(), ComparisonCsv(c));
    }
    out.Add((dir / "compare.json").string(), Dump(j));
    text += "wrote " + dir.string() + "/RUN.svg, RUN.csv and compare.json\n";
  }
  CommitWithSummary(vm, out, j, text);
  return 0;
}

int ValidateCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit validate SHIP --log LOG [--log LOG ...] -o DIR [options]\nan HTML validation "
      "report: every log replayed (as mmgkit compare), the index table, the time-series errors, "
      "and predicted-against-measured plots of the tactical diameter and the overshoots",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship (at the scale of the logs)");
  add("log", po::value<std::vector<std::string>>(), "a measured log (repeat, or list after SHIP)");
  add("case", po::value<std::vector<std::string>>(),
      "another ship and its logs in the same report: SHIP=LOG[,LOG...] (repeat)");
  add("title", po::value<std::string>(), "the report's title");
  add("uncertainty",
      "error bars: propagate SHIP's coefficient uncertainty (its uncertainty section, and "
      "--uncertain) to the predicted indices, linearised");
  add("uncertain", po::value<std::string>(),
      "comma-separated coefficients with an assumed relative standard deviation (estimated ones)");
  add("relative-std", po::value<double>()->default_value(10, "10"),
      "the assumed relative standard deviation of --uncertain coefficients [%]");
  add("output,o", po::value<std::string>(), "folder of the report (report.html and figures)");
  o.add(ReplayOptionsDescription());
  o.add(EstimationOptions());
  if (WantsHelp(args, o)) return 0;
  const po::variables_map vm = ParseShipAndLogs(args, o);
  if (!vm.count("output")) throw UsageError("give the report's folder with -o DIR");
  const ReplayOptions options = ReplayOptionsFrom(vm);
  const ShipFile ship = LoadShipFrom(vm, "ship");
  std::vector<Comparison> runs =
      CompareAll(ship, vm["ship"].as<std::string>(), vm["log"].as<std::vector<std::string>>(),
                 options, TypeFrom(vm));
  if (vm.count("uncertainty") || vm.count("uncertain")) {
    std::vector<std::string> names;
    if (vm.count("uncertainty")) {
      if (!ship.uncertainty)
        throw UsageError(
            "--uncertainty: the ship file has no uncertainty section (an identified "
            "ship file has one; or name estimated coefficients with --uncertain)");
      names = ship.uncertainty->names;
    }
    if (vm.count("uncertain")) {
      std::string list = vm["uncertain"].as<std::string>();
      for (std::size_t a = 0; a <= list.size();) {
        const std::size_t b = std::min(list.find(',', a), list.size());
        if (b > a) names.push_back(list.substr(a, b - a));
        a = b + 1;
      }
    }
    const double relative = vm["relative-std"].as<double>() / 100;
    if (!(relative >= 0 && relative < 1)) throw UsageError("--relative-std must be in [0, 100) %");
    CoefficientCovariance cov;
    try {
      cov = UncertaintyCovariance(ship, names, relative);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--uncertain: ") + e.what());
    }
    for (Comparison& c : runs) AddPredictionUncertainty(c, ship.ship, cov);
  }
  std::string title = ship.name;
  if (vm.count("case"))
    for (const std::string& c : vm["case"].as<std::vector<std::string>>()) {
      const std::size_t eq = c.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == c.size())
        throw UsageError("--case must be SHIP=LOG[,LOG...], got '" + c + "'");
      const std::string path = ResolveShip(c.substr(0, eq));
      const ShipFile other = LoadShip(path);
      std::vector<std::string> logs;
      std::string rest = c.substr(eq + 1);
      for (std::size_t a = 0; a <= rest.size();) {
        const std::size_t b = std::min(rest.find(',', a), rest.size());
        if (b == a) throw UsageError("--case has an empty log name: '" + c + "'");
        logs.push_back(rest.substr(a, b - a));
        a = b + 1;
      }
      for (Comparison& r : CompareAll(other, path, logs, options, TypeFrom(vm)))
        runs.push_back(std::move(r));
      title += ", " + other.name;
    }
  title = vm.count("title") ? vm["title"].as<std::string>() : "Validation: " + title;
  const fs::path dir = vm["output"].as<std::string>();
  fs::create_directories(dir);
  OutputSet out;
  nlohmann::json j;
  j["mmgkit"] = MMGKIT_VERSION;
  j["runs"] = nlohmann::json::array();
  for (const Comparison& c : runs) {
    out.Add((dir / (c.id + ".svg")).string(), ComparisonSvg(c));
    out.Add((dir / (c.id + ".csv")).string(), ComparisonCsv(c));
    j["runs"].push_back(ComparisonJson(c));
    std::cout << ComparisonText(c);
  }
  const std::vector<std::pair<std::string, std::string>> scatters = {
      {"tactical_diameter.svg",
       "tactical diameter and advance, predicted against measured, with "
       "a +-10 % band"},
      {"overshoots.svg",
       "1st and 2nd overshoot angles, predicted against measured, with a +-3 "
       "deg band"}};
  out.Add((dir / "tactical_diameter.svg").string(),
          ScatterSvg(runs, {"tactical_diameter_L", "advance_L"},
                     "turning: predicted against measured", 0.10, true));
  out.Add((dir / "overshoots.svg").string(),
          ScatterSvg(runs, {"overshoot_1_deg", "overshoot_2_deg"},
                     "zig-zag: predicted against measured", 3, false));
  out.Add((dir / "validation.json").string(), Dump(j));
  out.Add((dir / "report.html").string(), ValidationHtml(runs, scatters, title));
  out.Commit();
  std::cout << "wrote " << (dir / "report.html").string() << " (open it in a browser)\n";
  return 0;
}

std::string HeldOutTable(const Ship<double>& start, const Ship<double>& fitted,
                         const std::string& ship_name, const std::vector<std::string>& logs) {
  std::ostringstream os;
  os << "held-out logs (not fitted): the model steering each manoeuvre itself from the log's "
        "execute, start and fitted coefficients\n";
  char buf[256];
  int better = 0, worse = 0;
  for (const std::string& path : logs) {
    TimeHistory log = ReadTrialLog(path);
    for (const std::string& w : log.warnings) std::cerr << "warning: " << path << ": " << w << "\n";
    const Comparison a = CompareLog(start, ship_name, "", log, path, Environment(), {});
    const Comparison b = CompareLog(fitted, ship_name, "", std::move(log), path, Environment(), {});
    os << "  " << path << " ("
       << (!a.analysed ? "replay only"
           : a.zigzag  ? "zig-zag"
                       : "turn")
       << ")\n";
    std::snprintf(buf, sizeof buf, "    %-30s %9s %9s %9s %9s %9s\n", "index", "measured", "start",
                  "fitted", "error st", "error fit");
    if (!a.indices.empty()) os << buf;
    for (std::size_t k = 0; k < a.indices.size() && k < b.indices.size(); ++k) {
      const IndexPair& i = a.indices[k];
      const IndexPair& j = b.indices[k];
      const int dec = i.unit == "L" ? 2 : i.unit == "" ? 3 : 1;
      const std::string name = i.name + (i.unit.empty() ? "" : " [" + i.unit + "]");
      std::snprintf(buf, sizeof buf, "    %-30s %9s %9s %9s %9s %9s\n", name.c_str(),
                    Fixed(i.measured, 1, dec).c_str(), Fixed(i.predicted, 1, dec).c_str(),
                    Fixed(j.predicted, 1, dec).c_str(), Fixed(i.difference(), 1, dec).c_str(),
                    Fixed(j.difference(), 1, dec).c_str());
      os << buf;
      if (i.difference() && j.difference()) {
        if (std::abs(*j.difference()) < std::abs(*i.difference())) ++better;
        if (std::abs(*j.difference()) > std::abs(*i.difference())) ++worse;
      }
    }
    std::snprintf(buf, sizeof buf,
                  "    replay: heading error RMS %.2f -> %.2f deg, position error after 5 L "
                  "%s -> %s L\n",
                  a.errors.rms_heading / kDeg, b.errors.rms_heading / kDeg,
                  Fixed(std::isfinite(a.errors.position_at_L[2])
                            ? std::optional<double>(a.errors.position_at_L[2])
                            : std::nullopt,
                        1 / a.L, 2)
                      .c_str(),
                  Fixed(std::isfinite(b.errors.position_at_L[2])
                            ? std::optional<double>(b.errors.position_at_L[2])
                            : std::nullopt,
                        1 / b.L, 2)
                      .c_str());
    os << buf;
    for (const std::string& n : b.notes) os << "    note: " << n << "\n";
  }
  os << "  the fitted model predicts " << better << " held-out indices better and " << worse
     << " worse than the start model\n";
  return os.str();
}

}  // namespace mmgkit::app::cli
