// ORCA as a planner for the differential drive robot: the holonomic velocity ORCA allows
// (game/robot/orca_solver.h) nearest the preferred one toward the goal, tracked by turning toward
// it. The scripted obstacles do not react, so the robot takes all of the avoidance on itself.
#pragma once

#include <optional>
#include <vector>

#include "game/core/settings.h"
#include "game/robot/brain.h"
#include "game/robot/kinematics.h"
#include "game/robot/orca_solver.h"
#include "game/robot/prediction.h"

namespace game {

/// The ORCA planner's settings (block planner.orca); defaults ours (docs/planners.md).
struct OrcaSettings {
  double timeHorizon = 2.0;        ///< tau, s
  double neighbourDistance = 3.0;  ///< m: obstacles whose surface is farther are left out
  double preferredSpeed = 0.5;     ///< m/s toward the goal
  double headingGain = 4.0;        ///< 1/s, omega = gain e_theta
  double safetyMargin = 0.01;      ///< m added to the robot's radius
  double responsibility = 1.0;     ///< share of avoiding a disc the robot takes
  Prediction prediction = Prediction::Oracle;
  RobotLimits fallback{0.5, 3.0, INFINITY, INFINITY, INFINITY};  ///< where robot.limits has none
};
OrcaSettings OrcaSettingsFrom(const PlannerSettings& settings);

/// The differential drive command that tracks a holonomic velocity (docs/planners.md, ORCA):
/// e = wrap(atan2(velocity) - theta), omega = clamp(gain e, +-omegaMax),
/// v = |velocity| max(0, cos e): it turns in place toward a velocity behind it.
Twist TrackVelocity(const engine::Pose2& pose, engine::Vec2 velocity, double gain, double omegaMax);

/// How a planner that chooses a world-frame velocity drives the robot it is given: a holonomic
/// robot takes the velocity itself; the others track it (TrackVelocity).
Twist DriveVelocity(const BrainInput& input, engine::Vec2 velocity, double gain, double omegaMax);

/// The ORCA planner's brain.
class OrcaBrain final : public Brain {
 public:
  explicit OrcaBrain(const OrcaSettings& settings) : m_settings(settings) {}
  BrainDecision Decide(const BrainInput& input) override;
  void SetTracing(bool on) override { m_tracing = on; }
  /// The last step's half-planes and chosen velocity in velocity space, centred on the robot
  /// (1 m/s drawn as 1 m).
  void Draw(BrainCanvas& canvas, const engine::Pose2& robot) const override;

 private:
  OrcaSettings m_settings;
  ObstacleForecast m_forecast;
  bool m_tracing = false;
  std::vector<OrcaLine> m_lines;
  engine::Vec2 m_chosen;
};

}  // namespace game
