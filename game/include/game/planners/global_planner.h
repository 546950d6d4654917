// Global planning on the static geometry: a grid of the robot's configuration space (every shape
// grown by the robot's radius and a margin) searched by 8-connected A* with the octile heuristic
// (Hart, Nilsson and Raphael 1968) or by Lazy Theta* for any-angle paths (Nash, Koenig and Tovey
// 2010), and the exact check of the path found. Knows shapes, not scenarios: the navigation layer
// (game/world/navigation.h) says what is static.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"

namespace game {

/// How a path is searched for on the grid.
enum class GridSearch {
  AStar,      ///< 8-connected, through cell centres: the shortest such path
  ThetaStar,  ///< Lazy Theta*: any-angle, straight wherever the grid gives line of sight
};

/// A shape where it stands, for the grid and the exact check.
struct PlacedShape {
  const engine::Shape* shape = nullptr;
  engine::Pose2 pose;
};

/// The configuration space on a grid. Cell (i, j) spans origin + h [i, i + 1] x [j, j + 1]. A
/// cell is Blocked if its centre is nearer a shape's surface than radius + h / sqrt 2, in the
/// Margin if nearer than that plus the margin, Free otherwise. Any point of a cell is within
/// h / sqrt 2 of its centre and surface distance is 1-Lipschitz, so a path that only crosses
/// cells that are not Blocked keeps the robot's disc clear of every shape stamped: that is why a
/// path on the grid is safe, not only likely to be. A Margin cell has a level from 1 (at the
/// margin's outer edge) to kMarginLevels (next to Blocked cells), linear in the distance, which
/// makes it dearer to cross (as Nav2's inflation layer grades its costs).
class NavigationGrid {
 public:
  enum class Cell : std::uint8_t { Free, Margin, Blocked };
  static constexpr std::uint8_t kMarginLevels = 254;
  static constexpr std::uint8_t kBlocked = 255;

  NavigationGrid(engine::Vec2 origin, std::size_t width, std::size_t height, double resolution,
                 double radius, double margin);

  /// Marks the cells the shape at pose blocks or puts in the margin (never lowering a cell).
  void Stamp(const engine::Shape& shape, const engine::Pose2& pose);

  std::size_t Width() const { return m_width; }
  std::size_t Height() const { return m_height; }
  double Resolution() const { return m_resolution; }
  engine::Vec2 Origin() const { return m_origin; }
  double Radius() const { return m_radius; }
  double Margin() const { return m_margin; }
  Cell At(std::size_t i, std::size_t j) const { return At(j * m_width + i); }
  Cell At(std::size_t index) const {
    const std::uint8_t level = m_levels[index];
    return level == 0 ? Cell::Free : level == kBlocked ? Cell::Blocked : Cell::Margin;
  }
  /// 0 Free, 1 to kMarginLevels in the margin, kBlocked.
  std::uint8_t Level(std::size_t index) const { return m_levels[index]; }
  /// The cell holding a point, as an index j * width + i, if the grid does.
  bool Holds(engine::Vec2 point) const;
  std::size_t IndexOf(engine::Vec2 point) const;
  engine::Vec2 Centre(std::size_t index) const;
  /// True if no cell the segment from a to b passes through is Blocked but a's own (outside the
  /// grid nothing is): then a disc of the radius moving along it from a's cell on touches
  /// nothing stamped. a's cell is left out so that a robot near a wall can still see its way on.
  bool Clear(engine::Vec2 a, engine::Vec2 b) const;

 private:
  engine::Vec2 m_origin;
  std::size_t m_width, m_height;
  double m_resolution, m_radius, m_margin;
  std::vector<std::uint8_t> m_levels;
};

/// The length of the polyline through points in order, m.
double PolylineLength(std::span<const engine::Vec2> points);

/// The outcome of a search: the path from start to goal (both exact, cell centres between, every
/// point where it turns), or why there is none.
struct GridPlan {
  std::vector<engine::Vec2> path;  ///< empty if there is no path
  std::string problem;             ///< why not, for the user
  std::size_t expanded = 0;        ///< cells taken off the open list
  double Length() const { return PolylineLength(path); }
};

/// Reusable memory of searches on grids of one size, so that replanning allocates nothing.
class GridSearchSpace {
 public:
  struct Node {
    double g = 0.0;
    std::uint32_t parent = 0;
    /// 2 s if open in search s, 2 s + 1 if closed in it; anything less: not seen in it.
    std::uint32_t tag = 0;
  };
  std::vector<Node> nodes;
  std::uint32_t search = 0;
};

/// How a search weighs the grid.
struct SearchOptions {
  GridSearch search = GridSearch::AStar;
  /// A metre through a Margin cell of the deepest level costs 1 + marginCost metres (a level l
  /// one 1 + marginCost l / kMarginLevels): the path keeps the margin where there is room and
  /// crosses it where there is none (a door narrower than the margin on either side).
  double marginCost = 1.0;
};

/// Searches the grid for the cheapest path from start to goal and checks it against the exact
/// shapes the grid was stamped with. No Blocked cell is crossed but the start's and the goal's
/// own (a robot that starts or ends near a wall must leave or reach it).
GridPlan SearchGrid(const NavigationGrid& grid, std::span<const PlacedShape> shapes,
                    engine::Vec2 start, engine::Vec2 goal, const SearchOptions& options,
                    GridSearchSpace& space);

/// The first segment of path (index k: from point k to k + 1) on which a disc of radius touches
/// one of shapes (engine::SweptGap), or path.size() if none does: the exact check of a plan.
std::size_t FirstTouchingSegment(std::span<const engine::Vec2> path, double radius,
                                 std::span<const PlacedShape> shapes);

}  // namespace game
