// `dbugsim benchmark` and `dbugsim merge`.
#include "benchmark_command.h"

#include <iostream>
#include <optional>

#include "engine/file_output.h"
#include "engine/printable.h"
#include "game/eval/benchmark.h"
#include "game/planners/planner.h"
#include "progress.h"
#include "usage_error.h"

namespace cli {

namespace {

constexpr int kInterrupted = 130;  // as a shell reports a process ended by SIGINT

game::Shard ShardOption(const std::string& text) {
  if (const auto shard = game::ParseShard(text)) return *shard;
  throw UsageError("--shard",
                   "expected K/N with 1 <= K <= N <= " + std::to_string(game::kMaxShards) +
                       " (for example 2/8), got '" + text + "'");
}

}  // namespace

CLI::App* AddBenchmarkCommand(CLI::App& app, BenchmarkOptions& options) {
  CLI::App* command = app.add_subcommand(
      "benchmark",
      "Run every (scene, planner, seed) of a suite as an episode and report the field's metrics "
      "with 95 % intervals: episodes.csv, summary.json, report.md and figures/ in --out.");
  command
      ->add_option(
          "SUITE", options.suite,
          "A folder of scenario files, a suite file (suite: NAME, scenes: [files, folders, "
          "{generate: FAMILY, count: N, seed: S, parameters: {...}}]) or one scenario")
      ->required();
  command
      ->add_option("--planners", options.planners,
                   "Comma-separated planners from " + engine::Joined(game::PlannerNames()) +
                       " (default: the paper's, then the rest); the first is the one the others "
                       "are paired with. NAME:MODEL runs NAME on the scenes' robot made a robot "
                       "of MODEL (" +
                       game::RobotModelList(game::RobotModels()) + "), e.g. orca:holonomic")
      ->delimiter(',')
      ->check(PlannerEntryCheck());
  command->add_option("--seeds", options.seeds, "Seeds per scene and planner")
      ->capture_default_str();
  command->add_option("--seed-base", options.seedBase, "The first seed")->capture_default_str();
  command->add_option(
      "--jobs", options.jobs,
      "Parallel workers (default and most: the number of cores); results do not depend on it");
  command->add_option("--out", options.out, "Folder for the outputs")->required();
  command->add_option("--shard", options.shard,
                      "Run only slice K of N (episodes whose index is K-1 modulo N); combine the "
                      "slices with `dbugsim merge`");
  command->add_flag("--resume", options.resume,
                    "Continue the benchmark in --out (after Ctrl-C or a lost job), or start it");
  command
      ->add_option("--discomfort-distance", options.discomfortDistance,
                   "An agent nearer than this (m, surface to surface) is a discomfort")
      ->capture_default_str();
  AddSettingOptions(command, options.settings);
  command->footer(
      "Ctrl-C stops after the episodes under way; what is done is kept in episodes.csv and "
      "--resume continues. Exit status: 0 when done, 130 when stopped, 2 for bad input.\n"
      "Planners:\n" +
      PlannerHelp() + "\nSettings (--set planner.KEY=VALUE):\n" + SettingsHelp());
  return command;
}

CLI::App* AddMergeCommand(CLI::App& app, MergeOptions& options) {
  CLI::App* command = app.add_subcommand(
      "merge",
      "Combine the output folders of `dbugsim benchmark --shard K/N` into one benchmark "
      "with its report");
  command->add_option("SHARD", options.shards, "The shards' output folders")->required();
  command->add_option("--out", options.out, "Folder for the merged outputs")->required();
  command->add_option("--suite", options.suite,
                      "The suite, if it is no longer where the shards found it");
  command->add_option("--jobs", options.jobs,
                      "Parallel workers for running the worst episodes again (default: the cores)");
  return command;
}

int Benchmark(const BenchmarkOptions& options) {
  game::BenchmarkRequest request;
  request.suite = options.suite;
  request.planners = options.planners;
  request.seeds = options.seeds;
  request.seedBase = ParseSeed("--seed-base", options.seedBase);
  request.settings = Assignments(options.settings);
  request.unlimitedWork = options.settings.unlimitedWork;
  request.discomfortDistance = options.discomfortDistance;
  if (options.shard) request.shard = ShardOption(*options.shard);
  request.jobs = WorkerCount(options.jobs);
  request.out = options.out;
  request.resume = options.resume;

  std::optional<Progress> progress;
  game::BenchmarkHooks hooks;
  hooks.warning = [](const std::string& warning) { std::cerr << warning << "\n"; };
  hooks.progress = [&](std::size_t done, std::size_t total) {
    if (!progress) progress.emplace("benchmark", total, "episodes", done);
    progress->Update(done);
  };
  game::BenchmarkResult result;
  {
    const engine::InterruptRequest interrupt(
        "\ndbugsim: stopping once the episodes under way end (Ctrl-C again to abandon them)\n");
    hooks.stop = [] { return engine::InterruptRequest::Requested(); };
    try {
      result = game::RunBenchmark(request, hooks);
    } catch (const game::RequestError& error) {
      throw AsUsageError(error);
    }
  }  // restores Ctrl-C once the workers have ended
  if (progress) progress->Done();

  switch (result.status) {
    case game::BenchmarkResult::Status::Stopped:
      std::cerr << "dbugsim: stopped with " << result.done << " of " << result.total
                << " episodes done, kept in " << result.episodes.string()
                << "; run the same command with --resume to continue\n";
      return kInterrupted;
    case game::BenchmarkResult::Status::ShardComplete:
      std::cout << result.scope << ": " << result.done << " episodes in "
                << result.episodes.string()
                << "; combine the shards with `dbugsim merge SHARD... --out DIR`\n";
      break;
    case game::BenchmarkResult::Status::Complete:
      std::cout << result.report;
      break;
  }
  if (result.ran > 0) {
    std::cerr << "benchmark: " << result.ran << " episodes in " << result.seconds << " s on "
              << request.jobs << (request.jobs == 1 ? " worker" : " workers") << " ("
              << static_cast<double>(result.ran) / result.seconds << " episodes/s)\n";
  }
  return 0;
}

int Merge(const MergeOptions& options) {
  game::MergeRequest request;
  request.shards = options.shards;
  request.out = options.out;
  request.suite = options.suite;
  request.jobs = WorkerCount(options.jobs);
  try {
    std::cout << game::MergeBenchmark(request).report;
  } catch (const game::RequestError& error) {
    // What is wrong with the shards together is the command's, not one option's.
    if (error.Parameter() == "shards") throw UsageError("merge", error.Problem());
    throw AsUsageError(error);
  }
  return 0;
}

}  // namespace cli
