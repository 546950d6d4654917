// SARL (C. Chen, Y. Liu, S. Kreiss, A. Alahi, "Crowd-Robot Interaction: Crowd-aware Robot
// Navigation with Attention-based Deep Reinforcement Learning", ICRA 2019) as CrowdNav's code
// computes it: the joint state rotated into the robot-goal frame, the trained value network
// (its published weights, assets/models/sarl/, built into the program), and the choice of an
// action by a one-step lookahead. Each piece follows the CrowdNav function its comment names
// (vita-epfl/CrowdNav, crowd_nav/policy/), written anew in C++ with Eigen, in double precision
// (CrowdNav runs float32; tools/crowdnav/export_sarl.py measures what that changes).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace game::sarl {

/// CrowdNav's FullState of the robot: position, velocity, radius, goal, preferred speed and
/// heading (m, m/s, rad), in the world frame.
struct RobotState {
  double px = 0.0, py = 0.0, vx = 0.0, vy = 0.0, radius = 0.3, gx = 0.0, gy = 0.0, vPref = 1.0,
         theta = 0.0;
};

/// CrowdNav's ObservableState of a human.
struct HumanState {
  double px = 0.0, py = 0.0, vx = 0.0, vy = 0.0, radius = 0.3;
};

/// What the value network reads of the robot and one human (cadrl.py, rotate): dg, v_pref,
/// theta, radius, vx, vy, px1, py1, vx1, vy1, radius1, da, radius_sum, in the frame whose x axis
/// points from the robot to its goal. theta is 0 for a holonomic robot, as CrowdNav sets it.
using Features = std::array<double, 13>;
Features Rotate(const RobotState& robot, const HumanState& human, bool holonomic);

/// The trained value network (sarl.py, ValueNetwork with a global state): the value of a state
/// seen as one row of Features per human (at least one).
double Value(std::span<const Features> humans);

/// SARL's discrete actions for a holonomic robot (cadrl.py, build_action_space, policy.config's
/// 5 speeds x 16 directions): stop first, then for each direction 2 pi k / 16 each speed
/// (e^((i + 1) / 5) - 1) / (e - 1) v_pref, as (vx, vy) in the world frame.
struct Velocity {
  double vx = 0.0, vy = 0.0;
};
std::vector<Velocity> HolonomicActions(double vPref);

/// The speeds of CrowdNav's discrete actions (cadrl.py, build_action_space; policy.config's
/// speed_samples, 5): (e^((i + 1) / 5) - 1) / (e - 1) v_pref, i = 0 to 4.
std::vector<double> ActionSpeeds(double vPref);
/// How many directions (or turns) CrowdNav's action set has each speed at: rotation_samples.
inline constexpr int kActionRotations = 16;

/// What SARL decides in a state (multi_human_rl.py, predict, with query_env false): the index of
/// the action in HolonomicActions, and the value of each (the reward of the state one step ahead,
/// every human moved by its current velocity, plus gamma^(dt v_pref) times the network's value
/// there); the first best wins ties. At the goal (within the robot's radius) it stops: index 0
/// and no values.
struct Decision {
  std::size_t action = 0;
  Velocity velocity;  ///< HolonomicActions(robot.vPref)[action]
  std::vector<double> values;
};
Decision Decide(const RobotState& robot, std::span<const HumanState> humans, double timeStep);

}  // namespace game::sarl
