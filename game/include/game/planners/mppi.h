// Model predictive path integral control (G. Williams, P. Drews, B. Goldfain, J. M. Rehg,
// E. A. Theodorou, "Information Theoretic MPC for Model-Based Reinforcement Learning", ICRA
// 2017), as a baseline planner: K control sequences sampled around the previous plan shifted
// by a tick, rolled out with the live robot's kinematics and limits against the predicted
// obstacles, and averaged with weights exp(-cost / lambda).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "game/core/random.h"
#include "game/core/settings.h"
#include "game/robot/brain.h"
#include "game/robot/kinematics.h"
#include "game/robot/prediction.h"

namespace game {

/// MPPI's settings (block planner.mppi, declared in mppi.cpp); defaults ours (docs/planners.md).
struct MppiSettings {
  int samples = 1000;  ///< K
  int horizon = 30;    ///< T, ticks
  double sigmaV = 0.2;
  double sigmaOmega = 0.8;
  double lambda = 0.1;          ///< temperature of the weights
  double goalWeight = 1.0;      ///< per m of distance to the goal, at every step
  double collisionCost = 1000;  ///< per obstacle in contact, at every step
  double effortWeight = 0.01;   ///< per (m/s)^2 + (rad/s)^2 of the sampled controls
  Prediction prediction = Prediction::Oracle;
  RobotLimits fallback{0.5, 3.0, INFINITY, INFINITY, INFINITY};  ///< sampling bounds
};
MppiSettings MppiSettingsFrom(const PlannerSettings& settings);

/// The normalised weights exp(-(cost_k - min cost) / lambda) / sum (Williams et al., eq. 29).
std::vector<double> MppiWeights(std::span<const double> costs, double lambda);

/// Where an obstacle can touch one of MPPI's samples: within horizon x dt x the larger of the
/// robot's speed and the sampling bound v_max, plus both bounding radii, of the robot's position.
/// MppiBrain forecasts only what can come within it: the same costs to the bit.
ForecastRegion MppiForecastRegion(const BrainInput& input, const MppiSettings& settings);

/// The MPPI planner's brain; its noise comes from the run's seed.
class MppiBrain final : public Brain {
 public:
  MppiBrain(const MppiSettings& settings, std::uint64_t seed);
  BrainDecision Decide(const BrainInput& input) override;
  void SetTracing(bool on) override { m_tracing = on; }
  /// Some of the last step's sampled rollouts, darker the heavier their weight, and the plan.
  void Draw(BrainCanvas& canvas, const engine::Pose2& robot) const override;

 private:
  MppiSettings m_settings;
  Random m_random;
  std::vector<Twist> m_plan;    // T controls, the first applied now
  std::vector<Twist> m_noise;   // K x T perturbations, as clipped to the bounds
  std::vector<double> m_costs;  // K
  ObstacleForecast m_forecast;
  std::vector<double> m_reaches;  // robot radius + each obstacle's bounding radius
  // The previous implementation (game/core/previous_implementation.h): every core distance
  // exact, not only below the disc's reach. The same costs to the bit.
  bool m_exactCores;
  bool m_tracing = false;
  std::vector<std::vector<engine::Vec2>> m_shown;  // sampled rollouts kept for Draw
  std::vector<double> m_shownWeights;
  std::vector<engine::Vec2> m_planPath;
};

}  // namespace game
