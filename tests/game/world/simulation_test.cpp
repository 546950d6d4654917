// Whole runs: contacts counted on the right tick, several robots in one world, determinism.
#include "game/world/simulation.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "game/planners/planner.h"

namespace {

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

// Drives with a fixed twist whatever it senses: a scripted robot for contact tests.
class ConstantBrain final : public game::Brain {
 public:
  explicit ConstantBrain(game::Twist twist) : m_twist(twist) {}
  game::BrainDecision Decide(const game::BrainInput&) override {
    game::BrainDecision decision;
    decision.twist = m_twist;
    return decision;
  }

 private:
  game::Twist m_twist;
};

game::Scenario Crossing(const std::string& obstacleY) {
  return game::ParseScenario(
      "name: crossing\ndt: 0.03\nduration: 6\n"
      "robot: {start: {x: 0, y: 0, theta: 0}}\ngoal: {x: 10, y: 0}\n"
      "obstacles:\n  - {shape: circle, radius: 0.075, motion: {x: 1.5, y: \"" +
          obstacleY + "\"}}\n",
      "crossing.yaml");
}

std::vector<game::RobotSetup> DriveStraight(const game::Scenario& scenario, double speed) {
  std::vector<game::RobotSetup> robots;
  robots.push_back(
      {scenario.robot, scenario.goal, std::make_unique<ConstantBrain>(game::Twist{speed, 0.0})});
  return robots;
}

TEST(Simulation, ContactWithACrossingObstacleIsCountedFromTheTickTheGeometrySays) {
  // Robot along y = 0 at 0.4 m/s, obstacle crossing x = 1.5 upward at 0.25 m/s.
  const game::Scenario scenario = Crossing("-0.9 + 0.25*t");
  std::optional<std::uint64_t> expected;
  for (std::uint64_t k = 0; k <= scenario.TickLimit() && !expected; ++k) {
    const double t = k * scenario.dt;
    const double robotX = 0.4 * scenario.dt * k;
    if (std::hypot(1.5 - robotX, -0.9 + 0.25 * t) < 0.15) expected = k;
  }
  ASSERT_TRUE(expected);

  game::Simulation simulation(scenario, DriveStraight(scenario, 0.4));
  const engine::Entity robot = simulation.Robots().front();
  std::optional<std::uint64_t> firstContact;
  while (!simulation.Done()) {
    simulation.Tick();
    if (!firstContact && simulation.Metrics(robot).collisionEvents > 0) {
      firstContact = simulation.TickCount();
    }
  }
  EXPECT_EQ(firstContact, expected);
  EXPECT_EQ(simulation.Metrics(robot).collisionEvents, 1u);
  EXPECT_GT(simulation.Metrics(robot).collisionTicks, 1u);
  EXPECT_LT(simulation.Metrics(robot).minClearance, 0.0);
}

// A wall across the way, turned: the robot touches it on the first tick its centre comes within
// its radius of the wall's face, and the run's clearance is measured to the face.
TEST(Simulation, ContactWithAStaticWallIsCountedFromTheTickTheExactDistanceSays) {
  const game::Scenario scenario = game::ParseScenario(
      "name: wall\ndt: 0.03\nduration: 3\nrobot: {start: {x: 0, y: 0, theta: 0}}\n"
      "goal: {x: 10, y: 0}\n"
      "obstacles:\n  - {shape: wall, from: [1, -1], to: [1.2, 1], thickness: 0.1}\n",
      "wall.yaml");
  const engine::Shape& wall = scenario.obstacles[0].shape;
  std::optional<std::uint64_t> expected;
  for (std::uint64_t k = 0; k <= scenario.TickLimit() && !expected; ++k) {
    const double x = 0.4 * scenario.dt * k;
    if (engine::CoreDistance({x, 0.0}, wall, engine::Pose2{}) < 0.075) expected = k;
  }
  ASSERT_TRUE(expected);
  game::Simulation simulation(scenario, DriveStraight(scenario, 0.4));
  const engine::Entity robot = simulation.Robots().front();
  std::optional<std::uint64_t> firstContact;
  double clearance = INFINITY;
  while (!simulation.Done()) {
    simulation.Tick();
    const double x = simulation.Robot(robot).pose.x;
    clearance = std::min(clearance, engine::CoreDistance({x, 0.0}, wall, engine::Pose2{}) - 0.075);
    if (!firstContact && simulation.Metrics(robot).collisionEvents > 0) {
      firstContact = simulation.TickCount();
    }
  }
  EXPECT_EQ(firstContact, expected);
  EXPECT_EQ(simulation.Metrics(robot).minClearance, clearance);
  EXPECT_LT(clearance, -0.075);  // it drove right through: the wall's far side
}

// The robot at 15 m/s moves 0.45 m a tick; an obstacle half way between two of its states,
// 0.10 m off its line, is 0.246 m from both (clear at every tick) yet the discs overlap by
// 0.05 m as the robot passes.
game::Scenario Tunnel(const std::string& episode) {
  return game::ParseScenario(
      "name: tunnel\ndt: 0.03\nduration: 1\nrobot: {start: {x: 0, y: 0, theta: 0}}\n"
      "goal: {x: 100, y: 0}\n"
      "obstacles:\n  - {shape: circle, radius: 0.075, pose: {x: 0.675, y: 0.1}}\n" +
          episode,
      "tunnel.yaml");
}

TEST(Simulation, AFastRobotPassingThroughAnObstacleBetweenTicksIsASweptContact) {
  const game::Scenario scenario = Tunnel("");
  game::Simulation simulation(scenario, DriveStraight(scenario, 15.0));
  simulation.Run();
  const game::RunMetrics& m = simulation.Metrics(simulation.Robots().front());
  EXPECT_EQ(m.collisionTicks, 0u);  // the paper's count sees nothing
  EXPECT_NEAR(m.minClearance, std::hypot(0.225, 0.1) - 0.15, 1e-12);
  EXPECT_EQ(m.sweptContactEvents, 1u);
  EXPECT_DOUBLE_EQ(m.minClearanceSwept, 0.1 - 0.15);
  EXPECT_FALSE(m.CollisionFree());
  EXPECT_EQ(m.Result(), game::Outcome::Collision);
}

TEST(Simulation, AnEpisodeThatEndsOnCollisionStopsAtTheTickOfTheFirstContact) {
  const game::Scenario scenario = Tunnel("episode: {on_collision: end}\n");
  game::Simulation simulation(scenario, DriveStraight(scenario, 15.0));
  simulation.Run();
  const engine::Entity robot = simulation.Robots().front();
  EXPECT_EQ(simulation.Metrics(robot).ticks, 2u);  // from 0.45 to 0.9 it passed the obstacle
  EXPECT_NEAR(simulation.Robot(robot).pose.x, 0.9, 1e-12);
  EXPECT_EQ(simulation.Metrics(robot).Result(), game::Outcome::Collision);
  EXPECT_TRUE(simulation.Done());
}

TEST(Simulation, OutcomesAreSuccessCollisionOrTimeout) {
  // Nothing in the way: success; the goal out of reach in the time limit: timeout.
  const std::string open =
      "name: open\ndt: 0.03\nduration: 10\nrobot: {start: {x: 0, y: 0, theta: 0}}\n"
      "goal: {x: 1, y: 0, tolerance: 0.05}\n";
  const game::Scenario reachable = game::ParseScenario(open + "obstacles: []\n", "open.yaml");
  game::Simulation fine(reachable, DriveStraight(reachable, 0.5));
  fine.Run();
  EXPECT_EQ(fine.Metrics(fine.Robots().front()).Result(), game::Outcome::Success);
  const game::Scenario hurried =
      game::ParseScenario(open + "obstacles: []\nepisode: {time_limit: 1.5}\n", "hurried.yaml");
  EXPECT_EQ(hurried.TickLimit(), 50u);
  game::Simulation late(hurried, DriveStraight(hurried, 0.5));
  late.Run();
  const game::RunMetrics& m = late.Metrics(late.Robots().front());
  EXPECT_EQ(m.ticks, 50u);
  EXPECT_FALSE(m.reached);
  EXPECT_EQ(m.Result(), game::Outcome::Timeout);
  // Reaching the goal after a contact is not a success.
  const game::Scenario blocked = game::ParseScenario(
      open + "obstacles:\n  - {shape: circle, radius: 0.1, pose: {x: 0.5, y: 0.15}}\n",
      "blocked.yaml");
  game::Simulation bumped(blocked, DriveStraight(blocked, 0.5));
  bumped.Run();
  EXPECT_TRUE(bumped.Metrics(bumped.Robots().front()).reached);
  EXPECT_EQ(bumped.Metrics(bumped.Robots().front()).Result(), game::Outcome::Collision);
}

TEST(Simulation, ANearMissByOneMillimetreCountsNoCollision) {
  const game::Scenario scenario = Crossing("0.151");
  game::Simulation simulation(scenario, DriveStraight(scenario, 0.4));
  simulation.Run();
  const game::RunMetrics& metrics = simulation.Metrics(simulation.Robots().front());
  EXPECT_EQ(metrics.collisionEvents, 0u);
  EXPECT_EQ(metrics.collisionTicks, 0u);
  EXPECT_NEAR(metrics.minClearance, 0.001, 1e-9);
}

TEST(Simulation, TwoRobotsShareOneWorldAndEachReachesItsGoal) {
  const game::Scenario scenario = game::ParseScenario(
      "name: two\nduration: 30\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 2, y: 0}\n"
      "obstacles:\n  - {shape: circle, radius: 0.075, motion: {x: 1, y: 0.05}}\n",
      "two.yaml");
  std::vector<game::RobotSetup> robots;
  game::RobotSpec second = scenario.robot;
  // A metre apart: each senses the other (a robot is an obstacle to the others), but never
  // within d_min.
  second.start = {2.0, 1.0, 3.14159};
  robots.push_back({scenario.robot, scenario.goal, game::MakeBrain("bug0+", scenario.planner, 1)});
  robots.push_back({second, {{0.0, 1.0}, 0.01}, game::MakeBrain("bug0-", scenario.planner, 1)});
  game::Simulation simulation(scenario, std::move(robots));
  simulation.Run();
  ASSERT_EQ(simulation.Robots().size(), 2u);
  for (const engine::Entity robot : simulation.Robots()) {
    const game::RunMetrics& metrics = simulation.Metrics(robot);
    EXPECT_TRUE(metrics.reached);
    EXPECT_LT(engine::Distance(simulation.Robot(robot).pose.Position(),
                               simulation.Robot(robot).goal.position),
              0.01);
  }
  // The two robots started in different places and sensed the obstacle from different sides.
  EXPECT_NE(simulation.Metrics(simulation.Robots()[0]).pathLength,
            simulation.Metrics(simulation.Robots()[1]).pathLength);
}

std::vector<engine::Pose2> PosesOfRun(const game::Scenario& scenario, const std::string& planner) {
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, game::MakeBrain(planner, scenario.planner, 7)});
  game::Simulation simulation(scenario, std::move(robots));
  std::vector<engine::Pose2> poses{simulation.Robot(simulation.Robots().front()).pose};
  while (!simulation.Done()) {
    simulation.Tick();
    poses.push_back(simulation.Robot(simulation.Robots().front()).pose);
  }
  return poses;
}

