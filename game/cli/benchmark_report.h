// What `dbugsim benchmark` and `dbugsim merge` write: the plan that identifies a benchmark (so
// that shards and resumed runs can be checked against it), summary.json, report.md and its
// pictures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "game/eval/benchmark.h"
#include "overrides.h"

namespace cli {

/// What a benchmark runs: every scene of a suite with every planner and seed (or one shard of
/// that), measured with the same settings by the same version.
struct BenchmarkPlan {
  std::string version;
  std::string suite;      ///< as given on the command line
  std::string suitePath;  ///< absolute, for merge to find it again
  std::string suiteName;
  std::string fingerprint;          ///< of the scenes' ids and texts and of the plan below
  std::vector<std::string> scenes;  ///< ids, in order
  std::vector<std::string> planners;
  std::uint64_t seeds = 1, seedBase = 1;
  std::vector<std::string> settings;  ///< planner.KEY=VALUE overrides, in order
  bool unlimitedWork = false;
  double discomfortDistance = 0.2;
  std::optional<game::Shard> shard;  ///< none: every episode

  std::size_t Episodes() const { return scenes.size() * planners.size() * seeds; }
  /// The whole episode list (game::EpisodeList of this plan).
  std::vector<game::Episode> EpisodeList() const;
  /// The overrides to parse scenes with.
  SettingOverrides Overrides() const;
  /// "shard 2/4" or "the whole benchmark".
  std::string ShardName() const;
};

/// The fingerprint of suite's scenes and of the plan's planners, seeds and settings.
std::string PlanFingerprint(const game::Suite& suite, const BenchmarkPlan& plan);

/// The suite's scenes, parsed with the plan's overrides (warnings printed).
std::vector<game::Scenario> ParseScenes(const game::Suite& suite, const BenchmarkPlan& plan);

/// summary.json: the plan, how many episodes are done, and when complete (and not a shard of
/// several) the results per planner and the paired comparisons.
nlohmann::ordered_json SummaryJson(const BenchmarkPlan& plan,
                                   const std::vector<game::EpisodeRecord>& episodes, bool complete);

/// Reads the plan back from summary.json; throws engine::InputError naming file for anything
/// missing or malformed. complete and done tell what the file says of the episodes.
struct StoredPlan {
  BenchmarkPlan plan;
  bool complete = false;
  std::size_t done = 0;
};
StoredPlan ReadSummary(const std::filesystem::path& file);

/// Why two plans are not the same benchmark (names them as a and b), ignoring their shards; none
/// if they are.
std::optional<std::string> PlanDifference(const BenchmarkPlan& a, const std::string& aName,
                                          const BenchmarkPlan& b, const std::string& bName);

/// Every output of a complete benchmark into out, each file whole or not at all: episodes.csv,
/// summary.json, report.md, figures/*.png and scenes/ (copies of generated scenes the report
/// links). scenes are the suite's, parsed (to draw the worst episodes, run again on jobs
/// threads). Returns report.md's text.
std::string WriteBenchmark(const std::filesystem::path& out, const BenchmarkPlan& plan,
                           const game::Suite& suite, const std::vector<game::Scenario>& scenes,
                           const std::vector<game::EpisodeRecord>& episodes, int jobs);

/// episodes.csv of episodes, which are in episode order.
std::string EpisodesCsv(const std::vector<game::EpisodeRecord>& episodes);

}  // namespace cli
