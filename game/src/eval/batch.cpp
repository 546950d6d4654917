// The batch runner and the episode lists it runs.
#include "game/eval/batch.h"

#include <charconv>
#include <mutex>

#include "engine/workers.h"

namespace game {

std::vector<Episode> EpisodeList(std::size_t scenes, std::size_t planners, std::uint64_t seedBase,
                                 std::uint64_t seeds) {
  std::vector<Episode> episodes;
  episodes.reserve(scenes * planners * seeds);
  for (std::size_t scene = 0; scene < scenes; ++scene) {
    for (std::uint64_t s = 0; s < seeds; ++s) {
      for (std::size_t planner = 0; planner < planners; ++planner) {
        episodes.push_back({episodes.size(), scene, planner, seedBase + s});
      }
    }
  }
  return episodes;
}

std::optional<Shard> ParseShard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto number = [](std::string_view part) -> std::optional<std::uint64_t> {
    std::uint64_t value = 0;
    const auto [ptr, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || ptr != part.data() + part.size()) {
      return std::nullopt;
    }
    return value;
  };
  const auto k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!k || !n || *k < 1 || *k > *n || *n > kMaxShards) return std::nullopt;
  return Shard{*k, *n};
}

std::size_t RunBatch(const std::vector<const Scenario*>& scenes,
                     const std::vector<std::string>& planners, std::span<const Episode> episodes,
                     const BatchOptions& options, const EpisodeDone& done) {
  std::mutex mutex;
  std::size_t ran = 0;
  engine::ForEachIndex(
      episodes.size(), options.jobs,
      [&](std::size_t job) {
        const Episode& e = episodes[job];
        MeasuredEpisode measured =
            MeasureEpisode(*scenes[e.scene], planners[e.planner], e.seed, options.episode);
        const std::lock_guard lock(mutex);
        ++ran;
        if (done) done(e, std::move(measured));
      },
      [&] { return options.stop && options.stop(); });
  return ran;
}

}  // namespace game
