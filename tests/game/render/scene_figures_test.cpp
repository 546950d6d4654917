// Pictures of runs: a frame of a known state, written as PNG and decoded again, has the
// robot, the goal and the obstacles in their colours at the pixels the geometry says.
#include "game/render/scene_figures.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <numbers>

namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

engine::Image DecodePng(const fs::path& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  EXPECT_NE(pixels, nullptr) << path;
  engine::Image image{width, height, {}};
  if (pixels != nullptr) image.rgba.assign(pixels, pixels + 4 * width * height);
  stbi_image_free(pixels);
  return image;
}

engine::Colour PixelAt(const engine::Image& image, engine::Vec2 point) {
  return image.At(static_cast<int>(point.x), static_cast<int>(point.y));
}

TEST(SceneView, AFrameShowsRobotGoalAndObstaclesInTheirColoursWhereTheyAre) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  game::SceneState state;
  state.time = 2.0;
  state.robot = {2.5, 0.3, std::numbers::pi / 2};  // heading up: its white tick points up
  const std::vector<engine::Vec2> path = {{0.0, 0.0}, {1.0, 0.2}, {2.5, 0.3}};
  state.path = path;
  state.obstacles.assign(7, {-5.0, -5.0});  // out of the picture...
  state.obstacles[2] = {3.4, -0.4};         // ...but obstacle 3

  const fs::path png =
      fs::temp_directory_path() / ("dbugsim_frame_" + std::to_string(::getpid()) + ".png");
  const game::PanelLayout layout = game::LayoutFor(game::SceneBox(scenario));
  engine::WritePng(png, game::RenderFrame(scenario, state, layout));
  const engine::Image image = DecodePng(png);
  fs::remove(png);

  const engine::Vec2 size = game::PanelSize(layout);
  ASSERT_EQ(image.width, static_cast<int>(size.x));
  ASSERT_EQ(image.height, static_cast<int>(size.y));
  const game::PanelMap map = game::PanelMapOf({0, 0}, layout);
  const double ppm = map.PixelsPerMetre();
  // Below the robot's centre (away from its heading tick) it is black.
  const engine::Vec2 robot = map.ToPixel({2.5, 0.3});
  EXPECT_EQ(PixelAt(image, robot + engine::Vec2{0, 0.5 * 0.075 * ppm}), game::palette::kRobot);
  // Its heading tick is white, above the centre.
  EXPECT_EQ(PixelAt(image, robot - engine::Vec2{0, 0.6 * 0.075 * ppm}), game::palette::kBackground);
  EXPECT_EQ(PixelAt(image, map.ToPixel({4.0, 0.0})), game::palette::kGoal);
  EXPECT_EQ(PixelAt(image, map.ToPixel({0.0, 0.0})), game::palette::kStart);
  EXPECT_EQ(PixelAt(image, map.ToPixel({3.4, -0.4})), game::palette::kObstacle);
  // Where obstacle 1 would be by its script there is nothing: the frame draws the state given.
  EXPECT_EQ(PixelAt(image, map.ToPixel({1.2, -0.3})), game::palette::kBackground);
  // The path passes through (1, 0.2).
  EXPECT_EQ(PixelAt(image, map.ToPixel({1.0, 0.2})), game::palette::kPath);
}

// How much of colour (over the white background) the most covered pixel near point shows:
// lines are anti-aliased, so a thin one is spread over two pixels (about half each).
double Coverage(const engine::Image& image, engine::Vec2 point, engine::Colour colour) {
  double most = 0.0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const engine::Colour c = PixelAt(image, point + engine::Vec2{1.0 * dx, 1.0 * dy});
      if (c.b != 255) continue;  // not a blue over white (the grid is grey)
      most = std::max(most, (255.0 - c.r) / (255.0 - colour.r));
    }
  }
  return most;
}

TEST(SceneView, LidarBeamsRunFromTheRobotToTheirHitsOrToTheirRange) {
  game::Scenario scenario = game::LoadScenario(kPaper);
  scenario.robot.lidar = game::LidarSpec{.beams = 4, .range = 0.4, .rate = {}};
  game::SceneState state;
  state.robot = {2.13, 0.13, 0.0};  // off the grid lines
  state.obstacles.assign(7, {-5.0, -5.0});
  // Beams at -180, -90, 0 and 90 degrees: behind, right, ahead (to a hit) and left.
  const std::vector<double> scan = {0.3, INFINITY, 0.3, 0.25};
  state.scan = scan;
  const game::PanelLayout layout = game::LayoutFor(game::SceneBox(scenario));
  const engine::Image image = game::RenderFrame(scenario, state, layout);
  const game::PanelMap map = game::PanelMapOf({0, 0}, layout);
  const auto at = [&](double x, double y) { return map.ToPixel({2.13 + x, 0.13 + y}); };
  using game::palette::kBeam, game::palette::kBeamMiss;
  EXPECT_GE(Coverage(image, at(0.2, 0.0), kBeam), 0.4);   // ahead, short of its hit
  EXPECT_EQ(Coverage(image, at(0.35, 0.0), kBeam), 0.0);  // beyond the hit
  EXPECT_GE(Coverage(image, at(-0.2, 0.0), kBeam), 0.4);  // behind
  EXPECT_GE(Coverage(image, at(0.0, 0.2), kBeam), 0.4);   // left
  EXPECT_EQ(Coverage(image, at(0.0, 0.3), kBeam), 0.0);
  // Right: nothing within range, drawn to the range in the paler colour.
  EXPECT_GE(Coverage(image, at(0.0, -0.35), kBeamMiss), 0.4);
  EXPECT_LT(Coverage(image, at(0.0, -0.35), kBeam), 0.3);
  // Without a scan (a recording made without lidar) there are no beams.
  state.scan = {};
  EXPECT_EQ(Coverage(game::RenderFrame(scenario, state, layout), at(0.2, 0.0), kBeam), 0.0);
}

TEST(SceneView, SampleTimesStopBeforeTheEndLikeThePapersFigures) {
  const auto times = game::SampleTimes(1.5, 15.0);
  ASSERT_EQ(times.size(), 10u);  // 0, 1.5, ..., 13.5
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_EQ(times.back(), 9 * 1.5);
}

TEST(SceneView, AfterTheRecordingEndsObstaclesFollowTheirScripts) {
  const game::Scenario scenario = game::LoadScenario(kPaper);
  engine::Recording recording;
  recording.header.fields = {{"x_m"}, {"y_m"}, {"theta_rad"}};
  for (int k = 0; k < 7; ++k) {
    const std::string prefix = "obstacle" + std::to_string(k + 1) + "_";
    recording.header.fields.push_back({prefix + "x_m"});
    recording.header.fields.push_back({prefix + "y_m"});
    recording.header.fields.push_back({prefix + "theta_rad"});
  }
  for (int row = 0; row < 3; ++row) {  // a robot that got nowhere in 3 ticks
    for (std::size_t f = 0; f < recording.header.fields.size(); ++f) {
      recording.values.push_back(engine::Value::F64(f < 3 ? 0.0 : 100.0 + row));
    }
  }
  const game::RecordedRun run(recording, scenario, "r");
  const auto during = run.StateAt(0.03);
  EXPECT_EQ(during.path.size(), 2u);
  EXPECT_EQ(during.obstacles[0].Position(), (engine::Vec2{101.0, 101.0}));  // as recorded at tick 1
  const auto after = run.StateAt(6.0);
  EXPECT_EQ(after.path.size(), 3u);
  EXPECT_EQ(after.obstacles[5].Position(), scenario.obstacles[5].motion.At(6.0));
}

}  // namespace
