// An occupancy grid as exact geometry: the union of its occupied cells, merged into few
// rectangles, with distances, rays and segment distances to it in double precision.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/math.h"

namespace engine {

/// An axis-aligned rectangle, in metres.
struct Rect {
  double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
  friend bool operator==(const Rect&, const Rect&) = default;
};

/// Distance from a point to a rectangle (0 inside), and the rectangle's point nearest it.
double RectDistance(Vec2 point, const Rect& rect, Vec2* closest = nullptr);
/// Least distance between a segment and a rectangle (0 if they meet).
double SegmentRectDistance(Vec2 a, Vec2 b, const Rect& rect);

/// How many rectangles the cells equal to value (0 or 1) merge into, as OccupancyGrid merges
/// them (runs along rows, joined across rows where they line up), counted without building
/// them: what a grid will cost can be known before it is made.
std::size_t MergedRectangleCount(const std::vector<std::uint8_t>& cells, std::size_t width,
                                 std::size_t height, std::uint8_t value);

/// Rectangles in a bounding-volume hierarchy, for nearest queries in O(log n) on the usual
/// maps (branch and bound: a subtree is skipped once its box is no nearer than the best).
class RectTree {
 public:
  RectTree() = default;
  explicit RectTree(std::vector<Rect> rects);

  /// The least distance from a point to a rectangle, and that rectangle's nearest point;
  /// infinite if there are none. Exact (the least RectDistance over all of them) where it is
  /// less than below; otherwise below itself and closest untouched: the search then skips
  /// every subtree at least that far, which is what makes a bounded query cheap.
  double Nearest(Vec2 point, Vec2* closest = nullptr, double below = INFINITY) const;
  /// The least distance from a segment to a rectangle (0 if it meets one); infinite if none.
  double NearestToSegment(Vec2 a, Vec2 b) const;
  /// How far along the ray origin + t direction, t in [0, range], it first meets a rectangle
  /// (closed: grazing an edge counts); infinite if it meets none within range.
  double NearestAlongRay(Vec2 origin, Vec2 direction, double range) const;
  /// The least over the rectangles of the larger of the distances from a and from b; infinite
  /// if there are none.
  double NearestToBoth(Vec2 a, Vec2 b) const;
  /// Every rectangle within distance radius of the point (appended to out, in tree order).
  void Within(Vec2 point, double radius, std::vector<Rect>& out) const;
  std::span<const Rect> Rects() const { return m_rects; }

 private:
  struct Node {
    Rect box;
    std::uint32_t first = 0, count = 0;  ///< a leaf's rectangles; count 0 for an inner node
    std::uint32_t left = 0, right = 0;   ///< an inner node's children
  };
  std::uint32_t Build(std::uint32_t first, std::uint32_t count);
  template <class Distance>
  double Search(const Distance& distance, std::uint32_t* best, double below = INFINITY) const;

  std::vector<Rect> m_rects;
  std::vector<Node> m_nodes;
};

/// An occupancy grid: width x height cells of side `resolution`, cell (i, j) spanning
/// [i h, (i + 1) h] x [j h, (j + 1) h] in the grid's own frame, whose origin is the lower-left
/// corner of cell (0, 0) (row 0 is the bottom row). Everything outside the grid is free.
class OccupancyGrid {
 public:
  /// occupied: width * height flags, row by row from the bottom row.
  OccupancyGrid(std::size_t width, std::size_t height, double resolution,
                std::vector<std::uint8_t> occupied);

  std::size_t Width() const { return m_width; }
  std::size_t Height() const { return m_height; }
  double Resolution() const { return m_resolution; }
  bool Occupied(std::size_t i, std::size_t j) const { return m_cells[j * m_width + i] != 0; }
  std::size_t OccupiedCount() const { return m_occupiedCount; }

  /// The occupied cells merged into rectangles (runs along rows, joined across rows where they
  /// line up): they cover exactly the occupied cells, without overlap.
  std::span<const Rect> Rectangles() const { return m_occupied.Rects(); }
  /// The rectangles within distance radius of a point in the grid's frame (appended to out).
  void RectanglesNear(Vec2 local, double radius, std::vector<Rect>& out) const {
    m_occupied.Within(local, radius, out);
  }

  /// Signed distance from a point in the grid's frame to the occupied region: the distance to
  /// the nearest occupied cell outside it, minus the distance to the nearest free point inside
  /// it; closest receives the nearest point of the region's boundary. Exact where less than
  /// below; otherwise a value not less than it (closest then untouched), found faster.
  double SignedDistance(Vec2 local, Vec2* closest = nullptr, double below = INFINITY) const;
  /// How far along a ray (direction a unit vector, both in the grid's frame) it first enters an
  /// occupied cell, if within range; 0 if it starts in one.
  std::optional<double> RayDistance(Vec2 origin, Vec2 direction, double range) const;
  /// Least distance from a segment to the occupied region, 0 if it meets it.
  double SegmentDistance(Vec2 a, Vec2 b) const;
  /// At least the depth (distance to the free space, SignedDistance negated) of every point of
  /// the segment [a, b] that is inside the occupied region: the depth is the least of the
  /// distances to free rectangles and to the half-planes beyond the grid's sides, each convex,
  /// so on a segment each is largest at an end. Exact where one of them is nearest throughout.
  double DepthBound(Vec2 a, Vec2 b) const;
  /// Radius of the smallest circle about the grid's origin that holds the grid.
  double BoundingRadius() const;

 private:
  std::size_t m_width, m_height;
  double m_resolution;
  std::vector<std::uint8_t> m_cells;
  std::size_t m_occupiedCount = 0;
  RectTree m_occupied;  // the occupied cells
  RectTree m_free;      // the free cells, for the depth of points inside the occupied region
  // For each block of m_block x m_block cells (row by row from the bottom), the least distance
  // from one of its cells' centres to an occupied cell's: bounds on the distance from any of its
  // points, which answer a bounded query without a search where they can.
  std::size_t m_block = 1, m_blocksX = 0, m_blocksY = 0;
  std::vector<float> m_centres;
};

}  // namespace engine
