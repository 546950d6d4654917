// The navigation layer (`planner.navigation`): a global planner on a scene's static geometry whose
// path every local planner follows, given a sub-goal on it instead of the goal (as ROS's
// move_base and Nav2 pair a global planner with a controller), and replanning when the path is
// blocked or the robot strays from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry.h"
#include "game/core/settings.h"
#include "game/planners/global_planner.h"

namespace game {

struct Scenario;  // game/scenario/scenario.h

/// `planner.navigation`: whether there is a global planner and how it is followed.
struct NavigationConfig {
  enum class Planner { None, AStar, ThetaStar };
  Planner planner = Planner::None;
  double resolution = 0.05;  ///< m, the planning grid's cell side
  /// m, the margin beyond the robot's radius the path keeps: Nav2's inflation layer default
  /// (inflation_radius 0.55 m from an obstacle) less Nav2's default robot_radius (0.1 m)
  double inflation = 0.45;
  double marginCost = 1.0;     ///< a metre at the margin's inner edge costs this much more
  double lookahead = 1.0;      ///< m along the path from the robot to its sub-goal
  double replanPeriod = 1.0;   ///< s between checks that the path is clear; 0: never
  double strayDistance = 1.0;  ///< m from the path beyond which it is planned anew

  bool On() const { return planner != Planner::None; }
};

/// The navigation settings of a scenario's planner section.
NavigationConfig NavigationConfigFrom(const PlannerSettings& settings);

/// A shape that never moves and where it stands.
struct StaticShape {
  engine::Shape shape;
  engine::Pose2 pose;
};

/// What a global planner plans around: the shapes that never move (obstacles that stand and are
/// not agents, in scenario order, then the map; a map's cells are shared, not copied).
std::vector<StaticShape> StaticShapes(const Scenario& scenario);

/// Below this speed, m/s, a moving obstacle or robot that lies on the path blocks it (one that
/// walks on is the local planner's to avoid; one that stands may stand for good).
inline constexpr double kStandingSpeed = 0.05;

/// At most this many cells in a planning grid (16 bytes each while searching).
inline constexpr std::size_t kMaxNavigationCells = std::size_t{1} << 22;

/// How many cells the grid of a Navigator built with these arguments would have (it refuses
/// more than kMaxNavigationCells).
double NavigationCells(const Scenario& scenario, const NavigationConfig& config, double radius,
                       engine::Vec2 start, engine::Vec2 goal);

/// What is wrong with the scenario's planner.navigation for any of its robots, or nullopt: a
/// planning grid above kMaxNavigationCells, said as Navigator would say it, so that a run or a
/// benchmark is refused before it starts.
std::optional<std::string> NavigationProblem(const Scenario& scenario);

/// A path a plan found and the first state whose sub-goal is on it (0: planned on the start;
/// k + 1: planned on state k, during tick k + 1).
struct PlannedPath {
  std::uint64_t tick = 0;
  std::vector<engine::Vec2> path;
};

/// One robot's global path and where along it the robot has got to.
class Navigator {
 public:
  /// The grid over the scenario's static geometry, grown by the robot's radius and the config's
  /// inflation, covering the start, the goal and every static shape with room to go round them.
  /// Throws engine::InputError naming the scenario's file for a grid above kMaxNavigationCells.
  Navigator(const Scenario& scenario, const NavigationConfig& config, double radius,
            engine::Vec2 start, engine::Vec2 goal);
  // m_static points into m_shapes: a move keeps them where they are, a copy would not.
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;
  Navigator(Navigator&&) = default;
  Navigator& operator=(Navigator&&) = default;

  /// Plans from `from` to the goal around the static shapes and the extra ones given (what
  /// stands on the path now); `from` is the first state it is followed in (PlannedPath::tick).
  /// On success the path is replaced (and
  /// kept in History()) and progress starts at its beginning; otherwise the old path is kept
  /// and Problem() says why.
  bool Plan(engine::Vec2 from, std::span<const PlacedShape> standing = {}, std::uint64_t tick = 0);

  /// The sub-goal of a robot at position: the point `lookahead` along the path beyond the point
  /// of it nearest the robot (searched no farther than that ahead of the last, so that progress
  /// never jumps to where the path comes back), the goal itself once that is within lookahead;
  /// brought back along the path, a cell at a time, until the straight way from the robot to it
  /// crosses no Blocked cell (so that the way round a corner is not cut through the corner);
  /// none if not even the nearest point is in sight (the robot has lost its path: plan anew).
  std::optional<engine::Vec2> SubGoal(engine::Vec2 position);

  /// The point of the path the robot has got to.
  engine::Vec2 Progress() const { return m_progress; }

  /// How far position is from the path where the robot has got to on it.
  double Deviation(engine::Vec2 position) const;

  /// True if what is left of the path passes through one of the shapes (for a disc of the
  /// robot's radius).
  bool Blocked(std::span<const PlacedShape> standing) const;

  const std::vector<engine::Vec2>& Path() const { return m_path; }
  const NavigationGrid& Grid() const { return m_grid; }
  /// Plans that found a path, the first included.
  std::uint64_t Plans() const { return m_history.size(); }
  /// Every path found, in order.
  const std::vector<PlannedPath>& History() const { return m_history; }
  /// Wall-clock time of every plan, found or not, s (not deterministic: never recorded).
  const std::vector<double>& PlanningTimes() const { return m_times; }
  /// Why the last plan found no path; empty if it did.
  const std::string& Problem() const { return m_problem; }

 private:
  engine::Vec2 Along(double distance) const;  // that far along the path from the progress point

  NavigationConfig m_config;
  double m_radius;
  engine::Vec2 m_goal;
  std::vector<StaticShape> m_shapes;
  std::vector<PlacedShape> m_static;
  NavigationGrid m_grid;
  GridSearchSpace m_space;
  std::vector<engine::Vec2> m_path;
  std::size_t m_segment = 0;  // the segment the robot's progress point is on
  engine::Vec2 m_progress;    // that point
  std::vector<PlannedPath> m_history;
  std::vector<double> m_times;
  std::string m_problem;
};

}  // namespace game
