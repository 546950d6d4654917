// The benchmark's episodes: metrics, storage, comparisons and suites, on cases worked out by hand.
#include "game/eval/benchmark.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "engine/input_error.h"
#include "game/core/request_error.h"
#include "game/core/settings.h"
#include "game/generators/generator.h"
#include "game/world/simulation.h"

namespace {

namespace fs = std::filesystem;
using game::EpisodeRecord;
using game::Metric;
using game::Outcome;

EpisodeRecord Record(const std::string& planner, const std::string& scene, std::uint64_t seed,
                     Outcome outcome, std::optional<double> time = std::nullopt) {
  EpisodeRecord record;
  record.planner = planner;
  record.scene = scene;
  record.seed = seed;
  record.outcome = outcome;
  record.values[static_cast<std::size_t>(Metric::TimeToGoal)] = time;
  return record;
}

// An empty field with a robot at the origin facing x, its goal 4 m away (from its tolerance),
// dt 0.5 s.
game::Scenario Field(const std::string& agents = "") {
  return game::ParseScenario(
      "name: field\ndt: 0.5\nduration: 10\nrobot:\n  start: {x: 0, y: 0, theta: 0}\n"
      "goal: {x: 4.01, y: 0, tolerance: 0.01}\nobstacles: []\n" +
          agents,
      "field.yaml");
}

TEST(Benchmark, SignTestIsTheExactBinomialTail) {
  // 8 wins, 2 losses: P(X <= 2) = (1 + 10 + 45) / 1024, doubled.
  EXPECT_NEAR(game::SignTestPValue(8, 2), 2.0 * 56.0 / 1024.0, 1e-14);
  EXPECT_NEAR(game::SignTestPValue(2, 8), 2.0 * 56.0 / 1024.0, 1e-14);
  // 5 to 0: 2 / 32.
  EXPECT_NEAR(game::SignTestPValue(5, 0), 0.0625, 1e-15);
  // Even, or nothing to test: 1 (the doubled tail is cut at 1).
  EXPECT_EQ(game::SignTestPValue(3, 3), 1.0);
  EXPECT_EQ(game::SignTestPValue(0, 0), 1.0);
  EXPECT_EQ(game::SignTestPValue(1, 0), 1.0);
  // Thousands of pairs do not overflow: 600 to 400 is far beyond chance (z about 6.3).
  EXPECT_LT(game::SignTestPValue(600, 400), 1e-8);
  EXPECT_GT(game::SignTestPValue(600, 400), 0.0);
}

TEST(Benchmark, ASuccessBeatsAFailureAndTheSoonerSuccessWins) {
  const auto a = Record("a", "s", 1, Outcome::Success, 10.0);
  const auto slow = Record("b", "s", 1, Outcome::Success, 12.0);
  const auto crash = Record("b", "s", 1, Outcome::Collision);
  const auto late = Record("b", "s", 1, Outcome::Timeout);
  EXPECT_EQ(game::CompareEpisodes(a, slow), 1);
  EXPECT_EQ(game::CompareEpisodes(slow, a), -1);
  EXPECT_EQ(game::CompareEpisodes(a, a), 0);
  EXPECT_EQ(game::CompareEpisodes(crash, a), -1);
  EXPECT_EQ(game::CompareEpisodes(crash, late), 0);

  // Paired by scene and seed, whatever the order; an episode with no partner is left out.
  const std::vector<EpisodeRecord> episodes = {
      Record("b", "s1", 1, Outcome::Success, 9.0), Record("a", "s1", 1, Outcome::Success, 8.0),
      Record("a", "s1", 2, Outcome::Collision),    Record("b", "s1", 2, Outcome::Success, 9.0),
      Record("a", "s2", 1, Outcome::Timeout),      Record("b", "s2", 1, Outcome::Collision),
      Record("a", "s2", 2, Outcome::Success, 7.0), Record("b", "s2", 2, Outcome::Timeout),
      Record("a", "s3", 1, Outcome::Success, 5.0),
  };
  const game::PairedComparison c = game::ComparePlanners(episodes, "a", "b");
  EXPECT_EQ(c.wins, 2u);
  EXPECT_EQ(c.losses, 1u);
  EXPECT_EQ(c.ties, 1u);
  EXPECT_DOUBLE_EQ(c.pValue, game::SignTestPValue(2, 1));
}

TEST(Benchmark, TheWorstEpisodeIsTheLongestContact) {
  std::vector<EpisodeRecord> episodes = {
      Record("a", "s", 1, Outcome::Success, 30.0), Record("a", "s", 2, Outcome::Timeout),
      Record("a", "s", 3, Outcome::Collision),     Record("a", "s", 4, Outcome::Collision),
      Record("b", "s", 1, Outcome::Success, 9.0),  Record("b", "s", 2, Outcome::Success, 11.0),
  };
  const auto ticks = static_cast<std::size_t>(Metric::CollisionTicks);
  episodes[2].values[ticks] = 3.0;
  episodes[3].values[ticks] = 7.0;
  EXPECT_EQ(game::WorstEpisode(episodes, "a"), 3u);
  episodes[3].values[ticks] = 3.0;  // a tie: the first in order
  EXPECT_EQ(game::WorstEpisode(episodes, "a"), 2u);
  EXPECT_EQ(game::WorstEpisode(episodes, "b"), 5u);  // all succeed: the latest arrival
  EXPECT_EQ(game::WorstEpisode(episodes, "c"), std::nullopt);
}

TEST(Benchmark, NearestRankQuantiles) {
  const std::vector<double> values = {10, 3, 7, 1, 9, 2, 8, 4, 6, 5};
  EXPECT_EQ(game::NearestRank(values, 0.5), 5.0);
  EXPECT_EQ(game::NearestRank(values, 0.99), 10.0);
  EXPECT_EQ(game::NearestRank(values, 0.1), 1.0);
  EXPECT_EQ(game::NearestRank(values, 0.0), 1.0);
  EXPECT_EQ(game::NearestRank({}, 0.5), std::nullopt);
}

TEST(Benchmark, SmoothnessIsTheMeanAbsoluteChangeFromRest) {
  // dt = 0.5 s; applied (v, omega) = (1, 0), (1, 1), (0, -1) from rest.
  // |d omega / dt|: 0, 2, 4 -> 2. |d^2 v / dt^2| with v = 0, 0 before: |1| / 0.25, |1 - 2| / 0.25,
  // |0 - 2 + 1| / 0.25 -> 4, 4, 4 -> 4.
  const game::Scenario scenario = Field();
  game::EpisodeMeter meter(scenario, {});
  meter.Observe({}, {}, {}, false, {}, 0.5);
  meter.Observe({}, {}, {}, true, {1.0, 0.0}, 0.5);
  meter.Observe({}, {}, {}, true, {1.0, 1.0}, 0.5);
  meter.Observe({}, {}, {}, true, {0.0, -1.0}, 0.5);
  game::RunMetrics metrics;
  metrics.pathLength = 5.0;
  metrics.reached = true;
  metrics.arrivalTime = 1.5;
  const EpisodeRecord record = meter.Finish(metrics, 0.25);
  EXPECT_DOUBLE_EQ(*record[Metric::AngularAcceleration], 2.0);
  EXPECT_DOUBLE_EQ(*record[Metric::Jerk], 4.0);
  // SPL: a success over 5 m where the straight line is 4 m.
  EXPECT_DOUBLE_EQ(*record[Metric::StraightLine], 4.0);
  EXPECT_DOUBLE_EQ(*record[Metric::Spl], 0.8);
  EXPECT_EQ(*record[Metric::TimeToGoal], 1.5);
  EXPECT_EQ(*record[Metric::ExecTime], 0.25);
  // No agents: discomfort is not defined; no decisions timed: nor is CPU.
  EXPECT_EQ(record[Metric::Discomfort], std::nullopt);
  EXPECT_EQ(record[Metric::PlannerCpuMean], std::nullopt);
  // A collision has SPL 0 whatever its path.
  game::EpisodeMeter crashed(scenario, {});
  metrics.collisionTicks = 1;
  EXPECT_EQ(*crashed.Finish(metrics, 0.0)[Metric::Spl], 0.0);
}

TEST(Benchmark, DiscomfortIsTheShareOfTicksNearAnAgent) {
  // An agent of radius 0.3 seen at (2, 1); the robot's radius is the default 0.075 m.
  const game::Scenario scenario =
      Field("agents:\n  - {start: [2, 1], goal: [2, 5], radius: 0.3, behaviour: linear}\n");
  game::EpisodeOptions options;
  options.discomfortDistance = 0.2;
  game::EpisodeMeter meter(scenario, options);
  const std::vector<engine::Pose2> agent = {{2.0, 1.0, 0.0}};
  // Surface gaps 1 - 0.375 = 0.625 (far), 0.5 - 0.375 = 0.125 (near), 0.55 - 0.375 = 0.175 (near),
  // 0.6 - 0.375 = 0.225 (far): 2 of 4 driven ticks.
  meter.Observe(agent, {}, {2.0, 0.0, 0.0}, false, {}, 0.5);  // the start is not a driven tick
  meter.Observe(agent, {}, {2.0, 0.0, 0.0}, true, {}, 0.5);
  meter.Observe(agent, {}, {2.0, 0.5, 0.0}, true, {}, 0.5);
  meter.Observe(agent, {}, {2.0, 0.45, 0.0}, true, {}, 0.5);
  meter.Observe(agent, {}, {2.0, 0.4, 0.0}, true, {}, 0.5);
  const EpisodeRecord record = meter.Finish({}, 0.0);
  EXPECT_DOUBLE_EQ(*record[Metric::Discomfort], 0.5);
}

TEST(Benchmark, GlobalPlansAreTimedPerPlanAndAbsentWithoutThem) {
  const game::Scenario open = game::LoadScenario(DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml");
  game::EpisodeMeter meter(open, {});
  // Three plans of 2, 4 and 9 ms: mean 5 ms, max 9 ms.
  const std::vector<double> plans = {0.002, 0.004, 0.009};
  const EpisodeRecord planned = meter.Finish({}, 0.0, plans);
  EXPECT_DOUBLE_EQ(*planned[Metric::GlobalPlanMean], 0.005);
  EXPECT_EQ(*planned[Metric::GlobalPlanMax], 0.009);
  EXPECT_FALSE(meter.Finish({}, 0.0)[Metric::GlobalPlanMean]);
  // A run with the layer times each of its plans; one without has none.
  game::Scenario trap = game::LoadScenario(DBUGSIM_SOURCE_DIR "/scenarios/navigation/u_trap.yaml");
  EXPECT_FALSE(game::RunEpisode(trap, "orca", 1)[Metric::GlobalPlanMax]);
  ASSERT_FALSE(game::AssignSetting("planner.navigation.global_planner", "astar", trap.planner));
  const EpisodeRecord layered = game::RunEpisode(trap, "orca", 1);
  ASSERT_TRUE(layered[Metric::GlobalPlanMax]);
  EXPECT_GT(*layered[Metric::GlobalPlanMean], 0.0);
  EXPECT_LE(*layered[Metric::GlobalPlanMean], *layered[Metric::GlobalPlanMax]);
}

TEST(Benchmark, AnEpisodeMeasuresWhatTheRunDoesAndDoesNotChangeIt) {
  const game::Scenario paper = game::LoadScenario(DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml");
  for (const std::string planner : {"dbug0", "bug0+"}) {
    const game::RunResult run = game::RunScenario(paper, planner, 3);
    const EpisodeRecord episode = game::RunEpisode(paper, planner, 3);
    EXPECT_EQ(episode.outcome, run.metrics.Result()) << planner;
    EXPECT_EQ(*episode[Metric::PathLength], run.metrics.pathLength) << planner;
    EXPECT_EQ(*episode[Metric::MinClearanceSwept], run.metrics.minClearanceSwept) << planner;
    EXPECT_EQ(*episode[Metric::Ticks], static_cast<double>(run.metrics.ticks)) << planner;
    EXPECT_EQ(*episode[Metric::Optimisations], static_cast<double>(run.metrics.optimisations));
    // Every decision was timed.
    EXPECT_GT(*episode[Metric::PlannerCpuMax], 0.0);
    EXPECT_LE(*episode[Metric::PlannerCpuP50], *episode[Metric::PlannerCpuP99]);
    EXPECT_LE(*episode[Metric::PlannerCpuP99], *episode[Metric::PlannerCpuMax]);
    // Again: the same record but for the timing columns.
    const EpisodeRecord again = game::RunEpisode(paper, planner, 3);
    for (const game::MetricColumn& column : game::MetricColumns()) {
      if (column.timing) continue;
      EXPECT_EQ(again[column.metric], episode[column.metric]) << column.key;
    }
  }
}

TEST(Benchmark, EpisodeRowsReadBackExactly) {
  EpisodeRecord record =
      Record("bug0+", "scenes/a, \"b\".yaml", 18446744073709551615ull, Outcome::Success, 0.1 + 0.2);
  record.episode = 42;
  record.values[static_cast<std::size_t>(Metric::Reached)] = 1.0;
  record.values[static_cast<std::size_t>(Metric::CollisionTicks)] = 12.0;
  record.values[static_cast<std::size_t>(Metric::MinClearance)] = -1.0 / 3.0;
  const std::string text = game::EpisodeCsvHeader() + game::EpisodeCsvRow(record);
  const auto read = game::ParseEpisodeCsv(text, "episodes.csv");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].episode, 42u);
  EXPECT_EQ(read[0].scene, record.scene);
  EXPECT_EQ(read[0].seed, record.seed);
  EXPECT_EQ(read[0].outcome, Outcome::Success);
  EXPECT_EQ(read[0].values, record.values);
  EXPECT_EQ(game::EpisodeCsvRow(read[0]), game::EpisodeCsvRow(record));

  // A journal cut off mid-row loses that row only; a file must not be.
  const std::string torn = text + game::EpisodeCsvRow(record).substr(0, 20);
  EXPECT_EQ(game::ParseEpisodeCsv(torn, "journal.csv", true).size(), 1u);
  EXPECT_THROW(game::ParseEpisodeCsv(torn, "episodes.csv"), engine::InputError);
  try {
    std::string bad = text;
    bad.replace(bad.find(",success,"), 9, ",flew,");
    game::ParseEpisodeCsv(bad, "episodes.csv");
    FAIL();
  } catch (const engine::InputError& error) {
    EXPECT_EQ(error.Line(), 2);
    EXPECT_NE(std::string(error.what()).find("unknown outcome 'flew'"), std::string::npos);
  }
  EXPECT_THROW(game::ParseEpisodeCsv("episode,scene\n", "episodes.csv"), engine::InputError);
}

TEST(Benchmark, ShardsDealEveryEpisodeToExactlyOne) {
  const auto list = game::EpisodeList(3, 2, 5, 4);
  ASSERT_EQ(list.size(), 24u);
  // Scene-major, then seed, then planner.
  EXPECT_EQ(list[1].planner, 1u);
  EXPECT_EQ(list[1].seed, 5u);
  EXPECT_EQ(list[2].seed, 6u);
  EXPECT_EQ(list[8].scene, 1u);
  for (const auto& e : list) {
    int holders = 0;
    for (std::uint64_t k = 1; k <= 5; ++k) holders += game::Shard{k, 5}.Holds(e.index) ? 1 : 0;
    EXPECT_EQ(holders, 1);
  }
}

TEST(Benchmark, ShardsParseOnlyKOverNInRange) {
  const auto shard = game::ParseShard("2/8");
  ASSERT_TRUE(shard.has_value());
  EXPECT_EQ(shard->k, 2u);
  EXPECT_EQ(shard->n, 8u);
  EXPECT_TRUE(game::ParseShard("100000/100000").has_value());
  for (const char* bad : {"", "2", "/8", "2/", "0/8", "9/8", "2/8x", " 2/8", "-1/8", "2/100001",
                          "1/2/3", "18446744073709551616/1"}) {
    EXPECT_FALSE(game::ParseShard(bad).has_value()) << bad;
  }
}

TEST(Benchmark, AFolderAnotherBenchmarkIsWritingIsRefusedAndLeftAlone) {
  const fs::path folder = fs::temp_directory_path() / ("dbugsim_lock_" + std::to_string(getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  // Another benchmark holds the folder (an open file description of it locked, as RunBenchmark
  // holds it while it writes).
  const int held = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);
  game::BenchmarkRequest request;
  request.suite = DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml";
  request.planners = {"bug0+"};
  request.out = folder.string();
  try {
    game::RunBenchmark(request);
    ADD_FAILURE() << "a locked folder was written";
  } catch (const game::RequestError& error) {
    EXPECT_EQ(error.Parameter(), "out");
    EXPECT_NE(std::string(error.what()).find("is being written by another benchmark or merge"),
              std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(fs::is_empty(folder));
  // Once it is released, the benchmark runs.
  ::close(held);
  EXPECT_EQ(game::RunBenchmark(request).status, game::BenchmarkResult::Status::Complete);
  EXPECT_TRUE(fs::exists(folder / "episodes.csv"));
  fs::remove_all(folder);
}

TEST(Benchmark, FingerprintsSeparateTheirParts) {
  game::Fingerprint a, b;
  a.Add("ab");
  a.Add("c");
  b.Add("a");
  b.Add("bc");
  EXPECT_NE(a.Hex(), b.Hex());
  EXPECT_EQ(a.Hex().size(), 16u);
}

class SuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("dbugsim_suite_" + std::to_string(::getpid()));
    fs::create_directories(m_dir / "scenes");
    fs::copy_file(DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml", m_dir / "scenes" / "b.yaml");
    fs::copy_file(DBUGSIM_SOURCE_DIR "/scenarios/shapes.yaml", m_dir / "scenes" / "a.yaml");
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string Write(const std::string& text) {
    const fs::path path = m_dir / "suite.yaml";
    std::ofstream(path) << text;
    return path.string();
  }
  std::string ErrorOf(const std::string& text) {
    try {
      game::LoadSuite(Write(text));
    } catch (const engine::InputError& error) {
      return error.what();
    }
    return "(loaded)";
  }
  fs::path m_dir;
};

// A cluster's job names the suite by its absolute path, a user by a relative one: the episodes
// name the scenes alike, so their shards merge with a single run's.
TEST_F(SuiteTest, ScenesAreNamedAlikeHoweverTheSuitesPathIsSpelled) {
  const std::string file =
      Write("suite: mine\nscenes:\n  - ./scenes/../scenes/a.yaml\n  - scenes/b.yaml\n");
  const fs::path relative = fs::relative(file, fs::current_path());
  const fs::path roundabout = fs::path(file).parent_path() / "scenes" / ".." / "suite.yaml";
  std::vector<std::vector<std::string>> ids;
  for (const fs::path& spelling : {fs::path(file), relative, roundabout}) {
    ids.emplace_back();
    for (const auto& scene : game::LoadSuite(spelling.string()).scenes) {
      ids.back().push_back(scene.id);
    }
  }
  EXPECT_EQ(ids[0], (std::vector<std::string>{"scenes/a.yaml", "scenes/b.yaml"}));
  EXPECT_EQ(ids[1], ids[0]);
  EXPECT_EQ(ids[2], ids[0]);
  EXPECT_EQ(game::LoadSuite((m_dir / "scenes").string()).scenes[0].id, "a.yaml");
  EXPECT_EQ(game::LoadSuite((m_dir / "scenes/b.yaml").string()).scenes[0].id, "b.yaml");
}

TEST_F(SuiteTest, ASuiteListsFilesFoldersAndGeneratedScenes) {
  const game::Suite suite = game::LoadSuite(
      Write("suite: mine\nscenes:\n  - " DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml\n  - scenes\n"
            "  - generate: circle_crossing\n    count: 2\n    seed: 7\n"
            "    parameters: {humans: 3}\n"));
  EXPECT_EQ(suite.name, "mine");
  ASSERT_EQ(suite.scenes.size(), 5u);
  EXPECT_EQ(suite.scenes[0].id, DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml");
  // A folder's files in name order, named as the suite names them.
  EXPECT_EQ(suite.scenes[1].id, "scenes/a.yaml");
  EXPECT_EQ(suite.scenes[1].file, (m_dir / "scenes/a.yaml").string());
  EXPECT_EQ(suite.scenes[2].id, "scenes/b.yaml");
  EXPECT_EQ(suite.scenes[3].id, "circle_crossing-s7-0001");
  EXPECT_EQ(suite.scenes[4].id, "circle_crossing-s7-0002");
  EXPECT_TRUE(suite.scenes[3].file.empty());
  // What `dbugsim generate circle_crossing --seed 7 --set humans=3` writes as its second scene.
  const auto& family = game::GeneratorOf("circle_crossing");
  game::ParameterValues parameters(family.parameters);
  ASSERT_FALSE(parameters.Set("humans", "3"));
  EXPECT_EQ(suite.scenes[4].text, game::GenerateScene(family, parameters, 7, 1, 2, "x.yaml"));
  const game::Scenario scene = game::ParseScenario(suite.scenes[4].text, suite.scenes[4].path);
  EXPECT_EQ(scene.obstacles.size(), 3u);
}

TEST_F(SuiteTest, ABadSuiteIsNamedWhereItIsWrong) {
  const std::string file = (m_dir / "suite.yaml").string();
  EXPECT_EQ(ErrorOf("suite: x\nscenes:\n  - nowhere.yaml\n"),
            file + ":3:5: no such scene file or folder: " + (m_dir / "nowhere.yaml").string());
  EXPECT_EQ(ErrorOf("suite: x\nscenes:\n  - generate: circle_crossing\n    count: 0\n"),
            file + ":4:12: 'count' must be between 1 and 100000");
  EXPECT_EQ(ErrorOf("suite: x\nscenes:\n  - generate: circle_crossing\n    count: 1\n"
                    "    parameters: {human_num: 3}\n"),
            file +
                ":5:18: unknown key 'human_num' in the parameters of circle_crossing (expected "
                "one of: behaviour, circle_radius, d_min, discomfort_distance, dt, human_radius, "
                "human_speed, humans, robot_distance, robot_omega_max, robot_radius, "
                "robot_speed, robot_visible, time_limit)");
  EXPECT_EQ(ErrorOf("suite: x\nscenes:\n  - scenes/a.yaml\n  - scenes\n"),
            file + ":4:5: scene scenes/a.yaml is in the suite twice");
  EXPECT_EQ(ErrorOf("suite: x\nscenes: []\n"),
            file + ":2:9: 'scenes' must be a list of scene files, folders and generators");
  EXPECT_EQ(ErrorOf("suite: x\nscenes:\n  - suite.yaml\n"),
            file + ":3:5: " + file + " is a suite; suites do not hold suites");
  // A scenario file is a suite of one.
  const game::Suite one = game::LoadSuite((m_dir / "scenes/a.yaml").string());
  ASSERT_EQ(one.scenes.size(), 1u);
  EXPECT_EQ(one.name, "a");
}

}  // namespace
