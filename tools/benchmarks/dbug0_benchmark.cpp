// D-Bug0's cost on the paper scenario: one optimisation at its busiest tick and whole runs of
// D-Bug0, each by the current path (a generation at a time through RolloutBatch, in SIMD lanes)
// and by the previous one (--previous-implementation: one whole rollout per candidate), and the
// busiest tick by RolloutBatch one candidate at a time too, the current path with a second thread
// (game/core/planning_threads.h; real time), and whole runs of Bug0 (the baseline measured in the
// same process). Counters: per_eval is the time per DE candidate
// evaluation; x_paper is the paper's 2.1533 s per D-Bug0 run divided by ours.
#include <benchmark/benchmark.h>

#include <chrono>
#include <optional>
#include <sstream>
#include <string>

#include "game/core/planning_threads.h"
#include "game/core/previous_implementation.h"
#include "game/planners/dbug0.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";
constexpr double kPaperRunSeconds = 2.1533;  // method §5, Table II mean execution time

// The optimisation problem of the tick, in a seed-1 D-Bug0 run, whose robot has the most
// obstacles within 0.5 m while D-Bug0 optimises (ties: the earliest).
game::Dbug0Problem BusiestProblem(const game::Scenario& scenario) {
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, game::MakeBrain("dbug0", scenario.planner, 1)});
  game::Simulation simulation(scenario, std::move(robots));
  const engine::Entity robot = simulation.Robots().front();
  game::Dbug0Problem busiest;
  int busiestCount = -1;
  while (!simulation.Done()) {
    const game::BrainInput input = simulation.NextBrainInput(robot);
    game::Dbug0Problem problem;
    const game::Bug0Config bug0 = game::Bug0ConfigFrom(scenario.planner);
    game::BuildProblem(input, game::Dbug0SettingsFrom(scenario.planner), bug0.dMin,
                       bug0.obstacleDistance, problem);
    simulation.Tick();
    if (!simulation.Robot(robot).decision.optimised) continue;
    int count = 0;
    for (const engine::Pose2& obstacle : problem.forecast.Row(0)) {
      count += engine::Distance(obstacle.Position(), input.pose.Position()) < 0.5 ? 1 : 0;
    }
    if (count > busiestCount) {
      busiestCount = count;
      busiest = problem;
    }
  }
  return busiest;
}

void Dbug0OptimisationAtBusiestTick(benchmark::State& state, game::Dbug0Evaluation evaluation,
                                    bool spareThread) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  const game::Dbug0Problem problem = BusiestProblem(scenario);
  game::Random random(1);
  std::uint64_t evaluations = 0;
  std::optional<engine::SpareThread> spare;
  if (spareThread) spare.emplace();
  for (auto _ : state) {
    const auto result = game::OptimiseBug0(problem, game::Dbug0SettingsFrom(scenario.planner),
                                           random, evaluation, nullptr, spare ? &*spare : nullptr);
    benchmark::DoNotOptimize(result.best);
    evaluations += result.evaluations;
  }
  state.counters["per_eval"] = benchmark::Counter(
      static_cast<double>(evaluations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, vector, game::Dbug0Evaluation::Vector, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, vector_two_threads, game::Dbug0Evaluation::Vector,
                  true)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, scalar, game::Dbug0Evaluation::Scalar, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, reference, game::Dbug0Evaluation::Reference,
                  false)
    ->Unit(benchmark::kMicrosecond);

