// The interactive workbench: the frame, edits, files.
#include "editor.h"

#include <imgui.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/file_output.h"
#include "engine/input_error.h"
#include "game/io/recorder.h"
#include "game/render/scene_figures.h"
#include "game/scenario/scenario_writer.h"
#include "imgui_helpers.h"

namespace editor {

namespace {

// The new scenario a bare `dbugsim edit` starts from: the paper's robot and goal, no obstacles.
game::Scenario NewScenario() {
  return game::ParseScenario(
      "name: untitled\nduration: 15\nrobot: {start: {x: 0, y: 0, theta: 0}}\n"
      "goal: {x: 4, y: 0}\nobstacles: []\n",
      "untitled.yaml");
}

game::Scenario Opened(const EditorOptions& options) {
  return options.scenarioPath ? game::LoadScenario(*options.scenarioPath) : NewScenario();
}

}  // namespace

std::string Decimal(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6f", value);
  std::string s = text;
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

bool ParseNumber(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  while (begin < end && *begin == ' ') ++begin;
  while (end > begin && end[-1] == ' ') --end;
  if (begin < end && *begin == '+') ++begin;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  return error == std::errc() && ptr == end && begin < end;
}

std::string ShiftExpression(const std::string& text, double delta) {
  double value;
  if (ParseNumber(text, value)) return Decimal(value + delta);
  // A leading constant: "2.0 + 2.0*sin(2*t)".
  const std::size_t firstOp = text.find_first_of("+-", text.find_first_not_of(" +-"));
  if (firstOp != std::string::npos && ParseNumber(text.substr(0, firstOp), value) &&
      text.find('?') == std::string::npos) {
    return Decimal(value + delta) + " " + text.substr(firstOp);
  }
  // A trailing constant: "0.1*sin(t/2) - 0.2".
  const std::size_t lastOp = text.find_last_of("+-");
  if (lastOp != std::string::npos && lastOp > 0 && ParseNumber(text.substr(lastOp + 1), value) &&
      text.find('?') == std::string::npos &&
      text.find_last_not_of(' ', lastOp - 1) != std::string::npos &&
      std::string("*/^(eE").find(text[text.find_last_not_of(' ', lastOp - 1)]) ==
          std::string::npos) {
    const double constant = (text[lastOp] == '-' ? -value : value) + delta;
    std::string head = text.substr(0, lastOp);
    while (!head.empty() && head.back() == ' ') head.pop_back();
    return head + (constant < 0 ? " - " : " + ") + Decimal(std::abs(constant));
  }
  const std::string body = text.find('?') != std::string::npos ? "(" + text + ")" : text;
  return body + (delta < 0 ? " - " : " + ") + Decimal(std::abs(delta));
}

Editor::Editor(const EditorOptions& options)
    : m_window(std::make_unique<engine::Window>("dbugsim", options.width, options.height,
                                                options.frameSeconds)),
      m_document(Opened(options), options.scenarioPath.value_or("")) {
  m_fileDialogPath = m_document.Path();
  m_playback.Rebuild(m_document, 0);
}

Editor::~Editor() = default;

std::optional<Rect> Editor::WidgetRect(const std::string& name) const {
  const auto it = m_widgets.find(name);
  if (it == m_widgets.end()) return std::nullopt;
  return it->second;
}

void Editor::RememberWidget(const std::string& name) {
  m_widgets[name] = {Vec(ImGui::GetItemRectMin()), Vec(ImGui::GetItemRectMax())};
}

void Editor::Commit(const Document::Snapshot& before, Document::Snapshot next) {
  m_document.Commit(before, std::move(next));
  Rebuild();
}

void Editor::Undo() {
  if (!m_document.Undo()) return;
  m_draftFor.reset();
  Rebuild();
}

void Editor::Redo() {
  if (!m_document.Redo()) return;
  m_draftFor.reset();
  Rebuild();
}

void Editor::SaveAs(const std::string& path) {
  try {
    game::SaveScenario(m_document.Scenario(), path);
    m_document.MarkSaved(path);
    m_status = "saved " + path;
  } catch (const engine::OutputError& error) {
    m_status = error.what();
  }
}

void Editor::LoadScenario(const std::string& path) {
  try {
    game::Scenario loaded = game::LoadScenario(path);
    m_playback.StopWatching();
    const Document fresh(std::move(loaded), path);
    m_document.Replace(fresh.Current(), path);
    StartOver("opened " + path);
  } catch (const engine::InputError& error) {
    m_status = error.what();
  }
}

void Editor::OpenMap(const std::string& path) {
  try {
    game::MapSpec map;
    map.file = std::filesystem::absolute(path).lexically_normal().string();
    map.loaded = game::LoadMap(path);
    SetMap(std::move(map));
    m_status = "map " + path;
    const game::Scenario& scenario = m_document.Scenario();
    if (engine::ShapesOverlap(engine::CircleShape{scenario.robot.radius},
                              scenario.robot.start.Position(), game::MapShape(*scenario.map),
                              scenario.map->loaded.origin)) {
      m_status += ": the robot starts inside its walls; move the start";
    }
  } catch (const engine::InputError& error) {
    m_status = error.what();
  }
}

void Editor::SetMap(std::optional<game::MapSpec> map) {
  const Document::Snapshot before = m_document.Current();
  Document::Snapshot next = before;
  next.scenario.map = std::move(map);
  Commit(before, std::move(next));
}

void Editor::StartOver(const std::string& status) {
  m_selected.reset();
  m_draftFor.reset();
  m_viewFitted = false;
  m_status = status;
  m_playback.Rebuild(m_document, 0);
}

void Editor::OpenRecording(const std::string& path) {
  engine::RecordingRead read = game::ReadRunRecording(path);
  if (read.problem) {
    m_status = read.problem->what();
    return;
  }
  try {
    const game::ReplaySource source = game::ReplaySourceOf(read.recording, path);
    m_document.Replace({source.scenario, source.planner, source.seed}, m_document.Path());
    m_playback.Watch(std::move(read.recording), m_document.Scenario(), path);
    StartOver("watching " + path);
  } catch (const engine::InputError& error) {
    m_playback.StopWatching();
    m_status = error.what();
  }
}

void Editor::RecordRun(const std::string& path) {
  // The live run is deterministic: recording it is running it again, headless, with a recorder.
  const game::Scenario& scenario = m_document.Scenario();
  const std::string& planner = m_document.Planner();
  try {
    const game::PlannerDescriptor& descriptor = game::PlannerOf(planner);
    engine::RecordingWriter writer(path,
                                   game::MakeRecordingHeader(scenario, planner, m_document.Seed()));
    const game::RunResult result =
        game::RunScenario(scenario, planner, m_document.Seed(),
                          [&](game::Simulation& simulation, engine::Entity robot) {
                            writer.Append(game::StateRow(descriptor, simulation, robot));
                          });
    writer.Finish(game::SummaryOf(result));
    m_status = "recorded " + path;
  } catch (const engine::OutputError& error) {
    m_status = error.what();
  }
}

void Editor::Frame() {
  const double seconds = m_window->BeginFrame();
  const ImGuiIO& io = ImGui::GetIO();
  const engine::Vec2 size = m_window->Size();
  m_view.viewportMin = {0.0, kMenuHeight};
  m_view.viewportSize = {std::max(1.0, size.x - kInspectorWidth),
                         std::max(1.0, size.y - kMenuHeight - kRunPanelHeight)};
  if (!m_viewFitted) {
    FitView();
    m_viewFitted = true;
  }

  if (!io.WantTextInput) {
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) Undo();
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) Redo();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) {
      m_playback.playing = !m_playback.playing;
    }
    if (m_selected && !m_playback.Watching() &&
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete))) {
      const Document::Snapshot before = m_document.Current();
      Document::Snapshot next = before;
      next.scenario.obstacles.erase(next.scenario.obstacles.begin() +
                                    static_cast<long>(*m_selected));
      m_selected.reset();
      m_draftFor.reset();
      Commit(before, std::move(next));
    }
  }

  m_playback.Advance(m_document, seconds);

  HandleWorldInput();
  DrawWorld();
  DrawMenu();
  DrawRunPanel();
  DrawInspector();
  DrawPopups();

  if (m_window->QuitRequested()) {
    m_window->DismissQuit();
    if (m_document.Dirty()) {
      m_pendingPopup = "Unsaved changes";
    } else {
      m_closed = true;
    }
  }
  m_window->EndFrame(game::palette::kBackground);
}

}  // namespace editor
