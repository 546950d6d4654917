// Rolling Bug0 forward over a planning horizon (method §3, eqs. 13-14): the same Bug0 law and
// kinematics the live robot uses, against predicted obstacle positions.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"
#include "engine/workers.h"
#include "game/planners/bug0.h"
#include "game/robot/prediction.h"

namespace game {

namespace lanes {
struct Problem;
}

/// What the rollout needs of the robot and its planner, fixed within a tick.
struct RolloutModel {
  engine::Vec2 goal;
  Twist velocity;  ///< the robot's twist at the start (what ApplyLimits starts from)
  DriveGeometry drive;
  RobotLimits limits;
  double dt = 0.0;
  double dMin = 0.0;
  double robotRadius = 0.0;
  /// m added to the robot's radius in eq. 14's test only (a safety margin; sensing is unchanged).
  double margin = 0.0;
  /// eq. 14 over every moment of each step (robot and obstacle moving in straight lines between
  /// the rows), not only at its end: the swept test (ours).
  bool swept = false;
  /// The goal law's gain is min(d_g / 2, g1) (Bug0Law's goalGainCap; ours).
  bool capGoalGain = false;
  double sensorRange = INFINITY;
  engine::DistanceMode obstacleDistance = engine::DistanceMode::Centre;
};

/// Where a rollout ends and how many obstacle-step pairs were in collision on the way.
struct RolloutOutcome {
  engine::Pose2 final;
  int collisions = 0;    ///< sum over l = 1..h and obstacles k of eq. 14's h_{k,l}
  bool stopped = false;  ///< ended early, its collisions past a limit (RolloutBatch)
};

/// Drives Bug0(params) for forecast.steps ticks from start (method §3, eq. 13), the command of each
/// step applied within the robot's limits as the live robot's is (ApplyLimits), counting
/// collisions with each obstacle at each future step (eq. 14). The robot senses each row as
/// the live robot senses the physics world (same measure, range and tie rule). scratch is
/// working memory, reused across calls. If path is given, the poses z_0..z_h go there.
RolloutOutcome Rollout(const engine::Pose2& start, const Bug0Params& params,
                       const RolloutModel& model, const ObstacleForecast& forecast,
                       std::vector<double>& scratch, std::vector<engine::Pose2>* path = nullptr);

/// Rollouts of many candidates in one tick's problem, exactly Rollout's outcomes, faster: a
/// forecast of circles is laid out in arrays (no shape dispatch per obstacle and step), and a
/// rollout stops as soon as its collisions pass a limit, the point from which its candidate can
/// no longer win a DE selection (Deb's rules).
class RolloutBatch {
 public:
  RolloutBatch();
  ~RolloutBatch();
  RolloutBatch(const RolloutBatch&) = delete;
  RolloutBatch& operator=(const RolloutBatch&) = delete;

  /// The centres of a forecast of circles, row after row as in ObstacleForecast::poses.
  struct Circles {
    std::vector<double> x, y, radius;
  };

  /// Sets the problem up; model and forecast must outlive the Run calls. Given the largest
  /// linear gain g1 of the candidates to come, a forecast of circles keeps only the obstacles
  /// that one of them could sense within d_min or touch over the horizon (Reach), which changes
  /// no outcome.
  void Prepare(const engine::Pose2& start, const RolloutModel& model,
               const ObstacleForecast& forecast, double maxLinearGain = INFINITY);
  /// How far the robot can get from start by each step l = 0..steps of a rollout whose linear
  /// gain is at most maxLinearGain, an upper bound: Bug0 commands v = gain |cos e| with gain g1
  /// or d_g / 2 (method §2), and ApplyLimits never leaves the range of the previous twist and the
  /// command.
  static std::vector<double> Reach(const engine::Pose2& start, const RolloutModel& model, int steps,
                                   double maxLinearGain);
  /// How near the robot's position at a step the centre of a circle of radius must come for it
  /// to be sensed within d_min (method §2) or touched (eq. 14), rounded up a little.
  static double MattersWithin(const RolloutModel& model, double radius);
  /// The obstacles Prepare kept, by their index in the forecast.
  const std::vector<std::size_t>& Kept() const { return m_kept; }
  /// Rollout(start, params, model, forecast) if its collisions stay within limit; otherwise
  /// an outcome with stopped set, collisions > limit and no meaningful final pose.
  RolloutOutcome Run(const Bug0Params& params, int limit);
  /// The SIMD widths this CPU runs rollouts in, widest first: 8 with AVX-512F, 4 with AVX; none
  /// without.
  static std::span<const int> LaneWidths();
  /// Whether RunMany can use SIMD lanes here: a forecast of circles and a CPU with a width.
  bool Vectorisable() const;
  /// Run for every params[i] with limits[i] (infinite: no limit): `width` at a time in SIMD
  /// lanes if Vectorisable() (width one of LaneWidths(), or 0 for the widest), one at a time if
  /// width is 1 or not Vectorisable(). In lanes, a spare thread given takes about half of the
  /// candidates. The same outcomes to the bit either way.
  void RunMany(std::span<const Bug0Params> params, std::span<const double> limits,
               std::span<RolloutOutcome> outcomes, int width, engine::SpareThread* spare = nullptr);

 private:
  engine::Pose2 m_start;
  const RolloutModel* m_model = nullptr;
  const ObstacleForecast* m_forecast = nullptr;
  bool m_allCircles = false;
  Circles m_circles;
  std::vector<std::size_t> m_kept;
  std::vector<double> m_contact;            // robot radius + r_k
  std::unique_ptr<lanes::Problem> m_lanes;  // the problem as the lanes take it, into m_circles
  std::vector<double> m_scratch;
};

}  // namespace game
