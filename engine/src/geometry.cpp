// Shapes, exact distances to them, rays and swept gaps, in double precision.
#include "engine/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "engine/elementary.h"

namespace engine {

namespace {

double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

}  // namespace

Vec2 NearestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double length2 = Dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(Dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

namespace {

double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

double SignedArea(const std::vector<Vec2>& points) {
  double twice = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    twice += Cross(points[i], points[(i + 1) % points.size()]);
  }
  return twice / 2.0;
}

// Proper or touching intersection of segments [a, b] and [c, d].
bool SegmentsMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto side = [](Vec2 p, Vec2 q, Vec2 r) { return Cross(q - p, r - p); };
  auto within = [](Vec2 p, Vec2 q, Vec2 r) {  // r on the line pq: inside its box?
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && within(c, d, a)) || (d2 == 0 && within(c, d, b)) ||
         (d3 == 0 && within(a, b, c)) || (d4 == 0 && within(a, b, d));
}

double SegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (SegmentsMeet(a, b, c, d)) return 0.0;
  return std::min({Distance(a, NearestOnSegment(a, c, d)), Distance(b, NearestOnSegment(b, c, d)),
                   Distance(c, NearestOnSegment(c, a, b)), Distance(d, NearestOnSegment(d, a, b))});
}

bool Inside(Vec2 p, const std::vector<Vec2>& outline) {
  bool inside = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const Vec2 a = outline[i], b = outline[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

bool Convex(const std::vector<Vec2>& polygon) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[(i + 1) % polygon.size()];
    const Vec2 c = polygon[(i + 2) % polygon.size()];
    if (Cross(b - a, c - b) < 0.0) return false;
  }
  return true;
}

// Ear clipping of a simple counter-clockwise polygon into triangles (indices), then merging
// neighbours while the union stays convex and small enough (Hertel and Mehlhorn): a few convex
// parts, none with more than kMaxPartVertices vertices.
std::vector<std::vector<Vec2>> ConvexParts(const std::vector<Vec2>& outline) {
  if (Convex(outline) && outline.size() <= PolygonShape::kMaxPartVertices) return {outline};
  std::vector<std::vector<std::size_t>> pieces;
  std::vector<std::size_t> left(outline.size());
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = i;
  while (left.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < left.size() && !clipped; ++k) {
      const std::size_t i = left[(k + left.size() - 1) % left.size()], j = left[k],
                        l = left[(k + 1) % left.size()];
      const Vec2 a = outline[i], b = outline[j], c = outline[l];
      if (Cross(b - a, c - b) <= 0.0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (const std::size_t m : left) {
        if (m == i || m == j || m == l) continue;
        const Vec2 p = outline[m];
        if (Cross(b - a, p - a) >= 0 && Cross(c - b, p - b) >= 0 && Cross(a - c, p - c) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      pieces.push_back({i, j, l});
      left.erase(left.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) break;  // only rounding can leave no ear: keep what is left as one piece
  }
  pieces.push_back(left);
  // Merge two pieces sharing an edge (a diagonal) when the result is convex and small enough.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t p = 0; p < pieces.size() && !merged; ++p) {
      for (std::size_t q = p + 1; q < pieces.size() && !merged; ++q) {
        const auto& A = pieces[p];
        const auto& B = pieces[q];
        for (std::size_t i = 0; i < A.size() && !merged; ++i) {
          const std::size_t u = A[i], v = A[(i + 1) % A.size()];
          for (std::size_t j = 0; j < B.size(); ++j) {
            if (B[j] != v || B[(j + 1) % B.size()] != u) continue;
            // A goes u -> v; B goes v -> u: splice B's other vertices in between.
            std::vector<std::size_t> joined;
            for (std::size_t k = 0; k < A.size(); ++k) {
              joined.push_back(A[(i + 1 + k) % A.size()]);  // starts at v, ends at u
            }
            for (std::size_t k = 2; k < B.size(); ++k) joined.push_back(B[(j + k) % B.size()]);
            std::vector<Vec2> points;
            for (const std::size_t index : joined) points.push_back(outline[index]);
            if (joined.size() <= PolygonShape::kMaxPartVertices && Convex(points)) {
              pieces[p] = joined;
              pieces.erase(pieces.begin() + static_cast<long>(q));
              merged = true;
            }
            break;
          }
        }
      }
    }
  }
  std::vector<std::vector<Vec2>> parts;
  for (const auto& piece : pieces) {
    std::vector<Vec2> points;
    for (const std::size_t index : piece) points.push_back(outline[index]);
    parts.push_back(std::move(points));
  }
  return parts;
}

}  // namespace

