// `corridor`: a straight corridor between two walls, the robot going from one end to the
// other among pedestrians walking their lanes both ways, back and forth. They follow
// waypoints and do not react (reactive agents are another issue).
#include "engine/decimal.h"
#include "engine/math.h"
#include "game/core/settings_table.h"
#include "game/generators/generator.h"

namespace game {
namespace {

struct Corridor {
  double length = 12.0;  ///< m
  double width = 2.0;    ///< m, between the walls' inner faces
  int pedestrians = 6;
  double radius = 0.25;                   ///< m
  double speedMin = 0.6, speedMax = 1.2;  ///< m/s
  double duration = 40.0;                 ///< s
};

using C = Corridor;
const ParameterTable<C> kParameters({
    bind::Real<C>("length", &C::length, 3.0, 100.0, "the corridor's length, m"),
    bind::Real<C>("width", &C::width, 0.8, 20.0, "between the walls' inner faces, m"),
    bind::Integer<C>("pedestrians", &C::pedestrians, 0, 100, "how many walk it"),
    bind::Real<C>("radius", &C::radius, 0.05, 1.0, "a pedestrian's radius, m"),
    bind::Real<C>("speed_min", &C::speedMin, 0.05, 5.0, "the slowest walking speed, m/s"),
    bind::Real<C>("speed_max", &C::speedMax, 0.05, 5.0, "the fastest walking speed, m/s"),
    bind::Real<C>("duration", &C::duration, 1.0, 600.0, "the scenario's duration, s"),
});

Scenario Make(const ParameterValues& parameters, Random& random, int index) {
  const Corridor p = kParameters.Read(parameters);
  const double length = p.length, width = p.width;
  const double radius = p.radius;
  const double slow = p.speedMin, fast = p.speedMax;
  const int count = p.pedestrians;
  const double half = width / 2;
  if (slow > fast) {
    throw GeneratorError("speed_min (" + engine::ShortestDecimal(slow) +
                         ") is more than speed_max (" + engine::ShortestDecimal(fast) + ")");
  }
  if (half - radius - 0.05 < 0.0) {
    throw GeneratorError("pedestrians of radius " + engine::ShortestDecimal(radius) +
                         " m do not fit a corridor " + engine::ShortestDecimal(width) + " m wide");
  }
  const engine::Vec2 start{0.5, 0.0};
  Scenario scene = LimitedRobotScene("corridor-" + std::to_string(index + 1), p.duration, start,
                                     {length - 0.5, 0.0});
  // The walls, their inner faces at +-width / 2.
  for (const double side : {1.0, -1.0}) {
    const double y = side * (half + 0.05);
    scene.obstacles.push_back(
        ObstacleOf(WallSpec{{0.0, y}, {length, y}, 0.1}, Trajectory(engine::Pose2{})));
  }
  // Pedestrians where none touches another or the robot at the start; each is drawn again
  // until it fits (the ends of the corridor keep them off the robot's start).
  std::vector<engine::Vec2> placed;
  const double lane = half - radius - 0.05;
  for (int k = 0; k < count; ++k) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const engine::Vec2 at{random.Uniform(0.3, length - 0.3), random.Uniform(-lane, lane)};
      const bool rightward = random.Uniform01() < 0.5;
      const double speed = random.Uniform(slow, fast);
      bool fits = engine::Distance(at, start) >= radius + 0.075 + 0.3;
      for (const engine::Vec2 other : placed) {
        fits = fits && engine::Distance(at, other) >= 2 * radius + 0.1;
      }
      if (!fits) continue;
      placed.push_back(at);
      const double near = rightward ? length - 0.3 : 0.3;
      const double far = rightward ? 0.3 : length - 0.3;
      WaypointPath path;
      path.points = {at, {near, at.y}, {far, at.y}};
      path.speed = speed;
      path.mode = WaypointPath::Mode::Loop;
      scene.obstacles.push_back(ObstacleOf(CircleSpec{radius}, Trajectory(std::move(path))));
      break;
    }
  }
  return scene;
}

[[maybe_unused]] const bool kRegistered = RegisterGenerator({
    "corridor",
    "a corridor between two walls with pedestrians walking their lanes both ways",
    kParameters.Specs(),
    Make,
});

}  // namespace
}  // namespace game
