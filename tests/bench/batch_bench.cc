// Throughput of mmgkit batch in process: KVLCC2 35 deg turns (720 deg, the command's default)
// at random approach speeds, on 1 and 2 threads, and what one run costs through the command
// (parsing, the ship from the study's cache, the set-up, the JSON) over the bare simulation.
#include <benchmark/benchmark.h>

#include <atomic>

#include "apps/batch.h"
#include "apps/commands.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit::app::cli {
namespace {

const Study& TurningStudy() {
  static const Study study = ParseStudyFile(
      "format: mmgkit-study/1\nname: bench\ncommand: turn kvlcc2\nruns: 1000000\n"
      "parameters:\n  - {name: --speed, unit: kn, uniform: {min: 12, max: 16}}\n"
      "outputs: [tactical_diameter_L]\n",
      MMGKIT_DATA_DIR "/studies/bench.yaml");
  return study;
}

// Runs per second of the whole study machinery (the pool, the journal off).
void BM_BatchTurning(benchmark::State& state) {
  const StudyRunner runner(TurningStudy(), "");
  const int threads = static_cast<int>(state.range(0));
  std::vector<long> runs(400);
  long next = 1;
  std::atomic<bool> stop{false};
  for (auto _ : state) {
    for (long& r : runs) r = next++;
    std::atomic<long> done{0};
    benchmark::DoNotOptimize(RunStudyRuns(runner, runs, threads, "", done, stop));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(runs.size()));
}
BENCHMARK(BM_BatchTurning)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One run through the command (Capture + Dispatch), for the cost over BM_TurningCircle1350s.
void BM_TurnThroughTheCommand(benchmark::State& state) {
  ShipCache ships;
  for (auto _ : state) {
    Capture capture;
    capture.ships = &ships;
    Dispatch("turn", {"kvlcc2", "--speed", "15.5"});
    benchmark::DoNotOptimize(capture.summary);
  }
}
BENCHMARK(BM_TurnThroughTheCommand)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mmgkit::app::cli
