// The lidar: beams at known angles meet shapes and maps at the ranges worked out by hand, noise
// comes from the run's seed alone, scans follow their rate, and with `sensing: lidar` a
// brain's nearest obstacle is the nearest beam.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

constexpr double kPi = std::numbers::pi;

game::Scenario WithLidar(const std::string& lidar, const std::string& obstacles,
                         const std::string& extra = "") {
  return game::ParseScenario(
      "name: lidar\ndt: 0.03\nduration: 3\n"
      "robot:\n  start: {x: 0, y: 0, theta: 0}\n  lidar: " +
          lidar + "\n" + extra + "goal: {x: 10, y: 0}\nobstacles:\n" + obstacles,
      "lidar.yaml");
}

class Still final : public game::Brain {
 public:
  explicit Still(game::Twist twist = {}) : m_twist(twist) {}
  game::BrainDecision Decide(const game::BrainInput& input) override {
    last = input.nearest;
    game::BrainDecision decision;
    decision.twist = m_twist;
    return decision;
  }
  game::Perception last;

 private:
  game::Twist m_twist;
};

std::unique_ptr<game::Simulation> Start(const game::Scenario& scenario, std::uint64_t seed,
                                        game::Twist twist = {}) {
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, std::make_unique<Still>(twist), seed});
  return std::make_unique<game::Simulation>(scenario, std::move(robots));
}

// Three beams over 120 degrees: at -60, 0 and +60 degrees from the heading.
TEST(Lidar, BeamsMeetABoxAndACircleAtTheirExactRanges) {
  const game::Scenario scenario = WithLidar(
      "{beams: 3, fov: 2.0943951023931953, range: 5}",
      "  - {shape: box, width: 1.0, height: 6.0, pose: {x: 2.0, y: 0.0}}\n"  // face x = 1.5
      "  - {shape: circle, radius: 0.5, pose: {x: 1.0, y: -1.7320508075688772}}\n");
  const auto& lidar = *scenario.robot.lidar;
  EXPECT_DOUBLE_EQ(lidar.Angle(0), -kPi / 3);
  EXPECT_DOUBLE_EQ(lidar.Angle(1), 0.0);
  EXPECT_DOUBLE_EQ(lidar.Angle(2), kPi / 3);
  const auto simulation = Start(scenario, 1);
  const auto& scan = simulation->Robot(simulation->Robots().front()).scan;
  ASSERT_EQ(scan.size(), 3u);
  EXPECT_EQ(scan[1], 1.5);  // straight ahead to the box's face
  // At +60 degrees the face x = 1.5 is 1.5 / cos 60 = 3 away (at y = 2.6, on the box).
  EXPECT_NEAR(scan[2], 3.0, 1e-12);
  // At -60 degrees the circle's centre is on the beam, 2 away: its near side at 1.5, before
  // the box (3).
  EXPECT_NEAR(scan[0], 1.5, 1e-12);
}

TEST(Lidar, BeamsMeetTheMapAndReadInfinityWhereNothingIsInRange) {
  game::Scenario office =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/office.yaml");
  office.obstacles.clear();
  office.robot.start = {0.8, 0.6, -kPi / 2};  // facing the wall whose face is y = 0.1
  office.robot.lidar = game::LidarSpec{4, 2 * kPi, 3.0, 0.0, std::nullopt};
  const auto simulation = Start(office, 1);
  const auto& scan = simulation->Robot(simulation->Robots().front()).scan;
  // Beams at -180, -90, 0 and 90 degrees from the heading (-90): up, left, down, right.
  EXPECT_EQ(scan[0], INFINITY);      // up: the meeting room's wall at y = 5 is 4.4 away
  EXPECT_NEAR(scan[1], 0.7, 1e-12);  // left: the wall whose face is x = 0.1
  EXPECT_NEAR(scan[2], 0.5, 1e-12);  // down: the wall whose face is y = 0.1
  EXPECT_EQ(scan[3], INFINITY);      // right: the kitchen's wall at x = 7, 6.2 away
  office.robot.lidar->range = 0.45;
  const auto shortSighted = Start(office, 1);
  for (const double range : shortSighted->Robot(shortSighted->Robots().front()).scan) {
    EXPECT_EQ(range, INFINITY);
  }
}

