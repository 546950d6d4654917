// The global planner's grid and searches on cases worked out by hand: which cells a shape blocks
// or puts in the margin, A*'s octile-optimal cost, Theta*'s straight line, the way round a wall,
// the margin's opening near the ends, no path, and the exact check.
#include "game/planners/global_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using game::GridSearch;
using game::NavigationGrid;
using Cell = NavigationGrid::Cell;
constexpr double kSqrt2 = std::numbers::sqrt2;

TEST(NavigationGrid, ACircleBlocksWithinTheRadiusAndHalfACellsDiagonalAndThenTheMargin) {
  // Cells of 0.1 m from (-1, -1); robot radius 0.1, margin 0.2: Blocked below
  // 0.1 + 0.1 / sqrt 2 = 0.1707 m from the surface, Margin below 0.3707 m.
  NavigationGrid grid({-1.0, -1.0}, 20, 20, 0.1, 0.1, 0.2);
  const engine::Shape circle = engine::CircleShape{0.5};
  grid.Stamp(circle, {0.0, 0.0, 0.0});
  // Centres on the row y = 0.05: (0.55, 0.05) is 0.0523 m from the surface, (0.65, 0.05) 0.1519,
  // (0.75, 0.05) 0.2517, (0.95, 0.05) 0.4513.
  EXPECT_EQ(grid.At(15, 10), Cell::Blocked);
  EXPECT_EQ(grid.At(16, 10), Cell::Blocked);
  EXPECT_EQ(grid.At(17, 10), Cell::Margin);
  EXPECT_EQ(grid.At(19, 10), Cell::Free);
  EXPECT_EQ(grid.At(10, 10), Cell::Blocked);  // inside
  EXPECT_EQ(grid.At(0, 0), Cell::Free);       // (-0.95, -0.95): 0.843 m away
}

TEST(NavigationGrid, AMapBlocksTheCellsNearItsOccupiedCells) {
  // A 4 x 1 map of 1 m cells with cell 2 occupied ([2, 3] x [0, 1]), at (0, 0). On a grid of
  // 0.5 m cells, radius 0.1 (Blocked below 0.1 + 0.354 = 0.454 m): centre (1.25, 0.25) is 0.75 m
  // from it, (1.75, 0.25) 0.25 m, (3.25, 0.75) 0.25 m, (3.75, 0.75) 0.75 m.
  auto map =
      std::make_shared<engine::OccupancyGrid>(4, 1, 1.0, std::vector<std::uint8_t>{0, 0, 1, 0});
  NavigationGrid grid({0.0, 0.0}, 8, 2, 0.5, 0.1, 0.0);
  grid.Stamp(engine::GridShape{map}, {0.0, 0.0, 0.0});
  EXPECT_EQ(grid.At(2, 0), Cell::Free);
  EXPECT_EQ(grid.At(3, 0), Cell::Blocked);
  EXPECT_EQ(grid.At(4, 0), Cell::Blocked);  // inside
  EXPECT_EQ(grid.At(6, 1), Cell::Blocked);
  EXPECT_EQ(grid.At(7, 1), Cell::Free);
}

TEST(GridSearch, AStarOnAnEmptyGridCostsTheOctileDistanceAndThetaStarTheStraightLine) {
  NavigationGrid grid({0.0, 0.0}, 10, 10, 1.0, 0.2, 0.0);
  game::GridSearchSpace space;
  // From cell (0, 0) to cell (3, 1): 2 straight steps and one diagonal, 2 + sqrt 2 m, turning
  // once; any-angle, sqrt(3^2 + 1^2).
  const auto astar =
      game::SearchGrid(grid, {}, {0.5, 0.5}, {3.5, 1.5}, {GridSearch::AStar, 1.0}, space);
  ASSERT_FALSE(astar.path.empty()) << astar.problem;
  EXPECT_NEAR(astar.Length(), 2.0 + kSqrt2, 1e-12);
  EXPECT_EQ(astar.path.size(), 3u);
  const auto theta =
      game::SearchGrid(grid, {}, {0.5, 0.5}, {3.5, 1.5}, {GridSearch::ThetaStar, 1.0}, space);
  ASSERT_EQ(theta.path.size(), 2u);
  EXPECT_NEAR(theta.Length(), std::sqrt(10.0), 1e-12);
}

// A 7 x 5 grid of 1 m cells, radius 0.2 (Blocked below 0.2 + 0.707 = 0.907 m) and a wall
// [2.9, 3.1] x [0, 3]: centres 0.4 m from it on either side, and (2.5, 3.5), (3.5, 3.5) 0.64 m
// from its top corners, are Blocked; the top row is the only way across.
struct WallScene {
  explicit WallScene(double margin) : grid({0.0, 0.0}, 7, 5, 1.0, 0.2, margin) {
    grid.Stamp(wall, pose);
  }
  engine::Shape wall = engine::MakeBox(0.2, 3.0);
  engine::Pose2 pose{3.0, 1.5, 0.0};
  NavigationGrid grid;
  std::vector<game::PlacedShape> Shapes() const { return {{&wall, pose}}; }
};

