// The world view: the plane under the panels, picking and dragging what is on it, and drawing
// the scene, the run and what the planner thinks.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor.h"
#include "game/render/scene_drawing.h"
#include "game/render/scene_figures.h"
#include "game/robot/brain.h"
#include "imgui_helpers.h"

namespace editor {

namespace {

// The scene renderer's canvas in the editor (and where a brain draws its internals): ImGui's
// background list, in the world view's metres.
class WorldCanvas final : public game::SceneCanvas {
 public:
  WorldCanvas(ImDrawList* draw, const WorldView& view) : m_draw(draw), m_view(view) {}

  void FillCircle(engine::Vec2 centre, double radius, engine::Colour colour) override {
    m_draw->AddCircleFilled(Im(m_view.ToScreen(centre)), Pixels(radius), Colour(colour, colour.a),
                            32);
  }
  void FillConvex(std::span<const engine::Vec2> vertices, engine::Colour colour) override {
    const std::vector<ImVec2> pixels = Screen(vertices);
    // ImGui fills clockwise on screen: world counter-clockwise is that with y flipped.
    m_draw->AddConvexPolyFilled(pixels.data(), static_cast<int>(pixels.size()),
                                Colour(colour, colour.a));
  }
  void Line(engine::Vec2 from, engine::Vec2 to, double widthPixels,
            engine::Colour colour) override {
    m_draw->AddLine(Im(m_view.ToScreen(from)), Im(m_view.ToScreen(to)), Colour(colour, colour.a),
                    static_cast<float>(widthPixels));
  }
  void Path(std::span<const engine::Vec2> points, engine::Colour colour,
            double widthPixels) override {
    const std::vector<ImVec2> pixels = Screen(points);
    m_draw->AddPolyline(pixels.data(), static_cast<int>(pixels.size()), Colour(colour, colour.a), 0,
                        static_cast<float>(widthPixels));
  }
  void Circle(engine::Vec2 centre, double radius, engine::Colour colour,
              double widthPixels) override {
    m_draw->AddCircle(Im(m_view.ToScreen(centre)), Pixels(radius), Colour(colour, colour.a), 48,
                      static_cast<float>(widthPixels));
  }
  engine::Vec2 ToPixel(engine::Vec2 metres) const override { return m_view.ToScreen(metres); }
  double PixelsPerMetre() const override { return m_view.pixelsPerMetre; }

