// Running a benchmark into its folder, resuming it, and merging its shards.
#include "game/eval/benchmark.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

#include "benchmark_files.h"
#include "engine/file_input.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "game/core/request_error.h"
#include "game/planners/planner.h"
#include "game/world/work_budget.h"

namespace game {

namespace fs = std::filesystem;

namespace {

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

// Episodes read back from a folder's files, with the file each came from.
struct Adopted {
  std::map<std::size_t, EpisodeRecord> records;
  std::map<std::size_t, std::string> files;
};

// Checks records read back from file against the plan: each is an episode of the list, in the
// slice, with that episode's scene, planner and seed. Adds them to done. A second copy of an
// episode (a journal repeats what episodes.csv holds) must be the same to the last digit.
void Adopt(const std::vector<EpisodeRecord>& records, const std::string& file,
           const BenchmarkPlan& plan, const std::vector<Episode>& list, Adopted& done) {
  for (const EpisodeRecord& record : records) {
    const std::string what = "episode " + std::to_string(record.episode);
    if (record.episode >= list.size()) {
      throw engine::InputError(
          file, 0, 0, what + " is beyond the plan's " + std::to_string(list.size()) + " episodes");
    }
    const Episode& e = list[record.episode];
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
    if (const auto known = done.records.find(record.episode); known != done.records.end()) {
      if (EpisodeCsvRow(known->second) != EpisodeCsvRow(record)) {
        throw engine::InputError(file, 0, 0,
                                 what +
                                     " is here twice with different values, or differs from "
                                     "its row in " +
                                     done.files[record.episode]);
      }
      continue;
    }
    done.records.emplace(record.episode, record);
    done.files.emplace(record.episode, file);
  }
}

// Holds a folder for one benchmark or merge at a time (an advisory lock on the folder itself,
// released when the process ends however it ends), so that two started together on one folder
// do not write into each other's files.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& folder) {
    m_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (m_fd < 0) {
      throw engine::OutputError(folder.string() +
                                ": cannot open the folder: " + std::strerror(errno));
    }
    if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(m_fd);
      if (error == EWOULDBLOCK) {
        throw RequestError("out", folder.string() +
                                      " is being written by another benchmark or merge; wait for "
                                      "it to end, or choose another folder");
      }
      throw engine::OutputError(folder.string() +
                                ": cannot lock the folder: " + std::strerror(error));
    }
  }
  ~FolderLock() { ::close(m_fd); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int m_fd = -1;
};

std::vector<EpisodeRecord> ReadEpisodes(const fs::path& file, bool tornTail) {
  return ParseEpisodeCsv(engine::ReadFileBounded(file, kMaxCsvBytes, "episodes file"),
                         file.string(), tornTail);
}

// Finished episodes' rows appended as they come, so that a run killed outright (SIGKILL, a node
// lost) loses only the episodes under way; a resumed run reads it.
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

// The planners a request names: the paper's and then the rest if none.
std::vector<std::string> PlannersOf(const BenchmarkRequest& request) {
  std::vector<std::string> planners = request.planners;
  if (planners.empty()) {
    // The paper's first (D-Bug0 the one the others are paired with), then the rest.
    planners = PaperPlanners();
    for (const std::string& name : PlannerNames()) {
      if (std::find(planners.begin(), planners.end(), name) == planners.end()) {
        planners.push_back(name);
      }
    }
  }
  for (std::size_t p = 0; p < planners.size(); ++p) {
    const auto entry = ParsePlannerEntry(planners[p]);
    if (const auto* problem = std::get_if<std::string>(&entry)) {
      throw RequestError("planners", *problem);
    }
    for (std::size_t q = 0; q < p; ++q) {
      if (planners[p] == planners[q]) {
        throw RequestError("planners", planners[p] + " is named twice");
      }
    }
  }
  return planners;
}

