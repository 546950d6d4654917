// DWA on cases worked out by hand: the window, an obstacle straight ahead at full speed, and
// an open field.
#include "game/planners/dwa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "brain_canvas.h"
#include "engine/geometry.h"
#include "game/core/random.h"
#include "given_obstacles.h"

namespace {

game::DwaSettings Settings() {
  game::DwaSettings settings;
  settings.fallback = {0.5, 3.0, 1.0, 6.0, INFINITY};
  return settings;
}

game::BrainInput At(engine::Pose2 pose, game::Twist velocity, engine::Vec2 goal) {
  game::BrainInput input;
  input.dt = 0.03;
  input.pose = pose;
  input.velocity = velocity;
  input.goal = goal;
  input.goalTolerance = 0.01;
  input.robotRadius = 0.075;
  return input;
}

game::ObstacleForecast Still(std::vector<engine::Vec2> at, int steps) {
  game::ObstacleForecast forecast;
  forecast.steps = steps;
  forecast.shapes.assign(at.size(), engine::CircleShape{0.075});
  for (int l = 0; l <= steps; ++l)
    for (const engine::Vec2 p : at) forecast.poses.push_back({p.x, p.y, 0.0});
  return forecast;
}

TEST(Dwa, TheWindowIsWhatOneTickOfAccelerationReaches) {
  const game::RobotLimits limits{0.5, 3.0, 1.0, 6.0, INFINITY};
  // From (0.2, 0.1): v +- 1 * 0.03, omega +- 6 * 0.03.
  const game::DynamicWindow window = game::WindowOf({0.2, 0.1}, limits, 0.03);
  EXPECT_NEAR(window.vLow, 0.17, 1e-15);
  EXPECT_NEAR(window.vHigh, 0.23, 1e-15);
  EXPECT_NEAR(window.omegaLow, -0.08, 1e-15);
  EXPECT_NEAR(window.omegaHigh, 0.28, 1e-15);
  // Near the limits the window is cut by them, and v never goes backwards.
  const game::DynamicWindow edge = game::WindowOf({0.49, 2.95}, limits, 0.03);
  EXPECT_NEAR(edge.vHigh, 0.5, 1e-15);
  EXPECT_NEAR(edge.omegaHigh, 3.0, 1e-15);
  EXPECT_EQ(game::WindowOf({0.01, 0.0}, limits, 0.03).vLow, 0.0);
}

// At v_max with an obstacle 0.9 m straight ahead: the straight arc reaches it after 1.5 s of
// its 1.7 s; turning at the most one tick allows, 0.18 rad/s, clears it by 0.5 * 0.18 * 1.5^2
// / 2 = 0.10 m sideways (0.18 m centre to centre against the 0.15 m of contact). Some arcs are
// free of predicted contact, so only they are admissible: the robot keeps a way to stop.
TEST(Dwa, AtFullSpeedTowardAnObstacleItTurnsOntoAnArcThatStaysFree) {
  const game::DwaSettings settings = Settings();
  const game::BrainInput input = At({0.0, 0.0, 0.0}, {0.5, 0.0}, {4.0, 0.0});
  const game::ObstacleForecast forecast = Still({{0.9, 0.0}}, 57);
  const game::DwaPlan plan = game::PlanDwa(input, settings, forecast, false);
  ASSERT_GT(plan.admissible, 0);
  EXPECT_LE(std::abs(plan.chosen.v - 0.5), 1.0 * 0.03 + 1e-12);  // accel_max
  EXPECT_LE(std::abs(plan.chosen.omega), 6.0 * 0.03 + 1e-12);    // alpha_max
  EXPECT_NE(plan.chosen.omega, 0.0);
  // The chosen arc, in closed form for sim_time, stays clear of the obstacle.
  const double radius = plan.chosen.v / plan.chosen.omega;
  for (int k = 1; k <= 57; ++k) {
    const double turned = plan.chosen.omega * 0.03 * k;
    const double x = radius * std::sin(turned);
    const double y = radius * (1.0 - std::cos(turned));
    EXPECT_GE(std::hypot(x - 0.9, y), 0.15) << "step " << k;
  }
  // The nearly straight arcs would hit it and were not admissible.
  int straight = 0;
  for (const game::DwaArc& arc : plan.arcs) {
    if (std::abs(arc.twist.omega) > 0.01) continue;
    EXPECT_FALSE(arc.admissible) << arc.twist.v << ", " << arc.twist.omega;
    EXPECT_TRUE(std::isfinite(arc.contactTime));
    ++straight;
  }
  EXPECT_EQ(straight, 40);
}

TEST(Dwa, InTheOpenItDrivesAtFullSpeedTowardTheGoal) {
  const game::DwaSettings settings = Settings();
  const game::BrainInput input = At({0.0, 0.0, 0.0}, {0.5, 0.0}, {10.0, 0.0});
  const game::DwaPlan plan = game::PlanDwa(input, settings, Still({}, 57), false);
  EXPECT_EQ(plan.admissible, 400);
  EXPECT_EQ(plan.chosen.v, 0.5);
  // 20 samples over [-0.18, 0.18] rad/s: the two nearest 0 are +-0.18 / 19.
  EXPECT_NEAR(std::abs(plan.chosen.omega), 0.18 / 19, 1e-12);
}

}  // namespace

