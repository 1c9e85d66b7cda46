// Identification timings (issue 4 aims: captive regression well under a second; a free-running
// fit of about ten coefficients to three logs under 30 s).
#include <benchmark/benchmark.h>

#include <string>

#include "mmgkit/database/captive_data.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/identify/captive.h"
#include "mmgkit/identify/trials.h"
#include "mmgkit/simulate/replay.h"
#include "mmgkit/simulate/uncertainty.h"

namespace mmgkit {
namespace {

std::string Shared(const std::string& rel) { return std::string(MMGKIT_SHARED_DIR) + "/" + rel; }

void BM_FitCaptiveKvlcc2(benchmark::State& state) {
  ShipFile f = LoadShipFile(MMGKIT_DATA_DIR "/ships/kvlcc2.yaml");
  FroudeScale(f, 45.714);
  const Particulars& p = f.ship.particulars;
  const CaptiveData data =
      ReadSimmanCaptive(Shared("data/kvlcc2_simman2008/captive.csv"), p.L_pp / p.d);
  const std::vector<std::string> names = {
      "hull.R_0",         "hull.X_vv",       "hull.X_vvvv",     "hull.Y_v",
      "hull.Y_vvv",       "hull.N_v",        "hull.N_vvv",      "interaction.t_P",
      "interaction.w_P0", "interaction.t_R", "interaction.a_H", "interaction.epsilon",
      "interaction.kappa"};
  for (auto _ : state) benchmark::DoNotOptimize(FitCaptive(f.ship, data, names));
}
BENCHMARK(BM_FitCaptiveKvlcc2)->Unit(benchmark::kMillisecond);

void BM_FitTrialsThreeMarinLogs(benchmark::State& state) {
  const Ship<double> ship = LoadShipFile(MMGKIT_DATA_DIR "/ships/kvlcc2.yaml").ship;
  std::vector<TimeHistory> logs;
  for (const char* run : {"tc_35", "zz_10", "zz_-10"})
    logs.push_back(ReadMarinFreeRunning(
        Shared(std::string("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_") + run + "_m.dat")));
  const std::vector<std::string> names = {"hull.Y_v",
                                          "hull.Y_r",
                                          "hull.N_v",
                                          "hull.N_r",
                                          "hull.Y_vvv",
                                          "hull.Y_vrr",
                                          "hull.N_vvr",
                                          "hull.N_rrr",
                                          "interaction.gamma_R_pos",
                                          "interaction.gamma_R_neg"};
  TrialFitOptions o;
  o.fit_rudder_offset = true;
  o.max_iterations = 200;
  for (auto _ : state) benchmark::DoNotOptimize(FitTrials(ship, logs, names, o));
}
BENCHMARK(BM_FitTrialsThreeMarinLogs)->Unit(benchmark::kMillisecond)->Iterations(3);

// Replaying a measured log (compare, validate, identify --validate): MARIN's 10/10 zig-zag,
// 3 840 samples of 0.135 s, RK4 with the measured inputs at every stage.
void BM_ReplayMarinZigZag(benchmark::State& state) {
  const Ship<double> ship = LoadShipFile(MMGKIT_DATA_DIR "/ships/kvlcc2.yaml").ship;
  const TimeHistory log =
      ReadMarinFreeRunning(Shared("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_zz_10_m.dat"));
  for (auto _ : state) benchmark::DoNotOptimize(ReplayLog(ship, log));
}
BENCHMARK(BM_ReplayMarinZigZag)->Unit(benchmark::kMillisecond);

// The uncertainty of a 10/10 zig-zag's indices from four coefficients: linearised (9 runs) and
// with 300 draws.
void BM_ZigZagUncertainty(benchmark::State& state) {
  const ShipFile f = LoadShipFile(MMGKIT_DATA_DIR "/ships/kvlcc2.yaml");
  const CoefficientCovariance cov =
      UncertaintyCovariance(f, {"hull.Y_v", "hull.Y_r", "hull.N_v", "hull.N_r"}, 0.02);
  UncertaintyOptions o;
  o.speed = f.approach_speed;
  o.samples = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(PredictionUncertainty(f.ship, cov, ZigZagManoeuvre(ZigZag{}), o));
}
BENCHMARK(BM_ZigZagUncertainty)->Arg(0)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mmgkit
