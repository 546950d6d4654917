// Several robots (`robots:`): each senses the others as moving obstacles, contacts between
// them count for both, and each has its own planner, seed, metrics and recorded columns.
#include <gtest/gtest.h>

#include <string>

#include "engine/input_error.h"
#include "game/io/recorder.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/scenario/scenario_writer.h"
#include "game/world/simulation.h"

namespace {

// Two robots swapping ends of a 4 m course, a few centimetres off each other's line.
const std::string kSwap =
    "name: swap\nduration: 15.0\nrobots:\n"
    "  - {start: {x: 0.0, y: 0.0, theta: 0.0}, goal: {x: 4.0, y: 0.0}}\n"
    "  - {start: {x: 4.0, y: 0.05, theta: 3.141592653589793}, goal: {x: 0.0, y: 0.05},\n"
    "     radius: 0.1}\n"
    "obstacles: []\nplanner: {d_min: 0.3}\n";

// A robot that stands where it starts.
class Standing final : public game::Brain {
 public:
  game::BrainDecision Decide(const game::BrainInput& input) override {
    seen = input;
    return {};
  }
  game::BrainInput seen;
};

TEST(Robots, RobotsListsTheRobotsEachWithItsGoalAndSavesBack) {
  const game::Scenario scenario = game::ParseScenario(kSwap, "swap.yaml");
  EXPECT_EQ(scenario.robot.start.Position(), (engine::Vec2{0.0, 0.0}));
  EXPECT_EQ(scenario.goal.position, (engine::Vec2{4.0, 0.0}));
  ASSERT_EQ(scenario.otherRobots.size(), 1u);
  EXPECT_EQ(scenario.otherRobots[0].goal.position, (engine::Vec2{0.0, 0.05}));
  EXPECT_EQ(scenario.otherRobots[0].robot.radius, 0.1);
  EXPECT_FALSE(scenario.otherRobots[0].planner);
  // Other robots are not scripted: planners extrapolate them.
  EXPECT_EQ(scenario.planner.Choice("planner.dbug0.prediction"), "constant_velocity");
  const game::Scenario again = game::ParseScenario(game::ScenarioToYaml(scenario), "again.yaml");
  ASSERT_EQ(again.otherRobots.size(), 1u);
  EXPECT_EQ(again.otherRobots[0].robot.start, scenario.otherRobots[0].robot.start);
  EXPECT_EQ(again.otherRobots[0].goal.position, scenario.otherRobots[0].goal.position);
  EXPECT_EQ(again.otherRobots[0].robot.radius, 0.1);
  EXPECT_EQ(again.goal.position, scenario.goal.position);
  EXPECT_EQ(game::PlannerOfRobot(scenario, 1, "bug0+"), "bug0+");
  EXPECT_EQ(game::SeedOfRobot(7, 1), 8u);
}

TEST(Robots, ARobotSensesAnotherRobotAsAMovingObstacle) {
  // Robot 2 stands at (1, 0), radius 0.1; robot 1 (radius 0.075) at the origin drives along x
  // at 0.5 m/s. It senses robot 2 at the centre distance 1 m (Centre sensing, circles), and
  // they touch once robot 1 is within 0.175 m of it: from x = 0.825 m, after 1.65 s.
  const game::Scenario scenario = game::ParseScenario(kSwap, "swap.yaml");
  game::RobotSpec second = scenario.otherRobots[0].robot;
  second.start = {1.0, 0.0, 0.0};
  auto standing = std::make_unique<Standing>();
  Standing* first = standing.get();
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, std::move(standing), 1});
  robots.push_back({second, {{9.0, 9.0}, 0.01}, std::make_unique<Standing>(), 2});
  game::Simulation simulation(scenario, std::move(robots));
  simulation.Tick();
  EXPECT_DOUBLE_EQ(first->seen.nearest.distance, 1.0);
  EXPECT_DOUBLE_EQ(first->seen.nearest.bearing, 0.0);
  // Its brain sees robot 2 as an obstacle after the scene's (there are none): a disc at rest.
  ASSERT_EQ(first->seen.obstacles->Count(), 1u);
  EXPECT_EQ(first->seen.obstacles->ObservedPose(0).Position(), (engine::Vec2{1.0, 0.0}));
  EXPECT_EQ(first->seen.obstacles->ObservedVelocity(0), (engine::Vec2{0.0, 0.0}));
  EXPECT_EQ(engine::CoreRadius(first->seen.obstacles->ShapeOf(0)), 0.1);
}