std::variant<PolygonShape, std::string> MakePolygon(std::vector<Vec2> points) {
  if (points.size() < 3) {
    return "a polygon needs at least 3 points, got " + std::to_string(points.size());
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      if (points[i] == points[j]) {
        return "the polygon's points " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
               " are the same";
      }
    }
  }
  // Points in the middle of a straight edge change nothing: leave them out.
  for (std::size_t i = 0; i < points.size() && points.size() > 2;) {
    const Vec2 a = points[(i + points.size() - 1) % points.size()], b = points[i],
               c = points[(i + 1) % points.size()];
    if (Cross(b - a, c - b) == 0.0 && Dot(b - a, c - b) > 0.0) {
      points.erase(points.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  // All on one line: no point is off the line through the first and the farthest from it.
  std::size_t far = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (Length(points[i] - points[0]) > Length(points[far] - points[0])) far = i;
  }
  const double scale = Length(points[far] - points[0]);
  const Vec2 axis = (1.0 / scale) * (points[far] - points[0]);
  bool onALine = true;
  for (const Vec2 p : points)
    onALine = onALine && std::abs(Cross(axis, p - points[0])) <= 1e-12 * scale;
  if (onALine) return "the polygon's points are all on one line";
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = points[i], b = points[(i + 1) % n], c = points[(i + 2) % n];
    if (Cross(b - a, c - b) == 0.0 && Dot(b - a, c - b) < 0.0) {
      return "the polygon's edges " + std::to_string(i + 1) + " and " +
             std::to_string((i + 1) % n + 1) + " fold back on each other";
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (SegmentsMeet(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n])) {
        return "the polygon's edges cross (edge " + std::to_string(i + 1) + " and edge " +
               std::to_string(j + 1) + ")";
      }
    }
  }
  if (SignedArea(points) < 0.0) std::reverse(points.begin(), points.end());
  PolygonShape polygon;
  polygon.parts = ConvexParts(points);
  polygon.outline = std::move(points);
  return polygon;
}

PolygonShape MakeBox(double width, double height) {
  const double w = width / 2, h = height / 2;
  PolygonShape box;
  box.outline = {{-w, -h}, {w, -h}, {w, h}, {-w, h}};
  box.parts = {box.outline};
  return box;
}

PolygonShape MakeWall(Vec2 from, Vec2 to, double thickness) {
  const Vec2 along = to - from;
  const Vec2 side = (thickness / 2 / Length(along)) * Vec2{-along.y, along.x};
  PolygonShape wall;
  wall.outline = {from - side, to - side, to + side, from + side};
  wall.parts = {wall.outline};
  return wall;
}

double BoundingRadius(const Shape& shape) {
  if (const auto* circle = std::get_if<CircleShape>(&shape)) return circle->radius;
  if (const auto* grid = std::get_if<GridShape>(&shape)) return grid->grid->BoundingRadius();
  double radius = 0.0;
  for (const Vec2 p : std::get<PolygonShape>(shape).outline) radius = std::max(radius, Length(p));
  return radius;
}

