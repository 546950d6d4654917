// The benchmark: suites of scenes, every (scene, planner, seed) an episode, the metrics the
// field reports per episode, and how episodes are compared, sliced into shards and stored.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "game/eval/confidence_intervals.h"
#include "game/robot/brain.h"
#include "game/scenario/scenario.h"
#include "game/world/metrics.h"
#include "game/world/simulation.h"

namespace game {

/// One scene of a suite.
struct SuiteScene {
  std::string id;    ///< how episodes name it: its file as the suite names it, or FAMILY-sSEED-NNNN
  std::string file;  ///< the file it is read from; empty for a generated scene
  std::string text;  ///< its YAML
  /// The path it is parsed as: its file, or for a generated scene id.yaml beside the suite file
  /// (messages name it; a map would be found from its folder).
  std::string path;
};

/// A list of scenes.
struct Suite {
  std::string name;
  std::vector<SuiteScene> scenes;
};

/// The *.yaml files of a folder, in name order: a folder of scenes. Throws engine::InputError
/// naming it if it cannot be read or holds none (a wrong path, most likely).
std::vector<std::string> SceneFilesIn(const std::string& folder);

/// Loads a suite from a folder (its *.yaml files in name order), a suite file (a mapping with
/// `suite:` and `scenes:`, each scene a file or folder relative to the suite file, or
/// `{generate: FAMILY, count: N, seed: S, parameters: {...}}`), or a scenario file (a suite of
/// one). Throws engine::InputError naming the file and place; scenes are checked when parsed.
Suite LoadSuite(const std::string& path);

/// A 64-bit FNV-1a hash, in 16 hex digits, for recognising the same suite and plan again.
class Fingerprint {
 public:
  void Add(std::string_view text);
  std::string Hex() const;

 private:
  std::uint64_t m_hash = 0xcbf29ce484222325ULL;
};

/// One episode: a scene, a planner (by its place in the plan) and a seed.
struct Episode {
  std::size_t index = 0;  ///< place in the whole list
  std::size_t scene = 0;
  std::size_t planner = 0;
  std::uint64_t seed = 0;
};

/// Every episode of scenes x seeds x planners: scene-major, then seed, then planner, so that a
/// scene's paired episodes are neighbours. Seeds are seedBase, seedBase + 1, ...
std::vector<Episode> EpisodeList(std::size_t scenes, std::size_t planners, std::uint64_t seedBase,
                                 std::uint64_t seeds);

/// Slice k (1-based) of n: the episodes whose index is k - 1 modulo n, a deterministic deal that
/// gives each shard a mix of scenes and planners.
struct Shard {
  std::uint64_t k = 1, n = 1;
  bool Holds(std::size_t index) const { return index % n == k - 1; }
};
/// The largest N of a shard K/N.
inline constexpr std::uint64_t kMaxShards = 100000;
/// K/N in decimal with 1 <= K <= N <= kMaxShards, or nothing if text is not that.
std::optional<Shard> ParseShard(std::string_view text);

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

/// Runs one episode: the scenario's robots with planner and seed (RunScenario's), measured.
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

/// Which of two episodes on the same scene and seed went better: a success beats a failure; of
/// two successes the one that arrived sooner (equal times tie); two failures tie. +1 if a did
/// better, -1 if b did, 0 for a tie.
int CompareEpisodes(const EpisodeRecord& a, const EpisodeRecord& b);

/// Wins, losses and ties of a against b over paired episodes, and the exact two-sided sign test
/// of wins against losses (ties dropped): p = min(1, 2 P(X <= min(wins, losses))), X ~ B(n, 1/2),
/// n = wins + losses (W. J. Dixon and A. M. Mood, "The statistical sign test", JASA 41, 1946).
struct PairedComparison {
  std::size_t wins = 0, losses = 0, ties = 0;
  double pValue = 1.0;
};
double SignTestPValue(std::size_t wins, std::size_t losses);
PairedComparison ComparePlanners(std::span<const EpisodeRecord> episodes, const std::string& a,
                                 const std::string& b);

/// The worst of a planner's episodes, to look at first: a collision before a timeout before a
/// success; among collisions the most ticks in contact, then the deepest overlap; among timeouts
/// the longest path; among successes the latest arrival; then the first in episode order.
/// Returns an index into episodes, or nothing if the planner has none.
std::optional<std::size_t> WorstEpisode(std::span<const EpisodeRecord> episodes,
                                        const std::string& planner);

/// Quantile q of values by nearest rank (the smallest value with at least q of them at or below
/// it); values need not be sorted. None for no values.
std::optional<double> NearestRank(std::vector<double> values, double q);

}  // namespace game
