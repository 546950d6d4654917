// ETH/UCY track files: reading each shipped recording (students001.txt, the largest, has 21,813
// rows of 415 people). Issue 26's target: a recording of 20,000 rows well under a second.
#include <benchmark/benchmark.h>

#include <string>

#include "game/scenario/track_file.h"

namespace {

void BM_LoadTracks(benchmark::State& state, const char* file) {
  const std::string path = DBUGSIM_SOURCE_DIR "/assets/pedestrians/" + std::string(file);
  std::size_t rows = 0;
  for (auto _ : state) {
    const auto tracks = game::LoadTracks(path);
    rows = 0;
    for (const game::Track& track : tracks) rows += track.times.size();
    benchmark::DoNotOptimize(rows);
  }
  state.counters["rows"] = static_cast<double>(rows);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rows));
}
BENCHMARK_CAPTURE(BM_LoadTracks, biwi_eth, "biwi_eth.txt")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadTracks, students001, "students001.txt")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
