// D-Bug0 (method §3): the design vector, rollouts with the live Bug0 and kinematics, the
// objective and constraints, prediction, and when the brain optimises.
#include "game/planners/dbug0.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include "game/core/planning_threads.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

TEST(Dbug0, DesignVectorMapsSToASideByItsSign) {
  // method §3, eq. 18: +1 if s >= 0 else -1.
  EXPECT_EQ(game::ParamsFromDesign({0.0, 0.3, 7.0}), (game::Bug0Params{+1, 0.3, 7.0}));
  EXPECT_EQ(game::ParamsFromDesign({0.99, 0.0, 0.0}).side, +1);
  EXPECT_EQ(game::ParamsFromDesign({-1e-12, 1.0, 10.0}), (game::Bug0Params{-1, 1.0, 10.0}));
}

TEST(Dbug0, DefaultSettingsAreThePapers) {
  const game::Dbug0Settings settings;
  EXPECT_EQ(settings.de.populationSize, 20);
  EXPECT_EQ(settings.de.generations, 100);
  EXPECT_EQ(settings.de.F, 0.5);
  EXPECT_EQ(settings.de.CR, 0.5);
  EXPECT_EQ(settings.horizonSteps, 10);
  EXPECT_EQ(settings.lower, Eigen::Vector3d(-1.0, 0.0, 0.0));
  EXPECT_EQ(settings.upper, Eigen::Vector3d(1.0, 1.0, 10.0));
  EXPECT_EQ(settings.prediction, game::Prediction::Oracle);
  EXPECT_EQ(settings.de.repair, game::BoundRepair::Resample);
  // ours, off: eq. 14 as the paper has it
  EXPECT_EQ(settings.safetyMargin, 0.0);
  EXPECT_FALSE(settings.swept);
  EXPECT_FALSE(settings.predictedContactTrigger);
  EXPECT_FALSE(settings.capGoalGain);
}

// One obstacle standing still at `at` over a horizon of `steps`.
game::ObstacleForecast StillObstacle(engine::Vec2 at, int steps) {
  game::ObstacleForecast forecast;
  forecast.steps = steps;
  forecast.shapes = {engine::CircleShape{0.075}};
  forecast.poses.assign(steps + 1, engine::Pose2{at.x, at.y, 0.0});
  return forecast;
}

// The paper's robot and Bug0 (method §1, §2) heading for (4, 0).
game::RolloutModel PaperModel() {
  game::RolloutModel model;
  model.goal = {4.0, 0.0};
  model.dt = 0.03;
  model.dMin = 0.2;
  model.robotRadius = 0.075;
  return model;
}

// PaperModel with a goal uniform in [-span, span]^2, and centre distances for even problem
// numbers, surface distances for odd ones.
game::RolloutModel RandomModel(game::Random& random, int problem, double span) {
  game::RolloutModel model = PaperModel();
  model.goal = {random.Uniform(-span, span), random.Uniform(-span, span)};
  model.obstacleDistance =
      problem % 2 ? engine::DistanceMode::Surface : engine::DistanceMode::Centre;
  return model;
}

TEST(Dbug0, RolloutDrivesTheLiveBug0LawAndKinematicsAndCountsCollisionsPerStep) {
  const engine::Vec2 obstacle{0.25, 0.02};
  const game::ObstacleForecast forecast = StillObstacle(obstacle, 12);
  const game::RolloutModel model = PaperModel();
  const game::Bug0Params params{-1, 0.4, 3.0};
  std::vector<double> scratch;
  std::vector<engine::Pose2> path;
  const auto outcome = game::Rollout({0.0, 0.0, 0.0}, params, model, forecast, scratch, &path);

  // The same loop written out: sense the obstacle's centre, Bug0, Euler.
  engine::Pose2 pose{0.0, 0.0, 0.0};
  int collisions = 0;
  ASSERT_EQ(path.size(), 13u);
  EXPECT_EQ(path[0], pose);
  for (int l = 1; l <= 12; ++l) {
    const engine::Vec2 offset = obstacle - pose.Position();
    const game::Perception nearest{engine::Length(offset), std::atan2(offset.y, offset.x)};
    const auto command = game::Bug0Law(pose, model.goal, nearest, params, model.dMin);
    pose = game::IntegrateEuler(pose, command.twist, model.dt);
    EXPECT_EQ(path[l], pose) << "step " << l;
    collisions += engine::Distance(pose.Position(), obstacle) < 0.15 ? 1 : 0;
  }
  EXPECT_EQ(outcome.final, pose);
  EXPECT_EQ(outcome.collisions, collisions);
  EXPECT_GT(collisions, 0);  // 25 cm ahead at 2 m/s: the robot cannot avoid it in time
}

