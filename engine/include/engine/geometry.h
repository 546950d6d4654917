// Shapes and distances to them: the one geometry routine behind the physics world's queries
// and planners' predictions, so both measure alike.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <variant>

#include "engine/math.h"

namespace engine {

/// A circle centred on the body's origin.
struct CircleShape {
  double radius = 0.0;
};

/// The shapes a body can have. Polygons join here as a second alternative.
using Shape = std::variant<CircleShape>;

/// How distance to a shape is measured.
enum class DistanceMode {
  Centre,   ///< from the query point to the shape's core (a circle's centre; spec 2's d_obs)
  Surface,  ///< from the query disc's surface to the shape's surface (negative when overlapping)
};

/// Distance, direction and closest point from a query point to one shape.
struct ShapeMeasure {
  double distance = 0.0;  ///< as chosen by the mode
  double bearing = 0.0;   ///< world-frame direction from the point to closestPoint, (-pi, pi]
  Vec2 closestPoint;      ///< nearest point of the shape's core (Centre) or surface (Surface)
};

/// Radius of the smallest circle about the body's origin that holds the shape.
inline double BoundingRadius(const Shape& shape) {
  return std::visit([](const CircleShape& circle) { return circle.radius; }, shape);
}

/// Distance from a point (or a disc of pointRadius) to a shape at position, by mode. Cheap:
/// use it to find the nearest shape, then MeasureShape for that one's bearing.
inline double ShapeDistance(Vec2 point, double pointRadius, const Shape& shape, Vec2 position,
                            DistanceMode mode) {
  return std::visit(
      [&](const CircleShape& circle) {
        const double centreDistance = Distance(point, position);
        return mode == DistanceMode::Centre ? centreDistance
                                            : centreDistance - circle.radius - pointRadius;
      },
      shape);
}

/// True if two shapes at these positions overlap (a circle pair: centre distance below the
/// sum of radii), computed in double precision.
inline bool ShapesOverlap(const Shape& a, Vec2 positionA, const Shape& b, Vec2 positionB) {
  return std::visit(
      [&](const CircleShape& circleA, const CircleShape& circleB) {
        return Distance(positionA, positionB) < circleA.radius + circleB.radius;
      },
      a, b);
}

/// ShapeDistance with the bearing and the closest point.
ShapeMeasure MeasureShape(Vec2 point, double pointRadius, const Shape& shape, Vec2 position,
                          DistanceMode mode);

/// The nearest of shapes[i] at positions[i] and its measure; ties go to the lower index.
/// Shapes whose surface is farther than range from point are not considered.
struct NearestShape {
  std::size_t index = 0;
  ShapeMeasure measure;
};
std::optional<NearestShape> FindNearestShape(Vec2 point, double pointRadius, double range,
                                             DistanceMode mode, std::span<const Shape> shapes,
                                             std::span<const Vec2> positions);

}  // namespace engine
