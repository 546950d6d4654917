// The configuration-space grid, its A* and Lazy Theta* searches, and the exact check of a path.
#include "game/planners/global_planner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include "engine/assert.h"
#include "engine/occupancy_grid.h"

namespace game {

NavigationGrid::NavigationGrid(engine::Vec2 origin, std::size_t width, std::size_t height,
                               double resolution, double radius, double margin)
    : m_origin(origin),
      m_width(width),
      m_height(height),
      m_resolution(resolution),
      m_radius(radius),
      m_margin(margin),
      m_levels(width * height, 0) {
  ENGINE_ASSERT(width > 0 && height > 0 && resolution > 0.0);
  ENGINE_ASSERT(width * height <= std::numeric_limits<std::uint32_t>::max());
}

bool NavigationGrid::Holds(engine::Vec2 point) const {
  const double i = (point.x - m_origin.x) / m_resolution;
  const double j = (point.y - m_origin.y) / m_resolution;
  return i >= 0.0 && j >= 0.0 && i < static_cast<double>(m_width) &&
         j < static_cast<double>(m_height);
}

std::size_t NavigationGrid::IndexOf(engine::Vec2 point) const {
  const auto i = static_cast<std::size_t>((point.x - m_origin.x) / m_resolution);
  const auto j = static_cast<std::size_t>((point.y - m_origin.y) / m_resolution);
  return std::min(j, m_height - 1) * m_width + std::min(i, m_width - 1);
}

engine::Vec2 NavigationGrid::Centre(std::size_t index) const {
  const std::size_t i = index % m_width, j = index / m_width;
  return {m_origin.x + (static_cast<double>(i) + 0.5) * m_resolution,
          m_origin.y + (static_cast<double>(j) + 0.5) * m_resolution};
}

bool NavigationGrid::Clear(engine::Vec2 a, engine::Vec2 b) const {
  // Amanatides and Woo's walk (1987) through every cell the segment has a point in.
  const double ax = (a.x - m_origin.x) / m_resolution, ay = (a.y - m_origin.y) / m_resolution;
  const double bx = (b.x - m_origin.x) / m_resolution, by = (b.y - m_origin.y) / m_resolution;
  long i = static_cast<long>(std::floor(ax)), j = static_cast<long>(std::floor(ay));
  const long ie = static_cast<long>(std::floor(bx)), je = static_cast<long>(std::floor(by));
  const long si = bx > ax ? 1 : -1, sj = by > ay ? 1 : -1;
  const double dx = std::abs(bx - ax), dy = std::abs(by - ay);
  double tx = dx > 0.0 ? (si > 0 ? std::floor(ax) + 1.0 - ax : ax - std::floor(ax)) / dx : INFINITY;
  double ty = dy > 0.0 ? (sj > 0 ? std::floor(ay) + 1.0 - ay : ay - std::floor(ay)) / dy : INFINITY;
  const double stepX = dx > 0.0 ? 1.0 / dx : INFINITY, stepY = dy > 0.0 ? 1.0 / dy : INFINITY;
  const auto blocked = [&](long ci, long cj) {
    return ci >= 0 && cj >= 0 && ci < static_cast<long>(m_width) &&
           cj < static_cast<long>(m_height) &&
           m_levels[static_cast<std::size_t>(cj) * m_width + static_cast<std::size_t>(ci)] ==
               kBlocked;
  };
  // Never more steps than the cells between the ends, whatever the rounding.
  for (long left = std::abs(ie - i) + std::abs(je - j), first = 1;; --left, first = 0) {
    if (!first && blocked(i, j)) return false;
    if (left <= 0 || (i == ie && j == je)) return true;
    if (tx < ty) {
      i += si, tx += stepX;
    } else if (ty < tx) {
      j += sj, ty += stepY;
    } else {  // through a corner: its point lies in the cells before and after
      i += si, j += sj, tx += stepX, ty += stepY, --left;
    }
  }
}

void NavigationGrid::Stamp(const engine::Shape& shape, const engine::Pose2& pose) {
  const double blockAt = m_radius + m_resolution * std::numbers::sqrt2 / 2.0;
  const double marginAt = blockAt + m_margin;
  // Every cell whose centre lies in the box [lo, hi] grown by marginAt, by the shape's surface
  // distance from it.
  const auto stampBox = [&](engine::Vec2 lo, engine::Vec2 hi, const auto& distance) {
    const auto first = [&](double v, double o, std::size_t n) {
      const double c = std::floor((v - marginAt - o) / m_resolution - 0.5);
      return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(n)));
    };
    const auto last = [&](double v, double o, std::size_t n) {
      const double c = std::ceil((v + marginAt - o) / m_resolution - 0.5);
      return static_cast<std::size_t>(std::clamp(c + 1.0, 0.0, static_cast<double>(n)));
    };
    const std::size_t i0 = first(lo.x, m_origin.x, m_width), i1 = last(hi.x, m_origin.x, m_width);
    const std::size_t j0 = first(lo.y, m_origin.y, m_height), j1 = last(hi.y, m_origin.y, m_height);
    for (std::size_t j = j0; j < j1; ++j) {
      for (std::size_t i = i0; i < i1; ++i) {
        std::uint8_t& level = m_levels[j * m_width + i];
        if (level == kBlocked) continue;
        const double d = distance(Centre(j * m_width + i));
        if (d < blockAt) {
          level = kBlocked;
        } else if (d < marginAt) {
          // 1 at the margin's outer edge to kMarginLevels at its inner one.
          const double depth = m_margin > 0.0 ? (marginAt - d) / m_margin : 1.0;
          const auto l = static_cast<std::uint8_t>(
              std::clamp(std::ceil(depth * kMarginLevels), 1.0, double{kMarginLevels}));
          level = std::max(level, l);
        }
      }
    }
  };
  // The world box of points given in the shape's frame.
  const auto boxOf = [&](std::span<const engine::Vec2> local, engine::Vec2& lo, engine::Vec2& hi) {
    lo = {INFINITY, INFINITY};
    hi = {-INFINITY, -INFINITY};
    for (const engine::Vec2 p : local) {
      const engine::Vec2 w = engine::ToWorld(p, pose);
      lo = {std::min(lo.x, w.x), std::min(lo.y, w.y)};
      hi = {std::max(hi.x, w.x), std::max(hi.y, w.y)};
    }
  };
  if (const auto* circle = std::get_if<engine::CircleShape>(&shape)) {
    const engine::Vec2 c = pose.Position(), r{circle->radius, circle->radius};
    stampBox(c - r, c + r, [&](engine::Vec2 p) { return engine::Distance(p, c) - circle->radius; });
  } else if (const auto* polygon = std::get_if<engine::PolygonShape>(&shape)) {
    engine::Vec2 lo, hi;
    boxOf(polygon->outline, lo, hi);
    stampBox(lo, hi, [&](engine::Vec2 p) {
      return engine::SignedDistance(engine::ToBody(p, pose), *polygon);
    });
  } else {
    // A map: each of its merged rectangles of occupied cells on its own, so that only the cells
    // near a wall are measured.
    const auto& grid = *std::get<engine::GridShape>(shape).grid;
    for (const engine::Rect& rect : grid.Rectangles()) {
      const engine::Vec2 corners[] = {{rect.minX, rect.minY},
                                      {rect.maxX, rect.minY},
                                      {rect.minX, rect.maxY},
                                      {rect.maxX, rect.maxY}};
      engine::Vec2 lo, hi;
      boxOf(corners, lo, hi);
      stampBox(lo, hi,
               [&](engine::Vec2 p) { return engine::RectDistance(engine::ToBody(p, pose), rect); });
    }
  }
}