// The safety margin (ours, not the paper's): a robot passing an obstacle 6 cm clear (surface to
// surface, centres 0.21 m apart, never within d_min) breaks no constraint without a margin or
// with one of 5 cm, and with one of 7 cm at every step nearer than 0.15 + 0.07 m, counted here
// from the path; the batch and its lanes agree, and the margin leaves the path alone.
TEST(Dbug0, ASafetyMarginCountsEveryStepNearerThanItAsAViolation) {
  const engine::Vec2 obstacle{0.5, 0.21};
  const game::ObstacleForecast forecast = StillObstacle(obstacle, 12);
  const game::Bug0Params params{1, 0.4, 3.0};
  std::vector<double> scratch;
  const auto run = [&](double margin, std::vector<engine::Pose2>* path) {
    game::RolloutModel model = PaperModel();
    model.margin = margin;
    const auto scalar = game::Rollout({0.0, 0.0, 0.0}, params, model, forecast, scratch, path);
    game::RolloutBatch batch;
    batch.Prepare({0.0, 0.0, 0.0}, model, forecast);
    const auto batched = batch.Run(params, 1000);
    EXPECT_EQ(batched.collisions, scalar.collisions) << margin;
    EXPECT_EQ(batched.final, scalar.final) << margin;
    return scalar;
  };
  std::vector<engine::Pose2> path, again;
  EXPECT_EQ(run(0.0, &path).collisions, 0);
  EXPECT_EQ(run(0.05, nullptr).collisions, 0);
  const auto wide = run(0.07, &again);
  EXPECT_EQ(again, path);
  int near = 0;
  double closest = INFINITY;
  for (std::size_t l = 1; l < path.size(); ++l) {
    const double d = engine::Distance(path[l].Position(), obstacle);
    closest = std::min(closest, d);
    near += d < 0.15 + 0.07 ? 1 : 0;
  }
  EXPECT_NEAR(closest, 0.21, 0.005);  // it did pass the obstacle within the horizon
  EXPECT_GT(near, 0);
  EXPECT_EQ(wide.collisions, near);
}

// Rollout, RolloutBatch one at a time and in every SIMD width: the same outcome to the bit.
game::RolloutOutcome RollEveryWay(const engine::Pose2& start, const game::Bug0Params& params,
                                  const game::RolloutModel& model,
                                  const game::ObstacleForecast& forecast,
                                  std::vector<engine::Pose2>* path = nullptr) {
  std::vector<double> scratch;
  const auto scalar = game::Rollout(start, params, model, forecast, scratch, path);
  game::RolloutBatch batch;
  batch.Prepare(start, model, forecast);
  std::vector<int> widths{1};
  for (const int width : game::RolloutBatch::LaneWidths()) widths.push_back(width);
  for (const int width : widths) {
    const double limit = INFINITY;
    game::RolloutOutcome outcome;
    batch.RunMany({&params, 1}, {&limit, 1}, {&outcome, 1}, width);
    EXPECT_EQ(outcome.collisions, scalar.collisions) << "width " << width;
    EXPECT_EQ(outcome.final, scalar.final) << "width " << width;
  }
  return scalar;
}

// The swept constraint (ours): an obstacle crossing the robot's path so fast that it is 0.6 m
// to one side at a tick and 0.6 m to the other at the next breaks no constraint at the ticks,
// and one at the first step swept. Worked out: the robot goes from (0, 0) to (0.06, 0) (the goal
// law's d_g / 2 = 2 m/s for 0.03 s), the obstacle from (0.03, -0.6) to (0.03, 0.6); their
// relative position (-0.03, 0.6) + s (0.06, -1.2) is 0 at s = 1/2, within 0.15 m. It is never
// within d_min at a tick (0.6 m and more), so the path is the goal law's either way. A box the
// size of the circle does the same by the general test.
TEST(Dbug0, TheSweptConstraintCountsAnObstacleCrossingBetweenTwoTicks) {
  game::ObstacleForecast forecast;
  forecast.steps = 2;
  forecast.shapes = {engine::CircleShape{0.075}};
  forecast.poses = {{0.03, -0.6, 0.0}, {0.03, 0.6, 0.0}, {0.03, 1.8, 0.0}};
  const game::Bug0Params params{1, 0.4, 3.0};
  game::RolloutModel model = PaperModel();
  std::vector<engine::Pose2> path, swept;
  EXPECT_EQ(RollEveryWay({0.0, 0.0, 0.0}, params, model, forecast, &path).collisions, 0);
  model.swept = true;
  EXPECT_EQ(RollEveryWay({0.0, 0.0, 0.0}, params, model, forecast, &swept).collisions, 1);
  EXPECT_EQ(swept, path);
  EXPECT_NEAR(path[1].x, 0.06, 1e-15);
  forecast.shapes.front() = engine::MakeBox(0.15, 0.15);
  EXPECT_EQ(RollEveryWay({0.0, 0.0, 0.0}, params, model, forecast).collisions, 1);
  model.swept = false;
  EXPECT_EQ(RollEveryWay({0.0, 0.0, 0.0}, params, model, forecast).collisions, 0);
  // Passing 0.2 m behind the robot's path instead: no contact, swept or not.
  forecast.shapes.front() = engine::CircleShape{0.075};
  for (engine::Pose2& pose : forecast.poses) pose.x = -0.2;
  model.swept = true;
  EXPECT_EQ(RollEveryWay({0.0, 0.0, 0.0}, params, model, forecast).collisions, 0);
}