double SignedDistance(Vec2 local, const PolygonShape& polygon, Vec2* closest) {
  const auto& outline = polygon.outline;
  double best = INFINITY;
  Vec2 nearest;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2 on = NearestOnSegment(local, outline[i], outline[(i + 1) % outline.size()]);
    const double d = Distance(local, on);
    if (d < best) {
      best = d;
      nearest = on;
    }
  }
  if (closest != nullptr) *closest = nearest;
  return Inside(local, outline) ? -best : best;
}

double OutlineDistance(Vec2 local, const Shape& shape, Vec2* closest, double below) {
  if (const auto* grid = std::get_if<GridShape>(&shape)) {
    return grid->grid->SignedDistance(local, closest, below);
  }
  return SignedDistance(local, std::get<PolygonShape>(shape), closest);
}

std::vector<ShapePiece> NearbyPieces(Vec2 point, const Shape& shape, const Pose2& pose,
                                     double within) {
  const Vec2 local = ToBody(point, pose);
  std::vector<ShapePiece> pieces;
  // near: known to be within range (a rectangle the tree found, perhaps holding the point).
  const auto add = [&](std::span<const Vec2> vertices, bool near) {
    ShapePiece piece;
    piece.distance = INFINITY;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const Vec2 q = NearestOnSegment(local, vertices[i], vertices[(i + 1) % vertices.size()]);
      if (const double d = Distance(local, q); d < piece.distance) {
        piece.distance = d;
        piece.nearest = q;
      }
    }
    if (!near && piece.distance > within) return;
    for (const Vec2 v : vertices) piece.vertices.push_back(ToWorld(v, pose));
    piece.nearest = ToWorld(piece.nearest, pose);
    pieces.push_back(std::move(piece));
  };
  if (const auto* polygon = std::get_if<PolygonShape>(&shape)) {
    for (const auto& part : polygon->parts) add(part, false);
  } else if (const auto* map = std::get_if<GridShape>(&shape)) {
    std::vector<Rect> rects;
    map->grid->RectanglesNear(local, within, rects);
    for (const Rect& r : rects) {
      const Vec2 corners[] = {
          {r.minX, r.minY}, {r.maxX, r.minY}, {r.maxX, r.maxY}, {r.minX, r.maxY}};
      add(corners, true);
    }
  }
  std::stable_sort(pieces.begin(), pieces.end(), [](const ShapePiece& a, const ShapePiece& b) {
    return a.distance < b.distance;
  });
  return pieces;
}

ShapeMeasure MeasureShape(Vec2 point, double pointRadius, const Shape& shape, const Pose2& pose,
                          DistanceMode mode) {
  ShapeMeasure measure;
  if (const auto* circle = std::get_if<CircleShape>(&shape)) {
    const Vec2 offset = pose.Position() - point;
    measure.distance = ShapeDistance(point, pointRadius, shape, pose, mode);
    measure.bearing = engine::Atan2(offset.y, offset.x);
    if (mode == DistanceMode::Centre) {
      measure.closestPoint = pose.Position();
    } else {
      const double centreDistance = Length(offset);
      const Vec2 toward = centreDistance > 0.0 ? (1.0 / centreDistance) * offset : Vec2{1, 0};
      measure.closestPoint = pose.Position() - circle->radius * toward;
    }
    return measure;
  }
  Vec2 nearest;
  const double core = OutlineDistance(ToBody(point, pose), shape, &nearest);
  measure.distance = ModeDistance(core, pointRadius, shape, mode);
  measure.closestPoint = ToWorld(nearest, pose);
  const Vec2 offset = measure.closestPoint - point;
  measure.bearing = engine::Atan2(offset.y, offset.x);
  return measure;
}

std::optional<NearestShape> FindNearestShape(std::span<const double> coreDistances,
                                             double pointRadius, double range, DistanceMode mode,
                                             std::span<const Shape> shapes) {
  std::optional<NearestShape> best;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const double core = coreDistances[i];
    if (core - CoreRadius(shapes[i]) > range) continue;
    const double distance = ModeDistance(core, pointRadius, shapes[i], mode);
    if (!best || distance < best->distance) best = NearestShape{i, distance};
  }
  return best;
}