double PolylineLength(std::span<const engine::Vec2> points) {
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
    length += engine::Distance(points[k - 1], points[k]);
  return length;
}

namespace {

// An open list entry as one 128-bit key, so that the heap compares with one branch-free integer
// comparison (its comparisons' mispredictions were most of a search's time): f's bits (f >= 0,
// so they order as f does) with their lowest 20 replaced by the complement of g / f in 20 bits
// (among f equal to 2^-32 of itself, the deeper first, which reaches the goal with fewer
// expansions), then the cell, so that ties never depend on the heap. An entry whose cell was
// reached more cheaply since is left in and skipped when it comes out after the cheaper one,
// which closed the cell.
__extension__ typedef unsigned __int128 Entry;

constexpr std::uint64_t kTieBits = 20;

Entry MakeEntry(double f, double g, std::uint32_t cell) {
  const std::uint64_t mask = (std::uint64_t{1} << kTieBits) - 1;
  const std::uint64_t depth =
      f > 0.0 ? static_cast<std::uint64_t>(std::clamp(g / f, 0.0, 1.0) * static_cast<double>(mask))
              : 0;
  const std::uint64_t key = (std::bit_cast<std::uint64_t>(f) & ~mask) | (mask - depth);
  return (static_cast<Entry>(key) << 64) | cell;
}

std::uint32_t CellOf(Entry entry) { return static_cast<std::uint32_t>(entry); }

// A 4-ary heap: half the levels of a binary one and each node's children side by side, which is
// most of a search's time on a large grid.
class OpenList {
 public:
  bool Empty() const { return m_entries.empty(); }
  void Push(const Entry& entry) {
    std::size_t at = m_entries.size();
    m_entries.push_back(entry);
    while (at > 0) {
      const std::size_t parent = (at - 1) / 4;
      if (m_entries[parent] <= entry) break;
      m_entries[at] = m_entries[parent];
      at = parent;
    }
    m_entries[at] = entry;
  }
  Entry Pop() {
    const Entry top = m_entries.front();
    const Entry last = m_entries.back();
    m_entries.pop_back();
    const std::size_t n = m_entries.size();
    if (n == 0) return top;
    std::size_t at = 0;
    for (;;) {
      const std::size_t first = 4 * at + 1;
      if (first >= n) break;
      std::size_t best = first;
      if (first + 4 <= n) {
        // Four children: a tournament of comparisons made into indices, not branches (which
        // way each goes is a coin toss for the branch predictor). The keys are distinct, so the
        // least is the same whichever way it is found.
        const Entry* c = m_entries.data() + first;
        const std::size_t a = static_cast<std::size_t>(c[1] < c[0]);
        const std::size_t b = 2 + static_cast<std::size_t>(c[3] < c[2]);
        best += a ^ ((a ^ b) & (std::size_t{0} - static_cast<std::size_t>(c[b] < c[a])));
      } else {
        for (std::size_t c = first + 1; c < n; ++c) {
          best = m_entries[c] < m_entries[best] ? c : best;
        }
      }
      if (last <= m_entries[best]) break;
      m_entries[at] = m_entries[best];
      at = best;
    }
    m_entries[at] = last;
    return top;
  }

