#include "batch.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "commands.h"
#include "mmgkit/database/input_error.h"
#include "mmgkit/database/units.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit::app::cli {
namespace {

using K = StudyParameter::Kind;

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a well-mixed 64-bit hash, so that nearby
// (seed, run, parameter) triples seed unrelated streams.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) from the 53 high bits: our own conversion, so that the draws do not depend
// on the standard library's distributions (which differ between implementations).
double Uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double Normal(std::mt19937_64& g) {
  // Box-Muller (1958); 1 - U is in (0, 1], so the logarithm is finite.
  const double u1 = 1 - Uniform(g), u2 = Uniform(g);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

// A von Mises angle about 0 [rad], Best & Fisher (1979), "Efficient simulation of the von Mises
// distribution", Applied Statistics 28(2), 152-157, algorithm VM.
double VonMises(std::mt19937_64& g, double kappa) {
  if (kappa < 1e-8) return kPi * (2 * Uniform(g) - 1);
  const double tau = 1 + std::sqrt(1 + 4 * kappa * kappa);
  const double rho = (tau - std::sqrt(2 * tau)) / (2 * kappa);
  const double r = (1 + rho * rho) / (2 * rho);
  for (;;) {
    const double u1 = Uniform(g), u2 = 1 - Uniform(g), u3 = Uniform(g);
    const double z = std::cos(kPi * u1);
    const double f = (1 + r * z) / (r + z);
    const double c = kappa * (r - f);
    if (c * (2 - c) - u2 > 0 || std::log(c / u2) + 1 - c >= 0)
      return (u3 > 0.5 ? 1 : -1) * std::acos(std::clamp(f, -1.0, 1.0));
  }
}

// The units of the command line's dimensional options (their --help): the study's values are
// converted into them. Options not listed take plain numbers and no unit.
struct OptionUnit {
  const char* option;
  Dimension dim;
  const char* unit;     // the option's unit
  bool suffix = false;  // the option reads "12.5m/s" (a speed option with a unit)
};
const OptionUnit kOptionUnits[] = {
    {"--speed", Dimension::kSpeed, "kn"},
    {"--wind", Dimension::kSpeed, "m/s", true},
    {"--current", Dimension::kSpeed, "m/s", true},
    {"--rudder", Dimension::kAngle, "deg"},
    {"--check", Dimension::kAngle, "deg"},
    {"--heading-change", Dimension::kAngle, "deg"},
    {"--change", Dimension::kAngle, "deg"},
    {"--max-rudder", Dimension::kAngle, "deg"},
    {"--wind-from", Dimension::kAngle, "deg"},
    {"--current-from", Dimension::kAngle, "deg"},
    {"--wave-from", Dimension::kAngle, "deg"},
    {"--depth", Dimension::kLength, "m"},
    {"--wave-height", Dimension::kLength, "m"},
    {"--wave-period", Dimension::kTime, "s"},
    {"--dt", Dimension::kTime, "s"},
    {"--duration", Dimension::kTime, "s"},
    {"--hold", Dimension::kTime, "s"},
    {"--statistics-from", Dimension::kTime, "s"},
    {"--statistics-to", Dimension::kTime, "s"},
    {"--counter", Dimension::kAngle, "deg"},
    {"--rpm", Dimension::kRevolutionRate, "rpm"},
    {"--rps", Dimension::kRevolutionRate, "1/s"},
};

// Options a study may not vary: they change how the ship is read (one ship per study) or what
// a run writes (the batch writes its own outputs).
bool Forbidden(const std::string& option) {
  static const std::set<std::string> names = {"--json",
                                              "--csv",
                                              "--svg",
                                              "--history-svg",
                                              "--hull",
                                              "--added-mass",
                                              "--friction",
                                              "--residual",
                                              "--wake",
                                              "--epsilon",
                                              "--allow-extrapolation",
                                              "--help",
                                              "-o",
                                              "--output"};
  return names.count(option) > 0;
}

// A CSV field, quoted where it must be (or always, `force`: a text output, so that "" is an
// empty text and "12" a text, not a missing value or a number).
std::string CsvField(const std::string& s, bool force = false) {
  if (!force && s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

// One CSV field read back, and whether it was quoted.
struct CsvValue {
  std::string text;
  bool quoted = false;
};

// Splits one CSV line (quotes as CsvField writes them); nothing on an unterminated quote.
std::optional<std::vector<CsvValue>> SplitCsv(const std::string& line) {
  std::vector<CsvValue> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back().text += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back().text += c;
      }
    } else if (c == '"') {
      quoted = out.back().quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back().text += c;
    }
  }
  if (quoted) return std::nullopt;
  return out;
}

// The JSON value at a dotted path ("overshoots_deg.0"), or null.
const nlohmann::json* At(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json* at = &j;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (at->is_object()) {
      auto it = at->find(key);
      if (it == at->end()) return nullptr;
      at = &*it;
    } else if (at->is_array() && !key.empty() &&
               key.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t i = std::stoul(key);
      if (i >= at->size()) return nullptr;
      at = &(*at)[i];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return at;
}

// The node at a dotted path of a scenario document, created as a key of an existing mapping
// when absent; an InputError (the study file, the parameter's line) when its parent is missing.
YAML::Node Field(YAML::Node root, const std::string& path, const Study& study,
                 const StudyParameter& p) {
  YAML::Node at = root;
  std::size_t start = 0;
  std::string walked;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const bool last = dot == std::string::npos;
    walked += (walked.empty() ? "" : ".") + key;
    if (at.IsSequence()) {
      if (key.empty() || key.find_first_not_of("0123456789") != std::string::npos ||
          std::stoul(key) >= at.size())
        throw InputError(study.path, p.line, 0, p.name,
                         "the scenario's " + walked + " is not an item of its list (0 to " +
                             std::to_string(at.size() - 1) + ")");
      at.reset(at[std::stoul(key)]);
    } else if (at.IsMap()) {
      if (!at[key] && !last)
        throw InputError(study.path, p.line, 0, p.name,
                         "the scenario file has no '" + walked + "'");
      at.reset(at[key]);
    } else {
      throw InputError(study.path, p.line, 0, p.name,
                       "the scenario's " + walked + " is inside a value, not a mapping or list");
    }
    if (last) return at;
    start = dot + 1;
  }
}

}  // namespace

