// Occupancy grids: the merged rectangles are exactly the occupied cells, and every distance,
// ray and segment distance equals brute force over all the cells of a random grid.
#include "engine/occupancy_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

namespace {

using engine::Rect;
using engine::Vec2;

constexpr double kH = 0.05;

struct RandomGrid {
  std::size_t width, height;
  std::vector<std::uint8_t> cells;
};

// A grid of random blobs: clusters, not noise, as maps are (and some noise cells too).
RandomGrid MakeRandomGrid(std::uint64_t seed, std::size_t width, std::size_t height) {
  std::mt19937_64 random(seed);
  RandomGrid grid{width, height, std::vector<std::uint8_t>(width * height, 0)};
  for (int blob = 0; blob < 12; ++blob) {
    const std::size_t x0 = random() % width, y0 = random() % height;
    const std::size_t w = 1 + random() % 8, h = 1 + random() % 8;
    for (std::size_t j = y0; j < std::min(height, y0 + h); ++j) {
      for (std::size_t i = x0; i < std::min(width, x0 + w); ++i) grid.cells[j * width + i] = 1;
    }
  }
  for (int noise = 0; noise < 20; ++noise) grid.cells[random() % (width * height)] = 1;
  return grid;
}

Rect Cell(std::size_t i, std::size_t j) {
  return {static_cast<double>(i) * kH, static_cast<double>(j) * kH, static_cast<double>(i + 1) * kH,
          static_cast<double>(j + 1) * kH};
}

// Distance from p to the nearest occupied cell, over every cell.
double BruteDistance(const RandomGrid& g, Vec2 p) {
  double best = INFINITY;
  for (std::size_t j = 0; j < g.height; ++j) {
    for (std::size_t i = 0; i < g.width; ++i) {
      if (g.cells[j * g.width + i]) best = std::min(best, engine::RectDistance(p, Cell(i, j)));
    }
  }
  return best;
}

// Depth of p inside the occupied region: distance to the nearest free cell or the grid's edge.
double BruteDepth(const RandomGrid& g, Vec2 p) {
  const double w = static_cast<double>(g.width) * kH, h = static_cast<double>(g.height) * kH;
  double best = std::min({p.x, w - p.x, p.y, h - p.y});
  for (std::size_t j = 0; j < g.height; ++j) {
    for (std::size_t i = 0; i < g.width; ++i) {
      if (!g.cells[j * g.width + i]) best = std::min(best, engine::RectDistance(p, Cell(i, j)));
    }
  }
  return best;
}

// Where a ray first enters an occupied cell: the least slab entry over every cell.
std::optional<double> BruteRay(const RandomGrid& g, Vec2 o, Vec2 d, double range) {
  std::optional<double> best;
  for (std::size_t j = 0; j < g.height; ++j) {
    for (std::size_t i = 0; i < g.width; ++i) {
      if (!g.cells[j * g.width + i]) continue;
      const Rect r = Cell(i, j);
      double t0 = 0.0, t1 = range;
      bool miss = false;
      for (int a = 0; a < 2 && !miss; ++a) {
        const double oa = a == 0 ? o.x : o.y, da = a == 0 ? d.x : d.y;
        const double lo = a == 0 ? r.minX : r.minY, hi = a == 0 ? r.maxX : r.maxY;
        if (da == 0.0) {
          miss = oa < lo || oa > hi;
          continue;
        }
        double ta = (lo - oa) / da, tb = (hi - oa) / da;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        miss = t0 > t1;
      }
      if (!miss && (!best || t0 < *best)) best = t0;
    }
  }
  return best;
}

TEST(OccupancyGrid, MergedRectanglesCoverExactlyTheOccupiedCellsOnce) {
  const RandomGrid g = MakeRandomGrid(7, 60, 40);
  const engine::OccupancyGrid grid(g.width, g.height, kH, g.cells);
  std::vector<int> covered(g.cells.size(), 0);
  for (const Rect& r : grid.Rectangles()) {
    const auto i0 = static_cast<std::size_t>(std::lround(r.minX / kH));
    const auto i1 = static_cast<std::size_t>(std::lround(r.maxX / kH));
    const auto j0 = static_cast<std::size_t>(std::lround(r.minY / kH));
    const auto j1 = static_cast<std::size_t>(std::lround(r.maxY / kH));
    for (std::size_t j = j0; j < j1; ++j) {
      for (std::size_t i = i0; i < i1; ++i) ++covered[j * g.width + i];
    }
  }
  for (std::size_t k = 0; k < g.cells.size(); ++k) {
    EXPECT_EQ(covered[k], g.cells[k] ? 1 : 0) << "cell " << k % g.width << ", " << k / g.width;
  }
  // Merging is what keeps Box2D's fixtures few: far fewer rectangles than cells.
  EXPECT_LT(grid.Rectangles().size() * 3, grid.OccupiedCount());
}

// The count made before building is the number built, on grids with empty rows between runs
// and on a checkerboard (every cell its own rectangle), worked out by hand: 4 x 3 cells give
// 6 occupied and 6 free rectangles.
TEST(OccupancyGrid, TheRectangleCountIsKnownBeforeTheGridIsBuilt) {
  for (const std::uint64_t seed : {7u, 8u, 9u}) {
    RandomGrid g = MakeRandomGrid(seed, 60, 40);
    for (std::size_t i = 0; i < g.width; ++i) g.cells[5 * g.width + i] = 0;  // an empty row
    const engine::OccupancyGrid grid(g.width, g.height, kH, g.cells);
    EXPECT_EQ(engine::MergedRectangleCount(g.cells, g.width, g.height, 1),
              grid.Rectangles().size());
  }
  std::vector<std::uint8_t> board(12);
  for (std::size_t k = 0; k < board.size(); ++k) board[k] = ((k % 4) + (k / 4)) % 2;
  EXPECT_EQ(engine::MergedRectangleCount(board, 4, 3, 1), 6u);
  EXPECT_EQ(engine::MergedRectangleCount(board, 4, 3, 0), 6u);
  // Full columns merge into one rectangle each across all rows.
  const std::vector<std::uint8_t> columns = {1, 0, 1, 1, 0, 1, 1, 0, 1};
  EXPECT_EQ(engine::MergedRectangleCount(columns, 3, 3, 1), 2u);
  EXPECT_EQ(engine::MergedRectangleCount(columns, 3, 3, 0), 1u);
}

TEST(OccupancyGrid, SignedDistanceIsBruteForceOverEveryCell) {
  const RandomGrid g = MakeRandomGrid(11, 60, 40);
  const engine::OccupancyGrid grid(g.width, g.height, kH, g.cells);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> x(-0.5, 3.5), y(-0.5, 2.5);
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{x(random), y(random)};
    const double outside = BruteDistance(g, p);
    const double expected = outside > 0.0 ? outside : -BruteDepth(g, p);
    Vec2 closest;
    EXPECT_EQ(grid.SignedDistance(p, &closest), expected) << p.x << ", " << p.y;
    EXPECT_NEAR(engine::Distance(p, closest), std::abs(expected), 1e-12);
    inside += expected < 0.0 ? 1 : 0;
  }
  EXPECT_GT(inside, 20);  // the test saw both sides
}

