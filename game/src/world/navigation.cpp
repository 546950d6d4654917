// The navigation layer: its settings, the grid of a scene's static geometry, and following the
// path found on it.
#include "game/world/navigation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/decimal.h"
#include "engine/input_error.h"
#include "game/core/settings_table.h"
#include "game/scenario/scenario.h"

namespace game {

namespace {

using C = NavigationConfig;

// Every row added after recordings were first made, at a default that changes nothing (no
// global planner), so that every earlier recording reads as it was made.
std::vector<BoundSetting<C>> AddedLater(std::vector<BoundSetting<C>> rows) {
  for (BoundSetting<C>& row : rows) row = bind::AddedLater(std::move(row));
  return rows;
}

const SettingsTable<C> kNavigationSettings(
    "planner.navigation",
    AddedLater(
        {bind::Choice<C, C::Planner>(
             "global_planner", &C::planner,
             {{"none", C::Planner::None},
              {"astar", C::Planner::AStar},
              {"theta_star", C::Planner::ThetaStar}},
             "the global planner on the static geometry whose path the planner follows: none (the "
             "planner steers for the goal), 8-connected A* with the octile heuristic, or Lazy "
             "Theta* for any-angle paths (docs/planners.md)",
             "global-planner"),
         bind::Real<C>("resolution", &C::resolution, 1e-3, 10.0,
                       "side of the planning grid's cells, m", "", true),
         bind::Real<C>("inflation", &C::inflation, 0.0, 100.0,
                       "the margin beyond the robot's radius that the path keeps from static "
                       "obstacles where the way is wide enough, m"),
         bind::Real<C>("margin_cost", &C::marginCost, 0.0, 1e3,
                       "what a metre costs in the margin beyond its length, at the margin's inner "
                       "edge (falling linearly to 0 at its outer one): the path keeps the margin "
                       "where there is room and crosses it where there is none"),
         bind::Real<C>("lookahead", &C::lookahead, 1e-3, 1e3,
                       "distance along the path from the robot to the sub-goal it is given, m", "",
                       true),
         bind::Real<C>("replan_period", &C::replanPeriod, 0.0, 1e6,
                       "time between checks that the path ahead is clear of what stands on it, "
                       "s; 0: never checked"),
         bind::Real<C>("stray_distance", &C::strayDistance, 1e-3, 1e6,
                       "distance from the path beyond which it is planned anew from where the "
                       "robot is, m",
                       "", true)}),
    true);

// The world box of a shape at pose.
void GrowBox(const engine::Shape& shape, const engine::Pose2& pose, engine::Vec2& lo,
             engine::Vec2& hi) {
  const auto add = [&](engine::Vec2 local, double r) {
    const engine::Vec2 w = engine::ToWorld(local, pose);
    lo = {std::min(lo.x, w.x - r), std::min(lo.y, w.y - r)};
    hi = {std::max(hi.x, w.x + r), std::max(hi.y, w.y + r)};
  };
  if (const auto* circle = std::get_if<engine::CircleShape>(&shape)) {
    add({}, circle->radius);
  } else if (const auto* polygon = std::get_if<engine::PolygonShape>(&shape)) {
    for (const engine::Vec2 p : polygon->outline) add(p, 0.0);
  } else {
    const auto& grid = *std::get<engine::GridShape>(shape).grid;
    const double w = static_cast<double>(grid.Width()) * grid.Resolution();
    const double h = static_cast<double>(grid.Height()) * grid.Resolution();
    for (const engine::Vec2 corner : {engine::Vec2{0, 0}, {w, 0}, {0, h}, {w, h}}) add(corner, 0.0);
  }
}

// The box of the grid over everything static and the two ends, with room to go round what is at
// its edge: 1 m and two robot widths with their inflation.
struct GridExtent {
  engine::Vec2 lo;
  double width = 0.0, height = 0.0;  // cells
};

GridExtent ExtentOver(const NavigationConfig& config, double radius,
                      std::span<const PlacedShape> shapes, engine::Vec2 start, engine::Vec2 goal) {
  engine::Vec2 lo{std::min(start.x, goal.x), std::min(start.y, goal.y)};
  engine::Vec2 hi{std::max(start.x, goal.x), std::max(start.y, goal.y)};
  for (const PlacedShape& placed : shapes) GrowBox(*placed.shape, placed.pose, lo, hi);
  const double pad = 1.0 + 4.0 * (radius + config.inflation);
  lo = lo - engine::Vec2{pad, pad};
  hi = hi + engine::Vec2{pad, pad};
  const double h = config.resolution;
  return {lo, std::ceil((hi.x - lo.x) / h), std::ceil((hi.y - lo.y) / h)};
}

// The problem with a grid of that extent, if it has more than kMaxNavigationCells.
std::optional<std::string> TooManyCells(const GridExtent& extent, double h) {
  if (extent.width * extent.height <= static_cast<double>(kMaxNavigationCells)) return std::nullopt;
  return "planner.navigation: a planning grid of " + engine::ShortestDecimal(extent.width) + " x " +
         engine::ShortestDecimal(extent.height) + " cells of " + engine::ShortestDecimal(h) +
         " m would cover the scene; at most " + std::to_string(kMaxNavigationCells) +
         " cells: raise planner.navigation.resolution";
}

NavigationGrid GridOver(const Scenario& scenario, const NavigationConfig& config, double radius,
                        std::span<const PlacedShape> shapes, engine::Vec2 start,
                        engine::Vec2 goal) {
  const GridExtent extent = ExtentOver(config, radius, shapes, start, goal);
  const double h = config.resolution;
  if (const auto problem = TooManyCells(extent, h))
    throw engine::InputError(scenario.path, 0, 0, *problem);
  NavigationGrid grid(extent.lo, static_cast<std::size_t>(extent.width),
                      static_cast<std::size_t>(extent.height), h, radius, config.inflation);
  for (const PlacedShape& placed : shapes) grid.Stamp(*placed.shape, placed.pose);
  return grid;
}

std::vector<PlacedShape> Placed(const std::vector<StaticShape>& shapes) {
  std::vector<PlacedShape> placed;
  for (const StaticShape& s : shapes) placed.push_back({&s.shape, s.pose});
  return placed;
}

}  // namespace

double NavigationCells(const Scenario& scenario, const NavigationConfig& config, double radius,
                       engine::Vec2 start, engine::Vec2 goal) {
  const std::vector<StaticShape> shapes = StaticShapes(scenario);
  const GridExtent extent = ExtentOver(config, radius, Placed(shapes), start, goal);
  return extent.width * extent.height;
}

std::optional<std::string> NavigationProblem(const Scenario& scenario) {
  const NavigationConfig config = NavigationConfigFrom(scenario.planner);
  if (!config.On()) return std::nullopt;
  const std::vector<StaticShape> shapes = StaticShapes(scenario);
  const std::vector<PlacedShape> placed = Placed(shapes);
  const auto check = [&](const RobotSpec& robot, const GoalSpec& goal) {
    return TooManyCells(
        ExtentOver(config, robot.radius, placed, robot.start.Position(), goal.position),
        config.resolution);
  };
  if (auto problem = check(scenario.robot, scenario.goal)) return problem;
  for (const OtherRobot& other : scenario.otherRobots)
    if (auto problem = check(other.robot, other.goal)) return problem;
  return std::nullopt;
}

NavigationConfig NavigationConfigFrom(const PlannerSettings& settings) {
  return kNavigationSettings.Read(settings);
}

std::vector<StaticShape> StaticShapes(const Scenario& scenario) {
  std::vector<StaticShape> shapes;
  for (const ObstacleSpec& obstacle : scenario.obstacles) {
    if (!obstacle.Stands()) continue;
    shapes.push_back({obstacle.shape, obstacle.motion.Fixed()});
  }
  if (scenario.map) shapes.push_back({MapShape(*scenario.map), scenario.map->loaded.origin});
  return shapes;
}

Navigator::Navigator(const Scenario& scenario, const NavigationConfig& config, double radius,
                     engine::Vec2 start, engine::Vec2 goal)
    : m_config(config),
      m_radius(radius),
      m_goal(goal),
      m_shapes(StaticShapes(scenario)),
      m_static(Placed(m_shapes)),
      m_grid(GridOver(scenario, config, radius, m_static, start, goal)),
      m_progress(start) {}

bool Navigator::Plan(engine::Vec2 from, std::span<const PlacedShape> standing, std::uint64_t tick) {
  const auto began = std::chrono::steady_clock::now();
  GridPlan plan;
  SearchOptions search;
  search.search = m_config.planner == NavigationConfig::Planner::ThetaStar ? GridSearch::ThetaStar
                                                                           : GridSearch::AStar;
  search.marginCost = m_config.marginCost;
  if (standing.empty()) {
    plan = SearchGrid(m_grid, m_static, from, m_goal, search, m_space);
  } else {
    // What stands on the path now is avoided by this plan only: it may walk off.
    NavigationGrid grid = m_grid;
    std::vector<PlacedShape> shapes = m_static;
    for (const PlacedShape& placed : standing) {
      grid.Stamp(*placed.shape, placed.pose);
      shapes.push_back(placed);
    }
    plan = SearchGrid(grid, shapes, from, m_goal, search, m_space);
  }
  m_times.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
  m_problem = plan.problem;
  if (plan.path.empty()) return false;
  m_path = std::move(plan.path);
  m_segment = 0;
  m_progress = m_path.front();
  m_history.push_back({tick, m_path});
  return true;
}

std::optional<engine::Vec2> Navigator::SubGoal(engine::Vec2 position) {
  if (m_path.size() < 2) return m_goal;
  // The nearest point of the path to the robot, on the segments that begin within lookahead of
  // the progress point along the path.
  double best = INFINITY;
  double along = 0.0;
  for (std::size_t k = m_segment; k + 1 < m_path.size(); ++k) {
    const engine::Vec2 a = k == m_segment ? m_progress : m_path[k];
    const engine::Vec2 nearest = engine::NearestOnSegment(position, a, m_path[k + 1]);
    const double d = engine::Distance(position, nearest);
    if (d < best) {
      best = d;
      m_segment = k;
      m_progress = nearest;
    }
    along += engine::Distance(a, m_path[k + 1]);
    if (along > m_config.lookahead) break;
  }
  // lookahead further along from there, or nearer where the straight way to that point is not
  // clear of the static geometry (the way round a corner is not cut through it): the farthest
  // of the points a cell apart back along the path, down to the progress point, to which it is.
  const double step = m_grid.Resolution();
  for (double ahead = m_config.lookahead; ahead > -0.5 * step; ahead -= step) {
    const engine::Vec2 point = Along(std::max(ahead, 0.0));
    if (m_grid.Clear(position, point)) return point;
  }
  return std::nullopt;
}

engine::Vec2 Navigator::Along(double distance) const {
  double left = distance;
  engine::Vec2 at = m_progress;
  for (std::size_t k = m_segment; k + 1 < m_path.size(); ++k) {
    const double length = engine::Distance(at, m_path[k + 1]);
    if (length >= left) return length > 0.0 ? at + (left / length) * (m_path[k + 1] - at) : at;
    left -= length;
    at = m_path[k + 1];
  }
  return m_goal;
}

double Navigator::Deviation(engine::Vec2 position) const {
  if (m_path.size() < 2) return 0.0;
  return engine::Distance(position,
                          engine::NearestOnSegment(position, m_progress, m_path[m_segment + 1]));
}

bool Navigator::Blocked(std::span<const PlacedShape> standing) const {
  if (m_path.size() < 2 || standing.empty()) return false;
  std::vector<engine::Vec2> ahead = {m_progress};
  ahead.insert(ahead.end(), m_path.begin() + static_cast<std::ptrdiff_t>(m_segment + 1),
               m_path.end());
  return FirstTouchingSegment(ahead, m_radius, standing) < ahead.size();
}

}  // namespace game
