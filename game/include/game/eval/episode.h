// An episode of the benchmark: one run of a planner on a scene with a seed, the metrics the
// field reports of it, and episodes.csv, where they are stored.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "game/robot/brain.h"
#include "game/scenario/scenario.h"
#include "game/world/metrics.h"
#include "game/world/simulation.h"

namespace game {

/// The columns of episodes.csv after its identity (episode, scene, planner, seed, outcome), in
/// order; the timing ones last, so that the rest compares byte for byte between runs.
enum class Metric {
  Reached,
  TimeToGoal,
  PathLength,
  StraightLine,
  Spl,
  MinClearance,
  MinClearanceSwept,
  CollisionTicks,
  CollisionEvents,
  SweptContactEvents,
  Discomfort,
  AngularAcceleration,
  Jerk,
  Ticks,
  Optimisations,
  ExecTime,
  PlannerCpuMean,
  PlannerCpuP50,
  PlannerCpuP99,
  PlannerCpuMax,
};
inline constexpr std::size_t kMetricCount = static_cast<std::size_t>(Metric::PlannerCpuMax) + 1;

/// How a metric is written and read.
struct MetricColumn {
  Metric metric;
  const char* key;      ///< its column in episodes.csv
  const char* heading;  ///< in the report
  enum class Kind { Flag, Count, Real } kind;
  bool timing;  ///< depends on the machine (the last columns)
};
const std::vector<MetricColumn>& MetricColumns();

/// What one episode measured: its identity and each metric (empty where it is not defined: the
/// time to goal of a failure, the discomfort of a scene without agents).
struct EpisodeRecord {
  std::size_t episode = 0;
  std::string scene;    ///< SuiteScene::id
  std::string planner;  ///< name
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::Timeout;
  std::vector<std::optional<double>> values = std::vector<std::optional<double>>(kMetricCount);

  std::optional<double> operator[](Metric metric) const {
    return values[static_cast<std::size_t>(metric)];
  }
};

/// Settings of the episode metrics.
struct EpisodeOptions {
  /// An agent nearer than this (surface to surface) is a discomfort (CrowdNav's discomfort_dist).
  double discomfortDistance = 0.2;
};

/// The metrics of one run's robot: path length, clearance, contacts from the simulation;
/// SPL = success x l / max(p, l) with l the straight line from start to goal less its tolerance
/// (Anderson et al., "On Evaluation of Embodied Navigation Agents", 2018); discomfort frequency,
/// the share of driven ticks that end with an agent nearer than discomfortDistance (Chen et al.,
/// CrowdNav, 2019); smoothness as the mean |d omega / dt| and mean |d^2 v / dt^2| (jerk) of the
/// applied twist over driven ticks, from rest; the brain's thread CPU time per decision.
class EpisodeMeter {
 public:
  EpisodeMeter(const Scenario& scenario, EpisodeOptions options);
  /// Whether Observe reads the obstacles' poses (only the scenario's agents count for discomfort).
  bool NeedsObstacles() const { return !m_agents.empty(); }
  /// Observes the state after a tick (or the initial one) with whether the robot was driven on it
  /// and, if so, the twist it applied; obstacles may be empty when NeedsObstacles() is false.
  void Observe(const std::vector<engine::Pose2>& obstacles, engine::Pose2 robot, bool driven,
               const Twist& applied, double dt);
  /// Counts one decision's CPU time, s.
  void CountDecision(double seconds) { m_cpu.push_back(seconds); }
  /// The record of the run that ended with metrics, execTime s of wall clock.
  EpisodeRecord Finish(const RunMetrics& metrics, double execTime);

 private:
  const Scenario* m_scenario;
  EpisodeOptions m_options;
  std::vector<std::size_t> m_agents;  // indices of the scenario's agents
  std::uint64_t m_driven = 0, m_uncomfortable = 0;
  std::vector<double> m_v, m_omega;  // applied twist per driven tick, from rest
  std::vector<double> m_cpu;
};

/// One run measured: what the simulation measured of every robot (RunScenario's result) and the
/// episode record of the first.
struct MeasuredEpisode {
  RunResult run;
  EpisodeRecord record;
};

/// Runs one episode: the scenario's robots with planner and seed (as RunScenario runs them),
/// measured. The record names the planner and seed; its episode index and scene are the caller's.
MeasuredEpisode MeasureEpisode(const Scenario& scenario, const std::string& planner,
                               std::uint64_t seed, const EpisodeOptions& options = {},
                               const StateObserver& observe = {});
/// MeasureEpisode's record alone.
EpisodeRecord RunEpisode(const Scenario& scenario, const std::string& planner, std::uint64_t seed,
                         const EpisodeOptions& options = {}, const StateObserver& observe = {});

/// The header of episodes.csv and one row of it (a line ending in \n).
std::string EpisodeCsvHeader();
std::string EpisodeCsvRow(const EpisodeRecord& record);
/// Reads episodes.csv text (rows in any order); a last line without its \n is dropped when
/// tornTail allows it (a journal cut off by a crash). Throws engine::InputError naming file, line
/// and column.
std::vector<EpisodeRecord> ParseEpisodeCsv(const std::string& text, const std::string& file,
                                           bool tornTail = false);

}  // namespace game