// What can be checked of a request before its suite is read.
void CheckRequest(const BenchmarkRequest& request) {
  if (request.seeds < 1 || request.seeds > kMaxBenchmarkSeeds) {
    throw RequestError("seeds", "must be between 1 and " + std::to_string(kMaxBenchmarkSeeds));
  }
  if (request.seedBase > UINT64_MAX - request.seeds) {
    throw RequestError("seed_base", "seed-base + seeds must stay below 2^64");
  }
  if (!std::isfinite(request.discomfortDistance) || request.discomfortDistance < 0.0) {
    throw RequestError("discomfort_distance", "must be a distance of 0 m or more");
  }
  if (request.jobs < 1) throw RequestError("jobs", "must be at least 1");
  if (request.shard && (request.shard->k < 1 || request.shard->k > request.shard->n ||
                        request.shard->n > kMaxShards)) {
    throw RequestError("shard", "expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards));
  }
  if (request.out.empty()) throw RequestError("out", "must name a folder");
  std::error_code error;
  if (fs::exists(request.out, error) && !fs::is_directory(request.out, error)) {
    throw RequestError("out", request.out + " is not a folder");
  }
}

// The plan of a checked request (its planners checked too) on its suite.
BenchmarkPlan PlanOf(const BenchmarkRequest& request, std::vector<std::string> planners,
                     const Suite& suite) {
  BenchmarkPlan plan;
  plan.version = DBUGSIM_VERSION;
  plan.suite = request.suite;
  plan.suitePath = fs::absolute(request.suite).lexically_normal().string();
  plan.suiteName = suite.name;
  for (const SuiteScene& scene : suite.scenes) plan.scenes.push_back(scene.id);
  plan.planners = std::move(planners);
  plan.seeds = request.seeds;
  plan.seedBase = request.seedBase;
  plan.settings = request.settings;
  plan.unlimitedWork = request.unlimitedWork;
  plan.discomfortDistance = request.discomfortDistance;
  plan.shard = request.shard;
  if (plan.Episodes() > kMaxBenchmarkEpisodes) {
    throw RequestError("seeds", std::to_string(plan.Episodes()) + " episodes; at most " +
                                    std::to_string(kMaxBenchmarkEpisodes) + " in one benchmark");
  }
  plan.fingerprint = PlanFingerprint(suite, plan);
  return plan;
}

}  // namespace

