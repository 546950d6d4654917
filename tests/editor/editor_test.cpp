// The editor, driven headless (SDL's dummy video driver) by scripts through SDL's event
// queue, checked by what it saves, what it simulates and what it shows.
#include "editor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine/recording.h"
#include "game/io/recorder.h"
#include "game/render/scene_drawing.h"
#include "game/scenario/scenario_writer.h"
#include "game/world/navigation.h"
#include "game/world/simulation.h"
#include "script.h"

namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/paper.yaml";

class EditorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("SDL_VIDEODRIVER", "dummy", 0);
    editor::EditorOptions options;
    options.scenarioPath = kPaper;
    options.frameSeconds = 1.0 / 60.0;
    m_editor = std::make_unique<editor::Editor>(options);
    m_editor->Frame();
    m_saved =
        fs::temp_directory_path() / ("dbugsim_editor_" + std::to_string(::getpid()) + ".yaml");
  }
  void TearDown() override { fs::remove(m_saved); }

  void Play(const std::string& script) {
    editor::PlayScript(*m_editor, editor::ParseScript(script, "test script"));
  }
  engine::Vec2 Screen(engine::Vec2 metres) const { return m_editor->View().ToScreen(metres); }
  game::Scenario SaveAndLoad() {
    m_editor->SaveAs(m_saved.string());
    return game::LoadScenario(m_saved.string());
  }
  // Ctrl+click on the time slider turns it into a text field; type a time there.
  // Opens the editor anew on a scene file (one window at a time), which is then removed.
  void Reopen(const fs::path& scene) {
    editor::EditorOptions options;
    options.scenarioPath = scene.string();
    options.frameSeconds = 1.0 / 60.0;
    m_editor.reset();
    m_editor = std::make_unique<editor::Editor>(options);
    m_editor->Frame();
    m_editor->Frame();
    fs::remove(scene);
  }
  // True if the window shows the colour at a point of the world.
  bool Shows(engine::Vec2 at, engine::Colour colour) {
    const engine::Vec2 pixel = Screen(at);
    return m_editor->Window().Screenshot().At(static_cast<int>(pixel.x),
                                              static_cast<int>(pixel.y)) == colour;
  }
  void ScrubTo(const std::string& seconds) {
    Play("keydown Left Ctrl\nclick_widget time\nkeyup Left Ctrl\nkey ctrl+A\ntype " + seconds +
         "\nkey Return\nframes 2\n");
  }

  std::unique_ptr<editor::Editor> m_editor;
  fs::path m_saved;
};

std::string Text(double x, double y) {
  return std::to_string(static_cast<int>(x)) + " " + std::to_string(static_cast<int>(y));
}

TEST_F(EditorTest, DraggingAnObstacleShiftsItsTrajectoryByTheDraggedMetres) {
  const game::Scenario original = game::LoadScenario(kPaper);
  const engine::Vec2 at = Screen(original.obstacles[0].motion.At(0.0));
  const double ppm = m_editor->View().pixelsPerMetre;
  Play("drag left " + Text(at.x, at.y) + " " + Text(at.x + 40, at.y - 25) + " 8\n");
  const game::Scenario saved = SaveAndLoad();

  // Whole pixels were dragged: 40 right, 25 up (window y points down).
  const double dx = static_cast<int>(at.x + 40) - static_cast<int>(at.x);
  const double dy = -(static_cast<int>(at.y - 25) - static_cast<int>(at.y));
  for (double t : {0.0, 1.0, 7.5, 15.0}) {
    const engine::Vec2 before = original.obstacles[0].motion.At(t);
    const engine::Vec2 after = saved.obstacles[0].motion.At(t);
    EXPECT_NEAR(after.x - before.x, dx / ppm, 1e-6) << "t = " << t;
    EXPECT_NEAR(after.y - before.y, dy / ppm, 1e-6) << "t = " << t;
  }
  // Everything else is as it was.
  game::Scenario expected = original;
  expected.obstacles[0] = saved.obstacles[0];
  EXPECT_EQ(game::ScenarioToYaml(saved), game::ScenarioToYaml(expected));
  EXPECT_FALSE(m_editor->Dirty());
}

