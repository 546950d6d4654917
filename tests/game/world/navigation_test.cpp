// The navigation layer on cases worked out by hand: the sub-goal a lookahead along the path,
// progress that never goes back, the deviation, a path blocked by what stands on it and the way
// round it, no path as an outcome of its own, a replan when something comes to stand on the
// path (and none with replanning off), no plan again for a period after one that found no way,
// the refusal of a grid too large, the U-trap that planners
// fall into without the layer and cross with it, and
// recordings that carry the sub-goal and the plans and replay bit for bit.
#include "game/world/navigation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/input_error.h"
#include "game/eval/episode.h"
#include "game/io/recorder.h"
#include "game/planners/planner.h"
#include "game/render/scene_figures.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

namespace fs = std::filesystem;

game::Scenario Open(const std::string& obstacles, const std::string& planner = "") {
  return game::ParseScenario(
      "name: open\ndt: 0.03\nduration: 20\n"
      "robot: {start: {x: 0, y: 0, theta: 0}, radius: 0.075}\n"
      "goal: {x: 5, y: 0, tolerance: 0.1}\n" +
          (obstacles.empty() ? std::string("obstacles: []\n") : "obstacles:\n" + obstacles) +
          "planner:\n  navigation: {global_planner: astar" + planner + "}\n",
      "open.yaml");
}

game::NavigationConfig Config(const game::Scenario& scenario) {
  return game::NavigationConfigFrom(scenario.planner);
}

TEST(Navigator, TheSubGoalIsTheLookaheadAlongThePathAndProgressNeverGoesBack) {
  // Nothing in the way: the path is the straight line from (0, 0) to (5, 0).
  const game::Scenario scenario = Open("");
  game::Navigator navigator(scenario, Config(scenario), 0.075, {0, 0}, {5, 0});
  ASSERT_TRUE(navigator.Plan({0, 0})) << navigator.Problem();
  ASSERT_EQ(navigator.Path().size(), 2u);
  // At (1, 0.3) the nearest point is (1, 0), the sub-goal 1 m on.
  EXPECT_EQ(navigator.SubGoal({1.0, 0.3}), (engine::Vec2{2.0, 0.0}));
  EXPECT_DOUBLE_EQ(navigator.Deviation({1.0, 0.3}), 0.3);
  // Back at (0, 0.1), progress stays at (1, 0).
  EXPECT_EQ(navigator.SubGoal({0.0, 0.1}), (engine::Vec2{2.0, 0.0}));
  EXPECT_EQ(navigator.Progress(), (engine::Vec2{1.0, 0.0}));
  // Within the lookahead of the goal, the goal.
  EXPECT_EQ(navigator.SubGoal({4.5, 0.0}), (engine::Vec2{5.0, 0.0}));
  EXPECT_EQ(navigator.Plans(), 1u);
  EXPECT_EQ(navigator.PlanningTimes().size(), 1u);
}

TEST(Navigator, WhatStandsOnThePathBlocksItAndAPlanGoesRoundIt) {
  const game::Scenario scenario = Open("");
  game::Navigator navigator(scenario, Config(scenario), 0.075, {0, 0}, {5, 0});
  ASSERT_TRUE(navigator.Plan({0, 0}));
  const engine::Shape post = engine::CircleShape{0.2};
  // On the line: 0.2 + 0.075 > 0; a metre off it clear by 0.725 m.
  const game::PlacedShape on[] = {{&post, {3.0, 0.0, 0.0}}};
  const game::PlacedShape off[] = {{&post, {3.0, 1.0, 0.0}}};
  EXPECT_TRUE(navigator.Blocked(on));
  EXPECT_FALSE(navigator.Blocked(off));
  ASSERT_TRUE(navigator.Plan({1.0, 0.0}, on));
  EXPECT_EQ(game::FirstTouchingSegment(navigator.Path(), 0.075, on), navigator.Path().size());
  EXPECT_EQ(navigator.Path().front(), (engine::Vec2{1.0, 0.0}));
  EXPECT_EQ(navigator.Path().back(), (engine::Vec2{5.0, 0.0}));
  EXPECT_FALSE(navigator.Blocked(on));
  EXPECT_EQ(navigator.Plans(), 2u);
}

