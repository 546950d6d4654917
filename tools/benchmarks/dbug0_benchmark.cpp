// D-Bug0's cost on the paper scenario: one optimisation at its busiest tick and whole runs of
// D-Bug0, each by the current path (a generation at a time through RolloutBatch, in SIMD lanes)
// and by the previous one (--reference-paths: one whole rollout per candidate), and the busiest
// tick by RolloutBatch one candidate at a time too, and whole runs of Bug0 (the
// baseline measured in the same process). Counters: per_eval is the time per DE candidate
// evaluation; x_paper is the paper's 2.1533 s per D-Bug0 run divided by ours.
#include <benchmark/benchmark.h>

#include <string>

#include "game/dbug0.h"
#include "game/reference_paths.h"
#include "game/scenario.h"
#include "game/simulation.h"

namespace {

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";
constexpr double kPaperRunSeconds = 2.1533;  // spec 5, Table II mean execution time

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

void Dbug0OptimisationAtBusiestTick(benchmark::State& state, game::Dbug0Evaluation evaluation) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  const game::Dbug0Problem problem = BusiestProblem(scenario);
  game::Random random(1);
  std::uint64_t evaluations = 0;
  for (auto _ : state) {
    const auto result =
        game::OptimiseBug0(problem, game::Dbug0SettingsFrom(scenario.planner), random, evaluation);
    benchmark::DoNotOptimize(result.best);
    evaluations += result.evaluations;
  }
  state.counters["per_eval"] = benchmark::Counter(
      static_cast<double>(evaluations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, vector, game::Dbug0Evaluation::Vector)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, scalar, game::Dbug0Evaluation::Scalar)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Dbug0OptimisationAtBusiestTick, reference, game::Dbug0Evaluation::Reference)
    ->Unit(benchmark::kMicrosecond);

void PaperRun(benchmark::State& state, const char* planner, bool reference) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  game::UseReferencePaths(reference);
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
  game::UseReferencePaths(false);
}
BENCHMARK_CAPTURE(PaperRun, dbug0, "dbug0", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperRun, dbug0_reference, "dbug0", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperRun, bug0_plus, "bug0+", false)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
