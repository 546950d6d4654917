// `dbugsim benchmark` and `dbugsim merge`.
#include "benchmark_command.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

#include "benchmark_report.h"
#include "engine/file_input.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "engine/workers.h"
#include "game/planners/planner.h"
#include "progress.h"
#include "usage_error.h"

namespace cli {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kMaxSeeds = 1000000;
constexpr std::size_t kMaxEpisodes = 100000000;
constexpr int kInterrupted = 130;  // as a shell reports a process ended by SIGINT
constexpr std::size_t kMaxCsvBytes = std::size_t{4} << 30;

// The files of a benchmark's folder.
struct Folder {
  fs::path summary, episodes, journal;
  explicit Folder(const fs::path& out)
      : summary(out / "summary.json"),
        episodes(out / "episodes.csv"),
        journal(out / "episodes.journal.csv") {}
  bool Used() const {
    std::error_code error;
    return fs::exists(summary, error) || fs::exists(episodes, error) ||
           fs::exists(journal, error) || fs::exists(summary.parent_path() / "report.md", error);
  }
};

game::Shard ShardOption(const std::string& text) {
  if (const auto shard = game::ParseShard(text)) return *shard;
  throw UsageError("--shard",
                   "expected K/N with 1 <= K <= N <= " + std::to_string(game::kMaxShards) +
                       " (for example 2/8), got '" + text + "'");
}

// Checks records read back from a folder against the plan: each is an episode of the list, in
// the slice, with that episode's scene, planner and seed. Adds them to done (the first of two
// copies of one episode wins: a journal repeats what episodes.csv holds).
void Adopt(const std::vector<game::EpisodeRecord>& records, const std::string& file,
           const BenchmarkPlan& plan, const std::vector<game::Episode>& list,
           std::map<std::size_t, game::EpisodeRecord>& done) {
  for (const game::EpisodeRecord& record : records) {
    const std::string what = "episode " + std::to_string(record.episode);
    if (record.episode >= list.size()) {
      throw engine::InputError(
          file, 0, 0, what + " is beyond the plan's " + std::to_string(list.size()) + " episodes");
    }
    const game::Episode& e = list[record.episode];
    if (plan.shard && !plan.shard->Holds(e.index)) {
      throw engine::InputError(file, 0, 0, what + " is not in " + plan.ShardName());
    }
    if (record.scene != plan.scenes[e.scene] || record.planner != plan.planners[e.planner] ||
        record.seed != e.seed) {
      throw engine::InputError(file, 0, 0,
                               what + " is " + record.scene + " / " + record.planner + " / seed " +
                                   std::to_string(record.seed) + " but the plan has " +
                                   plan.scenes[e.scene] + " / " + plan.planners[e.planner] +
                                   " / seed " + std::to_string(e.seed));
    }
    done.emplace(record.episode, record);
  }
}

std::vector<game::EpisodeRecord> ReadEpisodes(const fs::path& file, bool tornTail) {
  return game::ParseEpisodeCsv(engine::ReadFileBounded(file, kMaxCsvBytes, "episodes file"),
                               file.string(), tornTail);
}

// Finished episodes' rows appended as they come, so that a run killed outright (SIGKILL, a node
// lost) loses only the episodes under way; --resume reads it.
class Journal {
 public:
  Journal(const fs::path& path, const std::string& start) : m_path(path) {
    engine::WriteFileAtomically(path, start);
    m_fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (m_fd < 0) Fail(errno);
  }
  ~Journal() {
    if (m_fd >= 0) ::close(m_fd);
  }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  void Append(std::string_view row) {
    while (!row.empty()) {
      const ssize_t written = ::write(m_fd, row.data(), row.size());
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) Fail(errno);
      row.remove_prefix(static_cast<std::size_t>(written));
    }
  }
  // Once its rows are in episodes.csv.
  void Remove() {
    ::close(m_fd);
    m_fd = -1;
    std::error_code error;
    fs::remove(m_path, error);
  }

