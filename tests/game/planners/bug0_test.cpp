// The Bug0 control law (method §2) on hand-computed cases for both branches.
#include "game/planners/bug0.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDMin = 0.2;

TEST(Bug0, FarFromObstaclesItHeadsForTheGoalWithGainHalfTheDistance) {
  // Goal 4 m ahead, 3 m up: d_g = 5, theta_ref = atan2(3, 4), heading 0.
  const game::Bug0Params params{+1, 0.5, 5.0};
  const auto command = game::Bug0Law({0.0, 0.0, 0.0}, {4.0, 3.0}, {1.0, 0.0}, params, kDMin);
  const double error = std::atan2(3.0, 4.0);
  EXPECT_EQ(command.mode, game::Bug0Mode::Goal);
  EXPECT_DOUBLE_EQ(command.twist.v, 2.5 * std::cos(error));  // 2.5 * 0.8
  EXPECT_DOUBLE_EQ(command.twist.v, 2.0);
  EXPECT_DOUBLE_EQ(command.twist.omega, 5.0 * error);
}

TEST(Bug0, NoObstacleSensedMeansGoToGoal) {
  const auto command = game::Bug0Law({1.0, 1.0, kPi / 2}, {1.0, 3.0}, {}, {-1, 0.1, 2.0}, kDMin);
  EXPECT_EQ(command.mode, game::Bug0Mode::Goal);
  EXPECT_DOUBLE_EQ(command.twist.v, 1.0);
  EXPECT_EQ(command.twist.omega, 0.0);
}

TEST(Bug0, AtDMinExactlyItAvoids) {
  // Algorithm 1 goes to goal only while d_obs > d_min.
  const auto command =
      game::Bug0Law({0.0, 0.0, 0.0}, {4.0, 0.0}, {kDMin, 0.0}, {+1, 0.5, 5.0}, kDMin);
  EXPECT_EQ(command.mode, game::Bug0Mode::Avoid);
}

TEST(Bug0, NearAnObstacleItTurnsToTheSideGivenByS) {
  // Obstacle straight ahead (bearing 0), heading 0: s = +1 steers to +pi/2, s = -1 to -pi/2.
  const game::Perception ahead{0.15, 0.0};
  const auto left = game::Bug0Law({0.0, 0.0, 0.0}, {4.0, 0.0}, ahead, {+1, 0.5, 5.0}, kDMin);
  EXPECT_EQ(left.mode, game::Bug0Mode::Avoid);
  EXPECT_NEAR(left.twist.v, 0.0, 1e-16);  // 0.5 * |cos(pi/2)|
  EXPECT_DOUBLE_EQ(left.twist.omega, 5.0 * kPi / 2);
  const auto right = game::Bug0Law({0.0, 0.0, 0.0}, {4.0, 0.0}, ahead, {-1, 0.5, 5.0}, kDMin);
  EXPECT_DOUBLE_EQ(right.twist.omega, -5.0 * kPi / 2);

  // Obstacle at bearing pi/3, heading pi/12, s = +1: e = pi/3 + pi/2 - pi/12 = 3 pi / 4.
  const auto turned =
      game::Bug0Law({0.0, 0.0, kPi / 12}, {4.0, 0.0}, {0.1, kPi / 3}, {+1, 0.8, 2.0}, kDMin);
  EXPECT_DOUBLE_EQ(turned.twist.v, 0.8 * std::abs(std::cos(3 * kPi / 4)));
  EXPECT_DOUBLE_EQ(turned.twist.omega, 2.0 * 3 * kPi / 4);
}

TEST(Bug0, HeadingErrorIsWrappedBeforeUse) {
  // Obstacle behind-left at bearing 3 pi / 4 with s = +1: theta_ref = 5 pi / 4; heading
  // -pi / 2 gives a raw error of 7 pi / 4, which wraps to -pi / 4.
  const auto avoid =
      game::Bug0Law({0.0, 0.0, -kPi / 2}, {4.0, 0.0}, {0.1, 3 * kPi / 4}, {+1, 1.0, 4.0}, kDMin);
  EXPECT_DOUBLE_EQ(avoid.twist.omega, 4.0 * (-kPi / 4));
  EXPECT_DOUBLE_EQ(avoid.twist.v, std::cos(kPi / 4));

  // Goal branch: goal behind at bearing pi - 0.1, heading -pi + 0.1: raw error 2 pi - 0.2
  // wraps to -0.2 (turn the short way).
  const double bearing = kPi - 0.1;
  const auto goal =
      game::Bug0Law({0.0, 0.0, -kPi + 0.1}, {2.0 * std::cos(bearing), 2.0 * std::sin(bearing)}, {},
                    {+1, 0.5, 5.0}, kDMin);
  EXPECT_NEAR(goal.twist.omega, 5.0 * -0.2, 1e-12);
  EXPECT_NEAR(goal.twist.v, 1.0 * std::cos(0.2), 1e-12);
}

}  // namespace
