// DE rand/1/bin with Deb's rules (method §3) on problems with known optima.
#include "game/planners/differential_evolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using Vector3 = Eigen::Vector3d;
using Vector2 = Eigen::Vector2d;

// Below's remainder by direct computation is x % n for every x, worked out here with %.
TEST(RandomBelow, BoundedDrawsAreThoseOfTheDivisions) {
  std::mt19937_64 bits(7);
  for (const std::uint64_t n :
       {std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{3}, std::uint64_t{20},
        std::uint64_t{1000003}, (std::uint64_t{1} << 32) + 1, UINT64_MAX / 3, UINT64_MAX - 1,
        UINT64_MAX}) {
    const game::Random::Bounded bounded(n);
    EXPECT_EQ(bounded.Limit(), UINT64_MAX - UINT64_MAX % n) << n;
    for (const std::uint64_t x : {std::uint64_t{0}, n - 1, n, 2 * n + 1, UINT64_MAX}) {
      EXPECT_EQ(bounded.Remainder(x), x % n) << x << " mod " << n;
    }
    for (int i = 0; i < 20000; ++i) {
      const std::uint64_t x = bits();
      ASSERT_EQ(bounded.Remainder(x), x % n) << x << " mod " << n;
    }
  }
  // The same stream of values as Below(n).
  game::Random a(11), b(11);
  const game::Random::Bounded twenty(20);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.Below(twenty), b.Below(20));
}

TEST(DebRules, FeasibleBeatsInfeasibleWhateverTheObjective) {
  EXPECT_TRUE(game::DebBetter({100.0, 0.0}, {0.0, 1.0}));
  EXPECT_FALSE(game::DebBetter({0.0, 1.0}, {100.0, 0.0}));
}

TEST(DebRules, TwoFeasibleCompareByObjective) {
  EXPECT_TRUE(game::DebBetter({1.0, 0.0}, {2.0, 0.0}));
  EXPECT_FALSE(game::DebBetter({2.0, 0.0}, {1.0, 0.0}));
  EXPECT_FALSE(game::DebBetter({1.0, 0.0}, {1.0, 0.0}));  // a tie is not "better"
}

TEST(DebRules, TwoInfeasibleCompareByViolationNotObjective) {
  EXPECT_TRUE(game::DebBetter({50.0, 1.0}, {0.0, 3.0}));
  EXPECT_FALSE(game::DebBetter({0.0, 3.0}, {50.0, 1.0}));
  EXPECT_FALSE(game::DebBetter({0.0, 2.0}, {9.0, 2.0}));
}

TEST(DifferentialEvolution, FindsTheMinimumOfTheSphere) {
  game::Random random(42);
  game::DeSettings settings;
  settings.generations = 200;
  const auto result = game::MinimiseDe<3>(
      [](const Vector3& x) {
        return game::Evaluation{x.squaredNorm(), 0.0};
      },
      Vector3(-5, -5, -5), Vector3(5, 5, 5), settings, random);
  EXPECT_LT(result.best.norm(), 1e-4);
  EXPECT_EQ(result.evaluations, 20u * 201u);
  EXPECT_EQ(result.population.size(), 20u);
}

TEST(DifferentialEvolution, FindsTheMinimumOfRosenbrockIn3D) {
  game::Random random(7);
  game::DeSettings settings;
  settings.populationSize = 30;
  settings.generations = 2000;
  // With F = 0.5 about half of all seeds stagnate in Rosenbrock's curved valley (a known DE
  // behaviour); F = 0.7 converged for each of 50 seeds tried.
  settings.F = 0.7;
  settings.CR = 0.9;
  const auto rosenbrock = [](const Vector3& x) {
    double f = 0.0;
    for (int i = 0; i < 2; ++i) {
      f += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
    }
    return game::Evaluation{f, 0.0};
  };
  const auto result =
      game::MinimiseDe<3>(rosenbrock, Vector3(-2, -2, -2), Vector3(2, 2, 2), settings, random);
  EXPECT_NEAR(result.best[0], 1.0, 1e-3);
  EXPECT_NEAR(result.best[1], 1.0, 1e-3);
  EXPECT_NEAR(result.best[2], 1.0, 2e-3);
  EXPECT_LT(result.evaluation.objective, 1e-6);
}

