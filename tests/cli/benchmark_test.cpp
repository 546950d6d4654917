// `dbugsim benchmark` and `dbugsim merge` as a user runs them: outputs, shards merged with GNU
// parallel, refusals, and Ctrl-C then --resume.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "cli_support.h"

extern char** environ;

namespace {

using cli_test::Dbugsim;
using cli_test::Scratch;
using cli_test::Slurp;
namespace fs = std::filesystem;

// episodes.csv without the columns that depend on the machine, exec_time_s and all after it
// (docs/benchmark.md): what must be the same from run to run.
std::string WithoutTiming(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, kept;
  std::getline(in, line);
  const std::size_t at = line.find(",exec_time_s");
  EXPECT_NE(at, std::string::npos) << line;
  const auto fields = std::count(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(at), ',');
  do {
    std::size_t cut = 0;
    for (auto i = 0; i <= fields && cut != std::string::npos; ++i) cut = line.find(',', cut + 1);
    kept += line.substr(0, cut) + "\n";
  } while (std::getline(in, line));
  return kept;
}

std::size_t Lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A suite of the paper's scenario and two circle-crossing scenes.
std::string WriteSuite(const Scratch& scratch) {
  const std::string path = scratch / "suite.yaml";
  std::ofstream(path) << "suite: small\nscenes:\n  - " DBUGSIM_SOURCE_DIR
                         "/scenarios/paper.yaml\n  - generate: circle_crossing\n    count: 2\n"
                         "    seed: 3\n    parameters: {humans: 3}\n";
  return path;
}

const std::string kPlan = " --planners bug0+,orca,dbug0 --seeds 2";

TEST(Benchmark, WritesEpisodesSummaryReportAndPictures) {
  const Scratch scratch("benchmark_outputs");
  const std::string suite = WriteSuite(scratch);
  const auto run = Dbugsim("benchmark " + suite + kPlan + " --jobs 2 --out " + (scratch / "out"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string csv = Slurp(scratch / "out/episodes.csv");
  ASSERT_EQ(Lines(csv), 1u + 3 * 2 * 3);  // header, scenes x seeds x planners
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "episode,scene,planner,seed,outcome,reached,time_to_goal_s,path_length_m,"
      "straight_line_m,spl,min_clearance_m,min_clearance_swept_m,collision_ticks,"
      "collision_events,swept_contact_events,discomfort_frequency,"
      "angular_acceleration_radps2,jerk_mps3,jerk_peak_mps3,ticks,optimisations,"
      "crowdnav_danger_distance_m,crowdnav_danger_frequency,crowdnav_danger_steps,"
      "crowdnav_return,crowdnav_steps,path_length_ratio,social_intrusion_time_s,social_intrusions,"
      "social_min_person_distance_m,social_min_time_to_collision_s,"
      "social_path_irregularity_radpm,social_personal_space_compliance,"
      "social_stalled_time_s,spl_geodesic,exec_time_s,"
      "planner_cpu_mean_s,planner_cpu_p50_s,planner_cpu_p99_s,planner_cpu_max_s,"
      "global_plan_mean_s,global_plan_max_s");
  // The summary counts what the rows say.
  const auto summary = nlohmann::json::parse(Slurp(scratch / "out/summary.json"));
  EXPECT_TRUE(summary["complete"].get<bool>());
  for (const std::string planner : {"bug0+", "orca", "dbug0"}) {
    std::size_t successes = 0;
    std::istringstream rows(csv);
    for (std::string line; std::getline(rows, line);) {
      successes += line.find("," + planner + ",") != std::string::npos &&
                   line.find(",success,") != std::string::npos;
    }
    EXPECT_EQ(summary["results"][planner]["episodes"].get<int>(), 6) << planner;
    EXPECT_EQ(summary["results"][planner]["success"]["count"].get<std::size_t>(), successes);
  }
  // The report, printed and written, with its pictures.
  const std::string report = Slurp(scratch / "out/report.md");
  EXPECT_EQ(run.out, report);
  for (const char* part :
       {"## Outcomes (95 % Wilson intervals)", "| dbug0 | 6 |", "## Paired comparisons with bug0+",
        "### dbug0: ", "(figures/success_rate.png)"}) {
    EXPECT_NE(report.find(part), std::string::npos) << part;
  }
  for (const char* picture : {"success_rate", "time_to_goal", "path_length", "planner_cpu",
                              "worst_bug0+", "worst_orca", "worst_dbug0"}) {
    const std::string png = Slurp(scratch / ("out/figures/" + std::string(picture) + ".png"));
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << picture;
  }
  // One worker gives the same episodes.
  const auto single =
      Dbugsim("benchmark " + suite + kPlan + " --jobs 1 --out " + (scratch / "one"));
  ASSERT_EQ(single.status, 0) << single.err;
  EXPECT_EQ(WithoutTiming(Slurp(scratch / "one/episodes.csv")), WithoutTiming(csv));

  // A folder that holds a benchmark is not written over.
  const auto again = Dbugsim("benchmark " + suite + kPlan + " --out " + (scratch / "out"));
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("holds a benchmark already; continue it with --resume"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(Slurp(scratch / "out/episodes.csv"), csv);
  // --resume of a finished benchmark runs nothing and writes the same episodes.
  const auto resumed =
      Dbugsim("benchmark " + suite + kPlan + " --resume --out " + (scratch / "out"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(Slurp(scratch / "out/episodes.csv"), csv);
  // ... but not with another plan.
  const auto other = Dbugsim("benchmark " + suite + " --planners bug0+ --seeds 2 --resume --out " +
                             (scratch / "out"));
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("has planners bug0+,orca,dbug0, this command has bug0+"),
            std::string::npos)
      << other.err;
}

// The ETH/UCY suite: 100 episodes among recorded people per planner, in one command, the same
// twice.
TEST(Benchmark, TheEthUcySuiteRunsInOneCommandTheSameTwice) {
  const Scratch scratch("benchmark_eth_ucy");
  const std::string suite = DBUGSIM_SOURCE_DIR "/scenarios/suites/eth_ucy.yaml";
  for (const char* out : {"first", "second"}) {
    const auto run =
        Dbugsim("benchmark " + suite + " --planners bug0+,orca --out " + (scratch / out));
    ASSERT_EQ(run.status, 0) << run.err;
  }
  const std::string csv = Slurp(scratch / "first/episodes.csv");
  EXPECT_EQ(Lines(csv), 1u + 100 * 2);
  for (const char* scene : {"pedestrians-s1-0001", "pedestrians-s5-0020"}) {
    EXPECT_NE(csv.find(scene), std::string::npos) << scene;
  }
  EXPECT_EQ(WithoutTiming(Slurp(scratch / "second/episodes.csv")), WithoutTiming(csv));
}

TEST(Benchmark, FourShardsFromGnuParallelMergeIntoTheSingleRun) {
  const Scratch scratch("benchmark_shards");
  const std::string suite = WriteSuite(scratch);
  const auto single = Dbugsim("benchmark " + suite + kPlan + " --out " + (scratch / "single"));
  ASSERT_EQ(single.status, 0) << single.err;
  // As the README's one-liner runs them.
  const std::string parallel = "parallel --halt now,fail=1 -j2 '" DBUGSIM_BINARY "' benchmark " +
                               suite + kPlan + " --jobs 1 --shard {}/4 --out " +
                               (scratch / "shard-{}") + " ::: 1 2 3 4";
  ASSERT_EQ(std::system(("cd '" + scratch / "" + "' && " + parallel + " >/dev/null").c_str()), 0);
  const auto merged = Dbugsim("merge " + (scratch / "shard-1") + " " + (scratch / "shard-2") + " " +
                              (scratch / "shard-3") + " " + (scratch / "shard-4") + " --out " +
                              (scratch / "merged"));
  ASSERT_EQ(merged.status, 0) << merged.err;
  const std::string csv = Slurp(scratch / "merged/episodes.csv");
  EXPECT_EQ(Lines(csv), 19u);
  EXPECT_EQ(WithoutTiming(csv), WithoutTiming(Slurp(scratch / "single/episodes.csv")));
  // A shard holds its slice only: episodes 1, 5, 9, ... in shard 2/4.
  const std::string shard = Slurp(scratch / "shard-2/episodes.csv");
  EXPECT_EQ(Lines(shard), 1u + 18 / 4 + 1);
  EXPECT_EQ(shard.substr(shard.find('\n') + 1, 2), "1,");

  // A missing shard is named; so is one given twice; a shard of another plan is refused.
  const auto missing = Dbugsim("merge " + (scratch / "shard-1") + " " + (scratch / "shard-2") +
                               " " + (scratch / "shard-4") + " --out " + (scratch / "m2"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("merge: shard 3/4 missing"), std::string::npos) << missing.err;
  const auto twice = Dbugsim("merge " + (scratch / "shard-1") + " " + (scratch / "shard-1") +
                             " --out " + (scratch / "m3"));
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("shard 1/4 is given twice"), std::string::npos) << twice.err;
  const auto other =
      Dbugsim("benchmark " + suite + " --planners bug0+,orca --seeds 2 --shard 3/4 " + "--out " +
              (scratch / "other-3"));
  ASSERT_EQ(other.status, 0) << other.err;
  const auto mixed =
      Dbugsim("merge " + (scratch / "shard-1") + " " + (scratch / "shard-2") + " " +
              (scratch / "other-3") + " " + (scratch / "shard-4") + " --out " + (scratch / "m4"));
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find("not shards of one benchmark: " + (scratch / "shard-1") +
                           " has planners bug0+,orca,dbug0, " + (scratch / "other-3") +
                           " has bug0+,orca"),
            std::string::npos)
      << mixed.err;
  EXPECT_FALSE(fs::exists(scratch / "m2"));
  EXPECT_FALSE(fs::exists(scratch / "m4"));
}

// A stand-in for Slurm's sbatch that runs what it is given at once, in order: every task of an
// array, then (being called second) the dependent job. It prints job ids as --parsable does.
constexpr const char* kFakeSbatch = R"(#!/usr/bin/env bash
set -euo pipefail
array="" output=/dev/null
while [[ $1 == --* ]]; do
  case $1 in
    --array=*) array=${1#--array=} ;;
    --export=*) IFS=, read -ra pairs <<<"${1#--export=}"
                for pair in "${pairs[@]}"; do [[ $pair == *=* ]] && export "$pair"; done ;;
    --dependency=afterok:*) echo "${1#--dependency=}" >>"$SBATCH_LOG" ;;
  esac
  echo "sbatch option $1" >>"$SBATCH_LOG"
  shift
done
script=$1; shift
if [[ -n $array ]]; then
  for ((k = ${array%-*}; k <= ${array#*-}; k++)); do
    SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=1 bash "$script" "$@" >>"$SBATCH_LOG" 2>&1
  done
  echo 41
else
  SLURM_CPUS_PER_TASK=1 bash "$script" "$@" >>"$SBATCH_LOG" 2>&1
  echo 42
fi
)";

TEST(Benchmark, TheSlurmScriptRunsAShardPerTaskThenTheMerge) {
  const Scratch scratch("benchmark_slurm");
  const std::string suite = WriteSuite(scratch);
  fs::create_directories(scratch / "bin");
  std::ofstream(scratch / "bin/sbatch") << kFakeSbatch;
  fs::permissions(scratch / "bin/sbatch", fs::perms::owner_all);
  // The binary behind a path with a comma, which --export would split.
  fs::create_directories(scratch / "dbug,sim");
  std::ofstream(scratch / "dbug,sim/dbugsim") << "#!/bin/sh\nexec '" DBUGSIM_BINARY "' \"$@\"\n";
  fs::permissions(scratch / "dbug,sim/dbugsim", fs::perms::owner_all);
  const std::string command =
      "PATH='" + scratch / "bin" + "':\"$PATH\" SBATCH_LOG='" + scratch / "log" + "' DBUGSIM='" +
      scratch / "dbug,sim/dbugsim" +
      "' DBUGSIM_CPUS=3 bash '" DBUGSIM_SOURCE_DIR "/tools/cluster/benchmark.sbatch' 3 '" + suite +
      "' '" + scratch / "out" + "'" + kPlan + " >'" + scratch / "said" + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << Slurp(scratch / "log") << Slurp(scratch / "said");
  EXPECT_NE(Slurp(scratch / "said").find("submitted shards as job 41 and the merge as job 42"),
            std::string::npos);
  const std::string log = Slurp(scratch / "log");
  EXPECT_NE(log.find("afterok:41"), std::string::npos);
  // A cancelled or failed task ends the merge job instead of leaving it waiting for ever; a
  // requeued task appends to its log; the cores are the ones asked for.
  EXPECT_NE(log.find("sbatch option --kill-on-invalid-dep=yes"), std::string::npos) << log;
  EXPECT_NE(log.find("sbatch option --open-mode=append"), std::string::npos) << log;
  EXPECT_NE(log.find("sbatch option --cpus-per-task=3"), std::string::npos) << log;
  for (const char* shard : {"shard-1", "shard-2", "shard-3"}) {
    EXPECT_TRUE(fs::exists(scratch / ("out/" + std::string(shard) + "/episodes.csv"))) << shard;
  }
  const auto single = Dbugsim("benchmark " + suite + kPlan + " --out " + (scratch / "single"));
  ASSERT_EQ(single.status, 0) << single.err;
  const std::string merged = Slurp(scratch / "out/merged/episodes.csv");
  EXPECT_EQ(WithoutTiming(merged), WithoutTiming(Slurp(scratch / "single/episodes.csv")));
  // The same command again (after a time limit, say) finishes: the shards have nothing left to
  // run and the merge already done stays as it is.
  ASSERT_EQ(std::system(command.c_str()), 0) << Slurp(scratch / "log") << Slurp(scratch / "said");
  EXPECT_NE(Slurp(scratch / "log").find("merged holds the merged benchmark already"),
            std::string::npos);
  EXPECT_EQ(Slurp(scratch / "out/merged/episodes.csv"), merged);
}

TEST(Benchmark, DamagedOutputsAreNamedAndLeftAlone) {
  const Scratch scratch("benchmark_damage");
  const std::string paper = DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml";
  const auto run =
      Dbugsim("benchmark " + paper + " --planners bug0+ --seeds 3 --out " + (scratch / "out"));
  ASSERT_EQ(run.status, 0) << run.err;
  // A row that is not this plan's episode.
  const std::string csv = Slurp(scratch / "out/episodes.csv");
  std::string damaged = csv;
  damaged.replace(damaged.find(",bug0+,2,"), 9, ",bug0-,2,");
  std::ofstream(scratch / "out/episodes.csv") << damaged;
  const auto resumed = Dbugsim("benchmark " + paper +
                               " --planners bug0+ --seeds 3 --resume --out " + (scratch / "out"));
  EXPECT_EQ(resumed.status, 2);
  EXPECT_NE(resumed.err.find(scratch / "out/episodes.csv" +
                             ": episode 1 is paper.yaml / bug0- / seed 2 but the plan has "
                             "paper.yaml / bug0+ / seed 2"),
            std::string::npos)
      << resumed.err;
  EXPECT_EQ(Slurp(scratch / "out/episodes.csv"), damaged);
  // A cell that is not a number, named by line and column.
  damaged = csv;
  damaged.replace(damaged.rfind(",433,"), 5, ",x,");
  std::ofstream(scratch / "out/episodes.csv") << damaged;
  const auto merged = Dbugsim("merge " + (scratch / "out") + " --out " + (scratch / "merged"));
  EXPECT_EQ(merged.status, 2);
  EXPECT_NE(merged.err.find(scratch / "out/episodes.csv" + ":4:"), std::string::npos) << merged.err;
  EXPECT_FALSE(fs::exists(scratch / "merged"));
  // A summary that is not one.
  std::ofstream(scratch / "out/summary.json") << "{\"dbugsim\": 3}";
  const auto broken = Dbugsim("merge " + (scratch / "out") + " --out " + (scratch / "merged"));
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find(scratch / "out/summary.json" + ": not a benchmark summary"),
            std::string::npos)
      << broken.err;
}

TEST(Benchmark, MergeRefusesShardsWhoseEpisodesChangedOrRepeatDifferently) {
  const Scratch scratch("benchmark_tampered");
  const std::string paper = DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml";
  for (const char* k : {"1", "2"}) {
    const auto shard = Dbugsim("benchmark " + paper + " --planners bug0+ --seeds 4 --shard " + k +
                               "/2 --out " + (scratch / ("s" + std::string(k))));
    ASSERT_EQ(shard.status, 0) << shard.err;
  }
  const std::string shards = (scratch / "s1") + " " + (scratch / "s2");
  const std::string csv = Slurp(scratch / "s1/episodes.csv");
  // Its first episode's row again with another outcome: two different rows for one episode.
  const std::size_t first = csv.find('\n') + 1;
  std::string row = csv.substr(first, csv.find('\n', first) + 1 - first);
  const std::size_t outcome = row.find(",collision,");
  ASSERT_NE(outcome, std::string::npos) << row;  // Bug0 grazes an obstacle of the paper's scene
  row.replace(outcome, 11, ",timeout,");
  std::ofstream(scratch / "s1/episodes.csv") << csv + row;
  const auto twice = Dbugsim("merge " + shards + " --out " + (scratch / "m1"));
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find(scratch / "s1/episodes.csv" + ": episode 0 is here twice with different "
                                                         "values"),
            std::string::npos)
      << twice.err;
  // The same row twice is the same episode, but the file is not what the shard finished with.
  std::ofstream(scratch / "s1/episodes.csv") << csv + csv.substr(first);
  const auto repeated = Dbugsim("merge " + shards + " --out " + (scratch / "m2"));
  EXPECT_EQ(repeated.status, 2);
  EXPECT_NE(
      repeated.err.find(scratch / "s1/episodes.csv" + ": not the episodes the shard finished with"),
      std::string::npos)
      << repeated.err;
  // A value edited into another valid one is found by the summary's fingerprint too.
  std::string edited = csv;
  const std::size_t path = edited.find(",4.");
  ASSERT_NE(path, std::string::npos);
  edited.replace(path, 3, ",5.");
  std::ofstream(scratch / "s1/episodes.csv") << edited;
  const auto changed = Dbugsim("merge " + shards + " --out " + (scratch / "m3"));
  EXPECT_EQ(changed.status, 2);
  EXPECT_NE(changed.err.find("changed since"), std::string::npos) << changed.err;
  EXPECT_FALSE(fs::exists(scratch / "m1/episodes.csv") || fs::exists(scratch / "m2/episodes.csv") ||
               fs::exists(scratch / "m3/episodes.csv"));
  // Put back, the shards merge.
  std::ofstream(scratch / "s1/episodes.csv") << csv;
  const auto merged = Dbugsim("merge " + shards + " --out " + (scratch / "m4"));
  EXPECT_EQ(merged.status, 0) << merged.err;
}

// Starts dbugsim in the background; its output goes to files in folder.
pid_t Start(const std::vector<std::string>& arguments, const std::string& folder) {
  std::vector<char*> argv{const_cast<char*>(DBUGSIM_BINARY)};
  for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, (folder + "/stdout").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (folder + "/stderr").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, DBUGSIM_BINARY, &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  return error == 0 ? pid : -1;
}

// Waits until the file holds at least lines lines (the journal's header and rows).
bool WaitForLines(const std::string& file, std::size_t lines) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    if (Lines(Slurp(file)) >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Benchmark, CtrlCKeepsWhatIsDoneAndResumeFinishesItAsIfUninterrupted) {
  const Scratch scratch("benchmark_interrupt");
  const std::string paper = DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml";
  const auto plan = [&](const std::string& out) {
    return std::vector<std::string>{"benchmark", paper,    "--planners", "dbug0", "--seeds",
                                    "24",        "--jobs", "1",          "--out", out};
  };
  const auto whole =
      Dbugsim("benchmark " + paper + " --planners dbug0 --seeds 24 --out " + (scratch / "whole"));
  ASSERT_EQ(whole.status, 0) << whole.err;
  const std::string expected = WithoutTiming(Slurp(scratch / "whole/episodes.csv"));

  fs::create_directories(scratch / "cut");
  const pid_t pid = Start(plan(scratch / "cut"), scratch / "");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(WaitForLines(scratch / "cut/episodes.journal.csv", 1 + 3));
  ::kill(pid, SIGINT);
  EXPECT_EQ(Wait(pid), 130) << Slurp(scratch / "stderr");
  EXPECT_NE(Slurp(scratch / "stderr").find("run the same command with --resume to continue"),
            std::string::npos);
  // A partial episodes.csv, the summary saying so, and nothing half written.
  const std::string partial = Slurp(scratch / "cut/episodes.csv");
  EXPECT_GE(Lines(partial), 1u + 3);
  EXPECT_LT(Lines(partial), 1u + 24);
  EXPECT_EQ(expected.substr(0, WithoutTiming(partial).size()), WithoutTiming(partial));
  EXPECT_FALSE(nlohmann::json::parse(Slurp(scratch / "cut/summary.json"))["complete"].get<bool>());
  for (const auto& entry : fs::directory_iterator(scratch / "cut")) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  EXPECT_FALSE(fs::exists(scratch / "cut/episodes.journal.csv"));
  const auto resumed = Dbugsim("benchmark " + paper +
                               " --planners dbug0 --seeds 24 --resume --out " + (scratch / "cut"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(WithoutTiming(Slurp(scratch / "cut/episodes.csv")), expected);

  // Killed outright, mid-row: the journal's whole rows are kept, the torn one run again.
  fs::create_directories(scratch / "killed");
  const pid_t victim = Start(plan(scratch / "killed"), scratch / "");
  ASSERT_GT(victim, 0);
  ASSERT_TRUE(WaitForLines(scratch / "killed/episodes.journal.csv", 1 + 2));
  ::kill(victim, SIGKILL);
  Wait(victim);
  std::ofstream(scratch / "killed/episodes.journal.csv", std::ios::app) << "5,/half/a/row";
  const auto recovered = Dbugsim(
      "benchmark " + paper + " --planners dbug0 --seeds 24 --resume --out " + (scratch / "killed"));
  ASSERT_EQ(recovered.status, 0) << recovered.err;
  EXPECT_EQ(WithoutTiming(Slurp(scratch / "killed/episodes.csv")), expected);
}

}  // namespace