TEST(GridSearch, AStarGoesRoundAWallByTheOctileShortestWay) {
  WallScene scene(0.0);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(scene.grid.At(2, static_cast<std::size_t>(j)), Cell::Blocked) << j;
    EXPECT_EQ(scene.grid.At(3, static_cast<std::size_t>(j)), Cell::Blocked) << j;
  }
  EXPECT_EQ(scene.grid.At(2, 4), Cell::Free);
  game::GridSearchSpace space;
  const auto shapes = scene.Shapes();
  // Through cells (2, 4) and (3, 4): (0, 0) to (2, 4) costs 2 + 2 sqrt 2, one step across, then
  // (3, 4) to (6, 0) costs 1 + 3 sqrt 2: 4 + 5 sqrt 2 in all.
  const auto plan =
      game::SearchGrid(scene.grid, shapes, {0.5, 0.5}, {6.5, 0.5}, {GridSearch::AStar, 1.0}, space);
  ASSERT_FALSE(plan.path.empty()) << plan.problem;
  EXPECT_NEAR(plan.Length(), 4.0 + 5.0 * kSqrt2, 1e-12);
  EXPECT_EQ(game::FirstTouchingSegment(plan.path, 0.2, shapes), plan.path.size());
  // Any-angle it is shorter, and as clear; no path through the crossing's cells (y >= 4 for
  // x in [2, 4]) is shorter than 3.808 + 2 + 4.301 m.
  const auto theta = game::SearchGrid(scene.grid, shapes, {0.5, 0.5}, {6.5, 0.5},
                                      {GridSearch::ThetaStar, 1.0}, space);
  ASSERT_FALSE(theta.path.empty());
  EXPECT_LT(theta.Length(), plan.Length() - 0.4);
  EXPECT_GT(theta.Length(), 10.109);
  EXPECT_EQ(game::FirstTouchingSegment(theta.path, 0.2, shapes), theta.path.size());
  EXPECT_GT(plan.expanded, 0u);
}

TEST(NavigationGrid, AMarginCellsLevelFallsLinearlyFromTheBlockedCellsToTheMarginsEdge) {
  // A margin of 1 m: (1.5, 0.5) is 1.4 m from the wall, 0.507 m into the margin that ends at
  // 1.907 m: level ceil(0.507 x 254) = 129; (2.5, 4.5), 1.55 m away, 0.357 m in: 91.
  WallScene scene(1.0);
  EXPECT_EQ(scene.grid.Level(0 * 7 + 1), 129);
  EXPECT_EQ(scene.grid.Level(4 * 7 + 2), 91);
  EXPECT_EQ(scene.grid.At(0, 0), Cell::Free);  // 2.4 m away
}

TEST(GridSearch, TheMarginIsKeptWhereThereIsRoomAtItsCost) {
  // A pillar of 0.5 m at (3.5, 3.5) on a 7 x 7 grid of 1 m cells, radius 0.1, margin 1 m:
  // Blocked below 0.807 m from it ((3, 3) and its four side neighbours), Margin below 1.807 m
  // ((1, 3): 1.5 m; (2, 2): 0.914 m; (2, 1) and (1, 2): 1.736 m; (3, 1): 1.5 m). From (0, 3) to
  // (6, 3), when the margin costs nothing the shortest way passes under the pillar through
  // (2, 2), (3, 1) and (4, 2): 2 + 4 sqrt 2 m. When it costs much, the way through Free cells
  // only: (0, 2), (1, 1), (2, 0), (3, 0), (4, 0), (5, 1), (6, 2): 4 + 4 sqrt 2 m.
  const engine::Shape pillar = engine::CircleShape{0.5};
  const engine::Pose2 at{3.5, 3.5, 0.0};
  const game::PlacedShape shapes[] = {{&pillar, at}};
  NavigationGrid grid({0.0, 0.0}, 7, 7, 1.0, 0.1, 1.0);
  grid.Stamp(pillar, at);
  EXPECT_EQ(grid.At(2, 3), Cell::Blocked);
  EXPECT_EQ(grid.At(2, 2), Cell::Margin);
  EXPECT_EQ(grid.At(1, 3), Cell::Margin);
  EXPECT_EQ(grid.At(3, 0), Cell::Free);
  game::GridSearchSpace space;
  const auto free =
      game::SearchGrid(grid, shapes, {0.5, 3.5}, {6.5, 3.5}, {GridSearch::AStar, 0.0}, space);
  const auto dear =
      game::SearchGrid(grid, shapes, {0.5, 3.5}, {6.5, 3.5}, {GridSearch::AStar, 1000.0}, space);
  ASSERT_FALSE(free.path.empty());
  ASSERT_FALSE(dear.path.empty());
  EXPECT_NEAR(free.Length(), 2.0 + 4.0 * kSqrt2, 1e-12);
  EXPECT_NEAR(dear.Length(), 4.0 + 4.0 * kSqrt2, 1e-12);
  EXPECT_EQ(game::FirstTouchingSegment(free.path, 0.1, shapes), free.path.size());
}