BenchmarkResult RunBenchmark(const BenchmarkRequest& request, const BenchmarkHooks& hooks) {
  CheckRequest(request);
  std::vector<std::string> planners = PlannersOf(request);  // before a long suite loads
  const fs::path out(request.out);
  const Suite suite = LoadSuite(request.suite);
  const BenchmarkPlan plan = PlanOf(request, std::move(planners), suite);
  const std::vector<Scenario> scenes = ParseScenes(suite, plan);
  for (const Scenario& scene : scenes) {
    for (const std::string& warning : scene.warnings) {
      if (hooks.warning) hooks.warning(warning);
    }
  }
  if (!plan.unlimitedWork) {
    for (const auto& name : plan.planners) {
      const std::string planner = std::get<PlannerEntry>(ParsePlannerEntry(name)).planner;
      for (const Scenario& scene : scenes) {
        if (const auto problem = RunWorkProblem(scene, planner)) {
          throw engine::InputError(scene.path, 0, 0, *problem);
        }
      }
    }
  }

  engine::CreateFolder(out);
  const FolderLock lock(out);
  const Folder folder(out);
  const std::vector<Episode> list = plan.EpisodeList();
  Adopted adopted;
  if (folder.Used()) {
    if (!request.resume) {
      throw RequestError("out", request.out +
                                    " holds a benchmark already; continue it with --resume, or "
                                    "choose another folder");
    }
    if (!fs::exists(folder.summary)) {
      throw engine::InputError(folder.summary.string(), 0, 0,
                               "missing: the folder holds benchmark files but no summary to "
                               "resume from");
    }
    const StoredPlan stored = ReadSummary(folder.summary);
    if (const auto difference = PlanDifference(stored.plan, request.out, plan, "this command")) {
      throw RequestError("resume", *difference);
    }
    if (stored.plan.ShardName() != plan.ShardName()) {
      throw RequestError("resume", request.out + " holds " + stored.plan.ShardName() +
                                       ", this command runs " + plan.ShardName());
    }
    if (fs::exists(folder.episodes)) {
      Adopt(ReadEpisodes(folder.episodes, false), folder.episodes.string(), plan, list, adopted);
    }
    if (fs::exists(folder.journal)) {
      Adopt(ReadEpisodes(folder.journal, true), folder.journal.string(), plan, list, adopted);
    }
  }
  std::map<std::size_t, EpisodeRecord>& done = adopted.records;

  std::vector<Episode> todo;
  std::size_t inShard = 0;
  for (const Episode& e : list) {
    if (plan.shard && !plan.shard->Holds(e.index)) continue;
    ++inShard;
    if (!done.contains(e.index)) todo.push_back(e);
  }
  const auto records = [&] {
    std::vector<EpisodeRecord> all;
    for (const auto& [index, record] : done) all.push_back(record);
    return all;
  };
  // The plan first, so that a run killed before its first episode ends can still be resumed.
  engine::WriteFileAtomically(folder.summary, SummaryJson(plan, records(), false).dump(2) + "\n");
  std::string start = EpisodeCsvHeader();
  for (const auto& [index, record] : done) start += EpisodeCsvRow(record);
  Journal journal(folder.journal, start);

  const auto begin = std::chrono::steady_clock::now();
  if (hooks.progress) hooks.progress(done.size(), inShard);
  std::vector<const Scenario*> scenePointers;
  for (const Scenario& scene : scenes) scenePointers.push_back(&scene);
  BatchOptions batch;
  batch.jobs = request.jobs;
  batch.episode.discomfortDistance = plan.discomfortDistance;
  batch.stop = hooks.stop;
  BenchmarkResult result;
  result.ran = RunBatch(scenePointers, plan.planners, todo, batch,
                        [&](const Episode& e, MeasuredEpisode&& measured) {
                          EpisodeRecord& record = measured.record;
                          record.episode = e.index;
                          record.scene = plan.scenes[e.scene];
                          journal.Append(EpisodeCsvRow(record));
                          done.emplace(e.index, std::move(record));
                          if (hooks.progress) hooks.progress(done.size(), inShard);
                        });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  const std::vector<EpisodeRecord> all = records();
  result.scope = plan.ShardName();
  result.done = all.size();
  result.total = inShard;
  result.episodes = folder.episodes;
  if (all.size() < inShard || (plan.shard && plan.shard->n > 1)) {
    result.status = all.size() < inShard ? BenchmarkResult::Status::Stopped
                                         : BenchmarkResult::Status::ShardComplete;
    result.summary =
        SummaryJson(plan, all, result.status == BenchmarkResult::Status::ShardComplete).dump(2) +
        "\n";
    engine::OutputBatch files;
    files.Add(folder.episodes, EpisodesCsv(all));
    files.Add(folder.summary, result.summary);
    files.Commit();
  } else {
    result.status = BenchmarkResult::Status::Complete;
    const BenchmarkTexts texts = WriteBenchmark(out, plan, suite, scenes, all, request.jobs);
    result.report = texts.report;
    result.summary = texts.summary;
  }
  journal.Remove();
  return result;
}

