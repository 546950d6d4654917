// Differential drive kinematics (spec 1).
#include "game/kinematics.h"

#include <cmath>
#include <limits>

namespace game {

Twist TwistFromWheels(const WheelSpeeds& wheels, const DriveGeometry& geometry) {
  const double vLeft = geometry.wheelRadius * wheels.left;    // spec 1, eq. 2
  const double vRight = geometry.wheelRadius * wheels.right;  // spec 1, eq. 2
  return {(vRight + vLeft) / 2.0,                             // spec 1, eq. 3
          (vRight - vLeft) / geometry.axleLength};            // spec 1, eq. 4
}

WheelSpeeds WheelsFromTwist(const Twist& twist, const DriveGeometry& geometry) {
  const double halfTrack = geometry.axleLength / 2.0;
  return {(twist.v - twist.omega * halfTrack) / geometry.wheelRadius,
          (twist.v + twist.omega * halfTrack) / geometry.wheelRadius};
}

double TurningRadius(const WheelSpeeds& wheels, const DriveGeometry& geometry) {
  const double vLeft = geometry.wheelRadius * wheels.left;
  const double vRight = geometry.wheelRadius * wheels.right;
  if (vRight == vLeft) return std::numeric_limits<double>::infinity();
  return (geometry.axleLength / 2.0) * (vLeft + vRight) / (vRight - vLeft);  // spec 1, eq. 5
}

engine::Pose2 IntegrateEuler(const engine::Pose2& pose, const Twist& twist, double dt) {
  // spec 1, eq. 1 / 8, explicit Euler
  return {pose.x + twist.v * std::cos(pose.theta) * dt,
          pose.y + twist.v * std::sin(pose.theta) * dt,
          engine::WrapAngle(pose.theta + twist.omega * dt)};
}

}  // namespace game
