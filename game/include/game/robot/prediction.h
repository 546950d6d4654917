// Where planners expect the obstacles to be over their horizon: from the obstacles' scripts
// (the paper's assumption that positions are "predicted or calculated", method §3) or extrapolated
// from the velocities a sensor would observe. Shared by every planner that looks ahead.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"
#include "game/robot/brain.h"

namespace game {

/// Where obstacle positions over a horizon come from.
enum class Prediction {
  Oracle,            ///< the scripted trajectories at t + l dt (the paper's assumption, default)
  ConstantVelocity,  ///< extrapolated from the velocities observed on the physics bodies
};

/// The names of the predictions, as settings spell them ("oracle" first: the default).
std::vector<std::string> PredictionNames();

/// The prediction a name (one of PredictionNames) stands for.
Prediction PredictionNamed(const std::string& name);

/// Obstacle poses over a horizon of `steps` ticks: row l holds every obstacle at t + l dt,
/// l = 0..steps. Filled once per tick and shared by every candidate of that tick.
struct ObstacleForecast {
  int steps = 0;
  std::vector<engine::Shape> shapes;  ///< one per obstacle
  std::vector<engine::Pose2> poses;   ///< (steps + 1) rows of shapes.size()

  /// Poses at t + l dt.
  std::span<const engine::Pose2> Row(int l) const {
    return {poses.data() + static_cast<std::size_t>(l) * shapes.size(), shapes.size()};
  }
};

/// A reach bound rounded up a little, so that the rounding of the sums it bounds never takes a
/// point past it.
inline double RoundedUp(double reach) { return reach * (1.0 + 1e-9) + 1e-9; }

/// Where a forecast's reader can be affected by an obstacle: an obstacle of shape s matters only
/// if at some step it comes within within(s) of centre (infinite: it always may).
struct ForecastRegion {
  engine::Vec2 centre;
  std::function<double(const engine::Shape&)> within;
};

/// Fills the forecast of the obstacles in view over `steps` ticks from time. Given a region, it
/// leaves out every obstacle that cannot come within it over those steps, however it moves
/// within its bound (ObstacleView::ScriptedTravel, or its observed velocity), so that only what
/// can come near is evaluated; their order is kept.
void Forecast(const ObstacleView& obstacles, double time, double dt, Prediction prediction,
              int steps, ObstacleForecast& forecast, const ForecastRegion* region = nullptr);

}  // namespace game
