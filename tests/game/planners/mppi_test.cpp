// MPPI: the weights worked out by hand, reaching a goal in the open and around an obstacle, and
// its seed deciding its runs.
#include "game/planners/mppi.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "brain_canvas.h"
#include "game/core/previous_implementation.h"
#include "game/core/random.h"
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

namespace {

// The region by hand: 30 ticks of 0.1 s at the robot's 0.8 m/s (above the sampling bound's
// 0.5 m/s, so limits slow it no faster than that) is 2.4 m; with the robot's 0.075 m and a
// circle's 0.2 m, 2.675 m. And the bound holds: sequences sampled as MPPI samples them (v
// clipped to [0, v_max], omega to +-omega_max), applied through the robot's limits from random
// twists, never take the robot farther from its start than the region's travel.
TEST(Mppi, ItForecastsOnlyWhatASampleCanComeNearOf) {
  game::MppiSettings settings;
  game::BrainInput input;
  input.dt = 0.1;
  input.robotRadius = 0.075;
  input.velocity = {0.8, 0.0};
  const game::ForecastRegion region = game::MppiForecastRegion(input, settings);
  EXPECT_NEAR(region.within(engine::CircleShape{0.2}), 2.675, 1e-6);
  EXPECT_GE(region.within(engine::CircleShape{0.2}), 2.675);

  game::Random random(8);
  for (int problem = 0; problem < 200; ++problem) {
    game::BrainInput in;
    in.dt = random.Uniform(0.01, 0.3);
    in.robotRadius = 0.1;
    in.pose = {random.Uniform(-2, 2), random.Uniform(-2, 2), random.Uniform(-3, 3)};
    in.velocity = {random.Uniform(-1, 2), random.Uniform(-3, 3)};
    if (problem % 2) {
      in.limits = {random.Uniform(0.2, 1.5), random.Uniform(1, 4), random.Uniform(0.5, 5),
                   random.Uniform(2, 20), problem % 4 == 1 ? INFINITY : random.Uniform(5, 30)};
    }
    game::MppiSettings s;
    s.horizon = 1 + static_cast<int>(random.Below(40));
    const game::ForecastRegion where = game::MppiForecastRegion(in, s);
    const double travel = where.within(engine::CircleShape{0.0}) - in.robotRadius;
    const game::RobotLimits bounds = in.limits.Or(s.fallback);
    for (int sample = 0; sample < 20; ++sample) {
      engine::Pose2 pose = in.pose;
      game::Twist applied = in.velocity;
      for (int t = 0; t < s.horizon; ++t) {
        const game::Twist sampled{
            std::clamp(random.Uniform(-1, 3), 0.0, bounds.vMax),
            std::clamp(random.Uniform(-5, 5), -bounds.omegaMax, bounds.omegaMax)};
        applied = game::Limited(sampled, applied, in.limits, in.drive, in.dt);
        pose = game::IntegrateEuler(pose, applied, in.dt);
        const double spare = travel - engine::Distance(pose.Position(), in.pose.Position());
        ASSERT_GE(spare, 0.0) << "problem " << problem << " step " << t;
      }
    }
  }
}

}  // namespace

namespace {

// A map's core distances taken only below the disc's reach (all a contact test needs) give the
// run that exact ones give (the previous implementation), to the bit: the office's walls,
// desks and people, for 4 s.
TEST(Mppi, CoreDistancesBelowTheReachAloneRunAsExactOnes) {
  game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/office.yaml");
  scenario.duration = 4.0;
  const auto needed = game::RunScenario(scenario, "mppi", 3).metrics;
  game::UsePreviousImplementation(true);
  const auto exact = game::RunScenario(scenario, "mppi", 3).metrics;
  game::UsePreviousImplementation(false);
  EXPECT_EQ(needed.pathLength, exact.pathLength);
  EXPECT_EQ(needed.minClearance, exact.minClearance);
  EXPECT_EQ(needed.ticks, exact.ticks);
  EXPECT_GT(needed.pathLength, 0.5);  // it went somewhere
}

}  // namespace