// The capped goal gain (ours): v = min(d_g / 2, g1) |cos e| in the goal branch; the avoid branch
// is untouched. From (0, 0) facing the goal (4, 0): 2 m/s uncapped, g1 = 0.3 m/s capped; 0.4 m
// from it, d_g / 2 = 0.2 < g1. A rollout steps 0.3 x 0.03 = 0.009 m at first.
TEST(Dbug0, ACappedGoalGainHoldsTheGoalLawToG1) {
  const game::Bug0Params params{1, 0.3, 5.0};
  const game::Perception far{1.0, 0.0};
  EXPECT_EQ(game::Bug0Law({0, 0, 0}, {4, 0}, far, params, 0.2).twist.v, 2.0);
  EXPECT_EQ(game::Bug0Law({0, 0, 0}, {4, 0}, far, params, 0.2, 0.3).twist.v, 0.3);
  EXPECT_DOUBLE_EQ(game::Bug0Law({3.6, 0, 0}, {4, 0}, far, params, 0.2, 0.3).twist.v, 0.2);
  const auto turning = game::Bug0Law({0, 0, 0}, {0, 4}, far, params, 0.2, 0.3).twist;
  EXPECT_NEAR(turning.v, 0.0, 1e-16);  // e = pi / 2
  EXPECT_NEAR(turning.omega, 5.0 * std::numbers::pi / 2.0, 1e-12);
  const game::Perception near{0.1, std::numbers::pi / 2.0};
  EXPECT_EQ(game::Bug0Law({0, 0, 0}, {4, 0}, near, params, 0.2, 0.01).twist,
            game::Bug0Law({0, 0, 0}, {4, 0}, near, params, 0.2).twist);

  game::RolloutModel model = PaperModel();
  model.capGoalGain = true;
  std::vector<engine::Pose2> path;
  RollEveryWay({0.0, 0.0, 0.0}, params, model, StillObstacle({0.0, 3.0}, 10), &path);
  EXPECT_NEAR(path[1].x, 0.009, 1e-15);
  EXPECT_NEAR(path[10].x, 0.09, 1e-14);
}

TEST(Dbug0, BatchRolloutsEqualRolloutAndStopOnceTheirCollisionsPassTheLimit) {
  // The case above: 25 cm ahead at 2 m/s, contact from some step on.
  const game::ObstacleForecast forecast = StillObstacle({0.25, 0.02}, 12);
  const game::RolloutModel model = PaperModel();
  const game::Bug0Params params{-1, 0.4, 3.0};
  std::vector<double> scratch;
  std::vector<engine::Pose2> path;
  const auto whole = game::Rollout({0.0, 0.0, 0.0}, params, model, forecast, scratch, &path);
  int first = 0;  // the first step in contact, worked out from the path
  while (engine::Distance(path[first].Position(), {0.25, 0.02}) >= 0.15) ++first;
  ASSERT_GE(first, 1);
  ASSERT_GE(whole.collisions, 2);

  game::RolloutBatch batch;
  batch.Prepare({0.0, 0.0, 0.0}, model, forecast);
  const auto unlimited = batch.Run(params, whole.collisions);
  EXPECT_FALSE(unlimited.stopped);
  EXPECT_EQ(unlimited.final, whole.final);
  EXPECT_EQ(unlimited.collisions, whole.collisions);
  const auto stopped = batch.Run(params, 0);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_EQ(stopped.collisions, 1);
  EXPECT_EQ(stopped.final, path[first]);  // where the rollout stopped
  EXPECT_TRUE(batch.Run(params, whole.collisions - 1).stopped);

  // Shapes other than circles take the general sensing, to the same bits.
  game::ObstacleForecast box = forecast;
  box.shapes.front() = engine::MakeBox(0.15, 0.15);
  const auto boxed = game::Rollout({0.0, 0.0, 0.0}, params, model, box, scratch);
  batch.Prepare({0.0, 0.0, 0.0}, model, box);
  const auto batched = batch.Run(params, 1000);
  EXPECT_EQ(batched.final, boxed.final);
  EXPECT_EQ(batched.collisions, boxed.collisions);
}