std::string ExactNumber(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
  // Whole numbers as integers: "1000000", never "1e+06" (an option such as --seed reads only
  // digits). Below 2^53 every integer is exact.
  if (v == std::floor(v) && std::abs(v) < 9007199254740992.0)
    return std::to_string(static_cast<long long>(v));
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {
long PointCount(const Study& s) {
  long n = 1;
  for (const StudyParameter& p : s.parameters)
    if (!p.random()) n *= static_cast<long>(p.values.size());
  return n;
}
}  // namespace

long StudyRunCount(const Study& s) { return s.runs * PointCount(s); }

std::vector<double> StudyRunParameters(const Study& s, long run) {
  std::vector<double> out(s.parameters.size());
  // Draw-major: runs 0 .. points - 1 are the first draw at every point, and so on, so that the
  // runs done of an interrupted study cover every point, and more runs keep the ones before.
  long point = run % PointCount(s);
  // Mixed radix over the value parameters, the last one fastest.
  for (std::size_t k = s.parameters.size(); k-- > 0;) {
    const StudyParameter& p = s.parameters[k];
    if (p.random()) continue;
    const long m = static_cast<long>(p.values.size());
    out[k] = p.values[static_cast<std::size_t>(point % m)];
    point /= m;
  }
  for (std::size_t k = 0; k < s.parameters.size(); ++k) {
    const StudyParameter& p = s.parameters[k];
    if (!p.random()) continue;
    std::mt19937_64 g(Mix(Mix(s.seed) ^ Mix(static_cast<std::uint64_t>(run) * 0x100000001B3ull +
                                            static_cast<std::uint64_t>(k))));
    switch (p.kind) {
      case K::kUniform:
        out[k] = p.a + (p.b - p.a) * Uniform(g);
        break;
      case K::kNormal: {
        double x;
        do x = p.a + p.b * Normal(g);
        while (x < p.lower || x > p.upper);
        out[k] = x;
        break;
      }
      case K::kVonMises: {
        const double to_rad = p.unit == "deg" ? kPi / 180 : 1;
        out[k] = p.a + VonMises(g, p.b) / to_rad;
        break;
      }
      case K::kSeed:
        out[k] = static_cast<double>(g() >> 11);  // 53 bits: exact as a double
        break;
      case K::kValues:
        break;
    }
  }
  return out;
}

std::string StudyCsvHeader(const Study& s) {
  std::string h = "run,status";
  for (const StudyParameter& p : s.parameters)
    h += "," + CsvField(p.name + (p.unit.empty() ? "" : " [" + p.unit + "]"));
  for (const std::string& o : s.outputs) h += "," + CsvField(o);
  return h + ",warnings,error\n";
}

std::string StudyCsvRow(const StudyRow& r) {
  std::string line = std::to_string(r.run) + (r.ok                  ? ",ok"
                                              : r.simulation_failed ? ",diverged"
                                                                    : ",failed");
  for (double v : r.parameters) line += "," + ExactNumber(v);
  for (const StudyRow::Value& v : r.outputs)
    line += "," + (!v.present  ? std::string()
                   : v.is_text ? CsvField(v.text, true)
                               : ExactNumber(v.number));
  return line + "," + CsvField(r.warnings) + "," + CsvField(r.error) + "\n";
}

std::optional<StudyRow> ParseStudyCsvRow(const Study& s, const std::string& text) {
  std::string line = text;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  const std::optional<std::vector<CsvValue>> f = SplitCsv(line);
  const std::size_t np = s.parameters.size(), no = s.outputs.size();
  if (!f || f->size() != 4 + np + no) return std::nullopt;
  // A number that is the whole field (std::from_chars: no locale, no leading space).
  const auto number = [](const std::string& t, auto& out) {
    const char* end = t.data() + t.size();
    const auto res = std::from_chars(t.data(), end, out);
    return !t.empty() && res.ec == std::errc() && res.ptr == end;
  };
  StudyRow r;
  if (!number((*f)[0].text, r.run)) return std::nullopt;
  const std::string& status = (*f)[1].text;
  if (status != "ok" && status != "failed" && status != "diverged") return std::nullopt;
  r.ok = status == "ok";
  r.simulation_failed = status == "diverged";
  for (std::size_t k = 0; k < np; ++k) {
    double v = 0;
    if (!number((*f)[2 + k].text, v)) return std::nullopt;
    r.parameters.push_back(v);
  }
  for (std::size_t k = 0; k < no; ++k) {
    const CsvValue& t = (*f)[2 + np + k];
    StudyRow::Value v;
    if (t.quoted) {
      v.present = v.is_text = true;
      v.text = t.text;
    } else if (!t.text.empty()) {
      if (!number(t.text, v.number)) return std::nullopt;
      v.present = true;
    }
    r.outputs.push_back(v);
  }
  r.warnings = (*f)[2 + np + no].text;
  r.error = (*f)[3 + np + no].text;
  return r;
}

StudyRunner::StudyRunner(const Study& study, std::string series_dir)
    : study_(study), series_dir_(std::move(series_dir)) {
  const Study& s = study_;
  // The commands that simulate and report through a capture; the others print, write files of
  // their own or run studies themselves.
  static const std::set<std::string> studied = {
      "turn",  "zigzag",       "spiral",        "reverse-spiral", "pullout", "stop",
      "coast", "speed-change", "course-change", "checkhelm",      "run"};
  if (!studied.count(s.command[0])) {
    std::string all;
    for (const std::string& c : studied) all += (all.empty() ? "" : ", ") + c;
    throw InputError(s.path, 0, 0, "command",
                     "a study cannot run '" + s.command[0] + "'; it runs one of: " + all);
  }
  for (const std::string& w : s.command)
    if (w == "--uncertainty" || w == "--help" || w == "-h")
      throw InputError(s.path, 0, 0, "command", "a study cannot run " + w + " (it prints tables)");
  if (!s.scenario.empty()) {
    const std::string path = ResolveBundled(s.scenario, "scenarios", "scenario");
    study_.command[1] = path;
    study_.scenario = path;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(s.path, 0, 0, "scenario", "cannot read the scenario file " + path);
    std::stringstream ss;
    ss << in.rdbuf();
    scenario_text_ = ss.str();
  }
  std::optional<YAML::Node> base_doc;
  for (const StudyParameter& p : s.parameters) {
    double factor = 1;
    std::string suffix;
    const auto fail = [&](const std::string& why) {
      throw InputError(s.path, p.line, 0, p.name, why);
    };
    if (p.name.rfind("--", 0) == 0) {
      if (Forbidden(p.name)) fail("a study cannot vary " + p.name);
      const OptionUnit* u = nullptr;
      for (const OptionUnit& o : kOptionUnits)
        if (p.name == o.option) u = &o;
      if (p.kind == K::kSeed && p.name != "--seed") fail("only --seed takes a seed");
      if (u) {
        if (p.unit.empty())
          fail("give the unit of the values (" + p.name + " is in " + u->unit +
               ", e.g. unit: " + u->unit + ")");
        const std::optional<double> from = UnitFactor(u->dim, p.unit);
        if (!from)
          fail("unit '" + p.unit + "' is not a unit of " + DimensionName(u->dim) + " (" +
               UnitsOf(u->dim) + ")");
        factor = *from / *UnitFactor(u->dim, u->unit);
        if (u->suffix) suffix = u->unit;
      } else if (!p.unit.empty()) {
        std::string with_units;
        for (const OptionUnit& o : kOptionUnits)
          with_units +=
              std::string(with_units.empty() ? "" : ", ") + o.option + " [" + o.unit + "]";
        fail(p.name + " is not an option with a unit (" + with_units +
             "): any other option takes a plain number, without unit");
      }
    } else if (p.name.rfind("ship.", 0) == 0) {
      if (!p.unit.empty()) fail("ship coefficients are non-dimensional: remove the unit");
      if (p.kind == K::kSeed) fail("a ship coefficient is not a seed");
    } else if (p.name.rfind("scenario.", 0) == 0) {
      if (s.scenario.empty()) fail("scenario fields can be varied only in a scenario study");
      if (!base_doc) {  // parsed once for all the fields
        try {
          base_doc = YAML::Load(scenario_text_);
        } catch (const YAML::Exception& e) {
          fail("the scenario file " + study_.scenario + " is not YAML: " + e.msg);
        }
      }
      Field(*base_doc, p.name.substr(9), s, p);  // throws when the field's parent is missing
    } else {
      fail(
          "expected an option of the command (--speed), a ship coefficient (ship.hull.N_r) or "
          "a scenario field (scenario.environment.wind.speed)");
    }
    option_factor_.push_back(factor);
    option_unit_.push_back(suffix);
  }
  // Run 0 tells what the names mean: an unknown option, coefficient or field, or a value the
  // base does not accept, stops the study here instead of failing every run.
  nlohmann::json summary;
  const StudyRow first = RunPrepared(0, StudyRunParameters(s, 0), &summary, false);
  if (!first.ok && !first.simulation_failed) {
    // An option the command does not take is the parameter's line.
    for (const StudyParameter& p : s.parameters)
      if (first.error.find("'" + p.name + "'") != std::string::npos)
        throw InputError(s.path, p.line, 0, p.name, "run 0 of the study fails: " + first.error);
    std::string values;
    for (std::size_t k = 0; k < s.parameters.size(); ++k)
      values += (k ? ", " : "") + s.parameters[k].name + " = " + ExactNumber(first.parameters[k]) +
                (s.parameters[k].unit.empty() ? "" : " " + s.parameters[k].unit);
    throw InputError(s.path, 0, 0, "",
                     "run 0 of the study" + (values.empty() ? "" : " (" + values + ")") +
                         " fails: " + first.error);
  }
  if (!first.ok) return;  // a run that diverged, say: the outputs cannot be checked on it
  for (std::size_t k = 0; k < s.outputs.size(); ++k)
    if (!At(summary, s.outputs[k])) {
      std::string keys;
      for (const auto& [key, value] : summary.items())
        if (value.is_number() || value.is_string() || value.is_null() || value.is_boolean())
          keys += (keys.empty() ? "" : ", ") + key;
      throw InputError(s.path, s.output_lines[k], 0, "outputs",
                       "'" + s.outputs[k] + "' is not in the run's summary (mmgkit " +
                           s.command[0] + " --json -); its values are: " + keys +
                           ", and the groups below them by path (imo.advance.value)");
    } else if (const nlohmann::json* j = At(summary, s.outputs[k]);
               j->is_object() || j->is_array()) {
      throw InputError(s.path, s.output_lines[k], 0, "outputs",
                       "'" + s.outputs[k] + "' is a group, not a value: give one of " +
                           (j->is_object() ? "its keys (" + s.outputs[k] + "." +
                                                 (j->empty() ? "..." : j->begin().key()) + ")"
                                           : "its items by number (" + s.outputs[k] + ".0)"));
    }
}

StudyRow StudyRunner::Run(long run) const {
  return RunPrepared(run, StudyRunParameters(study_, run), nullptr, true);
}

StudyRow StudyRunner::RunPrepared(long run, const std::vector<double>& values,
                                  nlohmann::json* summary, bool write_series) const {
  const Study& s = study_;
  StudyRow row;
  row.run = run;
  row.parameters = values;
  row.outputs.resize(s.outputs.size());
  Capture capture;
  capture.ships = &ships_;
  std::vector<std::string> args(s.command.begin() + 1, s.command.end());
  try {
    std::optional<YAML::Node> doc;  // the scenario with this run's fields, when it has any
    for (std::size_t k = 0; k < s.parameters.size(); ++k) {
      const StudyParameter& p = s.parameters[k];
      const double v = values[k];
      if (p.name.rfind("--", 0) == 0) {
        const std::string text = ExactNumber(v * option_factor_[k]) + option_unit_[k];
        // The base's own value, "--rudder 35" or "--rudder=35", is replaced.
        auto it = std::find_if(args.begin(), args.end(), [&](const std::string& a) {
          return a == p.name || a.rfind(p.name + "=", 0) == 0;
        });
        if (it != args.end() && *it != p.name)
          *it = p.name + "=" + text;
        else if (it != args.end() && it + 1 != args.end())
          *(it + 1) = text;
        else
          args.insert(args.end(), {p.name, text});
      } else if (p.name.rfind("ship.", 0) == 0) {
        capture.coefficients.emplace_back(p.name.substr(5), v);
      } else {
        if (!doc) doc = YAML::Load(scenario_text_);
        YAML::Node field = Field(*doc, p.name.substr(9), s, p);
        if (p.unit.empty()) {
          field =
              p.kind == K::kSeed ? std::to_string(static_cast<std::uint64_t>(v)) : ExactNumber(v);
        } else {
          YAML::Node q;
          q["value"] = ExactNumber(v);
          q["unit"] = p.unit;
          field = q;
        }
      }
    }
    if (doc) {
      YAML::Emitter out;
      out << *doc;
      capture.scenario_path = s.scenario;
      capture.scenario_text = out.c_str();
    }
    if (write_series && !series_dir_.empty() &&
        std::find(s.time_series.begin(), s.time_series.end(), run) != s.time_series.end()) {
      char name[64];
      std::snprintf(name, sizeof name, "/run-%06ld.csv", run);
      args.insert(args.end(), {"--csv", series_dir_ + name});
    }
    Dispatch(s.command[0], args);
    row.ok = true;
    if (summary) *summary = capture.summary;
    for (std::size_t k = 0; k < s.outputs.size(); ++k) {
      const nlohmann::json* j = At(capture.summary, s.outputs[k]);
      StudyRow::Value& v = row.outputs[k];
      if (!j || j->is_null()) continue;
      v.present = true;
      if (j->is_number()) {
        v.number = j->get<double>();
      } else if (j->is_boolean()) {
        v.number = j->get<bool>() ? 1 : 0;
      } else if (j->is_string()) {
        v.is_text = true;
        v.text = j->get<std::string>();
      } else {
        v.is_text = true;
        v.text = j->dump();
      }
    }
  } catch (const SimulationError& e) {
    row.error = e.what();
    row.simulation_failed = true;
  } catch (const InputError& e) {
    row.error = e.what();
    // A scenario file rejected: its text was written by the study, so say which parameters.
    if (!capture.scenario_text.empty())
      row.error += " (the scenario as the study's parameters set it)";
  } catch (const UsageError& e) {
    row.error = e.what();
  } catch (const boost::program_options::error& e) {
    row.error = e.what();
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  // The warnings the command puts in its summary (a scenario's, a run's conditions) count too.
  for (const nlohmann::json* list :
       {At(capture.summary, "warnings"), At(capture.summary, "conditions.warnings")})
    if (list && list->is_array())
      for (const nlohmann::json& w : *list)
        if (w.is_string()) capture.warnings.push_back(w.get<std::string>());
  std::sort(capture.warnings.begin(), capture.warnings.end());
  capture.warnings.erase(std::unique(capture.warnings.begin(), capture.warnings.end()),
                         capture.warnings.end());
  for (const std::string& w : capture.warnings)
    row.warnings += (row.warnings.empty() ? "" : " | ") + w;
  return row;
}

std::vector<StudyRow> RunStudyRuns(const StudyRunner& runner, const std::vector<long>& runs,
                                   int threads, const std::string& journal_prefix,
                                   std::atomic<long>& done, const std::atomic<bool>& stop) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(1, runs.size())));
  std::vector<std::vector<StudyRow>> rows(threads);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};  // one thread's error stops the others
  std::vector<std::string> errors(threads);
  const auto work = [&](int t) {
    std::FILE* journal = nullptr;
    if (!journal_prefix.empty()) {
      const std::string path = journal_prefix + "-" + std::to_string(t) + ".csv";
      journal = std::fopen(path.c_str(), "a+");
      if (!journal) {
        errors[t] = "cannot open the journal " + path;
        failed = true;
        return;
      }
      // A line torn by a hard kill is ended, so that the next row starts a line of its own.
      if (std::fseek(journal, -1, SEEK_END) == 0 && std::fgetc(journal) != '\n')
        std::fputc('\n', journal);
      std::fseek(journal, 0, SEEK_END);
    }
    try {
      for (;;) {
        if (stop.load() || failed.load()) break;
        const std::size_t i = next.fetch_add(1);
        if (i >= runs.size()) break;
        StudyRow r = runner.Run(runs[i]);
        if (journal) {
          const std::string line = StudyCsvRow(r);
          if (std::fwrite(line.data(), 1, line.size(), journal) != line.size() ||
              std::fflush(journal) != 0) {
            errors[t] = "cannot write the journal " + journal_prefix + "-" + std::to_string(t) +
                        ".csv (disk full?)";
            failed = true;
            break;
          }
        }
        rows[t].push_back(std::move(r));
        done.fetch_add(1);
      }
    } catch (const std::exception& e) {  // out of memory, say: the study stops, and says why
      errors[t] = e.what();
      failed = true;
    }
    if (journal) std::fclose(journal);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& th : pool) th.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  std::vector<StudyRow> all;
  for (auto& r : rows)
    for (StudyRow& x : r) all.push_back(std::move(x));
  std::sort(all.begin(), all.end(),
            [](const StudyRow& a, const StudyRow& b) { return a.run < b.run; });
  return all;
}

double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::pair<double, double> ClopperPearson(long k, long n, double confidence) {
  const double alpha = 1 - confidence;
  namespace bm = boost::math;
  const double lower =
      k == 0 ? 0.0
             : bm::quantile(bm::beta_distribution<double>(static_cast<double>(k),
                                                          static_cast<double>(n - k + 1)),
                            alpha / 2);
  const double upper = k == n
                           ? 1.0
                           : bm::quantile(bm::beta_distribution<double>(static_cast<double>(k + 1),
                                                                        static_cast<double>(n - k)),
                                          1 - alpha / 2);
  return {lower, upper};
}

}  // namespace mmgkit::app::cli
