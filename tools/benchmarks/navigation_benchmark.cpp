// The global planner (game/planners/global_planner.h): building the configuration-space grid of a
// floor plan of N x N cells of 0.05 m, and one plan across it from corner to corner by A* and by
// Lazy Theta*; issue 27 asks for a plan on 1,000 x 1,000 cells in at most 50 ms. Then the tick
// of a run with the layer on beside the same run without it (the U-trap with ORCA, which crosses
// it either way... only with the layer: its ticks are compared over the same number of ticks).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "floor_plan.h"
#include "game/planners/global_planner.h"
#include "game/scenario/scenario.h"
#include "game/world/navigation.h"
#include "game/world/simulation.h"

namespace {

using game_bench::FloorPlan;
using game_bench::kCell;

game::NavigationGrid GridOf(const engine::Shape& map, std::size_t n) {
  game::NavigationGrid grid({0.0, 0.0}, n, n, kCell, 0.075, 0.1);
  grid.Stamp(map, {});
  return grid;
}

void BM_BuildGrid(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const engine::Shape map = engine::GridShape{FloorPlan(n)};
  for (auto _ : state) benchmark::DoNotOptimize(GridOf(map, n));
  state.counters["cells"] = static_cast<double>(n * n);
}
BENCHMARK(BM_BuildGrid)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_Plan(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto search = state.range(1) == 0 ? game::GridSearch::AStar : game::GridSearch::ThetaStar;
  const auto room = static_cast<std::size_t>(state.range(2));
  const engine::Shape map = engine::GridShape{FloorPlan(n, room)};
  const game::NavigationGrid grid = GridOf(map, n);
  const game::PlacedShape shapes[] = {{&map, {}}};
  // From the middle of the first room to the middle of the last, through every room between.
  const double far = (static_cast<double>(n) - 20.0) * kCell;
  const engine::Vec2 start{20 * kCell, 20 * kCell}, goal{far, far};
  game::GridSearchSpace space;
  game::GridPlan plan;
  for (auto _ : state) {
    plan = game::SearchGrid(grid, shapes, start, goal, {search, 1.0}, space);
    benchmark::DoNotOptimize(plan.path.data());
  }
  if (plan.path.empty()) state.SkipWithError(plan.problem.c_str());
  state.counters["expanded"] = static_cast<double>(plan.expanded);
  state.counters["length_m"] = plan.Length();
  state.SetLabel(std::string(state.range(1) == 0 ? "astar" : "theta_star") + ", rooms of " +
                 std::to_string(room) + " cells");
}
BENCHMARK(BM_Plan)
    ->Args({250, 0, 40})
    ->Args({250, 1, 40})
    ->Args({1000, 0, 40})
    ->Args({1000, 1, 40})
    ->Args({1000, 0, 200})
    ->Args({1000, 1, 200})
    ->Unit(benchmark::kMillisecond);

// The mean tick of ORCA's first 400 ticks on the U-trap: without the layer (0), with A* and a
// check of the path every second (1), with a check every tick (2, the dearest replanning).
void BM_TickWithLayer(benchmark::State& state) {
  game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/navigation/u_trap.yaml");
  const int mode = static_cast<int>(state.range(0));
  if (mode > 0) game::AssignSetting("planner.navigation.global_planner", "astar", scenario.planner);
  if (mode == 2) game::AssignSetting("planner.navigation.replan_period", "0.03", scenario.planner);
  constexpr int kTicks = 400;
  for (auto _ : state) {
    state.PauseTiming();
    game::Simulation simulation(scenario, game::RobotsOf(scenario, "orca", 1));
    state.ResumeTiming();
    for (int t = 0; t < kTicks; ++t) simulation.Tick();
  }
  state.SetItemsProcessed(state.iterations() * kTicks);
  state.SetLabel(mode == 0 ? "no layer" : mode == 1 ? "astar, checks 1 s" : "astar, checks a tick");
}
BENCHMARK(BM_TickWithLayer)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
