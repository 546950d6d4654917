// The Dynamic Window Approach (D. Fox, W. Burgard, S. Thrun, "The Dynamic Window Approach to
// Collision Avoidance", IEEE Robotics & Automation Magazine 4(1), 1997), as a baseline planner:
// a grid of (v, omega) in the window reachable within one tick, each simulated as a
// constant-twist arc against the predicted obstacles, kept if the robot could still stop before
// the first predicted contact, scored by heading, clearance and speed.
#pragma once

#include <optional>
#include <vector>

#include "game/core/settings.h"
#include "game/robot/brain.h"
#include "game/robot/kinematics.h"
#include "game/robot/prediction.h"

namespace game {

/// DWA's settings (block planner.dwa); defaults ours where the paper gives none (docs/planners.md).
struct DwaSettings {
  int vSamples = 20;      ///< grid of the window along v (20 x 20 as ROS 2 nav2's DWB)
  int omegaSamples = 20;  ///< and along omega
  double simTime = 1.7;   ///< s, length of each simulated arc
  double headingWeight = 0.2;
  double clearanceWeight = 0.4;
  double velocityWeight = 0.4;
  double clearanceCap = 1.0;  ///< m: clearance beyond this scores as this ("dist" of Fox et al.)
  bool smoothing = false;     ///< Fox et al.'s smoothing of the scores over the grid
  Prediction prediction = Prediction::Oracle;
  /// Used where the scenario's robot.limits has none (the window needs them).
  RobotLimits fallback{0.5, 3.0, 1.0, 30.0, INFINITY};
};
DwaSettings DwaSettingsFrom(const PlannerSettings& settings);

/// The dynamic window: the (v, omega) reachable from current within one tick dt under the
/// acceleration limits, intersected with [0, vMax] x [-omegaMax, omegaMax] (Fox et al. V_d and
/// V_s; forward motion only). For a holonomic robot v stands for vx and omega for vy: the box
/// about the current (vx, vy) that holds the disc of accel_max dt reachable in a tick, within
/// [-vMax, vMax] on each axis; what of it lies outside that disc or the v_max disc is not
/// admissible (docs/planners.md, DWA).
struct DynamicWindow {
  double vLow = 0.0, vHigh = 0.0, omegaLow = 0.0, omegaHigh = 0.0;
};
DynamicWindow WindowOf(const Twist& current, const RobotLimits& limits, double dt,
                       RobotModel model = RobotModel::DifferentialDrive);

/// One simulated arc.
struct DwaArc {
  Twist twist;
  bool admissible = false;
  double contactTime = INFINITY;  ///< s, first predicted contact along the arc
  double heading = 0.0, clearance = 0.0, velocity = 0.0;  ///< each in [0, 1]
  double score = -INFINITY;                               ///< the weighted sum, admissible only
  std::vector<engine::Vec2> path;                         ///< when kept (for drawing)
};

/// One planning step of DWA.
struct DwaPlan {
  Twist chosen;
  double bestScore = -INFINITY;
  int admissible = 0;
  std::vector<DwaArc> arcs;
};

/// Where an obstacle can affect PlanDwa: within an arc's reach (the dynamic window's fastest
/// speed over sim_time) plus clearance_cap and both bounding radii of the robot's position.
/// DwaBrain forecasts only what can come within it (Forecast's region): the same plan to the bit.
ForecastRegion DwaForecastRegion(const BrainInput& input, const DwaSettings& settings);

/// How PlanDwa measures an arc's gaps: each only as exactly as its score needs (below the
/// capped clearance so far, so that a map's search leaves out what is farther), or each
/// exactly (the previous implementation). The plans are the same to the bit.
enum class DwaGaps { Needed, Exact };

/// Plans from the input's state against forecast (whose rows are ticks of input.dt and which
/// must cover simTime); keepPaths keeps each arc's points.
DwaPlan PlanDwa(const BrainInput& input, const DwaSettings& settings,
                const ObstacleForecast& forecast, bool keepPaths, DwaGaps gaps = DwaGaps::Needed);

/// The DWA planner's brain.
class DwaBrain final : public Brain {
 public:
  /// With the previous implementation (game/core/previous_implementation.h) set, every gap
  /// is measured exactly.
  explicit DwaBrain(const DwaSettings& settings);
  BrainDecision Decide(const BrainInput& input) override;
  void SetTracing(bool on) override { m_tracing = on; }
  /// The last step's arcs coloured by score (red low, green high), the chosen one bold.
  void Draw(BrainCanvas& canvas, const engine::Pose2& robot) const override;

 private:
  DwaSettings m_settings;
  DwaGaps m_gaps;
  ObstacleForecast m_forecast;
  bool m_tracing = false;
  std::optional<DwaPlan> m_last;
};

}  // namespace game
