// An episode of the benchmark: one run of a planner on a scene with a seed, the metrics the
// field reports of it, and episodes.csv, where they are stored.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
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
  JerkPeak,
  Ticks,
  Optimisations,
  ExecTime,
  PlannerCpuMean,
  PlannerCpuP50,
  PlannerCpuP99,
  PlannerCpuMax,
  GlobalPlanMean,
  GlobalPlanMax,
};
inline constexpr std::size_t kMetricCount = static_cast<std::size_t>(Metric::GlobalPlanMax) + 1;

/// How the report sums a metric up over a planner's episodes (and summary.json holds it).
enum class Summary {
  None,             ///< not at all
  Mean,             ///< mean with a bootstrap interval, over every episode that defines it
  MeanOfSuccesses,  ///< the same over successes (a collision ends a run early: time and path
                    ///< over every episode would reward crashing)
  Max,              ///< the largest value
  /// The episodes pooled: the mean of the values weighted by another column (the weight's sum
  /// over the sum of the weights, a ratio of totals as CrowdNav reports its danger frequency),
  /// with a bootstrap interval resampling the episodes that define the weight.
  Pooled,
};

/// The report's tables of sums; a metric is in at most one.
enum class ReportTable { None, Progress, Safety, CrowdNav, Social, Cost };

/// One metric of an episode: its column of episodes.csv, where its value comes from, and how the
/// report shows it. Every episode metric is one row of MetricColumns.
struct MetricColumn {
  Metric metric;
  const char* key;  ///< its column in episodes.csv, and its key in summary.json
  enum class Kind { Flag, Count, Real } kind;
  bool timing;  ///< depends on the machine (the last columns)
  /// The run metric it is (a row of RunMetricColumns, by key), read from the run's RunMetrics;
  /// nullptr for a metric measured over the episode (by EpisodeMeter, or by an added metric's
  /// EpisodeMeasure).
  const RunMetricColumn* run;
  Summary summary;
  ReportTable table;
  const char* heading;           ///< in its report table
  int digits;                    ///< there; negative: that many significant digits
  double scale;                  ///< of the value there (seconds shown as microseconds)
  std::size_t added;             ///< an added metric's place in AddedEpisodeMetrics(), or kBuiltIn
  const char* weight = nullptr;  ///< Summary::Pooled: the key of the column that weighs it
  static constexpr std::size_t kBuiltIn = SIZE_MAX;
};
/// Every episode metric, in the order of episodes.csv's columns: the built-in ones that do not
/// depend on the machine, the added ones (by key), then the timing ones. An added metric's
/// Metric is kMetricCount + its place among the added.
const std::vector<MetricColumn>& MetricColumns();

/// What a metric of an episode sees of the state after each tick (and of the initial state).
struct EpisodeTick {
  const Scenario& scenario;
  Simulation& simulation;
  engine::Entity robot;
  bool driven;  ///< the robot was driven on the tick that led here (false for the initial state)
};

/// Measures one added metric over one episode; made afresh for each.
class EpisodeMeasure {
 public:
  virtual ~EpisodeMeasure() = default;
  virtual void Observe(const EpisodeTick& tick) = 0;
  /// The value at the episode's end, or none where the metric is not defined for it.
  virtual std::optional<double> Value(const RunMetrics& metrics) const = 0;
};

/// An episode metric added beside the built-in ones, in a file of its own (docs/extending.md):
/// its column, how the report sums it up, and what measures it.
struct EpisodeMetricSpec {
  std::string key;  ///< its column in episodes.csv, and its key in summary.json
  MetricColumn::Kind kind = MetricColumn::Kind::Real;
  Summary summary = Summary::None;
  ReportTable table = ReportTable::None;
  std::string heading;  ///< in its report table
  int digits = 3;
  std::string weight = {};  ///< Summary::Pooled: the key of the column that weighs it
  std::function<std::unique_ptr<EpisodeMeasure>(const Scenario&)> make;
};

/// Adds a metric (at static initialisation, next to its measure). Returns true so that it can
/// initialise a static. A key that is taken, or a call after MetricColumns() was first read, is
/// a programming error.
bool RegisterEpisodeMetric(EpisodeMetricSpec spec);