 private:
  std::vector<Entry> m_entries;
};

class Search {
 public:
  Search(const NavigationGrid& grid, GridSearchSpace& space, std::uint32_t start,
         std::uint32_t goal, double marginCost)
      : m_grid(grid),
        m_space(space),
        m_start(start),
        m_goal(goal),
        m_h(grid.Resolution()),
        m_perLevel(marginCost / NavigationGrid::kMarginLevels) {
    if (m_space.nodes.size() != grid.Width() * grid.Height()) {
      m_space.nodes.assign(grid.Width() * grid.Height(), {});
      m_space.search = 0;
    }
    if (++m_space.search >= (1u << 31)) {  // the tags would wrap: forget every earlier search
      for (auto& node : m_space.nodes) node = {};
      m_space.search = 1;
    }
    m_open = 2 * m_space.search;
    m_closed = m_open + 1;
    std::tie(m_goalI, m_goalJ) = Coordinates(goal);
  }

  GridPlan Run(GridSearch kind) {
    GridPlan plan;
    GridSearchSpace::Node& first = m_space.nodes[m_start];
    first.g = 0.0;
    first.parent = m_start;
    first.tag = m_open;
    OpenList open;
    const auto [si, sj] = Coordinates(m_start);
    open.Push(MakeEntry(Heuristic(kind, si, sj), 0.0, m_start));
    const long width = static_cast<long>(m_grid.Width());
    const long height = static_cast<long>(m_grid.Height());
    while (!open.Empty()) {
      const std::uint32_t cell = CellOf(open.Pop());
      GridSearchSpace::Node& node = m_space.nodes[cell];
      if (node.tag == m_closed) continue;  // a stale entry
      if (kind == GridSearch::ThetaStar) SetVertex(cell, node);
      node.tag = m_closed;
      ++plan.expanded;
      if (cell == m_goal) break;
      const auto [ci, cj] = Coordinates(cell);
      // Lazy Theta*'s path 2: from the parent straight on, priced as if the way were as dear as
      // its ends; SetVertex prices it when it is expanded. A*: from this cell a step.
      const std::uint32_t from = kind == GridSearch::ThetaStar ? node.parent : cell;
      const auto [fi, fj] = Coordinates(from);
      const double fromG = m_space.nodes[from].g, fromWeight = Weight(from);
      for (long dj = -1; dj <= 1; ++dj) {
        if (cj + dj < 0 || cj + dj >= height) continue;
        for (long di = -1; di <= 1; ++di) {
          const long ni = ci + di, nj = cj + dj;
          if ((di == 0 && dj == 0) || ni < 0 || ni >= width) continue;
          const auto next = static_cast<std::uint32_t>(static_cast<long>(cell) + dj * width + di);
          if (!Passable(next)) continue;
          GridSearchSpace::Node& neighbour = m_space.nodes[next];
          if (neighbour.tag == m_closed) continue;
          const double length = kind == GridSearch::ThetaStar
                                    ? m_h * std::hypot(double(ni - fi), double(nj - fj))
                                    : Step(di, dj);
          const double g = fromG + length * 0.5 * (fromWeight + Weight(next));
          if (neighbour.tag == m_open && g >= neighbour.g) continue;
          neighbour.g = g;
          neighbour.parent = from;
          neighbour.tag = m_open;
          open.Push(MakeEntry(g + Heuristic(kind, ni, nj), g, next));
        }
      }
    }
    if (m_space.nodes[m_goal].tag != m_closed) return plan;
    std::vector<std::uint32_t> cells;
    for (std::uint32_t c = m_goal;; c = m_space.nodes[c].parent) {
      cells.push_back(c);
      if (c == m_start) break;
    }
    std::reverse(cells.begin(), cells.end());
    if (kind == GridSearch::AStar) cells = Turns(cells);
    for (const std::uint32_t c : cells) plan.path.push_back(m_grid.Centre(c));
    return plan;
  }

