// What the editor shows over time: the live run of the document, always a deterministic
// re-simulation of it (scrubbing back runs it again from the start), or a recording being
// watched. Time advances in fixed ticks of the scenario's dt whatever the frame rate (Glenn
// Fiedler's accumulator, "Fix Your Timestep").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/recording.h"
#include "game/planners/planner.h"
#include "game/render/scene_figures.h"
#include "game/world/simulation.h"

namespace editor {

class Document;

class Playback {
 public:
  /// Runs the document's scene again from the start up to tick (or its end).
  void Rebuild(const Document& document, std::uint64_t tick);
  /// Goes to tick: forward by ticking, back by rebuilding.
  void StepTo(const Document& document, std::uint64_t tick);
  /// Advances by seconds of wall time at the playback speed, if playing.
  void Advance(const Document& document, double seconds);
  /// Goes to time t, s (the time slider).
  void Seek(const Document& document, double t);
  /// One tick (or dt of a recording) forward, paused.
  void Step(const Document& document);

  /// Watches a recording of scenario (the document's, kept alive by the caller).
  void Watch(engine::Recording recording, const game::Scenario& scenario, const std::string& path);
  /// Stops watching.
  void StopWatching();
  bool Watching() const { return m_recording.has_value(); }
  const std::string& RecordingPath() const { return m_recordingPath; }

  bool playing = false;
  double speed = 1.0;

  /// Time of the state shown, s.
  double Time() const;
  /// The robot's pose in the state shown.
  engine::Pose2 RobotPose() const;
  /// The robot's path so far and the obstacles' positions in the state shown.
  std::vector<engine::Vec2> Trail() const;
  std::vector<engine::Pose2> Obstacles() const;
  /// Whether each obstacle is in the world now (SceneState::present).
  std::vector<bool> ObstaclesPresent() const;
  /// Where each agent walked lately, in a recording played back (SceneState::trails).
  std::vector<std::vector<engine::Vec2>> AgentTrails() const;
  /// The global planner's path now and the sub-goal (SceneState::globalPath, subGoal).
  std::vector<engine::Vec2> GlobalPath() const;
  std::optional<engine::Vec2> SubGoal() const;
  /// The other robots' poses and paths so far in the state shown (scenario.otherRobots order).
  std::vector<engine::Pose2> OtherRobots() const;
  std::vector<std::vector<engine::Vec2>> OtherTrails() const;
  /// The robot's lidar ranges in the state shown (empty without a lidar).
  std::vector<double> Scan() const;

  /// The live run (not while watching).
  game::Simulation& Simulation() { return *m_simulation; }
  engine::Entity Robot() const { return m_robot; }

 private:
  std::unique_ptr<game::Simulation> m_simulation;
  std::vector<std::vector<engine::Vec2>> m_otherTrails;  // the live run's, per other robot
  engine::Entity m_robot;
  std::vector<engine::Vec2> m_trail;  // the robot's positions so far
  double m_accumulator = 0.0;

  std::optional<engine::Recording> m_recording;
  std::unique_ptr<game::RecordedRun> m_recordedRun;
  std::string m_recordingPath;
  double m_recordingTime = 0.0;
  double m_duration = 0.0;
  double m_dt = 0.0;
};

}  // namespace editor
