// One planning tick of each baseline (DWA, ORCA, MPPI) at the paper scenario's busiest tick:
// the tick of a seed-1 D-Bug0 run whose robot has the most obstacles within 0.5 m while it
// optimises (the same tick as dbug0_benchmark's). per_step is the time per simulated step of
// one sample: an arc step for DWA, a rollout step for MPPI; ORCA has no samples. Then a whole
// run of DWA and of MPPI on the corridor map (scenarios/corridor.yaml, seed 1), by the current
// path (a map's distances searched only below what the planner needs) and by the previous one
// (every distance exact: game::UsePreviousImplementation), the same runs to the bit.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "game/core/previous_implementation.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

// The paper scenario stepped to its busiest tick, kept alive so the brain input's view of the
// obstacles stays valid.
struct BusiestTick {
  game::Scenario scenario = game::LoadScenario(kPaper);
  std::unique_ptr<game::Simulation> simulation;
  engine::Entity robot;
  game::BrainInput input;

  BusiestTick() {
    std::uint64_t busiest = 0;
    int most = -1;
    {
      std::vector<game::RobotSetup> robots;
      robots.push_back(
          {scenario.robot, scenario.goal, game::MakeBrain("dbug0", scenario.planner, 1)});
      game::Simulation probe(scenario, std::move(robots));
      const engine::Entity at = probe.Robots().front();
      while (!probe.Done()) {
        const game::BrainInput next = probe.NextBrainInput(at);
        const auto obstacles = probe.ObstaclePositions();
        probe.Tick();
        if (!probe.Robot(at).decision.optimised) continue;
        int count = 0;
        for (const engine::Vec2 obstacle : obstacles) {
          count += engine::Distance(obstacle, next.pose.Position()) < 0.5 ? 1 : 0;
        }
        if (count > most) {
          most = count;
          busiest = next.tick;
        }
      }
    }
    std::vector<game::RobotSetup> robots;
    robots.push_back(
        {scenario.robot, scenario.goal, game::MakeBrain("dbug0", scenario.planner, 1)});
    simulation = std::make_unique<game::Simulation>(scenario, std::move(robots));
    robot = simulation->Robots().front();
    while (simulation->TickCount() < busiest) simulation->Tick();
    input = simulation->NextBrainInput(robot);
  }
};

void PlanningTick(benchmark::State& state, const char* planner, const char* samplesKey,
                  const char* stepsKey) {
  const BusiestTick tick;
  auto brain = game::MakeBrain(planner, tick.scenario.planner, 1);
  for (auto _ : state) {
    const game::BrainDecision decision = brain->Decide(tick.input);
    benchmark::DoNotOptimize(decision.twist);
  }
  if (samplesKey != nullptr) {
    const game::PlannerSettings& s = tick.scenario.planner;
    double steps = 0.0;
    if (std::string(planner) == "dwa") {
      steps = static_cast<double>(s.Integer(samplesKey) * s.Integer("planner.dwa.omega_samples")) *
              std::ceil(s.Real(stepsKey) / tick.scenario.dt);
    } else {
      steps = static_cast<double>(s.Integer(samplesKey) * s.Integer(stepsKey));
    }
    state.counters["per_step"] =
        benchmark::Counter(steps * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  }
}
BENCHMARK_CAPTURE(PlanningTick, dwa, "dwa", "planner.dwa.v_samples", "planner.dwa.sim_time")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(PlanningTick, orca, "orca", nullptr, nullptr)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(PlanningTick, mppi, "mppi", "planner.mppi.samples", "planner.mppi.horizon")
    ->Unit(benchmark::kMicrosecond);

void MapRun(benchmark::State& state, const char* planner, bool previous) {
  const game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/corridor.yaml");
  game::UsePreviousImplementation(previous);
  std::size_t ticks = 0;
  for (auto _ : state) ticks = game::RunScenario(scenario, planner, 1).metrics.ticks;
  game::UsePreviousImplementation(false);
  state.counters["ticks"] = static_cast<double>(ticks);
}
BENCHMARK_CAPTURE(MapRun, dwa, "dwa", false)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(MapRun, dwa_previous, "dwa", true)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(MapRun, mppi, "mppi", false)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(MapRun, mppi_previous, "mppi", true)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