TEST(DifferentialEvolution, RespectsAConstraintThatExcludesTheUnconstrainedOptimum) {
  // min x^2 + y^2 subject to x + y >= 1: the unconstrained optimum (0, 0) is infeasible, the
  // constrained one is (0.5, 0.5) with f = 0.5. phi = max(0, 1 - x - y)^2 (method §3, eq. 17).
  game::Random random(3);
  game::DeSettings settings;
  settings.populationSize = 30;
  settings.generations = 400;
  const auto result = game::MinimiseDe<2>(
      [](const Vector2& x) {
        const double g = 1.0 - x[0] - x[1];
        return game::Evaluation{x.squaredNorm(), g > 0.0 ? g * g : 0.0};
      },
      Vector2(-3, -3), Vector2(3, 3), settings, random);
  EXPECT_TRUE(result.evaluation.Feasible());
  EXPECT_NEAR(result.best[0], 0.5, 2e-3);
  EXPECT_NEAR(result.best[1], 0.5, 2e-3);
  EXPECT_NEAR(result.evaluation.objective, 0.5, 1e-4);
}

TEST(DifferentialEvolution, AnInfeasibleProblemEndsWithTheLeastViolation) {
  game::Random random(5);
  game::DeSettings settings;
  const auto result = game::MinimiseDe<2>(
      [](const Vector2& x) {
        return game::Evaluation{-x[0], 1.0 + std::abs(x[1] - 0.25)};
      },
      Vector2(-1, -1), Vector2(1, 1), settings, random);
  EXPECT_FALSE(result.evaluation.Feasible());
  EXPECT_NEAR(result.best[1], 0.25, 1e-3);
}

TEST(DifferentialEvolution, TheSameSeedGivesTheSameResultAndAnotherSeedAnother) {
  game::DeSettings settings;
  settings.generations = 20;
  auto run = [&](std::uint64_t seed) {
    game::Random random(seed);
    return game::MinimiseDe<3>(
        [](const Vector3& x) {
          return game::Evaluation{std::abs(x.sum() - 1.0), 0.0};
        },
        Vector3(0, 0, 0), Vector3(1, 1, 1), settings, random);
  };
  EXPECT_EQ(run(11).best, run(11).best);
  EXPECT_NE(run(11).best, run(12).best);
}

TEST(DifferentialEvolution, EveryRepairKeepsCandidatesInTheBox) {
  for (const auto repair : {game::BoundRepair::Resample, game::BoundRepair::Clip}) {
    game::Random random(9);
    game::DeSettings settings;
    settings.generations = 50;
    settings.F = 2.0;  // wild mutants leave the box often
    settings.repair = repair;
    const Vector3 lower(-1, 0, 0);
    const Vector3 upper(1, 1, 10);
    int outside = 0;
    int onBound = 0;
    game::MinimiseDe<3>(
        [&](const Vector3& x) {
          outside += ((x.array() < lower.array()) || (x.array() > upper.array())).any() ? 1 : 0;
          onBound += ((x.array() == lower.array()) || (x.array() == upper.array())).any() ? 1 : 0;
          return game::Evaluation{-x.sum(), 0.0};  // optimum at the upper corner
        },
        lower, upper, settings, random);
    EXPECT_EQ(outside, 0);
    // Clipping puts mutants exactly on the bound; uniform re-sampling practically never does.
    if (repair == game::BoundRepair::Clip) {
      EXPECT_GT(onBound, 0);
    } else {
      EXPECT_EQ(onBound, 0);
    }
  }
}

}  // namespace
