// Scene generators: the same seed gives the same scene, every scene loads with its robot's
// start free, paper_perturbed without perturbation is the paper's scene, and random_field's
// start reaches its goal past the standing obstacles.
#include "game/generators/generator.h"

#include <gtest/gtest.h>

#include <deque>
#include <string>

#include "engine/geometry.h"
#include "game/core/numpy_random.h"
#include "game/scenario/scenario.h"
#include "game/scenario/scenario_writer.h"

namespace {

std::string Scene(const std::string& family, std::uint64_t seed, int index,
                  const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  const game::GeneratorDescriptor& generator = game::GeneratorOf(family);
  game::ParameterValues parameters(generator.parameters);
  for (const auto& [key, value] : sets) EXPECT_FALSE(parameters.Set(key, value)) << key;
  game::Random random(game::SceneSeed(seed, index));
  return game::ScenarioToYaml(generator.make(parameters, random, index),
                              game::PlannerSection::Changed);
}

TEST(Generators, TheSameSeedGivesTheSameSceneAndAnotherSeedAnother) {
  ASSERT_EQ(game::GeneratorNames(),
            (std::vector<std::string>{"circle_crossing", "corridor", "crowdnav", "crowdnav_plus",
                                      "paper_perturbed", "pedestrians", "random_field",
                                      "square_crossing"}));
  for (const std::string& family : game::GeneratorNames()) {
    EXPECT_EQ(Scene(family, 7, 3), Scene(family, 7, 3)) << family;
    // crowdnav's cases come from CrowdNav's own seeds, whatever the batch's.
    if (game::GeneratorOf(family).seeded) EXPECT_NE(Scene(family, 7, 3), Scene(family, 8, 3));
    EXPECT_EQ(game::GeneratorOf(family).seeded, !family.starts_with("crowdnav"));
    EXPECT_NE(Scene(family, 7, 3), Scene(family, 7, 4)) << family;
  }
  // A scene's seed depends on the batch's seed and its index only.
  EXPECT_EQ(game::SceneSeed(1, 0), game::SceneSeed(1, 0));
  EXPECT_NE(game::SceneSeed(1, 1), game::SceneSeed(2, 0));
}

TEST(Generators, EverySceneLoadsWithItsRobotStartingClear) {
  for (const std::string& family : game::GeneratorNames()) {
    for (int i = 0; i < 25; ++i) {
      const game::Scenario scenario =
          game::ParseScenario(Scene(family, 1, i), family + std::to_string(i) + ".yaml");
      for (const auto& obstacle : scenario.obstacles) {
        if (!obstacle.motion.PresentAt(0.0)) continue;  // a recorded person who comes later
        EXPECT_GE(engine::ShapeDistance(scenario.robot.start.Position(), scenario.robot.radius,
                                        obstacle.shape, obstacle.motion.PoseAt(0.0),
                                        engine::DistanceMode::Surface),
                  0.0)
            << family << " scene " << i;
      }
    }
  }
}

// CrowdNav's circle crossing (crowd_sim.py): starts on the circle of 4 m jittered by up to half
// the preferred speed on each axis, goals straight across, starts and goals kept 2 radii plus
// the discomfort distance apart; the invisible robot from (0, -4) to (0, 4); 25 s of 0.25 s.
TEST(Generators, CircleCrossingIsCrowdNavs) {
  for (int i = 0; i < 25; ++i) {
    const game::Scenario scene = game::ParseScenario(Scene("circle_crossing", 3, i), "c.yaml");
    EXPECT_EQ(scene.dt, 0.25);
    EXPECT_EQ(scene.TickLimit(), 100u);
    EXPECT_EQ(scene.episode.onCollision, game::EpisodeSpec::OnCollision::End);
    EXPECT_EQ(scene.robot.start.Position(), (engine::Vec2{0.0, -4.0}));
    EXPECT_EQ(scene.goal.position, (engine::Vec2{0.0, 4.0}));
    EXPECT_EQ(scene.robot.radius, 0.3);
    ASSERT_EQ(scene.obstacles.size(), 5u);
    std::vector<engine::Vec2> taken{{0.0, -4.0}, {0.0, 4.0}};
    for (const game::ObstacleSpec& obstacle : scene.obstacles) {
      ASSERT_TRUE(obstacle.agent);
      const game::AgentSpec& human = *obstacle.agent;
      EXPECT_EQ(human.behaviour, "orca");
      EXPECT_FALSE(human.seesRobot);
      EXPECT_EQ(human.radius, 0.3);
      EXPECT_EQ(human.preferredSpeed, 1.0);
      ASSERT_EQ(human.goals.size(), 1u);
      EXPECT_EQ(human.goals[0], -1.0 * human.start);
      // Off the circle by at most the jitter: |x - 4 cos a| <= 0.5 and |y - 4 sin a| <= 0.5
      // for some a puts the start within 4 +- 0.5 sqrt(2) of the centre.
      const double r = engine::Length(human.start);
      EXPECT_LE(std::abs(r - 4.0), 0.5 * std::sqrt(2.0) + 1e-12);
      for (const engine::Vec2 other : taken) {
        EXPECT_GE(engine::Distance(human.start, other), 0.3 + 0.3 + 0.2) << "scene " << i;
      }
      taken.push_back(human.start);
      taken.push_back(human.goals[0]);
    }
  }
}

// Square crossing: each human starts in one half of the 10 m square (x of one sign) and walks
// to a goal in the other.
TEST(Generators, SquareCrossingCrossesTheSquare) {
  for (int i = 0; i < 25; ++i) {
    const game::Scenario scene =
        game::ParseScenario(Scene("square_crossing", 3, i, {{"humans", "8"}}), "s.yaml");
    ASSERT_EQ(scene.obstacles.size(), 8u);
    for (const game::ObstacleSpec& obstacle : scene.obstacles) {
      const game::AgentSpec& human = *obstacle.agent;
      EXPECT_LE(human.start.x * human.goals[0].x, 0.0);
      for (const engine::Vec2 p : {human.start, human.goals[0]}) {
        EXPECT_LE(std::abs(p.x), 5.0);
        EXPECT_LE(std::abs(p.y), 5.0);
      }
    }
  }
}

TEST(Generators, PaperPerturbedByNothingIsThePapersScene) {
  const game::Scenario paper =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml");
  const game::Scenario same =
      game::ParseScenario(Scene("paper_perturbed", 5, 0, {{"fraction", "0"}}), "same.yaml");
  const game::Scenario moved = game::ParseScenario(Scene("paper_perturbed", 5, 0), "moved.yaml");
  ASSERT_EQ(same.obstacles.size(), paper.obstacles.size());
  bool differs = false;
  for (std::size_t k = 0; k < paper.obstacles.size(); ++k) {
    for (int tick = 0; tick <= 500; ++tick) {
      const double t = tick * paper.dt;
      ASSERT_EQ(same.obstacles[k].motion.At(t), paper.obstacles[k].motion.At(t))
          << "obstacle " << k + 1 << " at " << t;
      differs = differs || !(moved.obstacles[k].motion.At(t) == paper.obstacles[k].motion.At(t));
    }
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(same.goal.position, paper.goal.position);
  EXPECT_EQ(same.duration, paper.duration);
}

// On a 5 cm grid: cells where the robot stands 5 cm clear of every standing obstacle, and
// whether the start's reaches the goal's (4-connected), inside the field.
bool Connected(const game::Scenario& scenario, double width, double height) {
  const double cell = 0.05;
  const int columns = static_cast<int>(std::ceil(width / cell));
  const int rows = static_cast<int>(std::ceil(height / cell));
  auto free = [&](int i, int j) {
    const engine::Vec2 c{(i + 0.5) * cell, (j + 0.5) * cell};
    for (const auto& obstacle : scenario.obstacles) {
      if (obstacle.motion.Moves()) continue;
      if (engine::ShapeDistance(c, scenario.robot.radius, obstacle.shape,
                                obstacle.motion.PoseAt(0.0),
                                engine::DistanceMode::Surface) < cell) {
        return false;
      }
    }
    return true;
  };
  auto index = [&](engine::Vec2 p) {
    return std::pair{static_cast<int>(p.x / cell), static_cast<int>(p.y / cell)};
  };
  const auto start = index(scenario.robot.start.Position());
  const auto goal = index(scenario.goal.position);
  std::vector<char> seen(static_cast<std::size_t>(columns * rows), 0);
  std::deque<std::pair<int, int>> open = {start};
  seen[static_cast<std::size_t>(start.second * columns + start.first)] = 1;
  while (!open.empty()) {
    const auto [i, j] = open.front();
    open.pop_front();
    if (std::pair{i, j} == goal) return true;
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a < 0 || b < 0 || a >= columns || b >= rows) continue;
      const std::size_t k = static_cast<std::size_t>(b * columns + a);
      if (seen[k] || !free(a, b)) continue;
      seen[k] = 1;
      open.push_back({a, b});
    }
  }
  return false;
}