TEST(Navigator, TheSubGoalIsNotSoughtThroughAWall) {
  // A wall from (2, -1) to (2, 1): the path goes round its end. A robot at (1.8, 0), beside
  // the wall, sees no point of the path beyond it through the wall.
  const game::Scenario scenario =
      Open("  - {shape: wall, from: [2.0, -1.0], to: [2.0, 1.0], thickness: 0.1}\n");
  game::Navigator navigator(scenario, Config(scenario), 0.075, {0, 0}, {5, 0});
  ASSERT_TRUE(navigator.Plan({0, 0}));
  const engine::Shape& wall = scenario.obstacles[0].shape;
  const game::PlacedShape shapes[] = {{&wall, scenario.obstacles[0].motion.Fixed()}};
  EXPECT_EQ(game::FirstTouchingSegment(navigator.Path(), 0.075, shapes), navigator.Path().size());
  for (const engine::Vec2 at : {engine::Vec2{0.0, 0.0}, {0.5, 0.3}, {1.0, 0.6}}) {
    const auto subGoal = navigator.SubGoal(at);
    ASSERT_TRUE(subGoal);
    const engine::Vec2 way[] = {at, *subGoal};
    EXPECT_EQ(game::FirstTouchingSegment(way, 0.075, shapes), 2u) << at.x << " " << at.y;
  }
}

TEST(Navigator, AGridLargerThanItsLimitIsRefusedNamingTheSetting) {
  game::Scenario scenario = Open("");
  scenario.goal.position = {5000.0, 0.0};
  try {
    game::Navigator navigator(scenario, Config(scenario), 0.075, {0, 0}, {5000, 0});
    FAIL() << "no error";
  } catch (const engine::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("planner.navigation.resolution"), std::string::npos)
        << error.what();
  }
}

TEST(Navigation, NoPathAtTheStartIsAnOutcomeOfItsOwnAndTheRobotIsNotDriven) {
  const game::Scenario scenario = Open(
      "  - {shape: wall, from: [4, -1], to: [6, -1], thickness: 0.1}\n"
      "  - {shape: wall, from: [4, 1], to: [6, 1], thickness: 0.1}\n"
      "  - {shape: wall, from: [4, -1], to: [4, 1], thickness: 0.1}\n"
      "  - {shape: wall, from: [6, -1], to: [6, 1], thickness: 0.1}\n");
  const game::RunResult result = game::RunScenario(scenario, "orca", 1);
  EXPECT_EQ(result.metrics.Result(), game::Outcome::NoPath);
  EXPECT_EQ(result.metrics.ticks, 0u);
  EXPECT_EQ(result.metrics.pathLength, 0.0);
  EXPECT_NE(result.noPath.find("static obstacle"), std::string::npos) << result.noPath;
  EXPECT_EQ(game::OutcomeNames()[static_cast<std::size_t>(game::Outcome::NoPath)], "no_path");
}

// A post that slides onto the path from above and stands on it from t = 2 s at (2.5, 0).
const std::string kSliding =
    "  - {shape: circle, radius: 0.3, motion: {x: \"2.5\", y: \"max(2 - t, 0)\"}}\n";

TEST(Navigation, SomethingThatComesToStandOnThePathIsPlannedRoundAtTheNextCheck) {
  // Checks every second (33 ticks): at tick 66 (t = 1.98) the post still slides at 1 m/s and does
  // not block; at tick 99 it stands on the path and the robot, still short of it, replans.
  const game::Scenario scenario = Open(kSliding);
  game::Simulation simulation(scenario, game::RobotsOf(scenario, "orca", 1));
  const engine::Entity robot = simulation.Robots().front();
  std::uint64_t replannedAt = 0;
  while (!simulation.Done()) {
    simulation.Tick();
    if (replannedAt == 0 && simulation.NavigatorOf(robot)->Plans() == 2) {
      replannedAt = simulation.TickCount();
    }
  }
  EXPECT_EQ(replannedAt, 100u);  // decided on the state of tick 99, seen after the tick
  EXPECT_EQ(simulation.Metrics(robot).Result(), game::Outcome::Success);
  // With replanning off, the one plan.
  const game::Scenario off = Open(kSliding, ", replan_period: 0");
  game::Simulation never(off, game::RobotsOf(off, "orca", 1));
  never.Run();
  EXPECT_EQ(never.NavigatorOf(never.Robots().front())->Plans(), 1u);
}