// RolloutBatch's SIMD lanes, in every width this CPU runs, against its one-at-a-time path on
// random problems: obstacles near and far, either distance mode, a sensor range or none, robot
// limits or none, collision limits that stop some candidates, headings beyond 3 pi that take
// the wrap's rare branch, and the swept constraint and capped goal gain on or off. Every outcome
// is the same to the bit.
TEST(Dbug0, SimdLanesGiveEveryRolloutOutcomeOfTheScalarPath) {
  game::Random random(5);
  int stopped = 0, compared = 0;
  for (int problem = 0; problem < 300; ++problem) {
    game::RolloutModel model = RandomModel(random, problem, 3.0);
    model.sensorRange = problem % 3 ? INFINITY : 0.5;
    model.swept = problem % 5 >= 2;  // the extensions (ours) too
    model.capGoalGain = problem % 7 >= 4;
    if (problem % 4 == 1) {  // limits that bind, some of them unset
      model.limits = {random.Uniform(0.2, 1.0), random.Uniform(1.0, 5.0), random.Uniform(0.5, 3.0),
                      problem % 8 == 1 ? INFINITY : random.Uniform(5.0, 40.0),
                      random.Uniform(10.0, 40.0)};
      model.velocity = {random.Uniform(-0.3, 0.6), random.Uniform(-2.0, 2.0)};
    }
    game::ObstacleForecast forecast;
    forecast.steps = 1 + static_cast<int>(random.Below(15));
    const std::size_t count = random.Below(12);
    for (std::size_t k = 0; k < count; ++k) {
      forecast.shapes.emplace_back(std::in_place_type<engine::CircleShape>,
                                   random.Uniform(0.02, 0.3));
    }
    for (int l = 0; l <= forecast.steps; ++l) {
      for (std::size_t k = 0; k < count; ++k) {
        forecast.poses.push_back({random.Uniform(-0.6, 0.6), random.Uniform(-0.6, 0.6), 0.0});
      }
    }
    const engine::Pose2 start{random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1),
                              problem % 10 == 0 ? random.Uniform(-30, 30) : random.Uniform(-3, 3)};
    game::RolloutBatch batch;
    batch.Prepare(start, model, forecast);
    if (!batch.Vectorisable()) GTEST_SKIP() << "this CPU has no SIMD lanes (AVX or AVX-512F)";
    const std::size_t candidates = 1 + random.Below(21);
    std::vector<game::Bug0Params> params;
    std::vector<double> limits;
    for (std::size_t i = 0; i < candidates; ++i) {
      params.push_back(
          {random.Uniform01() < 0.5 ? -1 : +1, random.Uniform(0, 1), random.Uniform(0, 10)});
      limits.push_back(random.Uniform01() < 0.5 ? INFINITY : static_cast<double>(random.Below(4)));
    }
    std::vector<game::RolloutOutcome> scalar(candidates);
    batch.RunMany(params, limits, scalar, 1);
    for (const int width : game::RolloutBatch::LaneWidths()) {
      std::vector<game::RolloutOutcome> lanes(candidates);
      batch.RunMany(params, limits, lanes, width);
      for (std::size_t i = 0; i < candidates; ++i) {
        ASSERT_EQ(lanes[i].stopped, scalar[i].stopped)
            << "width " << width << " problem " << problem << " candidate " << i;
        ASSERT_EQ(lanes[i].collisions, scalar[i].collisions) << "width " << width;
        ASSERT_EQ(lanes[i].final, scalar[i].final)
            << "width " << width << " problem " << problem << " candidate " << i;
        stopped += lanes[i].stopped;
        ++compared;
      }
    }
  }
  EXPECT_GT(stopped, 50);
  EXPECT_GT(compared - stopped, 1000);
}

// Reach by hand: from rest 4 m from the goal, the goal law's gain d_g / 2 = 2 m/s beats g1's
// 1 m/s, so 0.06 m in the first tick; then at most (4 + 0.06) / 2 = 2.03 m/s.
TEST(Dbug0, ReachBoundsTheRobotsTravelStepByStep) {
  game::RolloutModel model = PaperModel();
  const auto reach = game::RolloutBatch::Reach({0.0, 0.0, 0.0}, model, 3, 1.0);
  ASSERT_EQ(reach.size(), 4u);
  EXPECT_EQ(reach[0], 0.0);
  EXPECT_NEAR(reach[1], 0.06, 1e-12);
  EXPECT_NEAR(reach[2], 0.06 + 2.03 * 0.03, 1e-12);
  EXPECT_NEAR(reach[3], reach[2] + (4.0 + reach[2]) / 2.0 * 0.03, 1e-12);
  model.velocity = {5.0, 0.0};  // faster than any command: limits slow it down only so fast
  EXPECT_NEAR(game::RolloutBatch::Reach({0.0, 0.0, 0.0}, model, 1, 1.0)[1], 0.15, 1e-12);
}

// Obstacles beyond reach are left out, and no rollout outcome changes: on random problems with
// obstacles up to 4 m away, every candidate's outcome (lanes and one at a time) is the whole
// Rollout's with every obstacle, or stopped exactly when that one's collisions pass the limit.
TEST(Dbug0, ObstaclesBeyondReachAreLeftOutWithoutChangingAnyOutcome) {
  game::Random random(9);
  int culled = 0, compared = 0;
  for (int problem = 0; problem < 200; ++problem) {
    game::RolloutModel model = RandomModel(random, problem, 2.0);
    model.swept = problem % 4 >= 2;  // a swept step counts where the circle passes between rows
    if (problem % 3 == 1) {
      model.limits = {0.5, 3.0, 1.0, INFINITY, 25.0};
      model.velocity = {random.Uniform(0.0, 0.5), random.Uniform(-1.0, 1.0)};
    }
    game::ObstacleForecast forecast;
    forecast.steps = 10;
    const std::size_t count = 1 + random.Below(30);
    for (std::size_t k = 0; k < count; ++k) {
      forecast.shapes.emplace_back(std::in_place_type<engine::CircleShape>,
                                   random.Uniform(0.02, 0.3));
    }
    std::vector<engine::Vec2> at(count), velocity(count);
    for (std::size_t k = 0; k < count; ++k) {
      at[k] = {random.Uniform(-4, 4), random.Uniform(-4, 4)};
      velocity[k] = {random.Uniform(-3, 3), random.Uniform(-3, 3)};
    }
    for (int l = 0; l <= forecast.steps; ++l) {
      for (std::size_t k = 0; k < count; ++k) {
        forecast.poses.push_back(
            {at[k].x + l * 0.03 * velocity[k].x, at[k].y + l * 0.03 * velocity[k].y, 0.0});
      }
    }
    const engine::Pose2 start{0.0, 0.0, random.Uniform(-3, 3)};
    game::RolloutBatch batch;
    batch.Prepare(start, model, forecast, 1.0);
    culled += batch.Kept().size() < count;
    std::vector<game::Bug0Params> params;
    std::vector<double> limits;
    for (int i = 0; i < 20; ++i) {
      params.push_back(
          {random.Uniform01() < 0.5 ? -1 : +1, random.Uniform(0, 1), random.Uniform(0, 10)});
      limits.push_back(random.Uniform01() < 0.5 ? INFINITY : static_cast<double>(random.Below(4)));
    }
    std::vector<int> widths{1};
    for (const int width : game::RolloutBatch::LaneWidths()) widths.push_back(width);
    for (const int width : widths) {
      std::vector<game::RolloutOutcome> outcomes(params.size());
      batch.RunMany(params, limits, outcomes, width);
      std::vector<double> scratch;
      for (std::size_t i = 0; i < params.size(); ++i) {
        const auto whole = game::Rollout(start, params[i], model, forecast, scratch);
        ASSERT_EQ(outcomes[i].stopped, whole.collisions > limits[i]) << "problem " << problem;
        if (outcomes[i].stopped) continue;
        ASSERT_EQ(outcomes[i].final, whole.final) << "problem " << problem << " candidate " << i;
        ASSERT_EQ(outcomes[i].collisions, whole.collisions) << "problem " << problem;
        ++compared;
      }
    }
  }
  EXPECT_GT(culled, 100);
  EXPECT_GT(compared, 2000);
}