 private:
  [[noreturn]] void Fail(int error) {
    throw engine::OutputError(m_path.string() + ": " + std::strerror(error));
  }
  fs::path m_path;
  int m_fd = -1;
};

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
                       "are paired with")
      ->delimiter(',')
      ->check(CLI::IsMember(game::PlannerNames()));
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
  if (options.seeds < 1 || options.seeds > kMaxSeeds) {
    throw UsageError("--seeds", "must be between 1 and " + std::to_string(kMaxSeeds));
  }
  const std::uint64_t seedBase = ParseSeed("--seed-base", options.seedBase);
  if (seedBase > UINT64_MAX - options.seeds) {
    throw UsageError("--seed-base", "seed-base + seeds must stay below 2^64");
  }
  if (!std::isfinite(options.discomfortDistance) || options.discomfortDistance < 0.0) {
    throw UsageError("--discomfort-distance", "must be a distance of 0 m or more");
  }
  const int jobs = WorkerCount(options.jobs);
  if (options.out.empty()) throw UsageError("--out", "must name a folder");
  const fs::path out(options.out);
  if (fs::exists(out) && !fs::is_directory(out)) {
    throw UsageError("--out", options.out + " is not a folder");
  }

  const game::Suite suite = game::LoadSuite(options.suite);
  BenchmarkPlan plan;
  plan.version = DBUGSIM_VERSION;
  plan.suite = options.suite;
  plan.suitePath = fs::absolute(options.suite).lexically_normal().string();
  plan.suiteName = suite.name;
  for (const game::SuiteScene& scene : suite.scenes) plan.scenes.push_back(scene.id);
  plan.planners = options.planners;
  if (plan.planners.empty()) {
    // The paper's first (D-Bug0 the one the others are paired with), then the rest.
    plan.planners = game::PaperPlanners();
    for (const std::string& name : game::PlannerNames()) {
      if (std::find(plan.planners.begin(), plan.planners.end(), name) == plan.planners.end()) {
        plan.planners.push_back(name);
      }
    }
  }
  for (std::size_t p = 0; p < plan.planners.size(); ++p) {
    for (std::size_t q = 0; q < p; ++q) {
      if (plan.planners[p] == plan.planners[q]) {
        throw UsageError("--planners", plan.planners[p] + " is named twice");
      }
    }
  }
  plan.seeds = options.seeds;
  plan.seedBase = seedBase;
  plan.settings = Assignments(options.settings);
  plan.unlimitedWork = options.settings.unlimitedWork;
  plan.discomfortDistance = options.discomfortDistance;
  if (options.shard) plan.shard = ShardOption(*options.shard);
  if (plan.Episodes() > kMaxEpisodes) {
    throw UsageError("--seeds", std::to_string(plan.Episodes()) + " episodes; at most " +
                                    std::to_string(kMaxEpisodes) + " in one benchmark");
  }
  plan.fingerprint = PlanFingerprint(suite, plan);
  const std::vector<game::Scenario> scenes = ParseScenes(suite, plan);
  for (const auto& planner : plan.planners) {
    for (const game::Scenario& scene : scenes) CheckWork(scene, planner, options.settings);
  }

  const Folder folder(out);
  const std::vector<game::Episode> list = plan.EpisodeList();
  std::map<std::size_t, game::EpisodeRecord> done;
  if (folder.Used()) {
    if (!options.resume) {
      throw UsageError("--out", options.out +
                                    " holds a benchmark already; continue it with --resume, or "
                                    "choose another folder");
    }
    if (!fs::exists(folder.summary)) {
      throw engine::InputError(folder.summary.string(), 0, 0,
                               "missing: the folder holds benchmark files but no summary to "
                               "resume from");
    }
    const StoredPlan stored = ReadSummary(folder.summary);
    if (const auto difference = PlanDifference(stored.plan, options.out, plan, "this command")) {
      throw UsageError("--resume", *difference);
    }
    if (stored.plan.ShardName() != plan.ShardName()) {
      throw UsageError("--resume", options.out + " holds " + stored.plan.ShardName() +
                                       ", this command runs " + plan.ShardName());
    }
    if (fs::exists(folder.episodes)) {
      Adopt(ReadEpisodes(folder.episodes, false), folder.episodes.string(), plan, list, done);
    }
    if (fs::exists(folder.journal)) {
      Adopt(ReadEpisodes(folder.journal, true), folder.journal.string(), plan, list, done);
    }
  } else {
    engine::CreateFolder(out);
  }

  std::vector<std::size_t> todo;
  std::size_t inShard = 0;
  for (const game::Episode& e : list) {
    if (plan.shard && !plan.shard->Holds(e.index)) continue;
    ++inShard;
    if (!done.contains(e.index)) todo.push_back(e.index);
  }
  const auto records = [&] {
    std::vector<game::EpisodeRecord> all;
    for (const auto& [index, record] : done) all.push_back(record);
    return all;
  };
  // The plan first, so that a run killed before its first episode ends can still be resumed.
  engine::WriteFileAtomically(folder.summary, SummaryJson(plan, records(), false).dump(2) + "\n");
  std::string start = game::EpisodeCsvHeader();
  for (const auto& [index, record] : done) start += game::EpisodeCsvRow(record);
  Journal journal(folder.journal, start);

  const auto begin = std::chrono::steady_clock::now();
  Progress progress("benchmark", inShard, "episodes", done.size());
  std::mutex mutex;
  {
    const engine::InterruptRequest interrupt(
        "\ndbugsim: stopping once the episodes under way end (Ctrl-C again to abandon them)\n");
    game::EpisodeOptions episodeOptions;
    episodeOptions.discomfortDistance = plan.discomfortDistance;
    engine::ForEachIndex(
        todo.size(), jobs,
        [&](std::size_t job) {
          const game::Episode& e = list[todo[job]];
          game::EpisodeRecord record =
              game::RunEpisode(scenes[e.scene], plan.planners[e.planner], e.seed, episodeOptions);
          record.episode = e.index;
          record.scene = plan.scenes[e.scene];
          const std::lock_guard lock(mutex);
          journal.Append(game::EpisodeCsvRow(record));
          done.emplace(e.index, std::move(record));
          progress.Update(done.size());
        },
        [] { return engine::InterruptRequest::Requested(); });
  }  // restores Ctrl-C once the workers have ended
  progress.Done();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  const std::vector<game::EpisodeRecord> all = records();
  if (all.size() < inShard) {
    engine::OutputBatch batch;
    batch.Add(folder.episodes, EpisodesCsv(all));
    batch.Add(folder.summary, SummaryJson(plan, all, false).dump(2) + "\n");
    batch.Commit();
    journal.Remove();
    std::cerr << "dbugsim: stopped with " << all.size() << " of " << inShard
              << " episodes done, kept in " << folder.episodes.string()
              << "; run the same command with --resume to continue\n";
    return kInterrupted;
  }
  const std::size_t ran = todo.size();
  if (plan.shard && plan.shard->n > 1) {
    engine::OutputBatch batch;
    batch.Add(folder.episodes, EpisodesCsv(all));
    batch.Add(folder.summary, SummaryJson(plan, all, true).dump(2) + "\n");
    batch.Commit();
    journal.Remove();
    std::cout << plan.ShardName() << ": " << all.size() << " episodes in "
              << folder.episodes.string()
              << "; combine the shards with `dbugsim merge SHARD... --out DIR`\n";
  } else {
    std::cout << WriteBenchmark(out, plan, suite, scenes, all, jobs);
    journal.Remove();
  }
  if (ran > 0) {
    std::cerr << "benchmark: " << ran << " episodes in " << seconds << " s on " << jobs
              << (jobs == 1 ? " worker" : " workers") << " (" << static_cast<double>(ran) / seconds
              << " episodes/s)\n";
  }
  return 0;
}

