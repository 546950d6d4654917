// The inspector: the selected obstacle, the planner and every one of its settings (read off
// the settings tables), the robot and the goal. Each edit is one undo step.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "editor.h"
#include "engine/input_error.h"
#include "game/planners/planner.h"
#include "game/scenario/limits.h"
#include "imgui_helpers.h"

namespace editor {

namespace {

// A widget for one setting, as its table describes it. Returns true when the user finished an
// edit that the table accepts; an edit it refuses leaves the value and says why in problem.
bool SettingWidget(const game::SettingsBlock& block, const game::SettingSpec& spec,
                   game::PlannerSettings& settings, std::string& problem) {
  const std::string key = block.path + "." + spec.key;
  const std::string label = spec.key + "##" + key;
  game::SettingValue value = settings.Value(key);
  bool edited = false;
  switch (spec.type) {
    case game::SettingType::Real:
      ImGui::InputDouble(label.c_str(), &std::get<double>(value), 0.0, 0.0, "%.6g");
      edited = ImGui::IsItemDeactivatedAfterEdit();
      break;
    case game::SettingType::Integer:
      ImGui::InputScalar(label.c_str(), ImGuiDataType_S64, &std::get<std::int64_t>(value));
      edited = ImGui::IsItemDeactivatedAfterEdit();
      break;
    case game::SettingType::Seed:
      ImGui::InputScalar(label.c_str(), ImGuiDataType_U64, &std::get<std::uint64_t>(value));
      edited = ImGui::IsItemDeactivatedAfterEdit();
      break;
    case game::SettingType::Choice: {
      const std::string current = std::get<std::string>(value);
      if (ImGui::BeginCombo(label.c_str(), current.c_str())) {
        for (const std::string& choice : spec.choices) {
          if (ImGui::Selectable(choice.c_str(), choice == current) && choice != current) {
            value = choice;
            edited = true;
          }
        }
        ImGui::EndCombo();
      }
      break;
    }
    case game::SettingType::Interval: {
      game::Bounds& bounds = std::get<game::Bounds>(value);
      double pair[2] = {bounds.lower, bounds.upper};
      ImGui::InputScalarN(label.c_str(), ImGuiDataType_Double, pair, 2, nullptr, nullptr, "%.6g");
      edited = ImGui::IsItemDeactivatedAfterEdit();
      bounds = {pair[0], pair[1]};
      break;
    }
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s", key.c_str(), spec.help.c_str());
  if (!edited || value == settings.Value(key)) return false;
  if (const auto refused = settings.Set(key, value)) {
    problem = key + ": " + *refused;
    return false;
  }
  problem.clear();
  return true;
}

}  // namespace

bool Editor::NumberField(const std::string& label, double& value, double lo, double hi) {
  double edited = value;
  ImGui::InputDouble(label.c_str(), &edited, 0.0, 0.0, "%.6g");
  RememberWidget(label);
  if (!ImGui::IsItemDeactivatedAfterEdit() || !std::isfinite(edited)) return false;
  value = std::clamp(edited, lo, hi);
  return true;
}

// An agent's fields; an edit that makes no agent (a linear one's goal on its start) is refused
// with its reason.
void Editor::DrawAgentFields(game::Scenario& scenario, bool& changed) {
  // Whether anything changed is the agent compared with what it was, below.
  auto number = [&](const std::string& label, double& value, double lo, double hi) {
    NumberField(label, value, lo, hi);
  };
  game::ObstacleSpec& obstacle = scenario.obstacles[*m_selected];
  game::AgentSpec agent = *obstacle.agent;
  ImGui::Text("%s: %s", scenario.ObstacleName(*m_selected).c_str(), agent.behaviour.c_str());
  if (ImGui::BeginCombo("behaviour", agent.behaviour.c_str())) {
    for (const std::string& name : game::AgentBehaviourNames()) {
      // Only a recorded person (one with a track) is replayed; one that walks instead walks
      // from where their track starts to where it ends.
      const game::AgentBehaviourDescriptor& behaviour = *game::FindAgentBehaviour(name);
      if (behaviour.tracked && !agent.track) continue;
      if (ImGui::Selectable(name.c_str(), name == agent.behaviour) && name != agent.behaviour) {
        agent.behaviour = name;
        agent.parameters = game::ParameterValues(behaviour.parameters);
        if (!behaviour.tracked) agent.track.reset();
      }
    }
    ImGui::EndCombo();
  }
  RememberWidget("behaviour");
  number("radius", agent.radius, game::kMinSize, game::kMaxMagnitude);
  number("preferred speed", agent.preferredSpeed, game::kMinSize, game::kMaxPathSpeed);
  if (agent.track) {
    // Where a recorded person goes is their recording's.
    ImGui::Text("track: %zu samples, t = %.2f s to %.2f s", agent.track->times.size(),
                agent.track->times.front(), agent.track->times.back());
    ImGui::Checkbox("sees robot", &agent.seesRobot);
    RememberWidget("sees robot");
  } else {
    DrawWalkFields(agent);
  }
  if (agent == *obstacle.agent) return;
  game::ObstacleSpec rebuilt = game::AgentObstacleSpec(std::move(agent));
  if (const auto& path = rebuilt.motion.Path()) {
    if (const std::string problem = game::WaypointProblem(*path); !problem.empty()) {
      m_status = "not an agent's path: " + problem;
      return;
    }
  }
  obstacle = std::move(rebuilt);
  changed = true;
}

void Editor::DrawWalkFields(game::AgentSpec& agent) {
  auto number = [&](const std::string& label, double& value, double lo, double hi) {
    NumberField(label, value, lo, hi);
  };
  number("start x", agent.start.x, -game::kMaxMagnitude, game::kMaxMagnitude);
  number("start y", agent.start.y, -game::kMaxMagnitude, game::kMaxMagnitude);
  for (const auto& [label, flag] :
       {std::pair{"sees robot", &agent.seesRobot}, {"loop", &agent.loop}}) {
    ImGui::Checkbox(label, flag);
    RememberWidget(label);
  }
  for (std::size_t i = 0; i < agent.goals.size(); ++i) {
    const std::string x = "goal " + std::to_string(i + 1) + " x";
    const std::string y = "goal " + std::to_string(i + 1) + " y";
    number(x.c_str(), agent.goals[i].x, -game::kMaxMagnitude, game::kMaxMagnitude);
    number(y.c_str(), agent.goals[i].y, -game::kMaxMagnitude, game::kMaxMagnitude);
  }
  // A new goal a metre on along x from the last.
  if (ImGui::Button("add goal")) agent.goals.push_back(agent.goals.back() + engine::Vec2{1.0, 0.0});
  RememberWidget("add goal");
  ImGui::SameLine();
  if (ImGui::Button("remove goal") && agent.goals.size() > 1) agent.goals.pop_back();
  RememberWidget("remove goal");
}

// The robots after the first: each one's start, goal and planner (its own, or the run's);
// dragging their starts and goals in the view moves them too.
void Editor::DrawRobotsPanel(game::Scenario& scenario, bool& changed) {
  auto number = [&](const std::string& label, double& value, double lo, double hi) {
    if (NumberField(label, value, lo, hi)) changed = true;
  };
  if (ImGui::Button("Add robot")) {
    // Another of the first robot's build at the view's centre, its goal a metre along x.
    game::OtherRobot robot{scenario.robot, scenario.goal, std::nullopt};
    robot.robot.start = {m_view.centre.x, m_view.centre.y, 0.0};
    robot.goal.position = m_view.centre + engine::Vec2{1.0, 0.0};
    scenario.otherRobots.push_back(robot);
    changed = true;
  }
  RememberWidget("Add robot");
  for (std::size_t k = 0; k < scenario.otherRobots.size(); ++k) {
    game::OtherRobot& other = scenario.otherRobots[k];
    const std::string name = "robot " + std::to_string(k + 2);
    ImGui::Separator();
    ImGui::TextUnformatted(name.c_str());
    number(name + " start x", other.robot.start.x, -game::kMaxMagnitude, game::kMaxMagnitude);
    number(name + " start y", other.robot.start.y, -game::kMaxMagnitude, game::kMaxMagnitude);
    number(name + " goal x", other.goal.position.x, -game::kMaxMagnitude, game::kMaxMagnitude);
    number(name + " goal y", other.goal.position.y, -game::kMaxMagnitude, game::kMaxMagnitude);
    const std::string label = name + " planner";
    const std::string shown = other.planner.value_or("(the run's)");
    if (ImGui::BeginCombo(label.c_str(), shown.c_str())) {
      if (ImGui::Selectable("(the run's)", !other.planner) && other.planner) {
        other.planner.reset();
        changed = true;
      }
      for (const std::string& planner : game::PlannerNames()) {
        if (ImGui::Selectable(planner.c_str(), other.planner == planner) &&
            other.planner != planner) {
          other.planner = planner;
          changed = true;
        }
      }
      ImGui::EndCombo();
    }
    RememberWidget(label);
    const std::string remove = "remove " + name;
    if (ImGui::Button(remove.c_str())) {
      scenario.otherRobots.erase(scenario.otherRobots.begin() + static_cast<std::ptrdiff_t>(k));
      changed = true;
      break;
    }
    RememberWidget(remove);
  }
}

void Editor::DrawInspector() {
  const engine::Vec2 size = m_window->Size();
  ImGui::SetNextWindowPos({static_cast<float>(size.x) - kInspectorWidth, kMenuHeight});
  ImGui::SetNextWindowSize({kInspectorWidth, static_cast<float>(size.y) - kMenuHeight});
  ImGui::Begin("Inspector", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  Document::Snapshot next = m_document.Current();
  game::Scenario& scenario = next.scenario;
  bool changed = false;
  // A numeric field that commits one undo step when the user is done with it.
  auto number = [&](const char* label, double& value, double lo, double hi) {
    if (NumberField(label, value, lo, hi)) changed = true;
  };
  ImGui::BeginDisabled(m_playback.Watching());

  if (ImGui::CollapsingHeader("Obstacles", ImGuiTreeNodeFlags_DefaultOpen)) {
    const engine::Vec2 at = m_view.centre;
    auto add = [&](game::ShapeSpec description, game::Trajectory motion) {
      game::ObstacleSpec obstacle{description,
                                  std::get<engine::Shape>(game::MakeShape(description)),
                                  std::move(motion),
                                  {}};
      // Before the agents, which come after every obstacle (as a saved file reads back).
      const std::size_t at = scenario.ObstacleCount();
      scenario.obstacles.insert(scenario.obstacles.begin() + static_cast<std::ptrdiff_t>(at),
                                std::move(obstacle));
      m_selected = at;
      changed = true;
    };
    if (ImGui::Button("Add obstacle")) {
      add(game::CircleSpec{0.075},
          game::Trajectory(game::Expression(Decimal(at.x)), game::Expression(Decimal(at.y))));
    }
    RememberWidget("Add obstacle");
    ImGui::SameLine();
    if (ImGui::Button("Add box")) add(game::BoxSpec{0.5, 0.3}, game::Trajectory({at.x, at.y, 0.0}));
    RememberWidget("Add box");
    ImGui::SameLine();
    if (ImGui::Button("Add wall")) {
      add(game::WallSpec{{at.x - 0.5, at.y}, {at.x + 0.5, at.y}, 0.05},
          game::Trajectory(engine::Pose2{}));
    }
    RememberWidget("Add wall");
    if (!m_polygonDraft) {
      if (ImGui::Button("Draw polygon")) m_polygonDraft.emplace();
      RememberWidget("Draw polygon");
    } else {
      // Vertices come from clicks in the world view (world_view.cpp).
      ImGui::Text("polygon: %zu points; click to add", m_polygonDraft->size());
      if (ImGui::Button("Finish polygon")) {
        const game::PolygonSpec description{*m_polygonDraft};
        auto made = game::MakeShape(description);
        if (const auto* problem = std::get_if<std::string>(&made)) {
          m_status = "not a polygon: " + *problem;
        } else {
          add(description, game::Trajectory(engine::Pose2{}));
        }
        m_polygonDraft.reset();
      }
      RememberWidget("Finish polygon");
      ImGui::SameLine();
      if (ImGui::Button("Cancel polygon")) m_polygonDraft.reset();
    }
    ImGui::SameLine();
    if (ImGui::Button("Delete") && m_selected) {
      scenario.obstacles.erase(scenario.obstacles.begin() + static_cast<long>(*m_selected));
      m_selected.reset();
      m_draftFor.reset();
      changed = true;
    }
    if (ImGui::Button("Add agent")) {
      // An ORCA pedestrian walking two metres along x; agents come after every obstacle.
      game::AgentSpec agent;
      agent.start = at;
      agent.goals = {at + engine::Vec2{2.0, 0.0}};
      agent.behaviour = "orca";
      agent.parameters = game::ParameterValues(game::FindAgentBehaviour("orca")->parameters);
      scenario.obstacles.push_back(game::AgentObstacleSpec(std::move(agent)));
      m_selected = scenario.obstacles.size() - 1;
      changed = true;
    }
    RememberWidget("Add agent");
    if (m_selected && *m_selected < scenario.obstacles.size() &&
        scenario.obstacles[*m_selected].agent) {
      DrawAgentFields(scenario, changed);
    } else if (m_selected && *m_selected < scenario.obstacles.size()) {
      auto& obstacle = scenario.obstacles[*m_selected];
      // The shape's own numbers; an edit that makes no shape is refused with its reason.
      game::ShapeSpec description = obstacle.description;
      const char* kind = game::ShapeKindName(description);
      game::ForEachShapeNumber(description, number);
      if (const auto* polygon = std::get_if<game::PolygonSpec>(&description)) {
        ImGui::TextWrapped("%zu points: drag a vertex in the view to move it",
                           polygon->points.size());
      }
      if (changed) {
        auto made = game::MakeShape(description);
        if (const auto* problem = std::get_if<std::string>(&made)) {
          m_status = "not a shape: " + *problem;
          changed = false;
        } else {
          obstacle.description = description;
          obstacle.shape = std::get<engine::Shape>(std::move(made));
        }
      }
      ImGui::Text("obstacle %zu: %s", *m_selected + 1, kind);
      bool moves = obstacle.motion.Moves();
      if (ImGui::Checkbox("moves", &moves)) {
        // Moving keeps where it stands as constant expressions; standing keeps where it is now.
        const engine::Pose2 now = obstacle.motion.PoseAt(Time());
        obstacle.motion =
            moves ? game::Trajectory(
                        game::Expression(Decimal(now.x)), game::Expression(Decimal(now.y)),
                        now.theta != 0.0 ? std::optional(game::Expression(Decimal(now.theta)))
                                         : std::nullopt)
                  : game::Trajectory(now);
        m_draftFor.reset();
        changed = true;
      }
      RememberWidget("moves");
      if (!obstacle.motion.Moves()) {
        engine::Pose2 pose = obstacle.motion.Fixed();
        const engine::Pose2 was = pose;
        number("x", pose.x, -game::kMaxMagnitude, game::kMaxMagnitude);
        number("y", pose.y, -game::kMaxMagnitude, game::kMaxMagnitude);
        number("theta", pose.theta, -1e6, 1e6);
        // Turning by hand, 5 degrees a click.
        for (const auto& [label, turn] : {std::pair{"turn left", 5.0}, {"turn right", -5.0}}) {
          if (ImGui::Button(label)) {
            pose.theta = engine::WrapAngle(pose.theta + turn * std::numbers::pi / 180.0);
            changed = true;
          }
          RememberWidget(label);
          ImGui::SameLine();
        }
        ImGui::NewLine();
        if (pose != was) {
          pose.theta = engine::WrapAngle(pose.theta);
          obstacle.motion = game::Trajectory(pose);
        }
      } else if (const game::WaypointPath* shown = obstacle.motion.Path()) {
        // A path: its speed, mode and wait here; its waypoints are dragged in the view.
        const game::WaypointPath was = *shown;
        game::WaypointPath path = was;
        number("speed", path.speed, game::kMinSize, game::kMaxPathSpeed);
        number("wait", path.wait, 0.0, 1e6);
        if (ImGui::BeginCombo("mode", game::ModeName(path.mode))) {
          for (const auto mode : {game::WaypointPath::Mode::Once, game::WaypointPath::Mode::Loop,
                                  game::WaypointPath::Mode::PingPong}) {
            if (ImGui::Selectable(game::ModeName(mode), mode == path.mode)) path.mode = mode;
          }
          ImGui::EndCombo();
        }
        RememberWidget("mode");
        ImGui::Text("%zu waypoints (drag them in the view)", path.points.size());
        // A new waypoint a metre on from the last, in the last leg's direction.
        if (ImGui::Button("add waypoint")) {
          const engine::Vec2 last = path.points.back();
          const engine::Vec2 leg = last - path.points[path.points.size() - 2];
          path.points.push_back(last + (1.0 / engine::Length(leg)) * leg);
        }
        RememberWidget("add waypoint");
        ImGui::SameLine();
        if (ImGui::Button("remove waypoint") && path.points.size() > 2) path.points.pop_back();
        RememberWidget("remove waypoint");
        if (path != was && game::WaypointProblem(path).empty()) {
          obstacle.motion = game::Trajectory(std::move(path));
          changed = true;
        }
      } else {
        // Expressions can be traded for a path from where it is now, a metre along x.
        if (ImGui::Button("follow waypoints")) {
          const engine::Vec2 now = obstacle.motion.At(Time());
          game::WaypointPath path;
          path.points = {now, now + engine::Vec2{1.0, 0.0}};
          path.mode = game::WaypointPath::Mode::PingPong;
          obstacle.motion = game::Trajectory(std::move(path));
          m_draftFor.reset();
          changed = true;
        }
        RememberWidget("follow waypoints");
        // Just traded for a path, its fields show from the next frame.
        if (obstacle.motion.Scripted()) {
          if (m_draftFor != m_selected) {
            m_draftFor = m_selected;
            m_draftX = obstacle.motion.X().Text();
            m_draftY = obstacle.motion.Y().Text();
            m_draftTheta = obstacle.motion.Theta() ? obstacle.motion.Theta()->Text() : "";
            m_expressionError.clear();
          }
          // An expression that does not parse is shown with its error; the last valid one stays.
          // theta(t) may be left empty: the heading stays 0.
          for (auto [label, draft] :
               {std::pair{"x(t)", &m_draftX}, {"y(t)", &m_draftY}, {"theta(t)", &m_draftTheta}}) {
            ImGui::InputText(label, draft);
            RememberWidget(label);
            if (!ImGui::IsItemDeactivatedAfterEdit()) continue;
            try {
              const std::string which = label;
              std::optional<game::Expression> theta = obstacle.motion.Theta();
              game::Expression x = obstacle.motion.X(), y = obstacle.motion.Y();
              if (which == "x(t)") x = game::Expression(*draft);
              if (which == "y(t)") y = game::Expression(*draft);
              if (which == "theta(t)") {
                theta = draft->empty() ? std::nullopt : std::optional(game::Expression(*draft));
              }
              obstacle.motion = game::Trajectory(std::move(x), std::move(y), std::move(theta));
              m_expressionError.clear();
              changed = true;
            } catch (const game::ExpressionError& error) {
              m_expressionError = std::string(label) + ": " + error.what();
            }
          }
          if (!m_expressionError.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 0, 0, 255));
            ImGui::TextWrapped("%s (the last valid expression stays in use)",
                               m_expressionError.c_str());
            ImGui::PopStyleColor();
          }
        }
      }
    } else {
      ImGui::TextUnformatted("click an obstacle to select it");
    }
  }
  if (ImGui::CollapsingHeader("Robot and goal", ImGuiTreeNodeFlags_DefaultOpen)) {
    auto& r = scenario.robot;
    number("start x", r.start.x, -game::kMaxMagnitude, game::kMaxMagnitude);
    number("start y", r.start.y, -game::kMaxMagnitude, game::kMaxMagnitude);
    number("start theta", r.start.theta, -std::numbers::pi, std::numbers::pi);
    if (ImGui::BeginCombo("model", std::string(game::RobotModelName(r.model)).c_str())) {
      for (const game::RobotModel model : game::RobotModels()) {
        const std::string name(game::RobotModelName(model));
        if (ImGui::Selectable(name.c_str(), model == r.model) && model != r.model) {
          next.scenario = game::WithRobotModel(std::move(next.scenario), model);
          changed = true;
        }
      }
      ImGui::EndCombo();
    }
    RememberWidget("model");
    if (r.model == game::RobotModel::DifferentialDrive) {
      number("axle length", r.drive.axleLength, game::kMinSize, game::kMaxMagnitude);
      number("wheel radius", r.drive.wheelRadius, game::kMinSize, game::kMaxMagnitude);
    }
    number("robot radius", r.radius, game::kMinSize, game::kMaxMagnitude);
    number("goal x", scenario.goal.position.x, -game::kMaxMagnitude, game::kMaxMagnitude);
    number("goal y", scenario.goal.position.y, -game::kMaxMagnitude, game::kMaxMagnitude);
    number("tolerance", scenario.goal.tolerance, game::kMinSize, game::kMaxMagnitude);
    DrawRobotsPanel(scenario, changed);
  }
  if (ImGui::CollapsingHeader("Planner", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::BeginCombo("planner", next.planner.c_str())) {
      for (const auto& name : game::PlannerNames()) {
        if (ImGui::Selectable(name.c_str(), name == next.planner) && name != next.planner) {
          next.planner = name;
          changed = true;
        }
      }
      ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s", game::VariantOf(next.planner).description.c_str());
    }
    ImGui::InputScalar("seed", ImGuiDataType_U64, &next.seed);
    if (ImGui::IsItemDeactivatedAfterEdit()) changed = true;
    // Every setting of the blocks this planner reads, as their tables describe them.
    for (const std::string& path : game::SettingsBlocksOf(game::PlannerOf(next.planner))) {
      const game::SettingsBlock& block = *game::FindSettingsBlock(path);
      ImGui::Separator();
      ImGui::TextDisabled("%s", path.c_str());
      for (const game::SettingSpec& spec : block.settings) {
        if (SettingWidget(block, spec, scenario.planner, m_settingProblem)) changed = true;
        RememberWidget(path + "." + spec.key);
      }
    }
    if (!m_settingProblem.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 0, 0, 255));
      ImGui::TextWrapped("%s", m_settingProblem.c_str());
      ImGui::PopStyleColor();
    }
  }
  ImGui::EndDisabled();
  ImGui::End();
  if (!changed) return;
  // The run must have a planner that drives every robot's model.
  try {
    game::CheckPlannerDrives(next.scenario, next.planner);
  } catch (const engine::InputError& error) {
    m_settingProblem = error.Problem();
    return;
  }
  // An agent that reacts has no script: an oracle chosen for it is refused, and a scene that
  // gains one extrapolates instead, as loading it would.
  if (const auto problem = game::OracleProblem(next.scenario, next.scenario.planner)) {
    if (game::HasUnscriptedMotion(m_document.Scenario())) {
      m_settingProblem = problem->message;
      return;
    }
    game::ObservedPredictionWhereUnscripted(next.scenario);
  }
  Commit(m_document.Current(), std::move(next));
}

}  // namespace editor
