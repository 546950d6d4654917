// The dbugsim binary as a user runs it: JSON output, help, exit statuses and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "engine/recording.h"

namespace {

using namespace cli_test;

TEST(Cli, RunJsonIsOneObjectWithTheDocumentedKeys) {
  const Outcome run = Dbugsim("run scenarios/paper.yaml --planner bug0+ --json");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  const auto json = nlohmann::ordered_json::parse(run.out);
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "planner", "seed", "reached", "path_length_m", "collision_ticks",
                      "collision_events", "arrival_time_s", "speed_mps", "min_clearance_m", "ticks",
                      "swept_contact_events", "min_clearance_swept_m", "outcome", "exec_time_s"}));
  EXPECT_EQ(json["planner"], "bug0+");
  EXPECT_DOUBLE_EQ(json["speed_mps"].get<double>(),
                   json["path_length_m"].get<double>() / json["arrival_time_s"].get<double>());
}

// method §5: the two Bug0 rows of the paper. Bug0+ (left) lands near the 4.2359 m row and
// Bug0- (right) near the 4.6004 m row; the paper's captions disagree on which is which.
TEST(Cli, PaperBug0RunsReachTheGoalCollideAndMatchThePaperWithinThreePercent) {
  for (const auto& [planner, paperLength] : {std::pair{"bug0+", 4.2359}, {"bug0-", 4.6004}}) {
    const Outcome run =
        Dbugsim(std::string("run scenarios/paper.yaml --json --planner ") + planner);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    EXPECT_TRUE(json["reached"].get<bool>()) << planner;
    EXPECT_GT(json["collision_ticks"].get<int>(), 0) << planner;
    EXPECT_GT(json["collision_events"].get<int>(), 0) << planner;
    EXPECT_LT(json["min_clearance_m"].get<double>(), 0.0) << planner;
    EXPECT_NEAR(json["path_length_m"].get<double>(), paperLength, 0.03 * paperLength) << planner;
  }
}

TEST(Cli, HumanSummaryNamesTheScenarioAndMetrics) {
  const Outcome run = Dbugsim("run scenarios/paper.yaml --planner bug0-");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* text : {"scenario        paper", "planner         bug0-", "reached goal    yes",
                           "path length", "collisions", "min clearance", "execution time"}) {
    EXPECT_NE(run.out.find(text), std::string::npos) << text << " missing from\n" << run.out;
  }
}

