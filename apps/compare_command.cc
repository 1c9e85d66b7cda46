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
  add("dt", po::value<double>(),
      "largest RK4 step of the replay [s]: each sample interval is split into equal steps no "
      "longer (default 0.05 L/U at the log's initial speed)");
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
    if (!(o.dt >= 1e-3)) throw UsageError("--dt must be at least 0.001 s");
  }
  o.rudder_offset = vm["rudder-offset"].as<double>() * kDeg;
  if (std::abs(o.rudder_offset) > 10 * kDeg)
    throw UsageError("--rudder-offset must be within +-10 deg (a neutral angle, not an order)");
  o.measured_wind = vm.count("no-wind") == 0;
  return o;
}

// The ship and logs of one command line: positional SHIP LOG..., or SHIP --log LOG ...; none
// after --help.
std::optional<po::variables_map> ParseShipAndLogs(const std::vector<std::string>& args,
                                                  const po::options_description& o) {
  po::positional_options_description pos;
  pos.add("ship", 1).add("log", -1);
  std::optional<po::variables_map> vm = ParseOrHelp(args, o, pos);
  if (!vm) return vm;
  if (!vm->count("ship")) throw UsageError("missing SHIP (a ship file or bundled ship)");
  if (!vm->count("log")) throw UsageError("missing LOG (one or more measured logs)");
  return vm;
}

// An output file in `dir`, refused if it is one of the logs read (-o in the logs' own folder).
std::string OutputPath(const fs::path& dir, const std::string& name,
                       const std::vector<Comparison>& runs) {
  const fs::path out = dir / name;
  std::error_code ec;
  for (const Comparison& c : runs)
    if (fs::equivalent(out, c.log_path, ec))
      throw UsageError("-o " + dir.string() + ": " + name + " would overwrite the log " +
                       c.log_path);
  return out.string();
}

