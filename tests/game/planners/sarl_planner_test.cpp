// The `sarl` planner: it hands SARL what CrowdNav's robot would see (the discs about it with
// their observed velocities) and tracks the velocity SARL chooses, worked out here by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "game/planners/orca.h"
#include "game/planners/planner.h"
#include "game/planners/sarl_network.h"
#include "game/scenario/scenario.h"
#include "planners/given_obstacles.h"

namespace {

using Given = game_test::GivenObstacles;

game::BrainInput At(const engine::Pose2& pose, double v, const Given& obstacles) {
  game::BrainInput input;
  input.dt = 0.25;
  input.pose = pose;
  input.velocity = {v, 0.0};
  input.goal = {0.0, 4.0};
  input.robotRadius = 0.3;
  input.obstacles = &obstacles;
  return input;
}

std::unique_ptr<game::Brain> Sarl() { return game::MakeBrain("sarl", game::PlannerSettings(), 1); }

TEST(SarlPlanner, WithNoDiscInSightItHeadsForTheGoalAtItsPreferredSpeed) {
  Given none;
  none.shapes.push_back(engine::MakeBox(1.0, 1.0));  // a box is not a human: SARL is blind to it
  none.poses.push_back({2.0, 2.0, 0.0});
  none.velocities.push_back({});
  // From (0, 0) facing +x the goal (0, 4) is a quarter turn left: turn in place, v = 0,
  // omega = clamp(4 x pi/2, 3) = 3 rad/s.
  const game::BrainDecision decision = Sarl()->Decide(At({0.0, 0.0, 0.0}, 0.0, none));
  EXPECT_EQ(decision.values.values[0].AsF64(), 0.0);
  EXPECT_EQ(decision.values.values[1].AsF64(), 1.0);
  EXPECT_EQ(decision.values.values[2].AsI64(), -1);
  EXPECT_NEAR(decision.twist.v, 0.0, 1e-15);
  EXPECT_EQ(decision.twist.omega, 3.0);
}

TEST(SarlPlanner, ItTracksTheVelocitySarlChoosesAmongTheDiscs) {
  Given crowd;
  crowd.shapes = {engine::CircleShape{0.3}, engine::CircleShape{0.25}, engine::MakeBox(0.5, 0.5)};
  crowd.poses = {{0.4, 1.2, 0.0}, {-1.0, 2.5, 0.0}, {-0.5, 0.5, 0.0}};
  crowd.velocities = {{-0.5, 0.0}, {0.3, -0.4}, {}};
  const engine::Pose2 pose{0.0, 0.0, std::numbers::pi / 3};
  const game::BrainDecision decision = Sarl()->Decide(At(pose, 0.6, crowd));
  // SARL's own input: the robot moving 0.6 m/s along its heading, the two discs only.
  const game::sarl::RobotState robot{
      0.0, 0.0,       0.6 * std::cos(pose.theta), 0.6 * std::sin(pose.theta), 0.3, 0.0, 4.0,
      1.0, pose.theta};
  const std::vector<game::sarl::HumanState> humans{{0.4, 1.2, -0.5, 0.0, 0.3},
                                                   {-1.0, 2.5, 0.3, -0.4, 0.25}};
  const game::sarl::Decision expected = game::sarl::Decide(robot, humans, 0.25);
  const auto chosen = game::sarl::HolonomicActions(1.0)[expected.action];
  EXPECT_EQ(decision.values.values[2].AsI64(), static_cast<std::int64_t>(expected.action));
  EXPECT_EQ(decision.values.values[0].AsF64(), chosen.vx);
  EXPECT_EQ(decision.values.values[1].AsF64(), chosen.vy);
  EXPECT_EQ(decision.values.values[3].AsF64(), expected.values[expected.action]);
  EXPECT_EQ(decision.twist, game::TrackVelocity(pose, {chosen.vx, chosen.vy}, 4.0, 3.0));
}

}  // namespace
