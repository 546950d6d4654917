// Occupancy grids: merged rectangles in a bounding-volume hierarchy, exact distances and rays.
#include "engine/occupancy_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "engine/assert.h"
#include "engine/geometry.h"

namespace engine {

namespace {

// Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled Functions" (2012), §2: the
// lower envelope of the parabolas (q - p)^2 + f(p), in one pass: d(q) = min over p of them.
// Infinite f (no site) is left out; with none finite, every d is infinite.
void SquaredDistanceTransform(std::span<const double> f, std::span<double> d,
                              std::vector<std::size_t>& v, std::vector<double>& z) {
  const std::size_t n = f.size();
  v.resize(n);
  z.resize(n + 1);
  std::size_t k = 0;
  bool any = false;
  for (std::size_t p = 0; p < n; ++p) {
    if (!std::isfinite(f[p])) continue;
    if (!any) {
      any = true;
      v[0] = p;
      z[0] = -INFINITY;
      z[1] = INFINITY;
      continue;
    }
    // Drop the parabolas the new one lies below from where they begin (z[0] ends the loop).
    const auto q = static_cast<double>(p);
    double cross = 0.0;
    for (;; --k) {
      const auto r = static_cast<double>(v[k]);
      cross = ((f[p] + q * q) - (f[v[k]] + r * r)) / (2.0 * q - 2.0 * r);
      if (cross > z[k]) break;
    }
    ++k;
    v[k] = p;
    z[k] = cross;
    z[k + 1] = INFINITY;
  }
  if (!any) {
    std::fill(d.begin(), d.end(), INFINITY);
    return;
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double offset = static_cast<double>(q) - static_cast<double>(v[k]);
    d[q] = offset * offset + f[v[k]];
  }
}

// For each cell, the squared distance in cells from its centre to the nearest occupied cell's
// (infinite if none is): along each column (two sweeps, row by row), then the transform along
// each row (ibid., §2.2).
std::vector<double> SquaredCellDistances(const std::vector<std::uint8_t>& cells, std::size_t width,
                                         std::size_t height) {
  std::vector<double> grid(width * height);
  for (std::size_t j = 0; j < height; ++j) {
    for (std::size_t i = 0; i < width; ++i) {
      const double below = j > 0 ? grid[(j - 1) * width + i] + 1.0 : INFINITY;
      grid[j * width + i] = cells[j * width + i] != 0 ? 0.0 : below;
    }
  }
  for (std::size_t j = height - 1; j-- > 0;) {
    for (std::size_t i = 0; i < width; ++i) {
      grid[j * width + i] = std::min(grid[j * width + i], grid[(j + 1) * width + i] + 1.0);
    }
  }
  for (double& d : grid) d *= d;
  std::vector<double> in(width);
  std::vector<std::size_t> v;
  std::vector<double> z;
  for (std::size_t j = 0; j < height; ++j) {
    const std::span row(grid.data() + j * width, width);
    std::copy(row.begin(), row.end(), in.begin());
    SquaredDistanceTransform(in, row, v, z);
  }
  return grid;
}

Rect Union(const Rect& a, const Rect& b) {
  return {std::min(a.minX, b.minX), std::min(a.minY, b.minY), std::max(a.maxX, b.maxX),
          std::max(a.maxY, b.maxY)};
}

// Liang-Barsky: does the segment a + t (b - a), t in [0, 1], meet the closed rectangle?
bool SegmentMeetsRect(Vec2 a, Vec2 b, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - r.minX, r.maxX - a.x, a.y - r.minY, r.maxY - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

// Slab test: where the ray o + t d, t in [0, range], enters the closed rectangle; infinite if
// it misses. Closed, so a ray grazing an edge or a corner meets it there.
double RayEntry(Vec2 o, Vec2 d, double range, const Rect& r) {
  double t0 = 0.0, t1 = range;
  const double origin[2] = {o.x, o.y}, direction[2] = {d.x, d.y};
  const double lo[2] = {r.minX, r.minY}, hi[2] = {r.maxX, r.maxY};
  for (int a = 0; a < 2; ++a) {
    if (direction[a] == 0.0) {
      if (origin[a] < lo[a] || origin[a] > hi[a]) return INFINITY;
      continue;
    }
    double ta = (lo[a] - origin[a]) / direction[a], tb = (hi[a] - origin[a]) / direction[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return INFINITY;
  }
  return t0;
}

// The occupied (or free, with `value` 0) cells merged into rectangles: runs along each row,
// a run extended upward while the next row has the same run.
// Calls run(j, i0, i1) for each run [i0, i1) of cells equal to value in row j, rows from the
// bottom, runs from the left.
template <class Run>
void ForEachRun(const std::vector<std::uint8_t>& cells, std::size_t width, std::size_t height,
                std::uint8_t value, const Run& run) {
  for (std::size_t j = 0; j < height; ++j) {
    for (std::size_t i = 0; i < width;) {
      if ((cells[j * width + i] != 0) != (value != 0)) {
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < width && (cells[j * width + end] != 0) == (value != 0)) ++end;
      run(j, i, end);
      i = end;
    }
  }
}

std::vector<Rect> MergeCells(const std::vector<std::uint8_t>& cells, std::size_t width,
                             std::size_t height, double h, std::uint8_t value) {
  std::vector<Rect> done;
  std::map<std::pair<std::size_t, std::size_t>, Rect> open;  // run [i0, i1) -> its rectangle
  std::map<std::pair<std::size_t, std::size_t>, Rect> next;
  std::size_t row = 0;
  const auto endRow = [&] {
    for (const auto& entry : open) done.push_back(entry.second);
    open.swap(next);
    next.clear();
  };
  ForEachRun(cells, width, height, value, [&](std::size_t j, std::size_t i, std::size_t end) {
    for (; row < j; ++row) endRow();
    const auto key = std::pair(i, end);
    if (const auto it = open.find(key); it != open.end()) {
      Rect grown = it->second;
      grown.maxY = static_cast<double>(j + 1) * h;
      next.emplace(key, grown);
      open.erase(it);
    } else {
      next.emplace(key, Rect{static_cast<double>(i) * h, static_cast<double>(j) * h,
                             static_cast<double>(end) * h, static_cast<double>(j + 1) * h});
    }
  });
  for (; row < height; ++row) endRow();
  for (const auto& entry : open) done.push_back(entry.second);
  return done;
}

}  // namespace

std::size_t MergedRectangleCount(const std::vector<std::uint8_t>& cells, std::size_t width,
                                 std::size_t height, std::uint8_t value) {
  // A run starts a rectangle unless the row below had the same run; runs come sorted.
  std::size_t count = 0, row = 0, below = 0;
  std::vector<std::pair<std::size_t, std::size_t>> previous, current;
  ForEachRun(cells, width, height, value, [&](std::size_t j, std::size_t i, std::size_t end) {
    if (j != row) {
      previous = j == row + 1 ? std::move(current) : decltype(previous){};
      current.clear();
      row = j;
      below = 0;
    }
    while (below < previous.size() && previous[below].first < i) ++below;
    if (below == previous.size() || previous[below] != std::pair(i, end)) ++count;
    current.emplace_back(i, end);
  });
  return count;
}

double RectDistance(Vec2 point, const Rect& rect, Vec2* closest) {
  const Vec2 nearest{std::clamp(point.x, rect.minX, rect.maxX),
                     std::clamp(point.y, rect.minY, rect.maxY)};
  if (closest != nullptr) *closest = nearest;
  return Distance(point, nearest);
}

double SegmentRectDistance(Vec2 a, Vec2 b, const Rect& rect) {
  if (SegmentMeetsRect(a, b, rect)) return 0.0;
  // Apart, the nearest pair has an end of the segment or a corner of the rectangle in it.
  double best = std::min(RectDistance(a, rect), RectDistance(b, rect));
  for (const Vec2 corner : {Vec2{rect.minX, rect.minY}, Vec2{rect.maxX, rect.minY},
                            Vec2{rect.maxX, rect.maxY}, Vec2{rect.minX, rect.maxY}}) {
    best = std::min(best, Distance(corner, NearestOnSegment(corner, a, b)));
  }
  return best;
}

RectTree::RectTree(std::vector<Rect> rects) : m_rects(std::move(rects)) {
  if (m_rects.empty()) return;
  m_nodes.reserve(m_rects.size());
  Build(0, static_cast<std::uint32_t>(m_rects.size()));
}

// Median split along the longer side of the box of the rectangles' centres.
std::uint32_t RectTree::Build(std::uint32_t first, std::uint32_t count) {
  constexpr std::uint32_t kLeafSize = 4;
  const auto index = static_cast<std::uint32_t>(m_nodes.size());
  m_nodes.emplace_back();
  Rect box = m_rects[first];
  Rect centres{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (std::uint32_t k = first; k < first + count; ++k) {
    const Rect& r = m_rects[k];
    box = Union(box, r);
    const double cx = (r.minX + r.maxX) / 2, cy = (r.minY + r.maxY) / 2;
    centres = Union(centres, Rect{cx, cy, cx, cy});
  }
  m_nodes[index].box = box;
  if (count <= kLeafSize) {
    m_nodes[index].first = first;
    m_nodes[index].count = count;
    return index;
  }
  const bool alongX = centres.maxX - centres.minX >= centres.maxY - centres.minY;
  const std::uint32_t half = count / 2;
  std::nth_element(m_rects.begin() + first, m_rects.begin() + first + half,
                   m_rects.begin() + first + count, [alongX](const Rect& a, const Rect& b) {
                     return alongX ? a.minX + a.maxX < b.minX + b.maxX
                                   : a.minY + a.maxY < b.minY + b.maxY;
                   });
  const std::uint32_t left = Build(first, half);
  const std::uint32_t right = Build(first + half, count - half);
  m_nodes[index].left = left;
  m_nodes[index].right = right;
  return index;
}

template <class Distance>
double RectTree::Search(const Distance& distance, std::uint32_t* best, double below) const {
  double least = below;
  if (m_nodes.empty()) return least;
  std::uint32_t stack[128];
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = m_nodes[stack[--depth]];
    if (distance(node.box) >= least) continue;
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        const double d = distance(m_rects[k]);
        if (d < least) {
          least = d;
          *best = k;
        }
      }
      continue;
    }
    // The nearer child last, so it is searched first.
    const double dl = distance(m_nodes[node.left].box), dr = distance(m_nodes[node.right].box);
    ENGINE_ASSERT(depth + 2 <= 128);
    if (dl < dr) {
      stack[depth++] = node.right;
      stack[depth++] = node.left;
    } else {
      stack[depth++] = node.left;
      stack[depth++] = node.right;
    }
  }
  return least;
}

double RectTree::Nearest(Vec2 point, Vec2* closest, double below) const {
  std::uint32_t best = 0;
  const double least = Search([&](const Rect& r) { return RectDistance(point, r); }, &best, below);
  if (closest != nullptr && least < below) RectDistance(point, m_rects[best], closest);
  return least;
}

double RectTree::NearestToSegment(Vec2 a, Vec2 b) const {
  std::uint32_t best = 0;
  return Search([&](const Rect& r) { return SegmentRectDistance(a, b, r); }, &best);
}

// A ray enters a box no later than anything inside it, so the same branch and bound applies.
double RectTree::NearestAlongRay(Vec2 origin, Vec2 direction, double range) const {
  std::uint32_t best = 0;
  return Search([&](const Rect& r) { return RayEntry(origin, direction, range, r); }, &best);
}

double RectTree::NearestToBoth(Vec2 a, Vec2 b) const {
  std::uint32_t best = 0;
  return Search([&](const Rect& r) { return std::max(RectDistance(a, r), RectDistance(b, r)); },
                &best);
}

void RectTree::Within(Vec2 point, double radius, std::vector<Rect>& out) const {
  if (m_nodes.empty()) return;
  std::uint32_t stack[128];
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = m_nodes[stack[--depth]];
    if (RectDistance(point, node.box) > radius) continue;
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        if (RectDistance(point, m_rects[k]) <= radius) out.push_back(m_rects[k]);
      }
      continue;
    }
    ENGINE_ASSERT(depth + 2 <= 128);
    stack[depth++] = node.right;
    stack[depth++] = node.left;
  }
}

