// ORCA: a half-plane worked out by hand, the classic reciprocal demonstrations (two agents
// head-on, eight swapping across a circle), the infeasible case, and the robot's velocity
// tracking.
#include "game/robot/orca_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include "game/planners/orca.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"
#include "planners/brain_canvas.h"
#include "planners/given_obstacles.h"

namespace {

using engine::Vec2;

// Agents at (0, 0) and (2, 0) closing at 1 m/s each, radii 0.5, tau = 2: the relative velocity
// (2, 0) is inside the cone; w = (2, 0) - (2, 0) / 2 = (1, 0) points along the axis, so the
// nearest boundary is the right leg, direction (-sqrt(3) / 2, 1 / 2); u = (v . d) d - v
// = (-1/2, -sqrt(3)/2), and each takes half: the line passes (1, 0) + u / 2.
TEST(Orca, TheHalfPlaneOfTwoAgentsHeadOnWorkedOutByHand) {
  const game::OrcaLine line =
      game::OrcaHalfPlane({{0, 0}, {1, 0}, 0.5}, {{2, 0}, {-1, 0}, 0.5}, 2.0, 0.1, 0.5);
  EXPECT_NEAR(line.direction.x, -std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(line.direction.y, 0.5, 1e-12);
  EXPECT_NEAR(line.point.x, 0.75, 1e-12);
  EXPECT_NEAR(line.point.y, -std::sqrt(3.0) / 4, 1e-12);
  // Allowed: left of the line. Keeping the velocity (1, 0) is not; veering right is.
  auto allowed = [&](Vec2 v) {
    return line.direction.x * (v.y - line.point.y) - line.direction.y * (v.x - line.point.x) >= 0;
  };
  EXPECT_FALSE(allowed({1, 0}));
  EXPECT_TRUE(allowed({0.5, -0.8}));
}

// Holonomic agents stepped with ORCA's velocity every dt, reciprocal (each takes half). Each
// preferred velocity is turned by a hundredth of a radian, all the same way: in a perfectly
// symmetric encounter ORCA's nearest allowed velocity is straight ahead, slower, and the
// agents would slow together for ever (RVO2's examples perturb them for the same reason).
struct Crowd {
  std::vector<game::OrcaBody> bodies;
  std::vector<Vec2> goals;
  double minGap = INFINITY;  // least distance between surfaces seen

  void Step(double dt, double maxSpeed) {
    std::vector<Vec2> next(bodies.size());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      std::vector<game::OrcaLine> lines;
      for (std::size_t j = 0; j < bodies.size(); ++j) {
        if (j != i) lines.push_back(game::OrcaHalfPlane(bodies[i], bodies[j], 2.0, dt, 0.5));
      }
      const Vec2 toGoal = goals[i] - bodies[i].position;
      const double distance = engine::Length(toGoal);
      const double speed = std::min(maxSpeed, distance / dt);
      const Vec2 straight = distance > 0 ? (speed / distance) * toGoal : Vec2{};
      const double c = std::cos(0.01), s = std::sin(0.01);
      const Vec2 preferred{c * straight.x - s * straight.y, s * straight.x + c * straight.y};
      next[i] = game::SolveOrca(lines, maxSpeed, preferred).velocity;
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      bodies[i].velocity = next[i];
      bodies[i].position = bodies[i].position + dt * next[i];
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      for (std::size_t j = i + 1; j < bodies.size(); ++j) {
        minGap = std::min(minGap, engine::Distance(bodies[i].position, bodies[j].position) -
                                      bodies[i].radius - bodies[j].radius);
      }
    }
  }
  bool Arrived(double within) const {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (engine::Distance(bodies[i].position, goals[i]) > within) return false;
    }
    return true;
  }
};

TEST(Orca, TwoAgentsHeadOnSwapSidesWithoutContactSymmetrically) {
  Crowd crowd{{{{-2, 0}, {}, 0.3}, {{2, 0}, {}, 0.3}}, {{2, 0}, {-2, 0}}};
  for (int step = 0; step < 200; ++step) {
    crowd.Step(0.1, 1.0);
    // Point symmetry about the origin: each passes the other on its right, the same way.
    EXPECT_NEAR(crowd.bodies[0].position.x, -crowd.bodies[1].position.x, 1e-9);
    EXPECT_NEAR(crowd.bodies[0].position.y, -crowd.bodies[1].position.y, 1e-9);
  }
  EXPECT_TRUE(crowd.Arrived(1e-6));
  EXPECT_GE(crowd.minGap, -1e-9);
  EXPECT_LT(crowd.minGap, 0.2);  // they did pass close: it was a real encounter
}

