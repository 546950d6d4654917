// Robot kinematics: the paper's differential drive (method §1, eqs. 1-5 and 8), a unicycle and a
// holonomic robot.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "engine/elementary.h"
#include "engine/math.h"

namespace game {

/// How a robot moves and what it is commanded with (scenario `robot.model`).
enum class RobotModel {
  DifferentialDrive,  ///< the paper's robot: (v, omega) through two wheels (method §1)
  Unicycle,           ///< (v, omega) with no wheels: no wheel speeds, no wheel limit
  Holonomic,          ///< (vx, vy) in the world frame; the heading stays as it started
};

/// A model's name in scenario files and tables ("differential_drive", "unicycle", "holonomic").
std::string_view RobotModelName(RobotModel model);
/// The model a name stands for, or none.
std::optional<RobotModel> ParseRobotModel(std::string_view name);
/// Every model, in the order above.
std::span<const RobotModel> RobotModels();
/// "differential_drive, unicycle or holonomic": the names of models, for messages.
std::string RobotModelList(std::span<const RobotModel> models);

/// The robot's drive geometry; defaults are the paper's robot (method §1).
struct DriveGeometry {
  double wheelRadius = 0.024;  ///< r, m
  double axleLength = 0.15;    ///< L, wheel separation, m
};

/// A velocity command, or what a robot applied of one. A differential drive or unicycle robot
/// takes the body-frame pair: v forward (m/s), omega counter-clockwise (rad/s), vx = vy = 0. A
/// holonomic robot takes the world-frame velocity (vx, vy) (m/s), v = omega = 0.
struct Twist {
  double v = 0.0;
  double omega = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  /// The world-frame velocity of a robot with this twist at heading theta (one of the two
  /// pairs is zero, so the sum is the other exactly).
  engine::Vec2 Velocity(double theta) const {
    return {v * std::cos(theta) + vx, v * std::sin(theta) + vy};
  }
  friend constexpr bool operator==(const Twist&, const Twist&) = default;
};

/// A command's two numbers for a model, as recordings, Python and tables give them: (v, omega),
/// or (vx, vy) for a holonomic robot; CommandOf makes the twist of them; CommandName says which.
std::array<double, 2> CommandPair(RobotModel model, const Twist& twist);
Twist CommandOf(RobotModel model, double first, double second);
std::string_view CommandName(RobotModel model);  ///< "(v, omega)" or "(vx, vy)"

/// Wheel angular speeds (rad/s), positive driving the robot forward.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
  friend constexpr bool operator==(const WheelSpeeds&, const WheelSpeeds&) = default;
};

/// What the robot can do (scenario `robot.limits`); a limit not set is infinite. The paper's
/// robot has none (method §1). For a holonomic robot vMax bounds the speed |(vx, vy)| and
/// accelMax the acceleration's norm; it has no omega, alpha or wheel limit.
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
/// The holonomic robot's ApplyLimits: the commanded velocity scaled into |v| <= vMax, then moved
/// from previous by at most accelMax dt (the ball of speeds is convex and previous is in it, so
/// the result stays within vMax). With no limit set it is commanded, exactly.
Twist ApplyHolonomicLimits(const Twist& commanded, const Twist& previous, const RobotLimits& limits,
                           double dt);
/// ApplyLimits without a call where there are no limits (rollouts take millions of steps).
inline Twist Limited(const Twist& commanded, const Twist& previous, const RobotLimits& limits,
                     const DriveGeometry& geometry, double dt) {
  return limits.Any() ? ApplyLimits(commanded, previous, limits, geometry, dt) : commanded;
}

/// What a robot of this model applies of a command (ApplyLimits or ApplyHolonomicLimits).
inline Twist Limited(RobotModel model, const Twist& commanded, const Twist& previous,
                     const RobotLimits& limits, const DriveGeometry& geometry, double dt) {
  if (model == RobotModel::Holonomic) return ApplyHolonomicLimits(commanded, previous, limits, dt);
  return Limited(commanded, previous, limits, geometry, dt);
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

/// One step of a robot of this model: IntegrateEuler for (v, omega); a holonomic robot moves by
/// (vx, vy) dt and keeps its heading (CrowdNav, crowd_sim/envs/utils/agent.py, compute_position
/// and step, holonomic branch).
inline engine::Pose2 Integrate(RobotModel model, const engine::Pose2& pose, const Twist& twist,
                               double dt) {
  if (model == RobotModel::Holonomic) {
    return {pose.x + twist.vx * dt, pose.y + twist.vy * dt, pose.theta};
  }
  return IntegrateEuler(pose, twist, dt);
}

}  // namespace game