TEST_F(EditorTest, UndoAfterADragRestoresTheScenarioExactly) {
  const game::Scenario original = game::LoadScenario(kPaper);
  const engine::Vec2 at = Screen(original.obstacles[2].motion.At(0.0));
  Play("drag left " + Text(at.x, at.y) + " " + Text(at.x - 30, at.y + 50) + "\n");
  ASSERT_TRUE(m_editor->Dirty());
  ASSERT_NE(game::ScenarioToYaml(m_editor->Scenario()), game::ScenarioToYaml(original));
  Play("key ctrl+Z\n");
  EXPECT_EQ(game::ScenarioToYaml(SaveAndLoad()), game::ScenarioToYaml(original));
  Play("key ctrl+Y\n");
  EXPECT_NE(game::ScenarioToYaml(m_editor->Scenario()), game::ScenarioToYaml(original));
}

TEST_F(EditorTest, ABrokenExpressionShowsItsErrorAndTheLastValidOneIsKept) {
  const game::Scenario original = game::LoadScenario(kPaper);
  const engine::Vec2 at = Screen(original.obstacles[0].motion.At(0.0));
  Play("click " + Text(at.x, at.y) +
       "\nclick_widget x(t)\nkey ctrl+A\ntype 1.0 +* t\nkey Return\nframes 3\n");
  EXPECT_NE(m_editor->ExpressionError().find("x(t)"), std::string::npos)
      << m_editor->ExpressionError();
  Play("frames 30\n");  // still running
  EXPECT_EQ(SaveAndLoad().obstacles[0].motion.X().Text(), "1.0");

  // A good expression then takes its place.
  Play("click_widget x(t)\nkey ctrl+A\ntype 1.25 + 0.1*t\nkey Return\nframes 2\n");
  EXPECT_TRUE(m_editor->ExpressionError().empty()) << m_editor->ExpressionError();
  EXPECT_EQ(SaveAndLoad().obstacles[0].motion.X().Text(), "1.25 + 0.1*t");
}

TEST_F(EditorTest, ScrubbingShowsTheRobotWhereAHeadlessRunPutsIt) {
  ScrubTo("6");
  ASSERT_EQ(m_editor->Time(), 200 * 0.03);
  const game::Scenario scenario = game::LoadScenario(kPaper);
  engine::Pose2 headless;
  game::RunScenario(scenario, m_editor->Planner(), m_editor->Seed(),
                    [&](game::Simulation& simulation, engine::Entity robot) {
                      if (simulation.TickCount() == 200) headless = simulation.Robot(robot).pose;
                    });
  EXPECT_EQ(m_editor->RobotPose(), headless);
  // Back in time re-simulates from the start and lands on the same state.
  ScrubTo("2");
  ScrubTo("6");
  EXPECT_EQ(m_editor->RobotPose(), headless);
}

