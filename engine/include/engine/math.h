// Small double-precision 2D math shared by the engine and the game (SI units, right-handed).
#pragma once

#include <cmath>
#include <numbers>

namespace engine {

/// A point or vector in the plane, in metres.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

/// A planar pose: position in metres, heading in radians from the X axis.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  constexpr Vec2 Position() const { return {x, y}; }
  friend constexpr bool operator==(const Pose2& a, const Pose2& b) = default;
};

/// Euclidean length of v.
inline double Length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

/// Euclidean distance between two points.
inline double Distance(Vec2 a, Vec2 b) { return Length(b - a); }

/// Wraps an angle to (-pi, pi], the project's convention for every angle it reports.
inline double WrapAngle(double angle) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped;
  if (angle > -kPi && angle <= kPi) return angle;
  // Within 3 pi one turn is enough, and by Sterbenz's lemma angle -/+ 2 pi is then exact:
  // the same value std::remainder gives, without its cost on the planner's hot path.
  if (angle > kPi && angle <= 3.0 * kPi) {
    wrapped = angle - kTwoPi;
  } else if (angle > -3.0 * kPi && angle <= -kPi) {
    wrapped = angle + kTwoPi;
  } else {
    wrapped = std::remainder(angle, kTwoPi);  // in [-pi, pi]
  }
  if (wrapped <= -kPi) wrapped += kTwoPi;
  return wrapped;
}

}  // namespace engine
