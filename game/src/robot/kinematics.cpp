// Robot kinematics (method §1 for the differential drive).
#include "game/robot/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace game {

namespace {

constexpr RobotModel kModels[] = {RobotModel::DifferentialDrive, RobotModel::Unicycle,
                                  RobotModel::Holonomic};

}  // namespace

std::string_view RobotModelName(RobotModel model) {
  switch (model) {
    case RobotModel::DifferentialDrive:
      return "differential_drive";
    case RobotModel::Unicycle:
      return "unicycle";
    case RobotModel::Holonomic:
      return "holonomic";
  }
  return "?";
}

std::optional<RobotModel> ParseRobotModel(std::string_view name) {
  for (const RobotModel model : kModels) {
    if (RobotModelName(model) == name) return model;
  }
  return std::nullopt;
}

std::span<const RobotModel> RobotModels() { return kModels; }

std::array<double, 2> CommandPair(RobotModel model, const Twist& twist) {
  if (model == RobotModel::Holonomic) return {twist.vx, twist.vy};
  return {twist.v, twist.omega};
}

Twist CommandOf(RobotModel model, double first, double second) {
  if (model == RobotModel::Holonomic) return {0.0, 0.0, first, second};
  return {first, second};
}

std::string_view CommandName(RobotModel model) {
  return model == RobotModel::Holonomic ? "(vx, vy)" : "(v, omega)";
}

std::string RobotModelList(std::span<const RobotModel> models) {
  std::string list;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (i > 0) list += i + 1 == models.size() ? " or " : ", ";
    list += RobotModelName(models[i]);
  }
  return list;
}

Twist TwistFromWheels(const WheelSpeeds& wheels, const DriveGeometry& geometry) {
  const double vLeft = geometry.wheelRadius * wheels.left;    // method §1, eq. 2
  const double vRight = geometry.wheelRadius * wheels.right;  // method §1, eq. 2
  return {(vRight + vLeft) / 2.0,                             // method §1, eq. 3
          (vRight - vLeft) / geometry.axleLength};            // method §1, eq. 4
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
  return (geometry.axleLength / 2.0) * (vLeft + vRight) / (vRight - vLeft);  // method §1, eq. 5
}

RobotLimits RobotLimits::Or(const RobotLimits& fallback) const {
  auto pick = [](double own, double other) { return std::isfinite(own) ? own : other; };
  return {pick(vMax, fallback.vMax), pick(omegaMax, fallback.omegaMax),
          pick(accelMax, fallback.accelMax), pick(alphaMax, fallback.alphaMax),
          pick(wheelSpeedMax, fallback.wheelSpeedMax)};
}

namespace {

// The faster wheel's angular speed for a twist.
double FasterWheel(const Twist& twist, const DriveGeometry& geometry) {
  const WheelSpeeds wheels = WheelsFromTwist(twist, geometry);
  return std::max(std::abs(wheels.left), std::abs(wheels.right));
}

}  // namespace

Twist ApplyLimits(const Twist& commanded, const Twist& previous, const RobotLimits& limits,
                  const DriveGeometry& geometry, double dt) {
  if (!limits.Any()) return commanded;  // exactly: the paper's robot
  Twist twist = commanded;
  // 1. The motors: one factor for both wheels keeps the turning radius (eq. 5).
  if (const double fastest = FasterWheel(twist, geometry); fastest > limits.wheelSpeedMax) {
    const double scale = limits.wheelSpeedMax / fastest;
    twist = {twist.v * scale, twist.omega * scale};
  }
  // 2. The speeds.
  twist.v = std::clamp(twist.v, -limits.vMax, limits.vMax);
  twist.omega = std::clamp(twist.omega, -limits.omegaMax, limits.omegaMax);
  // 3. What one tick can change.
  const double dv = limits.accelMax * dt;
  const double dw = limits.alphaMax * dt;
  twist.v = std::clamp(twist.v, previous.v - dv, previous.v + dv);
  twist.omega = std::clamp(twist.omega, previous.omega - dw, previous.omega + dw);
  // 4. Steps 2 and 3 keep previous's box, but a corner of it may need a faster wheel: back off
  // toward previous, where every limit holds, until the faster wheel is at its limit. Each
  // wheel speed is linear along the line, so the largest fraction has a closed form.
  if (FasterWheel(twist, geometry) > limits.wheelSpeedMax) {
    const WheelSpeeds from = WheelsFromTwist(previous, geometry);
    const WheelSpeeds to = WheelsFromTwist(twist, geometry);
    double fraction = 1.0;
    for (const auto& [a, b] : {std::pair{from.left, to.left}, {from.right, to.right}}) {
      if (std::abs(b) <= limits.wheelSpeedMax) continue;
      const double bound = b > 0 ? limits.wheelSpeedMax : -limits.wheelSpeedMax;
      fraction = std::min(fraction, (bound - a) / (b - a));
    }
    fraction = std::clamp(fraction, 0.0, 1.0);
    twist = {previous.v + fraction * (twist.v - previous.v),
             previous.omega + fraction * (twist.omega - previous.omega)};
  }
  return twist;
}

Twist ApplyHolonomicLimits(const Twist& commanded, const Twist& previous, const RobotLimits& limits,
                           double dt) {
  engine::Vec2 velocity{commanded.vx, commanded.vy};
  if (const double speed = engine::Length(velocity); speed > limits.vMax) {
    velocity = (limits.vMax / speed) * velocity;
  }
  const engine::Vec2 from{previous.vx, previous.vy};
  const engine::Vec2 change = velocity - from;
  if (const double length = engine::Length(change); length > limits.accelMax * dt) {
    velocity = from + (limits.accelMax * dt / length) * change;
  }
  return {0.0, 0.0, velocity.x, velocity.y};
}

bool WithinLimits(const Twist& twist, const Twist& previous, const RobotLimits& limits,
                  const DriveGeometry& geometry, double dt) {
  auto within = [](double value, double limit) { return std::abs(value) <= limit * (1 + 1e-9); };
  return within(twist.v, limits.vMax) && within(twist.omega, limits.omegaMax) &&
         within(FasterWheel(twist, geometry), limits.wheelSpeedMax) &&
         within(twist.v - previous.v, limits.accelMax * dt) &&
         within(twist.omega - previous.omega, limits.alphaMax * dt);
}

}  // namespace game
