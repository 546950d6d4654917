// Bug0 rollouts over a horizon (method §3).
#include "game/planners/rollout.h"

#include <algorithm>
#include <limits>

#include "engine/assert.h"
#include "planners/dbug0/rollout_lanes.h"

namespace game {

namespace {

// Whether a robot and a circle, each moving in a straight line over a step, come nearer than
// contact centre to centre at some moment of it: their relative position a + s b, s in [0, 1],
// nearest the origin (engine::SweptGap's closed form, as a comparison). a is the robot less the
// circle at the step's start, b the robot's travel less the circle's. The lanes
// (rollout_lanes_kernel.h, SweptHit) compute the same expressions in the same order.
bool SweptCircleHit(double ax, double ay, double bx, double by, double contact) {
  const double b2 = bx * bx + by * by;
  const double s = b2 > 0.0 ? std::clamp(-(ax * bx + ay * by) / b2, 0.0, 1.0) : 0.0;
  const double qx = ax + s * bx, qy = ay + s * by;
  return std::sqrt(qx * qx + qy * qy) < contact;
}

// The swept test for a robot from `from` to `to` and a circle from c0 to c1.
bool SweptCircleHit(engine::Vec2 from, engine::Vec2 to, engine::Vec2 c0, engine::Vec2 c1,
                    double contact) {
  return SweptCircleHit(from.x - c0.x, from.y - c0.y, (to.x - from.x) - (c1.x - c0.x),
                        (to.y - from.y) - (c1.y - c0.y), contact);
}

// Sensing for Rollout: core distances from a point to every obstacle of a forecast row, any
// shape.
class ShapeSensor {
 public:
  // cores holds the core distances of the step's end, then those of its start (for the swept
  // test's bound).
  ShapeSensor(const ObstacleForecast& forecast, std::vector<double>& cores)
      : m_forecast(forecast), m_cores(cores), m_count(forecast.shapes.size()) {
    m_cores.resize(2 * m_count);
  }
  void Measure(engine::Vec2 point, int l) {
    const auto row = m_forecast.Row(l);
    std::copy_n(m_cores.begin(), m_count, m_cores.begin() + static_cast<std::ptrdiff_t>(m_count));
    for (std::size_t k = 0; k < row.size(); ++k) {
      m_cores[k] = engine::CoreDistance(point, m_forecast.shapes[k], row[k]);
    }
  }
  std::optional<engine::NearestShape> Nearest(const RolloutModel& model) const {
    return engine::FindNearestShape({m_cores.data(), m_count}, model.robotRadius, model.sensorRange,
                                    model.obstacleDistance, m_forecast.shapes);
  }
  // A shape that does not turn over the step cannot touch the robot within it if the gaps at
  // its ends, gap0 and gap1, sum to more than their relative travel L: the gap is 1-Lipschitz in
  // the relative position, so it stays above (gap0 + gap1 - L) / 2 (kept above SweptGap's
  // tolerance of 1e-9 m). It saves SweptGap's search on nearly every step near a wall.
  static bool Apart(engine::Vec2 from, engine::Vec2 to, const engine::Pose2& c0,
                    const engine::Pose2& c1, double gap0, double gap1) {
    if (c0.theta != c1.theta) return false;
    const double travel = engine::Length((to - from) - (c1.Position() - c0.Position()));
    return gap0 + gap1 - travel > 4e-9;
  }
  double Bearing(engine::Vec2 point, const RolloutModel& model, std::size_t k, int l) const {
    return engine::MeasureShape(point, model.robotRadius, m_forecast.shapes[k],
                                m_forecast.Row(l)[k], model.obstacleDistance)
        .bearing;
  }
  // eq. 14's h_{k,l} summed over k, for the robot moved from `from` to `to` in step l.
  int Collisions(const RolloutModel& model, engine::Vec2 from, engine::Vec2 to, int l) const {
    int collisions = 0;
    const double radius = model.robotRadius + model.margin;
    for (std::size_t k = 0; k < m_count; ++k) {
      const engine::Shape& shape = m_forecast.shapes[k];
      bool hit = engine::DiscOverlaps(m_cores[k], radius, shape);
      if (!hit && model.swept) {
        const engine::Pose2& c0 = m_forecast.Row(l - 1)[k];
        const engine::Pose2& c1 = m_forecast.Row(l)[k];
        if (const auto* circle = std::get_if<engine::CircleShape>(&shape)) {
          hit = SweptCircleHit(from, to, c0.Position(), c1.Position(), radius + circle->radius);
        } else if (!Apart(from, to, c0, c1, m_cores[m_count + k] - radius, m_cores[k] - radius)) {
          // Only whether the gap goes below 0 matters: floor 0 lets it answer sooner.
          hit = engine::SweptGap(from, to, radius, shape, c0, c1, 0.0) < 0.0;
        }
      }
      collisions += hit;
    }
    return collisions;
  }