// docs/settings.md is the settings tables' own output, and every setting another page names is
// one the tables declare.
TEST(Cli, DocumentedSettingsAreTheTablesSettings) {
  const Outcome settings = Dbugsim("settings");
  ASSERT_EQ(settings.status, 0) << settings.err;
  const fs::path docs = fs::path(DBUGSIM_SOURCE_DIR) / "docs";
  EXPECT_EQ(settings.out, Slurp(docs / "settings.md"))
      << "docs/settings.md is not what the tables declare: build/dbugsim settings > "
         "docs/settings.md";
  // extending.md shows the test tree's planner, which only that build has.
  const Outcome withTestPlanner =
      Dbugsim("settings", DBUGSIM_SOURCE_DIR, DBUGSIM_TEST_PLANNER_BINARY);
  ASSERT_EQ(withTestPlanner.status, 0) << withTestPlanner.err;
  const std::regex named(R"(`(planner(\.[A-Za-z0-9_]+)+)`)");
  int checked = 0;
  for (const auto& page : fs::directory_iterator(docs)) {
    const std::string text = Slurp(page.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), named);
         it != std::sregex_iterator(); ++it) {
      const std::string key = (*it)[1].str();
      if (key.ends_with(".h")) continue;  // a header's name
      // A setting's row, or a block's heading.
      EXPECT_TRUE(withTestPlanner.out.find("| `" + key + "` |") != std::string::npos ||
                  withTestPlanner.out.find("### " + key + "\n") != std::string::npos)
          << page.path().filename() << " names " << key << ", which no settings table declares";
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(Cli, HelpDescribesEveryOption) {
  const Outcome top = Dbugsim("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const Outcome run = Dbugsim("run --help");
  EXPECT_EQ(run.status, 0);
  for (const char* option : {"SCENARIO", "--planner", "bug0+", "bug0-", "--seed", "--json",
                             "path_length_m", "collision_events"}) {
    EXPECT_NE(run.out.find(option), std::string::npos) << option << " not in\n" << run.out;
  }
}

TEST(Cli, UsageErrorsExitWithStatusTwo) {
  EXPECT_EQ(Dbugsim("run scenarios/paper.yaml --planner bug1").status, 2);
  EXPECT_EQ(Dbugsim("run scenarios/paper.yaml").status, 2);
  EXPECT_EQ(Dbugsim("").status, 2);
  const Outcome missing = Dbugsim("run no/such.yaml --planner bug0+");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "no/such.yaml: does not exist\n");
}

// A planning grid too fine for its scene is refused once the settings are known, before a run
// or a benchmark starts: a benchmark leaves no folder behind. The U-trap's grid is 12.2 m by
// 9.3 m (its start, goal and walls grown by 1 m and four times radius and margin, 0.525 m).
TEST(Cli, APlanningGridAboveItsCapIsRefusedBeforeAnythingRuns) {
  const std::string fine = " --global-planner astar --set planner.navigation.resolution=0.002";
  const Outcome run = Dbugsim("run scenarios/navigation/u_trap.yaml --planner orca" + fine);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("scenarios/navigation/u_trap.yaml: planner.navigation: a planning grid "
                         "of 6100 x 4650 cells of 0.002 m"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out, "");
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "dbugsim_grid_cap_benchmark";
  std::filesystem::remove_all(out);
  const Outcome benchmark = Dbugsim("benchmark scenarios/navigation/u_trap.yaml --planners orca" +
                                    fine + " --out " + out.string());
  EXPECT_EQ(benchmark.status, 2);
  EXPECT_NE(benchmark.err.find("raise planner.navigation.resolution"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(
      Dbugsim("run scenarios/navigation/u_trap.yaml --planner orca --global-planner astar").status,
      0);
}

TEST(Cli, Dbug0RunsAddOptimisationsAndTheirSeedDecides) {
  const Outcome first = Dbugsim("run scenarios/paper.yaml --planner dbug0 --seed 5 --json");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto json = nlohmann::ordered_json::parse(first.out);
  // The one key added, after ticks as in runs.csv.
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  ASSERT_EQ(keys.size(), 15u);
  EXPECT_EQ(keys[10], "optimisations");
  EXPECT_GT(json["optimisations"].get<int>(), 0);
  EXPECT_EQ(json["seed"], 5);
  EXPECT_TRUE(json["reached"].get<bool>());
  EXPECT_EQ(json["collision_ticks"], 0);
  // The scenario's seed (1) is the default; another seed gives another run.
  const auto byDefault =
      nlohmann::json::parse(Dbugsim("run scenarios/paper.yaml --planner dbug0 --json").out);
  const auto seedOne = nlohmann::json::parse(
      Dbugsim("run scenarios/paper.yaml --planner dbug0 --json --seed 1").out);
  EXPECT_EQ(byDefault["seed"], 1);
  EXPECT_EQ(byDefault["path_length_m"], seedOne["path_length_m"]);
  EXPECT_NE(byDefault["path_length_m"], json["path_length_m"]);
}

TEST(Cli, Dbug0SettingsCanBeOverriddenOnTheCommandLine) {
  // Zero generations keeps the random initial population: a different, cheaper run.
  const auto paper =
      nlohmann::json::parse(Dbugsim("run scenarios/paper.yaml --planner dbug0 --json").out);
  const Outcome cheap = Dbugsim(
      "run scenarios/paper.yaml --planner dbug0 --json --generations 0 --population 4 "
      "--horizon 5 --F 0.9 --CR 0.1 --bound-g1=0,0.5 --repair clip --prediction "
      "constant_velocity");
  ASSERT_EQ(cheap.status, 0) << cheap.err;
  EXPECT_NE(nlohmann::json::parse(cheap.out)["path_length_m"], paper["path_length_m"]);

  const std::pair<const char*, const char*> bad[] = {
      {"--population 3", "dbugsim: --population: population must be between 4 and 10000, got 3\n"},
      {"--CR 2", "dbugsim: --CR: CR must be in [0, 1], got 2\n"},
      {"--bound-s=1,-1",
       "dbugsim: --bound-s: bounds must be finite with lower <= upper, got [1, -1]\n"},
      {"--prediction psychic",
       "dbugsim: --prediction: unknown prediction 'psychic' (expected: oracle, "
       "constant_velocity)\n"},
      {"--repair bounce",
       "dbugsim: --repair: unknown repair 'bounce' (expected: resample, clip)\n"},
      {"--set planner.dbug0.population=3",
       "dbugsim: --set planner.dbug0.population: population must be between 4 and 10000, got "
       "3\n"},
      {"--set planner.dbug0.temperature=3",
       "dbugsim: --set planner.dbug0.temperature: no setting planner.dbug0.temperature (see "
       "--help)\n"},
      {"--set population", "dbugsim: --set: expected planner.KEY=VALUE, got 'population'\n"},
  };
  for (const auto& [option, message] : bad) {
    const Outcome run = Dbugsim(std::string("run scenarios/paper.yaml --planner dbug0 ") + option);
    EXPECT_EQ(run.status, 2) << option;
    EXPECT_EQ(run.err, message) << option;
  }
}

// Only the last column (exec_time_s) may differ between job counts.
std::string WithoutLastColumn(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::string kept;
  while (std::getline(in, line)) kept += line.substr(0, line.rfind(',')) + "\n";
  return kept;
}

TEST(Cli, ExperimentResultsDoNotDependOnTheNumberOfJobs) {
  const fs::path out = fs::temp_directory_path() / ("dbugsim_exp_" + std::to_string(::getpid()));
  const std::string common = "experiment scenarios/paper.yaml --runs 3 --planners dbug0,bug0- ";
  const Outcome one = Dbugsim(common + "--jobs 1 --out '" + (out / "one").string() + "'");
  const Outcome two = Dbugsim(common + "--jobs 2 --out '" + (out / "two").string() + "'");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string csvOne = Slurp(out / "one" / "runs.csv");
  const std::string csvTwo = Slurp(out / "two" / "runs.csv");
  EXPECT_EQ(WithoutLastColumn(csvOne), WithoutLastColumn(csvTwo));
  EXPECT_EQ(csvOne.substr(0, csvOne.find('\n')),
            "planner,seed,reached,path_length_m,collision_ticks,collision_events,arrival_time_s,"
            "speed_mps,min_clearance_m,ticks,optimisations,swept_contact_events,"
            "min_clearance_swept_m,outcome,exec_time_s");
  EXPECT_EQ(std::count(csvOne.begin(), csvOne.end(), '\n'), 1 + 6);
  EXPECT_NE(csvOne.find("\ndbug0,3,true,"), std::string::npos) << csvOne;  // seed 1 + run 2
  // Tables: one per planner with a row per run and the four statistics, then a comparison.
  for (const char* text : {"### dbug0 (3 runs)", "### bug0- (3 runs)", "| 3 |", "| Mean |",
                           "| Std. |", "| Max. |", "| Min. |", "### Comparison"}) {
    EXPECT_NE(one.out.find(text), std::string::npos) << text << " not in\n" << one.out;
  }
  const auto summary = nlohmann::json::parse(Slurp(out / "one" / "summary.json"));
  EXPECT_EQ(summary["planners"]["dbug0"]["runs"], 3);
  EXPECT_EQ(summary["planners"]["bug0-"]["path_length_m"]["std"], 0.0);  // Bug0 is deterministic
  fs::remove_all(out);
}

// Every planner, on the paper's scene and the one with robot limits: one job or two, the same
// runs (MPPI with fewer samples to keep the suite fast).
TEST(Cli, EveryPlannersRunsDoNotDependOnTheNumberOfJobs) {
  const Scratch scratch("alljobs");
  for (const char* scenario : {"scenarios/paper.yaml", "scenarios/paper_limited.yaml"}) {
    const std::string common = std::string("experiment ") + scenario +
                               " --runs 2 --planners dbug0,bug0+,bug0-,dwa,orca,mppi "
                               "--set planner.mppi.samples=100 --out '";
    const Outcome one = Dbugsim(common + (scratch / "one") + "' --jobs 1");
    const Outcome two = Dbugsim(common + (scratch / "two") + "' --jobs 2");
    ASSERT_EQ(one.status, 0) << one.err;
    ASSERT_EQ(two.status, 0) << two.err;
    const std::string csv = Slurp(scratch / "one/runs.csv");
    EXPECT_EQ(WithoutLastColumn(csv), WithoutLastColumn(Slurp(scratch / "two/runs.csv")));
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 12) << scenario;
    for (const char* planner : {"dwa", "orca", "mppi"}) {
      EXPECT_NE(one.out.find(std::string("### ") + planner + " (2 runs)"), std::string::npos);
    }
  }
}

// Every planner on both shipped maps (MPPI with fewer samples to keep the suite fast): each run
// ends with an outcome, and a recording of one verifies against its map.
TEST(Cli, EveryPlannerRunsOnBothShippedMapsAndTheirRecordingsVerify) {
  const Scratch scratch("maps");
  for (const char* scenario : {"scenarios/corridor.yaml", "scenarios/office.yaml"}) {
    const Outcome run = Dbugsim(std::string("experiment ") + scenario +
                                " --runs 1 --planners dbug0,bug0+,bug0-,dwa,orca,mppi "
                                "--set planner.mppi.samples=100 --out '" +
                                (scratch / "out") + "'");
    ASSERT_EQ(run.status, 0) << run.err;
    const auto summary = nlohmann::json::parse(Slurp(scratch / "out/summary.json"));
    for (const char* planner : {"dbug0", "bug0+", "bug0-", "dwa", "orca", "mppi"}) {
      const auto& outcomes = summary["planners"][planner]["outcomes"];
      EXPECT_EQ(outcomes["success"].get<int>() + outcomes["collision"].get<int>() +
                    outcomes["timeout"].get<int>(),
                1)
          << scenario << " " << planner;
    }
    fs::remove_all(scratch / "out");
  }
  const std::string rec = scratch / "office.rec";
  ASSERT_EQ(Dbugsim("run scenarios/office.yaml --planner orca --record '" + rec + "'").status, 0);
  const Outcome verify = Dbugsim("replay '" + rec + "' --verify");
  EXPECT_EQ(verify.status, 0) << verify.err;
  const Outcome csv = Dbugsim("replay '" + rec + "' --csv -");
  EXPECT_NE(csv.out.find(",contact_map\n"), std::string::npos);

  // A map changed since the run is named, not silently replayed.
  fs::create_directories(scratch / "copy/maps");
  fs::copy_file(fs::path(DBUGSIM_SOURCE_DIR) / "scenarios/office.yaml",
                scratch / "copy/office.yaml");
  for (const char* file : {"maps/office.yaml", "maps/office.pgm"}) {
    fs::copy_file(fs::path(DBUGSIM_SOURCE_DIR) / "scenarios" / file,
                  fs::path(scratch / "copy") / file);
  }
  const std::string copied = scratch / "copy.rec";
  ASSERT_EQ(Dbugsim("run '" + (scratch / "copy/office.yaml") + "' --planner orca --record '" +
                    copied + "'")
                .status,
            0);
  {
    std::fstream pgm(scratch / "copy/maps/office.pgm",
                     std::ios::in | std::ios::out | std::ios::binary);
    pgm.seekp(-1000, std::ios::end);  // a free cell near the bottom becomes unknown
    pgm.put('\x7f');
  }
  const Outcome changed = Dbugsim("replay '" + copied + "' --verify");
  EXPECT_EQ(changed.status, 1) << changed.out << changed.err;
  EXPECT_NE((changed.out + changed.err).find("map_crc32"), std::string::npos)
      << changed.out << changed.err;
}

// The corridor's robot has a 90-beam lidar (range 5 m, noise 0.01 m) and plans with it.
TEST(Cli, LidarScansAreRecordedExportedAndDependOnlyOnTheSeed) {
  const Scratch scratch("lidar");
  const auto record = [&](const std::string& name, int seed) {
    const std::string rec = scratch / name;
    const Outcome run = Dbugsim("run scenarios/corridor.yaml --planner bug0+ --seed " +
                                std::to_string(seed) + " --record '" + rec + "'");
    EXPECT_EQ(run.status, 0) << run.err;
    return rec;
  };
  const std::string a = record("a.rec", 5), b = record("b.rec", 5), c = record("c.rec", 6);
  // Same seed, same states to the last bit (the summary's exec_time_s is the only wall-clock).
  const auto states = [&](const std::string& rec) {
    return Dbugsim("replay '" + rec + "' --csv -").out;
  };
  EXPECT_TRUE(states(a) == states(b));
  const Outcome verify = Dbugsim("replay '" + a + "' --verify");
  EXPECT_EQ(verify.status, 0) << verify.out << verify.err;

  // The export has one column per beam, each a range in [0, 5] m or infinity.
  const auto lidarColumns = [&](const std::string& rec) {
    std::istringstream csv(states(rec));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> header;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) header.push_back(field);
    const auto first = std::find(header.begin(), header.end(), "lidar1_m") - header.begin();
    EXPECT_EQ(header.size() - static_cast<std::size_t>(first), 90u);
    EXPECT_EQ(header.back(), "lidar90_m");
    std::vector<double> ranges;
    while (std::getline(csv, line)) {
      std::istringstream row(line);
      std::string field;
      for (std::ptrdiff_t k = 0; std::getline(row, field, ','); ++k) {
        if (k >= first) ranges.push_back(std::stod(field));
      }
    }
    return ranges;
  };
  const std::vector<double> seen = lidarColumns(a), other = lidarColumns(c);
  ASSERT_FALSE(seen.empty());
  std::size_t hits = 0, differ = 0;
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_TRUE(std::isinf(seen[k]) || (seen[k] >= 0.0 && seen[k] <= 5.0)) << seen[k];
    hits += std::isfinite(seen[k]) ? 1 : 0;
    differ += k < other.size() && seen[k] != other[k] ? 1 : 0;
  }
  EXPECT_GT(hits, seen.size() / 4);    // the corridor's walls are mostly within 5 m
  EXPECT_GT(differ, seen.size() / 4);  // another seed, other noise
}