// Calls check(input) with what the brain saw on each tick a seed-2 D-Bug0 run of scenario
// optimised, until a check fails; returns how many there were.
int ForEachOptimisation(const game::Scenario& scenario,
                        const std::function<void(const game::BrainInput&)>& check) {
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, game::MakeBrain("dbug0", scenario.planner, 2)});
  game::Simulation simulation(scenario, std::move(robots));
  const engine::Entity robot = simulation.Robots().front();
  int optimisations = 0;
  while (!simulation.Done() && !::testing::Test::HasFatalFailure()) {
    const game::BrainInput input = simulation.NextBrainInput(robot);
    simulation.Tick();
    if (!simulation.Robot(robot).decision.optimised) continue;
    check(input);
    ++optimisations;
  }
  return optimisations;
}

// Every optimisation of paper runs (with and without limits, both distance modes): the batch
// evaluation, which stops losing trials early, decides every DE selection as the reference
// evaluation of whole rollouts does, and so chooses the same parameters; so does the batch
// evaluation sharing its generations with a spare thread.
TEST(Dbug0, BatchAndReferenceEvaluationDecideEverySelectionOfAPaperRunAlike) {
  engine::SpareThread spare;
  for (const char* file : {"/scenarios/paper.yaml", "/scenarios/paper_limited.yaml"}) {
    for (const char* distance : {"centre", "surface"}) {
      game::Scenario scenario = game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + file);
      ASSERT_FALSE(scenario.planner.Set("planner.obstacle_distance", std::string(distance)));
      const game::Dbug0Settings settings = game::Dbug0SettingsFrom(scenario.planner);
      const game::Bug0Config bug0 = game::Bug0ConfigFrom(scenario.planner);
      std::size_t replaced = 0, kept = 0;
      const int optimisations = ForEachOptimisation(scenario, [&](const game::BrainInput& input) {
        game::Dbug0Problem problem;
        game::BuildProblem(input, settings, bug0.dMin, bug0.obstacleDistance, problem);
        game::Random a(input.tick), b(input.tick), c(input.tick);
        game::DeSelections batchSelections, referenceSelections, sharedSelections;
        const auto batch = game::OptimiseBug0(problem, settings, a, game::Dbug0Evaluation::Vector,
                                              &batchSelections);
        const auto reference = game::OptimiseBug0(
            problem, settings, b, game::Dbug0Evaluation::Reference, &referenceSelections);
        ASSERT_EQ(batchSelections, referenceSelections)
            << file << " " << distance << " tick " << input.tick;
        // A generation's rollouts shared with a second thread decide the same.
        game::OptimiseBug0(problem, settings, c, game::Dbug0Evaluation::Vector, &sharedSelections,
                           &spare);
        ASSERT_EQ(sharedSelections, referenceSelections)
            << file << " " << distance << " tick " << input.tick;
        ASSERT_EQ(batch.best, reference.best);
        ASSERT_EQ(batch.evaluation.objective, reference.evaluation.objective);
        ASSERT_EQ(batch.evaluation.violation, reference.evaluation.violation);
        ASSERT_EQ(batch.population, reference.population);
        for (const auto selection : batchSelections) ++(selection ? replaced : kept);
      });
      EXPECT_GT(optimisations, 10) << file << " " << distance;
      EXPECT_EQ(replaced + kept, static_cast<std::size_t>(optimisations) * 20 * 100);
      EXPECT_GT(replaced, 0u);
      EXPECT_GT(kept, 0u);
    }
  }
}

// The paper's scene with copies of its obstacles 5 m to either side and 1.5 m above and below.
game::Scenario TiledPaperScene() {
  game::Scenario paper =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml");
  std::ostringstream yaml;
  yaml << "name: tiled\ndt: 0.03\nduration: 15.0\n"
          "robot: {start: {x: 0.0, y: 0.0, theta: 0.0}, axle_length: 0.15, wheel_radius: 0.024,"
          " radius: 0.075}\ngoal: {x: 4.0, y: 0.0, tolerance: 0.01}\nobstacles:\n";
  for (const double dx : {0.0, -5.0, 5.0}) {
    for (const double dy : {0.0, -1.5, 1.5}) {
      for (const game::ObstacleSpec& obstacle : paper.obstacles) {
        yaml << "  - {shape: circle, radius: 0.075, motion: {x: \"" << obstacle.motion.X().Text()
             << " + " << dx << "\", y: \"" << obstacle.motion.Y().Text() << " + " << dy << "\"}}\n";
      }
    }
  }
  return game::ParseScenario(yaml.str(), "tiled.yaml");
}

