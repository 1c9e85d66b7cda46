#include "mmgkit/database/study_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "mmgkit/database/input_error.h"
#include "yaml_reader.h"

namespace mmgkit {
namespace {

namespace fs = std::filesystem;
using detail::YamlReader;

constexpr const char* kFormat = "mmgkit-study/1";
// More runs than this is a typing error, not a study (10^9 KVLCC2 turns: a day on 1000 cores).
constexpr double kMaxRuns = 1e9;

// The nearest double to the value's 15-significant-digit decimal.
double Decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return std::strtod(buf, nullptr);
}

int Line(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// A path of the base command as given, or resolved against the study file's folder when it
// names a file there (bundled ship names such as "kvlcc2" stay as they are).
std::string ResolveArgument(const std::string& study_path, const std::string& arg) {
  if (arg.empty() || arg[0] == '-') return arg;
  const fs::path p(arg);
  if (p.is_absolute()) return arg;
  const bool looks_like_file = arg.find('/') != std::string::npos || p.extension() == ".yaml" ||
                               p.extension() == ".csv" || p.extension() == ".txt";
  if (!looks_like_file) return arg;
  return (fs::path(study_path).parent_path() / p).lexically_normal().string();
}

long Count(const YamlReader& rd, const YAML::Node& n, const std::string& field, double lo,
           double hi) {
  const double v = rd.Number(n, field);
  if (v != std::floor(v) || v < lo || v > hi) {
    std::ostringstream os;
    os << "expected an integer from " << lo << " to " << hi << ", got " << n.Scalar();
    rd.Fail(n, field, os.str());
  }
  return static_cast<long>(v);
}

StudyParameter ReadParameter(const YamlReader& rd, const YAML::Node& n, const std::string& f) {
  static const std::vector<std::string> kinds = {"values", "grid",      "uniform",
                                                 "normal", "von_mises", "seed"};
  std::vector<std::string> known = {"name", "unit", "note"};
  known.insert(known.end(), kinds.begin(), kinds.end());
  rd.CheckKeys(n, f, known);
  StudyParameter p;
  p.line = Line(n);
  p.name = rd.String(rd.Require(n, f, "name"), f + ".name");
  if (n["unit"]) p.unit = rd.String(n["unit"], f + ".unit");
  if (n["note"]) rd.Text(n["note"], f + ".note");
  std::string kind;
  for (const std::string& k : kinds)
    if (n[k]) {
      if (!kind.empty())
        rd.Fail(n[k], f,
                "give one of values, grid, uniform, normal, von_mises, seed; got " + kind +
                    " and " + k);
      kind = k;
    }
  if (kind.empty())
    rd.Fail(n, f,
            "missing how the parameter varies: values, grid, uniform, normal, von_mises "
            "or seed");
  const YAML::Node d = n[kind];
  const std::string g = f + "." + kind;
  using K = StudyParameter::Kind;
  if (kind == "values") {
    rd.NonEmptyList(d, g, "values");
    for (std::size_t i = 0; i < d.size(); ++i)
      p.values.push_back(rd.Number(d[i], YamlReader::Item(g, i)));
  } else if (kind == "grid") {
    // from, to and either step or count: the values from, from + step, ... up to `to`.
    rd.CheckKeys(d, g, {"from", "to", "step", "count"});
    const double from = rd.Number(rd.Require(d, g, "from"), g + ".from");
    const double to = rd.Number(rd.Require(d, g, "to"), g + ".to");
    if (d["step"] && d["count"]) rd.Fail(d, g, "give step or count, not both");
    if (d["count"]) {
      const long count = Count(rd, d["count"], g + ".count", from == to ? 1 : 2, 1e6);
      for (long i = 0; i < count; ++i)
        p.values.push_back(count == 1 ? from : Decimal(from + (to - from) * i / (count - 1)));
    } else {
      const YAML::Node s = rd.Require(d, g, "step");
      const double step = rd.Number(s, g + ".step");
      if (!(step > 0)) rd.Fail(s, g + ".step", "expected a positive step");
      const double count = std::floor((std::abs(to - from) + 1e-9 * step) / step) + 1;
      if (count > 1e6) rd.Fail(s, g + ".step", "more than 10^6 grid values");
      const double sign = to >= from ? 1 : -1;
      // Each value from the start (not by repeated addition), rounded to 15 significant digits
      // (a double holds 15 decimal digits exactly), so a 0.1 step lands on 0.3, not on
      // 0.30000000000000004.
      for (long i = 0; i < static_cast<long>(count); ++i)
        p.values.push_back(Decimal(from + sign * step * static_cast<double>(i)));
    }
  } else if (kind == "uniform") {
    rd.CheckKeys(d, g, {"min", "max"});
    p.kind = K::kUniform;
    p.a = rd.Number(rd.Require(d, g, "min"), g + ".min");
    p.b = rd.Number(rd.Require(d, g, "max"), g + ".max");
    if (!(p.a < p.b)) rd.Fail(d, g, "expected min < max");
  } else if (kind == "normal") {
    rd.CheckKeys(d, g, {"mean", "sd", "min", "max"});
    p.kind = K::kNormal;
    p.a = rd.Number(rd.Require(d, g, "mean"), g + ".mean");
    const YAML::Node sd = rd.Require(d, g, "sd");
    p.b = rd.Number(sd, g + ".sd");
    if (!(p.b > 0)) rd.Fail(sd, g + ".sd", "expected a positive standard deviation");
    if (d["min"]) p.lower = rd.Number(d["min"], g + ".min");
    if (d["max"]) p.upper = rd.Number(d["max"], g + ".max");
    if (!(p.lower < p.upper)) rd.Fail(d, g, "expected min < max");
    // Rejection needs a fair chance of a draw inside: at least 1 % of the distribution.
    const double inside = 0.5 * (std::erf((p.upper - p.a) / (p.b * std::sqrt(2.0))) -
                                 std::erf((p.lower - p.a) / (p.b * std::sqrt(2.0))));
    if (!(inside >= 0.01))
      rd.Fail(d, g, "min and max leave less than 1 % of the normal distribution");
  } else if (kind == "von_mises") {
    rd.CheckKeys(d, g, {"mean", "kappa"});
    p.kind = K::kVonMises;
    p.a = rd.Number(rd.Require(d, g, "mean"), g + ".mean");
    const YAML::Node k = rd.Require(d, g, "kappa");
    p.b = rd.Number(k, g + ".kappa");
    if (!(p.b >= 0) || p.b > 1e6)
      rd.Fail(k, g + ".kappa", "expected a concentration from 0 (uniform) to 10^6");
    if (p.unit != "deg" && p.unit != "rad")
      rd.Fail(n, f + ".unit", "a von Mises parameter is a direction: give unit deg or rad");
  } else {
    p.kind = K::kSeed;
    if (!d.IsScalar() || d.Scalar() != "true")
      rd.Fail(d, g, "expected 'seed: true' (a fresh seed for every run)");
    if (!p.unit.empty()) rd.Fail(n, f + ".unit", "a seed has no unit");
  }
  return p;
}

}  // namespace

Study ParseStudyFile(const std::string& text, const std::string& path) {
  const YamlReader rd(path);
  const YAML::Node root = rd.LoadRoot(text);
  rd.CheckKeys(root, "",
               {"format", "name", "description", "command", "scenario", "options", "seed", "runs",
                "parameters", "outputs", "time_series", "exceedance", "references"});
  rd.CheckFormat(root, kFormat);
  rd.References(root);
  Study s;
  s.path = path;
  s.text = text;
  s.name = rd.String(rd.Require(root, "", "name"), "name");
  if (root["description"]) s.description = rd.Text(root["description"], "description");

  const YAML::Node command = root["command"], scenario = root["scenario"];
  if (!!command == !!scenario)
    rd.Fail(root, "", "give the base run: either command (a command line) or scenario (a file)");
  const auto words = [&](const YAML::Node& n, const std::string& field) {
    std::vector<std::string> out;
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i)
        out.push_back(rd.String(n[i], YamlReader::Item(field, i)));
    } else {
      std::istringstream in(rd.String(n, field));
      for (std::string w; in >> w;) out.push_back(w);
    }
    return out;
  };
  if (command) {
    s.command = words(command, "command");
    if (s.command.empty()) rd.Fail(command, "command", "expected a command, e.g. turn kvlcc2");
    if (s.command[0] == "run" || s.command[0] == "batch")
      rd.Fail(command, "command",
              s.command[0] == "run" ? "give a scenario as 'scenario: FILE', so that its fields "
                                      "can be varied"
                                    : "a study cannot run a study");
    for (std::size_t i = 1; i < s.command.size(); ++i)
      s.command[i] = ResolveArgument(path, s.command[i]);
    if (root["options"])
      rd.Fail(root["options"], "options",
              "only with scenario (write them "
              "into the command)");
  } else {
    const std::string file = rd.String(scenario, "scenario");
    // A file beside the study, or a bundled scenario's name (canal_transit).
    s.scenario = ResolveArgument(path, file);
    s.command = {"run", s.scenario};
    if (root["options"])
      for (const std::string& w : words(root["options"], "options")) s.command.push_back(w);
  }

  if (root["seed"]) {
    const YAML::Node n = root["seed"];
    s.seed = static_cast<std::uint64_t>(Count(rd, n, "seed", 0, 9007199254740992.0));
  }
  if (root["runs"]) s.runs = Count(rd, root["runs"], "runs", 1, kMaxRuns);

  bool any_random = false;
  double total = 1;
  if (const YAML::Node list = root["parameters"]) {
    rd.NonEmptyList(list, "parameters", "parameters");
    for (std::size_t i = 0; i < list.size(); ++i) {
      StudyParameter p = ReadParameter(rd, list[i], YamlReader::Item("parameters", i));
      for (const StudyParameter& q : s.parameters)
        if (q.name == p.name)
          rd.Fail(list[i], YamlReader::Item("parameters", i) + ".name",
                  "parameter '" + p.name + "' is varied twice");
      any_random |= p.random();
      if (!p.random()) total *= static_cast<double>(p.values.size());
      s.parameters.push_back(std::move(p));
    }
  }
  if (root["runs"] && !any_random && s.runs > 1)
    rd.Fail(root["runs"], "runs",
            "runs repeats random draws, but no parameter is random (the same run would be "
            "repeated)");
  total *= static_cast<double>(s.runs);
  if (total > kMaxRuns)
    rd.Fail(
        root, "",
        "the study has " + std::to_string(static_cast<long long>(total)) + " runs; at most 10^9");

  const YAML::Node outputs = rd.NonEmptyList(rd.Require(root, "", "outputs"), "outputs",
                                             "outputs (keys of the run's JSON summary)");
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string name = rd.String(outputs[i], YamlReader::Item("outputs", i));
    for (const std::string& o : s.outputs)
      if (o == name) rd.Fail(outputs[i], YamlReader::Item("outputs", i), "output named twice");
    s.outputs.push_back(name);
    s.output_lines.push_back(Line(outputs[i]));
  }
  if (const YAML::Node ts = root["time_series"]) {
    rd.NonEmptyList(ts, "time_series", "run numbers (from 0)");
    for (std::size_t i = 0; i < ts.size(); ++i)
      s.time_series.push_back(Count(rd, ts[i], YamlReader::Item("time_series", i), 0, total - 1));
  }
  if (const YAML::Node ex = root["exceedance"]) {
    rd.NonEmptyList(ex, "exceedance", "exceedances");
    for (std::size_t i = 0; i < ex.size(); ++i) {
      const std::string f = YamlReader::Item("exceedance", i);
      rd.CheckKeys(ex[i], f, {"output", "below", "above"});
      StudyExceedance e;
      e.line = Line(ex[i]);
      e.output = rd.String(rd.Require(ex[i], f, "output"), f + ".output");
      bool listed = false;
      for (const std::string& o : s.outputs) listed |= o == e.output;
      if (!listed)
        rd.Fail(ex[i]["output"], f + ".output", "'" + e.output + "' is not one of the outputs");
      if (!!ex[i]["below"] == !!ex[i]["above"]) rd.Fail(ex[i], f, "give below or above");
      e.below = !!ex[i]["below"];
      e.threshold =
          rd.Number(ex[i][e.below ? "below" : "above"], f + (e.below ? ".below" : ".above"));
      s.exceedances.push_back(e);
    }
  }
  return s;
}

Study ReadStudyFile(const std::string& path) {
  return ParseStudyFile(detail::ReadWholeFile(path, "study file"), path);
}

}  // namespace mmgkit
