// The world view: the plane under the panels, picking and dragging what is on it, and drawing
// the scene, the run and what the planner thinks.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor.h"
#include "game/render/scene_figures.h"
#include "game/robot/brain.h"
#include "imgui_helpers.h"

namespace editor {

namespace {

// Where a brain draws its internals: ImGui's background list, in the world view's metres.
class WorldCanvas final : public game::BrainCanvas {
 public:
  WorldCanvas(ImDrawList* draw, const WorldView& view) : m_draw(draw), m_view(view) {}

  void Path(std::span<const engine::Vec2> points, engine::Colour colour,
            double widthPixels) override {
    std::vector<ImVec2> pixels;
    for (const engine::Vec2 p : points) pixels.push_back(Im(m_view.ToScreen(p)));
    m_draw->AddPolyline(pixels.data(), static_cast<int>(pixels.size()), Colour(colour, colour.a), 0,
                        static_cast<float>(widthPixels));
  }

  void Circle(engine::Vec2 centre, double radius, engine::Colour colour,
              double widthPixels) override {
    m_draw->AddCircle(Im(m_view.ToScreen(centre)),
                      static_cast<float>(radius * m_view.pixelsPerMetre), Colour(colour, colour.a),
                      48, static_cast<float>(widthPixels));
  }

 private:
  ImDrawList* m_draw;
  const WorldView& m_view;
};

}  // namespace

engine::Vec2 WorldView::ToScreen(engine::Vec2 m) const {
  return {viewportMin.x + viewportSize.x / 2 + (m.x - centre.x) * pixelsPerMetre,
          viewportMin.y + viewportSize.y / 2 - (m.y - centre.y) * pixelsPerMetre};
}

engine::Vec2 WorldView::ToWorld(engine::Vec2 p) const {
  return {centre.x + (p.x - viewportMin.x - viewportSize.x / 2) / pixelsPerMetre,
          centre.y - (p.y - viewportMin.y - viewportSize.y / 2) / pixelsPerMetre};
}

void WorldView::ZoomAt(engine::Vec2 pixels, double factor) {
  const engine::Vec2 before = ToWorld(pixels);
  pixelsPerMetre = std::clamp(pixelsPerMetre * factor, 5.0, 5000.0);
  const engine::Vec2 after = ToWorld(pixels);
  centre = centre + (before - after);
}

void Editor::FitView() {
  const game::WorldBox box = game::SceneBox(m_document.Scenario());
  m_view.centre = {(box.minX + box.maxX) / 2, (box.minY + box.maxY) / 2};
  m_view.pixelsPerMetre = std::min(m_view.viewportSize.x / (box.maxX - box.minX),
                                   m_view.viewportSize.y / (box.maxY - box.minY));
}

void Editor::HandleWorldInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const engine::Vec2 mouse = Vec(io.MousePos);
  const bool inViewport =
      mouse.x >= m_view.viewportMin.x && mouse.x < m_view.viewportMin.x + m_view.viewportSize.x &&
      mouse.y >= m_view.viewportMin.y && mouse.y < m_view.viewportMin.y + m_view.viewportSize.y;
  if (!io.WantCaptureMouse && inViewport) {
    if (io.MouseWheel != 0.0f) m_view.ZoomAt(mouse, std::pow(1.15, io.MouseWheel));
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      m_drag = DragTarget::Pan;
    }
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && m_polygonDraft) {
      m_polygonDraft->push_back(m_view.ToWorld(mouse));  // a vertex of the polygon being drawn
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !m_playback.Watching()) {
      const game::Scenario& scenario = m_document.Scenario();
      const engine::Vec2 world = m_view.ToWorld(mouse);
      const double grab = 4.0 / m_view.pixelsPerMetre;
      m_drag = DragTarget::None;
      // A waypoint or a vertex of the selected obstacle, where it stands now, comes first.
      std::optional<std::size_t> vertex, waypoint;
      if (m_selected && *m_selected < scenario.obstacles.size()) {
        const game::ObstacleSpec& obstacle = scenario.obstacles[*m_selected];
        if (const auto& path = obstacle.motion.Path()) {
          for (std::size_t i = 0; i < path->points.size(); ++i) {
            if (engine::Distance(world, path->points[i]) < 2 * grab) waypoint = i;
          }
        }
        if (const auto* polygon = std::get_if<game::PolygonSpec>(&obstacle.description)) {
          const engine::Pose2 pose = m_playback.Obstacles()[*m_selected];
          for (std::size_t i = 0; i < polygon->points.size(); ++i) {
            if (engine::Distance(world, engine::ToWorld(polygon->points[i], pose)) < 2 * grab) {
              vertex = i;
            }
          }
        }
      }
      const auto poses = m_playback.Obstacles();
      std::optional<std::size_t> hit;
      double best = INFINITY;
      for (std::size_t k = 0; k < poses.size(); ++k) {
        const double gap = engine::ShapeDistance(world, 0.0, scenario.obstacles[k].shape, poses[k],
                                                 engine::DistanceMode::Surface);
        if (gap < grab && gap < best) {
          best = gap;
          hit = k;
        }
      }
      const double robotReach = scenario.robot.radius + grab;
      if (waypoint) {
        m_vertex = *waypoint;
        m_drag = DragTarget::Waypoint;
      } else if (vertex) {
        m_vertex = *vertex;
        m_drag = DragTarget::Vertex;
      } else if (hit) {
        m_selected = hit;
        m_drag = DragTarget::Obstacle;
      } else {
        // The nearest start or goal within reach of the click, of any robot.
        m_selected.reset();
        double nearest = INFINITY;
        const auto consider = [&](engine::Vec2 at, double reach, DragTarget target,
                                  std::size_t index) {
          const double distance = engine::Distance(world, at);
          if (distance < reach && distance < nearest) {
            nearest = distance;
            m_drag = target;
            m_vertex = index;
          }
        };
        consider(scenario.goal.position, robotReach, DragTarget::Goal, 0);
        consider(scenario.robot.start.Position(), robotReach, DragTarget::Start, 0);
        for (std::size_t k = 0; k < scenario.otherRobots.size(); ++k) {
          const game::OtherRobot& other = scenario.otherRobots[k];
          const double reach = other.robot.radius + grab;
          consider(other.goal.position, reach, DragTarget::OtherGoal, k);
          consider(other.robot.start.Position(), reach, DragTarget::OtherStart, k);
        }
      }
      m_dragStartWorld = world;
      m_dragOffset = {};
    }
  }
  if (m_drag == DragTarget::Pan) {
    m_view.centre = m_view.centre -
                    (1.0 / m_view.pixelsPerMetre) * engine::Vec2{io.MouseDelta.x, -io.MouseDelta.y};
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
        !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
      m_drag = DragTarget::None;
    }
  } else if (m_drag != DragTarget::None) {
    m_dragOffset = m_view.ToWorld(mouse) - m_dragStartWorld;
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) CommitDrag();
  }
}