TEST(Cli, GenerateWritesTheSameFilesForTheSameSeedAndNeverReplacesOne) {
  const Scratch scratch("generate");
  const auto generate = [&](const std::string& folder, const std::string& more = "") {
    return Dbugsim("generate random_field --count 3 --seed 9 --out '" + (scratch / folder) + "'" +
                   more);
  };
  ASSERT_EQ(generate("a").status, 0);
  ASSERT_EQ(generate("b").status, 0);
  for (const char* file :
       {"random_field-0001.yaml", "random_field-0002.yaml", "random_field-0003.yaml"}) {
    const std::string a = Slurp(fs::path(scratch / "a") / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == Slurp(fs::path(scratch / "b") / file)) << file;
  }
  EXPECT_FALSE(fs::exists(fs::path(scratch / "a") / "random_field-0004.yaml"));
  // Each file runs as it is, and says how it was made.
  const std::string first = (fs::path(scratch / "a") / "random_field-0001.yaml").string();
  EXPECT_EQ(Slurp(first).rfind("# dbugsim generate random_field --seed 9: scene 1 of 3", 0), 0u);
  const Outcome run = Dbugsim("run '" + first + "' --planner orca");
  EXPECT_EQ(run.status, 0) << run.err;
  // Into a folder that has one of its files already: refused, the file as it was.
  fs::create_directories(fs::path(scratch / "c"));
  std::ofstream(fs::path(scratch / "c") / "random_field-0002.yaml") << "mine";
  const Outcome again = generate("c");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("random_field-0002.yaml exists already"), std::string::npos)
      << again.err;
  EXPECT_EQ(Slurp(fs::path(scratch / "c") / "random_field-0002.yaml"), "mine");
  EXPECT_FALSE(fs::exists(fs::path(scratch / "c") / "random_field-0001.yaml"));
  // Bad parameters name themselves.
  const Outcome unknown = generate("d", " --set lanes=2");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--set: unknown parameter 'lanes'"), std::string::npos) << unknown.err;
  const Outcome none = Dbugsim("generate corridor --count 0 --out '" + (scratch / "e") + "'");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("--count: must be between 1 and 100000"), std::string::npos) << none.err;
  // --out must be a folder.
  std::ofstream(fs::path(scratch / "plain")) << "a file";
  const Outcome file = Dbugsim("generate corridor --count 1 --out '" + (scratch / "plain") + "'");
  EXPECT_EQ(file.status, 2);
  EXPECT_NE(file.err.find("plain is not a folder"), std::string::npos) << file.err;
  EXPECT_EQ(Slurp(fs::path(scratch / "plain")), "a file");
  // Work that would take days is refused before anything is made.
  const Outcome days = Dbugsim(
      "generate random_field --count 100000 --set width=30 --set "
      "height=30 --out '" +
      (scratch / "g") + "'");
  EXPECT_EQ(days.status, 2);
  EXPECT_NE(days.err.find("over the budget"), std::string::npos) << days.err;
  EXPECT_FALSE(fs::exists(fs::path(scratch / "g")));
  const Outcome crossed = Dbugsim("generate corridor --count 1 --out '" + (scratch / "f") +
                                  "' --set speed_min=2 --set speed_max=1");
  EXPECT_EQ(crossed.status, 2);
  EXPECT_NE(crossed.err.find("speed_min (2) is more than speed_max (1)"), std::string::npos)
      << crossed.err;
}

