// The one scene renderer: a scene and a moment of its run drawn in metres on a small drawing
// interface, which the pictures (figures, frames, GIFs, the benchmark's worst episodes) implement
// on an offscreen engine::Canvas and the editor on ImGui's draw list. Obstacles red, agents
// orange, goal green, robot black, the start of the path blue, the path so far grey (method §5,
// Figures 2-4).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "engine/canvas.h"
#include "engine/geometry.h"
#include "game/robot/brain.h"
#include "game/scenario/scenario.h"

namespace game {

/// Colours of the scene (method §5, Figures 2-4).
namespace palette {
inline constexpr engine::Colour kBackground{255, 255, 255};
inline constexpr engine::Colour kObstacle{214, 39, 40};
inline constexpr engine::Colour kAgent{255, 127, 14};        ///< a pedestrian (`agents:`)
inline constexpr engine::Colour kAgentTrail{255, 200, 150};  ///< where one walked lately
inline constexpr engine::Colour kWall{90, 90, 90};           ///< a map's occupied cells
inline constexpr engine::Colour kBeam{120, 170, 255};        ///< a lidar beam to its hit
inline constexpr engine::Colour kBeamMiss{215, 230, 255};    ///< a beam that met nothing
inline constexpr engine::Colour kGoal{44, 160, 44};
inline constexpr engine::Colour kRobot{0, 0, 0};
inline constexpr engine::Colour kOtherRobot{110, 50, 170};  ///< robots after the first
inline constexpr engine::Colour kStart{31, 90, 220};
inline constexpr engine::Colour kGlobalPath{0, 170, 170};  ///< the global planner's path, sub-goal
inline constexpr engine::Colour kPath{110, 110, 110};
inline constexpr engine::Colour kAxis{60, 60, 60};
inline constexpr engine::Colour kGrid{225, 225, 225};
inline constexpr engine::Colour kText{20, 20, 20};
}  // namespace palette

/// Where a scene is drawn: positions and radii in metres, line widths in pixels of the output.
/// A brain draws what it thinks on the same interface (BrainCanvas: paths and circle outlines).
class SceneCanvas : public BrainCanvas {
 public:
  virtual void FillCircle(engine::Vec2 centre, double radius, engine::Colour colour) = 0;
  /// A filled convex polygon (its vertices in order, either direction).
  virtual void FillConvex(std::span<const engine::Vec2> vertices, engine::Colour colour) = 0;
  virtual void Line(engine::Vec2 from, engine::Vec2 to, double widthPixels,
                    engine::Colour colour) = 0;
  /// Where a point of the plane lands on the output, in pixels.
  virtual engine::Vec2 ToPixel(engine::Vec2 metres) const = 0;
  virtual double PixelsPerMetre() const = 0;
};

/// One moment of a run.
struct SceneState {
  double time = 0.0;
  engine::Pose2 robot;
  std::span<const engine::Vec2> path;    ///< the robot's positions from the start to now
  std::vector<engine::Pose2> obstacles;  ///< scenario order
  /// Per obstacle, whether it is in the world now (a recorded person is not before they appear
  /// or after they leave); empty: every one is.
  std::vector<bool> present;
  /// Per obstacle, where an agent was over the last seconds to now (kTrailSeconds), drawn as a
  /// trail behind it; empty, or empty for an obstacle: none.
  std::vector<std::vector<engine::Vec2>> trails;
  std::span<const double> scan;       ///< the lidar's ranges by beam, if it has one
  std::vector<engine::Pose2> others;  ///< the other robots (scenario.otherRobots order)
  std::vector<std::span<const engine::Vec2>> otherPaths;  ///< theirs, from the start to now
  /// With a global planner (planner.navigation): the robot's path now, and the sub-goal its
  /// brain was given; empty and none without one.
  std::span<const engine::Vec2> globalPath;
  std::optional<engine::Vec2> subGoal;
};

/// How far back an agent's trail goes in pictures of a recording, s.
inline constexpr double kTrailSeconds = 4.0;

/// True if obstacle k is in the world at state (SceneState::present).
inline bool PresentIn(const SceneState& state, std::size_t k) {
  return k >= state.present.size() || state.present[k];
}

/// Where the robots' starts and goals are drawn: the scenario's (MarksOf), or where the editor
/// is dragging one.
struct SceneMarks {
  engine::Vec2 start, goal;
  std::vector<engine::Vec2> otherStarts, otherGoals;  ///< scenario.otherRobots order
};
SceneMarks MarksOf(const Scenario& scenario);

/// What a caller draws between the layers of a scene (the editor: trajectories, selections,
/// what the planner thinks); either may be empty.
struct SceneLayers {
  std::function<void(SceneCanvas&)> underObstacles;  ///< over the map, goals, starts and paths
  std::function<void(SceneCanvas&)> underRobots;     ///< over the obstacles and lidar beams
};

/// Draws the scene at state: the map, the goals, the paths so far and the starts, the obstacles
/// and agents, the lidar's beams, then the other robots and the robot, each with its heading as
/// a white tick from its centre to its rim.
void DrawScene(SceneCanvas& canvas, const Scenario& scenario, const SceneMarks& marks,
               const SceneState& state, const SceneLayers& layers = {});

/// Where lidar beam i of a robot at pose ends: at its hit, or at the lidar's range if none.
struct LidarBeam {
  engine::Vec2 end;
  bool hit = false;
};
LidarBeam BeamOf(const LidarSpec& lidar, const engine::Pose2& robot, int i, double range);

/// The convex pieces of a shape at pose, in world coordinates, for drawing (a circle has none).
std::vector<std::vector<engine::Vec2>> WorldParts(const engine::Shape& shape,
                                                  const engine::Pose2& pose);

}  // namespace game
