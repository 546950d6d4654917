// Differential drive kinematics (method §1): straight lines, rotation in place, wheel speeds.
#include "game/robot/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr game::DriveGeometry kPaperRobot{0.024, 0.15};

TEST(Kinematics, EqualWheelSpeedsDriveAStraightLine) {
  const game::Twist twist = game::TwistFromWheels({10.0, 10.0}, kPaperRobot);
  EXPECT_DOUBLE_EQ(twist.v, 0.24);  // r * w
  EXPECT_EQ(twist.omega, 0.0);
  EXPECT_TRUE(std::isinf(game::TurningRadius({10.0, 10.0}, kPaperRobot)));

  const double heading = std::numbers::pi / 6;
  engine::Pose2 pose{1.0, 2.0, heading};
  for (int i = 0; i < 100; ++i) pose = game::IntegrateEuler(pose, twist, 0.03);
  EXPECT_NEAR(pose.x, 1.0 + 0.24 * 3.0 * std::cos(heading), 1e-12);
  EXPECT_NEAR(pose.y, 2.0 + 0.24 * 3.0 * std::sin(heading), 1e-12);
  EXPECT_EQ(pose.theta, heading);
}

TEST(Kinematics, OppositeWheelSpeedsRotateInPlace) {
  const game::Twist twist = game::TwistFromWheels({-5.0, 5.0}, kPaperRobot);
  EXPECT_EQ(twist.v, 0.0);
  EXPECT_DOUBLE_EQ(twist.omega, 2 * 0.024 * 5.0 / 0.15);  // (v_r - v_l) / L
  EXPECT_EQ(game::TurningRadius({-5.0, 5.0}, kPaperRobot), 0.0);

  engine::Pose2 pose{0.5, -0.5, 0.0};
  const double dt = 0.03;
  for (int i = 0; i < 10; ++i) pose = game::IntegrateEuler(pose, twist, dt);
  EXPECT_EQ(pose.x, 0.5);
  EXPECT_EQ(pose.y, -0.5);
  EXPECT_NEAR(pose.theta, 10 * twist.omega * dt, 1e-12);
}

TEST(Kinematics, HeadingStaysWrappedToMinusPiPi) {
  engine::Pose2 pose{0.0, 0.0, 3.0};
  pose = game::IntegrateEuler(pose, {0.0, 10.0}, 0.03);  // 3.3 rad -> 3.3 - 2 pi
  EXPECT_NEAR(pose.theta, 3.3 - 2 * std::numbers::pi, 1e-12);
  EXPECT_EQ(engine::WrapAngle(-std::numbers::pi), std::numbers::pi);
  EXPECT_EQ(engine::WrapAngle(std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(engine::WrapAngle(7 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
}

TEST(Kinematics, EulerUsesTheHeadingAtTheStartOfTheStep) {
  const engine::Pose2 pose =
      game::IntegrateEuler({0.0, 0.0, 0.0}, {1.0, std::numbers::pi / 2}, 1.0);
  EXPECT_EQ(pose.x, 1.0);
  EXPECT_EQ(pose.y, 0.0);
  EXPECT_DOUBLE_EQ(pose.theta, std::numbers::pi / 2);
}

TEST(Kinematics, WheelSpeedsAndTwistConvertBothWays) {
  const game::Twist twist{0.3, -1.7};
  const game::WheelSpeeds wheels = game::WheelsFromTwist(twist, kPaperRobot);
  // Hand computed: v_l = 0.3 + 1.7 * 0.075, v_r = 0.3 - 1.7 * 0.075, divided by r.
  EXPECT_DOUBLE_EQ(wheels.left, (0.3 + 0.1275) / 0.024);
  EXPECT_DOUBLE_EQ(wheels.right, (0.3 - 0.1275) / 0.024);
  const game::Twist back = game::TwistFromWheels(wheels, kPaperRobot);
  EXPECT_DOUBLE_EQ(back.v, twist.v);
  EXPECT_DOUBLE_EQ(back.omega, twist.omega);
  // R = v / omega for a differential drive (eq. 5 rewritten).
  EXPECT_DOUBLE_EQ(game::TurningRadius(wheels, kPaperRobot), twist.v / twist.omega);
}

}  // namespace
