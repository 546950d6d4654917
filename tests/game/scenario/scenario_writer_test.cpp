// Saving a scenario: what is written loads back to every field exactly, and saving again
// writes the same text.
#include "game/scenario/scenario_writer.h"

#include <gtest/gtest.h>

namespace {

void ExpectSameScenario(const game::Scenario& a, const game::Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.robot.start, b.robot.start);
  EXPECT_EQ(a.robot.drive.axleLength, b.robot.drive.axleLength);
  EXPECT_EQ(a.robot.drive.wheelRadius, b.robot.drive.wheelRadius);
  EXPECT_EQ(a.robot.radius, b.robot.radius);
  EXPECT_EQ(a.robot.sensorRange, b.robot.sensorRange);
  EXPECT_EQ(a.goal.position, b.goal.position);
  EXPECT_EQ(a.goal.tolerance, b.goal.tolerance);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    const game::Trajectory& am = a.obstacles[k].motion;
    const game::Trajectory& bm = b.obstacles[k].motion;
    EXPECT_EQ(a.obstacles[k].description, b.obstacles[k].description) << "obstacle " << k + 1;
    EXPECT_EQ(engine::BoundingRadius(a.obstacles[k].shape),
              engine::BoundingRadius(b.obstacles[k].shape));
    ASSERT_EQ(am.Moves(), bm.Moves()) << "obstacle " << k + 1;
    if (!am.Moves()) {
      EXPECT_EQ(am.Fixed(), bm.Fixed()) << "obstacle " << k + 1;
      continue;
    }
    EXPECT_EQ(am.Path(), bm.Path()) << "obstacle " << k + 1;
    ASSERT_EQ(am.Scripted(), bm.Scripted()) << "obstacle " << k + 1;
    if (!am.Scripted()) continue;
    EXPECT_EQ(am.X().Text(), bm.X().Text());
    EXPECT_EQ(am.Y().Text(), bm.Y().Text());
    ASSERT_EQ(am.Theta().has_value(), bm.Theta().has_value());
    if (am.Theta()) {
      EXPECT_EQ(am.Theta()->Text(), bm.Theta()->Text());
    }
  }
  EXPECT_EQ(a.planner, b.planner);  // every registered planner's settings
}

TEST(ScenarioWriter, ThePaperScenarioRoundTripsEveryField) {
  const game::Scenario paper =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml");
  const std::string text = game::ScenarioToYaml(paper);
  const game::Scenario again = game::ParseScenario(text, "saved.yaml");
  ExpectSameScenario(paper, again);
  EXPECT_EQ(game::ScenarioToYaml(again), text);
}

TEST(ScenarioWriter, EveryShapeAndPoseRoundTrips) {
  const game::Scenario shapes =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/shapes.yaml");
  const std::string text = game::ScenarioToYaml(shapes);
  const game::Scenario again = game::ParseScenario(text, "saved.yaml");
  ExpectSameScenario(shapes, again);
  EXPECT_EQ(game::ScenarioToYaml(again), text);
  // A pose with a heading off the decimal grid comes back to the bit.
  const game::Scenario turned = game::ParseScenario(
      "name: t\ndt: 0.03\nduration: 1\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 1, y: 0}\n"
      "obstacles:\n  - {shape: box, width: 0.1, height: 0.2,\n"
      "     pose: {x: 0.30000000000000004, y: 2, theta: 0.7853981633974483}}\n",
      "turned.yaml");
  ExpectSameScenario(turned, game::ParseScenario(game::ScenarioToYaml(turned), "saved.yaml"));
}

TEST(ScenarioWriter, EveryNonDefaultSettingRoundTrips) {
  const game::Scenario custom = game::ParseScenario(
      "name: \"odd: name # with\"\ndt: 0.01\nduration: 2.5\n"
      "robot: {start: {x: -1.25, y: 0.1, theta: 3.0}, axle_length: 0.2, wheel_radius: 0.03,\n"
      "        radius: 0.11, sensor_range: 1.5}\n"
      "goal: {x: 0.3, y: -0.7, tolerance: 0.05}\n"
      "obstacles:\n  - {shape: circle, radius: 0.2, motion: {x: \"1 + 0.5*t\", y: \"sin(pi*t)\"}}\n"
      "planner:\n  d_min: 0.35\n  obstacle_distance: surface\n  bug0: {g1: 0.1, g2: 0.3}\n"
      "  dbug0: {population: 9, generations: 7, F: 0.8, CR: 0.25, horizon: 4, seed: 77,\n"
      "          repair: clip, prediction: constant_velocity,\n"
      "          bounds: {s: [-0.5, 0.5], g1: [0.1, 0.9], g2: [1.5, 2.5]}}\n",
      "custom.yaml");
  ASSERT_NE(custom.planner, game::PlannerSettings());
  ExpectSameScenario(custom, game::ParseScenario(game::ScenarioToYaml(custom), "saved.yaml"));
}

}  // namespace
