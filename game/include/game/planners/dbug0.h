// D-Bug0 (method §3): Bug0 whose parameters p = [s, g1, g2] are re-optimised by Differential
// Evolution on every tick an obstacle is nearer than d_min.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "game/core/random.h"
#include "game/planners/bug0.h"
#include "game/planners/differential_evolution.h"
#include "game/planners/rollout.h"
#include "game/robot/brain.h"
#include "game/robot/prediction.h"

namespace game {

/// D-Bug0's settings; defaults are the paper's (method §3). Read from block `planner.dbug0` by
/// Dbug0SettingsFrom; the limits are in that block's table (dbug0.cpp).
struct Dbug0Settings {
  using Vector = Eigen::Vector3d;

  DeSettings de;
  int horizonSteps = 10;  ///< h
  /// The box for p = [s, g1, g2] (method §3, as reordered there).
  Vector lower{-1.0, 0.0, 0.0};
  Vector upper{1.0, 1.0, 10.0};
  Prediction prediction = Prediction::Oracle;
  /// m: the surface distance every rollout step must keep from each obstacle (ours, issue 30;
  /// 0 is eq. 14 as the paper has it: docs/method.md, Extensions).
  double safetyMargin = 0.0;
  /// eq. 14 tested over every moment between the rollout's ticks too (ours; off: at the ticks,
  /// as the paper has it).
  bool swept = false;
  /// Optimise also while the parameters in use, rolled out over the horizon, would touch an
  /// obstacle (ours; off: only while d_obs < d_min, method §3 "When").
  bool predictedContactTrigger = false;
  /// On the ticks it optimises, the goal law's gain is min(d_g / 2, g1), so that DE can slow
  /// the robot before an obstacle is within d_min; in every rollout step too (ours; off: d_g / 2,
  /// method §2).
  bool capGoalGain = false;
};

/// The defaults of the variant dbug0-safe (block `planner.dbug0_safe`): the extensions the
/// measurements of docs/method.md (Extensions) chose, the rest as the paper has it.
struct Dbug0SafeSettings : Dbug0Settings {
  Dbug0SafeSettings();
};

/// D-Bug0's settings as a scenario's planner section holds them.
Dbug0Settings Dbug0SettingsFrom(const PlannerSettings& settings);
/// dbug0-safe's, from its block `planner.dbug0_safe`.
Dbug0Settings Dbug0SafeSettingsFrom(const PlannerSettings& settings);

/// Bug0's parameters for a design vector: s mapped to +1 if s >= 0 else -1 (method §3, eq. 18).
Bug0Params ParamsFromDesign(const Dbug0Settings::Vector& p);

/// One tick's optimisation problem: where the robot is and what it expects around it.
struct Dbug0Problem {
  engine::Pose2 pose;
  RolloutModel model;
  ObstacleForecast forecast;
};

/// Sets problem up for the state a brain sees: pose, rollout model and obstacle forecast.
void BuildProblem(const BrainInput& input, const Dbug0Settings& settings, double dMin,
                  engine::DistanceMode obstacleDistance, Dbug0Problem& problem);

/// The objective J (eq. 13) and violation phi (eq. 17 over eq. 14) of p in a problem;
/// scratch is the rollout's working memory.
Evaluation EvaluateDesign(const Dbug0Problem& problem, const Dbug0Settings::Vector& p,
                          std::vector<double>& scratch);

/// How OptimiseBug0 evaluates DE's candidates. Both decide every selection alike (a test checks
/// a paper run's), so both give the same result.
enum class Dbug0Evaluation {
  Vector,     ///< a generation at a time through RolloutBatch, in SIMD lanes where it can
  Scalar,     ///< the same one candidate at a time
  Reference,  ///< one whole Rollout per candidate (the path before RolloutBatch)
};

/// Runs DE on one problem (method §3, Algorithm 2); selections as MinimiseDeBatch's.
/// With a spare thread, a generation's rollouts take both threads (the same result).
DeResult<3> OptimiseBug0(const Dbug0Problem& problem, const Dbug0Settings& settings, Random& random,
                         Dbug0Evaluation evaluation = Dbug0Evaluation::Vector,
                         DeSelections* selections = nullptr, engine::SpareThread* spare = nullptr);

/// What the last optimisation looked at, for display: the rollout of every member of DE's
/// initial (random) and final populations, and of the one chosen.
struct Dbug0Trace {
  std::uint64_t tick = 0;
  std::vector<std::vector<engine::Pose2>> candidates;
  std::vector<engine::Pose2> chosen;
};

/// The D-Bug0 brain: optimises while d_obs < d_min; otherwise keeps the last optimised p,
/// starting from the fixed Bug0 defaults (method §3, our reading).
class Dbug0Brain final : public Brain {
 public:
  Dbug0Brain(const Dbug0Settings& settings, const Bug0Params& initial, double dMin,
             engine::DistanceMode obstacleDistance, std::uint64_t seed);
  BrainDecision Decide(const BrainInput& input) override;
  engine::DistanceMode Sensing() const override { return m_obstacleDistance; }

  /// Keep a Dbug0Trace of each optimisation (costs a rollout per candidate; off by default).
  void SetTracing(bool on) override { m_tracing = on; }
  /// The last optimisation's rollouts (the initial and final populations, and the chosen one)
  /// and the d_min circle.
  void Draw(BrainCanvas& canvas, const engine::Pose2& robot) const override;
  /// The trace of the last optimisation, if tracing was on for it.
  const std::optional<Dbug0Trace>& LastTrace() const { return m_trace; }

 private:
  Dbug0Settings m_settings;
  Bug0Params m_params;
  double m_dMin;
  engine::DistanceMode m_obstacleDistance;
  Random m_random;
  Dbug0Evaluation m_evaluation;
  Dbug0Problem m_problem;  // reused every tick so its buffers are allocated once
  std::vector<double> m_scratch;
  std::unique_ptr<engine::SpareThread> m_spare;  // if PlanningThreads() is 2
  bool m_tracing = false;
  std::optional<Dbug0Trace> m_trace;
};

}  // namespace game
