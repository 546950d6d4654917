// `random_field`: circles, boxes and walls scattered over a field until they cover a given
// fraction of it, some of them walking back and forth, between a start on its left and a goal
// on its right that stay free and connected: a path exists inside the field on which the
// robot keeps 5 cm from every standing obstacle (checked on a 5 cm grid, each standing
// obstacle that would cut it drawn again). With `detour_walls` the field is also a walled hall
// crossed by that many walls, each with a gap at one end, so that the way to the goal winds
// (issue 27: scenes that a planner steering for the goal cannot cross).
#include <algorithm>
#include <deque>
#include <numbers>

#include "engine/decimal.h"
#include "engine/geometry.h"
#include "game/core/settings_table.h"
#include "game/generators/generator.h"
#include "game/scenario/scenario.h"

namespace game {
namespace {

constexpr double kRobotRadius = 0.075;  // the paper's robot (axle_length / 2)
constexpr double kCell = 0.05;          // m, the connectivity grid
constexpr double kClearance = 0.05;     // m kept from standing obstacles on the path
constexpr int kMaxDraws = 2000;         // obstacles drawn at most, kept or not
constexpr int kMaxPlaced = 500;         // obstacles kept at most
constexpr std::pair<int, int> kSteps[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
constexpr double kDetourGap = 0.8;  // m, the gap a detour wall leaves at one end
constexpr double kWallThickness = 0.1;

// Which grid cells a standing robot overlaps shapes in (with the clearance), and whether the
// start's cell still reaches the goal's through free cells.
class Field {
 public:
  Field(double width, double height, engine::Vec2 start, engine::Vec2 goal)
      : m_columns(static_cast<int>(std::ceil(width / kCell))),
        m_rows(static_cast<int>(std::ceil(height / kCell))),
        m_blocked(static_cast<std::size_t>(m_columns * m_rows), 0),
        m_start(Index(start)),
        m_goal(Index(goal)) {}

  // Blocks the cells the shape reaches (only those near it are looked at); returns them so
  // they can be freed again, and in `touches` whether they meet cells blocked before or the
  // field's border: only then can they cut the start from the goal (a convex blob alone
  // inside the field cannot).
  std::vector<std::size_t> Block(const engine::Shape& shape, const engine::Pose2& pose,
                                 bool& touches) {
    std::vector<std::size_t> cells;
    touches = false;
    const double reach = engine::BoundingRadius(shape) + kRobotRadius + kClearance + kCell;
    const int i0 = std::max(0, static_cast<int>((pose.x - reach) / kCell) - 1);
    const int i1 = std::min(m_columns - 1, static_cast<int>((pose.x + reach) / kCell) + 1);
    const int j0 = std::max(0, static_cast<int>((pose.y - reach) / kCell) - 1);
    const int j1 = std::min(m_rows - 1, static_cast<int>((pose.y + reach) / kCell) + 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const engine::Vec2 c{(i + 0.5) * kCell, (j + 0.5) * kCell};
        const std::size_t k = static_cast<std::size_t>(j * m_columns + i);
        if (m_blocked[k] || engine::Distance(c, pose.Position()) > reach) continue;
        if (engine::ShapeDistance(c, kRobotRadius, shape, pose, engine::DistanceMode::Surface) <
            kClearance) {
          cells.push_back(k);
        }
      }
    }
    for (const std::size_t k : cells) m_blocked[k] = 2;  // new
    for (const std::size_t k : cells) {
      const int i = static_cast<int>(k) % m_columns, j = static_cast<int>(k) / m_columns;
      if (i == 0 || j == 0 || i == m_columns - 1 || j == m_rows - 1) touches = true;
      for (const auto& [di, dj] : kSteps) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < m_columns && b < m_rows &&
            m_blocked[static_cast<std::size_t>(b * m_columns + a)] == 1) {
          touches = true;
        }
      }
    }
    for (const std::size_t k : cells) m_blocked[k] = 1;
    return cells;
  }
  void Free(const std::vector<std::size_t>& cells) {
    for (const std::size_t k : cells) m_blocked[k] = 0;
  }
  bool Connected() const {
    if (m_blocked[m_start] || m_blocked[m_goal]) return false;
    std::vector<char> seen(m_blocked.size(), 0);
    std::deque<std::size_t> open = {m_start};
    seen[m_start] = 1;
    while (!open.empty()) {
      const std::size_t k = open.front();
      open.pop_front();
      if (k == m_goal) return true;
      const int i = static_cast<int>(k) % m_columns, j = static_cast<int>(k) / m_columns;
      for (const auto& [di, dj] : kSteps) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= m_columns || b >= m_rows) continue;
        const std::size_t n = static_cast<std::size_t>(b * m_columns + a);
        if (!seen[n] && !m_blocked[n]) {
          seen[n] = 1;
          open.push_back(n);
        }
      }
    }
    return false;
  }

 private:
  std::size_t Index(engine::Vec2 p) const {
    const int i = std::clamp(static_cast<int>(p.x / kCell), 0, m_columns - 1);
    const int j = std::clamp(static_cast<int>(p.y / kCell), 0, m_rows - 1);
    return static_cast<std::size_t>(j * m_columns + i);
  }
  int m_columns, m_rows;
  std::vector<char> m_blocked;
  std::size_t m_start, m_goal;
};