// A holonomic robot's scene opens with a planner that drives it (D-Bug0 does not: MPPI, the
// first by name that does), and scrubbing shows it where a headless run of that planner puts it.
TEST(EditorModels, AHolonomicRobotOpensWithAPlannerThatDrivesItAndPlaysAsARunDoes) {
  ::setenv("SDL_VIDEODRIVER", "dummy", 0);
  const fs::path scene =
      fs::temp_directory_path() / ("dbugsim_holonomic_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(scene);
    out << "name: holonomic\ndt: 0.25\nduration: 20\n"
           "robot: {start: {x: 0, y: -4, theta: 0.5}, model: holonomic, radius: 0.3}\n"
           "goal: {x: 0, y: 4, tolerance: 0.3}\nobstacles:\n"
           "  - {shape: circle, radius: 0.3, pose: {x: 0.1, y: 0}}\n";
  }
  editor::EditorOptions options;
  options.scenarioPath = scene.string();
  options.frameSeconds = 1.0 / 60.0;
  editor::Editor editor(options);
  editor.Frame();
  EXPECT_EQ(editor.Planner(), "dwa");  // the first by name that drives it
  EXPECT_EQ(editor.Scenario().robot.model, game::RobotModel::Holonomic);
  editor::PlayScript(editor, editor::ParseScript("keydown Left Ctrl\nclick_widget time\nkeyup "
                                                 "Left Ctrl\nkey ctrl+A\ntype 5\nkey "
                                                 "Return\nframes 2\n",
                                                 "test script"));
  ASSERT_EQ(editor.Time(), 5.0);
  engine::Pose2 headless;
  game::RunScenario(game::LoadScenario(scene.string()), editor.Planner(), editor.Seed(),
                    [&](game::Simulation& simulation, engine::Entity robot) {
                      if (simulation.TickCount() == 20) headless = simulation.Robot(robot).pose;
                    });
  EXPECT_EQ(editor.RobotPose(), headless);
  EXPECT_EQ(headless.theta, 0.5);  // a holonomic robot keeps its heading
  fs::remove(scene);
}

int CountPixels(const engine::Image& image, engine::Vec2 centre, int radius, auto matches) {
  int count = 0;
  for (int y = static_cast<int>(centre.y) - radius; y <= static_cast<int>(centre.y) + radius; ++y) {
    for (int x = static_cast<int>(centre.x) - radius; x <= static_cast<int>(centre.x) + radius;
         ++x) {
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && matches(image.At(x, y)))
        ++count;
    }
  }
  return count;
}

TEST_F(EditorTest, AScreenshotOfDbug0AtThreeSecondsShowsObstaclesRobotAndRollouts) {
  ASSERT_EQ(m_editor->Planner(), "dbug0");
  ScrubTo("3");
  const engine::Image shot = m_editor->Window().Screenshot();
  ASSERT_EQ(shot.width, 1280);
  const game::Scenario scenario = game::LoadScenario(kPaper);
  for (const auto& obstacle : scenario.obstacles) {
    EXPECT_EQ(shot.At(static_cast<int>(Screen(obstacle.motion.At(3.0)).x),
                      static_cast<int>(Screen(obstacle.motion.At(3.0)).y)),
              (engine::Colour{214, 39, 40, 255}));
  }
  const engine::Vec2 robot = Screen(m_editor->RobotPose().Position());
  const engine::Vec2 below = robot + engine::Vec2{0, 0.04 * m_editor->View().pixelsPerMetre};
  EXPECT_EQ(shot.At(static_cast<int>(below.x), static_cast<int>(below.y)),
            (engine::Colour{0, 0, 0, 255}));
  // Thin blue candidate rollouts and the bold orange chosen one, around the robot.
  const int reach = static_cast<int>(0.4 * m_editor->View().pixelsPerMetre);
  EXPECT_GT(
      CountPixels(shot, robot, reach, [](engine::Colour c) { return c.b > c.r + 40 && c.b > 150; }),
      20);
  EXPECT_GT(
      CountPixels(shot, robot, reach,
                  [](engine::Colour c) { return c.r > 200 && c.g > 90 && c.g < 170 && c.b < 60; }),
      5);
}

TEST_F(EditorTest, ClosingWithUnsavedEditsAsksFirst) {
  Play("quit\n");
  EXPECT_TRUE(m_editor->Closed());  // nothing to lose

  m_editor.reset();  // one window at a time
  editor::EditorOptions options;
  options.scenarioPath = kPaper;
  options.frameSeconds = 1.0 / 60.0;
  m_editor = std::make_unique<editor::Editor>(options);
  m_editor->Frame();
  const engine::Vec2 at = Screen(game::LoadScenario(kPaper).obstacles[1].motion.At(0.0));
  Play("drag left " + Text(at.x, at.y) + " " + Text(at.x + 20, at.y) + "\nquit\nframes 2\n");
  ASSERT_TRUE(m_editor->Dirty());
  EXPECT_FALSE(m_editor->Closed());
  ASSERT_TRUE(m_editor->WidgetRect("Discard"));
  Play("click_widget Cancel\nframes 2\n");
  EXPECT_FALSE(m_editor->Closed());
  Play("quit\nframes 2\nclick_widget Discard\nframes 2\n");
  EXPECT_TRUE(m_editor->Closed());
}

