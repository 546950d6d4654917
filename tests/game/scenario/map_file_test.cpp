// ROS map_server maps: pixels become cells as map_server reads them, and a map in a scenario
// is solid: sensed, touched and swept against.
#include "game/scenario/map_file.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

namespace fs = std::filesystem;

class MapFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("dbugsim_map_" + std::to_string(::getpid()));
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  // A map YAML beside an image; returns its path.
  std::string Yaml(const std::string& image, const std::string& extra = "negate: 0\n") {
    const fs::path path = m_dir / "map.yaml";
    std::ofstream(path) << "image: " << image << "\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\n"
                        << extra << "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    return path.string();
  }
  void Pgm(const std::string& name, int width, int height, const std::vector<unsigned char>& px) {
    std::ofstream(m_dir / name, std::ios::binary) << "P5\n"
                                                  << width << " " << height << "\n255\n"
                                                  << std::string(px.begin(), px.end());
  }

  fs::path m_dir;
};

// Two rows of four: the top row of the image is the top of the map.
TEST_F(MapFileTest, PixelsAreOccupiedFreeOrUnknownByMapServersThresholds) {
  // occupancy (255 - v) / 255: 0 -> 1 occupied, 254 -> 0.004 free, 205 -> 0.196 and 100 ->
  // 0.61 neither (unknown); 80 -> 0.69 occupied.
  Pgm("map.pgm", 4, 2, {0, 254, 205, 100, 254, 254, 80, 254});
  const game::LoadedMap map = game::LoadMap(Yaml("map.pgm"));
  const engine::OccupancyGrid& grid = *map.grid;
  ASSERT_EQ(grid.Width(), 4u);
  ASSERT_EQ(grid.Height(), 2u);
  EXPECT_EQ(grid.Resolution(), 0.5);
  EXPECT_EQ(map.origin, (engine::Pose2{1.0, -2.0, 0.0}));
  const bool top[4] = {true, false, true, true};  // unknown counts as occupied by default
  const bool bottom[4] = {false, false, true, false};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(grid.Occupied(i, 1), top[i]) << i;
    EXPECT_EQ(grid.Occupied(i, 0), bottom[i]) << i;
  }
  const game::LoadedMap open = game::LoadMap(Yaml("map.pgm"), game::UnknownCells::Free);
  EXPECT_FALSE(open.grid->Occupied(2, 1));
  EXPECT_FALSE(open.grid->Occupied(3, 1));
  EXPECT_TRUE(open.grid->Occupied(0, 1));
  // negate: 1 reads value / 255 as occupancy: white is occupied.
  const game::LoadedMap negated = game::LoadMap(Yaml("map.pgm", "negate: 1\n"));
  EXPECT_FALSE(negated.grid->Occupied(0, 1));
  EXPECT_TRUE(negated.grid->Occupied(1, 1));
}

TEST_F(MapFileTest, PngColoursAreAveragedAndTheChecksumSeesEveryByte) {
  // RGB: (0, 0, 255) averages to 85, occupancy 0.67: occupied; (255, 255, 0) to 170: 0.33
  // unknown; white free.
  const unsigned char rgb[] = {0, 0, 255, 255, 255, 0, 255, 255, 255};
  ASSERT_NE(stbi_write_png((m_dir / "map.png").c_str(), 3, 1, 3, rgb, 9), 0);
  const game::LoadedMap map = game::LoadMap(Yaml("map.png"), game::UnknownCells::Free);
  EXPECT_TRUE(map.grid->Occupied(0, 0));
  EXPECT_FALSE(map.grid->Occupied(1, 0));
  EXPECT_FALSE(map.grid->Occupied(2, 0));
  const std::uint32_t before = map.crc32;
  const unsigned char changed[] = {0, 0, 255, 255, 255, 0, 255, 255, 254};
  ASSERT_NE(stbi_write_png((m_dir / "map.png").c_str(), 3, 1, 3, changed, 9), 0);
  EXPECT_NE(game::LoadMap(Yaml("map.png")).crc32, before);
}

// The shipped office: its outer wall is solid, and a robot driven into it touches the map.
TEST(MapScenario, TheShippedOfficeIsSolidSensedAndTouched) {
  const game::Scenario office =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/office.yaml");
  ASSERT_TRUE(office.map);
  const engine::OccupancyGrid& grid = *office.map->loaded.grid;
  EXPECT_EQ(grid.Width(), 200u);  // 10 m at 0.05 m
  EXPECT_EQ(grid.Height(), 160u);
  EXPECT_TRUE(grid.Occupied(0, 0));
  EXPECT_FALSE(grid.Occupied(10, 10));
  // Straight down from (0.8, 0.6) into the wall whose top face is y = 0.1.
  game::Scenario scenario = office;
  scenario.obstacles.clear();
  scenario.robot.start = {0.8, 0.6, -M_PI / 2};
  scenario.robot.limits = {};
  struct Down final : game::Brain {
    game::BrainDecision Decide(const game::BrainInput&) override {
      game::BrainDecision decision;
      decision.twist = {0.5, 0.0};
      return decision;
    }
  };
  std::vector<game::RobotSetup> robots;
  robots.push_back({scenario.robot, scenario.goal, std::make_unique<Down>()});
  game::Simulation simulation(scenario, std::move(robots));
  const engine::Entity robot = simulation.Robots().front();
  const game::BrainInput first = simulation.NextBrainInput(robot);
  EXPECT_NEAR(first.nearest.distance, 0.5, 1e-12);  // centre to the wall's face (method §2's d_obs)
  EXPECT_NEAR(first.nearest.bearing, -M_PI / 2, 1e-12);
  std::optional<std::uint64_t> touched;
  while (!simulation.Done() && !touched) {
    simulation.Tick();
    const auto touching = simulation.ObstaclesTouching(robot);
    if (!touching.empty()) {
      EXPECT_EQ(touching, (std::vector<std::size_t>{0}));  // the map: after the 0 obstacles
      touched = simulation.TickCount();
    }
  }
  // The first tick the centre is within the radius of the face: y < 0.175, after 0.425 m.
  const auto expected = static_cast<std::uint64_t>(std::floor(0.425 / (0.5 * 0.03))) + 1;
  EXPECT_EQ(touched, expected);
}

}  // namespace