// Among many obstacles, D-Bug0 forecasts only those that a candidate could sense within d_min
// or touch over the horizon, given how fast each script moves (or, extrapolated, each
// observed velocity): every one that Prepare keeps of the whole forecast is in it, and
// every selection of every optimisation is decided as with the whole forecast.
TEST(Dbug0, ForecastsOnlyWhatCanComeNearAndDecidesAsWithEveryObstacle) {
  for (const char* prediction : {"oracle", "constant_velocity"}) {
    game::Scenario scenario = TiledPaperScene();
    ASSERT_EQ(scenario.obstacles.size(), 63u);
    ASSERT_FALSE(scenario.planner.Set("planner.dbug0.prediction", std::string(prediction)));
    const game::Dbug0Settings settings = game::Dbug0SettingsFrom(scenario.planner);
    const game::Bug0Config bug0 = game::Bug0ConfigFrom(scenario.planner);
    std::size_t forecast = 0, whole = 0;
    const int optimisations = ForEachOptimisation(scenario, [&](const game::BrainInput& input) {
      game::Dbug0Problem near;
      game::BuildProblem(input, settings, bug0.dMin, bug0.obstacleDistance, near);
      game::Dbug0Problem every = near;
      game::Forecast(*input.obstacles, input.time, input.dt, settings.prediction,
                     settings.horizonSteps, every.forecast);
      forecast += near.forecast.shapes.size();
      whole += every.forecast.shapes.size();
      game::RolloutBatch nearBatch, everyBatch;
      nearBatch.Prepare(near.pose, near.model, near.forecast, settings.upper[1]);
      everyBatch.Prepare(every.pose, every.model, every.forecast, settings.upper[1]);
      ASSERT_EQ(nearBatch.Kept().size(), everyBatch.Kept().size()) << "tick " << input.tick;
      const std::size_t n = near.forecast.shapes.size(), e = every.forecast.shapes.size();
      for (std::size_t i = 0; i < nearBatch.Kept().size(); ++i) {
        for (int l = 0; l <= settings.horizonSteps; ++l) {
          ASSERT_EQ(near.forecast.poses[l * n + nearBatch.Kept()[i]],
                    every.forecast.poses[l * e + everyBatch.Kept()[i]])
              << prediction << " tick " << input.tick;
        }
      }
      game::Random a(input.tick), b(input.tick);
      game::DeSelections nearSelections, everySelections;
      const auto fromNear =
          game::OptimiseBug0(near, settings, a, game::Dbug0Evaluation::Vector, &nearSelections);
      const auto fromEvery = game::OptimiseBug0(every, settings, b,
                                                game::Dbug0Evaluation::Reference, &everySelections);
      ASSERT_EQ(nearSelections, everySelections) << prediction << " tick " << input.tick;
      ASSERT_EQ(fromNear.best, fromEvery.best);
    });
    EXPECT_GT(optimisations, 10) << prediction;
    // Most of the 63 are left out: only the paper's own tile is within reach.
    EXPECT_LT(forecast * 4, whole) << prediction;
  }
}

TEST(Dbug0, ObjectiveIsDistanceToGoalAtTheHorizonAndViolationCountsCollisions) {
  game::Dbug0Problem problem;
  problem.pose = {1.0, -0.2, 0.3};
  problem.model = PaperModel();
  problem.forecast = StillObstacle({1.2, -0.15}, 10);
  const Eigen::Vector3d p(0.7, 0.9, 2.5);
  std::vector<double> scratch;
  const auto outcome = game::Rollout(problem.pose, game::ParamsFromDesign(p), problem.model,
                                     problem.forecast, scratch);
  const game::Evaluation evaluation = game::EvaluateDesign(problem, p, scratch);
  EXPECT_EQ(evaluation.objective, engine::Distance(outcome.final.Position(), {4.0, 0.0}));
  EXPECT_EQ(evaluation.violation, outcome.collisions);
}

class FakeObstacles final : public game::ObstacleView {
 public:
  std::size_t Count() const override { return 1; }
  const engine::Shape& ShapeOf(std::size_t) const override { return m_shape; }
  engine::Pose2 ScriptedPose(std::size_t, double t) const override {
    return {std::cos(t), std::sin(t), 0.0};
  }
  engine::Pose2 ObservedPose(std::size_t) const override { return {2.0, 3.0, 3.0}; }
  engine::Vec2 ObservedVelocity(std::size_t) const override { return {-1.0, 0.5}; }
  double ObservedTurnRate(std::size_t) const override { return 10.0; }

 private:
  engine::Shape m_shape = engine::CircleShape{0.1};
};