int Merge(const MergeOptions& options) {
  const fs::path out(options.out);
  if (Folder(out).Used()) {
    throw UsageError("--out",
                     options.out + " holds a benchmark already; merge into another folder");
  }
  std::vector<StoredPlan> shards;
  for (const std::string& dir : options.shards) {
    shards.push_back(ReadSummary(fs::path(dir) / "summary.json"));
    std::error_code error;
    if (fs::equivalent(out, dir, error)) {
      throw UsageError("--out", "must not be one of the shards");
    }
  }
  const BenchmarkPlan& first = shards.front().plan;
  for (std::size_t i = 1; i < shards.size(); ++i) {
    if (const auto difference =
            PlanDifference(first, options.shards[0], shards[i].plan, options.shards[i])) {
      throw UsageError("merge", "not shards of one benchmark: " + *difference);
    }
  }
  const auto sliceOf = [](const BenchmarkPlan& plan) { return plan.shard.value_or(game::Shard{}); };
  const std::uint64_t n = sliceOf(first).n;
  std::map<std::uint64_t, std::size_t> byShard;  // k -> which folder
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const game::Shard shard = sliceOf(shards[i].plan);
    if (shard.n != n) {
      throw UsageError("merge", options.shards[i] + " is a shard of " + std::to_string(shard.n) +
                                    ", " + options.shards[0] + " of " + std::to_string(n));
    }
    if (const auto [at, added] = byShard.emplace(shard.k, i); !added) {
      throw UsageError("merge", shards[i].plan.ShardName() + " is given twice: " +
                                    options.shards[at->second] + " and " + options.shards[i]);
    }
    if (!shards[i].complete) {
      throw UsageError("merge", options.shards[i] + " (" + shards[i].plan.ShardName() +
                                    ") is not finished: " + std::to_string(shards[i].done) +
                                    " episodes done; finish it with its command and --resume");
    }
  }
  std::string missing;
  for (std::uint64_t k = 1; k <= n; ++k) {
    if (!byShard.contains(k)) {
      missing +=
          (missing.empty() ? "shard " : ", shard ") + std::to_string(k) + "/" + std::to_string(n);
    }
  }
  if (!missing.empty()) throw UsageError("merge", missing + " missing");

  BenchmarkPlan plan = first;
  plan.shard.reset();
  const std::vector<game::Episode> list = plan.EpisodeList();
  std::map<std::size_t, game::EpisodeRecord> done;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const fs::path file = fs::path(options.shards[i]) / "episodes.csv";
    std::map<std::size_t, game::EpisodeRecord> mine;
    Adopt(ReadEpisodes(file, false), file.string(), shards[i].plan, list, mine);
    const game::Shard shard = sliceOf(shards[i].plan);
    for (const game::Episode& e : list) {
      if (shard.Holds(e.index) && !mine.contains(e.index)) {
        throw engine::InputError(file.string(), 0, 0,
                                 "episode " + std::to_string(e.index) + " (" +
                                     plan.scenes[e.scene] + ", " + plan.planners[e.planner] +
                                     ", seed " + std::to_string(e.seed) + ") is missing");
      }
    }
    done.merge(mine);
  }

  const std::string suitePath = options.suite.value_or(plan.suitePath);
  const game::Suite suite = game::LoadSuite(suitePath);
  BenchmarkPlan reloaded = plan;
  reloaded.scenes.clear();
  for (const game::SuiteScene& scene : suite.scenes) reloaded.scenes.push_back(scene.id);
  if (reloaded.scenes != plan.scenes || PlanFingerprint(suite, plan) != plan.fingerprint) {
    throw UsageError(options.suite ? "--suite" : "merge",
                     "the suite at " + suitePath + " is not the one the shards ran (fingerprint " +
                         plan.fingerprint + ")" +
                         (options.suite ? "" : "; give the one they ran with --suite"));
  }
  engine::CreateFolder(out);
  std::vector<game::EpisodeRecord> all;
  for (auto& [index, record] : done) all.push_back(std::move(record));
  std::cout << WriteBenchmark(out, plan, suite, ParseScenes(suite, plan), all,
                              WorkerCount(options.jobs));
  return 0;
}

}  // namespace cli
