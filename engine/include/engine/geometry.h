// Shapes and distances to them: the one geometry routine behind the physics world's queries,
// contacts and ray casts and the planners' predictions, so that all of them measure alike, in
// double precision.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "engine/math.h"
#include "engine/occupancy_grid.h"

namespace engine {

/// A circle centred on the body's origin.
struct CircleShape {
  double radius = 0.0;
};

/// A simple polygon in the body's frame: its outline counter-clockwise (what every distance is
/// measured to) and the convex parts of at most kMaxPartVertices vertices it is split into for
/// Box2D. Made by MakePolygon, MakeBox or MakeWall.
struct PolygonShape {
  static constexpr std::size_t kMaxPartVertices = 8;  ///< Box2D's b2_maxPolygonVertices
  std::vector<Vec2> outline;
  std::vector<std::vector<Vec2>> parts;
};

/// An occupancy grid's occupied cells (a map), in the body's frame: the body's origin is the
/// grid's lower-left corner. Shared, so copying the shape copies no cells.
struct GridShape {
  std::shared_ptr<const OccupancyGrid> grid;
};

/// The shapes a body can have.
using Shape = std::variant<CircleShape, PolygonShape, GridShape>;

/// A polygon of these points (in order, either direction): refused (the problem returned)
/// with fewer than 3 points, repeated points, all points on a line, or edges that cross;
/// otherwise split into convex parts if it is concave.
std::variant<PolygonShape, std::string> MakePolygon(std::vector<Vec2> points);
/// A width x height rectangle centred on the body's origin, sides along its axes.
PolygonShape MakeBox(double width, double height);
/// The rectangle around the segment from..to, thickness wide: a wall with square ends.
PolygonShape MakeWall(Vec2 from, Vec2 to, double thickness);

/// How distance to a shape is measured.
enum class DistanceMode {
  Centre,   ///< from the query point to the shape's core (a circle's centre, a polygon itself)
  Surface,  ///< from the query disc's surface to the shape's surface (negative when overlapping)
};

/// Distance, direction and closest point from a query point to one shape.
struct ShapeMeasure {
  double distance = 0.0;  ///< as chosen by the mode
  double bearing = 0.0;   ///< world-frame direction from the point to closestPoint, (-pi, pi]
  Vec2 closestPoint;      ///< nearest point of the shape's core (Centre) or surface (Surface)
};

/// Radius of the smallest circle about the body's origin that holds the shape.
double BoundingRadius(const Shape& shape);

/// How far the shape's surface lies beyond its core: a circle's radius; 0 for a polygon or a
/// grid, which is its own core.
inline double CoreRadius(const Shape& shape) {
  const auto* circle = std::get_if<CircleShape>(&shape);
  return circle != nullptr ? circle->radius : 0.0;
}

/// The point of segment [a, b] nearest p.
Vec2 NearestOnSegment(Vec2 p, Vec2 a, Vec2 b);

/// The point in the body's frame of a world point, for a body at pose.
inline Vec2 ToBody(Vec2 point, const Pose2& pose) {
  const Vec2 d = point - pose.Position();
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {c * d.x + s * d.y, -s * d.x + c * d.y};
}
/// The world point of a point in the body's frame.
inline Vec2 ToWorld(Vec2 local, const Pose2& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * local.x - s * local.y, pose.y + s * local.x + c * local.y};
}

/// Signed distance from a point (in the polygon's frame) to a polygon's outline: negative inside.
double SignedDistance(Vec2 local, const PolygonShape& polygon, Vec2* closest = nullptr);
/// Signed distance from a point in the shape's frame to a polygon or a grid (not a circle);
/// closest receives the nearest point of its boundary. Exact where less than below; beyond
/// it, a value not less than below (and closest perhaps untouched): a grid's search then
/// leaves out what is farther, a polygon's is exact anyway.
double OutlineDistance(Vec2 local, const Shape& shape, Vec2* closest = nullptr,
                       double below = INFINITY);

/// Distance from a point to a shape's core at pose: a circle's centre distance, a polygon's
/// or a grid's signed distance (negative inside); exact where less than below, otherwise a
/// value not less than it (as OutlineDistance).
inline double CoreDistance(Vec2 point, const Shape& shape, const Pose2& pose,
                           double below = INFINITY) {
  if (std::holds_alternative<CircleShape>(shape)) return Distance(point, pose.Position());
  return OutlineDistance(ToBody(point, pose), shape, nullptr, below);
}