 private:
  float Pixels(double metres) const { return static_cast<float>(metres * m_view.pixelsPerMetre); }
  std::vector<ImVec2> Screen(std::span<const engine::Vec2> points) const {
    std::vector<ImVec2> pixels;
    pixels.reserve(points.size());
    for (const engine::Vec2 p : points) pixels.push_back(Im(m_view.ToScreen(p)));
    return pixels;
  }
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
    } else if (const game::WaypointPath* shown = obstacle.motion.Path()) {
      // A path moves with all its waypoints.
      game::WaypointPath path = *shown;
      for (engine::Vec2& p : path.points) p = p + m_dragOffset;
      obstacle.motion = game::Trajectory(std::move(path));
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

  // The state shown: the live run, or a recording being watched; what is being dragged where
  // the drag has it.
  const std::vector<engine::Vec2> trail = m_playback.Trail();
  const std::vector<double> scan = m_playback.Scan();
  const std::vector<std::vector<engine::Vec2>> otherTrails = m_playback.OtherTrails();
  const std::vector<engine::Vec2> globalPath = m_playback.GlobalPath();
  game::SceneState state;
  state.time = m_playback.Time();
  state.robot = m_playback.RobotPose();
  state.path = trail;
  state.obstacles = m_playback.Obstacles();
  state.present = m_playback.ObstaclesPresent();
  state.trails = m_playback.AgentTrails();
  state.globalPath = globalPath;
  state.subGoal = m_playback.SubGoal();
  state.scan = scan;
  state.others = m_playback.OtherRobots();
  for (const auto& path : otherTrails) state.otherPaths.emplace_back(path);
  if (m_drag == DragTarget::Obstacle && m_selected && *m_selected < state.obstacles.size()) {
    state.obstacles[*m_selected].x += m_dragOffset.x;
    state.obstacles[*m_selected].y += m_dragOffset.y;
  }
  game::SceneMarks marks = game::MarksOf(scenario);
  if (m_drag == DragTarget::Start) marks.start = marks.start + m_dragOffset;
  if (m_drag == DragTarget::Goal) marks.goal = marks.goal + m_dragOffset;
  if (m_drag == DragTarget::OtherStart && m_vertex < marks.otherStarts.size()) {
    marks.otherStarts[m_vertex] = marks.otherStarts[m_vertex] + m_dragOffset;
  }
  if (m_drag == DragTarget::OtherGoal && m_vertex < marks.otherGoals.size()) {
    marks.otherGoals[m_vertex] = marks.otherGoals[m_vertex] + m_dragOffset;
  }

  constexpr engine::Colour kHandle{0, 0, 0};
  game::SceneLayers layers;
  layers.underObstacles = [&](game::SceneCanvas& canvas) {
    // Each obstacle's trajectory over the whole scenario, faint.
    for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
      const auto& motion = scenario.obstacles[k].motion;
      if (!motion.Moves()) continue;
      const engine::Vec2 shift =
          (m_drag == DragTarget::Obstacle && m_selected == k) ? m_dragOffset : engine::Vec2{};
      std::vector<engine::Vec2> points;
      for (double t = 0.0; t <= scenario.duration + 1e-9; t += 0.05) {
        if (motion.PresentAt(t)) points.push_back(motion.At(t) + shift);
      }
      engine::Colour faint = game::palette::kObstacle;
      faint.a = 60;
      canvas.Path(points, faint, 1.0);
    }
    // The goal's tolerance, at least a pixel.
    canvas.Circle(marks.goal, std::max(1.0 / v.pixelsPerMetre, scenario.goal.tolerance), {0, 90, 0},
                  1.0);
  };
  layers.underRobots = [&](game::SceneCanvas& canvas) {
    const double pixel = 1.0 / v.pixelsPerMetre;
    // The selected obstacle's outline, its waypoints (the path through them and a handle at
    // each) and its polygon's vertices as handles.
    if (m_selected && *m_selected < scenario.obstacles.size() &&
        *m_selected < state.obstacles.size()) {
      const game::ObstacleSpec& obstacle = scenario.obstacles[*m_selected];
      const engine::Pose2 pose = state.obstacles[*m_selected];
      if (std::holds_alternative<engine::CircleShape>(obstacle.shape)) {
        canvas.Circle(pose.Position(), engine::BoundingRadius(obstacle.shape) + 3 * pixel, kHandle,
                      2.0);
      } else if (const auto* shape = std::get_if<engine::PolygonShape>(&obstacle.shape)) {
        std::vector<engine::Vec2> outline;
        for (const engine::Vec2 p : shape->outline) outline.push_back(engine::ToWorld(p, pose));
        if (!outline.empty()) outline.push_back(outline.front());
        canvas.Path(outline, kHandle, 2.0);
      }
      if (const auto& path = obstacle.motion.Path()) {
        std::vector<engine::Vec2> points;
        for (std::size_t i = 0; i < path->points.size(); ++i) {
          engine::Vec2 p = path->points[i];
          if (m_drag == DragTarget::Waypoint && m_vertex == i) p = p + m_dragOffset;
          if (m_drag == DragTarget::Obstacle) p = p + m_dragOffset;
          points.push_back(p);
        }
        engine::Colour dark = game::palette::kObstacle;
        dark.a = 200;
        for (const engine::Vec2 p : points) canvas.Circle(p, 5 * pixel, dark, 2.0);
        if (path->mode == game::WaypointPath::Mode::Loop && !points.empty()) {
          points.push_back(points.front());
        }
        canvas.Path(points, dark, 1.5);
      }
      if (const auto* polygon = std::get_if<game::PolygonSpec>(&obstacle.description)) {
        const engine::Pose2 standing = m_playback.Obstacles()[*m_selected];
        for (std::size_t i = 0; i < polygon->points.size(); ++i) {
          engine::Vec2 p = engine::ToWorld(polygon->points[i], standing);
          if (m_drag == DragTarget::Vertex && m_vertex == i) p = p + m_dragOffset;
          canvas.FillCircle(p, 4 * pixel, kHandle);
        }
      }
    }
    // The polygon being drawn, to the mouse.
    if (m_polygonDraft && !m_polygonDraft->empty()) {
      std::vector<engine::Vec2> points = *m_polygonDraft;
      points.push_back(v.ToWorld(Vec(ImGui::GetIO().MousePos)));
      canvas.Path(points, kHandle, 1.5);
    }
    // What the planner thought at its last decision (D-Bug0: the rollouts of its last
    // optimisation), drawn by its brain.
    if (!m_playback.Watching()) {
      m_playback.Simulation().BrainOf(m_playback.Robot()).Draw(canvas, state.robot);
    }
  };
  WorldCanvas canvas(draw, v);
  game::DrawScene(canvas, scenario, marks, state, layers);
  draw->PopClipRect();
}

}  // namespace editor
