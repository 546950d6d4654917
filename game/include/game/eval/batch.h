// The one batch runner: a list of episodes (scene, planner, seed) run on worker threads, for
// the benchmark and the experiment alike, and the slices of such a list that shards run.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "game/eval/episode.h"

namespace game {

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

/// How a batch runs.
struct BatchOptions {
  int jobs = 1;                ///< worker threads; results do not depend on it
  EpisodeOptions episode;      ///< what its episodes measure
  std::function<bool()> stop;  ///< asked before each episode starts: true stops the batch
};

/// Called once per finished episode, one call at a time, in the order episodes finish.
using EpisodeDone = std::function<void(const Episode&, MeasuredEpisode&&)>;

/// Runs episodes (indices into scenes and planners) with MeasureEpisode on options.jobs threads;
/// the record's episode and scene are left to done. Returns how many ran: fewer than
/// episodes.size() only when stop asked for it. Runs only read the shared scenes (each
/// Simulation compiles its own copy of their expressions).
std::size_t RunBatch(const std::vector<const Scenario*>& scenes,
                     const std::vector<std::string>& planners, std::span<const Episode> episodes,
                     const BatchOptions& options, const EpisodeDone& done);

}  // namespace game