// An experiment over a folder of generated scenes: a row per planner, scene and run, each the
// run that `run` gives for that scene, and an oracle refused where agents react.
TEST(Cli, ExperimentsRunEverySceneOfAFolderAsRunDoes) {
  const Scratch scratch("scenes");
  const std::string scenes = scratch / "scenes";
  ASSERT_EQ(Dbugsim("generate circle_crossing --count 3 --seed 4 --out '" + scenes + "'").status,
            0);
  const Outcome experiment =
      Dbugsim("experiment '" + scenes + "' --runs 2 --planners orca,dbug0 --jobs 2 --out '" +
              (scratch / "out") + "'");
  ASSERT_EQ(experiment.status, 0) << experiment.err;
  EXPECT_NE(experiment.out.find("### Comparison (mean ± std. over runs, 3 scenes)"),
            std::string::npos)
      << experiment.out;
  EXPECT_EQ(experiment.out.find("### orca"), std::string::npos);  // no per-run tables
  EXPECT_NE(experiment.out.find("### Rates (95 % intervals"), std::string::npos);
  EXPECT_NE(experiment.out.find("| orca | 6 | "), std::string::npos) << experiment.out;
  std::istringstream csv(Slurp(fs::path(scratch / "out") / "runs.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("scenario,planner,seed,reached,", 0), 0u) << line;
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u * 3u * 2u);  // planners x scenes x runs
  // Row 4 is orca on the second scene with seed 2 (planner, then scene, then run).
  const std::string second = (fs::path(scenes) / "circle_crossing-0002.yaml").string();
  EXPECT_EQ(rows[3].rfind(second + ",orca,2,", 0), 0u) << rows[3];
  const Outcome alone = Dbugsim("run '" + second + "' --planner orca --seed 2 --json");
  ASSERT_EQ(alone.status, 0) << alone.err;
  const auto json = nlohmann::json::parse(alone.out);
  char exact[64];
  std::snprintf(exact, sizeof exact, "%.17g", json["path_length_m"].get<double>());
  EXPECT_NE(rows[3].find(std::string(",") + exact + ","), std::string::npos)
      << rows[3] << " vs " << exact;
  const auto summary = nlohmann::json::parse(Slurp(fs::path(scratch / "out") / "summary.json"));
  EXPECT_EQ(summary["scenarios"].size(), 3u);
  EXPECT_EQ(summary["planners"]["orca"]["runs"], 6);
  // The humans react: an oracle cannot foresee them, on the command line either.
  const Outcome oracle = Dbugsim("run '" + second + "' --planner dbug0 --prediction oracle");
  EXPECT_EQ(oracle.status, 2);
  EXPECT_NE(oracle.err.find("planner.dbug0.prediction is 'oracle', but agent 1 (orca)"),
            std::string::npos)
      << oracle.err;
  // A folder with no scenes is an error, not an empty experiment.
  fs::create_directories(fs::path(scratch / "empty"));
  const Outcome empty = Dbugsim("experiment '" + (scratch / "empty") + "' --runs 1");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("the folder holds no .yaml files"), std::string::npos) << empty.err;
}

