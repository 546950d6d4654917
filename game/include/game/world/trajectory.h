// Scripted obstacle motion: x(t) and y(t) as expressions of time (method §4, Table I), or a path
// of waypoints followed at constant speed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/math.h"
#include "game/world/expression.h"

namespace game {

/// A polyline followed at constant speed: from the first point to the last, then (loop) back to
/// the first and round again, or (ping-pong) back along the same points and forth again, or
/// (once) standing at the last point. It waits `wait` seconds at each point it arrives at
/// (not at the start). Consecutive points differ (WaypointProblem).
struct WaypointPath {
  enum class Mode { Once, Loop, PingPong };
  std::vector<engine::Vec2> points;  ///< at least 2
  double speed = 1.0;                ///< m/s, > 0
  Mode mode = Mode::Once;
  double wait = 0.0;  ///< s, >= 0
  friend bool operator==(const WaypointPath&, const WaypointPath&) = default;

  /// The position at time t >= 0 (before 0: the first point).
  engine::Vec2 At(double t) const;
};

/// What makes a path unusable (fewer than 2 points, two consecutive points the same, a speed
/// that is not positive, a negative wait), or empty.
std::string WaypointProblem(const WaypointPath& path);

/// The names of the modes as scenarios spell them, and back.
const char* ModeName(WaypointPath::Mode mode);
std::vector<std::string> ModeNames();
std::optional<WaypointPath::Mode> ModeNamed(const std::string& name);

/// How fast a script was seen to move where it was sampled on load: at every tick of dt from 0
/// to until, speed the longest step between two consecutive ticks over dt.
struct SampledSpeed {
  double dt = 0.0;
  double until = 0.0;
  double speed = INFINITY;
};

/// Where an obstacle is over time: scripted by x(t), y(t) and optionally a heading theta(t)
/// (method §4, Table I), following waypoints, or standing still at a fixed pose.
class Trajectory {
 public:
  /// A scripted path; without theta the heading stays 0.
  Trajectory(Expression x, Expression y, std::optional<Expression> theta = std::nullopt)
      : m_x(std::move(x)), m_y(std::move(y)), m_theta(std::move(theta)) {}
  /// Waypoints (WaypointProblem must be empty); the heading stays 0.
  explicit Trajectory(WaypointPath path) : m_path(std::move(path)) {}
  /// A fixed pose.
  explicit Trajectory(const engine::Pose2& fixed) : m_fixed(fixed) {}

  /// True if it moves (expressions or waypoints), false if fixed.
  bool Moves() const { return m_x.has_value() || m_path.has_value(); }
  /// True for x(t), y(t) expressions.
  bool Scripted() const { return m_x.has_value(); }

  /// The position at time t.
  engine::Vec2 At(double t) const {
    if (m_x) return {m_x->Evaluate(t), m_y->Evaluate(t)};
    return m_path ? m_path->At(t) : m_fixed.Position();
  }
  /// The heading at time t, rad, wrapped to (-pi, pi].
  double Heading(double t) const {
    return m_theta ? engine::WrapAngle(m_theta->Evaluate(t)) : Moves() ? 0.0 : m_fixed.theta;
  }
  /// The pose at time t.
  engine::Pose2 PoseAt(double t) const {
    const engine::Vec2 p = At(t);
    return {p.x, p.y, Heading(t)};
  }

  /// Records how fast a scripted path was sampled moving (Scripted() must be true).
  void SetSampledSpeed(const SampledSpeed& sampled) { m_sampled = sampled; }
  /// At most how far At(t) is from At(from) for t in [from, to] on ticks of dt (times within a
  /// few rounding errors of multiples of dt: a script's steps between two ticks are what the
  /// sampling saw); infinite if that is not known.
  double TravelBound(double from, double to, double dt) const;

  /// The expressions of a scripted path (Scripted() must be true).
  const Expression& X() const { return *m_x; }
  const Expression& Y() const { return *m_y; }
  const std::optional<Expression>& Theta() const { return m_theta; }
  /// The waypoints, if it follows them.
  const std::optional<WaypointPath>& Path() const { return m_path; }
  /// The pose of a fixed one (Moves() must be false).
  const engine::Pose2& Fixed() const { return m_fixed; }

 private:
  std::optional<Expression> m_x, m_y, m_theta;
  std::optional<WaypointPath> m_path;
  engine::Pose2 m_fixed;
  std::optional<SampledSpeed> m_sampled;
};

}  // namespace game