namespace {

// What the editor shows of DWA: every arc of the last step, and the chosen one bold.
TEST(Dwa, ItDrawsEveryArcColouredAndTheChosenOneBold) {
  game::DwaBrain brain(Settings());
  brain.SetTracing(true);
  const game_test::GivenObstacles none;
  game::BrainInput input = At({0.0, 0.0, 0.0}, {0.3, 0.0}, {4.0, 0.0});
  input.obstacles = &none;
  const game::BrainDecision decision = brain.Decide(input);
  EXPECT_EQ(decision.values.count, 4u);
  EXPECT_EQ(decision.values.values[3].AsI64(), 400);  // admissible arcs
  game_test::CountingCanvas canvas;
  brain.Draw(canvas, input.pose);
  EXPECT_EQ(canvas.paths.size(), 401u);
  EXPECT_EQ(canvas.Bold(), 1);
  EXPECT_EQ(canvas.paths.back().points, 58u);  // the start and 57 steps of 1.7 s
}

}  // namespace

namespace {

// Circles and boxes moving in straight lines, each with its exact travel bound.
class LinearObstacles final : public game::ObstacleView {
 public:
  void Add(engine::Shape shape, engine::Vec2 at, engine::Vec2 velocity) {
    m_shapes.push_back(std::move(shape));
    m_at.push_back(at);
    m_velocity.push_back(velocity);
  }
  std::size_t Count() const override { return m_shapes.size(); }
  const engine::Shape& ShapeOf(std::size_t i) const override { return m_shapes[i]; }
  engine::Pose2 ScriptedPose(std::size_t i, double t) const override {
    return {m_at[i].x + t * m_velocity[i].x, m_at[i].y + t * m_velocity[i].y, 0.0};
  }
  double ScriptedTravel(std::size_t i, double from, double to) const override {
    return engine::Length(m_velocity[i]) * (to - from);
  }
  engine::Pose2 ObservedPose(std::size_t i) const override { return ScriptedPose(i, 0.0); }
  engine::Vec2 ObservedVelocity(std::size_t i) const override { return m_velocity[i]; }
  double ObservedTurnRate(std::size_t) const override { return 0.0; }

 private:
  std::vector<engine::Shape> m_shapes;
  std::vector<engine::Vec2> m_at, m_velocity;
};

// The region by hand: at 0.5 m/s (v_max) with 1 m/s^2, the window's fastest arc is 0.5 m/s;
// 1.7 s at dt = 0.1 is 17 steps, 0.85 m; plus clearance_cap 1 m, the robot's 0.075 m and a
// circle's 0.2 m: 2.125 m.
TEST(Dwa, ItForecastsOnlyWhatAnArcCanComeNearOfAndPlansAsWithEveryObstacle) {
  game::BrainInput hand = At({0.0, 0.0, 0.0}, {0.5, 0.0}, {4.0, 0.0});
  hand.dt = 0.1;
  const game::ForecastRegion region = game::DwaForecastRegion(hand, Settings());
  EXPECT_NEAR(region.within(engine::CircleShape{0.2}), 2.125, 1e-6);
  EXPECT_GE(region.within(engine::CircleShape{0.2}), 2.125);

  game::Random random(3);
  int culled = 0;
  for (int problem = 0; problem < 60; ++problem) {
    LinearObstacles view;
    const std::size_t count = 1 + random.Below(25);
    for (std::size_t k = 0; k < count; ++k) {
      engine::Shape shape = k % 3 == 2
                                ? engine::MakeBox(random.Uniform(0.1, 1.0), 0.2)
                                : engine::Shape{engine::CircleShape{random.Uniform(0.05, 0.4)}};
      view.Add(std::move(shape), {random.Uniform(-6, 6), random.Uniform(-6, 6)},
               {random.Uniform(-2, 2), random.Uniform(-2, 2)});
    }
    game::BrainInput input =
        At({random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-3, 3)},
           {random.Uniform(0, 0.5), random.Uniform(-2, 2)},
           {random.Uniform(-4, 4), random.Uniform(-4, 4)});
    input.obstacles = &view;
    input.time = random.Uniform(0, 5);
    const game::DwaSettings settings = Settings();
    const int steps = static_cast<int>(std::ceil(settings.simTime / input.dt - 1e-9));
    game::ObstacleForecast every, near;
    game::Forecast(view, input.time, input.dt, settings.prediction, steps, every);
    const game::ForecastRegion where = game::DwaForecastRegion(input, settings);
    game::Forecast(view, input.time, input.dt, settings.prediction, steps, near, &where);
    culled += near.shapes.size() < every.shapes.size();
    const game::DwaPlan a = game::PlanDwa(input, settings, every, false);
    const game::DwaPlan b = game::PlanDwa(input, settings, near, false);
    ASSERT_EQ(a.chosen, b.chosen) << "problem " << problem;
    ASSERT_EQ(a.bestScore, b.bestScore) << "problem " << problem;
    ASSERT_EQ(a.admissible, b.admissible);
    ASSERT_EQ(a.arcs.size(), b.arcs.size());
    for (std::size_t i = 0; i < a.arcs.size(); ++i) {
      ASSERT_EQ(a.arcs[i].score, b.arcs[i].score) << "problem " << problem << " arc " << i;
      ASSERT_EQ(a.arcs[i].contactTime, b.arcs[i].contactTime);
    }
  }
  EXPECT_GT(culled, 30);
}

}  // namespace