/// The distance by mode from a disc of pointRadius to a shape, given the core distance.
inline double ModeDistance(double coreDistance, double pointRadius, const Shape& shape,
                           DistanceMode mode) {
  return mode == DistanceMode::Centre ? coreDistance
                                      : coreDistance - CoreRadius(shape) - pointRadius;
}

/// Distance from a point (or a disc of pointRadius) to a shape at pose, by mode; exact where
/// less than below, otherwise a value not less than it (as OutlineDistance).
inline double ShapeDistance(Vec2 point, double pointRadius, const Shape& shape, const Pose2& pose,
                            DistanceMode mode, double below = INFINITY) {
  double coreBelow = mode == DistanceMode::Centre ? below : below + CoreRadius(shape) + pointRadius;
  // A little above, so that rounding in ModeDistance's subtraction cannot carry a core
  // distance past the bound to a distance under it.
  coreBelow += 1e-9 * (1.0 + std::abs(coreBelow));
  return ModeDistance(CoreDistance(point, shape, pose, coreBelow), pointRadius, shape, mode);
}

/// True if a disc of discRadius whose centre is coreDistance from a shape's core overlaps it
/// (circles: centre distance below the sum of radii), in double precision.
inline bool DiscOverlaps(double coreDistance, double discRadius, const Shape& shape) {
  return coreDistance < discRadius + CoreRadius(shape);
}

/// True if a disc at discPosition overlaps a shape at pose; the physics world's contact test.
inline bool ShapesOverlap(const CircleShape& disc, Vec2 discPosition, const Shape& shape,
                          const Pose2& pose) {
  return DiscOverlaps(CoreDistance(discPosition, shape, pose), disc.radius, shape);
}

/// A convex piece of a shape, in world coordinates: its vertices counter-clockwise, and the
/// point of its outline nearest a query point, at distance.
struct ShapePiece {
  std::vector<Vec2> vertices;
  Vec2 nearest;
  double distance = 0.0;
};

/// For planners that avoid convex polygons (ORCA): the convex pieces of a polygon (its convex
/// parts) or a map (its rectangles) whose outline comes within `within` of point (or that
/// hold it), nearest first. Empty for a circle.
std::vector<ShapePiece> NearbyPieces(Vec2 point, const Shape& shape, const Pose2& pose,
                                     double within);

/// ShapeDistance with the bearing and the closest point.
ShapeMeasure MeasureShape(Vec2 point, double pointRadius, const Shape& shape, const Pose2& pose,
                          DistanceMode mode);

/// Which of shapes[i] is nearest to a point, given coreDistances[i] from the point to each
/// (CoreDistance), and how far by mode; ties go to the lower index. Shapes whose surface is
/// farther than range from the point do not count.
struct NearestShape {
  std::size_t index = 0;
  double distance = 0.0;
};
std::optional<NearestShape> FindNearestShape(std::span<const double> coreDistances,
                                             double pointRadius, double range, DistanceMode mode,
                                             std::span<const Shape> shapes);

/// How far along a ray from origin in direction (a unit vector) it first meets the shape at
/// pose, if within range; 0 if origin is inside it.
std::optional<double> RayDistance(Vec2 origin, Vec2 direction, double range, const Shape& shape,
                                  const Pose2& pose);

/// The least surface gap over a tick between a disc of discRadius moving in a straight line
/// from discFrom to discTo and a shape moving from pose `from` to pose `to`, both at constant
/// velocity and turn rate, turning the short way (negative: they overlap at some moment).
/// Circles: the closed form. A polygon that does not turn and that the disc's centre stays
/// outside: exact (segment to edges). Otherwise within 1e-9 m, by Lipschitz branch and bound;
/// where the least gap is at least `floor` (a caller that only wants to know of gaps below its
/// least so far), any value not below floor may be returned instead, which is cheaper.
double SweptGap(Vec2 discFrom, Vec2 discTo, double discRadius, const Shape& shape,
                const Pose2& from, const Pose2& to, double floor = INFINITY);

/// How long until two discs, `offset` = b - a apart and moving at constant velocities with
/// `closing` = v_b - v_a, first touch: the least t >= 0 with |offset + t closing| <= radiusSum
/// (0 if they already do, infinite if they never will).
double TimeToContact(Vec2 offset, Vec2 closing, double radiusSum);

}  // namespace engine
