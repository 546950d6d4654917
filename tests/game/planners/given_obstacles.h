// An ObstacleView given outright, for tests that hand a brain the obstacles it decides against:
// shapes, poses and velocities, standing where they are (no script).
#pragma once

#include <vector>

#include "game/robot/brain.h"

namespace game_test {

struct GivenObstacles final : game::ObstacleView {
  std::vector<engine::Shape> shapes;
  std::vector<engine::Pose2> poses;
  std::vector<engine::Vec2> velocities;
  std::size_t Count() const override { return shapes.size(); }
  const engine::Shape& ShapeOf(std::size_t i) const override { return shapes[i]; }
  engine::Pose2 ScriptedPose(std::size_t i, double) const override { return poses[i]; }
  engine::Pose2 ObservedPose(std::size_t i) const override { return poses[i]; }
  engine::Vec2 ObservedVelocity(std::size_t i) const override { return velocities[i]; }
  double ObservedTurnRate(std::size_t) const override { return 0.0; }
};

}  // namespace game_test
