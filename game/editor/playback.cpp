// The live run and recordings over time.
#include "playback.h"

#include <algorithm>
#include <cmath>

#include "document.h"

namespace editor {

void Playback::Rebuild(const Document& document, std::uint64_t tick) {
  const game::Scenario& scenario = document.Scenario();
  m_simulation = std::make_unique<game::Simulation>(
      scenario, game::RobotsOf(scenario, document.Planner(), document.Seed()));
  m_robot = m_simulation->Robots().front();
  m_simulation->BrainOf(m_robot).SetTracing(true);  // the world view shows what it thinks
  m_trail = {m_simulation->Robot(m_robot).pose.Position()};
  m_otherTrails.clear();
  for (std::size_t k = 1; k < m_simulation->Robots().size(); ++k) {
    m_otherTrails.push_back({m_simulation->Robot(m_simulation->Robots()[k]).pose.Position()});
  }
  m_duration = scenario.duration;
  m_dt = scenario.dt;
  StepTo(document, tick);
}

void Playback::StepTo(const Document& document, std::uint64_t tick) {
  if (tick < m_simulation->TickCount()) {
    Rebuild(document, tick);
    return;
  }
  while (m_simulation->TickCount() < tick && !m_simulation->Done()) {
    m_simulation->Tick();
    m_trail.push_back(m_simulation->Robot(m_robot).pose.Position());
    for (std::size_t k = 1; k < m_simulation->Robots().size(); ++k) {
      m_otherTrails[k - 1].push_back(
          m_simulation->Robot(m_simulation->Robots()[k]).pose.Position());
    }
  }
}

void Playback::Advance(const Document& document, double seconds) {
  if (!playing) return;
  const double elapsed = std::min(seconds, 0.25) * speed;  // a stalled frame is not a leap
  if (m_recording) {
    m_recordingTime = std::min(m_duration, m_recordingTime + elapsed);
    return;
  }
  m_accumulator += elapsed;
  while (m_accumulator >= m_dt) {
    m_accumulator -= m_dt;
    if (m_simulation->Done()) {
      playing = false;
      break;
    }
    StepTo(document, m_simulation->TickCount() + 1);
  }
}

void Playback::Seek(const Document& document, double t) {
  if (m_recording) {
    m_recordingTime = t;
  } else {
    StepTo(document, static_cast<std::uint64_t>(std::llround(t / m_dt)));
  }
}

void Playback::Step(const Document& document) {
  playing = false;
  if (m_recording) {
    m_recordingTime = std::min(m_duration, m_recordingTime + m_dt);
  } else {
    StepTo(document, m_simulation->TickCount() + 1);
  }
}

void Playback::Watch(engine::Recording recording, const game::Scenario& scenario,
                     const std::string& path) {
  m_recording = std::move(recording);
  m_recordedRun = std::make_unique<game::RecordedRun>(*m_recording, scenario, path);
  m_recordingPath = path;
  m_recordingTime = 0.0;
}

void Playback::StopWatching() {
  m_recordedRun.reset();
  m_recording.reset();
  m_recordingTime = 0.0;
}

double Playback::Time() const { return m_recording ? m_recordingTime : m_simulation->Time(); }

engine::Pose2 Playback::RobotPose() const {
  if (m_recording) return m_recordedRun->StateAt(m_recordingTime).robot;
  return m_simulation->Robot(m_robot).pose;
}

std::vector<engine::Vec2> Playback::Trail() const {
  if (!m_recording) return m_trail;
  const auto path = m_recordedRun->StateAt(m_recordingTime).path;
  return {path.begin(), path.end()};
}

std::vector<engine::Pose2> Playback::Obstacles() const {
  if (m_recording) return m_recordedRun->StateAt(m_recordingTime).obstacles;
  return m_simulation->ObstaclePoses();
}

std::vector<bool> Playback::ObstaclesPresent() const {
  if (m_recording) return m_recordedRun->StateAt(m_recordingTime).present;
  return m_simulation->ObstaclesPresent();
}

std::vector<std::vector<engine::Vec2>> Playback::AgentTrails() const {
  if (m_recording) return m_recordedRun->StateAt(m_recordingTime).trails;
  return {};
}

std::vector<engine::Vec2> Playback::GlobalPath() const {
  if (m_recording) {
    const auto path = m_recordedRun->StateAt(m_recordingTime).globalPath;
    return {path.begin(), path.end()};
  }
  const game::Navigator* navigator = m_simulation->NavigatorOf(m_robot);
  return navigator ? navigator->Path() : std::vector<engine::Vec2>{};
}

std::optional<engine::Vec2> Playback::SubGoal() const {
  if (m_recording) return m_recordedRun->StateAt(m_recordingTime).subGoal;
  return m_simulation->Robot(m_robot).subGoal;
}

std::vector<engine::Pose2> Playback::OtherRobots() const {
  if (m_recording) return m_recordedRun->StateAt(m_recordingTime).others;
  std::vector<engine::Pose2> poses;
  for (std::size_t k = 1; k < m_simulation->Robots().size(); ++k) {
    poses.push_back(m_simulation->Robot(m_simulation->Robots()[k]).pose);
  }
  return poses;
}

std::vector<std::vector<engine::Vec2>> Playback::OtherTrails() const {
  if (!m_recording) return m_otherTrails;
  std::vector<std::vector<engine::Vec2>> trails;
  for (const auto path : m_recordedRun->StateAt(m_recordingTime).otherPaths) {
    trails.emplace_back(path.begin(), path.end());
  }
  return trails;
}

std::vector<double> Playback::Scan() const {
  if (m_recording) {
    const auto scan = m_recordedRun->StateAt(m_recordingTime).scan;
    return {scan.begin(), scan.end()};
  }
  return m_simulation->Robot(m_robot).scan;
}

}  // namespace editor