 private:
  const ObstacleForecast& m_forecast;
  std::vector<double>& m_cores;
  std::size_t m_count;
};

// The same sensing for a forecast of circles from RolloutBatch's arrays: the same expressions
// in the same order (so the same bits), without a shape dispatch per obstacle, in loops the
// compiler vectorises.
class CircleSensor {
 public:
  CircleSensor(const RolloutBatch::Circles& circles, std::vector<double>& cores)
      : m_c(circles), m_cores(cores) {
    m_cores.resize(m_c.radius.size());
  }
  void Measure(engine::Vec2 point, int l) {
    const std::size_t count = m_c.radius.size();
    const double* x = m_c.x.data() + static_cast<std::size_t>(l) * count;
    const double* y = m_c.y.data() + static_cast<std::size_t>(l) * count;
    double* cores = m_cores.data();
    for (std::size_t k = 0; k < count; ++k) {
      const double dx = x[k] - point.x, dy = y[k] - point.y;  // engine::Distance
      cores[k] = std::sqrt(dx * dx + dy * dy);
    }
  }
  std::optional<engine::NearestShape> Nearest(const RolloutModel& model) const {
    // engine::FindNearestShape with engine::ModeDistance for circles.
    std::optional<engine::NearestShape> best;
    const bool centre = model.obstacleDistance == engine::DistanceMode::Centre;
    for (std::size_t k = 0; k < m_cores.size(); ++k) {
      const double core = m_cores[k];
      if (core - m_c.radius[k] > model.sensorRange) continue;
      const double distance = centre ? core : core - m_c.radius[k] - model.robotRadius;
      if (!best || distance < best->distance) best = engine::NearestShape{k, distance};
    }
    return best;
  }
  double Bearing(engine::Vec2 point, const RolloutModel&, std::size_t k, int l) const {
    const std::size_t at = static_cast<std::size_t>(l) * m_c.radius.size() + k;
    return engine::Atan2(m_c.y[at] - point.y, m_c.x[at] - point.x);  // engine::MeasureShape
  }
  int Collisions(const RolloutModel& model, engine::Vec2 from, engine::Vec2 to, int l) const {
    int collisions = 0;
    const std::size_t count = m_cores.size();
    const double* x0 = m_c.x.data() + static_cast<std::size_t>(l - 1) * count;
    const double* y0 = m_c.y.data() + static_cast<std::size_t>(l - 1) * count;
    for (std::size_t k = 0; k < count; ++k) {
      const double contact = (model.robotRadius + model.margin) + m_c.radius[k];
      bool hit = m_cores[k] < contact;  // engine::DiscOverlaps
      if (!hit && model.swept) {
        hit = SweptCircleHit(from, to, {x0[k], y0[k]}, {x0[k + count], y0[k + count]}, contact);
      }
      collisions += hit;
    }
    return collisions;
  }

