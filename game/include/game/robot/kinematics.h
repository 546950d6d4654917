// Differential drive kinematics (method §1, eqs. 1-5 and 8).
#pragma once

#include <cmath>

#include "engine/elementary.h"
#include "engine/math.h"

namespace game {

/// The robot's drive geometry; defaults are the paper's robot (method §1).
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

/// What the robot can do (scenario `robot.limits`); a limit not set is infinite. The paper's
/// robot has none (method §1).
struct RobotLimits {
  double vMax = INFINITY;           ///< |v|, m/s
  double omegaMax = INFINITY;       ///< |omega|, rad/s
  double accelMax = INFINITY;       ///< |dv/dt|, m/s^2
  double alphaMax = INFINITY;       ///< |domega/dt|, rad/s^2
  double wheelSpeedMax = INFINITY;  ///< |wheel angular speed|, rad/s
  /// True if any limit is set.
  bool Any() const {
    return std::isfinite(vMax) || std::isfinite(omegaMax) || std::isfinite(accelMax) ||
           std::isfinite(alphaMax) || std::isfinite(wheelSpeedMax);
  }
  /// Each limit of this one, and fallback's where this one has none.
  RobotLimits Or(const RobotLimits& fallback) const;
  friend bool operator==(const RobotLimits&, const RobotLimits&) = default;
};

/// The twist the robot applies when commanded, given the twist it applied on the last tick:
/// 1. both wheel speeds scaled by one factor so the faster is within wheelSpeedMax (the motors'
///    limit; the curvature is kept);
/// 2. v clamped to vMax and omega to omegaMax;
/// 3. the change from previous clamped to accelMax dt and alphaMax dt;
/// 4. if step 3 took a wheel beyond its limit, the twist backs off along the line to previous
///    (which was within every limit) until the faster wheel is at it.
/// With no limit set it is commanded, exactly. The live robot and every planner's rollouts use
/// this one function.
Twist ApplyLimits(const Twist& commanded, const Twist& previous, const RobotLimits& limits,
                  const DriveGeometry& geometry, double dt);
/// ApplyLimits without a call where there are no limits (rollouts take millions of steps).
inline Twist Limited(const Twist& commanded, const Twist& previous, const RobotLimits& limits,
                     const DriveGeometry& geometry, double dt) {
  return limits.Any() ? ApplyLimits(commanded, previous, limits, geometry, dt) : commanded;
}

/// True if twist is within every limit (to a relative 1e-9 for the rounding of the steps above),
/// and, given previous, within the acceleration limits over dt.
bool WithinLimits(const Twist& twist, const Twist& previous, const RobotLimits& limits,
                  const DriveGeometry& geometry, double dt);

/// v = r(w_r + w_l)/2, omega = r(w_r - w_l)/L (method §1, eqs. 2-4).
Twist TwistFromWheels(const WheelSpeeds& wheels, const DriveGeometry& geometry);

/// The inverse of TwistFromWheels: what a real robot would be commanded with.
WheelSpeeds WheelsFromTwist(const Twist& twist, const DriveGeometry& geometry);

/// R = (L/2)(v_l + v_r)/(v_r - v_l) (method §1, eq. 5); infinite when driving straight.
double TurningRadius(const WheelSpeeds& wheels, const DriveGeometry& geometry);

/// One explicit Euler step of eq. 1 with theta of the step's start; theta wrapped to (-pi, pi].
/// Inline: the live robot and every rollout step take it.
inline engine::Pose2 IntegrateEuler(const engine::Pose2& pose, const Twist& twist, double dt) {
  // method §1, eq. 1 / 8, explicit Euler
  const engine::SineCosine heading = engine::SinCos(pose.theta);
  return {pose.x + twist.v * heading.cos * dt, pose.y + twist.v * heading.sin * dt,
          engine::WrapAngle(pose.theta + twist.omega * dt)};
}

}  // namespace game