// The recording is of the scene as edited, not as the file was opened (issue 9, item 1).
TEST_F(EditorTest, TheLiveRunOfAnEditedSceneIsRecordedAndARecordingCanBeWatched) {
  const fs::path rec =
      fs::temp_directory_path() / ("dbugsim_editor_" + std::to_string(::getpid()) + ".rec");
  fs::remove(rec);
  Play("click_widget goal x\nkey ctrl+A\ntype 3.5\nkey Return\nframes 2\n");
  ASSERT_EQ(m_editor->Scenario().goal.position.x, 3.5);
  Play(
      "click_widget File\nframes 2\nclick_widget Record run...\nframes 2\nclick_widget path\n"
      "key ctrl+A\ntype " +
      rec.string() + "\nframes 1\nclick_widget Record\nframes 2\n");
  ASSERT_TRUE(fs::exists(rec)) << m_editor->Status();
  const auto read = game::ReadRunRecording(rec);
  ASSERT_FALSE(read.problem);
  const auto source = game::ReplaySourceOf(read.recording, rec.string());
  EXPECT_EQ(source.scenario.goal.position.x, 3.5);
  const auto mismatch = game::FirstMismatch(read.recording, source, game::Resimulate(source));
  EXPECT_FALSE(mismatch) << mismatch->place << ": " << mismatch->field << " " << mismatch->recorded
                         << " / " << mismatch->replayed;

  Play(
      "click_widget File\nframes 2\nclick_widget Open recording...\nframes 2\nclick_widget path\n"
      "key ctrl+A\ntype " +
      rec.string() + "\nframes 1\nclick_widget Open\nframes 2\n");
  EXPECT_NE(m_editor->Status().find("watching"), std::string::npos) << m_editor->Status();
  ScrubTo("6");
  const auto row = read.recording.Row(200);
  EXPECT_EQ(m_editor->RobotPose(), (engine::Pose2{row[2].AsF64(), row[3].AsF64(), row[4].AsF64()}));
  fs::remove(rec);
}

