// Recordings of runs: every field comes back, every planner's recording re-simulates bit for
// bit, and an edited scenario is caught at the first tick it changes.
#include "game/io/recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "game/planners/planner_settings.h"

namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

fs::path TempFile(const std::string& name) {
  return fs::temp_directory_path() / ("dbugsim_" + std::to_string(::getpid()) + "_" + name);
}

// Records a run to path and returns the rows as they were made in memory.
std::vector<engine::Value> RecordRun(const game::Scenario& scenario, const std::string& planner,
                                     std::uint64_t seed, const fs::path& path) {
  std::vector<engine::Value> made;
  engine::RecordingWriter writer(path, game::MakeRecordingHeader(scenario, planner, seed), 16);
  const game::PlannerDescriptor& descriptor = game::PlannerOf(planner);
  const auto result = game::RunScenario(
      scenario, planner, seed, [&](game::Simulation& simulation, engine::Entity robot) {
        const auto row = game::StateRow(descriptor, simulation, robot);
        made.insert(made.end(), row.begin(), row.end());
        writer.Append(row);
      });
  writer.Finish(game::SummaryOf(result));
  return made;
}

TEST(Recorder, EveryFieldReadsBackAsTheSimulationMadeIt) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  const fs::path path = TempFile("fields.rec");
  const auto made = RecordRun(scenario, "dbug0", 2, path);
  const auto read = engine::ReadRecording(path);
  fs::remove(path);
  ASSERT_FALSE(read.problem) << read.problem->what();
  const engine::Recording& recording = read.recording;
  EXPECT_EQ(recording.values, made);
  EXPECT_EQ(recording.header.fields.size(), 16u + 7 * 4);
  EXPECT_EQ(engine::Lookup(recording.header.metadata, "scenario_text"), scenario.sourceText);
  EXPECT_EQ(engine::Lookup(recording.header.metadata, "planner"), "dbug0");
  EXPECT_EQ(engine::Lookup(recording.header.metadata, "seed"), "2");
  EXPECT_EQ(engine::Lookup(*recording.summary, "reached"), "true");

  // Row 0 is the start with no command; row k is tick k at t = k dt.
  const auto first = recording.Row(0);
  EXPECT_EQ(first[0].AsI64(), 0);
  EXPECT_EQ(first[2].AsF64(), 0.0);  // x_m
  EXPECT_EQ(first[9].AsI64(), 0);    // mode: none
  const auto later = recording.Row(100);
  EXPECT_EQ(later[0].AsI64(), 100);
  EXPECT_EQ(later[1].AsF64(), 100 * 0.03);
  EXPECT_GE(later[9].AsI64(), 1);
  const engine::Vec2 obstacle6 = scenario.obstacles[5].motion.At(3.0);
  EXPECT_EQ(later[16 + 5 * 3].AsF64(), obstacle6.x);  // obstacle6_x_m
  EXPECT_EQ(later[16 + 5 * 3 + 1].AsF64(), obstacle6.y);
}

TEST(Recorder, EveryPlannersRecordingReplaysBitForBit) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  for (const std::string planner : {"bug0+", "bug0-", "dbug0"}) {
    const fs::path path = TempFile("verify.rec");
    RecordRun(scenario, planner, 5, path);
    const auto read = engine::ReadRecording(path);
    fs::remove(path);
    ASSERT_FALSE(read.problem);
    const auto source = game::ReplaySourceOf(read.recording, path.string());
    EXPECT_EQ(source.planner, planner);
    EXPECT_EQ(source.seed, 5u);
    EXPECT_FALSE(game::FirstMismatch(read.recording, source, game::Resimulate(source))) << planner;
  }
}

TEST(Recorder, AnEditedScenarioIsCaughtAtTheFirstTickItChanges) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  const fs::path path = TempFile("edited.rec");
  RecordRun(scenario, "bug0-", 1, path);
  engine::Recording recording = engine::ReadRecording(path).recording;
  fs::remove(path);
  // Obstacle 7 drifts by 0.1 mm/s: the same at t = 0, different from tick 1 on.
  for (auto& [key, value] : recording.header.metadata) {
    if (key != "scenario_text") continue;
    const std::string motion = "x: \"2.0 + 2.0*cos(2*t)\"";
    const auto at = value.find(motion);
    ASSERT_NE(at, std::string::npos);
    value.replace(at, motion.size(), "x: \"2.0 + 2.0*cos(2*t) + 0.0001*t\"");
  }
  const auto source = game::ReplaySourceOf(recording, "edited.rec");
  const auto mismatch = game::FirstMismatch(recording, source, game::Resimulate(source));
  ASSERT_TRUE(mismatch);
  EXPECT_EQ(mismatch->place, "tick 1");
  EXPECT_EQ(mismatch->field, "obstacle7_x_m");
}