TEST(Orca, EightAgentsOnACircleReachTheirAntipodesWithoutContact) {
  Crowd crowd;
  for (int k = 0; k < 8; ++k) {
    const double angle = 2 * std::numbers::pi * k / 8;
    const Vec2 at{4 * std::cos(angle), 4 * std::sin(angle)};
    crowd.bodies.push_back({at, {}, 0.5});
    crowd.goals.push_back(-1.0 * at);
  }
  for (int step = 0; step < 400 && !crowd.Arrived(1e-3); ++step) crowd.Step(0.1, 1.0);
  EXPECT_TRUE(crowd.Arrived(1e-3));
  EXPECT_GE(crowd.minGap, -1e-6);
}

// v.x >= 1 and v.x <= -1 cannot both hold: the 3-D program returns the velocity that violates
// the worse of them least, v.x = 0 (each violated by 1), still within the speed limit.
TEST(Orca, AnInfeasibleSetFallsBackToTheLeastViolatingVelocity) {
  const game::OrcaLine lines[] = {{{1, 0}, {0, -1}}, {{-1, 0}, {0, 1}}};
  const game::OrcaSolution solution = game::SolveOrca(lines, 2.0, {1.5, 0.5});
  EXPECT_FALSE(solution.feasible);
  EXPECT_NEAR(solution.velocity.x, 0.0, 1e-9);
  EXPECT_LE(engine::Length(solution.velocity), 2.0 + 1e-12);
  // Feasible sets are solved exactly: the nearest allowed velocity to the preferred one.
  const game::OrcaLine one[] = {{{1, 0}, {0, -1}}};
  const game::OrcaSolution nearest = game::SolveOrca(one, 2.0, {0.5, 0.5});
  EXPECT_TRUE(nearest.feasible);
  EXPECT_NEAR(nearest.velocity.x, 1.0, 1e-12);
  EXPECT_NEAR(nearest.velocity.y, 0.5, 1e-12);
}

// The robot's tracking law: turn toward the velocity, drive its projection on the heading.
// The head-on case above as the planner meets it: a holonomic robot of radius 0.5 at 1 m/s
// toward its goal, the disc closing at 1 m/s. The preferred velocity (1, 0) projects onto the
// line at its point (v - point is normal to the direction), so the robot takes the point:
// (1, 0) + u / 2 = (0.75, -sqrt(3)/4) with RVO2's half, (1, 0) + u = (0.5, -sqrt(3)/2) taking
// all of it (our default).
TEST(Orca, ThePlannerTakesTheShareOfAvoidanceItsResponsibilitySays) {
  game_test::GivenObstacles disc;
  disc.shapes = {engine::CircleShape{0.5}};
  disc.poses = {{2.0, 0.0, 0.0}};
  disc.velocities = {{-1.0, 0.0}};
  game::BrainInput input;
  input.dt = 0.1;
  input.model = game::RobotModel::Holonomic;
  input.velocity = {0.0, 0.0, 1.0, 0.0};
  input.goal = {10.0, 0.0};
  input.robotRadius = 0.5;
  input.obstacles = &disc;
  for (const auto& [share, x, y] :
       {std::tuple{0.5, 0.75, -std::sqrt(3.0) / 4}, std::tuple{1.0, 0.5, -std::sqrt(3.0) / 2}}) {
    game::PlannerSettings settings;
    game::ApplyAssignments({"planner.orca.responsibility=" + std::to_string(share),
                            "planner.orca.safety_margin=0", "planner.orca.preferred_speed=1",
                            "planner.orca.v_max=2", "planner.orca.prediction=constant_velocity"},
                           settings);
    const game::BrainDecision decision = game::MakeBrain("orca", settings, 1)->Decide(input);
    EXPECT_NEAR(decision.twist.vx, x, 1e-9) << share;
    EXPECT_NEAR(decision.twist.vy, y, 1e-9) << share;
    EXPECT_EQ(decision.twist.v, 0.0);
  }
}

TEST(Orca, TheRobotTracksTheVelocityByTurningTowardIt) {
  const game::Twist ahead = game::TrackVelocity({0, 0, 0}, {0.4, 0.3}, 4.0, 3.0);
  const double error = std::atan2(0.3, 0.4);
  EXPECT_NEAR(ahead.v, 0.5 * std::cos(error), 1e-12);
  EXPECT_NEAR(ahead.omega, 4.0 * error, 1e-12);
  const game::Twist behind = game::TrackVelocity({0, 0, 0}, {-0.5, 0.01}, 4.0, 3.0);
  EXPECT_EQ(behind.v, 0.0);      // turns in place toward a velocity behind it
  EXPECT_EQ(behind.omega, 3.0);  // as fast as allowed
}

}  // namespace

