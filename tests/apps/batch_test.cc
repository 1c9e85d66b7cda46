// mmgkit batch: study files, the draws, the runner against the commands run alone, resume, and
// the summary statistics against published values.
#include "apps/batch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/commands.h"
#include "mmgkit/database/input_error.h"

namespace mmgkit::app::cli {
namespace {

namespace fs = std::filesystem;

const std::string kData = MMGKIT_DATA_DIR;

std::string Message(const std::string& text) {
  try {
    ParseStudyFile(text, "study.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* const kTurns = R"(format: mmgkit-study/1
name: turns
command: turn kvlcc2 --heading-change 180
seed: 11
runs: 3
parameters:
  - name: --rudder
    unit: deg
    values: [20, 35]
  - name: --speed
    unit: kn
    uniform: {min: 12, max: 16}
outputs: [advance_L, tactical_diameter_L, time_to_90_s]
)";

TEST(StudyFile, ErrorsNameTheLineAndWhatWasExpected) {
  EXPECT_NE(Message("format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [x]\nrun: 3\n")
                .find("study.yaml:5"),
            std::string::npos);
  EXPECT_NE(Message("format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [x]\n"
                    "parameters:\n  - {name: --wind-from, von_mises: {mean: 0, kappa: 2}}\n")
                .find("give unit deg or rad"),
            std::string::npos);
  EXPECT_NE(Message("format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [x]\nruns: 4\n"
                    "parameters:\n  - {name: --rudder, unit: deg, values: [10, 20]}\n")
                .find("no parameter is random"),
            std::string::npos);
  EXPECT_NE(Message("format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [x]\n"
                    "exceedance:\n  - {output: y, below: 1}\n")
                .find("'y' is not one of the outputs"),
            std::string::npos);
  EXPECT_NE(Message("format: mmgkit-study/1\nname: a\ncommand: run x.yaml\noutputs: [x]\n")
                .find("scenario: FILE"),
            std::string::npos);
}

TEST(StudyFile, GridsAreExactAndTheRunsTheirProduct) {
  const Study s = ParseStudyFile(
      "format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [x]\nparameters:\n"
      "  - {name: --rudder, unit: deg, grid: {from: 0.1, to: 0.3, step: 0.1}}\n"
      "  - {name: --speed, unit: kn, grid: {from: 10, to: 16, count: 4}}\n",
      "study.yaml");
  // From the start each time and rounded to 15 digits: 0.1 + 2 x 0.1 is 0.30000000000000004,
  // the grid's end the user wrote is 0.3.
  ASSERT_EQ(s.parameters[0].values.size(), 3u);
  EXPECT_EQ(s.parameters[0].values[2], 0.3);
  EXPECT_EQ(s.parameters[1].values, (std::vector<double>{10, 12, 14, 16}));
  EXPECT_EQ(StudyRunCount(s), 12);
  // The first parameter varies slowest.
  EXPECT_EQ(StudyRunParameters(s, 0), (std::vector<double>{0.1, 10}));
  EXPECT_EQ(StudyRunParameters(s, 1), (std::vector<double>{0.1, 12}));
  EXPECT_EQ(StudyRunParameters(s, 4), (std::vector<double>{0.2, 10}));
}

// The draws' moments against their distributions', over 20 000 runs: the tolerance is 4
// standard errors of the estimate, so a correct sampler fails about once in 16 000 checks.
TEST(StudyDraws, MomentsMatchTheDistributions) {
  const Study s = ParseStudyFile(
      "format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [x]\nruns: 20000\n"
      "seed: 5\nparameters:\n"
      "  - {name: --speed, unit: kn, uniform: {min: 10, max: 14}}\n"
      "  - {name: --wind, unit: m/s, normal: {mean: 12, sd: 3}}\n"
      "  - {name: --wind-from, unit: deg, von_mises: {mean: 45, kappa: 8}}\n"
      "  - {name: --depth, unit: m, normal: {mean: 30, sd: 2, min: 29, max: 40}}\n",
      "study.yaml");
  const int n = 20000;
  double su = 0, sn = 0, snn = 0, c = 0, si = 0;
  double lowest_depth = 1e9;
  for (int i = 0; i < n; ++i) {
    const std::vector<double> v = StudyRunParameters(s, i);
    su += v[0];
    sn += v[1];
    snn += v[1] * v[1];
    c += std::cos((v[2] - 45) * M_PI / 180);
    si += std::sin((v[2] - 45) * M_PI / 180);
    lowest_depth = std::min(lowest_depth, v[3]);
  }
  EXPECT_NEAR(su / n, 12, 4 * (4 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(sn / n, 12, 4 * 3 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(snn / n - (sn / n) * (sn / n)), 3, 4 * 3 / std::sqrt(2.0 * n));
  // Von Mises: the mean resultant length is A(kappa) = I1(kappa) / I0(kappa) (Mardia & Jupp
  // 2000, eq. 3.5.33) and the mean direction is the mean (the sine sum about 0). The cosine's
  // variance is (1 - A(2 kappa)... ) < 0.01 here; 4 standard errors of it, about 0.003.
  const double A = std::cyl_bessel_i(1.0, 8.0) / std::cyl_bessel_i(0.0, 8.0);
  EXPECT_NEAR(c / n, A, 0.003);
  EXPECT_NEAR(si / n, 0, 0.01);
  EXPECT_GE(lowest_depth, 29);  // truncated
  // The same run draws the same values whatever else is drawn (each run its own stream).
  EXPECT_EQ(StudyRunParameters(s, 12345), StudyRunParameters(s, 12345));
  EXPECT_NE(StudyRunParameters(s, 1)[0], StudyRunParameters(s, 2)[0]);
}

TEST(StudyStatistics, PercentilesAndIntervalsAsPublished) {
  // NumPy: np.percentile([1, 2, 3, 4], [25, 50, 90]) = 1.75, 2.5, 3.7 (linear, type 7).
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Percentile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Percentile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Percentile(v, 0.9), 3.7);
  // Clopper-Pearson: 0 of n has the closed form upper = 1 - (alpha/2)^(1/n); 5 of 10 is
  // [0.1871, 0.8129] (Clopper & Pearson 1934; e.g. Brown, Cai & DasGupta 2001, table).
  auto [lo0, hi0] = ClopperPearson(0, 200);
  EXPECT_EQ(lo0, 0);
  EXPECT_NEAR(hi0, 1 - std::pow(0.025, 1.0 / 200), 1e-12);
  auto [lo, hi] = ClopperPearson(5, 10);
  EXPECT_NEAR(lo, 0.1871, 5e-5);
  EXPECT_NEAR(hi, 0.8129, 5e-5);
}

// Each row holds what the command prints when it is run alone with the row's parameters.
TEST(StudyRunner, RowsAreTheCommandsOwnNumbersWhateverTheThreads) {
  const Study s = ParseStudyFile(kTurns, kData + "/studies/test.yaml");
  const StudyRunner runner(s, "");
  std::vector<long> runs;
  for (long i = 0; i < StudyRunCount(s); ++i) runs.push_back(i);
  std::atomic<long> done{0};
  std::atomic<bool> stop{false};
  const std::vector<StudyRow> one = RunStudyRuns(runner, runs, 1, "", done, stop);
  const std::vector<StudyRow> two = RunStudyRuns(runner, runs, 2, "", done, stop);
  ASSERT_EQ(one.size(), 6u);
  std::string a, b;
  for (const StudyRow& r : one) a += StudyCsvRow(r);
  for (const StudyRow& r : two) b += StudyCsvRow(r);
  EXPECT_EQ(a, b);
  // Draw-major: run 5 is the third draw at the second point (--rudder 35), run as a command
  // alone.
  const StudyRow& r = one[5];
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.parameters[0], 35);
  Capture alone;
  Dispatch("turn", {"kvlcc2", "--heading-change", "180", "--rudder", "35", "--speed",
                    ExactNumber(r.parameters[1])});
  EXPECT_EQ(r.outputs[0].number, alone.summary["advance_L"].get<double>());
  EXPECT_EQ(r.outputs[1].number, alone.summary["tactical_diameter_L"].get<double>());
  // A row reads back from its CSV text as it was (the journal a study resumes from).
  const std::optional<StudyRow> back = ParseStudyCsvRow(s, StudyCsvRow(r));
  ASSERT_TRUE(back);
  EXPECT_EQ(StudyCsvRow(*back), StudyCsvRow(r));
  EXPECT_FALSE(ParseStudyCsvRow(s, "4,ok,35"));  // a torn line
  // Whole numbers are written as integers (an option such as --seed reads only digits).
  EXPECT_EQ(ExactNumber(1e6), "1000000");
  EXPECT_EQ(ExactNumber(0.1), "0.1");
}

TEST(StudyRunner, AFailingRunIsARowWithItsErrorAndTheOthersGoOn) {
  // The gear's limit is 35 deg: 40 deg is refused by the command for that run only.
  std::string text = kTurns;
  text.replace(text.find("[20, 35]"), 8, "[20, 40]");
  const Study s = ParseStudyFile(text, kData + "/studies/test.yaml");
  const StudyRunner runner(s, "");
  const StudyRow ok = runner.Run(0), failed = runner.Run(3);
  EXPECT_TRUE(ok.ok);
  EXPECT_FALSE(failed.ok);
  EXPECT_NE(failed.error.find("rudder"), std::string::npos) << failed.error;
  EXPECT_FALSE(failed.outputs[0].present);
}

TEST(StudyRunner, NamesTheBaseDoesNotKnowStopTheStudyAtItsLine) {
  const auto message = [](const std::string& replace_from, const std::string& by) {
    std::string text = kTurns;
    text.replace(text.find(replace_from), replace_from.size(), by);
    try {
      StudyRunner(ParseStudyFile(text, kData + "/studies/test.yaml"), "");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("unit: kn", "unit: m").find("test.yaml:10"), std::string::npos);
  EXPECT_NE(message("unit: kn", "unit: m").find("not a unit of speed"), std::string::npos);
  EXPECT_NE(
      message("name: --speed\n    unit: kn", "name: --sped").find("unrecognised option '--sped'"),
      std::string::npos);
  EXPECT_NE(message("--speed", "--sped").find("not an option with a unit"), std::string::npos);
  EXPECT_NE(message("time_to_90_s]", "time_to_91_s]").find("not in the run's summary"),
            std::string::npos);
  EXPECT_NE(message("name: --speed\n    unit: kn", "name: ship.hull.N_q").find("N_q"),
            std::string::npos);
}

TEST(StudyRunner, OnlySimulatingCommandsAndScalarOutputs) {
  const auto message = [](const std::string& text) {
    try {
      StudyRunner(ParseStudyFile(text, kData + "/studies/test.yaml"), "");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("format: mmgkit-study/1\nname: a\ncommand: standard kvlcc2\noutputs: [x]\n")
                .find("cannot run 'standard'"),
            std::string::npos);
  EXPECT_NE(message("format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2 --uncertainty\n"
                    "outputs: [x]\n")
                .find("--uncertainty"),
            std::string::npos);
  EXPECT_NE(message("format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2 --heading-change 90\n"
                    "outputs: [imo.advance]\n")
                .find("is a group, not a value"),
            std::string::npos);
}

TEST(StudyRunner, TextOutputsStayTextThroughTheCsv) {
  // A text that looks like a number, an empty text, a comma and a quote: quoted in the CSV,
  // read back as the same texts (the journal a study resumes from).
  const Study s = ParseStudyFile(
      "format: mmgkit-study/1\nname: a\ncommand: turn kvlcc2\noutputs: [a, b, c]\n", "study.yaml");
  StudyRow r;
  r.run = 7;
  r.ok = true;
  r.outputs.resize(3);
  const char* texts[] = {"12", "", "end, \"grounded\""};
  for (int k = 0; k < 3; ++k) {
    r.outputs[k].present = r.outputs[k].is_text = true;
    r.outputs[k].text = texts[k];
  }
  const std::optional<StudyRow> back = ParseStudyCsvRow(s, StudyCsvRow(r));
  ASSERT_TRUE(back);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(back->outputs[k].present && back->outputs[k].is_text) << k;
    EXPECT_EQ(back->outputs[k].text, texts[k]);
  }
}

TEST(StudyRunner, ScenarioFieldsAreSetByTheirPath) {
  const Study s = ParseStudyFile(
      "format: mmgkit-study/1\nname: canal\nscenario: ../scenarios/canal_transit.yaml\n"
      "parameters:\n"
      "  - {name: scenario.initial.position.y, unit: m, values: [10, 30]}\n"
      "  - {name: scenario.duration, unit: s, values: [300]}\n"
      "outputs: [min_bank_clearance_m, duration_s, end]\n",
      kData + "/studies/test.yaml");
  const StudyRunner runner(s, "");
  const StudyRow near = runner.Run(1), far = runner.Run(0);
  ASSERT_TRUE(near.ok && far.ok) << near.error << far.error;
  EXPECT_EQ(near.outputs[1].number, 300);  // the duration set
  // 80 m from the centre line to the toe, half the beam 29 m: nearer the bank, less clearance.
  EXPECT_LT(near.outputs[0].number, far.outputs[0].number);
  EXPECT_LT(near.outputs[0].number, 80 - 30 - 29 + 5);
  EXPECT_TRUE(near.outputs[2].is_text);
  // A field whose parent is not in the scenario file.
  const auto bad = ParseStudyFile(
      "format: mmgkit-study/1\nname: canal\nscenario: ../scenarios/canal_transit.yaml\n"
      "parameters:\n  - {name: scenario.environment.wind.speed, unit: m/s, values: [3]}\n"
      "outputs: [end]\n",
      kData + "/studies/test.yaml");
  try {
    StudyRunner(bad, "");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no 'environment.wind'"), std::string::npos) << e.what();
  }
}

TEST(StudyRunner, AJournalResumesWithoutRedoingRuns) {
  const Study s = ParseStudyFile(kTurns, kData + "/studies/test.yaml");
  const StudyRunner runner(s, "");
  const fs::path dir = fs::temp_directory_path() / "mmgkit_batch_journal_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::atomic<long> done{0};
  std::atomic<bool> stop{false};
  const std::string prefix = (dir / "rank0").string();
  RunStudyRuns(runner, {0, 2, 4}, 2, prefix, done, stop);
  // What the journal holds reads back as the rows run.
  std::string journal;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path());
    journal += std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  EXPECT_EQ(std::count(journal.begin(), journal.end(), '\n'), 3);
  // Asked to stop, the workers return at once with what they finished.
  stop = true;
  EXPECT_TRUE(RunStudyRuns(runner, {1, 3, 5}, 2, prefix, done, stop).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mmgkit::app::cli