// Drives straight at a fixed speed.
class Straight final : public game::Brain {
 public:
  game::BrainDecision Decide(const game::BrainInput&) override {
    game::BrainDecision decision;
    decision.twist = {0.5, 0.0};
    return decision;
  }
};

TEST(Robots, RobotsThatMeetAreInContactBothAtTicksAndBetweenThem) {
  const game::Scenario scenario = game::ParseScenario(kSwap, "swap.yaml");
  game::RobotSpec second = scenario.otherRobots[0].robot;
  second.start = {1.0, 0.0, 0.0};
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, {{2.0, 5.0}, 0.01}, std::make_unique<Straight>(), 1});
  robots.push_back({second, {{9.0, 9.0}, 0.01}, std::make_unique<Standing>(), 2});
  game::Simulation simulation(scenario, std::move(robots));
  for (int k = 0; k < 54; ++k) simulation.Tick();  // x = 0.81 at t = 1.62 s: clear by 1.5 cm
  EXPECT_EQ(simulation.Metrics(simulation.Robots()[0]).collisionTicks, 0u);
  simulation.Tick();  // x = 0.825: touching (a gap of 0, within rounding)
  simulation.Tick();  // x = 0.84: overlapping by 1.5 cm
  for (const engine::Entity robot : simulation.Robots()) {
    const game::RunMetrics& metrics = simulation.Metrics(robot);
    EXPECT_GE(metrics.collisionTicks, 1u);
    EXPECT_EQ(metrics.collisionEvents, 1u);
    EXPECT_EQ(metrics.sweptContactEvents, 1u);
    EXPECT_NEAR(metrics.minClearance, -0.015, 1e-9);
  }
}

TEST(Robots, TwoDbug0RobotsSwapPlacesAvoidingEachOtherAndTheirRecordingVerifies) {
  game::ReplaySource source{game::ParseScenario(kSwap, "swap.yaml"), "dbug0", 1};
  const game::Replayed run = game::Resimulate(source);
  // Each reaches the other's start without touching it, and each optimised: the only thing
  // within d_min of either is the other robot.
  for (const game::RunMetrics& metrics : {run.result.metrics, run.result.others.at(0)}) {
    EXPECT_TRUE(metrics.reached);
    EXPECT_TRUE(metrics.CollisionFree());
    EXPECT_GT(metrics.optimisations, 0u);
  }
  // The recording holds the second robot's pose at every state; made again it is the same.
  engine::Recording recording;
  recording.header = game::MakeRecordingHeader(source.scenario, "dbug0", 1);
  recording.header.fields = run.rows.fields;
  recording.values = run.rows.values;
  recording.summary = game::SummaryOf(run.result);
  const auto& fields = recording.header.fields;
  const auto x2 = std::find_if(fields.begin(), fields.end(),
                               [](const engine::Field& f) { return f.name == "robot2_x_m"; });
  ASSERT_NE(x2, fields.end());
  EXPECT_EQ(recording.Row(0)[static_cast<std::size_t>(x2 - fields.begin())].AsF64(), 4.0);
  EXPECT_FALSE(game::FirstMismatch(recording, source, game::Resimulate(source)));
  EXPECT_FALSE(game::CheckRunRows(recording, "swap.rec"));
}

}  // namespace
