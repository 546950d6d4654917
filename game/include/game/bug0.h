// The Bug0 control law (spec 2, Algorithm 1), shared by the live robot and D-Bug0's rollouts.
#pragma once

#include <cmath>

#include "engine/math.h"
#include "game/kinematics.h"

namespace game {

/// Bug0's tunable parameters: the avoidance side and the avoidance gains (spec 2).
struct Bug0Params {
  int side = +1;    ///< s: +1 passes obstacles on the left (Bug0+), -1 on the right (Bug0-)
  double g1 = 0.5;  ///< linear gain while following an obstacle's contour
  double g2 = 5.0;  ///< angular gain, both modes
  friend constexpr bool operator==(const Bug0Params&, const Bug0Params&) = default;
};

/// What the robot perceives of its nearest obstacle; distance is infinite if there is none.
struct Perception {
  double distance = INFINITY;  ///< d_obs
  double bearing = 0.0;        ///< theta_obs, world frame
};

/// Which branch of Algorithm 1 produced a command.
enum class Bug0Mode { Goal, Avoid };

/// A command and the branch that produced it.
struct Bug0Command {
  Twist twist;
  Bug0Mode mode = Bug0Mode::Goal;
};

/// Algorithm 1 (spec 2): go to the goal while d_obs > dMin, else follow the contour on side s.
/// e_theta is wrapped to (-pi, pi] before use (spec 2, our reading).
Bug0Command Bug0Law(const engine::Pose2& pose, engine::Vec2 goal, const Perception& nearest,
                    const Bug0Params& params, double dMin);

}  // namespace game