// Boxes, walls and polygons: added, turned, moved, a vertex dragged, each an undo step.
TEST_F(EditorTest, ShapesAreAddedTurnedMovedAndReshapedAndEveryStepUndoes) {
  const std::string original = game::ScenarioToYaml(m_editor->Scenario());
  const engine::Vec2 centre = m_editor->View().centre;
  const double ppm = m_editor->View().pixelsPerMetre;
  const std::size_t before = m_editor->Scenario().obstacles.size();

  Play(
      "click_widget Add box\nframes 2\nclick_widget turn left\nframes 2\n"
      "click_widget turn left\nframes 2\n");
  {
    const game::ObstacleSpec& box = m_editor->Scenario().obstacles.back();
    ASSERT_EQ(m_editor->Scenario().obstacles.size(), before + 1);
    ASSERT_TRUE(std::holds_alternative<game::BoxSpec>(box.description));
    ASSERT_FALSE(box.motion.Moves());
    EXPECT_EQ(box.motion.Fixed().Position(), centre);
    EXPECT_NEAR(box.motion.Fixed().theta, 10.0 * std::numbers::pi / 180.0, 1e-15);
  }
  // Dragged from its middle, 40 pixels right.
  const engine::Vec2 at = Screen(centre);
  Play("drag left " + Text(at.x, at.y) + " " + Text(at.x + 40, at.y) + " 8\n");
  const double dx = (static_cast<int>(at.x + 40) - static_cast<int>(at.x)) / ppm;
  EXPECT_NEAR(m_editor->Scenario().obstacles.back().motion.Fixed().x, centre.x + dx, 1e-9);

  // A triangle of three clicks above the box, then its first vertex dragged 20 pixels left.
  const std::vector<engine::Vec2> clicks = {Screen(centre + engine::Vec2{-0.5, 0.6}),
                                            Screen(centre + engine::Vec2{0.0, 0.6}),
                                            Screen(centre + engine::Vec2{-0.25, 0.9})};
  Play("click_widget Draw polygon\nframes 2\n");
  for (const engine::Vec2 click : clicks) Play("click " + Text(click.x, click.y) + "\nframes 1\n");
  Play("click_widget Finish polygon\nframes 2\n");
  {
    const game::ObstacleSpec& triangle = m_editor->Scenario().obstacles.back();
    ASSERT_EQ(m_editor->Scenario().obstacles.size(), before + 2) << m_editor->Status();
    const auto& points = std::get<game::PolygonSpec>(triangle.description).points;
    ASSERT_EQ(points.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const engine::Vec2 clicked =
          m_editor->View().ToWorld({static_cast<double>(static_cast<int>(clicks[i].x)),
                                    static_cast<double>(static_cast<int>(clicks[i].y))});
      EXPECT_NEAR(points[i].x, clicked.x, 1e-9);
      EXPECT_NEAR(points[i].y, clicked.y, 1e-9);
    }
  }
  const engine::Vec2 first = clicks[0];
  const engine::Vec2 firstBefore =
      std::get<game::PolygonSpec>(m_editor->Scenario().obstacles.back().description).points[0];
  Play("drag left " + Text(first.x, first.y) + " " + Text(first.x - 20, first.y) + " 8\n");
  const engine::Vec2 firstAfter =
      std::get<game::PolygonSpec>(m_editor->Scenario().obstacles.back().description).points[0];
  EXPECT_NEAR(firstAfter.x - firstBefore.x, -20.0 / ppm, 1e-9);
  EXPECT_NEAR(firstAfter.y, firstBefore.y, 1e-9);

  Play("click_widget Add wall\nframes 2\n");
  ASSERT_TRUE(
      std::holds_alternative<game::WallSpec>(m_editor->Scenario().obstacles.back().description));
  const std::string edited = game::ScenarioToYaml(m_editor->Scenario());
  EXPECT_EQ(game::ScenarioToYaml(SaveAndLoad()), edited);

  // Seven steps: add box, two turns, the drag, the polygon, the vertex, the wall.
  for (int step = 0; step < 7; ++step) Play("key ctrl+Z\nframes 1\n");
  EXPECT_EQ(game::ScenarioToYaml(m_editor->Scenario()), original);
  for (int step = 0; step < 7; ++step) Play("key ctrl+Y\nframes 1\n");
  EXPECT_EQ(game::ScenarioToYaml(m_editor->Scenario()), edited);
}

// A map opened as the scene's background is one undo step, saved with the scene, and warned
// about when the robot would start inside its walls (the paper's start is in the office's
// corner wall).
TEST_F(EditorTest, AMapOpensAsBackgroundUndoesAndSavesWithTheScene) {
  const std::string map = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/maps/office.yaml";
  Play(
      "click_widget File\nframes 2\nclick_widget Open map...\nframes 2\nclick_widget path\n"
      "key ctrl+A\ntype " +
      map + "\nframes 1\nclick_widget Open\nframes 2\n");
  ASSERT_TRUE(m_editor->Scenario().map) << m_editor->Status();
  EXPECT_EQ(m_editor->Scenario().map->loaded.grid->Width(), 200u);
  EXPECT_NE(m_editor->Status().find("starts inside its walls"), std::string::npos)
      << m_editor->Status();
  Play("key ctrl+Z\nframes 1\n");
  EXPECT_FALSE(m_editor->Scenario().map);
  Play("key ctrl+Y\nframes 1\n");
  ASSERT_TRUE(m_editor->Scenario().map);
  // Saved, it names the map as resolved; loading it back fails only on the robot's start.
  m_editor->SaveAs(m_saved.string());
  try {
    game::LoadScenario(m_saved.string());
    ADD_FAILURE() << "a robot inside a wall loaded";
  } catch (const engine::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the robot starts inside the map's walls"),
              std::string::npos)
        << error.what();
  }
  Play("click_widget File\nframes 2\nclick_widget Remove map\nframes 2\n");
  EXPECT_FALSE(m_editor->Scenario().map);
}