 private:
  std::pair<long, long> Coordinates(std::uint32_t cell) const {
    const auto width = static_cast<std::uint32_t>(m_grid.Width());
    return {static_cast<long>(cell % width), static_cast<long>(cell / width)};
  }

  bool Passable(std::uint32_t cell) const {
    return m_grid.Level(cell) != NavigationGrid::kBlocked || cell == m_start || cell == m_goal;
  }

  // What a metre in the cell costs (1 outside the margin; the ends' own cells may be Blocked).
  double Weight(std::uint32_t cell) const {
    const std::uint8_t level = m_grid.Level(cell);
    return 1.0 + m_perLevel * std::min(level, NavigationGrid::kMarginLevels);
  }

  double Step(long di, long dj) const {
    return m_h * (di != 0 && dj != 0 ? std::numbers::sqrt2 : 1.0);
  }

  // Admissible, as no metre costs less than 1: the octile distance for A* (the cheapest
  // 8-connected way on an empty grid), the straight line for Theta*.
  double Heuristic(GridSearch kind, long i, long j) const {
    const double dx = std::abs(static_cast<double>(i - m_goalI));
    const double dy = std::abs(static_cast<double>(j - m_goalJ));
    if (kind == GridSearch::ThetaStar) return m_h * std::hypot(dx, dy);
    return m_h * (std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy));
  }

  double Euclid(std::uint32_t a, std::uint32_t b) const {
    return engine::Distance(m_grid.Centre(a), m_grid.Centre(b));
  }

  // The cost of the straight way between two centres: its length times the mean weight of the
  // cells it crosses, or infinite if one of them may not be crossed. A supercover walk: every
  // cell the segment has a point in, but those it only touches at a corner, whose point lies in
  // the cells before and after too.
  double LineCost(std::uint32_t a, std::uint32_t b) const {
    const auto [ai, aj] = Coordinates(a);
    const auto [bi, bj] = Coordinates(b);
    long x = ai, y = aj;
    const long nx = std::abs(bi - ai), ny = std::abs(bj - aj);
    const long sx = bi > ai ? 1 : -1, sy = bj > aj ? 1 : -1;
    const long width = static_cast<long>(m_grid.Width());
    double weights = Weight(a);
    std::size_t cells = 1;
    for (long ix = 0, iy = 0; ix < nx || iy < ny;) {
      // Which side the segment leaves the cell by: x at (ix + 1/2) / nx of the way, y at
      // (iy + 1/2) / ny.
      const long decision = (1 + 2 * ix) * ny - (1 + 2 * iy) * nx;
      if (decision == 0) {
        x += sx, y += sy, ++ix, ++iy;
      } else if (decision < 0) {
        x += sx, ++ix;
      } else {
        y += sy, ++iy;
      }
      const auto cell = static_cast<std::uint32_t>(y * width + x);
      if (!Passable(cell)) return INFINITY;
      weights += Weight(cell);
      ++cells;
    }
    return Euclid(a, b) * weights / static_cast<double>(cells);
  }

