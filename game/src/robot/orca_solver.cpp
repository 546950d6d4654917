// ORCA half-planes and their linear programs (van den Berg, Guy, Lin and Manocha 2011).
#include "game/robot/orca_solver.h"

#include <algorithm>
#include <cmath>

namespace game {

namespace {

using engine::Vec2;

// Lines closer to parallel than this are treated as parallel.
constexpr double kEpsilon = 1e-9;

double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double Det(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double Length2(Vec2 a) { return Dot(a, a); }
Vec2 Normalised(Vec2 a) { return (1.0 / engine::Length(a)) * a; }

// True if v lies on the forbidden (right) side of line.
bool Violates(const OrcaLine& line, Vec2 v) { return Det(line.direction, line.point - v) > 0.0; }

// The best velocity on line `index` that keeps every earlier line and the speed limit: nearest
// target, or, for a direction (directional = true), farthest along it (paper, sec. 5.2).
bool SolveOnLine(std::span<const OrcaLine> lines, std::size_t index, double maxSpeed, Vec2 target,
                 bool directional, Vec2& result) {
  const OrcaLine& line = lines[index];
  // Where the line crosses the speed circle: point + t direction for t in [left, right].
  const double along = Dot(line.point, line.direction);
  const double discriminant = along * along + maxSpeed * maxSpeed - Length2(line.point);
  if (discriminant < 0.0) return false;  // the whole line is faster than allowed
  const double root = std::sqrt(discriminant);
  double left = -along - root;
  double right = -along + root;
  for (std::size_t i = 0; i < index; ++i) {
    const double denominator = Det(line.direction, lines[i].direction);
    const double numerator = Det(lines[i].direction, line.point - lines[i].point);
    if (std::abs(denominator) <= kEpsilon) {
      if (numerator < 0.0) return false;  // parallel, and line lies in i's forbidden side
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      right = std::min(right, t);
    } else {
      left = std::max(left, t);
    }
    if (left > right) return false;
  }
  double t;
  if (directional) {
    t = Dot(target, line.direction) > 0.0 ? right : left;
  } else {
    t = std::clamp(Dot(line.direction, target - line.point), left, right);
  }
  result = line.point + t * line.direction;
  return true;
}

// The incremental 2-D program: returns the number of lines satisfied before the first that
// could not be (lines.size() if all were), result the best velocity for those.
std::size_t SolvePlanes(std::span<const OrcaLine> lines, double maxSpeed, Vec2 target,
                        bool directional, Vec2& result) {
  if (directional) {
    result = maxSpeed * target;
  } else if (Length2(target) > maxSpeed * maxSpeed) {
    result = maxSpeed * Normalised(target);
  } else {
    result = target;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!Violates(lines[i], result)) continue;
    const Vec2 kept = result;
    if (!SolveOnLine(lines, i, maxSpeed, target, directional, result)) {
      result = kept;
      return i;
    }
  }
  return lines.size();
}

// The 3-D program of sec. 5.3, as a sequence of 2-D ones: from the first line that failed,
// each line violated by more than the best distance so far is made the objective, with the
// earlier lines turned into the lines of equal violation between the two (their bisectors).
// The first `hard` lines (static obstacles', which stopping always satisfies) are kept as
// they are, as RVO2 does, so that only the other lines are violated.
void LeastViolation(std::span<const OrcaLine> lines, std::size_t first, std::size_t hard,
                    double maxSpeed, Vec2& result) {
  double distance = 0.0;
  for (std::size_t i = std::max(first, hard); i < lines.size(); ++i) {
    if (Det(lines[i].direction, lines[i].point - result) <= distance) continue;
    std::vector<OrcaLine> bisectors(lines.begin(),
                                    lines.begin() + static_cast<std::ptrdiff_t>(hard));
    for (std::size_t j = hard; j < i; ++j) {
      OrcaLine bisector;
      const double determinant = Det(lines[i].direction, lines[j].direction);
      if (std::abs(determinant) <= kEpsilon) {
        if (Dot(lines[i].direction, lines[j].direction) > 0.0) continue;  // same way: no bound
        bisector.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        bisector.point = lines[i].point +
                         (Det(lines[j].direction, lines[i].point - lines[j].point) / determinant) *
                             lines[i].direction;
      }
      bisector.direction = Normalised(lines[j].direction - lines[i].direction);
      bisectors.push_back(bisector);
    }
    const Vec2 kept = result;
    // Farthest into line i's allowed side, along its normal.
    const Vec2 inward{-lines[i].direction.y, lines[i].direction.x};
    if (SolvePlanes(bisectors, maxSpeed, inward, true, result) < bisectors.size()) {
      result = kept;  // only rounding can make this fail; keep the better of the two
    }
    distance = Det(lines[i].direction, lines[i].point - result);
  }
}

}  // namespace

OrcaLine OrcaHalfPlane(const OrcaBody& self, const OrcaBody& other, double timeHorizon, double dt,
                       double responsibility) {
  const Vec2 position = other.position - self.position;  // relative, as in the paper
  const Vec2 velocity = self.velocity - other.velocity;
  const double radius = self.radius + other.radius;
  const double distance2 = Length2(position);
  OrcaLine line;
  Vec2 u;
  // The disc of the truncated velocity obstacle: centre position / tau, radius radius / tau;
  // for bodies that overlap already, tau is one tick so they separate now.
  const bool apart = distance2 > radius * radius;
  const double tau = apart ? timeHorizon : dt;
  const Vec2 w = velocity - (1.0 / tau) * position;  // from the disc's centre to velocity
  const double wLength2 = Length2(w);
  const double wp = Dot(w, position);
  if (!apart || (wp < 0.0 && wp * wp > radius * radius * wLength2)) {
    // Nearest boundary point is on the disc: push velocity out along w.
    const double wLength = std::sqrt(wLength2);
    const Vec2 unit = wLength > 0.0     ? (1.0 / wLength) * w
                      : distance2 > 0.0 ? (-1.0 / std::sqrt(distance2)) * position
                                        : Vec2{1.0, 0.0};
    line.direction = {unit.y, -unit.x};
    u = (radius / tau - wLength) * unit;
  } else {
    // Nearest boundary point is on a leg of the cone (its sides touch the disc tangentially).
    const double leg = std::sqrt(distance2 - radius * radius);
    if (Det(position, w) > 0.0) {  // the left leg
      line.direction = (1.0 / distance2) * Vec2{position.x * leg - position.y * radius,
                                                position.x * radius + position.y * leg};
    } else {  // the right leg, directed so the cone is on its right too
      line.direction = (-1.0 / distance2) * Vec2{position.x * leg + position.y * radius,
                                                 -position.x * radius + position.y * leg};
    }
    u = Dot(velocity, line.direction) * line.direction - velocity;
  }
  line.point = self.velocity + responsibility * u;  // paper, eq. 6
  return line;
}

namespace {

// The line of one edge (from vertex e to the next) of a polygon, unless the lines so far cover
// its velocity obstacle: RVO2's construction for static obstacles, worked out on the velocity
// relative to the polygon and then moved by the polygon's own velocity. Every vertex of a
// convex polygon is convex, which removes RVO2's cases for concave ones.
void EdgeLines(const OrcaBody& self, const OrcaPolygon& polygon, std::size_t e, double timeHorizon,
               std::vector<OrcaLine>& lines) {
  const std::vector<Vec2>& vertices = polygon.vertices;
  const std::size_t n = vertices.size();
  const double inverse = 1.0 / timeHorizon;
  const double radius = self.radius;
  const double radius2 = radius * radius;
  const Vec2 relative = self.velocity - polygon.velocity;
  const auto push = [&](Vec2 point, Vec2 direction) {
    lines.push_back({point + polygon.velocity, direction});
  };
  const auto unitDir = [&](std::size_t i) {
    return Normalised(vertices[(i + 1) % n] - vertices[i]);
  };
  // Tangent directions from the robot past a vertex at p (relative position), left and right.
  const auto leftLeg = [&](Vec2 p, double distance2) {
    const double leg = std::sqrt(distance2 - radius2);
    return (1.0 / distance2) * Vec2{p.x * leg - p.y * radius, p.x * radius + p.y * leg};
  };
  const auto rightLeg = [&](Vec2 p, double distance2) {
    const double leg = std::sqrt(distance2 - radius2);
    return (1.0 / distance2) * Vec2{p.x * leg + p.y * radius, -p.x * radius + p.y * leg};
  };
  std::size_t i1 = e, i2 = (e + 1) % n;
  const Vec2 p1 = vertices[i1] - self.position, p2 = vertices[i2] - self.position;
  for (const OrcaLine& line : lines) {
    const Vec2 point = line.point - polygon.velocity;
    if (Det(inverse * p1 - point, line.direction) - inverse * radius >= -kEpsilon &&
        Det(inverse * p2 - point, line.direction) - inverse * radius >= -kEpsilon) {
      return;  // already covered
    }
  }
  const double d1 = Length2(p1), d2 = Length2(p2);
  const Vec2 edge = vertices[i2] - vertices[i1];
  const double s = -Dot(p1, edge) / Length2(edge);
  const double dLine = Length2(-1.0 * p1 - s * edge);
  // Already touching a vertex or the edge: move away from it now.
  if (s < 0.0 && d1 <= radius2) {
    push({}, Normalised({-p1.y, p1.x}));
    return;
  }
  if (s > 1.0 && d2 <= radius2) {
    // The next edge takes care of its first vertex unless the robot is behind that edge.
    if (Det(p2, unitDir(i2)) >= 0.0) push({}, Normalised({-p2.y, p2.x}));
    return;
  }
  if (s >= 0.0 && s < 1.0 && dLine <= radius2) {
    push({}, -1.0 * unitDir(i1));
    return;
  }
  // The legs of the truncated cone; seen obliquely, both come from one vertex.
  Vec2 left, right;
  bool oneVertex = false;
  if (s < 0.0 && dLine <= radius2) {
    i2 = i1;
    oneVertex = true;
    left = leftLeg(p1, d1);
    right = rightLeg(p1, d1);
  } else if (s > 1.0 && dLine <= radius2) {
    i1 = i2;
    oneVertex = true;
    left = leftLeg(p2, d2);
    right = rightLeg(p2, d2);
  } else {
    left = leftLeg(p1, d1);
    right = rightLeg(p2, d2);
  }
  // A leg that would point into the neighbouring edge is that edge instead ("foreign"): the
  // neighbour's own lines handle velocities projected onto it.
  bool leftForeign = false, rightForeign = false;
  const Vec2 previous = unitDir((i1 + n - 1) % n);
  if (Det(left, -1.0 * previous) >= 0.0) {
    left = -1.0 * previous;
    leftForeign = true;
  }
  if (Det(right, unitDir(i2)) <= 0.0) {
    right = unitDir(i2);
    rightForeign = true;
  }
  const Vec2 leftCutoff = inverse * (vertices[i1] - self.position);
  const Vec2 rightCutoff = inverse * (vertices[i2] - self.position);
  const Vec2 cutoff = rightCutoff - leftCutoff;
  const double t = oneVertex ? 0.5 : Dot(relative - leftCutoff, cutoff) / Length2(cutoff);
  const double tLeft = Dot(relative - leftCutoff, left);
  const double tRight = Dot(relative - rightCutoff, right);
  // Nearest the velocity: one of the cut-off circles, the cut-off segment or a leg.
  if ((t < 0.0 && tLeft < 0.0) || (oneVertex && tLeft < 0.0 && tRight < 0.0)) {
    const Vec2 w = Normalised(relative - leftCutoff);
    push(leftCutoff + (radius * inverse) * w, {w.y, -w.x});
    return;
  }
  if (t > 1.0 && tRight < 0.0) {
    const Vec2 w = Normalised(relative - rightCutoff);
    push(rightCutoff + (radius * inverse) * w, {w.y, -w.x});
    return;
  }
  const double toCutoff =
      t < 0.0 || t > 1.0 || oneVertex ? INFINITY : Length2(relative - (leftCutoff + t * cutoff));
  const double toLeft = tLeft < 0.0 ? INFINITY : Length2(relative - (leftCutoff + tLeft * left));
  const double toRight =
      tRight < 0.0 ? INFINITY : Length2(relative - (rightCutoff + tRight * right));
  const auto along = [&](Vec2 from, Vec2 direction) {
    push(from + (radius * inverse) * Vec2{-direction.y, direction.x}, direction);
  };
  if (toCutoff <= toLeft && toCutoff <= toRight) {
    along(leftCutoff, -1.0 * unitDir(i1));
  } else if (toLeft <= toRight) {
    if (!leftForeign) along(leftCutoff, left);
  } else if (!rightForeign) {
    along(rightCutoff, -1.0 * right);
  }
}

}  // namespace

void OrcaPolygonLines(const OrcaBody& self, std::span<const OrcaPolygon> polygons,
                      double timeHorizon, std::vector<OrcaLine>& lines) {
  // The edges the robot sees from outside (on their right, the vertices going counter-
  // clockwise), nearest first, as RVO2 takes its obstacle neighbours: a nearer edge's line
  // often covers a farther one's, and an edge seen from behind is the far side of a polygon.
  struct Edge {
    std::size_t polygon, index;
    double distance2;
  };
  std::vector<Edge> edges;
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const auto& vertices = polygons[k].vertices;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const Vec2 a = vertices[i], ab = vertices[(i + 1) % vertices.size()] - a;
      if (Det(a - self.position, ab) >= 0.0) continue;
      const double s = std::clamp(Dot(self.position - a, ab) / Length2(ab), 0.0, 1.0);
      edges.push_back({k, i, Length2(self.position - (a + s * ab))});
    }
  }
  std::stable_sort(edges.begin(), edges.end(),
                   [](const Edge& a, const Edge& b) { return a.distance2 < b.distance2; });
  for (const Edge& edge : edges)
    EdgeLines(self, polygons[edge.polygon], edge.index, timeHorizon, lines);
}

OrcaSolution SolveOrca(std::span<const OrcaLine> lines, double maxSpeed, engine::Vec2 preferred,
                       std::size_t hardLines) {
  OrcaSolution solution;
  const std::size_t satisfied = SolvePlanes(lines, maxSpeed, preferred, false, solution.velocity);
  if (satisfied < lines.size()) {
    solution.feasible = false;
    LeastViolation(lines, satisfied, std::min(hardLines, lines.size()), maxSpeed,
                   solution.velocity);
  }
  return solution;
}

}  // namespace game
