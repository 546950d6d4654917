// `dbugsim benchmark`: every (scene, planner, seed) of a suite as an episode, in parallel, with
// a report; shards of it for a cluster, resumed after an interrupt. `dbugsim merge`: shards into
// one benchmark.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "overrides.h"

namespace cli {

/// What `dbugsim benchmark` was asked to do.
struct BenchmarkOptions {
  std::string suite;
  std::vector<std::string> planners;  ///< empty: every planner
  std::uint64_t seeds = 1;
  std::string seedBase = "1";
  std::optional<int> jobs;
  std::string out;
  std::optional<std::string> shard;  ///< K/N
  bool resume = false;
  double discomfortDistance = 0.2;
  SettingOverrides settings;
};

/// What `dbugsim merge` was asked to do.
struct MergeOptions {
  std::vector<std::string> shards;  ///< output folders of `benchmark --shard`
  std::string out;
  std::optional<std::string> suite;  ///< where the suite is now, if not where it was
  std::optional<int> jobs;
};

/// Adds the commands and their options to app.
CLI::App* AddBenchmarkCommand(CLI::App& app, BenchmarkOptions& options);
CLI::App* AddMergeCommand(CLI::App& app, MergeOptions& options);

/// Run them; return the exit status (130 for a benchmark stopped by an interrupt). Throw
/// engine::InputError / OutputError / UsageError.
int Benchmark(const BenchmarkOptions& options);
int Merge(const MergeOptions& options);

}  // namespace cli
