// Differential drive kinematics (spec 1, eqs. 1-5 and 8).
#pragma once

#include "engine/math.h"

namespace game {

/// The robot's drive geometry; defaults are the paper's robot (spec 1).
struct DriveGeometry {
  double wheelRadius = 0.024;  ///< r, m
  double axleLength = 0.15;    ///< L, wheel separation, m
};

/// Body-frame velocity command: v forward (m/s), omega counter-clockwise (rad/s).
struct Twist {
  double v = 0.0;
  double omega = 0.0;
  friend constexpr bool operator==(const Twist&, const Twist&) = default;
};

/// Wheel angular speeds (rad/s), positive driving the robot forward.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
  friend constexpr bool operator==(const WheelSpeeds&, const WheelSpeeds&) = default;
};

/// v = r(w_r + w_l)/2, omega = r(w_r - w_l)/L (spec 1, eqs. 2-4).
Twist TwistFromWheels(const WheelSpeeds& wheels, const DriveGeometry& geometry);

/// The inverse of TwistFromWheels: what a real robot would be commanded with.
WheelSpeeds WheelsFromTwist(const Twist& twist, const DriveGeometry& geometry);

/// R = (L/2)(v_l + v_r)/(v_r - v_l) (spec 1, eq. 5); infinite when driving straight.
double TurningRadius(const WheelSpeeds& wheels, const DriveGeometry& geometry);

/// One explicit Euler step of eq. 1 with theta of the step's start; theta wrapped to (-pi, pi].
engine::Pose2 IntegrateEuler(const engine::Pose2& pose, const Twist& twist, double dt);

}  // namespace game
