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

std::optional<NearestShape> FindNearestShape(std::span<const double> coreDistances,
                                             double pointRadius, double range, DistanceMode mode,
                                             std::span<const Shape> shapes) {
  std::optional<NearestShape> best;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const double core = coreDistances[i];
    if (core - BoundingRadius(shapes[i]) > range) continue;
    const double distance = ModeDistance(core, pointRadius, shapes[i], mode);
    if (!best || distance < best->distance) best = NearestShape{i, distance};
  }
  return best;
}

}  // namespace engine
