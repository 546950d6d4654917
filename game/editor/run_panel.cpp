// The run panel: play, step, reset, speed, the time slider, and what the planner decided (its
// recorded values, read off its descriptor).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "editor.h"
#include "game/planners/planner.h"
#include "imgui_helpers.h"

namespace editor {

namespace {

// The planner's recorded values of a decision, as "name: value" pairs on one line.
std::string DecisionLine(const game::PlannerDescriptor& planner,
                         const game::BrainDecision& decision) {
  std::string line;
  const auto values = decision.values.View();
  for (std::size_t i = 0; i < planner.values.size() && i < values.size(); ++i) {
    const game::RecordedValue& spec = planner.values[i];
    char text[64];
    if (spec.type == engine::FieldType::I64) {
      const std::int64_t code = values[i].AsI64();
      if (code >= 0 && static_cast<std::size_t>(code) < spec.labels.size()) {
        std::snprintf(text, sizeof text, "%s: %s", spec.name.c_str(),
                      spec.labels[static_cast<std::size_t>(code)].c_str());
      } else {
        std::snprintf(text, sizeof text, "%s: %lld", spec.name.c_str(),
                      static_cast<long long>(code));
      }
    } else {
      std::snprintf(text, sizeof text, "%s: %.3f", spec.name.c_str(), values[i].AsF64());
    }
    line += (line.empty() ? "" : "   ") + std::string(text);
  }
  return line;
}

}  // namespace

void Editor::DrawRunPanel() {
  const engine::Vec2 size = m_window->Size();
  ImGui::SetNextWindowPos({0, static_cast<float>(size.y) - kRunPanelHeight});
  ImGui::SetNextWindowSize({static_cast<float>(size.x) - kInspectorWidth, kRunPanelHeight});
  ImGui::Begin("Run", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::Button(m_playback.playing ? "Pause" : "Play")) {
    m_playback.playing = !m_playback.playing;
  }
  RememberWidget("play");
  ImGui::SameLine();
  if (ImGui::Button("Step")) m_playback.Step(m_document);
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    m_playback.playing = false;
    m_playback.Seek(m_document, 0.0);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(160);
  float speed = static_cast<float>(m_playback.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.25f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
    m_playback.speed = speed;
  }

  const game::Scenario& scenario = m_document.Scenario();
  float time = static_cast<float>(Time());
  ImGui::SetNextItemWidth(-80);
  if (ImGui::SliderFloat("time", &time, 0.0f, static_cast<float>(scenario.duration),
                         "t = %.2f s")) {
    // Scrubbing re-simulates deterministically: the robot shown at t is where a headless run
    // puts it.
    m_playback.Seek(m_document, time);
  }
  RememberWidget("time");

  if (m_playback.Watching()) {
    ImGui::Text("recording of %s, seed %llu", Planner().c_str(),
                static_cast<unsigned long long>(Seed()));
  } else {
    game::Simulation& simulation = m_playback.Simulation();
    const game::RobotState& robot = simulation.Robot(m_playback.Robot());
    const game::RunMetrics& metrics = simulation.Metrics(m_playback.Robot());
    if (simulation.TickCount() == 0) {
      ImGui::TextUnformatted("no decision yet");
    } else {
      const std::string line = DecisionLine(game::PlannerOf(Planner()), robot.decision);
      ImGui::Text("%s   d_obs = %.3f m", line.c_str(), robot.nearest.distance);
    }
    ImGui::Text("path %.3f m   collisions %llu ticks   %s", metrics.pathLength,
                static_cast<unsigned long long>(metrics.collisionTicks),
                metrics.reached ? "goal reached" : "");
  }
  if (!m_status.empty()) ImGui::TextUnformatted(m_status.c_str());
  ImGui::End();
}

}  // namespace editor
