// Whether OMPL's asymptotically optimal sampling planners (RRT*, Karaman and Frazzoli 2011; PRM*,
// ibid.) would pay as dbugsim's global planner (issue 27): each plans on the exact geometry (a
// point is free where the robot's disc clears every static shape) for a budget of wall clock,
// and its path's length is set against Lazy Theta*'s on a grid of the same geometry (the robot's
// radius alone, no margin cost), whose own time is the first benchmark. Scenes: the U-trap
// (scenarios/navigation/u_trap.yaml) and the 1,000 x 1,000 cell office floor and maze of
// navigation_benchmark. Counters: solved (the share of tries that found a path in the budget)
// and length_ratio (the mean of a found path's length over Theta*'s).
#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#include <string>
#include <vector>

#include "floor_plan.h"
#include "game/planners/global_planner.h"
#include "game/scenario/scenario.h"
#include "game/world/navigation.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kRadius = 0.075;  // the scenes' robot

// A planning problem: static shapes, a box to sample in, the ends, and Theta*'s length.
struct Problem {
  std::vector<game::StaticShape> shapes;
  engine::Vec2 lo, hi, start, goal;
  double cell = 0.05;
  double reference = 0.0;  // Lazy Theta*'s path length, m
};

double ThetaStarLength(const Problem& problem) {
  const auto width = static_cast<std::size_t>((problem.hi.x - problem.lo.x) / problem.cell);
  const auto height = static_cast<std::size_t>((problem.hi.y - problem.lo.y) / problem.cell);
  game::NavigationGrid grid(problem.lo, width, height, problem.cell, kRadius, 0.0);
  std::vector<game::PlacedShape> placed;
  for (const game::StaticShape& s : problem.shapes) {
    grid.Stamp(s.shape, s.pose);
    placed.push_back({&s.shape, s.pose});
  }
  game::GridSearchSpace space;
  return game::SearchGrid(grid, placed, problem.start, problem.goal,
                          {game::GridSearch::ThetaStar, 0.0}, space)
      .Length();
}

Problem UTrap() {
  const game::Scenario scenario =
      game::LoadScenario(std::string(DBUGSIM_SOURCE_DIR) + "/scenarios/navigation/u_trap.yaml");
  Problem problem{game::StaticShapes(scenario),    {-2.0, -4.0},           {8.0, 4.0},
                  scenario.robot.start.Position(), scenario.goal.position, 0.02};
  problem.reference = ThetaStarLength(problem);
  return problem;
}

Problem Floor(std::size_t room) {
  constexpr std::size_t kN = 1000;
  const double far = (static_cast<double>(kN) - 20.0) * game_bench::kCell;
  Problem problem{{{engine::GridShape{game_bench::FloorPlan(kN, room)}, {}}},
                  {0.0, 0.0},
                  {kN * game_bench::kCell, kN * game_bench::kCell},
                  {20 * game_bench::kCell, 20 * game_bench::kCell},
                  {far, far}};
  problem.reference = ThetaStarLength(problem);
  return problem;
}

const Problem& Scene(int scene) {
  static const Problem problems[] = {UTrap(), Floor(200), Floor(40)};
  return problems[scene];
}
const char* const kScenes[] = {"u_trap", "office floor", "maze"};

bool Free(const Problem& problem, engine::Vec2 p) {
  for (const game::StaticShape& s : problem.shapes) {
    // Only whether the disc overlaps counts: a bounded distance (exact below 0).
    if (engine::ShapeDistance(p, kRadius, s.shape, s.pose, engine::DistanceMode::Surface, 0.0) <
        0.0)
      return false;
  }
  return true;
}

void BM_ThetaStar(benchmark::State& state) {
  const Problem& problem = Scene(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ThetaStarLength(problem));
  state.counters["length_m"] = problem.reference;
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_ThetaStar)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// One try a benchmark iteration, for the budget in ms (range 2); planner 0 RRT*, 1 PRM*.
void BM_Sampling(benchmark::State& state) {
  const Problem& problem = Scene(static_cast<int>(state.range(0)));
  const bool rrt = state.range(1) == 0;
  const double budget = static_cast<double>(state.range(2)) / 1000.0;
  int solved = 0;
  double ratios = 0.0;
  for (auto _ : state) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, problem.lo.x), bounds.setLow(1, problem.lo.y);
    bounds.setHigh(0, problem.hi.x), bounds.setHigh(1, problem.hi.y);
    space->setBounds(bounds);
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker([&](const ob::State* state) {
      const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
      return Free(problem, {values[0], values[1]});
    });
    // Motions checked every half cell of the grid Theta* plans on.
    setup.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * problem.cell /
                                                                    space->getMaximumExtent());
    ob::ScopedState<> start(space), goal(space);
    start[0] = problem.start.x, start[1] = problem.start.y;
    goal[0] = problem.goal.x, goal[1] = problem.goal.y;
    setup.setStartAndGoalStates(start, goal);
    if (rrt) {
      setup.setPlanner(std::make_shared<og::RRTstar>(setup.getSpaceInformation()));
    } else {
      setup.setPlanner(std::make_shared<og::PRMstar>(setup.getSpaceInformation()));
    }
    if (setup.solve(budget) == ob::PlannerStatus::EXACT_SOLUTION) {
      ++solved;
      ratios += setup.getSolutionPath().length() / problem.reference;
    }
  }
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
  state.counters["length_ratio"] = solved > 0 ? ratios / solved : 0.0;
  state.SetLabel(std::string(rrt ? "rrt_star, " : "prm_star, ") + kScenes[state.range(0)]);
}
BENCHMARK(BM_Sampling)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {50, 500}})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // OMPL's one process-wide seed, before any planner draws: the same tries every run.
  ompl::RNG::setSeed(1);
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
