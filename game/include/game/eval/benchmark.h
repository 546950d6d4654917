// The benchmark: every (scene, planner, seed) of a suite as an episode, run in parallel, kept in a
// folder as it goes (so that a stopped or killed run resumes), sliced into shards for a cluster
// and merged, and reported with intervals. The CLI's `benchmark` and `merge` and Python's
// dbugsim.benchmark() and dbugsim.merge() are these functions.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "game/eval/batch.h"
#include "game/eval/comparison.h"
#include "game/eval/episode.h"
#include "game/eval/suite.h"

namespace game {

/// A 64-bit FNV-1a hash, in 16 hex digits, for recognising the same suite and plan again.
class Fingerprint {
 public:
  void Add(std::string_view text);
  std::string Hex() const;

 private:
  std::uint64_t m_hash = 0xcbf29ce484222325ULL;
};

/// What a benchmark runs: every scene of a suite with every planner and seed (or one shard of
/// that), measured with the same settings by the same version.
struct BenchmarkPlan {
  std::string version;
  std::string suite;      ///< as given
  std::string suitePath;  ///< absolute, for merge to find it again
  std::string suiteName;
  std::string fingerprint;          ///< of the scenes' ids and texts and of the plan below
  std::vector<std::string> scenes;  ///< ids, in order
  std::vector<std::string> planners;
  std::uint64_t seeds = 1, seedBase = 1;
  std::vector<std::string> settings;  ///< planner.KEY=VALUE assignments, in order
  bool unlimitedWork = false;
  double discomfortDistance = 0.2;
  std::optional<Shard> shard;  ///< none: every episode

  std::size_t Episodes() const { return scenes.size() * planners.size() * seeds; }
  /// The whole episode list (game::EpisodeList of this plan).
  std::vector<Episode> EpisodeList() const;
  /// "shard 2/4" or "the whole benchmark".
  std::string ShardName() const;
};

/// The fingerprint of suite's scenes and of the plan's planners, seeds and settings.
std::string PlanFingerprint(const Suite& suite, const BenchmarkPlan& plan);

/// The suite's scenes, parsed with the plan's settings (each scene's warnings in it). Throws
/// engine::InputError for a scene, RequestError for a setting.
std::vector<Scenario> ParseScenes(const Suite& suite, const BenchmarkPlan& plan);

/// Why two plans are not the same benchmark (names them as a and b), ignoring their shards; none
/// if they are.
std::optional<std::string> PlanDifference(const BenchmarkPlan& a, const std::string& aName,
                                          const BenchmarkPlan& b, const std::string& bName);

/// The plan a benchmark folder's summary.json holds, and what it says of the episodes.
struct StoredPlan {
  BenchmarkPlan plan;
  bool complete = false;
  std::size_t done = 0;
  /// EpisodesFingerprint of its episodes.csv, for a complete one.
  std::optional<std::string> episodesFingerprint;
};
/// Reads summary.json; throws engine::InputError naming file for anything missing or malformed.
StoredPlan ReadSummary(const std::filesystem::path& file);

/// episodes.csv of episodes, which are in episode order.
std::string EpisodesCsv(const std::vector<EpisodeRecord>& episodes);

/// The fingerprint of episodes.csv's text, which a complete benchmark's or shard's summary.json
/// holds (episodes_fingerprint), so that merge finds a shard's episodes edited since.
std::string EpisodesFingerprint(const std::string& csv);

/// What to benchmark.
struct BenchmarkRequest {
  std::string suite;                  ///< a folder, suite file or scenario (LoadSuite)
  std::vector<std::string> planners;  ///< empty: the paper's, then the rest; the first is paired
  std::uint64_t seeds = 1;
  std::uint64_t seedBase = 1;
  std::vector<std::string> settings;  ///< planner.KEY=VALUE
  bool unlimitedWork = false;         ///< run even past the work budget
  double discomfortDistance = 0.2;    ///< m (EpisodeOptions)
  std::optional<Shard> shard;
  int jobs = 1;
  std::string out;      ///< the folder of its files
  bool resume = false;  ///< continue the benchmark in out (or start it)
};

/// What the caller sees of a benchmark under way.
struct BenchmarkHooks {
  /// Each scene warning, once, before any episode runs.
  std::function<void(const std::string&)> warning;
  /// Before the first episode runs (done: those resumed) and after each, one call at a time.
  std::function<void(std::size_t done, std::size_t total)> progress;
  /// Asked before each episode starts: true stops the benchmark with what is done kept.
  std::function<bool()> stop;
};

/// What a benchmark (or merge) left in its folder.
struct BenchmarkResult {
  enum class Status {
    Complete,       ///< every episode, with report.md and figures/
    ShardComplete,  ///< every episode of its shard; merge the shards for the report
    Stopped,        ///< stop asked; the same request with resume continues
  };
  Status status = Status::Complete;
  std::string scope;               ///< BenchmarkPlan::ShardName()
  std::size_t done = 0;            ///< episodes done (of the shard)
  std::size_t total = 0;           ///< episodes of the shard
  std::size_t ran = 0;             ///< of them, run by this call
  double seconds = 0.0;            ///< wall clock of running them
  std::filesystem::path episodes;  ///< episodes.csv
  std::string summary;             ///< summary.json's text
  std::string report;              ///< report.md's text (Complete only)
};

/// The largest seeds and episodes of one benchmark.
inline constexpr std::uint64_t kMaxBenchmarkSeeds = 1000000;
inline constexpr std::size_t kMaxBenchmarkEpisodes = 100000000;

/// Runs a benchmark into request.out: summary.json (the plan first, so that even a run killed
/// before its first episode resumes), a journal of each episode as it ends (what a killed run
/// keeps), then episodes.csv, and for a whole benchmark report.md, figures/ and scenes/. Throws
/// RequestError (a bad request, an out that holds another benchmark), engine::InputError (a
/// scene, a damaged folder) or engine::OutputError.
BenchmarkResult RunBenchmark(const BenchmarkRequest& request, const BenchmarkHooks& hooks = {});

/// What to merge: the folders of a benchmark's shards, all of them, each complete.
struct MergeRequest {
  std::vector<std::string> shards;
  std::string out;                   ///< a folder that holds no benchmark
  std::optional<std::string> suite;  ///< where the suite is now, if not where the shards ran it
  int jobs = 1;                      ///< to run the worst episodes again for their pictures
};

/// Merges shards into one benchmark in out, with its report (the files of a whole benchmark).
/// Throws RequestError (parameter `shards`, `out` or `suite`), engine::InputError.
BenchmarkResult MergeBenchmark(const MergeRequest& request);

}  // namespace game