TEST(Recorder, PlannerSettingsRoundTripExactly) {
  game::PlannerSettings settings;
  ASSERT_FALSE(settings.Set("planner.d_min", 0.1 + 0.2));  // not a short decimal
  ASSERT_FALSE(settings.Set("planner.obstacle_distance", std::string("surface")));
  ASSERT_FALSE(settings.Set("planner.bug0.g2", 1.0 / 3.0));
  ASSERT_FALSE(settings.Set("planner.dbug0.population", std::int64_t{7}));
  ASSERT_FALSE(settings.Set("planner.dbug0.repair", std::string("clip")));
  ASSERT_FALSE(settings.Set("planner.dbug0.prediction", std::string("constant_velocity")));
  ASSERT_FALSE(settings.Set("planner.dbug0.bounds.g2", game::Bounds{0.0, 12.5}));
  ASSERT_FALSE(settings.Set("planner.dbug0.seed", std::uint64_t{18446744073709551615ull}));
  const game::PlannerDescriptor& dbug0 = game::PlannerOf("dbug0");
  const engine::Metadata encoded = game::EncodePlannerSettings(dbug0, settings);
  game::PlannerSettings decoded;
  game::DecodePlannerSettings(encoded, "x", dbug0, decoded);
  EXPECT_EQ(decoded, settings);
  EXPECT_EQ(engine::Lookup(encoded, "planner.dbug0.bounds.g2.upper"), "12.5");
  EXPECT_EQ(engine::Lookup(encoded, "planner.d_min"), "0.30000000000000004");

  // A Bug0 recording holds only the settings Bug0 reads.
  const engine::Metadata bug0 = game::EncodePlannerSettings(game::PlannerOf("bug0+"), settings);
  EXPECT_FALSE(engine::Lookup(bug0, "planner.dbug0.population"));
  EXPECT_EQ(engine::Lookup(bug0, "planner.bug0.g2"), "0.3333333333333333");

  engine::Metadata broken = encoded;
  broken[0].second = "0.3x";
  EXPECT_THROW(game::DecodePlannerSettings(broken, "x", dbug0, decoded), engine::InputError);
  broken = encoded;
  broken.erase(broken.begin() + 3);
  EXPECT_THROW(game::DecodePlannerSettings(broken, "x", dbug0, decoded), engine::InputError);
  broken = encoded;
  broken.emplace_back("planner.dbug0.temperature", "3");
  EXPECT_THROW(game::DecodePlannerSettings(broken, "x", dbug0, decoded), engine::InputError);
}

// Settings added after recordings were first made (D-Bug0's extensions) are written only off
// their defaults: a run with the defaults records the bytes it recorded before they existed,
// and a recording without them decodes to their defaults, whatever the settings held before.
TEST(Recorder, SettingsAddedLaterAreWrittenOnlyOffTheirDefaults) {
  const game::PlannerDescriptor& dbug0 = game::PlannerOf("dbug0");
  const game::PlannerSettings defaults;
  const engine::Metadata plain = game::EncodePlannerSettings(dbug0, defaults);
  for (const char* key : {"planner.dbug0.safety_margin", "planner.dbug0.constraint",
                          "planner.dbug0.trigger", "planner.dbug0.goal_gain"}) {
    EXPECT_FALSE(engine::Lookup(plain, key)) << key;
  }
  EXPECT_TRUE(engine::Lookup(plain, "planner.dbug0.population"));
  game::PlannerSettings swept;
  ASSERT_FALSE(swept.Set("planner.dbug0.constraint", std::string("swept")));
  const engine::Metadata extended = game::EncodePlannerSettings(dbug0, swept);
  EXPECT_EQ(engine::Lookup(extended, "planner.dbug0.constraint"), "swept");
  EXPECT_FALSE(engine::Lookup(extended, "planner.dbug0.trigger"));
  game::PlannerSettings decoded = swept;  // a scenario that said swept, run with the defaults
  game::DecodePlannerSettings(plain, "x", dbug0, decoded);
  EXPECT_EQ(decoded, defaults);
  game::DecodePlannerSettings(extended, "x", dbug0, decoded);
  EXPECT_EQ(decoded, swept);
}

}  // namespace
