// Robot limits (robot.limits): ApplyLimits on cases worked out by hand, and no planner's robot
// ever applying more than its limits, tick by tick.
#include <gtest/gtest.h>

#include <cmath>

#include "game/planners/planner.h"
#include "game/robot/kinematics.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

const game::DriveGeometry kPaperDrive;  // r = 0.024 m, L = 0.15 m (method §1)

TEST(Limits, WithoutLimitsTheCommandIsAppliedExactly) {
  const game::Twist commanded{123.456, -7.89};
  EXPECT_EQ(game::ApplyLimits(commanded, {0.3, 0.1}, {}, kPaperDrive, 0.03), commanded);
}

TEST(Limits, WheelSpeedsAreScaledTogetherKeepingTheCurvature) {
  game::RobotLimits limits;
  limits.wheelSpeedMax = 25.0;
  // (1 m/s, 2 rad/s): wheels (1 -+ 2 * 0.075) / 0.024 = 35.4167 and 47.9167 rad/s; the faster
  // one to 25 scales both by 25 / 47.9167 = 0.521739.
  const game::Twist applied = game::ApplyLimits({1.0, 2.0}, {}, limits, kPaperDrive, 0.03);
  EXPECT_NEAR(applied.v, 1.0 * 25.0 / 47.916666666666664, 1e-12);
  EXPECT_NEAR(applied.omega, 2.0 * 25.0 / 47.916666666666664, 1e-12);
  EXPECT_NEAR(applied.v / applied.omega, 0.5, 1e-12);  // the same turning radius
}

TEST(Limits, SpeedsAndAccelerationsAreClamped) {
  game::RobotLimits limits;
  limits.vMax = 0.5;
  limits.omegaMax = 3.0;
  EXPECT_EQ(game::ApplyLimits({2.0, -4.0}, {}, limits, kPaperDrive, 0.03),
            (game::Twist{0.5, -3.0}));
  limits.accelMax = 1.0;
  limits.alphaMax = 10.0;
  // From rest, one tick of 0.03 s: at most 0.03 m/s and 0.3 rad/s.
  const game::Twist first = game::ApplyLimits({2.0, -4.0}, {}, limits, kPaperDrive, 0.03);
  EXPECT_NEAR(first.v, 0.03, 1e-15);
  EXPECT_NEAR(first.omega, -0.3, 1e-15);
}

// From (0.3 m/s, 0) with wheels at 12.5 rad/s, commanded to turn at 10 rad/s: the wheel limit
// makes it (0, 8); accel_max 1 keeps v at 0.27; then the right wheel would need
// (0.27 + 8 * 0.075) / 0.024 = 36.25 rad/s, so the twist backs off toward (0.3, 0) to the
// fraction (25 - 12.5) / (36.25 - 12.5) = 0.526316 of the way.
TEST(Limits, AnAcceleratedTwistThatNeedsAFasterWheelBacksOffTowardThePreviousOne) {
  game::RobotLimits limits;
  limits.wheelSpeedMax = 25.0;
  limits.accelMax = 1.0;
  const game::Twist applied = game::ApplyLimits({0.0, 10.0}, {0.3, 0.0}, limits, kPaperDrive, 0.03);
  const double fraction = 12.5 / 23.75;
  EXPECT_NEAR(applied.v, 0.3 - 0.03 * fraction, 1e-12);
  EXPECT_NEAR(applied.omega, 8.0 * fraction, 1e-12);
  const game::WheelSpeeds wheels = game::WheelsFromTwist(applied, kPaperDrive);
  EXPECT_NEAR(wheels.right, 25.0, 1e-9);
  EXPECT_TRUE(game::WithinLimits(applied, {0.3, 0.0}, limits, kPaperDrive, 0.03));
}

// Every registered planner on the paper's scene with limits: each tick's applied twist is
// within them, whatever was commanded.
TEST(Limits, NoPlannersRobotEverAppliesMoreThanItsLimits) {
  game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper_limited.yaml");
  ASSERT_TRUE(scenario.robot.limits.Any());
  // A cheaper MPPI: the limits are what is checked here.
  ASSERT_FALSE(scenario.planner.Set("planner.mppi.samples", std::int64_t{100}));
  for (const std::string& planner : game::PlannerNames()) {
    game::Twist previous;
    int checked = 0;
    bool exceededCommand = false;
    game::RunScenario(
        scenario, planner, 1, [&](game::Simulation& simulation, engine::Entity robot) {
          const game::RobotState& state = simulation.Robot(robot);
          if (simulation.TickCount() == 0) return;
          EXPECT_TRUE(game::WithinLimits(state.applied, previous, scenario.robot.limits,
                                         scenario.robot.drive, scenario.dt))
              << planner << " at tick " << simulation.TickCount() << ": " << state.applied.v << ", "
              << state.applied.omega;
          exceededCommand = exceededCommand || !(state.applied == state.decision.twist);
          previous = state.applied;
          ++checked;
        });
    EXPECT_GT(checked, 50) << planner;
    if (planner.starts_with("bug0")) {
      EXPECT_TRUE(exceededCommand) << planner;  // it asks for more than the robot can
    }
  }
}

}  // namespace
