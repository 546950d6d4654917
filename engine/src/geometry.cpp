// Distances to shapes.
#include "engine/geometry.h"

namespace engine {

ShapeMeasure MeasureShape(Vec2 point, double pointRadius, const Shape& shape, Vec2 position,
                          DistanceMode mode) {
  return std::visit(
      [&](const CircleShape& circle) {
        const Vec2 offset = position - point;
        ShapeMeasure measure;
        measure.distance = ShapeDistance(point, pointRadius, shape, position, mode);
        measure.bearing = std::atan2(offset.y, offset.x);
        if (mode == DistanceMode::Centre) {
          measure.closestPoint = position;
        } else {
          const double centreDistance = Length(offset);
          const Vec2 toward = centreDistance > 0.0 ? (1.0 / centreDistance) * offset : Vec2{1, 0};
          measure.closestPoint = position - circle.radius * toward;
        }
        return measure;
      },
      shape);
}

std::optional<NearestShape> FindNearestShape(Vec2 point, double pointRadius, double range,
                                             DistanceMode mode, std::span<const Shape> shapes,
                                             std::span<const Vec2> positions) {
  std::optional<std::size_t> best;
  double bestDistance = 0.0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (Distance(point, positions[i]) - BoundingRadius(shapes[i]) > range) continue;
    const double distance = ShapeDistance(point, pointRadius, shapes[i], positions[i], mode);
    if (!best || distance < bestDistance) {
      best = i;
      bestDistance = distance;
    }
  }
  if (!best) return std::nullopt;
  return NearestShape{*best,
                      MeasureShape(point, pointRadius, shapes[*best], positions[*best], mode)};
}

}  // namespace engine
