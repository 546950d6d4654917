// The Bug0 control law (spec 2, Algorithm 1).
#include "game/bug0.h"

#include <numbers>

namespace game {

Bug0Command Bug0Law(const engine::Pose2& pose, engine::Vec2 goal, const Perception& nearest,
                    const Bug0Params& params, double dMin) {
  double thetaRef;
  double linearGain;
  Bug0Mode mode;
  if (nearest.distance > dMin) {
    const double dx = goal.x - pose.x;
    const double dy = goal.y - pose.y;
    thetaRef = std::atan2(dy, dx);
    linearGain = engine::Length({dx, dy}) / 2.0;  // variable gain d_g / 2
    mode = Bug0Mode::Goal;
  } else {
    thetaRef = nearest.bearing + params.side * std::numbers::pi / 2.0;
    linearGain = params.g1;
    mode = Bug0Mode::Avoid;
  }
  const double error = engine::WrapAngle(thetaRef - pose.theta);
  return {{linearGain * std::abs(std::cos(error)), params.g2 * error}, mode};
}

}  // namespace game