// A bound on the distance (what DWA and MPPI need: only whether it is below something) gives
// the exact distance, and its closest point, wherever that is below the bound, and otherwise
// a value no less than the bound, inside cells and out, beyond the grid, and for bounds at or
// below 0 (which need the depth).
TEST(OccupancyGrid, ABoundedDistanceIsExactBelowItsBoundAndNoLessAboveIt) {
  // 60 x 40 cells, and 1,101 x 1,001, whose table holds blocks of 2 x 2 cells (over 2^20), the
  // last row and column of blocks half beyond the grid.
  for (const auto& [width, height, most] : {std::tuple{60u, 40u, 0.6}, {1101u, 1001u, 6.0}}) {
    const RandomGrid g = MakeRandomGrid(12, width, height);
    const engine::OccupancyGrid grid(g.width, g.height, kH, g.cells);
    std::mt19937_64 random(4);
    std::uniform_real_distribution<double> x(-0.5, width * kH + 0.5), y(-0.5, height * kH + 0.5);
    std::uniform_real_distribution<double> bound(-0.2, most);
    int exact = 0, cut = 0;
    for (int k = 0; k < 4000; ++k) {
      const Vec2 p{x(random), y(random)};
      const double below = bound(random);
      Vec2 closest, bounded{-7.0, -7.0};
      const double expected = grid.SignedDistance(p, &closest);
      const double got = grid.SignedDistance(p, &bounded, below);
      if (expected < below) {
        ASSERT_EQ(got, expected) << p.x << ", " << p.y << " below " << below;
        ASSERT_EQ(bounded, closest);
        ++exact;
      } else {
        ASSERT_GE(got, below) << p.x << ", " << p.y << " below " << below;
        ++cut;
      }
    }
    EXPECT_GT(exact, 400) << width;
    EXPECT_GT(cut, 400) << width;
  }
  // By hand: in a row of 4 cells of 0.05 m the last occupied, from x = 0.01 (in the first
  // cell, whose centre is 0.15 from the occupied one's) it is 0.14 m. The first cell's points are
  // at least 0.15 - 0.05 sqrt(2) = 0.0793 from it (less a millionth): that answers a bound of
  // 0.07; under 0.12 it does not, and the search finds 0.14, which is not under 0.12 either, so
  // 0.12 comes back; under 0.2, 0.14 exactly.
  const engine::OccupancyGrid row(4, 1, kH, {0, 0, 0, 1});
  const double lower = row.SignedDistance({0.01, 0.02}, nullptr, 0.07);
  EXPECT_GE(lower, 0.07);
  EXPECT_NEAR(lower, 3 * kH - std::sqrt(2.0) * kH, 1e-5);
  EXPECT_EQ(row.SignedDistance({0.01, 0.02}, nullptr, 0.12), 0.12);
  EXPECT_EQ(row.SignedDistance({0.01, 0.02}, nullptr, 0.2), row.SignedDistance({0.01, 0.02}));
  EXPECT_NEAR(row.SignedDistance({0.01, 0.02}), 3 * kH - 0.01, 1e-15);
}