  // Lazy Theta*'s SetVertex: the way from the parent priced for what it crosses, and replaced by
  // the best closed neighbour's where that is cheaper (where the parent is out of sight, always).
  void SetVertex(std::uint32_t cell, GridSearchSpace::Node& node) {
    if (node.parent == cell) return;  // the start
    node.g = m_space.nodes[node.parent].g + LineCost(node.parent, cell);
    const auto [ci, cj] = Coordinates(cell);
    const long width = static_cast<long>(m_grid.Width());
    const long height = static_cast<long>(m_grid.Height());
    for (long dj = -1; dj <= 1; ++dj) {
      for (long di = -1; di <= 1; ++di) {
        const long ni = ci + di, nj = cj + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= width || nj >= height) continue;
        const auto next = static_cast<std::uint32_t>(nj * width + ni);
        const GridSearchSpace::Node& neighbour = m_space.nodes[next];
        if (neighbour.tag != m_closed) continue;
        const double g = neighbour.g + Step(di, dj) * 0.5 * (Weight(next) + Weight(cell));
        if (g < node.g) {
          node.g = g;
          node.parent = next;
        }
      }
    }
  }

  // The cells of a step-by-step path where its direction changes, with its ends.
  std::vector<std::uint32_t> Turns(const std::vector<std::uint32_t>& cells) const {
    std::vector<std::uint32_t> turns = {cells.front()};
    for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
      const long in = static_cast<long>(cells[k]) - static_cast<long>(cells[k - 1]);
      const long out = static_cast<long>(cells[k + 1]) - static_cast<long>(cells[k]);
      if (in != out) turns.push_back(cells[k]);
    }
    if (cells.size() > 1) turns.push_back(cells.back());
    return turns;
  }

  const NavigationGrid& m_grid;
  GridSearchSpace& m_space;
  std::uint32_t m_start, m_goal, m_open = 0, m_closed = 0;
  long m_goalI = 0, m_goalJ = 0;
  double m_h, m_perLevel;
};

}  // namespace

GridPlan SearchGrid(const NavigationGrid& grid, std::span<const PlacedShape> shapes,
                    engine::Vec2 start, engine::Vec2 goal, const SearchOptions& options,
                    GridSearchSpace& space) {
  GridPlan plan;
  if (!grid.Holds(start) || !grid.Holds(goal)) {
    plan.problem = "the start or the goal is outside the planning grid";
    return plan;
  }
  const auto startCell = static_cast<std::uint32_t>(grid.IndexOf(start));
  const auto goalCell = static_cast<std::uint32_t>(grid.IndexOf(goal));
  Search run(grid, space, startCell, goalCell, options.marginCost);
  plan = run.Run(options.search);
  if (plan.path.empty()) {
    plan.problem =
        "every way to the goal passes nearer a static obstacle than the robot's "
        "radius (half a grid cell's diagonal included)";
    return plan;
  }
  // The exact ends in place of their cells' centres, joined to the path straight where the
  // exact check allows it and through those centres where not (what is within a cell that is not
  // Blocked is clear, so only the short way from an end to its centre can touch, where an end
  // lies close to an obstacle).
  const auto clear = [&](engine::Vec2 a, engine::Vec2 b) {
    const engine::Vec2 segment[] = {a, b};
    return FirstTouchingSegment(segment, grid.Radius(), shapes) == 2;
  };
  const engine::Vec2 startCentre = plan.path.front(), goalCentre = plan.path.back();
  std::vector<engine::Vec2> path = {start};
  if (plan.path.size() > 2) {
    if (!clear(start, plan.path[1])) path.push_back(startCentre);
    path.insert(path.end(), plan.path.begin() + 1, plan.path.end() - 1);
    if (!clear(path.back(), goal)) path.push_back(goalCentre);
  } else if (!clear(start, goal)) {
    path.push_back(startCentre);
    if (goalCentre != startCentre) path.push_back(goalCentre);
  }
  path.push_back(goal);
  // An end on its cell's centre, or on the next turn, is one point, not a segment of no length.
  path.erase(std::unique(path.begin(), path.end()), path.end());
  const std::size_t touching = FirstTouchingSegment(path, grid.Radius(), shapes);
  if (touching < path.size()) {
    plan.path.clear();
    plan.problem = touching == 0 ? "the start is too near an obstacle for the planning grid: "
                                   "lower planner.navigation.resolution"
                                 : "the goal is too near an obstacle for the planning grid: "
                                   "lower planner.navigation.resolution";
    return plan;
  }
  plan.path = std::move(path);
  return plan;
}

std::size_t FirstTouchingSegment(std::span<const engine::Vec2> path, double radius,
                                 std::span<const PlacedShape> shapes) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (const PlacedShape& placed : shapes) {
      if (engine::SweptGap(path[k], path[k + 1], radius, *placed.shape, placed.pose, placed.pose,
                           0.0) < 0.0) {
        return k;
      }
    }
  }
  return path.size();
}

}  // namespace game