TEST(Dbug0, OraclePredictionReadsTheScriptAndConstantVelocityExtrapolates) {
  const FakeObstacles view;
  game::ObstacleForecast oracle;
  game::Forecast(view, 1.5, 0.03, game::Prediction::Oracle, 10, oracle);
  game::ObstacleForecast extrapolated;
  game::Forecast(view, 1.5, 0.03, game::Prediction::ConstantVelocity, 10, extrapolated);
  ASSERT_EQ(oracle.poses.size(), 11u);
  for (int l = 0; l <= 10; ++l) {
    const double t = 1.5 + l * 0.03;
    EXPECT_EQ(oracle.Row(l)[0].Position(), (engine::Vec2{std::cos(t), std::sin(t)}));
    EXPECT_EQ(extrapolated.Row(l)[0].Position(),
              (engine::Vec2{2.0 - l * 0.03, 3.0 + 0.5 * l * 0.03}));
  }
  // The heading turns at the observed rate and stays wrapped: 3 + 10 * 0.03 passes pi.
  EXPECT_DOUBLE_EQ(extrapolated.Row(1)[0].theta, 3.3 - 2.0 * M_PI);
}

game::BrainInput Near(double distance) {
  static const FakeObstacles view;
  game::BrainInput input;
  input.dt = 0.03;
  input.goal = {4.0, 0.0};
  input.nearest = {distance, 0.1};
  input.robotRadius = 0.075;
  input.obstacles = &view;
  return input;
}

TEST(Dbug0, OptimisesOnlyWhileAnObstacleIsNearerThanDMinAndKeepsTheLastParameters) {
  game::Dbug0Settings settings;
  settings.de.generations = 5;
  const game::Bug0Params initial{+1, 0.5, 5.0};
  game::Dbug0Brain brain(settings, initial, 0.2, engine::DistanceMode::Centre, 1);

  const auto far = brain.Decide(Near(0.5));
  EXPECT_FALSE(far.optimised);
  EXPECT_EQ(game::Bug0ParamsOf(far), initial);
  EXPECT_FALSE(brain.Decide(Near(0.2)).optimised);  // "while d_obs < d_min", strictly

  const auto near = brain.Decide(Near(0.1));
  EXPECT_TRUE(near.optimised);
  EXPECT_EQ(near.values.values[0].AsI64(), 2);  // recorded mode: avoid
  EXPECT_EQ(near.values.values[4].AsI64(), 1);  // recorded: optimised
  const game::Bug0Params chosen = game::Bug0ParamsOf(near);
  EXPECT_NE(chosen, initial);
  for (int j = 0; j < 3; ++j) {
    const double value = j == 0 ? chosen.side : j == 1 ? chosen.g1 : chosen.g2;
    EXPECT_GE(value, settings.lower[j]);
    EXPECT_LE(value, settings.upper[j]);
  }
  const auto after = brain.Decide(Near(0.6));
  EXPECT_FALSE(after.optimised);
  EXPECT_EQ(game::Bug0ParamsOf(after), chosen);
}

// One circle of radius 0.075 coming along the x axis at 2 m/s from `from` at time 0.
class OncomingObstacle final : public game::ObstacleView {
 public:
  explicit OncomingObstacle(double from) : m_from(from) {}
  std::size_t Count() const override { return 1; }
  const engine::Shape& ShapeOf(std::size_t) const override { return m_shape; }
  engine::Pose2 ScriptedPose(std::size_t, double t) const override {
    return {m_from - 2.0 * t, 0.0, 0.0};
  }
  engine::Pose2 ObservedPose(std::size_t) const override { return {m_from, 0.0, 0.0}; }
  engine::Vec2 ObservedVelocity(std::size_t) const override { return {-2.0, 0.0}; }
  double ObservedTurnRate(std::size_t) const override { return 0.0; }

 private:
  double m_from;
  engine::Shape m_shape = engine::CircleShape{0.075};
};

// The predicted-contact trigger (ours), worked out: the robot at rest at the origin, its goal
// (4, 0), drives at the goal law's 2 m/s toward an obstacle coming at 2 m/s from 0.8 m: 0.12 m
// closer each tick, within d_min (0.2 m) after 5 of them, where Bug0 turns to follow its contour
// but the obstacle runs on into it within the horizon of 10. From 3 m it stays 1.8 m away over
// the horizon. The paper's trigger (0.8 m > d_min) optimises neither; the predicted contact
// the first. With the capped goal gain the robot then drives at the g1 DE chose.
TEST(Dbug0, APredictedContactTriggersAnOptimisationBeforeDMin) {
  const auto input = [](const game::ObstacleView& view) {
    game::BrainInput in;
    in.dt = 0.03;
    in.goal = {4.0, 0.0};
    in.robotRadius = 0.075;
    in.obstacles = &view;
    in.nearest = {view.ScriptedPose(0, 0.0).x, 0.0};
    return in;
  };
  const OncomingObstacle near(0.8), far(3.0);
  game::Dbug0Settings settings;
  settings.de.generations = 5;
  const game::Bug0Params initial{+1, 0.5, 5.0};
  const auto brain = [&] {
    return game::Dbug0Brain(settings, initial, 0.2, engine::DistanceMode::Centre, 1);
  };
  EXPECT_FALSE(brain().Decide(input(near)).optimised);
  settings.predictedContactTrigger = true;
  EXPECT_TRUE(brain().Decide(input(near)).optimised);
  EXPECT_FALSE(brain().Decide(input(far)).optimised);
  // What it foresaw: the initial parameters' rollout touches the obstacle.
  game::Dbug0Problem problem;
  game::BuildProblem(input(near), settings, 0.2, engine::DistanceMode::Centre, problem);
  std::vector<double> scratch;
  EXPECT_GT(
      game::Rollout(problem.pose, initial, problem.model, problem.forecast, scratch).collisions, 0);
  const auto uncapped = brain().Decide(input(near));
  EXPECT_EQ(uncapped.twist.v, 2.0);
  settings.capGoalGain = true;
  const auto capped = brain().Decide(input(near));
  ASSERT_TRUE(capped.optimised);
  EXPECT_EQ(capped.twist.v, game::Bug0ParamsOf(capped).g1);
  EXPECT_LT(capped.twist.v, 1.0 + 1e-12);
}

