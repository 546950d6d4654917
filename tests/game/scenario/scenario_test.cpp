// Scenario files: the paper's scenario is Table I exactly, and every bad-input fixture gives
// its expected one-line message.
#include "game/scenario/scenario.h"

#include <gtest/gtest.h>
#include <muParser.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "engine/input_error.h"
#include "game/planners/bug0.h"
#include "game/planners/dbug0.h"
#include "game/planners/planner.h"

namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

TEST(Scenario, PaperObstaclesFollowTableI) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  ASSERT_EQ(scenario.obstacles.size(), 7u);
  // method §4, Table I
  const std::function<engine::Vec2(double)> tableI[7] = {
      [](double t) {
        return engine::Vec2{1.0, 0.1 * std::sin(t / 2)};
      },
      [](double t) {
        return engine::Vec2{2.0 + 0.2 * std::cos(t / 2), -0.2 + 0.2 * std::sin(t / 2)};
      },
      [](double t) {
        return engine::Vec2{3.0, 0.1 * std::cos(t / 2)};
      },
      [](double t) {
        return engine::Vec2{1.0 + 0.5 * std::cos(t / 2), 0.25};
      },
      [](double t) {
        return engine::Vec2{3.0 + 0.5 * std::sin(t / 2), -0.25};
      },
      [](double t) {
        return engine::Vec2{2.0 + 2.0 * std::sin(2 * t), 0.5};
      },
      [](double t) {
        return engine::Vec2{2.0 + 2.0 * std::cos(2 * t), -0.5};
      },
  };
  for (double t : {0.0, 0.03, 1.5, 3.0, 6.27, 10.0, 15.0}) {
    for (int k = 0; k < 7; ++k) {
      const engine::Vec2 expected = tableI[k](t);
      const engine::Vec2 actual = scenario.obstacles[k].motion.At(t);
      EXPECT_NEAR(actual.x, expected.x, 1e-15) << "obstacle " << k + 1 << " at t = " << t;
      EXPECT_NEAR(actual.y, expected.y, 1e-15) << "obstacle " << k + 1 << " at t = " << t;
    }
  }
}

TEST(Scenario, PaperSettingsAreTheSpecs) {
  const game::Scenario s = game::LoadScenario(kPaper);
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.dt, 0.03);
  EXPECT_EQ(s.duration, 15.0);
  EXPECT_EQ(s.TickLimit(), 500u);
  EXPECT_EQ(s.robot.start, (engine::Pose2{0.0, 0.0, 0.0}));
  EXPECT_EQ(s.robot.drive.axleLength, 0.15);
  EXPECT_EQ(s.robot.drive.wheelRadius, 0.024);
  EXPECT_EQ(s.robot.radius, 0.075);
  EXPECT_EQ(s.goal.position, (engine::Vec2{4.0, 0.0}));
  EXPECT_EQ(s.goal.tolerance, 0.01);
  const game::Bug0Config bug0 = game::Bug0ConfigFrom(s.planner);  // method §2
  EXPECT_EQ(bug0.dMin, 0.2);
  EXPECT_EQ(bug0.obstacleDistance, engine::DistanceMode::Centre);
  EXPECT_EQ(bug0.gains.g1, 0.5);
  EXPECT_EQ(bug0.gains.g2, 5.0);
  for (const auto& obstacle : s.obstacles) {
    EXPECT_EQ(std::get<engine::CircleShape>(obstacle.shape).radius, 0.075);
  }
  const game::Dbug0Settings d = game::Dbug0SettingsFrom(s.planner);  // method §3
  EXPECT_EQ(d.de.populationSize, 20);
  EXPECT_EQ(d.de.generations, 100);
  EXPECT_EQ(d.de.F, 0.5);
  EXPECT_EQ(d.de.CR, 0.5);
  EXPECT_EQ(d.horizonSteps, 10);
  EXPECT_EQ(d.lower, Eigen::Vector3d(-1.0, 0.0, 0.0));
  EXPECT_EQ(d.upper, Eigen::Vector3d(1.0, 1.0, 10.0));
  EXPECT_EQ(d.de.repair, game::BoundRepair::Resample);
  EXPECT_EQ(d.prediction, game::Prediction::Oracle);
  EXPECT_EQ(game::DefaultSeed("dbug0", s.planner), 1u);
}