void Editor::CommitDrag() {
  const DragTarget target = m_drag;
  m_drag = DragTarget::None;
  if (m_dragOffset == engine::Vec2{}) return;
  const Document::Snapshot before = m_document.Current();
  Document::Snapshot next = before;
  game::Scenario& scenario = next.scenario;
  if (target == DragTarget::Vertex && m_selected) {
    // The vertex moves in the polygon's own frame; a polygon it would break stays as it was.
    auto& obstacle = scenario.obstacles[*m_selected];
    game::PolygonSpec polygon = std::get<game::PolygonSpec>(obstacle.description);
    const engine::Pose2 pose = obstacle.motion.PoseAt(m_playback.Time());
    const engine::Vec2 moved =
        engine::ToBody(engine::ToWorld(polygon.points[m_vertex], pose) + m_dragOffset, pose);
    polygon.points[m_vertex] = moved;
    auto made = game::MakeShape(polygon);
    if (const auto* problem = std::get_if<std::string>(&made)) {
      m_status = "cannot move that vertex: " + *problem;
      m_dragOffset = {};
      return;
    }
    obstacle.description = polygon;
    obstacle.shape = std::get<engine::Shape>(std::move(made));
  } else if (target == DragTarget::Waypoint && m_selected) {
    auto& obstacle = scenario.obstacles[*m_selected];
    game::WaypointPath path = *obstacle.motion.Path();
    path.points[m_vertex] = path.points[m_vertex] + m_dragOffset;
    if (const std::string problem = game::WaypointProblem(path); !problem.empty()) {
      m_status = "cannot move that waypoint: " + problem;
      m_dragOffset = {};
      return;
    }
    if (obstacle.agent) {
      // A linear agent's path is its start, then its goals.
      game::AgentSpec agent = *obstacle.agent;
      agent.start = path.points.front();
      agent.goals.assign(path.points.begin() + 1, path.points.end());
      obstacle = game::AgentObstacleSpec(std::move(agent));
    } else {
      obstacle.motion = game::Trajectory(std::move(path));
    }
  } else if (target == DragTarget::Obstacle && m_selected &&
             scenario.obstacles[*m_selected].agent) {
    // An agent moves its start; its goals stay where they are.
    auto& obstacle = scenario.obstacles[*m_selected];
    game::AgentSpec agent = *obstacle.agent;
    agent.start = agent.start + m_dragOffset;
    game::ObstacleSpec moved = game::AgentObstacleSpec(std::move(agent));
    if (const auto& path = moved.motion.Path(); path && !game::WaypointProblem(*path).empty()) {
      m_status = "cannot move that agent: " + game::WaypointProblem(*path);
      m_dragOffset = {};
      return;
    }
    obstacle = std::move(moved);
  } else if (target == DragTarget::Obstacle && m_selected) {
    auto& obstacle = scenario.obstacles[*m_selected];
    if (!obstacle.motion.Moves()) {
      // A standing obstacle moves its pose.
      engine::Pose2 pose = obstacle.motion.Fixed();
      pose.x += m_dragOffset.x;
      pose.y += m_dragOffset.y;
      obstacle.motion = game::Trajectory(pose);
    } else if (auto path = obstacle.motion.Path()) {
      // A path moves with all its waypoints.
      for (engine::Vec2& p : path->points) p = p + m_dragOffset;
      obstacle.motion = game::Trajectory(std::move(*path));
    } else {
      // The drag adds to the constant terms of both expressions.
      try {
        game::Expression x(ShiftExpression(obstacle.motion.X().Text(), m_dragOffset.x));
        game::Expression y(ShiftExpression(obstacle.motion.Y().Text(), m_dragOffset.y));
        obstacle.motion = game::Trajectory(std::move(x), std::move(y), obstacle.motion.Theta());
      } catch (const game::ExpressionError& error) {
        m_status = std::string("cannot move this obstacle: ") + error.what();
        return;
      }
    }
    m_draftFor.reset();
  } else if (target == DragTarget::Start) {
    scenario.robot.start.x += m_dragOffset.x;
    scenario.robot.start.y += m_dragOffset.y;
  } else if (target == DragTarget::Goal) {
    scenario.goal.position = scenario.goal.position + m_dragOffset;
  } else if (target == DragTarget::OtherStart && m_vertex < scenario.otherRobots.size()) {
    game::RobotSpec& robot = scenario.otherRobots[m_vertex].robot;
    robot.start.x += m_dragOffset.x;
    robot.start.y += m_dragOffset.y;
  } else if (target == DragTarget::OtherGoal && m_vertex < scenario.otherRobots.size()) {
    game::GoalSpec& goal = scenario.otherRobots[m_vertex].goal;
    goal.position = goal.position + m_dragOffset;
  }
  m_dragOffset = {};
  Commit(before, std::move(next));
}

