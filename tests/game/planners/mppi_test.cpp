// MPPI: the weights worked out by hand, reaching a goal in the open and around an obstacle, and
// its seed deciding its runs.
#include "game/planners/mppi.h"

#include <gtest/gtest.h>

#include <cmath>

#include "brain_canvas.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

TEST(Mppi, WeightsAreTheSoftMinOfTheCosts) {
  const double costs[] = {3.0, 1.0, 2.0};
  const auto weights = game::MppiWeights(costs, 1.0);
  const double sum = 1.0 + std::exp(-1.0) + std::exp(-2.0);
  EXPECT_NEAR(weights[1], 1.0 / sum, 1e-15);
  EXPECT_NEAR(weights[2], std::exp(-1.0) / sum, 1e-15);
  EXPECT_NEAR(weights[0], std::exp(-2.0) / sum, 1e-15);
  // A cold temperature puts all the weight on the best; costs far above it do not underflow it.
  const double far[] = {1e6, 1e6 + 1};
  EXPECT_EQ(game::MppiWeights(far, 1e-3)[0], 1.0);
}

game::Scenario Scene(const std::string& obstacles) {
  return game::ParseScenario(
      "name: m\nduration: 15\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 2, y: 0}\nobstacles: " +
          obstacles + "\nplanner: {mppi: {samples: 300}}\n",
      "m.yaml");
}

TEST(Mppi, ReachesTheGoalInAnEmptyScene) {
  const auto result = game::RunScenario(Scene("[]"), "mppi", 1);
  EXPECT_TRUE(result.metrics.reached);
  EXPECT_LT(*result.metrics.arrivalTime, 8.0);  // 2 m at up to 0.5 m/s
}

TEST(Mppi, GoesAroundAStaticObstacleOnTheStraightLine) {
  const auto result = game::RunScenario(
      Scene("[{shape: circle, radius: 0.1, motion: {x: \"1\", y: \"0\"}}]"), "mppi", 1);
  EXPECT_TRUE(result.metrics.reached);
  EXPECT_EQ(result.metrics.collisionTicks, 0u);
  EXPECT_GT(result.metrics.pathLength, 2.0);  // it left the straight line
}

TEST(Mppi, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  const game::Scenario scenario =
      Scene("[{shape: circle, radius: 0.1, motion: {x: \"1\", y: \"0\"}}]");
  const auto first = game::RunScenario(scenario, "mppi", 7).metrics;
  const auto again = game::RunScenario(scenario, "mppi", 7).metrics;
  const auto other = game::RunScenario(scenario, "mppi", 8).metrics;
  EXPECT_EQ(first.pathLength, again.pathLength);
  EXPECT_EQ(first.minClearance, again.minClearance);
  EXPECT_EQ(first.ticks, again.ticks);
  EXPECT_NE(first.pathLength, other.pathLength);
}

}  // namespace

namespace {

// What the editor shows of MPPI: a hundred of the sampled rollouts shaded by weight, and the
// plan bold.
TEST(Mppi, ItDrawsSampledRolloutsAndThePlan) {
  const game::Scenario scenario =
      Scene("[{shape: circle, radius: 0.1, motion: {x: \"1\", y: \"0\"}}]");
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, game::MakeBrain("mppi", scenario.planner, 1)});
  game::Simulation simulation(scenario, std::move(robots));
  const engine::Entity robot = simulation.Robots().front();
  simulation.BrainOf(robot).SetTracing(true);
  simulation.Tick();
  game_test::CountingCanvas canvas;
  simulation.BrainOf(robot).Draw(canvas, simulation.Robot(robot).pose);
  EXPECT_EQ(canvas.paths.size(), 100u + 1);
  EXPECT_EQ(canvas.Bold(), 1);
  EXPECT_EQ(canvas.paths.front().points, 31u);  // the start and 30 ticks
  // Shaded by weight: not all alike.
  int distinct = 0;
  for (const auto& stroke : canvas.paths) distinct += stroke.colour.a != canvas.paths[0].colour.a;
  EXPECT_GT(distinct, 0);
}

}  // namespace
