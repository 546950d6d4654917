// What a benchmark writes besides episodes.csv: summary.json and, for a whole benchmark,
// report.md with its pictures.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "game/eval/benchmark.h"

namespace game {

/// summary.json: the plan, how many episodes are done, and when complete (and not a shard of
/// several) the results per planner and the paired comparisons.
nlohmann::ordered_json SummaryJson(const BenchmarkPlan& plan,
                                   const std::vector<EpisodeRecord>& episodes, bool complete);

/// Every output of a complete benchmark into out, each file whole or not at all: episodes.csv,
/// summary.json, report.md, figures/*.png and scenes/ (copies of generated scenes the report
/// links). scenes are the suite's, parsed (to draw the worst episodes, run again on jobs
/// threads). Returns report.md's and summary.json's texts.
struct BenchmarkTexts {
  std::string report, summary;
};
BenchmarkTexts WriteBenchmark(const std::filesystem::path& out, const BenchmarkPlan& plan,
                              const Suite& suite, const std::vector<Scenario>& scenes,
                              const std::vector<EpisodeRecord>& episodes, int jobs);

}  // namespace game