TEST(Lidar, NoiseComesFromTheRunsSeedAndHasTheStatedSpread) {
  const game::Scenario scenario =
      WithLidar("{beams: 400, fov: 0.2, range: 5, noise_std: 0.02}",
                "  - {shape: box, width: 1.0, height: 4.0, pose: {x: 2.0, y: 0.0}}\n");
  auto scanOf = [&](std::uint64_t seed) {
    const auto simulation = Start(scenario, seed);
    return simulation->Robot(simulation->Robots().front()).scan;
  };
  const auto first = scanOf(7);
  EXPECT_EQ(scanOf(7), first);  // the same seed: the same noise, bit for bit
  EXPECT_NE(scanOf(8), first);
  double sum = 0.0, squares = 0.0;
  const auto& lidar = *scenario.robot.lidar;
  for (int i = 0; i < lidar.beams; ++i) {
    const double truth = 1.5 / std::cos(lidar.Angle(i));
    const double error = first[static_cast<std::size_t>(i)] - truth;
    sum += error;
    squares += error * error;
  }
  const double n = lidar.beams;
  EXPECT_LT(std::abs(sum / n), 4 * 0.02 / std::sqrt(n));  // unbiased
  EXPECT_NEAR(std::sqrt(squares / n), 0.02, 0.02 * 0.15);
}

TEST(Lidar, ScansAreTakenAtTheirRateAndHeldBetween) {
  // 10 scans a second at dt = 0.03: one every 3 ticks (0.09 s), for a robot driving at 1 m/s.
  const game::Scenario scenario =
      WithLidar("{beams: 1, fov: 0.1, range: 5, rate: 10}",
                "  - {shape: box, width: 1.0, height: 4.0, pose: {x: 3.0, y: 0.0}}\n");
  EXPECT_EQ(scenario.robot.lidar->PeriodTicks(scenario.dt), 3u);
  const auto simulation = Start(scenario, 1, {1.0, 0.0});
  const engine::Entity robot = simulation->Robots().front();
  for (int tick = 1; tick <= 9; ++tick) {
    simulation->Tick();
    const double scannedAt = 0.03 * (tick / 3 * 3);  // the robot's x at the last scan
    EXPECT_NEAR(simulation->Robot(robot).scan[0], 2.5 - scannedAt, 1e-12) << "tick " << tick;
  }
}

TEST(Lidar, WithLidarSensingTheNearestObstacleIsTheNearestBeam) {
  const std::string obstacles =
      "  - {shape: box, width: 1.0, height: 4.0, pose: {x: 2.0, y: 0.0}}\n"
      "  - {shape: circle, radius: 0.1, pose: {x: 0.0, y: 1.0}}\n";
  const game::Scenario scenario =
      WithLidar("{beams: 8, range: 5}", obstacles, "  sensing: lidar\n");
  const auto simulation = Start(scenario, 1);
  const engine::Entity robot = simulation->Robots().front();
  const game::BrainInput input = simulation->NextBrainInput(robot);
  // Beams every 45 degrees from -180: the one at 90 meets the circle above at 0.9 (its
  // surface, as a lidar sees it), nearer than the box ahead at 1.5.
  const auto& scan = simulation->Robot(robot).scan;
  EXPECT_EQ(*std::min_element(scan.begin(), scan.end()), scan[6]);
  EXPECT_NEAR(input.nearest.distance, 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(input.nearest.bearing, kPi / 2);
  EXPECT_EQ(input.scan.size(), 8u);
  // Ground truth (the default) measures the circle's centre: 1.0 exactly.
  const game::Scenario truth = WithLidar("{beams: 8, range: 5}", obstacles);
  const auto exact = Start(truth, 1);
  EXPECT_EQ(exact->NextBrainInput(exact->Robots().front()).nearest.distance, 1.0);
}

}  // namespace