TEST(Simulation, TwoRunsOfTheSameScenarioGiveIdenticalPosesEveryTick) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  for (const std::string planner : {"bug0+", "bug0-"}) {
    const auto first = PosesOfRun(scenario, planner);
    const auto second = PosesOfRun(scenario, planner);
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t tick = 0; tick < first.size(); ++tick) {
      ASSERT_EQ(first[tick], second[tick]) << planner << " differs at tick " << tick;
    }
  }
}

// 1000 m/s for 0.03 s is 30 m a tick: from 9990 m the robot's disc is beyond the 32768 m where
// the physics world is exact after tick 760 (9990 + 760 x 30 = 32790 m), and the run stops there,
// saying where.
TEST(Simulation, ARobotDrivenOutOfTheWorldStopsTheRunSayingWhere) {
  const game::Scenario scenario = game::ParseScenario(
      "name: away\ndt: 0.03\nduration: 30\n"
      "robot: {start: {x: 9990, y: 0, theta: 0}}\ngoal: {x: -10, y: 0}\nobstacles: []\n",
      "away.yaml");
  game::Simulation simulation(scenario, DriveStraight(scenario, 1000.0));
  try {
    while (!simulation.Done()) simulation.Tick();
    FAIL() << "the robot was simulated beyond the world";
  } catch (const game::LeftWorldError& error) {
    EXPECT_EQ(simulation.TickCount(), 759u);
    EXPECT_EQ(std::string(error.what()),
              "robot 1 left the world at t = 22.8 s, at (32790, 0): beyond 32768 m from the "
              "origin contacts are no longer exact");
  }
}

TEST(Simulation, MetricsAddUpFromTheStates) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  const game::RunResult result = game::RunScenario(scenario, "bug0+", 1);
  const auto poses = PosesOfRun(scenario, "bug0+");
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    length += engine::Distance(poses[i - 1].Position(), poses[i].Position());
  }
  EXPECT_EQ(result.metrics.pathLength, length);
  EXPECT_EQ(result.metrics.ticks, poses.size() - 1);
  ASSERT_TRUE(result.metrics.reached);
  EXPECT_EQ(*result.metrics.arrivalTime, static_cast<double>(result.metrics.ticks) * scenario.dt);
  EXPECT_LT(engine::Distance(poses.back().Position(), scenario.goal.position), 0.01);
  EXPECT_GE(engine::Distance(poses[poses.size() - 2].Position(), scenario.goal.position), 0.01);
}

}  // namespace