TEST_F(EditorTest, TheLidarsBeamsAreDrawnFromTheRobotToWhatTheyMeet) {
  m_editor.reset();  // one window at a time
  editor::EditorOptions options;
  options.scenarioPath = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/corridor.yaml";
  options.frameSeconds = 1.0 / 60.0;
  m_editor = std::make_unique<editor::Editor>(options);
  m_editor->Frame();
  ScrubTo("2");
  const std::vector<double> scan = m_editor->Scan();
  const auto& lidar = m_editor->Scenario().robot.lidar;
  ASSERT_TRUE(lidar);
  ASSERT_EQ(scan.size(), 90u);
  const engine::Image shot = m_editor->Window().Screenshot();
  // Half way along every beam that met something a little way off, a blue line (anti-aliased,
  // so looked for among the pixels next to the point).
  int beams = 0, drawn = 0;
  for (int i = 0; i < 90; ++i) {
    if (!(scan[i] > 0.5)) continue;
    const game::LidarBeam beam = game::BeamOf(*lidar, m_editor->RobotPose(), i, scan[i]);
    const engine::Vec2 middle = Screen(0.5 * (m_editor->RobotPose().Position() + beam.end));
    ++beams;
    drawn += CountPixels(shot, middle, 1, [](engine::Colour c) { return c.b > c.r + 40; }) > 0;
  }
  EXPECT_GT(beams, 40);
  EXPECT_GE(drawn, beams * 9 / 10) << drawn << " of " << beams;
}

TEST_F(EditorTest, AnObstacleFollowsWaypointsThatAreDraggedAddedAndUndone) {
  const game::Scenario original = game::LoadScenario(kPaper);
  const engine::Vec2 at = Screen(original.obstacles[0].motion.At(0.0));
  Play("click " + Text(at.x, at.y) + "\nclick_widget follow waypoints\nframes 2\n");
  const game::WaypointPath* made = m_editor->Scenario().obstacles[0].motion.Path();
  ASSERT_TRUE(made) << m_editor->Status();
  ASSERT_EQ(made->points.size(), 2u);
  const engine::Vec2 first = made->points[0], second = made->points[1];
  EXPECT_EQ(second - first, (engine::Vec2{1.0, 0.0}));
  // Its second waypoint dragged 20 pixels up moves 20 / ppm metres in y, and the path is saved.
  const engine::Vec2 handle = Screen(second);
  Play("drag left " + Text(handle.x, handle.y) + " " + Text(handle.x, handle.y - 20) +
       "\nframes 2\n");
  const game::Scenario saved = SaveAndLoad();
  ASSERT_TRUE(saved.obstacles[0].motion.Path());
  const engine::Vec2 moved = saved.obstacles[0].motion.Path()->points[1];
  EXPECT_NEAR(moved.x, second.x, 1e-9);
  EXPECT_NEAR(moved.y - second.y, 20.0 / m_editor->View().pixelsPerMetre, 1e-9);
  EXPECT_EQ(saved.obstacles[0].motion.Path()->points[0], first);
  // A third waypoint, a metre on along the last leg; undo takes it away again.
  Play("click_widget add waypoint\nframes 2\n");
  ASSERT_EQ(m_editor->Scenario().obstacles[0].motion.Path()->points.size(), 3u);
  Play("key ctrl+Z\nframes 1\n");
  EXPECT_EQ(m_editor->Scenario().obstacles[0].motion.Path()->points.size(), 2u);
  Play("key ctrl+Z\nframes 1\nkey ctrl+Z\nframes 1\n");  // the drag, then the path itself
  EXPECT_TRUE(m_editor->Scenario().obstacles[0].motion.Scripted());
}

