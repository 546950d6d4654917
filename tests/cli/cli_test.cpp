// The dbugsim binary as a user runs it: JSON output, help, exit statuses and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs dbugsim with arguments (already shell-quoted where needed) in directory cwd.
Outcome Dbugsim(const std::string& arguments, const fs::path& cwd = DBUGSIM_SOURCE_DIR) {
  const fs::path scratch =
      fs::temp_directory_path() / ("dbugsim_cli_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::string command = "cd '" + cwd.string() + "' && '" DBUGSIM_BINARY "' " + arguments +
                              " >'" + (scratch / "out").string() + "' 2>'" +
                              (scratch / "err").string() + "'";
  const int raw = std::system(command.c_str());
  Outcome outcome;
  outcome.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  outcome.out = Slurp(scratch / "out");
  outcome.err = Slurp(scratch / "err");
  fs::remove_all(scratch);
  return outcome;
}

TEST(Cli, RunJsonIsOneObjectWithTheDocumentedKeys) {
  const Outcome run = Dbugsim("run scenarios/paper.yaml --planner bug0+ --json");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  const auto json = nlohmann::ordered_json::parse(run.out);
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"planner", "seed", "reached", "path_length_m",
                                      "collision_ticks", "collision_events", "arrival_time_s",
                                      "speed_mps", "min_clearance_m", "exec_time_s", "ticks"}));
  EXPECT_EQ(json["planner"], "bug0+");
  EXPECT_DOUBLE_EQ(json["speed_mps"].get<double>(),
                   json["path_length_m"].get<double>() / json["arrival_time_s"].get<double>());
}

// spec 5: the two Bug0 rows of the paper. Bug0+ (left) lands near the 4.2359 m row and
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
  EXPECT_EQ(missing.err, "no/such.yaml: cannot open scenario file\n");
}

TEST(Cli, EveryBadScenarioFixtureGivesItsMessageAndStatusTwoWithoutTouchingTheFile) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(DBUGSIM_FIXTURES_DIR) / "scenarios")) {
    if (!entry.is_directory()) continue;
    const std::string before = Slurp(entry.path() / "scenario.yaml");
    const Outcome run = Dbugsim("run scenario.yaml --planner bug0+", entry.path());
    EXPECT_EQ(run.status, 2) << entry.path();
    EXPECT_EQ(run.err, Slurp(entry.path() / "expected.txt")) << entry.path();
    EXPECT_TRUE(run.out.empty()) << entry.path();
    EXPECT_EQ(Slurp(entry.path() / "scenario.yaml"), before) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

}  // namespace