namespace {

// A holonomic robot (docs/planners.md, DWA): the window is the box about (vx, vy) that holds
// the disc of accel_max dt; its lines keep the heading.
game::BrainInput Holonomic(engine::Vec2 velocity, engine::Vec2 goal, double dt) {
  game::BrainInput input = At({0.0, 0.0, 0.0}, {0.0, 0.0, velocity.x, velocity.y}, goal);
  input.model = game::RobotModel::Holonomic;
  input.dt = dt;
  return input;
}

TEST(Dwa, AHolonomicRobotsWindowIsTheBoxAboutItsVelocityWithinVMax) {
  const game::RobotLimits limits{0.5, 3.0, 1.0, 6.0, INFINITY};
  const game::DynamicWindow window =
      game::WindowOf({0.0, 0.0, 0.2, 0.1}, limits, 0.03, game::RobotModel::Holonomic);
  EXPECT_NEAR(window.vLow, 0.17, 1e-15);  // vx +- 1 * 0.03
  EXPECT_NEAR(window.vHigh, 0.23, 1e-15);
  EXPECT_NEAR(window.omegaLow, 0.07, 1e-15);  // vy +- 1 * 0.03
  EXPECT_NEAR(window.omegaHigh, 0.13, 1e-15);
  const game::DynamicWindow edge =
      game::WindowOf({0.0, 0.0, -0.49, 0.0}, limits, 0.03, game::RobotModel::Holonomic);
  EXPECT_EQ(edge.vLow, -0.5);  // it may go any way, up to v_max
}

TEST(Dwa, AHolonomicRobotAtRestSetsOffStraightForTheGoal) {
  // A 3 x 3 grid over [-0.03, 0.03]^2; the corners (0.042 m/s from rest) are past one tick's
  // 0.03, so 5 velocities are admissible. Toward the goal (10, 0): (0.03, 0) faces it (heading 1),
  // clears everything (1) and scores 1 - |0.03 - 0.5| / 0.5 = 0.06 for speed, 0.624 in all;
  // standing faces it too but scores 0 for speed (0.6); sideways faces 90 degrees off (0.5).
  game::DwaSettings settings = Settings();
  settings.vSamples = settings.omegaSamples = 3;
  const game::DwaPlan plan =
      game::PlanDwa(Holonomic({0, 0}, {10, 0}, 0.03), settings, Still({}, 57), false);
  EXPECT_EQ(plan.admissible, 5);
  EXPECT_EQ(plan.chosen, (game::Twist{0.0, 0.0, 0.03, 0.0}));
  EXPECT_NEAR(plan.bestScore, 0.2 + 0.4 + 0.4 * 0.06, 1e-12);
}

TEST(Dwa, AHolonomicRobotSidestepsAnObstacleAheadWithoutTurning) {
  // At (0.3, 0) m/s, 0.1 s ticks, a disc at (0.6, 0): straight on, contact (0.15 m centre to
  // centre) comes at x = 0.45, after 1.5 s of the 1.7 s; a line with vy of +-0.1 m/s passes it.
  const game::DwaSettings settings = Settings();
  const game::DwaPlan plan =
      game::PlanDwa(Holonomic({0.3, 0}, {4, 0}, 0.1), settings, Still({{0.6, 0.0}}, 17), false);
  ASSERT_GT(plan.admissible, 0);
  EXPECT_EQ(plan.chosen.v, 0.0);
  EXPECT_EQ(plan.chosen.omega, 0.0);
  EXPECT_LE(std::hypot(plan.chosen.vx - 0.3, plan.chosen.vy), 0.1 + 1e-12);
  for (int k = 1; k <= 17; ++k) {
    const double t = 0.1 * k;
    EXPECT_GE(std::hypot(plan.chosen.vx * t - 0.6, plan.chosen.vy * t), 0.15) << "step " << k;
  }
  for (const game::DwaArc& arc : plan.arcs) {
    // Straight on, and reachable in a tick (the rest of the box is not admissible anyway).
    const bool reachable = std::hypot(arc.twist.vx - 0.3, arc.twist.vy) <= 0.1;
    if (std::abs(arc.twist.vy) > 0.02 || arc.twist.vx < 0.3 || !reachable) continue;
    EXPECT_FALSE(arc.admissible) << arc.twist.vx << ", " << arc.twist.vy;
    EXPECT_TRUE(std::isfinite(arc.contactTime));
  }
}

}  // namespace