// The goal in a room whose door a post slides into at t = 2 s and stays in. With a stray
// distance of 2 mm, Bug0+ following the walls is off its path from then on; no plan finds a
// way, and each failure puts off the next plan for a replanning period (here a second, 33
// ticks): not one search of all the robot can reach a tick (440 in 20 s before).
TEST(Navigation, APlanThatFindsNoPathIsNotTriedAgainForAReplanningPeriod) {
  const game::Scenario scenario = Open(
      "  - {shape: wall, from: [4, -1], to: [6, -1], thickness: 0.1}\n"
      "  - {shape: wall, from: [4, 1], to: [6, 1], thickness: 0.1}\n"
      "  - {shape: wall, from: [6, -1], to: [6, 1], thickness: 0.1}\n"
      "  - {shape: wall, from: [4, -1], to: [4, -0.35], thickness: 0.1}\n"
      "  - {shape: wall, from: [4, 0.35], to: [4, 1], thickness: 0.1}\n"
      "  - {shape: circle, radius: 0.45, motion: {x: \"3.8\", y: \"max(2 - t, 0)\"}}\n",
      ", stray_distance: 0.002");
  game::Simulation simulation(scenario, game::RobotsOf(scenario, "bug0+", 1));
  const engine::Entity robot = simulation.Robots().front();
  std::size_t triedByThree = 0;
  while (!simulation.Done()) {
    simulation.Tick();
    if (simulation.TickCount() == 100) {
      triedByThree = simulation.NavigatorOf(robot)->PlanningTimes().size();
    }
  }
  const game::Navigator& navigator = *simulation.NavigatorOf(robot);
  EXPECT_FALSE(simulation.Metrics(robot).reached);  // the door stayed shut
  EXPECT_EQ(navigator.Plans(), 1u);                 // and no plan after the first found a way
  EXPECT_GT(triedByThree, 1u);
  // 17 s after t = 3: a plan a second at most, and one more for where the count began.
  EXPECT_LE(navigator.PlanningTimes().size() - triedByThree, 18u);
  EXPECT_GE(navigator.PlanningTimes().size() - triedByThree, 5u);  // it did keep trying
}

TEST(Navigation, TheUTrapIsCrossedWithTheLayerByEveryPlanner) {
  game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/navigation/u_trap.yaml");
  // Theta* is shown by one planner, to keep the test short.
  for (const std::string planner :
       {"bug0+", "bug0-", "dbug0", "dwa", "orca", "mppi", "sarl", "social-force"}) {
    for (const std::string search : {"none", planner == "orca" ? "theta_star" : "astar"}) {
      ASSERT_FALSE(
          game::AssignSetting("planner.navigation.global_planner", search, scenario.planner));
      const auto result = game::RunScenario(scenario, planner, 1);
      EXPECT_EQ(result.metrics.Result() == game::Outcome::Success, search != "none")
          << planner << " with " << search;
    }
  }
}