TEST(Generators, ARandomFieldsStartReachesItsGoalPastTheStandingObstacles) {
  int obstacles = 0;
  for (int i = 0; i < 6; ++i) {
    // Dense and all standing: the hardest case for the guarantee.
    const game::Scenario scenario = game::ParseScenario(
        Scene("random_field", 3, i,
              {{"density", "0.3"}, {"moving", "0"}, {"width", "5"}, {"height", "4"}}),
        "field.yaml");
    obstacles += static_cast<int>(scenario.obstacles.size());
    EXPECT_TRUE(Connected(scenario, 5.0, 4.0)) << "scene " << i;
  }
  EXPECT_GT(obstacles, 6 * 5);  // dense indeed
}

TEST(Generators, DetourWallsCrossTheWayEachWithAGapAndTheFieldStaysCrossable) {
  // 8 x 6 m, start (0.5, 3), goal (7.5, 3): three walls 1.75 m apart at x = 2.25, 4, 5.75 from
  // one long side to 0.8 m short of the other, and the two long sides walled.
  for (int i = 0; i < 4; ++i) {
    const game::Scenario scenario = game::ParseScenario(
        Scene("random_field", 1, i, {{"detour_walls", "3"}, {"moving", "0"}}), "detour.yaml");
    ASSERT_GE(scenario.obstacles.size(), 5u);
    for (std::size_t k = 2; k < 5; ++k) {
      const auto& wall = std::get<game::WallSpec>(scenario.obstacles[k].description);
      EXPECT_DOUBLE_EQ(wall.from.x, 0.5 + 1.75 * static_cast<double>(k - 1));
      EXPECT_DOUBLE_EQ(std::abs(wall.to.y - wall.from.y), 6.0 - 0.8);
    }
    EXPECT_TRUE(Connected(scenario, 8.0, 6.0)) << "scene " << i;
  }
  // Too many for the field: said so, naming the spacing.
  const game::GeneratorDescriptor& generator = game::GeneratorOf("random_field");
  game::ParameterValues parameters(generator.parameters);
  EXPECT_FALSE(parameters.Set("detour_walls", "20"));
  game::Random random(1);
  try {
    generator.make(parameters, random, 0);
    FAIL() << "no error";
  } catch (const game::GeneratorError& error) {
    EXPECT_NE(std::string(error.what()).find("0.7 m are needed"), std::string::npos)
        << error.what();
  }
  // At its default the description is what it was before it existed.
  EXPECT_EQ(game::ParameterValues(generator.parameters).Describe().find("detour"),
            std::string::npos);
}

