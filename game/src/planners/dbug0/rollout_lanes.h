// D-Bug0's rollouts of several candidates at once in SIMD lanes (method §3, eqs. 13-14): the
// interface between RolloutBatch and the kernels, one kernel (rollout_lanes_kernel.h) in a file
// of its own for each instruction set, compiled for it. Plain data only: a kernel's file includes
// nothing with inline functions that other files share, so no code built for a wider instruction
// set reaches the rest.
#pragma once

namespace game::lanes {

inline constexpr int kMaxLanes = 8;

/// A robot's limits and drive (game::RobotLimits, game::DriveGeometry), for ApplyLimits.
struct Limits {
  bool any = false;  ///< RobotLimits::Any(): else commands are applied as they are
  double vMax = 0.0, omegaMax = 0.0, accelMax = 0.0, alphaMax = 0.0, wheelSpeedMax = 0.0;
  double wheelRadius = 0.0, axleLength = 0.0;
};

/// One tick's problem for a forecast of circles.
struct Problem {
  int steps = 0;
  int obstacles = 0;
  const double* x = nullptr;  ///< obstacle centres, (steps + 1) rows of `obstacles`
  const double* y = nullptr;
  const double* radius = nullptr;   ///< r_k
  const double* contact = nullptr;  ///< robot radius + r_k (eq. 14's threshold)
  double robotRadius = 0.0, sensorRange = 0.0, dMin = 0.0, dt = 0.0;
  double goalX = 0.0, goalY = 0.0;
  bool centre = true;        ///< distances centre to centre, else surface to surface
  bool swept = false;        ///< eq. 14 over every moment of a step (RolloutModel::swept)
  bool capGoalGain = false;  ///< the goal law's gain held to g1 (RolloutModel::capGoalGain)
  double startX = 0.0, startY = 0.0, startTheta = 0.0;
  double startV = 0.0, startOmega = 0.0;  ///< the twist applied last (what limits start from)
  Limits limits;
};

/// Up to kMaxLanes candidates: Bug0's parameters and collision limits; lanes past `count`
/// repeat the last candidate.
struct Candidates {
  int count = 0;
  double side[kMaxLanes], g1[kMaxLanes], g2[kMaxLanes];
  double limit[kMaxLanes];
};

struct Outcomes {
  double x[kMaxLanes], y[kMaxLanes], theta[kMaxLanes];
  double collisions[kMaxLanes];
  bool stopped[kMaxLanes];
};

/// The angle wrap of the scalar code (engine::WrapAngle), for the rare lane a kernel hands back.
double WrapAngle(double angle);

/// The kernels (rollout_lanes_kernel.h), each rolling out the first as many candidates as it has
/// lanes; each only called where the CPU has its instruction set.
void RollOut8Avx512(const Problem& problem, const Candidates& candidates, Outcomes& outcomes);
void RollOut4Avx(const Problem& problem, const Candidates& candidates, Outcomes& outcomes);

}  // namespace game::lanes