// What the runs were replayed and analysed with, for the JSON outputs.
nlohmann::json OptionsJson(const po::variables_map& vm, const ReplayOptions& o) {
  return {{"dt_max_s", o.dt > 0 ? nlohmann::json(o.dt) : nlohmann::json("0.05 L/U")},
          {"rudder_offset_deg", o.rudder_offset / kDeg},
          {"measured_wind", o.measured_wind},
          {"type", vm["type"].as<std::string>()}};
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
    // A log of another scale than the ship (a full-scale run against a model): its speed would
    // be beyond any displacement ship's at this length.
    const double top = TopSpeed(log);
    const double L = ship.ship.particulars.L_pp, Fn = top / std::sqrt(9.80665 * L);
    if (Fn > 0.6) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    ": its highest speed, %.3g m/s, is Fn %.2f at this ship's length of %.4g m: "
                    "not a log of this ship at this scale",
                    top, Fn, L);
      throw std::runtime_error(path + buf);
    }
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
      "folder for each run's figure (RUN.compare.svg) and side-by-side history "
      "(RUN.compare.csv), and "
      "compare.json");
  add("json", po::value<std::string>(), "write the comparison as JSON ('-' = standard output)");
  o.add(ReplayOptionsDescription());
  o.add(EstimationOptions());
  const auto parsed = ParseShipAndLogs(args, o);
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  const ShipFile ship = LoadShipFrom(vm, "ship");
  const ReplayOptions options = ReplayOptionsFrom(vm);
  const std::vector<Comparison> runs =
      CompareAll(ship, vm["ship"].as<std::string>(), vm["log"].as<std::vector<std::string>>(),
                 options, TypeFrom(vm));
  nlohmann::json j;
  j["mmgkit"] = MMGKIT_VERSION;
  j["options"] = OptionsJson(vm, options);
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
      out.Add(OutputPath(dir, c.id + ".compare.svg", runs), ComparisonSvg(c));
      out.Add(OutputPath(dir, c.id + ".compare.csv", runs), ComparisonCsv(c));
    }
    out.Add(OutputPath(dir, "compare.json", runs), Dump(j));
    text += "wrote " + dir.string() + "/RUN.compare.svg, RUN.compare.csv and compare.json\n";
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
  add("output,o", po::value<std::string>(), "folder of the report (report.html and figures)");
  o.add(ReplayOptionsDescription());
  o.add(CoefficientUncertaintyOptions());
  o.add(EstimationOptions());
  const auto parsed = ParseShipAndLogs(args, o);
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("output")) throw UsageError("give the report's folder with -o DIR");
  const ReplayOptions options = ReplayOptionsFrom(vm);
  const ShipFile ship = LoadShipFrom(vm, "ship");
  const std::optional<CoefficientCovariance> cov = CoefficientCovarianceFrom(vm, ship);
  std::vector<Comparison> runs =
      CompareAll(ship, vm["ship"].as<std::string>(), vm["log"].as<std::vector<std::string>>(),
                 options, TypeFrom(vm));
  if (cov)
    for (Comparison& c : runs) AddPredictionUncertainty(c, ship.ship, *cov);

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
      // Every ship's predictions get the same treatment of their uncertainty.
      const std::optional<CoefficientCovariance> other_cov = CoefficientCovarianceFrom(vm, other);
      for (Comparison& r : CompareAll(other, path, logs, options, TypeFrom(vm))) {
        if (other_cov) AddPredictionUncertainty(r, other.ship, *other_cov);
        runs.push_back(std::move(r));
      }
      title += ", " + other.name;
    }
  title = vm.count("title") ? vm["title"].as<std::string>() : "Validation: " + title;
  const fs::path dir = vm["output"].as<std::string>();
  fs::create_directories(dir);
  OutputSet out;
  nlohmann::json j;
  j["mmgkit"] = MMGKIT_VERSION;
  j["options"] = OptionsJson(vm, options);
  if (vm.count("uncertain"))
    j["options"]["uncertain"] = {{"names", vm["uncertain"].as<std::string>()},
                                 {"relative_std_percent", vm["relative-std"].as<double>()}};
  j["options"]["uncertainty_section"] = vm.count("uncertainty") > 0;
  j["runs"] = nlohmann::json::array();
  for (const Comparison& c : runs) {
    out.Add(OutputPath(dir, c.id + ".compare.svg", runs), ComparisonSvg(c));
    out.Add(OutputPath(dir, c.id + ".compare.csv", runs), ComparisonCsv(c));
    j["runs"].push_back(ComparisonJson(c));
    std::cout << ComparisonText(c);
  }
  // The scatter plots that have points (a report of turns alone has no overshoot plot).
  std::vector<std::pair<std::string, std::string>> scatters;
  const std::string turning = ScatterSvg(runs, {"tactical_diameter_L", "advance_L"},
                                         "turning: predicted against measured", 0.10, true);
  if (!turning.empty()) {
    out.Add(OutputPath(dir, "tactical_diameter.svg", runs), turning);
    scatters.push_back({"tactical_diameter.svg",
                        "tactical diameter and advance, predicted against measured, with a "
                        "+-10 % band; numbers: the runs of the index table"});
  }
  const std::string zigzag = ScatterSvg(runs, {"overshoot_1_deg", "overshoot_2_deg"},
                                        "zig-zag: predicted against measured", 3, false);
  if (!zigzag.empty()) {
    out.Add(OutputPath(dir, "overshoots.svg", runs), zigzag);
    scatters.push_back({"overshoots.svg",
                        "1st and 2nd overshoot angles, predicted against measured, with a +-3 "
                        "deg band; numbers: the runs of the index table"});
  }
  out.Add(OutputPath(dir, "validation.json", runs), Dump(j));
  out.Add(OutputPath(dir, "report.html", runs), ValidationHtml(runs, scatters, title));
  out.Commit();
  std::cout << "wrote " << OutputPath(dir, "report.html", runs) << " (open it in a browser)\n";
  return 0;
}

std::string HeldOutTable(const Ship<double>& start, const Ship<double>& fitted,
                         const std::string& ship_name,
                         const std::vector<std::pair<std::string, TimeHistory>>& logs) {
  std::ostringstream os;
  os << "held-out logs (not fitted): the model steering each manoeuvre itself from the log's "
        "execute, start and fitted coefficients\n";
  char buf[256];
  int better = 0, worse = 0;
  for (const auto& [path, log] : logs) {
    const Comparison a = CompareLog(start, ship_name, "", log, path, Environment(), {});
    const Comparison b = CompareLog(fitted, ship_name, "", log, path, Environment(), {});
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
      const int dec = i.decimals();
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
