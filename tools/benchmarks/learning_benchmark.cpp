// dbugsim.gym's C++ half (game/learning/nav_task.h) without Python: a step of N environments of
// CrowdNav's circle crossing (5 humans, holonomic robot) under random actions, on 1 thread and on
// 2, reported per environment step. tools/benchmarks/gym_benchmark.py measures the same through
// Python; the gap between the two is the binding's and numpy's.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "game/core/random.h"
#include "game/generators/generator.h"
#include "game/learning/nav_task.h"

namespace {

std::shared_ptr<const game::SceneSource> CircleCrossing() {
  const game::GeneratorDescriptor& family = game::GeneratorOf("circle_crossing");
  auto source = std::make_shared<game::SceneSource>(
      game::SceneSource::Family(family, game::ParameterValues(family.parameters)));
  source->Set({}, game::RobotModel::Holonomic, true);
  return source;
}

void BM_NavBatchStep(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const auto threads = static_cast<std::size_t>(state.range(1));
  game::NavBatch batch(CircleCrossing(), {}, count, threads);
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t i = 0; i < count; ++i) seeds[i] = i;
  batch.Seed(seeds);
  std::vector<float> obs(count * batch.Layout().Size());
  batch.Reset(obs);
  game::Random random(1);
  std::vector<float> actions(64 * count * 2);
  for (float& a : actions) a = static_cast<float>(random.Uniform(-1.0, 1.0));
  std::vector<double> rewards(count);
  const auto terminated = std::make_unique<bool[]>(count);
  const auto truncated = std::make_unique<bool[]>(count);
  std::size_t call = 0;
  for (auto _ : state) {
    const std::span<const float> these(actions.data() + (call++ % 64) * count * 2, count * 2);
    batch.Step(these, obs, rewards, {terminated.get(), count}, {truncated.get(), count});
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}
BENCHMARK(BM_NavBatchStep)
    ->ArgNames({"envs", "threads"})
    ->Args({1, 1})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Args({256, 1})
    ->Args({256, 2})
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