TEST(Scenario, Dbug0SettingsAreReadFromTheFile) {
  const game::Scenario s = game::ParseScenario(
      "name: d\nduration: 1\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 1, y: 0}\nobstacles: []\n"
      "planner:\n  dbug0: {population: 8, generations: 0, F: 0.9, CR: 1, horizon: 3, seed: 99,\n"
      "    repair: clip, prediction: constant_velocity, bounds: {g1: [0.1, 0.2]}}\n",
      "d.yaml");
  const game::Dbug0Settings d = game::Dbug0SettingsFrom(s.planner);
  EXPECT_EQ(d.de.populationSize, 8);
  EXPECT_EQ(d.de.generations, 0);
  EXPECT_EQ(d.de.F, 0.9);
  EXPECT_EQ(d.de.CR, 1.0);
  EXPECT_EQ(d.horizonSteps, 3);
  EXPECT_EQ(game::DefaultSeed("dbug0", s.planner), 99u);
  EXPECT_EQ(d.de.repair, game::BoundRepair::Clip);
  EXPECT_EQ(d.prediction, game::Prediction::ConstantVelocity);
  EXPECT_EQ(d.lower, Eigen::Vector3d(-1.0, 0.1, 0.0));
  EXPECT_EQ(d.upper, Eigen::Vector3d(1.0, 0.2, 10.0));
}

TEST(Scenario, OmittedSettingsTakeTheSpecDefaults) {
  const game::Scenario s = game::ParseScenario(
      "name: minimal\nduration: 2\nrobot: {start: {x: 0, y: 0}}\ngoal: {x: 1, y: 0}\n"
      "obstacles: []\n",
      "minimal.yaml");
  EXPECT_EQ(s.dt, 0.03);
  EXPECT_EQ(s.robot.drive.axleLength, 0.15);
  EXPECT_EQ(s.robot.drive.wheelRadius, 0.024);
  EXPECT_EQ(s.robot.radius, 0.075);
  EXPECT_TRUE(std::isinf(s.robot.sensorRange));
  EXPECT_EQ(s.goal.tolerance, 0.01);
  EXPECT_EQ(s.planner, game::PlannerSettings());
  EXPECT_EQ(s.planner.Real("planner.d_min"), 0.2);
  EXPECT_EQ(s.planner.Real("planner.bug0.g1"), 0.5);
  EXPECT_EQ(s.planner.Real("planner.bug0.g2"), 5.0);
  EXPECT_TRUE(s.obstacles.empty());
}

TEST(Scenario, ExpressionsMayUsePiAndUsualFunctions) {
  const game::Scenario s = game::ParseScenario(
      "name: e\nduration: 1\nrobot: {start: {x: 0, y: 0, theta: 7}}\ngoal: {x: 1, y: 0}\n"
      "obstacles:\n  - {shape: circle, radius: 0.1, motion: {x: 2*pi + abs(-t), y: 1.5}}\n",
      "e.yaml");
  EXPECT_DOUBLE_EQ(s.obstacles[0].motion.At(0.5).x, 2 * std::numbers::pi + 0.5);
  EXPECT_EQ(s.obstacles[0].motion.At(0.5).y, 1.5);
  EXPECT_NEAR(s.robot.start.theta, 7 - 2 * std::numbers::pi, 1e-12);  // wrapped on load
}

// An expression that does not read t is evaluated once, and so are its copies; one that does
// is evaluated at each t, its copies apart.
TEST(Scenario, ExpressionsOfNoTimeAreTheirValueAndTheOthersFollowT) {
  const game::Expression constant("2 * 1.5 + sin(pi / 2)");
  const game::Expression copy = constant;
  for (const double t : {0.0, 1.0, -3.5}) {
    EXPECT_EQ(constant.Evaluate(t), 4.0);
    EXPECT_EQ(copy.Evaluate(t), 4.0);
  }
  const game::Expression timed("0 * t + 2");
  game::Expression timedCopy("1");
  timedCopy = timed;
  EXPECT_EQ(timedCopy.Text(), "0 * t + 2");
  EXPECT_EQ(timedCopy.Evaluate(5.0), 2.0);
  const game::Expression linear("0.5 * t");
  const game::Expression linearCopy = linear;
  EXPECT_EQ(linear.Evaluate(3.0), 1.5);
  EXPECT_EQ(linearCopy.Evaluate(-1.0), -0.5);
  EXPECT_EQ(linear.Evaluate(3.0), 1.5);  // the copy's t is its own
}