std::optional<double> RayDistance(Vec2 origin, Vec2 direction, double range, const Shape& shape,
                                  const Pose2& pose) {
  std::optional<double> hit;
  if (const auto* circle = std::get_if<CircleShape>(&shape)) {
    // |origin + t direction - centre| = radius, the smaller root that is ahead.
    const Vec2 m = origin - pose.Position();
    const double b = Dot(m, direction);
    const double c = Dot(m, m) - circle->radius * circle->radius;
    if (c <= 0.0) return 0.0;
    const double discriminant = b * b - c;
    if (discriminant < 0.0 || b > 0.0) return std::nullopt;
    hit = -b - std::sqrt(discriminant);
  } else if (const auto* grid = std::get_if<GridShape>(&shape)) {
    const Vec2 heading = ToBody(pose.Position() + direction, pose);  // rotated only
    return grid->grid->RayDistance(ToBody(origin, pose), heading, range);
  } else {
    const PolygonShape& polygon = std::get<PolygonShape>(shape);
    const Vec2 local = ToBody(origin, pose);
    const Vec2 heading = ToBody(pose.Position() + direction, pose);  // rotated only
    if (Inside(local, polygon.outline)) return 0.0;
    const auto& outline = polygon.outline;
    for (std::size_t i = 0; i < outline.size(); ++i) {
      const Vec2 a = outline[i];
      const Vec2 edge = outline[(i + 1) % outline.size()] - a;
      const double denominator = Cross(heading, edge);
      if (denominator == 0.0) continue;  // parallel
      const double t = Cross(a - local, edge) / denominator;
      const double u = Cross(a - local, heading) / denominator;
      if (t >= 0.0 && u >= 0.0 && u <= 1.0 && (!hit || t < *hit)) hit = t;
    }
  }
  if (hit && *hit <= range) return hit;
  return std::nullopt;
}