BenchmarkResult MergeBenchmark(const MergeRequest& request) {
  if (request.shards.empty()) throw RequestError("shards", "name at least one shard's folder");
  if (request.jobs < 1) throw RequestError("jobs", "must be at least 1");
  const fs::path out(request.out);
  if (request.out.empty()) throw RequestError("out", "must name a folder");
  if (Folder(out).Used()) {
    throw RequestError("out",
                       request.out + " holds a benchmark already; merge into another folder");
  }
  std::vector<StoredPlan> shards;
  for (const std::string& dir : request.shards) {
    shards.push_back(ReadSummary(fs::path(dir) / "summary.json"));
    std::error_code error;
    if (fs::equivalent(out, dir, error)) throw RequestError("out", "must not be one of the shards");
  }
  const BenchmarkPlan& first = shards.front().plan;
  for (std::size_t i = 1; i < shards.size(); ++i) {
    if (const auto difference =
            PlanDifference(first, request.shards[0], shards[i].plan, request.shards[i])) {
      throw RequestError("shards", "not shards of one benchmark: " + *difference);
    }
  }
  const auto sliceOf = [](const BenchmarkPlan& plan) { return plan.shard.value_or(Shard{}); };
  const std::uint64_t n = sliceOf(first).n;
  std::map<std::uint64_t, std::size_t> byShard;  // k -> which folder
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const Shard shard = sliceOf(shards[i].plan);
    if (shard.n != n) {
      throw RequestError("shards", request.shards[i] + " is a shard of " + std::to_string(shard.n) +
                                       ", " + request.shards[0] + " of " + std::to_string(n));
    }
    if (const auto [at, added] = byShard.emplace(shard.k, i); !added) {
      throw RequestError("shards", shards[i].plan.ShardName() + " is given twice: " +
                                       request.shards[at->second] + " and " + request.shards[i]);
    }
    if (!shards[i].complete) {
      throw RequestError("shards", request.shards[i] + " (" + shards[i].plan.ShardName() +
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
  if (!missing.empty()) throw RequestError("shards", missing + " missing");

  BenchmarkPlan plan = first;
  plan.shard.reset();
  const std::vector<Episode> list = plan.EpisodeList();
  std::map<std::size_t, EpisodeRecord> done;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const fs::path file = fs::path(request.shards[i]) / "episodes.csv";
    // The episodes as the shard finished them: read, checked against the plan, then against the
    // fingerprint its summary holds.
    const std::string text = engine::ReadFileBounded(file, kMaxCsvBytes, "episodes file");
    const std::vector<EpisodeRecord> records = ParseEpisodeCsv(text, file.string());
    Adopted mine;
    Adopt(records, file.string(), shards[i].plan, list, mine);
    if (!shards[i].episodesFingerprint) {
      throw engine::InputError((fs::path(request.shards[i]) / "summary.json").string(), 0, 0,
                               "no fingerprint of the shard's episodes (episodes_fingerprint)");
    }
    if (const std::string given = EpisodesFingerprint(text);
        given != *shards[i].episodesFingerprint) {
      throw engine::InputError(file.string(), 0, 0,
                               "not the episodes the shard finished with (its summary.json's "
                               "episodes_fingerprint is " +
                                   *shards[i].episodesFingerprint + ", these give " + given +
                                   "): changed since");
    }
    const Shard shard = sliceOf(shards[i].plan);
    for (const Episode& e : list) {
      if (shard.Holds(e.index) && !mine.records.contains(e.index)) {
        throw engine::InputError(file.string(), 0, 0,
                                 "episode " + std::to_string(e.index) + " (" +
                                     plan.scenes[e.scene] + ", " + plan.planners[e.planner] +
                                     ", seed " + std::to_string(e.seed) + ") is missing");
      }
    }
    done.merge(mine.records);
  }

  const std::string suitePath = request.suite.value_or(plan.suitePath);
  const Suite suite = LoadSuite(suitePath);
  BenchmarkPlan reloaded = plan;
  reloaded.scenes.clear();
  for (const SuiteScene& scene : suite.scenes) reloaded.scenes.push_back(scene.id);
  if (reloaded.scenes != plan.scenes || PlanFingerprint(suite, plan) != plan.fingerprint) {
    throw RequestError(request.suite ? "suite" : "shards",
                       "the suite at " + suitePath +
                           " is not the one the shards ran (fingerprint " + plan.fingerprint + ")" +
                           (request.suite ? "" : "; give the one they ran with --suite"));
  }
  engine::CreateFolder(out);
  const FolderLock lock(out);
  if (Folder(out).Used()) {
    throw RequestError("out",
                       request.out + " holds a benchmark already; merge into another folder");
  }
  std::vector<EpisodeRecord> all;
  for (auto& [index, record] : done) all.push_back(std::move(record));
  BenchmarkResult result;
  result.status = BenchmarkResult::Status::Complete;
  result.scope = plan.ShardName();
  result.done = result.total = all.size();
  result.episodes = out / "episodes.csv";
  const BenchmarkTexts texts =
      WriteBenchmark(out, plan, suite, ParseScenes(suite, plan), all, request.jobs);
  result.report = texts.report;
  result.summary = texts.summary;
  return result;
}

}  // namespace game
