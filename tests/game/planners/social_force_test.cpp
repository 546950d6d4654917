// The `social-force` planner (CrowdNav++'s social_force.py) on states worked out by hand with
// config.py's A = 2, B = 1, KI = 1 and v_pref = 1 at its 0.25 s step.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "game/planners/orca.h"
#include "game/planners/planner.h"
#include "planners/given_obstacles.h"

namespace {

using Given = game_test::GivenObstacles;

game::BrainInput Holonomic(engine::Vec2 at, engine::Vec2 velocity, engine::Vec2 goal,
                           const Given& obstacles) {
  game::BrainInput input;
  input.dt = 0.25;
  input.model = game::RobotModel::Holonomic;
  input.pose = {at.x, at.y, std::numbers::pi / 2};
  input.velocity = {0.0, 0.0, velocity.x, velocity.y};
  input.goal = goal;
  input.robotRadius = 0.3;
  input.obstacles = &obstacles;
  return input;
}

game::Twist Decide(const game::BrainInput& input) {
  return game::MakeBrain("social-force", game::PlannerSettings(), 1)->Decide(input).twist;
}

TEST(SocialForce, AtRestWithNothingAboutItTakesAQuarterOfThePullInOneStep) {
  // desired (1, 0); KI (desired - 0) = (1, 0); times dt: (0.25, 0).
  Given none;
  none.shapes.push_back(engine::MakeBox(1.0, 1.0));  // not a disc: no push
  none.poses.push_back({1.0, 1.0, 0.0});
  none.velocities.push_back({});
  const game::Twist twist = Decide(Holonomic({0, 0}, {0, 0}, {3, 0}, none));
  EXPECT_EQ(twist.vx, 0.25);
  EXPECT_EQ(twist.vy, 0.0);
}

TEST(SocialForce, ADiscBesideThePathPushesItAwayByItsExponential) {
  // The goal straight up, a disc of 0.3 m at (1, 0): pull (0, 1), push 2 e^((0.6 - 1) / 1) along
  // (-1, 0) = (-1.3406, 0); their sum times 0.25 is (-0.33516, 0.25), under v_pref in norm.
  Given one;
  one.shapes.push_back(engine::CircleShape{0.3});
  one.poses.push_back({1.0, 0.0, 0.0});
  one.velocities.push_back({0.5, 0.0});  // its velocity plays no part
  const game::Twist twist = Decide(Holonomic({0, 0}, {0, 0}, {0, 3}, one));
  EXPECT_DOUBLE_EQ(twist.vx, -0.25 * 2.0 * std::exp(-0.4));
  EXPECT_DOUBLE_EQ(twist.vy, 0.25);
}

TEST(SocialForce, AVelocityPastThePreferredSpeedIsCutToItInNorm) {
  // Moving (1, 0) toward the goal with a disc 0.7 m behind: pull 0, push 2 e^(-0.1) = 1.8097
  // along +x; (1 + 0.25 x 1.8097, 0) is cut to (1, 0).
  Given behind;
  behind.shapes.push_back(engine::CircleShape{0.3});
  behind.poses.push_back({-0.7, 0.0, 0.0});
  behind.velocities.push_back({});
  game::Twist twist = Decide(Holonomic({0, 0}, {1, 0}, {5, 0}, behind));
  EXPECT_DOUBLE_EQ(twist.vx, 1.0);
  EXPECT_EQ(twist.vy, 0.0);
  // Moving (0, 1) instead: change = KI ((1, 0) - (0, 1)) + (1.8097, 0) = (2.8097, -1), so
  // v = (0, 1) + 0.25 change = (0.70242, 0.75), of norm 1.0275: cut to 1.
  twist = Decide(Holonomic({0, 0}, {0, 1}, {5, 0}, behind));
  const double x = 0.25 * (1.0 + 2.0 * std::exp(-0.1)), y = 1.0 - 0.25;
  const double norm = std::hypot(x, y);
  ASSERT_GT(norm, 1.0);
  EXPECT_DOUBLE_EQ(twist.vx, x / norm);
  EXPECT_DOUBLE_EQ(twist.vy, y / norm);
}

TEST(SocialForce, ARobotThatTurnsTracksTheRulesOwnVelocityNotItsHeadings) {
  // Heading +y at 0.4 m/s, the goal along +x. The rule relaxes from its own last velocity, not
  // from the measured one along the heading: from rest, change = KI ((1, 0) - 0), chosen
  // 0.25 (1, 0) = (0.25, 0); next tick change = (1, 0) - (0.25, 0), chosen (0.4375, 0). From the
  // measured (0, 0.4) it would have been (0.25, 0.3), pulled back to the heading.
  Given none;
  game::BrainInput input = Holonomic({0, 0}, {0, 0}, {3, 0}, none);
  input.model = game::RobotModel::DifferentialDrive;
  input.velocity = {0.4, 0.0};
  const std::unique_ptr<game::Brain> brain =
      game::MakeBrain("social-force", game::PlannerSettings(), 1);
  EXPECT_EQ(brain->Decide(input).twist, game::TrackVelocity(input.pose, {0.25, 0.0}, 4.0, 3.0));
  EXPECT_EQ(brain->Decide(input).twist, game::TrackVelocity(input.pose, {0.4375, 0.0}, 4.0, 3.0));
  // A holonomic robot's velocity is the action it took (CrowdNav++'s agent.py): measured.
  input.model = game::RobotModel::Holonomic;
  input.velocity = {0.0, 0.0, 0.0, 0.4};
  const game::Twist holonomic = brain->Decide(input).twist;
  EXPECT_DOUBLE_EQ(holonomic.vx, 0.25);
  EXPECT_DOUBLE_EQ(holonomic.vy, 0.3);
}

}  // namespace