namespace {

// A map's gaps measured only as far as the score needs them (below the capped clearance so
// far) give the plan that measuring every gap exactly gives, to the bit: on random maps with
// the robot among their walls, some arcs touching them, and circles about.
TEST(Dwa, GapsMeasuredOnlyAsFarAsTheScoreNeedsPlanAsExactOnes) {
  game::Random random(17);
  int touching = 0;
  for (int problem = 0; problem < 40; ++problem) {
    constexpr std::size_t kSide = 80;  // 4 m of 0.05 m cells
    std::vector<std::uint8_t> cells(kSide * kSide, 0);
    for (int wall = 0; wall < 12; ++wall) {
      const std::size_t i = random.Below(kSide - 10), j = random.Below(kSide - 10);
      const bool across = random.Below(2) == 0;
      for (std::size_t k = 0; k < 10; ++k)
        cells[(j + (across ? 0 : k)) * kSide + i + (across ? k : 0)] = 1;
    }
    const auto map = std::make_shared<const engine::OccupancyGrid>(kSide, kSide, 0.05, cells);
    game::BrainInput input =
        At({random.Uniform(0.5, 3.5), random.Uniform(0.5, 3.5), random.Uniform(-3, 3)},
           {random.Uniform(0, 0.5), random.Uniform(-2, 2)},
           {random.Uniform(0, 4), random.Uniform(0, 4)});
    const game::DwaSettings settings = Settings();
    const int steps = static_cast<int>(std::ceil(settings.simTime / input.dt - 1e-9));
    game::ObstacleForecast forecast;
    forecast.steps = steps;
    forecast.shapes = {engine::GridShape{map}, engine::CircleShape{0.2}};
    const engine::Vec2 disc{random.Uniform(0, 4), random.Uniform(0, 4)};
    for (int l = 0; l <= steps; ++l) {
      forecast.poses.push_back({});
      forecast.poses.push_back({disc.x + 0.01 * l, disc.y, 0.0});
    }
    const game::DwaPlan needed = game::PlanDwa(input, settings, forecast, false);
    const game::DwaPlan exact =
        game::PlanDwa(input, settings, forecast, false, game::DwaGaps::Exact);
    ASSERT_EQ(needed.chosen, exact.chosen) << "problem " << problem;
    ASSERT_EQ(needed.bestScore, exact.bestScore) << "problem " << problem;
    ASSERT_EQ(needed.admissible, exact.admissible);
    ASSERT_EQ(needed.arcs.size(), exact.arcs.size());
    bool touches = false;
    for (std::size_t i = 0; i < needed.arcs.size(); ++i) {
      ASSERT_EQ(needed.arcs[i].score, exact.arcs[i].score) << "problem " << problem << " arc " << i;
      ASSERT_EQ(needed.arcs[i].clearance, exact.arcs[i].clearance);
      ASSERT_EQ(needed.arcs[i].contactTime, exact.arcs[i].contactTime);
      touches = touches || std::isfinite(exact.arcs[i].contactTime);
    }
    touching += touches;
  }
  EXPECT_GT(touching, 5);  // the test saw arcs that meet a wall
}

}  // namespace