TEST(OccupancyGrid, RaysEnterTheFirstOccupiedCellAtTheBruteForceRange) {
  const RandomGrid g = MakeRandomGrid(5, 60, 40);
  const engine::OccupancyGrid grid(g.width, g.height, kH, g.cells);
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> x(-1.0, 4.0), y(-1.0, 3.0), angle(-3.14159, 3.14159);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 o{x(random), y(random)};
    const double a = angle(random);
    const Vec2 d{std::cos(a), std::sin(a)};
    const auto expected = BruteRay(g, o, d, 2.0);
    const auto ray = grid.RayDistance(o, d, 2.0);
    ASSERT_EQ(ray.has_value(), expected.has_value()) << o.x << ", " << o.y << " at " << a;
    if (ray) {
      EXPECT_NEAR(*ray, *expected, 1e-12) << o.x << ", " << o.y << " at " << a;
      ++hits;
    }
  }
  EXPECT_GT(hits, 200);
  // Along a grid line and straight at a wall, by hand: cell (3, 0) occupied, from x = 0.01.
  std::vector<std::uint8_t> cells(8 * 2, 0);
  cells[3] = 1;
  const engine::OccupancyGrid line(8, 2, kH, cells);
  // value_or(NAN): a miss fails the comparison instead of reading an empty optional.
  EXPECT_DOUBLE_EQ(line.RayDistance({0.01, 0.025}, {1.0, 0.0}, 1.0).value_or(NAN), 0.15 - 0.01);
  // Grazing its top edge, and its lower-left corner on a diagonal, still meets the closed cell.
  EXPECT_DOUBLE_EQ(line.RayDistance({0.01, 0.05}, {1.0, 0.0}, 1.0).value_or(NAN), 0.15 - 0.01);
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(line.RayDistance({0.10, -0.05}, {s, s}, 1.0).value_or(NAN), 0.05 * std::sqrt(2.0),
              1e-15);
  EXPECT_FALSE(line.RayDistance({0.01, 0.025}, {-1.0, 0.0}, 1.0));
  EXPECT_FALSE(line.RayDistance({0.01, 0.025}, {1.0, 0.0}, 0.13));                 // out of range
  EXPECT_EQ(line.RayDistance({0.16, 0.025}, {1.0, 0.0}, 1.0).value_or(NAN), 0.0);  // from inside
}

TEST(OccupancyGrid, SegmentDistanceIsBruteForceOverEveryCell) {
  const RandomGrid g = MakeRandomGrid(13, 60, 40);
  const engine::OccupancyGrid grid(g.width, g.height, kH, g.cells);
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> x(-0.5, 3.5), y(-0.5, 2.5), step(-0.3, 0.3);
  for (int k = 0; k < 500; ++k) {
    const Vec2 a{x(random), y(random)};
    const Vec2 b = a + Vec2{step(random), step(random)};
    double expected = INFINITY;
    for (std::size_t j = 0; j < g.height; ++j) {
      for (std::size_t i = 0; i < g.width; ++i) {
        if (g.cells[j * g.width + i]) {
          expected = std::min(expected, engine::SegmentRectDistance(a, b, Cell(i, j)));
        }
      }
    }
    EXPECT_EQ(grid.SegmentDistance(a, b), expected);
  }
}

TEST(OccupancyGrid, RectangleDistancesByHand) {
  const Rect r{0.0, 0.0, 2.0, 1.0};
  EXPECT_EQ(engine::RectDistance({3.0, 2.0}, r), std::sqrt(2.0));           // off a corner
  EXPECT_EQ(engine::RectDistance({1.0, 1.5}, r), 0.5);                      // above an edge
  EXPECT_EQ(engine::RectDistance({1.0, 0.5}, r), 0.0);                      // inside
  EXPECT_EQ(engine::SegmentRectDistance({-1.0, 2.0}, {3.0, 2.0}, r), 1.0);  // passing over
  EXPECT_EQ(engine::SegmentRectDistance({-1.0, 0.5}, {3.0, 0.5}, r), 0.0);  // through
  // From (3, 3) to (4, 1), nearest the corner (2, 1) at (3.6, 1.8).
  EXPECT_NEAR(engine::SegmentRectDistance({3.0, 3.0}, {4.0, 1.0}, r), std::sqrt(3.2), 1e-15);
}

}  // namespace
