// mmgkit batch: many runs of one command or scenario with parameters varied, in process on a
// pool of threads (and across MPI ranks, batch_command.cc), into one table with its summary
// (apps/ internal; docs/batch.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "mmgkit/database/study_file.h"

namespace mmgkit::app::cli {

// One row of the study's table.
struct StudyRow {
  long run = -1;
  bool ok = false;
  std::vector<double> parameters;  // in the parameters' units, as the study file gives them
  // Per output: a number, a text (an "end" reason), or missing (null, absent, failed run).
  struct Value {
    bool present = false, is_text = false;
    double number = 0;
    std::string text;
  };
  std::vector<Value> outputs;
  std::string warnings;            // the run's warnings, joined by " | "
  std::string error;               // why a failed run failed
  bool simulation_failed = false;  // it diverged (not an input the base rejects): "diverged"
};

// A number in the shortest text that reads back to the same double (std::to_chars).
std::string ExactNumber(double v);

// The CSV header and rows of a study (run, status, parameters, outputs, warnings, error).
std::string StudyCsvHeader(const Study& study);
std::string StudyCsvRow(const StudyRow& row);
// A row read back from StudyCsvRow's text (a journal line); nothing if the line is torn.
std::optional<StudyRow> ParseStudyCsvRow(const Study& study, const std::string& line);

// The runs of a study: `runs` random draws at each point of the value parameters' product (the
// first parameter varies slowest), draw-major: run i is point i mod points, draw i / points.
long StudyRunCount(const Study& study);
// The parameter values of run `run`, the same whatever order or thread runs it: each random
// parameter of each run draws from its own stream, seeded from (study seed, run, parameter).
std::vector<double> StudyRunParameters(const Study& study, long run);

// Runs the study's runs in process. Construction checks the parameters against the base (an
// option the command does not take, a unit of the wrong dimension, a scenario field whose
// parent is missing, ...) by running run 0: an InputError naming the study file's line.
class StudyRunner {
 public:
  // `series_dir`: where the time histories of the study's time_series runs are written.
  StudyRunner(const Study& study, std::string series_dir);
  // One run; never throws: a failure is a row with its error.
  StudyRow Run(long run) const;
  const Study& study() const { return study_; }

 private:
  StudyRow RunPrepared(long run, const std::vector<double>& values, nlohmann::json* summary,
                       bool write_series) const;
  Study study_;
  std::string series_dir_;
  std::string scenario_text_;             // the base scenario file's text (scenario studies)
  mutable ShipCache ships_;               // each ship file read once
  std::vector<double> option_factor_;     // per parameter: option value per study unit
  std::vector<std::string> option_unit_;  // per parameter: a unit suffix the option reads
};

// Runs `runs` on `threads` threads (0: every core); `done` counts finished runs, `stop` asks the
// workers to finish the run in hand and return (unfinished runs are left out of the result).
// Each finished row is appended to the journal file `journal_prefix` + "-<thread>.csv" (when
// not empty) before it counts, so that an interrupted study resumes without redoing it.
std::vector<StudyRow> RunStudyRuns(const StudyRunner& runner, const std::vector<long>& runs,
                                   int threads, const std::string& journal_prefix,
                                   std::atomic<long>& done, const std::atomic<bool>& stop);

// Percentiles by linear interpolation between order statistics (Hyndman & Fan 1996 type 7,
// NumPy's default): `sorted` ascending, p in [0, 1].
double Percentile(const std::vector<double>& sorted, double p);
// The Clopper-Pearson (1934) exact two-sided confidence interval of a binomial proportion,
// k successes in n trials, at `confidence` (0.95): the beta quantiles, boost::math.
std::pair<double, double> ClopperPearson(long k, long n, double confidence = 0.95);

// The summary of a finished table: per output count, failed, mean, sd, min, p5 .. p95, max;
// the exceedance probabilities with their 95 % intervals; the distinct warnings with their
// counts. JSON and text.
struct StudySummary {
  nlohmann::json json;
  std::string text;
};
StudySummary SummariseStudy(const Study& study, const std::vector<StudyRow>& rows);

// The study's figures: a histogram of every numeric output, and every numeric output against
// every parameter (at most 2000 points each, evenly chosen). File name -> SVG.
std::vector<std::pair<std::string, std::string>> StudyFigures(const Study& study,
                                                              const std::vector<StudyRow>& rows);
// An HTML page with the summary tables and the figures.
std::string StudyReportHtml(const Study& study, const StudySummary& summary,
                            const std::vector<std::pair<std::string, std::string>>& figures);

}  // namespace mmgkit::app::cli