// The two-robot scene: a JSON object per robot, and a recording of both that verifies and
// draws.
TEST(Cli, TwoRobotsRunRecordVerifyAndDraw) {
  const Scratch scratch("two");
  const std::string rec = scratch / "two.rec";
  const Outcome run =
      Dbugsim("run scenarios/two_robots.yaml --planner orca --json --record '" + rec + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::string line;
  std::vector<nlohmann::ordered_json> robots;
  while (std::getline(lines, line)) robots.push_back(nlohmann::ordered_json::parse(line));
  ASSERT_EQ(robots.size(), 2u) << run.out;
  EXPECT_EQ(robots[0]["robot"], 1);
  EXPECT_EQ(robots[0]["planner"], "orca");
  EXPECT_EQ(robots[0]["seed"], 1);
  EXPECT_EQ(robots[1]["robot"], 2);
  EXPECT_EQ(robots[1]["planner"], "dbug0");  // its own, from the scene
  EXPECT_EQ(robots[1]["seed"], 2);
  EXPECT_TRUE(robots[1].contains("optimisations"));
  const Outcome verify = Dbugsim("replay '" + rec + "' --verify");
  EXPECT_EQ(verify.status, 0) << verify.err;
  const Outcome info = Dbugsim("replay '" + rec + "' --info");
  EXPECT_NE(info.out.find("robot2_path_length_m"), std::string::npos) << info.out;
  const Outcome sheet = Dbugsim("replay '" + rec + "' --sheet '" + (scratch / "two.png") + "'");
  EXPECT_EQ(sheet.status, 0) << sheet.err;
  EXPECT_TRUE(fs::exists(fs::path(scratch / "two.png")));
}

// method §6: the claims a faithful implementation reproduces, on the paper's 30 runs.
TEST(Cli, PaperExperimentReproducesTheClaimsOfTheAuthors) {
  const fs::path out = fs::temp_directory_path() / ("dbugsim_paper_" + std::to_string(::getpid()));
  const Outcome run =
      Dbugsim("experiment scenarios/paper.yaml --runs 30 --jobs 2 --out '" + out.string() + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto planners = nlohmann::json::parse(Slurp(out / "summary.json"))["planners"];
  const auto& dbug0 = planners["dbug0"];
  EXPECT_EQ(dbug0["reached"], 30);
  EXPECT_EQ(dbug0["collision_free_at_ticks"], 30);  // claim 1, counted at the ticks (method §4)
  for (const char* bug0 : {"bug0+", "bug0-"}) {
    EXPECT_EQ(planners[bug0]["collision_free_at_ticks"], 0) << bug0;  // claim 2
    EXPECT_EQ(planners[bug0]["collision_free"], 0) << bug0;
    EXPECT_LT(dbug0["path_length_m"]["mean"].get<double>(),
              planners[bug0]["path_length_m"]["mean"].get<double>())
        << bug0;  // claim 3
    EXPECT_LT(dbug0["arrival_time_s"]["mean"].get<double>(),
              planners[bug0]["arrival_time_s"]["mean"].get<double>())
        << bug0;
  }
  EXPECT_LT(dbug0["path_length_m"]["std"].get<double>(),
            0.01 * dbug0["path_length_m"]["mean"].get<double>());  // claim 4
  fs::remove_all(out);
}

TEST(Cli, RecordingsVerifyExportAndDescribeThemselves) {
  const Scratch scratch("replay");
  const std::string rec = scratch / "run.rec";
  const Outcome run =
      Dbugsim("run scenarios/paper.yaml --planner bug0- --json --record '" + rec + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_FALSE(fs::exists(rec + ".partial"));
  const int ticks = nlohmann::json::parse(run.out)["ticks"];

  const Outcome verify = Dbugsim("replay '" + rec + "' --verify");
  EXPECT_EQ(verify.status, 0) << verify.err;
  EXPECT_EQ(verify.out, rec + ": verified, " + std::to_string(ticks + 1) +
                            " states identical to a fresh run (bug0-, seed 1)\n");

  const Outcome csv = Dbugsim("replay '" + rec + "' --csv '" + (scratch / "run.csv") + "'");
  ASSERT_EQ(csv.status, 0) << csv.err;
  const std::string table = Slurp(scratch / "run.csv");
  EXPECT_EQ(table.rfind("tick,time_s,x_m,y_m,theta_rad,v_mps,omega_radps,wheel_left_radps,"
                        "wheel_right_radps,mode,s,g1,g2,optimised,d_obs_m,theta_obs_rad,"
                        "obstacle1_x_m,",
                        0),
            0u);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + ticks + 1);
  EXPECT_NE(table.find("\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,inf,0,1,0,0,"), std::string::npos);

  const Outcome info = Dbugsim("replay '" + rec + "' --info");
  EXPECT_EQ(info.status, 0);
  for (const char* text : {"planner = bug0-", "seed = 1", "planner.bug0.g1 = 0.5",
                           "summary:", "reached = true", "  | name: paper"}) {
    EXPECT_NE(info.out.find(text), std::string::npos) << text << " not in\n" << info.out;
  }
}

TEST(Cli, OneFileIsNeverTwoOutputsNorAnOutputAndItsInput) {
  const Scratch scratch("same_file");
  const std::string rec = scratch / "run.rec";
  // The same file however spelled: the second output is refused before anything is written.
  const Outcome both = Dbugsim("run scenarios/paper.yaml --planner bug0- --record '" + rec +
                               "' --record-mcap '" + (scratch / "./run.rec") + "'");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("dbugsim: --record-mcap: " + (scratch / "./run.rec") +
                          " is the file --record writes; give each output a file of its own"),
            std::string::npos)
      << both.err;
  EXPECT_FALSE(fs::exists(rec));
  const Outcome scenario = Dbugsim(
      "run scenarios/paper.yaml --planner bug0- --record "
      "scenarios/../scenarios/paper.yaml");
  EXPECT_EQ(scenario.status, 2);
  EXPECT_NE(scenario.err.find("--record: scenarios/../scenarios/paper.yaml is the file SCENARIO "
                              "reads"),
            std::string::npos)
      << scenario.err;
  ASSERT_EQ(Dbugsim("run scenarios/paper.yaml --planner bug0- --record '" + rec + "'").status, 0);
  const std::string recorded = Slurp(rec);
  const Outcome replay = Dbugsim("replay '" + rec + "' --csv '" + rec + "'");
  EXPECT_EQ(replay.status, 2);
  EXPECT_NE(replay.err.find("--csv: " + rec + " is the file RECORDING reads"), std::string::npos)
      << replay.err;
  const Outcome pictures = Dbugsim("replay '" + rec + "' --sheet '" + (scratch / "a.png") +
                                   "' --gif '" + (scratch / "a.png") + "'");
  EXPECT_EQ(pictures.status, 2);
  EXPECT_NE(pictures.err.find("--gif: "), std::string::npos) << pictures.err;
  EXPECT_EQ(Slurp(rec), recorded);
  EXPECT_FALSE(fs::exists(scratch / "a.png"));
}

TEST(Cli, DamagedRecordingsGiveAClearMessageAndStatusTwo) {
  const Scratch scratch("damaged");
  const std::string rec = scratch / "run.rec";
  ASSERT_EQ(Dbugsim("run scenarios/paper.yaml --planner bug0+ --record '" + rec + "'").status, 0);
  const std::string original = Slurp(rec);
  auto save = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(scratch / name, std::ios::binary) << bytes;
    return scratch / name;
  };
  std::string flipped = original;
  flipped[original.size() / 2] ^= 0x01;
  std::string newer = original;
  newer[8] = 2;
  const std::pair<std::string, std::string> cases[] = {
      {save("flipped.rec", flipped), "is corrupt (checksum mismatch)"},
      {save("cut.rec", original.substr(0, original.size() / 2)), "is cut off inside block"},
      {save("magic.rec", "PK" + original.substr(2)),
       "not a dbugsim recording (wrong magic number)"},
      {save("newer.rec", newer), "recording format version 2 is newer than this dbugsim reads"},
      {save("empty.rec", ""), "not a dbugsim recording"},
  };
  for (const auto& [file, message] : cases) {
    for (const char* action : {"--verify", "--csv x.csv", "--info", "--sheet x.png"}) {
      const Outcome replay = Dbugsim("replay '" + file + "' " + action, DBUGSIM_SOURCE_DIR);
      EXPECT_EQ(replay.status, 2) << file << " " << action;
      EXPECT_EQ(replay.err.rfind(file + ": ", 0), 0u) << replay.err;
      EXPECT_NE(replay.err.find(message), std::string::npos) << replay.err;
    }
  }
  EXPECT_FALSE(fs::exists(fs::path(DBUGSIM_SOURCE_DIR) / "x.csv"));
  // A cut-off recording still gives what it has, if asked.
  const Outcome partial = Dbugsim("replay '" + (scratch / "cut.rec") + "' --partial --csv '" +
                                  (scratch / "cut.csv") + "'");
  EXPECT_EQ(partial.status, 0) << partial.err;
  EXPECT_EQ(partial.err.rfind("warning: ", 0), 0u);
  const std::string cut = Slurp(scratch / "cut.csv");
  EXPECT_GT(std::count(cut.begin(), cut.end(), '\n'), 64);
}

