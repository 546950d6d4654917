// The one scene renderer.
#include "game/render/scene_drawing.h"

#include <algorithm>
#include <cmath>

namespace game {

SceneMarks MarksOf(const Scenario& scenario) {
  SceneMarks marks{scenario.robot.start.Position(), scenario.goal.position, {}, {}};
  for (const OtherRobot& other : scenario.otherRobots) {
    marks.otherStarts.push_back(other.robot.start.Position());
    marks.otherGoals.push_back(other.goal.position);
  }
  return marks;
}

void DrawScene(SceneCanvas& canvas, const Scenario& scenario, const SceneMarks& marks,
               const SceneState& state, const SceneLayers& layers) {
  using namespace palette;
  if (scenario.map) {
    for (const auto& part : WorldParts(MapShape(*scenario.map), scenario.map->loaded.origin)) {
      canvas.FillConvex(part, kWall);
    }
  }
  canvas.FillCircle(marks.goal, scenario.robot.radius, kGoal);
  // Points less than a quarter pixel from the last one drawn add nothing but cost.
  std::vector<engine::Vec2> path;
  engine::Vec2 last;
  for (std::size_t i = 0; i < state.path.size(); ++i) {
    const engine::Vec2 p = canvas.ToPixel(state.path[i]);
    if (path.empty() || i + 1 == state.path.size() || engine::Distance(last, p) >= 0.25) {
      path.push_back(state.path[i]);
      last = p;
    }
  }
  canvas.Path(path, kPath, 2.0);
  canvas.FillCircle(marks.start, scenario.robot.radius, kStart);
  // The other robots: goal, path, start, as the first's.
  for (std::size_t k = 0; k < scenario.otherRobots.size(); ++k) {
    const double radius = scenario.otherRobots[k].robot.radius;
    if (k < marks.otherGoals.size()) canvas.FillCircle(marks.otherGoals[k], radius, kGoal);
    if (k < state.otherPaths.size()) canvas.Path(state.otherPaths[k], kPath, 2.0);
    if (k < marks.otherStarts.size()) canvas.FillCircle(marks.otherStarts[k], radius, kStart);
  }
  // The global path and the sub-goal on it, under what moves.
  canvas.Path(state.globalPath, kGlobalPath, 3.0);
  if (state.subGoal) canvas.FillCircle(*state.subGoal, 4.0 / canvas.PixelsPerMetre(), kGlobalPath);
  if (layers.underObstacles) layers.underObstacles(canvas);
  for (std::size_t k = 0; k < state.trails.size() && k < scenario.obstacles.size(); ++k) {
    canvas.Path(state.trails[k], kAgentTrail, 2.0);
  }
  for (std::size_t k = 0; k < state.obstacles.size() && k < scenario.obstacles.size(); ++k) {
    if (!PresentIn(state, k)) continue;
    const engine::Shape& shape = scenario.obstacles[k].shape;
    if (std::holds_alternative<engine::CircleShape>(shape)) {
      canvas.FillCircle(state.obstacles[k].Position(), engine::BoundingRadius(shape),
                        scenario.obstacles[k].agent ? kAgent : kObstacle);
      continue;
    }
    for (const auto& part : WorldParts(shape, state.obstacles[k])) {
      canvas.FillConvex(part, kObstacle);
    }
  }
  if (const auto& lidar = scenario.robot.lidar; lidar && !state.scan.empty()) {
    for (std::size_t i = 0; i < state.scan.size(); ++i) {
      const LidarBeam beam = BeamOf(*lidar, state.robot, static_cast<int>(i), state.scan[i]);
      canvas.Line(state.robot.Position(), beam.end, 1.0, beam.hit ? kBeam : kBeamMiss);
    }
  }
  if (layers.underRobots) layers.underRobots(canvas);
  const auto drawRobot = [&](const engine::Pose2& pose, double radius, engine::Colour colour) {
    canvas.FillCircle(pose.Position(), radius, colour);
    canvas.Line(pose.Position(),
                pose.Position() + radius * engine::Vec2{std::cos(pose.theta), std::sin(pose.theta)},
                std::max(1.5, radius * canvas.PixelsPerMetre() / 4), kBackground);
  };
  for (std::size_t k = 0; k < state.others.size() && k < scenario.otherRobots.size(); ++k) {
    drawRobot(state.others[k], scenario.otherRobots[k].robot.radius, kOtherRobot);
  }
  drawRobot(state.robot, scenario.robot.radius, kRobot);
}

LidarBeam BeamOf(const LidarSpec& lidar, const engine::Pose2& robot, int i, double range) {
  const double angle = robot.theta + lidar.Angle(i);
  const bool hit = std::isfinite(range);
  const double reach = hit ? range : lidar.range;
  return {robot.Position() + reach * engine::Vec2{std::cos(angle), std::sin(angle)}, hit};
}

std::vector<std::vector<engine::Vec2>> WorldParts(const engine::Shape& shape,
                                                  const engine::Pose2& pose) {
  std::vector<std::vector<engine::Vec2>> parts;
  if (const auto* polygon = std::get_if<engine::PolygonShape>(&shape)) {
    for (const auto& part : polygon->parts) {
      auto& world = parts.emplace_back();
      for (const engine::Vec2 p : part) world.push_back(engine::ToWorld(p, pose));
    }
  } else if (const auto* grid = std::get_if<engine::GridShape>(&shape)) {
    for (const engine::Rect& r : grid->grid->Rectangles()) {
      parts.push_back(
          {engine::ToWorld({r.minX, r.minY}, pose), engine::ToWorld({r.maxX, r.minY}, pose),
           engine::ToWorld({r.maxX, r.maxY}, pose), engine::ToWorld({r.minX, r.maxY}, pose)});
    }
  }
  return parts;
}

}  // namespace game