TEST(GridSearch, TheOnlyWayAcrossThroughTheMarginIsTaken) {
  // With a margin of 1 m the top row's crossing is in the margin: the path crosses it.
  WallScene scene(1.0);
  EXPECT_EQ(scene.grid.At(2, 4), Cell::Margin);
  game::GridSearchSpace space;
  const auto shapes = scene.Shapes();
  const auto plan =
      game::SearchGrid(scene.grid, shapes, {0.5, 0.5}, {6.5, 0.5}, {GridSearch::AStar, 1.0}, space);
  ASSERT_FALSE(plan.path.empty()) << plan.problem;
  EXPECT_GE(plan.Length(), 4.0 + 5.0 * kSqrt2 - 1e-12);
  EXPECT_EQ(game::FirstTouchingSegment(plan.path, 0.2, shapes), plan.path.size());
}

TEST(GridSearch, AGoalWalledInHasNoPathAndOneOutsideTheGridIsSaidToBe) {
  NavigationGrid grid({0.0, 0.0}, 9, 9, 0.5, 0.1, 0.0);
  const engine::Shape ring[] = {
      engine::MakeWall({2, 2}, {3, 2}, 0.1), engine::MakeWall({3, 2}, {3, 3}, 0.1),
      engine::MakeWall({3, 3}, {2, 3}, 0.1), engine::MakeWall({2, 3}, {2, 2}, 0.1)};
  std::vector<game::PlacedShape> shapes;
  for (const auto& wall : ring) {
    grid.Stamp(wall, {});
    shapes.push_back({&wall, {}});
  }
  game::GridSearchSpace space;
  for (const GridSearch search : {GridSearch::AStar, GridSearch::ThetaStar}) {
    const auto plan = game::SearchGrid(grid, shapes, {0.5, 0.5}, {2.5, 2.5}, {search, 1.0}, space);
    EXPECT_TRUE(plan.path.empty());
    EXPECT_FALSE(plan.problem.empty());
  }
  const auto outside =
      game::SearchGrid(grid, shapes, {0.5, 0.5}, {12.0, 0.5}, {GridSearch::AStar, 1.0}, space);
  EXPECT_TRUE(outside.path.empty());
  EXPECT_NE(outside.problem.find("outside"), std::string::npos);
}

TEST(GridSearch, TheExactCheckFindsTheFirstSegmentThatTouches) {
  const engine::Shape pillar = engine::CircleShape{0.3};
  const game::PlacedShape shapes[] = {{&pillar, {2.0, 0.0, 0.0}}};
  // A disc of 0.1 m along y = 0.35 clears the pillar by -0.05 (it touches); along y = 0.45 by
  // 0.05.
  const engine::Vec2 touching[] = {{0, 1}, {0, 0.35}, {4, 0.35}, {4, 1}};
  EXPECT_EQ(game::FirstTouchingSegment(touching, 0.1, shapes), 1u);
  const engine::Vec2 clear[] = {{0, 1}, {0, 0.45}, {4, 0.45}, {4, 1}};
  EXPECT_EQ(game::FirstTouchingSegment(clear, 0.1, shapes), 4u);
}

TEST(GridSearch, ASearchSpaceReusedGivesTheSamePlan) {
  WallScene scene(0.0);
  const auto shapes = scene.Shapes();
  game::GridSearchSpace reused, fresh;
  (void)game::SearchGrid(scene.grid, shapes, {6.5, 4.5}, {0.5, 0.5}, {GridSearch::ThetaStar, 1.0},
                         reused);
  const auto again = game::SearchGrid(scene.grid, shapes, {0.5, 0.5}, {6.5, 0.5},
                                      {GridSearch::ThetaStar, 1.0}, reused);
  const auto first = game::SearchGrid(scene.grid, shapes, {0.5, 0.5}, {6.5, 0.5},
                                      {GridSearch::ThetaStar, 1.0}, fresh);
  ASSERT_EQ(again.path.size(), first.path.size());
  for (std::size_t k = 0; k < first.path.size(); ++k) EXPECT_EQ(again.path[k], first.path[k]);
}

}  // namespace