OccupancyGrid::OccupancyGrid(std::size_t width, std::size_t height, double resolution,
                             std::vector<std::uint8_t> occupied)
    : m_width(width), m_height(height), m_resolution(resolution), m_cells(std::move(occupied)) {
  ENGINE_ASSERT(m_cells.size() == width * height && resolution > 0.0);
  m_occupiedCount = static_cast<std::size_t>(
      std::count_if(m_cells.begin(), m_cells.end(), [](std::uint8_t c) { return c != 0; }));
  m_occupied = RectTree(MergeCells(m_cells, width, height, resolution, 1));
  m_free = RectTree(MergeCells(m_cells, width, height, resolution, 0));
  // Blocks of a power of two cells a side, at most 2^20 of them (4 MiB), each holding the least
  // of its cells' centre distances to the nearest occupied cell's centre.
  constexpr std::size_t kMaxBlocks = std::size_t{1} << 20;
  while (((width + m_block - 1) / m_block) * ((height + m_block - 1) / m_block) > kMaxBlocks) {
    m_block *= 2;
  }
  m_blocksX = (width + m_block - 1) / m_block;
  m_blocksY = (height + m_block - 1) / m_block;
  m_centres.resize(m_blocksX * m_blocksY);
  std::vector<double> least = SquaredCellDistances(m_cells, width, height);
  if (m_block > 1) {
    // Each block's least of its cells'.
    const auto shift = static_cast<unsigned>(std::countr_zero(m_block));
    std::vector<double> blocks(m_blocksX * m_blocksY, INFINITY);
    for (std::size_t j = 0; j < height; ++j) {
      double* row = blocks.data() + (j >> shift) * m_blocksX;
      for (std::size_t i = 0; i < width; ++i) {
        row[i >> shift] = std::min(row[i >> shift], least[j * width + i]);
      }
    }
    least = std::move(blocks);
  }
  for (std::size_t k = 0; k < m_centres.size(); ++k) {
    m_centres[k] = static_cast<float>(std::sqrt(least[k]) * resolution);
  }
}