// Every optimising tick of a paper run, with and without robot limits: the robot's next pose
// is exactly the first step of a rollout of the chosen parameters from its previous state (one
// Bug0, one ApplyLimits, one kinematics).
TEST(Dbug0, TheLiveRobotMovesExactlyAsTheFirstStepOfItsChosenRollout) {
  for (const char* file : {"/scenarios/paper.yaml", "/scenarios/paper_limited.yaml"}) {
    const game::Scenario scenario = game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + file);
    std::vector<game::RobotSetup> robots;
    robots.push_back(
        {scenario.robot, scenario.goal, game::MakeBrain("dbug0", scenario.planner, 4)});
    game::Simulation simulation(scenario, std::move(robots));
    const engine::Entity robot = simulation.Robots().front();
    int checked = 0;
    while (!simulation.Done()) {
      const game::BrainInput input = simulation.NextBrainInput(robot);
      game::Dbug0Problem problem;
      const game::Bug0Config bug0 = game::Bug0ConfigFrom(scenario.planner);
      game::BuildProblem(input, game::Dbug0SettingsFrom(scenario.planner), bug0.dMin,
                         bug0.obstacleDistance, problem);
      simulation.Tick();
      const game::RobotState& state = simulation.Robot(robot);
      if (!state.decision.optimised) continue;
      std::vector<double> scratch;
      std::vector<engine::Pose2> path;
      game::Rollout(input.pose, game::Bug0ParamsOf(state.decision), problem.model, problem.forecast,
                    scratch, &path);
      ASSERT_EQ(path[1], state.pose) << file << " tick " << simulation.TickCount();
      ++checked;
    }
    EXPECT_GT(checked, 10) << file;
  }
}

// dbug0-safe is D-Bug0 with the extensions tools/dbug0_selection.sh chose, read from a block of
// its own: on the paper's scene, the same run as dbug0 given them by its settings.
TEST(Dbug0, TheSafeVariantIsDbug0WithTheChosenExtensions) {
  game::Scenario scenario = game::LoadScenario(kPaper);
  const game::Dbug0Settings safe = game::Dbug0SafeSettingsFrom(scenario.planner);
  EXPECT_TRUE(safe.swept);
  EXPECT_EQ(safe.safetyMargin, 0.0);
  EXPECT_TRUE(safe.predictedContactTrigger);
  EXPECT_TRUE(safe.capGoalGain);
  EXPECT_EQ(safe.de.populationSize, 20);  // the rest as the paper has it
  EXPECT_EQ(safe.horizonSteps, 10);
  const auto variant = game::RunScenario(scenario, "dbug0-safe", 3).metrics;
  for (const auto& [key, value] : std::vector<std::pair<std::string, game::SettingValue>>{
           {"planner.dbug0.constraint", std::string("swept")},
           {"planner.dbug0.trigger", std::string("predicted_contact")},
           {"planner.dbug0.goal_gain", std::string("capped")}}) {
    ASSERT_FALSE(scenario.planner.Set(key, value)) << key;
  }
  const auto set = game::RunScenario(scenario, "dbug0", 3).metrics;
  EXPECT_EQ(variant.pathLength, set.pathLength);
  EXPECT_EQ(variant.arrivalTime, set.arrivalTime);
  EXPECT_EQ(variant.optimisations, set.optimisations);
  EXPECT_EQ(variant.minClearanceSwept, set.minClearanceSwept);
  EXPECT_TRUE(variant.reached);
  EXPECT_TRUE(variant.CollisionFree());  // not even between ticks
}

// Also with the planner on two threads (game/core/planning_threads.h): the same run to the bit.
TEST(Dbug0, PaperRunsAreReproduciblePerSeedAndDifferBetweenSeeds) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  const auto first = game::RunScenario(scenario, "dbug0", 3).metrics;
  game::SetPlanningThreads(2);
  const auto again = game::RunScenario(scenario, "dbug0", 3).metrics;
  game::SetPlanningThreads(1);
  const auto other = game::RunScenario(scenario, "dbug0", 4).metrics;
  EXPECT_EQ(first.pathLength, again.pathLength);
  EXPECT_EQ(first.minClearance, again.minClearance);
  EXPECT_EQ(first.arrivalTime, again.arrivalTime);
  EXPECT_EQ(first.optimisations, again.optimisations);
  EXPECT_NE(first.pathLength, other.pathLength);
  EXPECT_TRUE(first.reached);
  EXPECT_EQ(first.collisionTicks, 0u);
  EXPECT_GT(first.optimisations, 0u);
}

}  // namespace
