// Differential Evolution rand/1/bin with Deb's feasibility rules (method §3, Algorithm 2).
// Generic: it minimises any objective over a box and knows nothing of robots.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/assert.h"
#include "game/core/random.h"

namespace game {

/// An objective value and its constraint violation phi (method §3, eq. 17); feasible iff phi == 0.
struct Evaluation {
  double objective = 0.0;
  double violation = 0.0;
  bool Feasible() const { return violation <= 0.0; }
};

/// Deb's feasibility rules (method §3): true if a is strictly better than b. A feasible point
/// beats an infeasible one; two feasible compare by objective; two infeasible by violation.
inline bool DebBetter(const Evaluation& a, const Evaluation& b) {
  if (a.Feasible() != b.Feasible()) return a.Feasible();
  if (a.Feasible()) return a.objective < b.objective;
  return a.violation < b.violation;
}

/// What to do with a mutant coordinate outside the box (the paper does not say; method §3).
enum class BoundRepair {
  Resample,  ///< draw it again uniformly in the box (default)
  Clip,      ///< move it to the nearest bound
};

/// DE's settings; defaults are the paper's (method §3).
struct DeSettings {
  int populationSize = 20;  ///< NP, at least 4 (rand/1 needs i, r1, r2, r3 all different)
  int generations = 100;    ///< G_max
  double F = 0.5;           ///< differential weight
  double CR = 0.5;          ///< crossover rate
  BoundRepair repair = BoundRepair::Resample;
};

/// The outcome of one minimisation.
template <int Dim>
struct DeResult {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  Vector best;            ///< the best of the final population by Deb's rules
  Evaluation evaluation;  ///< its evaluation
  std::uint64_t evaluations = 0;
  std::vector<Vector> population;  ///< the final population, best included
  std::vector<Vector> initial;     ///< the random initial population
};

/// The selections of one minimisation, for checking that two ways of evaluating decide alike:
/// per generation and target, 1 if the trial replaced its target.
using DeSelections = std::vector<std::uint8_t>;

/// Minimises over [lower, upper] with DE rand/1/bin (method §3, eqs. 15-16), evaluating a
/// generation at a time: evaluate(points, bounds, scores) sets scores[i] for points[i]. A trial
/// whose violation exceeds bounds[i] (its target's) can never replace its target by Deb's rules,
/// so evaluate may stop early and leave any violation above bounds[i] and no objective there;
/// the initial population's bounds are infinite. Every draw comes from random, in the order
/// MinimiseDe makes them, so the same seed gives the same result. If selections is given, every
/// selection is appended to it.
template <int Dim, typename BatchObjective>
DeResult<Dim> MinimiseDeBatch(BatchObjective&& evaluate, const Eigen::Matrix<double, Dim, 1>& lower,
                              const Eigen::Matrix<double, Dim, 1>& upper,
                              const DeSettings& settings, Random& random,
                              DeSelections* selections = nullptr) {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  const int np = settings.populationSize;
  ENGINE_ASSERT(np >= 4 && settings.generations >= 0);
  ENGINE_ASSERT((lower.array() <= upper.array()).all());

  DeResult<Dim> result;
  std::vector<Vector> population(np);
  std::vector<Evaluation> scores(np);
  for (int i = 0; i < np; ++i) {
    for (int j = 0; j < Dim; ++j) population[i][j] = random.Uniform(lower[j], upper[j]);
  }
  std::vector<double> bounds(np, INFINITY);
  evaluate(std::span<const Vector>(population), std::span<const double>(bounds),
           std::span<Evaluation>(scores));
  result.evaluations = np;
  result.initial = population;

  std::vector<Vector> trials(np);
  std::vector<Evaluation> trialScores(np);
  const Random::Bounded member(static_cast<std::uint64_t>(np)), coordinate(Dim);
  for (int generation = 0; generation < settings.generations; ++generation) {
    // Trials use only the previous generation, so all of them can be drawn first.
    for (int i = 0; i < np; ++i) {
      int r1, r2, r3;
      do r1 = static_cast<int>(random.Below(member));
      while (r1 == i);
      do r2 = static_cast<int>(random.Below(member));
      while (r2 == i || r2 == r1);
      do r3 = static_cast<int>(random.Below(member));
      while (r3 == i || r3 == r1 || r3 == r2);
      Vector mutant = population[r1] + settings.F * (population[r2] - population[r3]);  // eq. 15
      for (int j = 0; j < Dim; ++j) {
        if (mutant[j] >= lower[j] && mutant[j] <= upper[j]) continue;
        mutant[j] = settings.repair == BoundRepair::Clip ? std::clamp(mutant[j], lower[j], upper[j])
                                                         : random.Uniform(lower[j], upper[j]);
      }
      const int jRand = static_cast<int>(random.Below(coordinate));
      trials[i] = population[i];
      for (int j = 0; j < Dim; ++j) {
        // eq. 16; a select, not a branch: the draw is a coin toss no predictor can learn.
        const bool crossed = random.Uniform01() < settings.CR || j == jRand;
        trials[i][j] = crossed ? mutant[j] : trials[i][j];
      }
      bounds[i] = scores[i].violation;
    }
    evaluate(std::span<const Vector>(trials), std::span<const double>(bounds),
             std::span<Evaluation>(trialScores));
    result.evaluations += np;
    for (int i = 0; i < np; ++i) {
      // The trial replaces its target unless the target is strictly better.
      const bool keepTarget = DebBetter(scores[i], trialScores[i]);
      if (!keepTarget) {
        population[i] = trials[i];
        scores[i] = trialScores[i];
      }
      if (selections != nullptr) selections->push_back(keepTarget ? 0 : 1);
    }
  }

  int best = 0;
  for (int i = 1; i < np; ++i) {
    if (DebBetter(scores[i], scores[best])) best = i;
  }
  result.best = population[best];
  result.evaluation = scores[best];
  result.population = std::move(population);
  return result;
}

/// Minimises objective over [lower, upper] with DE rand/1/bin (method §3, eqs. 15-16).
/// objective maps a Vector to an Evaluation. Every draw comes from random, so the same
/// seed gives the same result.
template <int Dim, typename Objective>
DeResult<Dim> MinimiseDe(Objective&& objective, const Eigen::Matrix<double, Dim, 1>& lower,
                         const Eigen::Matrix<double, Dim, 1>& upper, const DeSettings& settings,
                         Random& random) {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  return MinimiseDeBatch<Dim>(
      [&](std::span<const Vector> points, std::span<const double>, std::span<Evaluation> scores) {
        for (std::size_t i = 0; i < points.size(); ++i) scores[i] = objective(points[i]);
      },
      lower, upper, settings, random);
}

}  // namespace game