struct RandomField {
  double width = 8.0, height = 6.0;  ///< m
  double density = 0.08;             ///< fraction of the field covered
  double moving = 0.5;               ///< chance that a circle or a box walks
  double speedMax = 0.8;             ///< m/s
  double duration = 30.0;            ///< s
  int detourWalls = 0;               ///< walls across the hall, each with a gap at one end
};

using F = RandomField;
const ParameterTable<F> kParameters({
    bind::Real<F>("width", &F::width, 2.0, 30.0, "the field's width (x), m"),
    bind::Real<F>("height", &F::height, 1.0, 30.0, "the field's height (y), m"),
    bind::Real<F>("density", &F::density, 0.0, 0.5, "the fraction of the field obstacles cover"),
    bind::Real<F>("moving", &F::moving, 0.0, 1.0, "the chance that a circle or a box walks"),
    bind::Real<F>("speed_max", &F::speedMax, 0.2, 5.0, "the fastest walking speed, m/s"),
    bind::Real<F>("duration", &F::duration, 1.0, 300.0, "the scenario's duration, s"),
    // Came after fields were first drawn: at its default a field's description is the old one.
    bind::AddedLater(bind::Integer<F>(
        "detour_walls", &F::detourWalls, 0, 20,
        "walls across the field, evenly spaced between start and goal, each leaving a 0.8 m gap "
        "at one end (which, drawn at random), the field walled along its long sides: the way "
        "winds (0: none, the field open)")),
});