// Expressions are evaluated from muparser's bytecode by our own loop: to the bit what muparser's
// evaluation gives, for every expression of the scenarios and one of each kind of operation
// (and one too deep for the loop, which muparser evaluates), at ticks and between them.
TEST(Scenario, ExpressionsEvaluateAsMuparserDoesToTheBit) {
  std::vector<std::string> texts = {
      "t",
      "3*t + 1",
      "t^2",
      "t^3 - t",
      "t^4",
      "t^0.5",
      "2^t",
      "-t",
      "-(t - 1)*2",
      "t/3",
      "t < 1 ? 5 : 2*t",
      "t <= 1",
      "t >= 2",
      "t != 3",
      "t == 0",
      "t > 1 && t < 3",
      "t < 1 || t > 4",
      "t < 1 ? 0 : t < 2 ? sin(t) : t < 3 ? cos(t) : -1",
      "sqrt(abs(t)) + exp(-t) + ln(1 + abs(t)) + log10(2 + t^2) + log2(3 + abs(t))",
      "tan(t / 7) + asin(sin(t)) + acos(cos(t)) + atan(t) + sinh(t / 5) + cosh(t / 5)",
      "tanh(t) + asinh(t) + acosh(1 + t^2) + atanh(t / 30) + sign(t - 1) + rint(t)",
      "min(t, 2, 3*t) + max(1, t) + sum(t, 1, 2) + avg(t, 4)",
      "pi * t + _e",
      "0.1*sin(t/2) + 1.5",
      "2.0 + 2.0*sin(2*t) + -35",
      "1 + 2 * (3 - t) / (4 + t*t)",
      "t < 2 ? sum(t, 1, 2) : min(t, 3)",
      "sum(t < 1 ? 1 : 2, t, 3)"};
  std::string deep = "t";
  for (int i = 0; i < 40; ++i) deep = "(1 + t * " + deep + ")";
  texts.push_back(deep);
  for (const auto& entry : fs::directory_iterator(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    for (const game::ObstacleSpec& obstacle : game::LoadScenario(entry.path().string()).obstacles) {
      if (!obstacle.motion.Scripted()) continue;
      texts.push_back(obstacle.motion.X().Text());
      texts.push_back(obstacle.motion.Y().Text());
      if (obstacle.motion.Theta()) texts.push_back(obstacle.motion.Theta()->Text());
    }
  }
  ASSERT_GT(texts.size(), 40u);
  for (const std::string& text : texts) {
    const game::Expression expression(text);
    const game::Expression copy = expression;
    double t = 0.0;
    mu::Parser parser;
    parser.DefineVar("t", &t);
    parser.DefineConst("pi", std::numbers::pi);
    parser.SetExpr(text);
    for (int i = -200; i <= 700; ++i) {
      for (const double at : {i * 0.03, i * 0.03 + 0.0123}) {
        t = at;
        const double expected = parser.Eval();
        ASSERT_EQ(std::bit_cast<std::uint64_t>(expression.Evaluate(at)),
                  std::bit_cast<std::uint64_t>(expected))
            << text << " at t = " << at;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(copy.Evaluate(at)),
                  std::bit_cast<std::uint64_t>(expected));
      }
    }
  }
}