TEST(Cli, VerifyNamesTheFirstTickThatAnEditedScenarioChanges) {
  const Scratch scratch("edited");
  const std::string rec = scratch / "run.rec";
  ASSERT_EQ(
      Dbugsim("run scenarios/paper.yaml --planner dbug0 --seed 3 --record '" + rec + "'").status,
      0);
  engine::Recording recording = engine::ReadRecording(rec).recording;
  for (auto& [key, value] : recording.header.metadata) {
    if (key == "scenario_text") value.replace(value.find("0.1*cos(t/2)"), 12, "0.1*cos(t/2.001)");
  }
  engine::WriteRecording(rec, recording);
  const Outcome verify = Dbugsim("replay '" + rec + "' --verify");
  EXPECT_EQ(verify.status, 1);
  EXPECT_EQ(verify.out.rfind(rec + ": tick 1: obstacle3_y_m differs: recorded ", 0), 0u)
      << verify.out;
}

TEST(Cli, ARunThatFailsLeavesAnEarlierRecordingUntouched) {
  const Scratch scratch("keep");
  const std::string rec = scratch / "run.rec";
  std::ofstream(rec) << "precious";
  EXPECT_EQ(
      Dbugsim("run scenarios/paper.yaml --planner dbug0 --population 3 --record '" + rec + "'")
          .status,
      2);
  EXPECT_EQ(Dbugsim("run no/such.yaml --planner dbug0 --record '" + rec + "'").status, 2);
  EXPECT_EQ(Slurp(rec), "precious");
  const Outcome nowhere = Dbugsim("run scenarios/paper.yaml --planner bug0+ --record '" +
                                  (scratch / "no/dir/run.rec") + "'");
  EXPECT_EQ(nowhere.status, 2);
  EXPECT_NE(nowhere.err.find("no/dir/run.rec.partial: cannot create"), std::string::npos)
      << nowhere.err;
}

