// Brains decide a robot's command each tick from what it perceives.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"
#include "game/bug0.h"
#include "game/kinematics.h"

namespace game {

/// What a brain may know of the obstacles beyond its own sensing, for prediction; indices
/// are scenario order.
class ObstacleView {
 public:
  virtual ~ObstacleView() = default;
  /// Number of obstacles.
  virtual std::size_t Count() const = 0;
  /// Obstacle i's shape.
  virtual const engine::Shape& ShapeOf(std::size_t i) const = 0;
  /// Obstacle i's position from its script at time t.
  virtual engine::Vec2 ScriptedPosition(std::size_t i, double t) const = 0;
  /// Obstacle i's position and velocity as observed on its physics body now.
  virtual engine::Vec2 ObservedPosition(std::size_t i) const = 0;
  virtual engine::Vec2 ObservedVelocity(std::size_t i) const = 0;
};

/// What a brain knows when it decides.
struct BrainInput {
  std::uint64_t tick = 0;
  double time = 0.0;  ///< time of the robot's current state, s
  double dt = 0.0;
  engine::Pose2 pose;
  engine::Vec2 goal;
  Perception nearest;  ///< from the physics world's query
  double robotRadius = 0.0;
  double sensorRange = INFINITY;
  const ObstacleView* obstacles = nullptr;
};

/// A brain's decision for one tick.
struct BrainDecision {
  Twist twist;
  Bug0Mode mode = Bug0Mode::Goal;
  Bug0Params params;       ///< the Bug0 parameters that produced the command
  bool optimised = false;  ///< true if an optimisation ran this tick
};

/// Decides a robot's command. One instance per robot per run; it may keep state.
class Brain {
 public:
  virtual ~Brain() = default;
  /// The decision for this tick.
  virtual BrainDecision Decide(const BrainInput& input) = 0;
};

/// Bug0 with fixed parameters (spec 2): Bug0+ (side +1) or Bug0- (side -1).
class Bug0Brain final : public Brain {
 public:
  Bug0Brain(const Bug0Params& params, double dMin) : m_params(params), m_dMin(dMin) {}
  BrainDecision Decide(const BrainInput& input) override;

 private:
  Bug0Params m_params;
  double m_dMin;
};

struct Scenario;

/// The planner names MakeBrain accepts, in the order they are documented.
std::vector<std::string> PlannerNames();

/// True if the named planner runs an optimiser (and so uses its seed).
bool PlannerOptimises(const std::string& planner);

/// A new brain for the named planner set up from the scenario's planner settings.
/// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Brain> MakeBrain(const std::string& planner, const Scenario& scenario,
                                 std::uint64_t seed);

}  // namespace game