Scenario Make(const ParameterValues& parameters, Random& random, int index) {
  const RandomField p = kParameters.Read(parameters);
  const double width = p.width, height = p.height;
  const double density = p.density, moving = p.moving;
  const double speedMax = p.speedMax;
  const engine::Vec2 start{0.5, height / 2}, goal{width - 0.5, height / 2};
  Field field(width, height, start, goal);
  Scenario scene =
      LimitedRobotScene("random_field-" + std::to_string(index + 1), p.duration, start, goal);
  // The hall and its detour walls first, so that what is scattered keeps them crossable. None
  // are drawn without detour walls: the fields drawn before they existed are the same.
  const auto wall = [&](engine::Vec2 from, engine::Vec2 to) {
    ObstacleSpec obstacle =
        ObstacleOf(WallSpec{from, to, kWallThickness}, Trajectory(engine::Pose2{}));
    bool touches = false;
    field.Block(obstacle.shape, {}, touches);
    scene.obstacles.push_back(std::move(obstacle));
  };
  if (p.detourWalls > 0) {
    // Evenly between the start and the goal, and far enough apart for the robot to go along
    // between two of them (a way of 2 (radius + clearance) beside a wall's thickness, doubled).
    const double spacing = (goal.x - start.x) / (p.detourWalls + 1);
    const double least = 2.0 * (2.0 * (kRobotRadius + kClearance) + kWallThickness);
    if (spacing < least) {
      throw GeneratorError(std::to_string(p.detourWalls) + " detour walls in a field " +
                           engine::ShortestDecimal(width) + " m wide are " +
                           engine::ShortestDecimal(spacing) + " m apart; at least " +
                           engine::ShortestDecimal(least) +
                           " m are needed: fewer walls or a "
                           "wider field");
    }
    if (height < 2.0 * kDetourGap) {
      throw GeneratorError("detour walls need a field at least " +
                           engine::ShortestDecimal(2.0 * kDetourGap) + " m high");
    }
    wall({0.0, 0.0}, {width, 0.0});
    wall({0.0, height}, {width, height});
    for (int k = 1; k <= p.detourWalls; ++k) {
      const double x = start.x + spacing * k;
      const bool gapBelow = random.Below(2) == 0;
      wall({x, gapBelow ? kDetourGap : 0.0}, {x, gapBelow ? height : height - kDetourGap});
    }
  }
  double covered = 0.0;
  int placed = 0;
  for (int draw = 0; draw < kMaxDraws && placed < kMaxPlaced && covered < density * width * height;
       ++draw) {
    const int kind = static_cast<int>(random.Below(3));
    const engine::Vec2 at{random.Uniform(0.0, width), random.Uniform(0.0, height)};
    const double theta = random.Uniform(-std::numbers::pi, std::numbers::pi);
    ShapeSpec spec;
    double area = 0.0;
    engine::Pose2 pose{at.x, at.y, 0.0};
    if (kind == 0) {
      const double r = random.Uniform(0.1, 0.35);
      spec = CircleSpec{r};
      area = std::numbers::pi * r * r;
    } else if (kind == 1) {
      const double w = random.Uniform(0.2, 0.8), h = random.Uniform(0.2, 0.8);
      spec = BoxSpec{w, h};
      area = w * h;
      pose.theta = theta;
    } else {
      const double length = random.Uniform(0.5, 2.0);
      const engine::Vec2 to = at + length * engine::Vec2{std::cos(theta), std::sin(theta)};
      spec = WallSpec{at, to, 0.1};
      area = length * 0.1;
      pose = {};  // a wall is given in world coordinates
    }
    ObstacleSpec obstacle = ObstacleOf(spec, Trajectory(pose));
    const engine::Shape& shape = obstacle.shape;
    // Walls stand; a circle or a box walks with probability `moving`, to and fro.
    const bool walks = kind != 2 && random.Uniform01() < moving;
    const double keep = kRobotRadius + 0.1;  // from the start (and, standing, the goal)
    if (engine::ShapeDistance(start, keep, shape, pose, engine::DistanceMode::Surface) < 0.0) {
      continue;
    }
    if (walks) {
      const double heading = random.Uniform(-std::numbers::pi, std::numbers::pi);
      const engine::Vec2 to =
          at + random.Uniform(0.5, 2.0) * engine::Vec2{std::cos(heading), std::sin(heading)};
      WaypointPath path;
      path.points = {at, to};
      path.speed = random.Uniform(0.2, speedMax);
      path.mode = WaypointPath::Mode::PingPong;
      obstacle.motion = Trajectory(std::move(path));
    } else {
      if (engine::ShapeDistance(goal, keep, shape, pose, engine::DistanceMode::Surface) < 0.0) {
        continue;
      }
      bool touches = false;
      const std::vector<std::size_t> cells = field.Block(shape, pose, touches);
      if (touches && !field.Connected()) {
        field.Free(cells);
        continue;
      }
    }
    scene.obstacles.push_back(std::move(obstacle));
    covered += area;
    ++placed;
  }
  return scene;
}

[[maybe_unused]] const bool kRegistered = RegisterGenerator({
    "random_field",
    "circles, boxes and walls scattered over a field, some walking, around a free, connected "
    "start and goal",
    kParameters.Specs(),
    Make,
    // Each draw may block cells near it and search the whole grid once.
    [](const ParameterValues& parameters) {
      const RandomField p = kParameters.Read(parameters);
      return p.width / kCell * p.height / kCell * 2.0 * kMaxDraws;
    },
});

}  // namespace
}  // namespace game