 private:
  const RolloutBatch::Circles& m_c;
  std::vector<double>& m_cores;
};

// method §3, eqs. 13-14, with any sensor; stops once the collisions exceed limit.
template <typename Sensor>
RolloutOutcome RollOut(const engine::Pose2& start, const Bug0Params& params,
                       const RolloutModel& model, int steps, Sensor& sensor, int limit,
                       std::vector<engine::Pose2>* path) {
  RolloutOutcome outcome;
  engine::Pose2 pose = start;
  Twist applied = model.velocity;
  if (path != nullptr) path->assign(1, pose);
  sensor.Measure(pose.Position(), 0);
  for (int l = 1; l <= steps; ++l) {
    // Sense z_{l-1} against the obstacles at t + (l-1) dt, whose distances the sensor holds.
    Perception nearest;
    if (const auto found = sensor.Nearest(model)) {
      nearest.distance = found->distance;
      // Bug0 reads the bearing only in its avoid branch (d_obs <= d_min); skip atan2 otherwise.
      if (found->distance <= model.dMin) {
        nearest.bearing = sensor.Bearing(pose.Position(), model, found->index, l - 1);
      }
    }
    const Bug0Command command = Bug0Law(pose, model.goal, nearest, params, model.dMin,
                                        model.capGoalGain ? params.g1 : INFINITY);
    applied = Limited(command.twist, applied, model.limits, model.drive, model.dt);
    const engine::Vec2 from = pose.Position();
    pose = IntegrateEuler(pose, applied, model.dt);
    if (path != nullptr) path->push_back(pose);
    // method §3, eq. 14: h = 1 if d_k(t + l dt) < L/2 + L_k/2 (or at some moment of the step,
    // swept); these distances are also what the next step senses.
    sensor.Measure(pose.Position(), l);
    outcome.collisions += sensor.Collisions(model, from, pose.Position(), l);
    if (outcome.collisions > limit) {
      outcome.stopped = true;
      break;
    }
  }
  outcome.final = pose;
  return outcome;
}

}  // namespace

RolloutOutcome Rollout(const engine::Pose2& start, const Bug0Params& params,
                       const RolloutModel& model, const ObstacleForecast& forecast,
                       std::vector<double>& scratch, std::vector<engine::Pose2>* path) {
  ShapeSensor sensor(forecast, scratch);
  return RollOut(start, params, model, forecast.steps, sensor, std::numeric_limits<int>::max(),
                 path);
}

RolloutBatch::RolloutBatch() : m_lanes(std::make_unique<lanes::Problem>()) {}
RolloutBatch::~RolloutBatch() = default;

std::vector<double> RolloutBatch::Reach(const engine::Pose2& start, const RolloutModel& model,
                                        int steps, double maxLinearGain) {
  // Each bound rounded up a little: the rollout's own sums round too.
  constexpr double kSlack = 1.0 + 1e-12;
  const double goal = engine::Distance(start.Position(), model.goal);
  std::vector<double> reach(static_cast<std::size_t>(steps) + 1, 0.0);
  double speed = std::abs(model.velocity.v);
  for (int l = 1; l <= steps; ++l) {
    const double before = reach[static_cast<std::size_t>(l) - 1];
    speed = std::max({speed, maxLinearGain, (goal + before) / 2.0});
    reach[static_cast<std::size_t>(l)] = (before + speed * model.dt) * kSlack;
  }
  return reach;
}

double RolloutBatch::MattersWithin(const RolloutModel& model, double radius) {
  const bool centre = model.obstacleDistance == engine::DistanceMode::Centre;
  const double sensed = centre ? model.dMin : model.dMin + radius + model.robotRadius;
  return RoundedUp(std::max(sensed, (model.robotRadius + model.margin) + radius));
}

void RolloutBatch::Prepare(const engine::Pose2& start, const RolloutModel& model,
                           const ObstacleForecast& forecast, double maxLinearGain) {
  m_start = start;
  m_model = &model;
  m_forecast = &forecast;
  m_allCircles = true;
  for (const engine::Shape& shape : forecast.shapes) {
    m_allCircles = m_allCircles && std::holds_alternative<engine::CircleShape>(shape);
  }
  if (!m_allCircles) return;
  const std::size_t count = forecast.shapes.size();
  // An obstacle matters if at some step it could be the nearest within d_min (the only case in
  // which Bug0 reads which obstacle is nearest) or in contact (eq. 14): with the robot within
  // reach[l] of its start, that needs its centre within reach[l] + the larger threshold.
  const std::vector<double> reach = Reach(start, model, forecast.steps, maxLinearGain);
  m_kept.clear();
  for (std::size_t k = 0; k < count; ++k) {
    const double threshold =
        MattersWithin(model, std::get<engine::CircleShape>(forecast.shapes[k]).radius);
    bool matters = !std::isfinite(reach.back());
    for (int l = 0; l <= forecast.steps && !matters; ++l) {
      const engine::Pose2& at = forecast.poses[static_cast<std::size_t>(l) * count + k];
      const double within = reach[static_cast<std::size_t>(l)] + threshold;
      matters = engine::Distance(start.Position(), at.Position()) <= within;
      if (!matters && model.swept && l > 0) {
        // Swept, step l counts every point of the circle's path from row l - 1 to row l.
        const engine::Pose2& before = forecast.poses[static_cast<std::size_t>(l - 1) * count + k];
        matters = engine::Distance(start.Position(),
                                   engine::NearestOnSegment(start.Position(), before.Position(),
                                                            at.Position())) <= within;
      }
    }
    if (matters) m_kept.push_back(k);
  }
  const std::size_t kept = m_kept.size();
  m_circles.radius.resize(kept);
  m_contact.resize(kept);
  for (std::size_t i = 0; i < kept; ++i) {
    m_circles.radius[i] = std::get<engine::CircleShape>(forecast.shapes[m_kept[i]]).radius;
    // as CircleSensor::Collisions
    m_contact[i] = (model.robotRadius + model.margin) + m_circles.radius[i];
  }
  const std::size_t rows = static_cast<std::size_t>(forecast.steps) + 1;
  m_circles.x.resize(rows * kept);
  m_circles.y.resize(rows * kept);
  for (std::size_t l = 0; l < rows; ++l) {
    for (std::size_t i = 0; i < kept; ++i) {
      const engine::Pose2& at = forecast.poses[l * count + m_kept[i]];
      m_circles.x[l * kept + i] = at.x;
      m_circles.y[l * kept + i] = at.y;
    }
  }
  lanes::Problem& problem = *m_lanes;
  problem = {};
  problem.steps = forecast.steps;
  problem.obstacles = static_cast<int>(m_circles.radius.size());
  problem.x = m_circles.x.data();
  problem.y = m_circles.y.data();
  problem.radius = m_circles.radius.data();
  problem.contact = m_contact.data();
  problem.robotRadius = model.robotRadius;
  problem.sensorRange = model.sensorRange;
  problem.dMin = model.dMin;
  problem.dt = model.dt;
  problem.goalX = model.goal.x;
  problem.goalY = model.goal.y;
  problem.centre = model.obstacleDistance == engine::DistanceMode::Centre;
  problem.swept = model.swept;
  problem.capGoalGain = model.capGoalGain;
  problem.startX = start.x;
  problem.startY = start.y;
  problem.startTheta = start.theta;
  problem.startV = model.velocity.v;
  problem.startOmega = model.velocity.omega;
  const RobotLimits& robot = model.limits;
  problem.limits.any = robot.Any();
  problem.limits.vMax = robot.vMax;
  problem.limits.omegaMax = robot.omegaMax;
  problem.limits.accelMax = robot.accelMax;
  problem.limits.alphaMax = robot.alphaMax;
  problem.limits.wheelSpeedMax = robot.wheelSpeedMax;
  problem.limits.wheelRadius = model.drive.wheelRadius;
  problem.limits.axleLength = model.drive.axleLength;
}

RolloutOutcome RolloutBatch::Run(const Bug0Params& params, int limit) {
  if (m_allCircles) {
    CircleSensor sensor(m_circles, m_scratch);
    return RollOut(m_start, params, *m_model, m_forecast->steps, sensor, limit, nullptr);
  }
  ShapeSensor sensor(*m_forecast, m_scratch);
  return RollOut(m_start, params, *m_model, m_forecast->steps, sensor, limit, nullptr);
}

namespace {

using LaneKernel = void (*)(const lanes::Problem&, const lanes::Candidates&, lanes::Outcomes&);

// The kernels this CPU runs and their widths, widest first.
struct LaneKernels {
  std::vector<int> widths;
  std::vector<LaneKernel> rollOut;
};

const LaneKernels& Kernels() {
  static const LaneKernels kernels = [] {
    LaneKernels runnable;
    if (__builtin_cpu_supports("avx512f")) {
      runnable.widths.push_back(8);
      runnable.rollOut.push_back(lanes::RollOut8Avx512);
    }
    if (__builtin_cpu_supports("avx")) {
      runnable.widths.push_back(4);
      runnable.rollOut.push_back(lanes::RollOut4Avx);
    }
    return runnable;
  }();
  return kernels;
}

}  // namespace

std::span<const int> RolloutBatch::LaneWidths() { return Kernels().widths; }

bool RolloutBatch::Vectorisable() const { return !Kernels().widths.empty() && m_allCircles; }

void RolloutBatch::RunMany(std::span<const Bug0Params> params, std::span<const double> limits,
                           std::span<RolloutOutcome> outcomes, int width,
                           engine::SpareThread* spare) {
  const auto limitOf = [](double limit) {
    return limit < std::numeric_limits<int>::max() ? static_cast<int>(limit)
                                                   : std::numeric_limits<int>::max();
  };
  if (width == 1 || !Vectorisable()) {
    for (std::size_t i = 0; i < params.size(); ++i)
      outcomes[i] = Run(params[i], limitOf(limits[i]));
    return;
  }
  const std::vector<int>& widths = Kernels().widths;
  const auto chosen = width == 0 ? widths.begin() : std::find(widths.begin(), widths.end(), width);
  ENGINE_ASSERT(chosen != widths.end());
  const int laneCount = *chosen;
  const LaneKernel rollOut = Kernels().rollOut[static_cast<std::size_t>(chosen - widths.begin())];
  const auto step = static_cast<std::size_t>(laneCount);
  // Candidates [first, last), a kernel's lanes at a time; reads only what Prepare set up and
  // writes only their outcomes, so two threads can take disjoint ranges.
  const auto roll = [&](std::size_t first, std::size_t last) {
    for (; first < last; first += step) {
      lanes::Candidates candidates;
      candidates.count = static_cast<int>(std::min(step, last - first));
      for (int lane = 0; lane < laneCount; ++lane) {
        const std::size_t i =
            first + static_cast<std::size_t>(std::min(lane, candidates.count - 1));
        candidates.side[lane] = params[i].side;
        candidates.g1[lane] = params[i].g1;
        candidates.g2[lane] = params[i].g2;
        candidates.limit[lane] = limits[i];
      }
      lanes::Outcomes lane;
      rollOut(*m_lanes, candidates, lane);
      for (int j = 0; j < candidates.count; ++j) {
        RolloutOutcome& outcome = outcomes[first + static_cast<std::size_t>(j)];
        outcome.final = {lane.x[j], lane.y[j], lane.theta[j]};
        outcome.collisions = static_cast<int>(lane.collisions[j]);
        outcome.stopped = lane.stopped[j];
      }
    }
  };
  const std::size_t groups = (params.size() + step - 1) / step;
  if (spare == nullptr || groups < 2) {
    roll(0, params.size());
    return;
  }
  spare->Share(static_cast<std::uint32_t>(groups), [&](std::uint32_t group) {
    const std::size_t first = group * step;
    roll(first, std::min(first + step, params.size()));
  });
}

double lanes::WrapAngle(double angle) { return engine::WrapAngle(angle); }

}  // namespace game