// The bound on how far a script moves comes from its samples on load: x = 0.5 t moves 0.015 m a
// tick, 0.15 m in 0.3 s; a script at another dt, or past the duration, has none; a waypoint
// path moves at its speed, a fixed pose not at all.
TEST(Scenario, ScriptsAreBoundedByHowFastTheirSamplesMove) {
  const game::Scenario s = game::ParseScenario(
      "name: b\ndt: 0.03\nduration: 6\nrobot: {start: {x: 0, y: 0, theta: 0}}\n"
      "goal: {x: 1, y: 0}\nobstacles:\n"
      "  - {shape: circle, radius: 0.1, motion: {x: 0.5*t, y: 1}}\n"
      "  - {shape: circle, radius: 0.1, motion: {x: 2*sin(2*t), y: 0.3*t}}\n"
      "  - {shape: circle, radius: 0.1, motion: {waypoints: [[0, 0], [3, 0]], speed: 2}}\n"
      "  - {shape: circle, radius: 0.1, pose: {x: 1, y: 1}}\n",
      "b.yaml");
  const game::Trajectory& linear = s.obstacles[0].motion;
  const double travel = linear.TravelBound(1.2, 1.5, 0.03);
  EXPECT_GE(travel, 0.15);
  EXPECT_LE(travel, 0.15 * (1 + 2e-6) + 2e-9);
  EXPECT_EQ(linear.TravelBound(1.2, 1.5, 0.01), INFINITY);
  EXPECT_EQ(linear.TravelBound(5.8, 6.1, 0.03), INFINITY);
  EXPECT_LE(s.obstacles[2].motion.TravelBound(1.0, 1.3, 0.03), 0.6 * (1 + 2e-6) + 2e-9);
  EXPECT_GE(s.obstacles[2].motion.TravelBound(1.0, 1.3, 0.03), 0.6);
  EXPECT_EQ(s.obstacles[3].motion.TravelBound(1.0, 1.3, 0.03), 0.0);
  // At every tick and every horizon up to 10 ticks, where the scripts are is within the bound.
  for (const game::ObstacleSpec& obstacle : {s.obstacles[0], s.obstacles[1]}) {
    for (int tick = 0; tick + 10 <= 200; ++tick) {
      const double t = tick * 0.03;
      for (int l = 1; l <= 10; ++l) {
        const double bound = obstacle.motion.TravelBound(t, t + l * 0.03, 0.03);
        EXPECT_LE(engine::Distance(obstacle.motion.At(t), obstacle.motion.At(t + l * 0.03)), bound)
            << "tick " << tick << " l " << l;
      }
    }
  }
  // 2 sin(2t) and 0.3 t: at most sqrt(4^2 + 0.3^2) m/s, and about that where it is fastest.
  const double fastest = std::hypot(4.0, 0.3);
  EXPECT_LE(s.obstacles[1].motion.TravelBound(0.0, 0.03, 0.03), fastest * 0.03 * (1 + 2e-6));
  EXPECT_GE(s.obstacles[1].motion.TravelBound(0.0, 0.03, 0.03), 0.999 * fastest * 0.03);
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A goal is refused only where no centre within its tolerance is clear of a fixed shape, by the
// rule distance + tolerance < robot radius, worked out for a 1 m box spanning x in [3.5, 4.5]
// and a robot of radius 0.1: inside by 0.05 with tolerance 0.2 a centre at x = 4.6 is 0.15 from
// the goal and 0.1 clear (accepted); inside by 0.5 with tolerance 0.5 the best is 0.0 clear
// (refused); 0.05 outside with tolerance 0.01 at most 0.06 clear (refused), with 0.06 exactly
// 0.11 (accepted). A moving obstacle over the goal is not refused: it may leave.
TEST(Scenario, AGoalNoClearPositionWithinToleranceOfIsRefused) {
  const auto load = [](double x, double tolerance, const char* motion) {
    return game::ParseScenario(
        "name: g\nduration: 5\nrobot: {start: {x: 0, y: 0}, radius: 0.1}\ngoal: {x: " +
            std::to_string(x) + ", y: 0, tolerance: " + std::to_string(tolerance) +
            "}\nobstacles:\n  - {shape: box, width: 1.0, height: 1.0, " + motion + "}\n",
        "g.yaml");
  };
  const char* fixed = "pose: {x: 4.0, y: 0.0}";
  EXPECT_NO_THROW(load(4.45, 0.2, fixed));
  EXPECT_THROW(load(4.0, 0.5, fixed), engine::InputError);
  EXPECT_THROW(load(4.55, 0.01, fixed), engine::InputError);
  EXPECT_NO_THROW(load(4.55, 0.06, fixed));
  EXPECT_NO_THROW(load(4.0, 0.01, "motion: {x: \"4.0 + t\", y: \"0\"}"));
}

// Each folder under fixtures/scenarios holds scenario.yaml and expected.txt, the one line the
// loader must give for it (files named relative to the folder).
TEST(Scenario, EveryBadInputFixtureGivesItsMessage) {
  const fs::path root = fs::path(DBUGSIM_FIXTURES_DIR) / "scenarios";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    const fs::path scenario = entry.path() / "scenario.yaml";
    std::string expected = ReadFile(entry.path() / "expected.txt");
    while (!expected.empty() && expected.back() == '\n') expected.pop_back();
    ASSERT_FALSE(expected.empty()) << entry.path();
    // Loaded from where it is (a map file next to it is found), its folder then left out of
    // the message.
    try {
      game::ParseScenario(ReadFile(scenario), scenario.string());
      ADD_FAILURE() << entry.path() << " loaded without error";
    } catch (const engine::InputError& error) {
      std::string message = error.what();
      const std::string folder = entry.path().string() + "/";
      for (std::size_t at; (at = message.find(folder)) != std::string::npos;) {
        message.erase(at, folder.size());
      }
      EXPECT_EQ(message, expected) << entry.path();
    }
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(Scenario, AMissingFileIsNamedInTheMessage) {
  try {
    game::LoadScenario("no/such/scenario.yaml");
    ADD_FAILURE() << "loaded a file that does not exist";
  } catch (const engine::InputError& error) {
    EXPECT_STREQ(error.what(), "no/such/scenario.yaml: does not exist");
  }
}

// YAML has no NUL; yaml-cpp would name what follows one ("unknown escape character"), not it.
TEST(Scenario, ANulByteIsNamedWhereItIs) {
  const std::string text = std::string("name: x\ndt: 0.03\nduration: 1\nrob") + '\0' + "ot: {}\n";
  try {
    game::ParseScenario(text, "nul.yaml");
    ADD_FAILURE() << "loaded a file with a NUL byte";
  } catch (const engine::InputError& error) {
    EXPECT_STREQ(error.what(), "nul.yaml:4:4: a NUL byte: this is not a text file");
  }
}

}  // namespace