// A write that fails (here: a 1 KiB file size limit, as a full disk would) is reported and
// leaves every earlier file as it was.
TEST(Cli, FailedWritesLeaveEarlierFilesUntouched) {
  const Scratch scratch("limit");
  const std::string rec = scratch / "run.rec";
  ASSERT_EQ(Dbugsim("run scenarios/paper.yaml --planner bug0+ --record '" + rec + "'").status, 0);
  const std::string recorded = Slurp(rec);
  for (const char* name : {"old.csv", "old.png", "old.gif", "old.rec"}) {
    std::ofstream(scratch / name) << "earlier " << name;
  }
  const std::string limit = "ulimit -f 1 && exec '" DBUGSIM_BINARY "' ";
  auto limited = [&](const std::string& arguments) {
    return std::system(
        ("cd '" DBUGSIM_SOURCE_DIR "' && (" + limit + arguments + ") >/dev/null 2>&1").c_str());
  };
  for (const std::string& action :
       {"--csv '" + (scratch / "old.csv") + "'", "--sheet '" + (scratch / "old.png") + "'",
        "--gif '" + (scratch / "old.gif") + "' --every 1"}) {
    const int raw = limited("replay '" + rec + "' " + action);
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2) << action;
  }
  const int raw =
      limited("run scenarios/paper.yaml --planner bug0+ --record '" + (scratch / "old.rec") + "'");
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2);
  for (const char* name : {"old.csv", "old.png", "old.gif", "old.rec"}) {
    EXPECT_EQ(Slurp(scratch / name), std::string("earlier ") + name) << name;
  }
  EXPECT_EQ(Slurp(rec), recorded);
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch / ""), fs::directory_iterator()), 5);
}