void Editor::DrawWorld() {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const WorldView& v = m_view;
  const game::Scenario& scenario = m_document.Scenario();
  const engine::Vec2 lo = v.viewportMin;
  const engine::Vec2 hi = v.viewportMin + v.viewportSize;
  draw->PushClipRect(Im(lo), Im(hi), true);

  // Metric grid: 1, 2 or 5 x 10^k m, about one line per 80 px, labelled.
  const double raw = 80.0 / v.pixelsPerMetre;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw <= power       ? power
                      : raw <= 2 * power ? 2 * power
                      : raw <= 5 * power ? 5 * power
                                         : 10 * power;
  const engine::Vec2 worldLo = v.ToWorld({lo.x, hi.y});
  const engine::Vec2 worldHi = v.ToWorld({hi.x, lo.y});
  char label[32];
  for (double x = std::ceil(worldLo.x / step) * step; x <= worldHi.x; x += step) {
    const float px = static_cast<float>(v.ToScreen({x, 0}).x);
    draw->AddLine({px, static_cast<float>(lo.y)}, {px, static_cast<float>(hi.y)},
                  IM_COL32(225, 225, 225, 255));
    std::snprintf(label, sizeof label, "%g", std::abs(x) < step / 2 ? 0.0 : x);
    draw->AddText({px + 2, static_cast<float>(hi.y) - 16}, IM_COL32(90, 90, 90, 255), label);
  }
  for (double y = std::ceil(worldLo.y / step) * step; y <= worldHi.y; y += step) {
    const float py = static_cast<float>(v.ToScreen({0, y}).y);
    draw->AddLine({static_cast<float>(lo.x), py}, {static_cast<float>(hi.x), py},
                  IM_COL32(225, 225, 225, 255));
    std::snprintf(label, sizeof label, "%g", std::abs(y) < step / 2 ? 0.0 : y);
    draw->AddText({static_cast<float>(lo.x) + 3, py - 16}, IM_COL32(90, 90, 90, 255), label);
  }

  const float ppm = static_cast<float>(v.pixelsPerMetre);
  const float robotRadius = static_cast<float>(scenario.robot.radius) * ppm;
  // The map, behind everything else: its merged rectangles of occupied cells.
  if (scenario.map) {
    for (const auto& part :
         game::WorldParts(game::MapShape(*scenario.map), scenario.map->loaded.origin)) {
      std::vector<ImVec2> pixels;
      for (const engine::Vec2 p : part) pixels.push_back(Im(v.ToScreen(p)));
      draw->AddConvexPolyFilled(pixels.data(), static_cast<int>(pixels.size()),
                                Colour(game::palette::kWall));
    }
  }
  // Each obstacle's trajectory over the whole scenario, faint.
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    const auto& motion = scenario.obstacles[k].motion;
    if (!motion.Moves()) continue;
    const engine::Vec2 shift =
        (m_drag == DragTarget::Obstacle && m_selected == k) ? m_dragOffset : engine::Vec2{};
    std::vector<ImVec2> points;
    for (double t = 0.0; t <= scenario.duration + 1e-9; t += 0.05) {
      points.push_back(Im(v.ToScreen(motion.At(t) + shift)));
    }
    draw->AddPolyline(points.data(), static_cast<int>(points.size()),
                      Colour(game::palette::kObstacle, 60), 0, 1.0f);
  }

  const engine::Vec2 startShift = m_drag == DragTarget::Start ? m_dragOffset : engine::Vec2{};
  const engine::Vec2 goalShift = m_drag == DragTarget::Goal ? m_dragOffset : engine::Vec2{};
  const engine::Vec2 goal = scenario.goal.position + goalShift;
  draw->AddCircleFilled(Im(v.ToScreen(goal)), robotRadius, Colour(game::palette::kGoal), 32);
  draw->AddCircle(Im(v.ToScreen(goal)),
                  std::max(1.0f, static_cast<float>(scenario.goal.tolerance) * ppm),
                  IM_COL32(0, 90, 0, 255), 32, 1.0f);

  // The state shown: the live run, or a recording being watched.
  const std::vector<engine::Vec2> trail = m_playback.Trail();
  const std::vector<engine::Pose2> obstacles = m_playback.Obstacles();
  const engine::Pose2 robot = m_playback.RobotPose();
  if (const auto& lidar = scenario.robot.lidar) {
    const std::vector<double> scan = m_playback.Scan();
    const ImVec2 from = Im(v.ToScreen(robot.Position()));
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const game::LidarBeam beam = game::BeamOf(*lidar, robot, static_cast<int>(i), scan[i]);
      draw->AddLine(from, Im(v.ToScreen(beam.end)),
                    Colour(beam.hit ? game::palette::kBeam : game::palette::kBeamMiss), 1.0f);
    }
  }
  std::vector<ImVec2> trailPixels;
  for (const engine::Vec2 p : trail) trailPixels.push_back(Im(v.ToScreen(p)));
  draw->AddPolyline(trailPixels.data(), static_cast<int>(trailPixels.size()),
                    Colour(game::palette::kPath), 0, 2.0f);
  draw->AddCircleFilled(Im(v.ToScreen(scenario.robot.start.Position() + startShift)), robotRadius,
                        Colour(game::palette::kStart), 32);
  for (std::size_t k = 0; k < obstacles.size() && k < scenario.obstacles.size(); ++k) {
    engine::Pose2 pose = obstacles[k];
    if (m_drag == DragTarget::Obstacle && m_selected == k) {
      pose.x += m_dragOffset.x;
      pose.y += m_dragOffset.y;
    }
    const engine::Shape& shape = scenario.obstacles[k].shape;
    const ImU32 colour =
        Colour(scenario.obstacles[k].agent ? game::palette::kAgent : game::palette::kObstacle);
    if (std::holds_alternative<engine::CircleShape>(shape)) {
      const ImVec2 centre = Im(v.ToScreen(pose.Position()));
      const float radius = static_cast<float>(engine::BoundingRadius(shape)) * ppm;
      draw->AddCircleFilled(centre, radius, colour, 32);
      if (m_selected == k) draw->AddCircle(centre, radius + 3, IM_COL32(0, 0, 0, 255), 32, 2.0f);
      continue;
    }
    for (const auto& part : game::WorldParts(shape, pose)) {
      std::vector<ImVec2> pixels;
      for (const engine::Vec2 p : part) pixels.push_back(Im(v.ToScreen(p)));
      // ImGui fills clockwise on screen: world counter-clockwise is that with y flipped.
      draw->AddConvexPolyFilled(pixels.data(), static_cast<int>(pixels.size()), colour);
    }
    if (m_selected == k) {
      std::vector<ImVec2> outline;
      for (const engine::Vec2 p : std::get<engine::PolygonShape>(shape).outline) {
        outline.push_back(Im(v.ToScreen(engine::ToWorld(p, pose))));
      }
      draw->AddPolyline(outline.data(), static_cast<int>(outline.size()), IM_COL32(0, 0, 0, 255),
                        ImDrawFlags_Closed, 2.0f);
    }
  }

  // The polygon being drawn, and the selected polygon's vertices as handles.
  if (m_polygonDraft && !m_polygonDraft->empty()) {
    std::vector<ImVec2> points;
    for (const engine::Vec2 p : *m_polygonDraft) points.push_back(Im(v.ToScreen(p)));
    points.push_back(Im(Vec(ImGui::GetIO().MousePos)));
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(0, 0, 0, 255), 0,
                      1.5f);
  }
  if (m_selected && *m_selected < scenario.obstacles.size()) {
    // The selected obstacle's waypoints: the path through them and a handle at each.
    if (const auto& path = scenario.obstacles[*m_selected].motion.Path()) {
      std::vector<ImVec2> points;
      for (std::size_t i = 0; i < path->points.size(); ++i) {
        engine::Vec2 p = path->points[i];
        if (m_drag == DragTarget::Waypoint && m_vertex == i) p = p + m_dragOffset;
        if (m_drag == DragTarget::Obstacle) p = p + m_dragOffset;
        points.push_back(Im(v.ToScreen(p)));
      }
      const ImU32 dark = Colour(game::palette::kObstacle, 200);
      draw->AddPolyline(points.data(), static_cast<int>(points.size()), dark,
                        path->mode == game::WaypointPath::Mode::Loop ? ImDrawFlags_Closed : 0,
                        1.5f);
      for (const ImVec2 p : points) draw->AddCircle(p, 5.0f, dark, 12, 2.0f);
    }
    if (const auto* polygon =
            std::get_if<game::PolygonSpec>(&scenario.obstacles[*m_selected].description)) {
      for (std::size_t i = 0; i < polygon->points.size(); ++i) {
        engine::Vec2 p = engine::ToWorld(polygon->points[i], obstacles[*m_selected]);
        if (m_drag == DragTarget::Vertex && m_vertex == i) p = p + m_dragOffset;
        draw->AddCircleFilled(Im(v.ToScreen(p)), 4.0f, IM_COL32(0, 0, 0, 255), 12);
      }
    }
  }

  // What the planner thought at its last decision (D-Bug0: the rollouts of its last
  // optimisation), drawn by its brain.
  if (!m_playback.Watching()) {
    WorldCanvas canvas(draw, v);
    m_playback.Simulation().BrainOf(m_playback.Robot()).Draw(canvas, robot);
  }

  // A robot and its heading, a white line from its centre to its rim.
  const auto drawRobot = [&](const engine::Pose2& pose, float radius, engine::Colour colour) {
    const ImVec2 centre = Im(v.ToScreen(pose.Position()));
    draw->AddCircleFilled(centre, radius, Colour(colour), 32);
    const ImVec2 nose{centre.x + radius * static_cast<float>(std::cos(pose.theta)),
                      centre.y - radius * static_cast<float>(std::sin(pose.theta))};
    draw->AddLine(centre, nose, IM_COL32(255, 255, 255, 255), std::max(1.5f, radius / 4));
  };
  // The other robots: goal, start, path so far and where each is, in their own colour.
  const std::vector<engine::Pose2> others = m_playback.OtherRobots();
  const std::vector<std::vector<engine::Vec2>> otherTrails = m_playback.OtherTrails();
  for (std::size_t k = 0; k < scenario.otherRobots.size(); ++k) {
    const game::OtherRobot& other = scenario.otherRobots[k];
    const float radius = static_cast<float>(other.robot.radius) * ppm;
    const auto shift = [&](DragTarget target) {
      return m_drag == target && m_vertex == k ? m_dragOffset : engine::Vec2{};
    };
    draw->AddCircleFilled(Im(v.ToScreen(other.goal.position + shift(DragTarget::OtherGoal))),
                          radius, Colour(game::palette::kGoal), 32);
    draw->AddCircleFilled(
        Im(v.ToScreen(other.robot.start.Position() + shift(DragTarget::OtherStart))), radius,
        Colour(game::palette::kStart), 32);
    if (k < otherTrails.size()) {
      std::vector<ImVec2> pixels;
      for (const engine::Vec2 p : otherTrails[k]) pixels.push_back(Im(v.ToScreen(p)));
      draw->AddPolyline(pixels.data(), static_cast<int>(pixels.size()),
                        Colour(game::palette::kPath), 0, 2.0f);
    }
    if (k < others.size()) drawRobot(others[k], radius, game::palette::kOtherRobot);
  }

  drawRobot(robot, robotRadius, game::palette::kRobot);
  draw->PopClipRect();
}

}  // namespace editor