TEST_F(EditorTest, AnAgentIsAddedKeptAfterTheObstaclesDraggedEditedAndSaved) {
  Play("click_widget Add agent\nframes 2\n");
  ASSERT_EQ(m_editor->Scenario().obstacles.size(), 8u);
  const game::ObstacleSpec agent = m_editor->Scenario().obstacles[7];
  ASSERT_TRUE(agent.agent) << m_editor->Status();
  EXPECT_EQ(agent.agent->behaviour, "orca");
  // A box added now goes before the agent, where a saved file puts obstacles.
  Play("click_widget Add box\nframes 2\n");
  ASSERT_EQ(m_editor->Scenario().obstacles.size(), 9u);
  EXPECT_FALSE(m_editor->Scenario().obstacles[7].agent);
  EXPECT_TRUE(m_editor->Scenario().obstacles[8].agent);
  // The agent dragged 30 pixels right moves its start 30 / ppm metres; its goal stays.
  const engine::Vec2 at = Screen(agent.agent->start);
  Play("drag left " + Text(at.x, at.y) + " " + Text(at.x + 30, at.y) + "\nframes 2\n");
  // Its inspector: blind to the robot now.
  Play("click_widget sees robot\nframes 2\n");
  const game::Scenario saved = SaveAndLoad();
  ASSERT_EQ(saved.obstacles.size(), 9u);
  ASSERT_TRUE(saved.obstacles[8].agent);
  const game::AgentSpec& walked = *saved.obstacles[8].agent;
  EXPECT_NEAR(walked.start.x - agent.agent->start.x, 30.0 / m_editor->View().pixelsPerMetre, 1e-9);
  EXPECT_NEAR(walked.start.y, agent.agent->start.y, 1e-9);
  EXPECT_EQ(walked.goals, agent.agent->goals);
  EXPECT_FALSE(walked.seesRobot);
  // The scene's planners now extrapolate: the agent reacts.
  EXPECT_EQ(saved.planner.Choice("planner.dbug0.prediction"), "constant_velocity");
  // Undo: sees the robot again, then back where it was.
  Play("key ctrl+Z\nframes 1\n");
  EXPECT_TRUE(m_editor->Scenario().obstacles[8].agent->seesRobot);
  Play("key ctrl+Z\nframes 1\n");
  EXPECT_EQ(m_editor->Scenario().obstacles[8].agent->start, agent.agent->start);
}

TEST_F(EditorTest, EveryRobotIsShownWhereTheRunPutsItAndItsStartAndGoalAreEdited) {
  editor::EditorOptions options;
  options.scenarioPath = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/two_robots.yaml";
  options.frameSeconds = 1.0 / 60.0;
  m_editor.reset();  // one window at a time
  m_editor = std::make_unique<editor::Editor>(options);
  m_editor->Frame();
  // At 3 s robot 2 is drawn in its colour where a headless run puts it.
  ScrubTo("3");
  game::Scenario scenario = game::LoadScenario(*options.scenarioPath);
  engine::Pose2 second;
  game::RunScenario(scenario, m_editor->Planner(), m_editor->Seed(),
                    [&](game::Simulation& simulation, engine::Entity) {
                      if (simulation.TickCount() == 100) {
                        second = simulation.Robot(simulation.Robots()[1]).pose;
                      }
                    });
  const engine::Image shot = m_editor->Window().Screenshot();
  const engine::Vec2 below =
      Screen(second.Position()) + engine::Vec2{0, 0.04 * m_editor->View().pixelsPerMetre};
  EXPECT_EQ(shot.At(static_cast<int>(below.x), static_cast<int>(below.y)),
            (engine::Colour{110, 50, 170, 255}));
  // Its goal dragged 20 pixels down moves 20 / ppm metres, and is saved.
  const engine::Vec2 goal = Screen(scenario.otherRobots[0].goal.position);
  Play("drag left " + Text(goal.x, goal.y) + " " + Text(goal.x, goal.y + 20) + "\nframes 2\n");
  const game::Scenario saved = SaveAndLoad();
  ASSERT_EQ(saved.otherRobots.size(), 1u);
  EXPECT_NEAR(saved.otherRobots[0].goal.position.y - scenario.otherRobots[0].goal.position.y,
              -20.0 / m_editor->View().pixelsPerMetre, 1e-9);
  EXPECT_EQ(saved.otherRobots[0].robot.start, scenario.otherRobots[0].robot.start);
  EXPECT_EQ(saved.otherRobots[0].planner, std::optional<std::string>("dbug0"));
  // A third robot, then undone.
  Play("click_widget Add robot\nframes 2\n");
  EXPECT_EQ(m_editor->Scenario().otherRobots.size(), 2u);
  Play("key ctrl+Z\nframes 1\n");
  EXPECT_EQ(m_editor->Scenario().otherRobots.size(), 1u);
}

