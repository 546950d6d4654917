// A whole run: a scenario's robots with their brains, ticked until the run is done.
#include <chrono>

#include "engine/input_error.h"
#include "game/planners/planner.h"
#include "game/world/navigation.h"
#include "game/world/simulation.h"

namespace game {

void CheckSettings(const Scenario& scenario) {
  if (const auto problem = OracleProblem(scenario, scenario.planner)) {
    throw engine::InputError(scenario.path, 0, 0, problem->message);
  }
  if (const auto problem = NavigationProblem(scenario)) {
    throw engine::InputError(scenario.path, 0, 0, *problem);
  }
}

std::vector<RobotSetup> RobotsOf(const Scenario& scenario, const std::string& planner,
                                 std::uint64_t seed, std::size_t checkFrom) {
  CheckPlannerDrives(scenario, planner, checkFrom);
  std::vector<RobotSetup> robots;
  robots.push_back(
      {scenario.robot, scenario.goal, MakeBrain(planner, scenario.planner, seed), seed});
  for (std::size_t k = 1; k <= scenario.otherRobots.size(); ++k) {
    const OtherRobot& other = scenario.otherRobots[k - 1];
    const std::uint64_t robotSeed = SeedOfRobot(seed, k);
    robots.push_back({other.robot, other.goal,
                      MakeBrain(PlannerOfRobot(scenario, k, planner), scenario.planner, robotSeed),
                      robotSeed});
  }
  return robots;
}

RunResult RunScenario(const Scenario& scenario, const std::string& planner, std::uint64_t seed,
                      const StateObserver& observe) {
  const auto start = std::chrono::steady_clock::now();
  RunResult result = RunRobots(scenario, RobotsOf(scenario, planner, seed), observe);
  // The robots' set-up (building their brains) counts as planning.
  result.execTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

RunResult RunRobots(const Scenario& scenario, std::vector<RobotSetup> robots,
                    const StateObserver& observe) {
  const auto start = std::chrono::steady_clock::now();
  Simulation simulation(scenario, std::move(robots));
  const engine::Entity robot = simulation.Robots().front();
  if (observe) observe(simulation, robot);
  while (!simulation.Done()) {
    simulation.Tick();
    if (observe) observe(simulation, robot);
  }
  RunResult result;
  result.metrics = simulation.Metrics(simulation.Robots().front());
  for (std::size_t k = 1; k < simulation.Robots().size(); ++k) {
    result.others.push_back(simulation.Metrics(simulation.Robots()[k]));
  }
  if (const Navigator* navigator = simulation.NavigatorOf(robot)) {
    if (result.metrics.noPath) result.noPath = navigator->Problem();
    result.planningTimes = navigator->PlanningTimes();
    result.plans = navigator->History();
  }
  result.execTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace game
