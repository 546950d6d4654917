// Bug0 rollouts over a horizon (spec 3).
#include "game/rollout.h"

namespace game {

Perception PerceiveNearest(engine::Vec2 point, const RolloutModel& model,
                           std::span<const engine::Shape> shapes,
                           std::span<const engine::Vec2> positions) {
  const auto nearest = engine::FindNearestShape(point, model.robotRadius, model.sensorRange,
                                                model.obstacleDistance, shapes, positions);
  if (!nearest) return {};
  return {nearest->measure.distance, nearest->measure.bearing};
}

RolloutOutcome Rollout(const engine::Pose2& start, const Bug0Params& params,
                       const RolloutModel& model, const ObstacleForecast& forecast,
                       std::vector<engine::Pose2>* path) {
  RolloutOutcome outcome;
  engine::Pose2 pose = start;
  if (path != nullptr) path->assign(1, pose);
  for (int l = 1; l <= forecast.steps; ++l) {
    const Perception nearest =
        PerceiveNearest(pose.Position(), model, forecast.shapes, forecast.Row(l - 1));
    const Bug0Command command = Bug0Law(pose, model.goal, nearest, params, model.dMin);
    pose = IntegrateEuler(pose, command.twist, model.dt);
    if (path != nullptr) path->push_back(pose);
    // spec 3, eq. 14: h = 1 if d_k(t + l dt) < L/2 + L_k/2
    const auto row = forecast.Row(l);
    for (std::size_t k = 0; k < row.size(); ++k) {
      const double reach = model.robotRadius + engine::BoundingRadius(forecast.shapes[k]);
      if (engine::Distance(pose.Position(), row[k]) < reach) ++outcome.collisions;
    }
  }
  outcome.final = pose;
  return outcome;
}

}  // namespace game
