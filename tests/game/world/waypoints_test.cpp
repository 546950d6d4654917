// Waypoint paths: positions worked out by hand on the polyline (0, 0) -> (3, 0) -> (3, 4) at
// 1 m/s with 0.5 s waits, in each mode; loading, writing and simulating them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/scenario/scenario_writer.h"
#include "game/world/simulation.h"
#include "game/world/trajectory.h"

namespace {

using engine::Vec2;
using Mode = game::WaypointPath::Mode;

game::WaypointPath Path(Mode mode) {
  return {{{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}}, 1.0, mode, 0.5};
}

TEST(Waypoints, OnceDrivesEachLegWaitsAtEachPointAndStaysAtTheLast) {
  const game::WaypointPath path = Path(Mode::Once);
  EXPECT_EQ(path.At(0.0), (Vec2{0.0, 0.0}));
  EXPECT_EQ(path.At(-1.0), (Vec2{0.0, 0.0}));
  EXPECT_EQ(path.At(1.5), (Vec2{1.5, 0.0}));
  EXPECT_EQ(path.At(3.0), (Vec2{3.0, 0.0}));  // arrives at 3 s...
  EXPECT_EQ(path.At(3.4), (Vec2{3.0, 0.0}));  // ...waits until 3.5 s...
  EXPECT_EQ(path.At(4.5), (Vec2{3.0, 1.0}));  // ...then 1 s up the second leg
  EXPECT_EQ(path.At(7.5), (Vec2{3.0, 4.0}));  // the last point, for good
  EXPECT_EQ(path.At(100.0), (Vec2{3.0, 4.0}));
}

TEST(Waypoints, LoopGoesRoundToTheFirstPointAndAgain) {
  const game::WaypointPath path = Path(Mode::Loop);
  // Legs 3 + 4 + 5 m, each with its 0.5 s wait: 13.5 s a round.
  EXPECT_EQ(path.At(7.9), (Vec2{3.0, 4.0}));         // waiting at the last point
  EXPECT_EQ(path.At(10.5), (Vec2{1.5, 2.0}));        // half way back along the 5 m leg
  EXPECT_EQ(path.At(13.0), (Vec2{0.0, 0.0}));        // back at the start, waiting
  EXPECT_EQ(path.At(13.5 + 1.5), (Vec2{1.5, 0.0}));  // the second round
}

TEST(Waypoints, PingPongComesBackAlongTheSamePoints) {
  const game::WaypointPath path = Path(Mode::PingPong);
  // Forth 3 + 4, back 4 + 3, each with a wait: 16 s a cycle.
  EXPECT_EQ(path.At(10.0), (Vec2{3.0, 2.0}));  // 2 s down the way back
  EXPECT_EQ(path.At(12.2), (Vec2{3.0, 0.0}));  // waiting at the middle point
  EXPECT_EQ(path.At(15.5), (Vec2{0.0, 0.0}));  // home
  EXPECT_EQ(path.At(17.0), (Vec2{1.0, 0.0}));  // and out again
}

TEST(Waypoints, AreReadWrittenAndFollowedByTheSimulation) {
  const game::Scenario scenario = game::ParseScenario(
      "name: paths\nduration: 10.0\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 4, y: 0}\n"
      "obstacles:\n  - {shape: box, width: 0.4, height: 0.2, motion: {waypoints: [[1, 2], [3, 2],"
      " [3, 3]], speed: 0.5, mode: pingpong, wait: 1}}\n",
      "paths.yaml");
  ASSERT_EQ(scenario.obstacles.size(), 1u);
  const game::WaypointPath* path = scenario.obstacles[0].motion.Path();
  ASSERT_TRUE(path);
  EXPECT_EQ(*path, (game::WaypointPath{{{1, 2}, {3, 2}, {3, 3}}, 0.5, Mode::PingPong, 1.0}));
  // The writer's YAML loads back to the same path.
  const game::Scenario again = game::ParseScenario(game::ScenarioToYaml(scenario), "again.yaml");
  ASSERT_TRUE(again.obstacles[0].motion.Path());
  EXPECT_EQ(*again.obstacles[0].motion.Path(), *path);
  // Each tick the body stands where the path puts it at t = k dt (heading 0).
  std::vector<game::RobotSetup> robots;
  robots.push_back(
      {scenario.robot, scenario.goal, game::MakeBrain("bug0+", scenario.planner, 1), 1});
  game::Simulation simulation(scenario, std::move(robots));
  for (int k = 0; k < 200; ++k) {
    const engine::Pose2 pose = simulation.ObstaclePoses()[0];
    ASSERT_EQ(pose.Position(), path->At(k * scenario.dt)) << "tick " << k;
    ASSERT_EQ(pose.theta, 0.0);
    simulation.Tick();
  }
}

}  // namespace
