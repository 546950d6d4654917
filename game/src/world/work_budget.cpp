// Work estimates of runs, from the planners' descriptors.
#include "game/world/work_budget.h"

#include <sstream>

#include "game/planners/planner.h"
#include "game/scenario/scenario.h"

namespace game {

namespace {

WorkEstimate EstimateOf(const Scenario& scenario, const std::string& planner) {
  const PlannerDescriptor& descriptor = PlannerOf(planner);
  return descriptor.work ? descriptor.work(scenario.planner, scenario.dt) : WorkEstimate{};
}

}  // namespace

// Every robot plans each tick against every obstacle and every other robot.
double EstimateRunWork(const Scenario& scenario, const std::string& planner) {
  const double ticks = static_cast<double>(scenario.TickLimit());
  const double bodies =
      static_cast<double>(scenario.obstacles.size() + scenario.otherRobots.size()) + 1.0;
  double steps = EstimateOf(scenario, planner).stepsPerTick;
  for (std::size_t k = 1; k <= scenario.otherRobots.size(); ++k) {
    steps += EstimateOf(scenario, PlannerOfRobot(scenario, k, planner)).stepsPerTick;
  }
  return ticks * steps * bodies;
}

std::optional<std::string> RunWorkProblem(const Scenario& scenario, const std::string& planner) {
  const double work = EstimateRunWork(scenario, planner);
  if (work <= kMaxRunWork) return std::nullopt;
  const WorkEstimate estimate = EstimateOf(scenario, planner);
  std::ostringstream problem;
  problem.precision(2);
  problem << (estimate.terms.empty() ? planner : estimate.terms) << " x "
          << scenario.obstacles.size() + scenario.otherRobots.size() + 1
          << (scenario.otherRobots.empty() ? "" : " (every robot planning)") << " bodies, on up to "
          << scenario.TickLimit() << " ticks, is up to " << work
          << " body-steps for one run, over the budget of " << kMaxRunWork << "; "
          << (estimate.advice.empty() ? "shorten the run" : estimate.advice)
          << ", or pass --no-work-budget";
  return problem.str();
}

}  // namespace game