double SweptGap(Vec2 discFrom, Vec2 discTo, double discRadius, const Shape& shape,
                const Pose2& from, const Pose2& to, double floor) {
  if (const auto* circle = std::get_if<CircleShape>(&shape)) {
    // The relative position a + s b, s in [0, 1], nearest the origin.
    const Vec2 a = discFrom - from.Position();
    const Vec2 b = (discTo - discFrom) - (to.Position() - from.Position());
    const double b2 = Dot(b, b);
    const double s = b2 > 0.0 ? std::clamp(-Dot(a, b) / b2, 0.0, 1.0) : 0.0;
    return Length(a + s * b) - discRadius - circle->radius;
  }
  const double turn = WrapAngle(to.theta - from.theta);  // the short way round
  // The disc's centre in the shape's frame at s in [0, 1] of the tick.
  auto at = [&](double s) {
    const Pose2 pose{from.x + s * (to.x - from.x), from.y + s * (to.y - from.y),
                     from.theta + s * turn};
    return ToBody(discFrom + s * (discTo - discFrom), pose);
  };
  const Vec2 start = at(0.0), end = at(1.0);
  const double startGap = OutlineDistance(start, shape) - discRadius;
  const double endGap = OutlineDistance(end, shape) - discRadius;
  constexpr double kTolerance = 1e-9;  // m
  if (turn == 0.0) {
    // Not turning, the centre moves along a segment; if it stays outside, the least distance to
    // the shape is the least segment-to-edge (or segment-to-cell-rectangle) distance, exactly.
    if (startGap > -discRadius && endGap > -discRadius) {
      double d = INFINITY;
      if (const auto* grid = std::get_if<GridShape>(&shape)) {
        d = grid->grid->SegmentDistance(start, end);
      } else {
        const auto& outline = std::get<PolygonShape>(shape).outline;
        for (std::size_t i = 0; i < outline.size(); ++i) {
          d = std::min(d,
                       SegmentDistance(start, end, outline[i], outline[(i + 1) % outline.size()]));
        }
      }
      if (d > 0.0) return d - discRadius;
    }
    // It enters the shape: the least gap is at the deepest point, found by branch and bound on
    // the depth -OutlineDistance with two upper bounds on an interval: Lipschitz (1 per metre
    // of the segment) and DepthBound's (the depth is the least of convex distances, each
    // largest at an end), which is exact where one piece of the outside is nearest throughout,
    // so a disc sliding along inside a wall is settled at once.
    const double length = Length(end - start);
    const auto bound = [&](Vec2 p, Vec2 q) {
      if (const auto* grid = std::get_if<GridShape>(&shape)) return grid->grid->DepthBound(p, q);
      const auto& outline = std::get<PolygonShape>(shape).outline;
      double least = INFINITY;
      for (std::size_t i = 0; i < outline.size(); ++i) {
        const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
        least = std::min(least, std::max(Distance(p, NearestOnSegment(p, a, b)),
                                         Distance(q, NearestOnSegment(q, a, b))));
      }
      return least;
    };
    struct Span {
      double a, da, b, db;  // ends and their depths
    };
    double deepest = std::max(-(startGap + discRadius), -(endGap + discRadius));
    std::vector<Span> open = {{0.0, -(startGap + discRadius), 1.0, -(endGap + discRadius)}};
    while (!open.empty()) {
      const Span i = open.back();
      open.pop_back();
      const Vec2 p = start + i.a * (end - start), q = start + i.b * (end - start);
      const double upper = std::min((i.da + i.db) / 2 + length * (i.b - i.a) / 2, bound(p, q));
      if (-upper - discRadius >= floor || upper <= deepest + kTolerance) continue;
      const double m = (i.a + i.b) / 2;
      const double dm = -OutlineDistance(start + m * (end - start), shape);
      deepest = std::max(deepest, dm);
      open.push_back({i.a, i.da, m, dm});
      open.push_back({m, dm, i.b, i.db});
    }
    return -deepest - discRadius;
  }
  // Otherwise the gap g(s) is Lipschitz: the signed distance is 1-Lipschitz in the point, and
  // the point moves at most L = |turn| max|d| + |delta d| per unit s (d: the disc's centre
  // from the shape's origin, whose length is convex in s, so largest at an end). Branch and
  // bound on [0, 1] (Piyavskii): an interval whose ends are ga, gb holds nothing below
  // (ga + gb) / 2 - L (b - a) / 2.
  const Vec2 d0 = discFrom - from.Position(), d1 = discTo - to.Position();
  const double lipschitz = std::abs(turn) * std::max(Length(d0), Length(d1)) + Length(d1 - d0);
  struct Interval {
    double a, ga, b, gb;
  };
  double best = std::min(startGap, endGap);
  std::vector<Interval> open = {{0.0, startGap, 1.0, endGap}};
  while (!open.empty()) {
    const Interval i = open.back();
    open.pop_back();
    const double lower = (i.ga + i.gb) / 2 - lipschitz * (i.b - i.a) / 2;
    if (lower >= floor || lower >= best - kTolerance) continue;
    const double m = (i.a + i.b) / 2;
    const double gm = OutlineDistance(at(m), shape) - discRadius;
    best = std::min(best, gm);
    open.push_back({i.a, i.ga, m, gm});
    open.push_back({m, gm, i.b, i.gb});
  }
  return best;
}

double TimeToContact(Vec2 offset, Vec2 closing, double radiusSum) {
  // |offset + t closing|^2 = radiusSum^2: a t^2 + 2 b t + c = 0, the first root if they close.
  const double c = Dot(offset, offset) - radiusSum * radiusSum;
  if (c <= 0.0) return 0.0;
  const double b = Dot(offset, closing);
  if (b >= 0.0) return INFINITY;  // not closing
  const double a = Dot(closing, closing);
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return INFINITY;  // they pass each other
  // The smaller root, written so it does not cancel: c / (-b + sqrt(disc)).
  return c / (-b + std::sqrt(discriminant));
}

}  // namespace engine