/// The added metrics, ordered by key.
const std::vector<EpisodeMetricSpec>& AddedEpisodeMetrics();

/// What one episode measured: its identity and each metric (empty where it is not defined: the
/// time to goal of a failure, the discomfort of a scene without agents).
struct EpisodeRecord {
  std::size_t episode = 0;
  std::string scene;    ///< SuiteScene::id
  std::string planner;  ///< name
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::Timeout;
  std::vector<std::optional<double>> values =
      std::vector<std::optional<double>>(MetricColumns().size());

  std::optional<double> operator[](Metric metric) const {
    return values[static_cast<std::size_t>(metric)];
  }
};

/// The social metrics' personal space (game/src/eval/social_metrics.cpp): a person nearer the
/// robot than this, surface to surface, is intruded on (Francis et al. 2023's 0.5 m), m.
inline constexpr double kPersonalSpace = 0.5;
/// Slower than this short of its goal, the robot is stalled, m/s.
inline constexpr double kStallSpeed = 0.05;

/// Settings of the episode metrics.
struct EpisodeOptions {
  /// An agent nearer than this (surface to surface) is a discomfort (CrowdNav's discomfort_dist).
  double discomfortDistance = 0.2;
};

/// The metrics of one run's robot: path length, clearance, contacts from the simulation;
/// SPL = success x l / max(p, l) with l the straight line from start to goal less its tolerance
/// (Anderson et al., "On Evaluation of Embodied Navigation Agents", 2018); discomfort frequency,
/// the share of driven ticks that end with an agent nearer than discomfortDistance (Chen et al.,
/// CrowdNav, 2019); smoothness as the mean |d omega / dt| and the mean and peak |d^2 v / dt^2|
/// (jerk) of the applied twist over driven ticks, from rest; the brain's thread CPU time per
/// decision.
class EpisodeMeter {
 public:
  EpisodeMeter(const Scenario& scenario, EpisodeOptions options);
  /// Whether Observe reads the obstacles' poses (only the scenario's agents count for discomfort).
  bool NeedsObstacles() const { return !m_agents.empty(); }
  /// Observes the state after a tick (or the initial one) with whether the robot was driven on it
  /// and, if so, the twist it applied; obstacles may be empty when NeedsObstacles() is false,
  /// and present (whether each is in the world) empty when every one is.
  void Observe(const std::vector<engine::Pose2>& obstacles, const std::vector<bool>& present,
               engine::Pose2 robot, bool driven, const Twist& applied, double dt);
  /// Shows the added metrics' measures the same state.
  void ObserveAdded(const EpisodeTick& tick);
  /// Counts one decision's CPU time, s.
  void CountDecision(double seconds) { m_cpu.push_back(seconds); }
  /// The record of the run that ended with metrics, execTime s of wall clock, the robot's global
  /// plans taking planningTimes s each (RunResult::planningTimes).
  EpisodeRecord Finish(const RunMetrics& metrics, double execTime,
                       std::span<const double> planningTimes = {});

 private:
  const Scenario* m_scenario;
  EpisodeOptions m_options;
  std::vector<std::size_t> m_agents;  // indices of the scenario's agents
  std::uint64_t m_driven = 0, m_uncomfortable = 0;
  std::vector<Twist> m_twists;  // applied per driven tick, from rest
  std::vector<double> m_cpu;
  std::vector<std::unique_ptr<EpisodeMeasure>> m_added;  // AddedEpisodeMetrics() order
};

/// One run measured: what the simulation measured of every robot (RunScenario's result) and the
/// episode record of the first.
struct MeasuredEpisode {
  RunResult run;
  EpisodeRecord record;
};

/// Runs one episode: the scenario's robots with planner and seed (as RunScenario runs them),
/// measured; planner may be NAME:MODEL (PlannerEntry). Throws std::invalid_argument for an
/// unknown planner, engine::InputError for one that does not drive the robot's model. The record
/// names the planner and seed; its episode index and scene are the caller's.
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
