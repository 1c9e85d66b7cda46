// Study files: YAML (format mmgkit-study/1, docs/batch.md) naming a base run (a command of the
// command line, or a scenario file), the parameters to vary (a list, a grid, or random draws)
// and the outputs to keep. Read strictly: every error names the file, line, field and what was
// expected. What a parameter's name means is checked by the batch runner (apps/batch.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mmgkit {

struct StudyParameter {
  // "--speed" (an option of the base command), "ship.hull.N_r" (a coefficient of the ship),
  // "scenario.environment.wind.speed" (a field of the base scenario file, by its path).
  std::string name;
  enum class Kind {
    kValues,    // values, in order (a list or a grid)
    kUniform,   // a, b: lower and upper bound
    kNormal,    // a, b: mean and standard deviation; lower, upper: truncation (rejection)
    kVonMises,  // a: mean direction, b: concentration kappa [-]; drawn in [mean - 180, mean + 180)
    kSeed,      // a fresh random seed (an integer) for every run
  };
  Kind kind = Kind::kValues;
  std::vector<double> values;            // kValues, in `unit`
  double a = 0, b = 0;                   // in `unit` (kappa: none)
  double lower = -1e308, upper = 1e308;  // kNormal's truncation, in `unit`
  std::string unit;                      // as given; empty: none
  int line = 0;                          // in the study file, for messages
  bool random() const { return kind != Kind::kValues; }
};

// An exceedance probability to estimate: P(output < threshold) or P(output > threshold).
struct StudyExceedance {
  std::string output;
  bool below = true;
  double threshold = 0;
  int line = 0;
};

struct Study {
  std::string path;  // where it was read from (for messages)
  std::string name, description;
  // The base run: a command and its arguments, as on the command line after "mmgkit"
  // ({"turn", "kvlcc2", "--rudder", "35"}; {"run", "/abs/scenario.yaml"} for a scenario).
  // Relative file paths in them are resolved against the study file's folder.
  std::vector<std::string> command;
  std::string scenario;  // the scenario file of a `run` base (resolved path), else empty
  std::vector<StudyParameter> parameters;
  long runs = 1;           // random draws at each point of the value parameters' product
  std::uint64_t seed = 1;  // of every random draw (and of kSeed parameters)
  // What to keep of each run: paths into the run's JSON summary ("tactical_diameter_L",
  // "overshoots_deg.0", "course_keeping.rms_heading_error_deg").
  std::vector<std::string> outputs;
  std::vector<int> output_lines;
  std::vector<long> time_series;  // runs whose time histories are written (CSV)
  std::vector<StudyExceedance> exceedances;
  std::string text;  // the file's text (a resumed study must be the same study)
};

// Throws InputError.
Study ReadStudyFile(const std::string& path);
// Same, from text; `path` is used in messages and to resolve relative paths.
Study ParseStudyFile(const std::string& text, const std::string& path);

}  // namespace mmgkit