double OccupancyGrid::SignedDistance(Vec2 local, Vec2* closest, double below) const {
  Vec2 nearest;
  // A bound at or below 0 may need a depth, which only a point found inside gives.
  const double bound = below > 0.0 ? below : INFINITY;
  // A bounded search is answered by the point's block where it can be: a point of a cell whose
  // centre is c from the nearest occupied cell's centre is within c + sqrt(2) h (each point of a
  // cell lies within h / sqrt(2) of its centre) and at least c - sqrt(2) h from the occupied
  // region; a point of a block of side s is within sqrt(2) s of any of its cells' centres (one
  // beyond the grid, in a block that sticks out of it, is no nearer the occupied cells than its
  // projection on the grid, which is in one of the block's cells). A millionth to spare covers
  // the float. The search starts from the least of the bound and the
  // upper bound, so it leaves out what is farther; closer, it is exact. (An unbounded search is
  // as it always was.)
  double start = bound;
  if (std::isfinite(bound) && local.x >= 0.0 && local.y >= 0.0) {
    const double side = static_cast<double>(m_block) * m_resolution;
    const auto bi = static_cast<std::size_t>(local.x / side);
    const auto bj = static_cast<std::size_t>(local.y / side);
    if (bi < m_blocksX && bj < m_blocksY) {
      const double centre = m_centres[bj * m_blocksX + bi];
      const double spare = 1e-6 * (1.0 + centre);
      const double lower = centre - std::numbers::sqrt2 * m_resolution - spare;
      if (lower >= bound) return lower;
      start = std::min(bound, centre + std::numbers::sqrt2 * side + spare);
    }
  }
  const double outside = m_occupied.Nearest(local, &nearest, start);
  if (std::isfinite(start) && outside >= start) return outside;
  if (outside > 0.0 || !std::isfinite(outside)) {
    if (closest != nullptr) *closest = nearest;
    return outside;
  }
  // Inside: how deep, to the nearest free cell or the grid's edge (beyond it all is free).
  const double w = static_cast<double>(m_width) * m_resolution;
  const double h = static_cast<double>(m_height) * m_resolution;
  double depth = m_free.Nearest(local, &nearest);
  const std::pair<double, Vec2> edges[] = {{local.x, {0.0, local.y}},
                                           {w - local.x, {w, local.y}},
                                           {local.y, {local.x, 0.0}},
                                           {h - local.y, {local.x, h}}};
  for (const auto& [d, at] : edges) {
    if (d < depth) {
      depth = d;
      nearest = at;
    }
  }
  if (closest != nullptr) *closest = nearest;
  return -depth;
}

std::optional<double> OccupancyGrid::RayDistance(Vec2 origin, Vec2 direction, double range) const {
  const double t = m_occupied.NearestAlongRay(origin, direction, range);
  if (!std::isfinite(t)) return std::nullopt;
  return t;
}

double OccupancyGrid::SegmentDistance(Vec2 a, Vec2 b) const {
  return m_occupied.NearestToSegment(a, b);
}

double OccupancyGrid::DepthBound(Vec2 a, Vec2 b) const {
  const double w = static_cast<double>(m_width) * m_resolution;
  const double h = static_cast<double>(m_height) * m_resolution;
  // Distance to the half-plane beyond a side: max(0, how far inside of it).
  const auto side = [](double inA, double inB) {
    return std::max(std::max(0.0, inA), std::max(0.0, inB));
  };
  return std::min({m_free.NearestToBoth(a, b), side(a.x, b.x), side(w - a.x, w - b.x),
                   side(a.y, b.y), side(h - a.y, h - b.y)});
}

double OccupancyGrid::BoundingRadius() const {
  return Length(
      {static_cast<double>(m_width) * m_resolution, static_cast<double>(m_height) * m_resolution});
}

}  // namespace engine
