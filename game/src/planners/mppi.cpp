// MPPI (Williams et al. 2017).
#include "game/planners/mppi.h"

#include <algorithm>
#include <cmath>

#include "game/core/previous_implementation.h"
#include "game/planners/planner.h"
#include "game/planners/shared_settings.h"

namespace game {

namespace {

using M = MppiSettings;
const SettingsTable<M> kSettings(
    "planner.mppi",
    {bind::Integer<M>("samples", &M::samples, 1, 100000, "K: control sequences sampled per tick"),
     bind::Integer<M>("horizon", &M::horizon, 1, 10000, "T: ticks each sequence looks ahead"),
     bind::Real<M>("sigma_v", &M::sigmaV, 0.0, 1e6, "noise on v, m/s (standard deviation)"),
     bind::Real<M>("sigma_omega", &M::sigmaOmega, 0.0, 1e6,
                   "noise on omega, rad/s (standard deviation)"),
     bind::Real<M>("lambda", &M::lambda, 0.0, 1e9, "temperature of the weights exp(-cost / lambda)",
                   "", true),
     bind::Real<M>("goal_weight", &M::goalWeight, 0.0, 1e9,
                   "cost per m from the goal, at every step"),
     bind::Real<M>("collision_cost", &M::collisionCost, 0.0, 1e12,
                   "cost per obstacle in contact, at every step"),
     bind::Real<M>("effort_weight", &M::effortWeight, 0.0, 1e9,
                   "cost per (m/s)^2 + (rad/s)^2 of control, at every step"),
     bind::PredictionOf<M>(&M::prediction),
     bind::FallbackLimit<M>("v_max", &M::fallback, &RobotLimits::vMax, "v, m/s (sampling)"),
     bind::FallbackLimit<M>("omega_max", &M::fallback, &RobotLimits::omegaMax,
                            "omega, rad/s (sampling)"),
     bind::ByKey<M>(SeedSetting("seed", 1, "the run's seed when none is given"))});

WorkEstimate MppiWork(const PlannerSettings& settings, double) {
  const MppiSettings m = MppiSettingsFrom(settings);
  return {static_cast<double>(m.samples) * m.horizon,
          "planner.mppi: samples " + std::to_string(m.samples) + " x horizon " +
              std::to_string(m.horizon),
          "lower samples or horizon"};
}

[[maybe_unused]] const bool kRegistered = RegisterPlanner({
    .variants = {{"mppi",
                  "MPPI (Williams et al. 2017): sampled control sequences averaged by "
                  "exp(-cost / lambda), re-planned every tick",
                  {}}},
    .settingsBlocks = {"planner.mppi"},
    .optimises = true,
    .values = {{"v_chosen",
                engine::FieldType::F64,
                "v of the plan's first control, m/s (vx for a holonomic robot)",
                {}},
               {"omega_chosen",
                engine::FieldType::F64,
                "its omega, rad/s (vy, m/s, for a holonomic robot)",
                {}},
               {"min_cost", engine::FieldType::F64, "cost of the best sample", {}},
               {"effective_samples",
                engine::FieldType::F64,
                "1 / sum of squared weights: how many samples carried the average",
                {}}},
    .seedSetting = "planner.mppi.seed",
    .make = [](const PlannerContext& context) -> std::unique_ptr<Brain> {
      return std::make_unique<MppiBrain>(MppiSettingsFrom(context.settings), context.seed);
    },
    .models = {RobotModel::DifferentialDrive, RobotModel::Unicycle, RobotModel::Holonomic},
    .work = MppiWork,
});

// Rollouts drawn in the editor: enough to see the spread, few enough to draw every frame.
constexpr int kShownRollouts = 100;

}  // namespace

MppiSettings MppiSettingsFrom(const PlannerSettings& settings) { return kSettings.Read(settings); }

std::vector<double> MppiWeights(std::span<const double> costs, double lambda) {
  const double best = *std::min_element(costs.begin(), costs.end());
  std::vector<double> weights(costs.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < costs.size(); ++k) {
    weights[k] = std::exp(-(costs[k] - best) / lambda);  // subtracting the best: no underflow
    sum += weights[k];
  }
  for (double& weight : weights) weight /= sum;
  return weights;
}

ForecastRegion MppiForecastRegion(const BrainInput& input, const MppiSettings& settings) {
  // Every sample's speed stays within the larger of the robot's and the sampling bound
  // (ApplyLimits never leaves the range of the previous twist and the command), so the robot
  // stays within horizon x dt x that of its position; rounded up a little.
  const RobotLimits bounds = input.limits.Or(settings.fallback);
  const double speed = input.model == RobotModel::Holonomic
                           ? engine::Length({input.velocity.vx, input.velocity.vy})
                           : std::abs(input.velocity.v);
  const double travel = static_cast<double>(settings.horizon) * input.dt *
                        std::max(speed, bounds.vMax) * (1.0 + 1e-12);
  const double radius = input.robotRadius;
  return {input.pose.Position(), [travel, radius](const engine::Shape& shape) {
            return RoundedUp(travel + radius + engine::BoundingRadius(shape));
          }};
}

MppiBrain::MppiBrain(const MppiSettings& settings, std::uint64_t seed)
    : m_settings(settings),
      m_random(seed),
      m_plan(static_cast<std::size_t>(settings.horizon)),
      m_noise(static_cast<std::size_t>(settings.samples) * settings.horizon),
      m_costs(static_cast<std::size_t>(settings.samples)),
      m_exactCores(PreviousImplementation()) {}

BrainDecision MppiBrain::Decide(const BrainInput& input) {
  const int K = m_settings.samples;
  const int T = m_settings.horizon;
  const RobotLimits bounds = input.limits.Or(m_settings.fallback);
  // Warm start: the previous plan shifted by the tick it has used, its last control repeated.
  std::rotate(m_plan.begin(), m_plan.begin() + 1, m_plan.end());
  m_plan.back() = m_plan[static_cast<std::size_t>(T) - (T > 1 ? 2 : 1)];
  const ForecastRegion region = MppiForecastRegion(input, m_settings);
  Forecast(*input.obstacles, input.time, input.dt, m_settings.prediction, T, m_forecast, &region);
  m_reaches.clear();
  for (const engine::Shape& shape : m_forecast.shapes) {
    m_reaches.push_back(input.robotRadius + engine::BoundingRadius(shape));
  }

  // A holonomic robot's controls are (vx, vy), each with noise sigma_v, kept within the speed
  // bound's disc; the others' are (v, omega) within their boxes, v forward only.
  const RobotModel model = input.model;
  const bool holonomic = model == RobotModel::Holonomic;
  const auto bounded = [&](const Twist& control) -> Twist {
    if (!holonomic) {
      return {std::clamp(control.v, 0.0, bounds.vMax),
              std::clamp(control.omega, -bounds.omegaMax, bounds.omegaMax)};
    }
    const double speed = engine::Length({control.vx, control.vy});
    const double scale = speed > bounds.vMax ? bounds.vMax / speed : 1.0;
    return {0.0, 0.0, scale * control.vx, scale * control.vy};
  };
  const bool keep = m_tracing;
  m_shown.clear();
  const int every = std::max(1, K / kShownRollouts);
  for (int k = 0; k < K; ++k) {
    engine::Pose2 pose = input.pose;
    Twist applied = input.velocity;
    double cost = 0.0;
    std::vector<engine::Vec2>* path = nullptr;
    if (keep && k % every == 0) path = &m_shown.emplace_back(1, pose.Position());
    for (int t = 0; t < T; ++t) {
      const Twist mean = m_plan[static_cast<std::size_t>(t)];
      // Sampled around the plan, clipped to the bounds; the noise kept is what was applied.
      Twist sampled;
      if (holonomic) {
        const double vx = mean.vx + m_settings.sigmaV * m_random.Gaussian();
        sampled = bounded({0.0, 0.0, vx, mean.vy + m_settings.sigmaV * m_random.Gaussian()});
      } else {
        const double v = mean.v + m_settings.sigmaV * m_random.Gaussian();
        sampled = bounded({v, mean.omega + m_settings.sigmaOmega * m_random.Gaussian()});
      }
      m_noise[static_cast<std::size_t>(k) * T + t] = {sampled.v - mean.v,
                                                      sampled.omega - mean.omega,
                                                      sampled.vx - mean.vx, sampled.vy - mean.vy};
      // The live robot's kinematics and limits, as D-Bug0's rollouts.
      applied = Limited(model, sampled, applied, input.limits, input.drive, input.dt);
      pose = Integrate(model, pose, applied, input.dt);
      if (path != nullptr) path->push_back(pose.Position());
      const double effort = holonomic ? sampled.vx * sampled.vx + sampled.vy * sampled.vy
                                      : sampled.v * sampled.v + sampled.omega * sampled.omega;
      cost += m_settings.goalWeight * engine::Distance(pose.Position(), input.goal) +
              m_settings.effortWeight * effort;
      const auto row = m_forecast.Row(t + 1);
      for (std::size_t o = 0; o < row.size(); ++o) {
        // Beyond the bounding circles there is no contact, and no square root to take.
        const engine::Vec2 d = row[o].Position() - pose.Position();
        if (d.x * d.x + d.y * d.y >= m_reaches[o] * m_reaches[o]) continue;
        // Only whether the core is nearer than the disc's reach counts, so a map's search
        // leaves out what is farther.
        const double reach = input.robotRadius + engine::CoreRadius(m_forecast.shapes[o]);
        const double core = engine::CoreDistance(pose.Position(), m_forecast.shapes[o], row[o],
                                                 m_exactCores ? INFINITY : reach);
        if (engine::DiscOverlaps(core, input.robotRadius, m_forecast.shapes[o])) {
          cost += m_settings.collisionCost;
        }
      }
    }
    m_costs[static_cast<std::size_t>(k)] = cost;
  }
  // The weighted average of the perturbations updates the plan (Williams et al., eq. 29).
  const std::vector<double> weights = MppiWeights(m_costs, m_settings.lambda);
  double squares = 0.0;
  for (int k = 0; k < K; ++k) {
    const double w = weights[static_cast<std::size_t>(k)];
    squares += w * w;
    if (w == 0.0) continue;
    for (int t = 0; t < T; ++t) {
      const Twist e = m_noise[static_cast<std::size_t>(k) * T + t];
      Twist& control = m_plan[static_cast<std::size_t>(t)];
      if (holonomic) {
        control.vx += w * e.vx;
        control.vy += w * e.vy;
      } else {
        control.v += w * e.v;
        control.omega += w * e.omega;
      }
    }
  }
  for (Twist& control : m_plan) control = bounded(control);
  if (keep) {
    m_shownWeights.clear();
    for (int k = 0; k < K; k += every)
      m_shownWeights.push_back(weights[static_cast<std::size_t>(k)]);
    m_planPath.assign(1, input.pose.Position());
    engine::Pose2 pose = input.pose;
    Twist applied = input.velocity;
    for (const Twist& control : m_plan) {
      applied = Limited(model, control, applied, input.limits, input.drive, input.dt);
      pose = Integrate(model, pose, applied, input.dt);
      m_planPath.push_back(pose.Position());
    }
  }
  BrainDecision decision;
  decision.twist = m_plan.front();
  decision.optimised = true;
  for (const double value : CommandPair(model, decision.twist)) {
    decision.values.Push(engine::Value::F64(value));
  }
  decision.values.Push(engine::Value::F64(*std::min_element(m_costs.begin(), m_costs.end())));
  decision.values.Push(engine::Value::F64(1.0 / squares));
  return decision;
}

void MppiBrain::Draw(BrainCanvas& canvas, const engine::Pose2&) const {
  double heaviest = 0.0;
  for (const double w : m_shownWeights) heaviest = std::max(heaviest, w);
  for (std::size_t i = 0; i < m_shown.size() && i < m_shownWeights.size(); ++i) {
    const double share = heaviest > 0.0 ? m_shownWeights[i] / heaviest : 0.0;
    canvas.Path(m_shown[i], {60, 130, 230, static_cast<std::uint8_t>(30 + 200 * share)}, 1.0);
  }
  canvas.Path(m_planPath, {240, 130, 0, 255}, 3.5);
}

}  // namespace game