TEST(Cli, ReplayDrawsSheetsFramesAndAnimations) {
  const Scratch scratch("pictures");
  const std::string rec = scratch / "run.rec";
  ASSERT_EQ(Dbugsim("run scenarios/paper.yaml --planner bug0+ --record '" + rec + "'").status, 0);
  const Outcome draw =
      Dbugsim("replay '" + rec + "' --sheet '" + (scratch / "sheet.png") + "' --gif '" +
              (scratch / "run.gif") + "' --frames '" + (scratch / "frames") + "' --every 2.5");
  ASSERT_EQ(draw.status, 0) << draw.err;
  EXPECT_EQ(Slurp(scratch / "sheet.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(Slurp(scratch / "run.gif").substr(0, 6), "GIF89a");
  // t = 0, 2.5, ..., 12.5 before the 15 s end.
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch / "frames"), fs::directory_iterator()), 6);
  EXPECT_TRUE(fs::exists(scratch / "frames/frame_00005.png"));
  EXPECT_EQ(Dbugsim("replay '" + rec + "' --sheet x.png --every 0").status, 2);
}

// A recording made before the robot's maths were SLEEF's (the fixture: an earlier dbugsim, glibc's
// libm) cannot re-simulate to the bit; verify says why, and everything else still reads it.
TEST(Cli, RecordingsOfEarlierElementaryFunctionsSayWhyTheyDoNotVerify) {
  const std::string rec = std::string(DBUGSIM_FIXTURES_DIR) + "/recordings/valid/recording.rec";
  const Outcome verify = Dbugsim("replay '" + rec + "' --verify");
  EXPECT_EQ(verify.status, 1) << verify.err;
  EXPECT_NE(verify.out.find("header: elementary_functions differs: recorded (none: glibc's libm"),
            std::string::npos)
      << verify.out;
  const Outcome info = Dbugsim("replay '" + rec + "' --info");
  EXPECT_EQ(info.status, 0) << info.err;
}

// The commands that draw nothing load no SDL; the drawing library is opened by those that draw.
TEST(Cli, OnlyCommandsThatDrawLoadSdl) {
  const Scratch scratch("libraries");
  const std::string rec = scratch / "run.rec";
  ::setenv("LD_DEBUG", "libs", 1);  // the dynamic loader names every library it opens
  const Outcome run = Dbugsim("run scenarios/paper.yaml --planner bug0+ --record '" + rec + "'");
  const Outcome verify = Dbugsim("replay '" + rec + "' --verify");
  const Outcome sheet = Dbugsim("replay '" + rec + "' --sheet '" + (scratch / "sheet.png") + "'");
  ::unsetenv("LD_DEBUG");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(verify.status, 0) << verify.err;
  ASSERT_EQ(sheet.status, 0) << sheet.err;
  for (const Outcome* headless : {&run, &verify}) {
    EXPECT_NE(headless->err.find("libbox2d"), std::string::npos);  // the loader did report
    EXPECT_EQ(headless->err.find("libSDL2"), std::string::npos);
    EXPECT_EQ(headless->err.find("libdbugsim_draw"), std::string::npos);
  }
  EXPECT_NE(sheet.err.find("libdbugsim_draw.so"), std::string::npos);
  EXPECT_NE(sheet.err.find("libSDL2"), std::string::npos);
}

TEST(Cli, EditRunsTheEditorHeadlessWithAScriptAndWritesAScreenshot) {
  const Scratch scratch("edit");
  std::ofstream(scratch / "session.script")
      << "# a short session\nframes 3\nkey space\nframes 30\n";
  const Outcome edit =
      Dbugsim("edit scenarios/paper.yaml --script '" + (scratch / "session.script") +
              "' --screenshot '" + (scratch / "shot.png") + "'");
  ASSERT_EQ(edit.status, 0) << edit.err;
  EXPECT_EQ(Slurp(scratch / "shot.png").substr(0, 8), "\x89PNG\r\n\x1a\n");

  std::ofstream(scratch / "bad.script") << "frames 1\nwiggle 3 4\n";
  const Outcome bad =
      Dbugsim("edit scenarios/paper.yaml --script '" + (scratch / "bad.script") + "'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, (scratch / "bad.script") + ":2:1: unknown command 'wiggle'\n");
  const Outcome missing =
      Dbugsim("edit no/such.yaml --script '" + (scratch / "session.script") + "'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "no/such.yaml: does not exist\n");
  const Outcome help = Dbugsim("edit --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--screenshot"), std::string::npos) << help.out;
}

TEST(Cli, EveryBadScenarioFixtureGivesItsMessageAndStatusTwoWithoutTouchingTheFile) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(DBUGSIM_FIXTURES_DIR) / "scenarios")) {
    if (!entry.is_directory()) continue;
    const std::string before = Slurp(entry.path() / "scenario.yaml");
    const Outcome run = Dbugsim("run scenario.yaml --planner dbug0", entry.path());
    EXPECT_EQ(run.status, 2) << entry.path();
    EXPECT_EQ(run.err, Slurp(entry.path() / "expected.txt")) << entry.path();
    EXPECT_TRUE(run.out.empty()) << entry.path();
    EXPECT_EQ(Slurp(entry.path() / "scenario.yaml"), before) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

}  // namespace
