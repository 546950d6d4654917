// Bug0 (method §2, Algorithm 1): the control law, shared by the live robot and D-Bug0's rollouts,
// and the fixed-gain planners Bug0+ and Bug0-.
#pragma once

#include <cmath>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"
#include "game/core/settings.h"
#include "game/planners/planner.h"
#include "game/robot/brain.h"
#include "game/robot/kinematics.h"

namespace game {

/// Bug0's tunable parameters: the avoidance side and the avoidance gains. The gains default
/// to the middle of D-Bug0's search box, our reading where the paper is silent (method §2).
struct Bug0Params {
  int side = +1;    ///< s: +1 passes obstacles on the left (Bug0+), -1 on the right (Bug0-)
  double g1 = 0.5;  ///< linear gain while following an obstacle's contour
  double g2 = 5.0;  ///< angular gain, both modes
  friend constexpr bool operator==(const Bug0Params&, const Bug0Params&) = default;
};

/// Which branch of Algorithm 1 produced a command.
enum class Bug0Mode { Goal, Avoid };

/// A command and the branch that produced it.
struct Bug0Command {
  Twist twist;
  Bug0Mode mode = Bug0Mode::Goal;
};

/// Algorithm 1 (method §2): go to the goal while d_obs > dMin, else follow the contour on side s.
/// e_theta is wrapped to (-pi, pi] before use (method §2, our reading). The goal law's gain
/// d_g / 2 is held to goalGainCap (D-Bug0's capGoalGain; infinite: the paper's law).
Bug0Command Bug0Law(const engine::Pose2& pose, engine::Vec2 goal, const Perception& nearest,
                    const Bug0Params& params, double dMin, double goalGainCap = INFINITY);

/// What every Bug0-based planner reads of the settings: block `planner` (d_min, how d_obs is
/// measured) and block `planner.bug0` (the fixed gains; side +1).
struct Bug0Config {
  double dMin = 0.2;  ///< method §2
  engine::DistanceMode obstacleDistance = engine::DistanceMode::Centre;
  Bug0Params gains;
};
Bug0Config Bug0ConfigFrom(const PlannerSettings& settings);

/// The settings blocks Bug0-based planners read, in recording order.
std::vector<std::string> Bug0SettingsBlocks();

/// What Bug0-based planners record each tick: mode (1 goal, 2 avoid; 0 before the first
/// command), s, g1, g2 and optimised.
std::vector<RecordedValue> Bug0RecordedValues();

/// Fills decision.values with the Bug0RecordedValues of a command.
void RecordBug0(BrainDecision& decision, Bug0Mode mode, const Bug0Params& params);

/// The Bug0 parameters a decision recorded (RecordBug0).
Bug0Params Bug0ParamsOf(const BrainDecision& decision);

/// Bug0 with fixed parameters (method §2): Bug0+ (side +1) or Bug0- (side -1).
class Bug0Brain final : public Brain {
 public:
  Bug0Brain(const Bug0Params& params, double dMin, engine::DistanceMode obstacleDistance)
      : m_params(params), m_dMin(dMin), m_obstacleDistance(obstacleDistance) {}
  BrainDecision Decide(const BrainInput& input) override;
  engine::DistanceMode Sensing() const override { return m_obstacleDistance; }
  void Draw(BrainCanvas& canvas, const engine::Pose2& robot) const override;

 private:
  Bug0Params m_params;
  double m_dMin;
  engine::DistanceMode m_obstacleDistance;
};

/// The d_min circle around the robot, which every Bug0-based planner shows.
void DrawDMin(BrainCanvas& canvas, const engine::Pose2& robot, double dMin);

}  // namespace game