TEST(Navigation, ARecordingCarriesTheSubGoalAndThePlansAndReplaysBitForBit) {
  const game::Scenario scenario = Open(kSliding);
  const fs::path path =
      fs::temp_directory_path() / ("dbugsim_" + std::to_string(::getpid()) + "_nav.rec");
  {
    engine::RecordingWriter writer(path, game::MakeRecordingHeader(scenario, "orca", 1), 16);
    const auto& descriptor = game::PlannerOf("orca");
    const auto result = game::RunScenario(
        scenario, "orca", 1, [&](game::Simulation& simulation, engine::Entity robot) {
          writer.Append(game::StateRow(descriptor, simulation, robot));
        });
    writer.Finish(game::SummaryOf(result));
  }
  const auto read = engine::ReadRecording(path);
  fs::remove(path);
  ASSERT_FALSE(read.problem);
  const auto& fields = read.recording.header.fields;
  const auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (fields[k].name == name) return k;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t x = column("subgoal_x_m"), plans = column("plans");
  EXPECT_EQ(read.recording.Row(0)[x].AsF64(), 1.0);  // 1 m along the line from (0, 0)
  EXPECT_EQ(read.recording.Row(99)[plans].AsI64(), 1);
  EXPECT_EQ(read.recording.Row(100)[plans].AsI64(), 2);
  const auto source = game::ReplaySourceOf(read.recording, path.string());
  EXPECT_FALSE(game::FirstMismatch(read.recording, source, game::Resimulate(source)));
  // The summary holds both paths, the second followed from state 100 on; a picture or the
  // editor watching the recording shows each where it was followed.
  const auto first = game::ParsePlan(*engine::Lookup(*read.recording.summary, "plan1"));
  const auto second = game::ParsePlan(*engine::Lookup(*read.recording.summary, "plan2"));
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->tick, 0u);
  EXPECT_EQ(second->tick, 100u);
  EXPECT_FALSE(engine::Lookup(*read.recording.summary, "plan3"));
  const game::RecordedRun run(read.recording, scenario, path.string());
  const auto shown = [&](double t) {
    const auto state = run.StateAt(t);
    return std::vector<engine::Vec2>(state.globalPath.begin(), state.globalPath.end());
  };
  EXPECT_EQ(shown(99 * 0.03), first->path);
  EXPECT_EQ(shown(100 * 0.03), second->path);
  EXPECT_EQ(game::ParsePlan(game::FormatPlan(*second))->path, second->path);
  EXPECT_FALSE(game::ParsePlan("12 1 2 3"));  // an odd number of coordinates
  EXPECT_FALSE(game::ParsePlan("x 1 2 3 4"));
  // Without the layer the columns are not there: recordings keep their layout.
  game::Scenario none = scenario;
  ASSERT_FALSE(game::AssignSetting("planner.navigation.global_planner", "none", none.planner));
  for (const engine::Field& field : game::RecordingFields(game::PlannerOf("orca"), none)) {
    EXPECT_NE(field.name, "plans");
  }
}

TEST(NavigationMetrics, TheGeodesicGoesRoundAWallAndSplAndThePathRatioAreMeasuredAgainstIt) {
  // A wall [1.95, 2.05] x [-1, 1] between (0, 0) and (5, 0), robot radius 0.075: the geodesic is
  // tangent to the disc of 0.075 about the wall's corner (1.95, 1), 2.19017 m (|PC| = 2.19146),
  // an arc of 0.50806 rad (27.149 degrees to the corner and asin(0.075 / 2.19146) = 1.961
  // beyond) of 0.03810 m, 0.1 m along the top, an arc of 0.35092 rad (18.726 + 1.380 degrees)
  // of 0.02632 m about (2.05, 1) and its tangent to (5, 0), 3.11398 m (|PC| = 3.11488): 5.46857
  // m, less the goal's tolerance 0.1. The grid's way keeps half a cell's diagonal more clearance
  // and turns at cell centres: a few cm longer at most.
  const game::Scenario scenario =
      Open("  - {shape: wall, from: [2.0, -1.0], to: [2.0, 1.0], thickness: 0.1}\n");
  const auto metric = [&](const std::string& key) {
    for (const auto& spec : game::AddedEpisodeMetrics()) {
      if (spec.key == key) return spec.make(scenario);
    }
    ADD_FAILURE() << key;
    return std::unique_ptr<game::EpisodeMeasure>{};
  };
  game::RunMetrics success;
  success.reached = true;
  success.pathLength = 10.0;
  const double geodesic = 10.0 * *metric("spl_geodesic")->Value(success);
  EXPECT_GT(geodesic, 5.46857 - 0.1);
  EXPECT_LT(geodesic, 5.46857 - 0.1 + 0.05);
  EXPECT_DOUBLE_EQ(*metric("path_length_ratio")->Value(success), 10.0 / geodesic);
  // A failure scores 0 and has no ratio; a scene with nothing static has neither.
  game::RunMetrics timeout;
  EXPECT_EQ(*metric("spl_geodesic")->Value(timeout), 0.0);
  EXPECT_FALSE(metric("path_length_ratio")->Value(timeout));
  const game::Scenario open = Open("");
  for (const auto& spec : game::AddedEpisodeMetrics()) {
    if (spec.key == "spl_geodesic") {
      EXPECT_FALSE(spec.make(open)->Value(success));
    }
  }
}

}  // namespace