TEST(Generators, ADenseLargeFieldStaysWithinWhatAScenarioMayHold) {
  const game::Scenario scenario = game::ParseScenario(
      Scene("random_field", 1, 0,
            {{"density", "0.5"}, {"moving", "0"}, {"width", "20"}, {"height", "20"}}),
      "large.yaml");
  EXPECT_EQ(scenario.obstacles.size(), 500u);  // the cap, below the loader's limit
  // Its worst case is what the command's work budget weighs: cells x 2 x draws.
  game::ParameterValues parameters(game::GeneratorOf("random_field").parameters);
  EXPECT_FALSE(parameters.Set("width", "30"));
  EXPECT_FALSE(parameters.Set("height", "30"));
  EXPECT_DOUBLE_EQ(game::GeneratorOf("random_field").work(parameters), 600.0 * 600.0 * 2 * 2000);
}

TEST(Generators, ParametersAreCheckedByTheirTables) {
  game::ParameterValues parameters(game::GeneratorOf("corridor").parameters);
  EXPECT_NE(parameters.Set("pedestrians", "-1")->find("pedestrians"), std::string::npos);
  EXPECT_NE(parameters.Set("lanes", "2")->find("unknown parameter 'lanes'"), std::string::npos);
  EXPECT_FALSE(parameters.Set("speed_min", "2"));
  game::Random random(1);
  EXPECT_THROW(game::GeneratorOf("corridor").make(parameters, random, 0), game::GeneratorError);
}

}  // namespace

// numpy.random.seed(0) then numpy.random.random() is 0.5488135039273248, numpy's best-known
// draw; tests/python/test_crowdnav.py checks 500 of CrowdNav's cases against numpy itself.
TEST(NumpyLegacyRandom, DrawsNumpysLegacyDoubles) {
  game::NumpyLegacyRandom zero(0);
  EXPECT_EQ(zero.Random(), 0.5488135039273248);
  // The double is the top 27 bits of one draw and the top 26 of the next, over 2^53.
  std::mt19937 engine(1000);
  const std::uint32_t a = engine() >> 5, b = engine() >> 6;
  game::NumpyLegacyRandom thousand(1000);
  EXPECT_EQ(thousand.Random(), (static_cast<double>(a) * 0x1.0p26 + b) * 0x1.0p-53);
  for (int i = 0; i < 10; ++i) {
    const double u = thousand.Random();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}
