// A planner registered from the test tree (tests/planners/straight_planner.cpp) is a planner
// like the others everywhere the descriptor reaches: names, YAML, the writer, recordings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/input_error.h"
#include "game/io/recorder.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/scenario/scenario_writer.h"

namespace {

const char* kScene =
    "name: s\nduration: 15\nrobot: {start: {x: 0, y: 0, theta: 1}}\ngoal: {x: 2, y: 1}\n"
    "obstacles: []\nplanner:\n  straight: {speed: 0.45}\n";

TEST(TestPlanner, IsListedAndReadFromYamlThroughItsDescriptor) {
  const auto names = game::PlannerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "straight"), names.end());
  EXPECT_FALSE(game::PlannerOptimises("straight"));
  const game::Scenario scenario = game::ParseScenario(kScene, "s.yaml");
  EXPECT_EQ(scenario.planner.Real("planner.straight.speed"), 0.45);
  const game::Scenario again = game::ParseScenario(game::ScenarioToYaml(scenario), "saved.yaml");
  EXPECT_EQ(again.planner, scenario.planner);
  // Its block rejects what its table does not have, with the place.
  try {
    game::ParseScenario(
        "name: s\nduration: 15\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 2, y: 1}\n"
        "obstacles: []\nplanner: {straight: {speed: 0.4, gain: 2}}\n",
        "s.yaml");
    ADD_FAILURE() << "an unknown key loaded";
  } catch (const engine::InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "s.yaml:6:34: unknown key 'gain' in planner.straight (expected one of: speed)");
  }
}

// Its run by hand: omega = 2 e_theta, v = speed |cos e_theta| from the start pose.
TEST(TestPlanner, DrivesAsItsLawSaysAndRecordsItsOwnColumn) {
  const game::Scenario scenario = game::ParseScenario(kScene, "s.yaml");
  const game::PlannerDescriptor& planner = game::PlannerOf("straight");
  const auto fields = game::RecordingFields(planner, scenario);
  const auto column = std::find_if(fields.begin(), fields.end(), [](const engine::Field& f) {
    return f.name == "heading_error_rad";
  });
  ASSERT_NE(column, fields.end());
  const std::size_t at = static_cast<std::size_t>(column - fields.begin());
  std::vector<std::vector<engine::Value>> rows;
  game::RunScenario(scenario, "straight", 1,
                    [&](game::Simulation& simulation, engine::Entity robot) {
                      rows.push_back(game::StateRow(planner, simulation, robot));
                    });
  ASSERT_GT(rows.size(), 2u);
  const double error = std::atan2(1.0, 2.0) - 1.0;
  EXPECT_EQ(rows[1][at].AsF64(), error);
  EXPECT_EQ(rows[1][5].AsF64(), 0.45 * std::abs(std::cos(error)));  // v_mps
  EXPECT_EQ(rows[1][6].AsF64(), 2.0 * error);                       // omega_radps
  EXPECT_EQ(rows[0][at].AsF64(), 0.0);  // no command before the first tick
}

}  // namespace
