// Brains decide a robot's command each tick from what it perceives.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/math.h"
#include "game/bug0.h"
#include "game/kinematics.h"

namespace game {

/// What a brain knows when it decides.
struct BrainInput {
  std::uint64_t tick = 0;
  double time = 0.0;  ///< time of the robot's current state, s
  double dt = 0.0;
  engine::Pose2 pose;
  engine::Vec2 goal;
  Perception nearest;  ///< from the physics world's query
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

/// A new brain for the named planner set up from the scenario's planner settings.
/// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Brain> MakeBrain(const std::string& planner, const Scenario& scenario,
                                 std::uint64_t seed);

}  // namespace game
