// The editor's document and its history.
#include "document.h"

#include <algorithm>

#include "game/planners/planner.h"

namespace editor {

Document::Document(game::Scenario scenario, std::string path) : m_path(std::move(path)) {
  // The paper's D-Bug0 where it drives the robot, else the first planner that does.
  std::vector<std::string> candidates = game::PaperPlanners();
  for (std::string& name : game::PlannerNames()) candidates.push_back(std::move(name));
  m_now.planner = *std::find_if(candidates.begin(), candidates.end(), [&](const std::string& name) {
    return game::PlannerDrives(name, scenario.robot.model);
  });
  m_now.seed = game::DefaultSeed(m_now.planner, scenario.planner);
  m_now.scenario = std::move(scenario);
}

void Document::Commit(const Snapshot& before, Snapshot next) {
  m_undo.push_back(before);
  m_redo.clear();
  m_now = std::move(next);
  m_dirty = true;
}

bool Document::Undo() { return Restore(m_undo, m_redo); }
bool Document::Redo() { return Restore(m_redo, m_undo); }

bool Document::Restore(std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
  if (from.empty()) return false;
  to.push_back(m_now);
  m_now = std::move(from.back());
  from.pop_back();
  m_dirty = true;
  return true;
}

void Document::Replace(Snapshot snapshot, std::string path) {
  m_now = std::move(snapshot);
  m_path = std::move(path);
  m_dirty = false;
  m_undo.clear();
  m_redo.clear();
}

void Document::MarkSaved(std::string path) {
  m_path = std::move(path);
  m_dirty = false;
}

}  // namespace editor
