// The document the editor works on: a scenario with the planner and seed to run it with, where
// it was read from, whether it has unsaved edits, and the undo / redo history of every edit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "game/scenario/scenario.h"

namespace editor {

class Document {
 public:
  /// Everything an edit can change; undo restores one exactly.
  struct Snapshot {
    game::Scenario scenario;
    std::string planner;
    std::uint64_t seed = 1;
  };

  /// A document of scenario, read from path (empty for a new one), with the paper's first
  /// planner and its default seed.
  Document(game::Scenario scenario, std::string path);

  const game::Scenario& Scenario() const { return m_now.scenario; }
  const std::string& Planner() const { return m_now.planner; }
  std::uint64_t Seed() const { return m_now.seed; }
  const std::string& Path() const { return m_path; }
  bool Dirty() const { return m_dirty; }
  bool CanUndo() const { return !m_undo.empty(); }
  bool CanRedo() const { return !m_redo.empty(); }

  /// The present state, to edit and then Commit, or to keep as the state before an edit.
  Snapshot Current() const { return m_now; }
  /// Makes next the present state; before goes onto the undo history.
  void Commit(const Snapshot& before, Snapshot next);
  /// Steps back or forward in the history; false if there is nothing to step to.
  bool Undo();
  bool Redo();

  /// Starts over on another document: no history, nothing unsaved.
  void Replace(Snapshot snapshot, std::string path);
  /// The document was saved to path.
  void MarkSaved(std::string path);

 private:
  bool Restore(std::vector<Snapshot>& from, std::vector<Snapshot>& to);

  Snapshot m_now;
  std::string m_path;
  bool m_dirty = false;
  std::vector<Snapshot> m_undo;
  std::vector<Snapshot> m_redo;
};

}  // namespace editor