// A replayed person is drawn only while the recording has them: scrubbing before they appear
// shows no one where they will be, and later shows them where their track has them then.
TEST_F(EditorTest, ScrubbingShowsARecordedPersonOnlyWhileTheyAreThere) {
  const fs::path scene =
      fs::temp_directory_path() / ("dbugsim_editor_replay_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(scene) << "name: replay\nduration: 8\nrobot: {start: {x: 0, y: 0, theta: 0}}\n"
                          "goal: {x: 4, y: 0}\nobstacles: []\nagents:\n"
                          "  - {behaviour: replay, track: [[2, 1, 1], [6, 3, 1]]}\n";
  Reopen(scene);
  const auto shown = [&](engine::Vec2 at) { return Shows(at, {255, 127, 14, 255}); };
  ScrubTo("1");
  EXPECT_FALSE(shown({1, 1}));  // not there yet
  ScrubTo("4");
  EXPECT_TRUE(shown({2, 1}));  // halfway along their track
  EXPECT_FALSE(shown({1, 1}));
  ScrubTo("7");
  EXPECT_FALSE(shown({3, 1}));  // gone after their last sample
}

TEST_F(EditorTest, TheGlobalPathAndTheSubGoalAreDrawnLive) {
  const std::string path = std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/navigation/u_trap.yaml";
  game::Scenario scenario = game::LoadScenario(path);
  ASSERT_FALSE(game::AssignSetting("planner.navigation.global_planner", "astar", scenario.planner));
  const fs::path scene =
      fs::temp_directory_path() / ("dbugsim_editor_nav_" + std::to_string(::getpid()) + ".yaml");
  game::SaveScenario(scenario, scene.string());
  Reopen(scene);
  // The path the run starts with, as the layer plans it headless.
  game::Navigator navigator(scenario, game::NavigationConfigFrom(scenario.planner),
                            scenario.robot.radius, scenario.robot.start.Position(),
                            scenario.goal.position);
  ASSERT_TRUE(navigator.Plan(scenario.robot.start.Position()));
  const auto& points = navigator.Path();
  std::size_t longest = 1;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (engine::Distance(points[k - 1], points[k]) >
        engine::Distance(points[longest - 1], points[longest])) {
      longest = k;
    }
  }
  const auto drawn = [&](engine::Vec2 at) { return Shows(at, game::palette::kGlobalPath); };
  EXPECT_TRUE(drawn(0.5 * (points[longest - 1] + points[longest])));
  const auto subGoal = navigator.SubGoal(scenario.robot.start.Position());
  ASSERT_TRUE(subGoal);
  EXPECT_TRUE(drawn(*subGoal));
  // Off the path, the background.
  EXPECT_FALSE(drawn({5.0, -2.5}));
}

}  // namespace