namespace {

// What the editor shows of ORCA: a half-plane per obstacle near the robot, and the chosen
// velocity.
TEST(Orca, TheRobotsPlannerDrawsItsHalfPlanesAndChosenVelocity) {
  const game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml");
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, game::MakeBrain("orca", scenario.planner, 1)});
  game::Simulation simulation(scenario, std::move(robots));
  const engine::Entity robot = simulation.Robots().front();
  simulation.BrainOf(robot).SetTracing(true);
  simulation.Tick();
  const game::BrainDecision& decision = simulation.Robot(robot).decision;
  // At t = 0 obstacle 7 is at (4, -0.5): 4.03 m away, 3.88 m surface to surface, beyond the
  // 3 m neighbour distance; the six others are nearer.
  EXPECT_EQ(decision.values.values[2].AsI64(), 6);
  game_test::CountingCanvas canvas;
  simulation.BrainOf(robot).Draw(canvas, simulation.Robot(robot).pose);
  EXPECT_EQ(canvas.paths.size(), 6u + 1);
  EXPECT_EQ(canvas.Bold(), 1);
}

// A robot (radius 0.1) 0.5 above the top edge of a 2 x 0.2 box, heading down at 0.5 m/s,
// tau = 2. Only the top edge faces it. Its velocity projects onto the cut-off segment (t = 1/2,
// both legs behind), so the line is the edge's own, moved by the radius: from (1, 0) - (0, 0.5)
// over tau, (0.5, -0.25), up by r / tau = 0.05: vy >= -0.2 (0.4 m in 2 s, the gap to the edge).
TEST(Orca, ABoxsLineIsItsNearEdgeWorkedOutByHand) {
  const std::vector<game::OrcaPolygon> box = {{{{-1, -0.2}, {1, -0.2}, {1, 0}, {-1, 0}}, {0, 0}}};
  std::vector<game::OrcaLine> lines;
  game::OrcaPolygonLines({{0, 0.5}, {0, -0.5}, 0.1}, box, 2.0, lines);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0].direction.x, 1.0, 1e-15);
  EXPECT_NEAR(lines[0].direction.y, 0.0, 1e-15);
  EXPECT_NEAR(lines[0].point.y, -0.2, 1e-15);
  const auto solution = game::SolveOrca(lines, 1.0, {0, -0.5}, lines.size());
  EXPECT_NEAR(solution.velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(solution.velocity.y, -0.2, 1e-12);
  // The box coming up at 0.3 m/s: the same line relative to it, so vy >= -0.2 + 0.3.
  std::vector<game::OrcaLine> moving;
  const std::vector<game::OrcaPolygon> rising = {{box[0].vertices, {0, 0.3}}};
  game::OrcaPolygonLines({{0, 0.5}, {0, -0.5}, 0.1}, rising, 2.0, moving);
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_NEAR(moving[0].point.y, 0.1, 1e-15);
  // Touching the edge (0.05 above it): away from it at once, vy >= 0.
  std::vector<game::OrcaLine> touching;
  game::OrcaPolygonLines({{0, 0.05}, {0, -0.5}, 0.1}, box, 2.0, touching);
  ASSERT_EQ(touching.size(), 1u);
  EXPECT_EQ(touching[0].point.y, 0.0);
  EXPECT_NEAR(touching[0].direction.x, 1.0, 1e-15);
  // Seen past its corner (the robot to the upper right, heading at the corner): one line, from
  // the cut-off circle or a leg of the corner, that forbids heading straight at it.
  std::vector<game::OrcaLine> corner;
  game::OrcaPolygonLines({{1.5, 0.5}, {-0.25, -0.25}, 0.1}, box, 2.0, corner);
  ASSERT_FALSE(corner.empty());
  const auto aside = game::SolveOrca(corner, 1.0, {-0.25, -0.25}, corner.size());
  EXPECT_GT(std::abs(aside.velocity.x - aside.velocity.y), 1e-3);  // no longer along (1, 1)
}

// In a room (a map's rectangles all round), the robot's ORCA keeps off every wall, not only the
// nearest: heading for a goal beyond a wall corner, it never touches the map.
TEST(Orca, TheRobotKeepsOffEveryWallOfAMap) {
  game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/office.yaml");
  scenario.obstacles.clear();  // the walls and desks alone
  const game::RunResult result = game::RunScenario(scenario, "orca", 1);
  EXPECT_TRUE(result.metrics.reached);
  EXPECT_TRUE(result.metrics.CollisionFree())
      << result.metrics.collisionTicks << " ticks, " << result.metrics.sweptContactEvents
      << " swept contacts";
}

}  // namespace
