// ROS map_server maps: pixels become cells as map_server reads them, and a map in a scenario
// is solid: sensed, touched and swept against.
#include "game/scenario/map_file.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "engine/input_error.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;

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

// What the image holds, as bytes after a header of its own.
void Write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// The message LoadMap gives, or "" if it loads.
std::string Refusal(const std::string& yaml) {
  try {
    game::LoadMap(yaml);
  } catch (const engine::InputError& error) {
    return error.what();
  }
  return "";
}

TEST_F(MapFileTest, SixteenBitSamplesAreMostSignificantFirstAndEverySampleIsOverMaxval) {
  // 16 bits a sample: ff 00 is 65280 of 65535, nearly white (free); 00 ff nearly black.
  Write(m_dir / "map.pgm", std::string("P5\n2 1\n65535\n") + "\xff\x00"s + "\x00\xff"s);
  const game::LoadedMap wide = game::LoadMap(Yaml("map.pgm"));
  EXPECT_FALSE(wide.grid->Occupied(0, 0));
  EXPECT_TRUE(wide.grid->Occupied(1, 0));
  // maxval 15: 15 is white, 0 black, 9 is occupancy (15 - 9) / 15 = 0.4: unknown (occupied by
  // default, free when unknown is free); 14 is 0.067: free.
  Write(m_dir / "map.pgm", std::string("P5\n4 1\n15\n") + "\x0f\x00\x09\x0e"s);
  const game::LoadedMap scaled = game::LoadMap(Yaml("map.pgm"));
  EXPECT_FALSE(scaled.grid->Occupied(0, 0));
  EXPECT_TRUE(scaled.grid->Occupied(1, 0));
  EXPECT_TRUE(scaled.grid->Occupied(2, 0));
  EXPECT_FALSE(scaled.grid->Occupied(3, 0));
  EXPECT_FALSE(game::LoadMap(Yaml("map.pgm"), game::UnknownCells::Free).grid->Occupied(2, 0));
  // Comments in the header are skipped.
  Write(m_dir / "map.pgm",
        std::string("P5 # made by hand\n4 # wide\n1\n15\n") + "\x0f\x00\x09\x0e"s);
  EXPECT_TRUE(game::LoadMap(Yaml("map.pgm")).grid->Occupied(1, 0));
}

TEST_F(MapFileTest, AnImageTheFormatForbidsOrThatIsCutOffIsRefusedSayingWhy) {
  const std::string yaml = Yaml("map.pgm");
  const std::string at = yaml + ":1:8: image 'map.pgm' ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"P5\n40 20\n255\n", at + "ends after 0 of the 800 bytes of samples its header gives "
                                "(40 x 20, maxval 255)"},
      {"P5\n4 1\n65535\n\xff\x00\xff"s, at + "ends after 3 of the 8 bytes"},
      {"P5\n4294967297 1\n255\n\x00"s, at + "is 4294967297 x 1 cells, more than the limit"},
      {"P5\n4 1\n0\n\x00\x00\x00\x00"s, at + "is not a valid binary PGM: its maxval is 0"},
      {"P5\n0 1\n255\n", at + "is not a valid binary PGM: its width is 0"},
      {"P5\n4 1\n65536\n", at + "is not a valid binary PGM: its maxval is more than 65535"},
      {"P5\n4\n", at + "is not a valid binary PGM: its header has no height"},
      {"P54 1 255\n", at + "is not a valid binary PGM: its header needs whitespace before the "
                           "width"},
      {"P5\n4 1\n255", at + "is not a valid binary PGM: its header must end in one whitespace"},
  };
  for (const auto& [bytes, message] : cases) {
    Write(m_dir / "map.pgm", bytes);
    const std::string refusal = Refusal(yaml);
    EXPECT_EQ(refusal.rfind(message, 0), 0u) << refusal << "\nexpected " << message;
  }
  // A PNG cut off in its data.
  std::vector<unsigned char> grey(64 * 64);
  for (std::size_t k = 0; k < grey.size(); ++k) grey[k] = static_cast<unsigned char>(k * 37);
  ASSERT_NE(stbi_write_png((m_dir / "whole.png").c_str(), 64, 64, 1, grey.data(), 64), 0);
  std::ifstream in(m_dir / "whole.png", std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), {});
  Write(m_dir / "map.png", png.substr(0, png.size() / 2));
  const std::string cut = Refusal(Yaml("map.png"));
  EXPECT_NE(cut.find("image 'map.png' cannot be read"), std::string::npos) << cut;
}

// A checkerboard within the cell limit would take tens of gigabytes in rectangles: refused
// before any is built, with the count and the limit.
TEST_F(MapFileTest, AMapOfMoreRectanglesThanTheLimitIsRefusedBeforeItIsBuilt) {
  const std::size_t side = 1500;  // 1500^2 cells = 2,250,000 rectangles of both kinds
  std::string pixels(side * side, '\0');
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    pixels[k] = ((k % side) + (k / side)) % 2 ? '\xff' : '\0';
  }
  Write(m_dir / "map.pgm",
        "P5\n" + std::to_string(side) + " " + std::to_string(side) + "\n255\n" + pixels);
  const std::string refusal = Refusal(Yaml("map.pgm"));
  EXPECT_NE(refusal.find("image 'map.pgm' merges into 2250000 rectangles of occupied and free "
                         "cells, more than the limit of 1000000"),
            std::string::npos)
      << refusal;
}

// A map is a shape: a side longer than a size may be would reach where the physics world is
// not exact. 20001 cells of 0.5 m is 10000.5 m; 20000 of them is the limit.
TEST_F(MapFileTest, AMapWhoseSideIsLongerThanASizeMayBeIsRefused) {
  Write(m_dir / "map.pgm", "P5\n20001 1\n255\n" + std::string(20001, '\xff'));
  const std::string refusal = Refusal(Yaml("map.pgm"));
  EXPECT_NE(refusal.find("image 'map.pgm' is 20001 x 1 cells of 0.5 m, a side of 10000.5 m, more "
                         "than the limit of 10000 m"),
            std::string::npos)
      << refusal;
  Write(m_dir / "map.pgm", "P5\n20000 1\n255\n" + std::string(20000, '\xff'));
  EXPECT_EQ(Refusal(Yaml("map.pgm")), "");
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