void PaperRun(benchmark::State& state, const char* planner, bool reference, int threads) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  game::UsePreviousImplementation(reference);
  game::SetPlanningThreads(threads);
  std::uint64_t optimisations = 0;
  std::uint64_t evaluations = 0;
  const auto de = game::Dbug0SettingsFrom(scenario.planner).de;
  const auto perOptimisation = static_cast<std::uint64_t>(de.populationSize) * (de.generations + 1);
  for (auto _ : state) {
    const game::RunResult result = game::RunScenario(scenario, planner, 1);
    benchmark::DoNotOptimize(result.metrics.pathLength);
    optimisations += result.metrics.optimisations;
    evaluations += result.metrics.optimisations * perOptimisation;
  }
  state.counters["optimisations"] =
      benchmark::Counter(static_cast<double>(optimisations), benchmark::Counter::kAvgIterations);
  if (evaluations > 0) {
    state.counters["per_eval"] =
        benchmark::Counter(static_cast<double>(evaluations),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["x_paper"] =
        benchmark::Counter(kPaperRunSeconds * state.iterations(), benchmark::Counter::kIsRate);
  }
  game::UsePreviousImplementation(false);
  game::SetPlanningThreads(1);
}
// A world of tiles: the paper's scene, its seven obstacles shifted by whole tiles of 5 m x
// 1.5 m, `tiles` of them in rows of ten around the robot's, so the obstacles stay at the paper's
// local density however many there are.
game::Scenario TiledPaper(int tiles) {
  std::ostringstream yaml;
  yaml << "name: tiled\ndt: 0.03\nduration: 15.0\n"
          "robot: {start: {x: 0.0, y: 0.0, theta: 0.0}, axle_length: 0.15, wheel_radius: 0.024,"
          " radius: 0.075}\n"
          "goal: {x: 4.0, y: 0.0, tolerance: 0.01}\nobstacles:\n";
  const char* motions[7][2] = {
      {"1.0", "0.1*sin(t/2)"},         {"2.0 + 0.2*cos(t/2)", "-0.2 + 0.2*sin(t/2)"},
      {"3.0", "0.1*cos(t/2)"},         {"1.0 + 0.5*cos(t/2)", "0.25"},
      {"3.0 + 0.5*sin(t/2)", "-0.25"}, {"2.0 + 2.0*sin(2*t)", "0.5"},
      {"2.0 + 2.0*cos(2*t)", "-0.5"}};
  for (int tile = 0; tile < tiles; ++tile) {
    // Tile 0 is the paper's; the others fill rows of ten, alternately above and below.
    const int row = (tile + 9) / 10, column = tile % 10 - 5 + (tile == 0 ? 5 : 0);
    const double dx = 5.0 * column, dy = 1.5 * (row % 2 ? (row + 1) / 2 : -(row / 2));
    for (const auto& [x, y] : motions) {
      yaml << "  - {shape: circle, radius: 0.075, motion: {x: \"" << x << " + " << dx << "\", y: \""
           << y << " + " << dy << "\"}}\n";
    }
  }
  return game::ParseScenario(yaml.str(), "tiled.yaml");
}

// A D-Bug0 run's mean cost per tick (sensing, optimisation, physics, contacts) in a world of 7,
// about 100 and about 1,000 obstacles (target: 1,000 at most 3x 7); building the run's world
// (its bodies, its copies of the scripts) is not a tick and is shown apart (set_up_ms).
void WorldTick(benchmark::State& state) {
  const game::Scenario scenario = TiledPaper(static_cast<int>(state.range(0)));
  std::uint64_t ticks = 0;
  double setUp = 0.0;  // s, building each run's world (not timed as ticks)
  std::optional<game::Simulation> simulation;
  for (auto _ : state) {
    state.PauseTiming();
    simulation.reset();
    const auto start = std::chrono::steady_clock::now();
    simulation.emplace(scenario, game::RobotsOf(scenario, "dbug0", 1));
    setUp += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.ResumeTiming();
    simulation->Run();
    ticks += simulation->Metrics(simulation->Robots().front()).ticks;
  }
  state.counters["obstacles"] = static_cast<double>(scenario.obstacles.size());
  state.counters["per_tick"] = benchmark::Counter(
      static_cast<double>(ticks), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["set_up_ms"] = 1e3 * setUp / static_cast<double>(state.iterations());
}
BENCHMARK(WorldTick)->Arg(1)->Arg(14)->Arg(142)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(PaperRun, dbug0, "dbug0", false, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperRun, dbug0_two_threads, "dbug0", false, 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(PaperRun, dbug0_reference, "dbug0", true, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperRun, bug0_plus, "bug0+", false, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
