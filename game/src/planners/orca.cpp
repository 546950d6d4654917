// ORCA as a planner for the differential drive robot.
#include "game/planners/orca.h"

#include <algorithm>
#include <cmath>

#include "game/planners/planner.h"
#include "game/planners/shared_settings.h"

namespace game {

namespace {

using O = OrcaSettings;

// Added after recordings were made with the robot taking all the avoidance (1).
BoundSetting<O> Responsibility() {
  BoundSetting<O> row = bind::Real<O>(
      "responsibility", &O::responsibility, 0.0, 1.0,
      "share of avoiding a disc the robot takes: 1 all of it (ours), 0.5 RVO2's reciprocal "
      "half, as CrowdNav's ORCA robot takes (van den Berg et al. 2011, sec. 4)",
      "", true);
  row.spec.addedLater = true;
  return row;
}

const SettingsTable<O> kSettings(
    "planner.orca",
    {bind::Real<O>("time_horizon", &O::timeHorizon, 0.0, 1e3,
                   "tau: avoid every obstacle for this long, s", "", true),
     bind::Real<O>("neighbour_distance", &O::neighbourDistance, 0.0, 1e6,
                   "obstacles whose surface is farther, m, are left out"),
     bind::Real<O>("preferred_speed", &O::preferredSpeed, 0.0, 1e6, "speed toward the goal, m/s"),
     bind::Real<O>("heading_gain", &O::headingGain, 0.0, 1e6,
                   "omega = gain e_theta when tracking, 1/s"),
     bind::Real<O>("safety_margin", &O::safetyMargin, 0.0, 1e6, "added to the robot's radius, m"),
     Responsibility(), bind::PredictionOf<O>(&O::prediction),
     bind::FallbackLimit<O>("v_max", &O::fallback, &RobotLimits::vMax, "v, m/s"),
     bind::FallbackLimit<O>("omega_max", &O::fallback, &RobotLimits::omegaMax, "omega, rad/s")});

[[maybe_unused]] const bool kRegistered = RegisterPlanner({
    .variants = {{"orca",
                  "ORCA (van den Berg, Guy, Lin and Manocha 2011): the collision-free velocity "
                  "nearest the preferred one, taken by a holonomic robot and tracked by turning "
                  "toward it otherwise",
                  {}}},
    .settingsBlocks = {"planner.orca"},
    .values = {{"vx_chosen", engine::FieldType::F64, "chosen holonomic velocity, x, m/s", {}},
               {"vy_chosen", engine::FieldType::F64, "chosen holonomic velocity, y, m/s", {}},
               {"half_planes", engine::FieldType::I64, "ORCA half-planes of the step", {}},
               {"feasible",
                engine::FieldType::I64,
                "0 when no velocity met them all (the 3-D program ran)",
                {"no", "yes"}}},
    .make = [](const PlannerContext& context) -> std::unique_ptr<Brain> {
      return std::make_unique<OrcaBrain>(OrcaSettingsFrom(context.settings));
    },
    .models = {RobotModel::DifferentialDrive, RobotModel::Unicycle, RobotModel::Holonomic},
});

}  // namespace

OrcaSettings OrcaSettingsFrom(const PlannerSettings& settings) { return kSettings.Read(settings); }

Twist TrackVelocity(const engine::Pose2& pose, engine::Vec2 velocity, double gain,
                    double omegaMax) {
  const double speed = engine::Length(velocity);
  if (speed == 0.0) return {};
  const double error = engine::WrapAngle(std::atan2(velocity.y, velocity.x) - pose.theta);
  return {speed * std::max(0.0, std::cos(error)), std::clamp(gain * error, -omegaMax, omegaMax)};
}

Twist DriveVelocity(const BrainInput& input, engine::Vec2 velocity, double gain, double omegaMax) {
  if (input.model == RobotModel::Holonomic) return {0.0, 0.0, velocity.x, velocity.y};
  return TrackVelocity(input.pose, velocity, gain, omegaMax);
}

BrainDecision OrcaBrain::Decide(const BrainInput& input) {
  const RobotLimits limits = input.limits.Or(m_settings.fallback);
  // Velocities over the next tick, from the scripts or as observed.
  Forecast(*input.obstacles, input.time, input.dt, m_settings.prediction, 1, m_forecast);
  const OrcaBody self{input.pose.Position(), input.velocity.Velocity(input.pose.theta),
                      input.robotRadius + m_settings.safetyMargin};
  m_lines.clear();
  // ORCA's velocity obstacles of discs and of convex polygons. Polygons (a box, a concave
  // polygon's convex parts, a map's rectangles) come first and stay hard, as RVO2's static
  // obstacles do; each moves as the point of it nearest the robot does.
  std::vector<OrcaPolygon> polygons;
  for (std::size_t k = 0; k < m_forecast.shapes.size(); ++k) {
    const engine::Pose2 now = m_forecast.Row(0)[k];
    const engine::Pose2 next = m_forecast.Row(1)[k];
    for (engine::ShapePiece& piece :
         engine::NearbyPieces(self.position, m_forecast.shapes[k], now,
                              m_settings.neighbourDistance + self.radius)) {
      const engine::Vec2 later = engine::ToWorld(engine::ToBody(piece.nearest, now), next);
      polygons.push_back({std::move(piece.vertices), (1.0 / input.dt) * (later - piece.nearest)});
    }
  }
  OrcaPolygonLines(self, polygons, m_settings.timeHorizon, m_lines);
  const std::size_t hard = m_lines.size();
  for (std::size_t k = 0; k < m_forecast.shapes.size(); ++k) {
    const engine::Shape& shape = m_forecast.shapes[k];
    const double radius = engine::CoreRadius(shape);
    if (radius <= 0.0) continue;
    const engine::Pose2 now = m_forecast.Row(0)[k];
    const engine::Pose2 next = m_forecast.Row(1)[k];
    const engine::ShapeMeasure nearest =
        engine::MeasureShape(self.position, 0.0, shape, now, engine::DistanceMode::Surface);
    if (nearest.distance - self.radius > m_settings.neighbourDistance) continue;
    const OrcaBody other{now.Position(), (1.0 / input.dt) * (next.Position() - now.Position()),
                         radius};
    // Scripted obstacles do not react: by default the robot takes all of the avoidance
    // (responsibility 1); RVO2 gives each of two agents half (van den Berg et al. 2011, sec. 4).
    m_lines.push_back(
        OrcaHalfPlane(self, other, m_settings.timeHorizon, input.dt, m_settings.responsibility));
  }
  const engine::Vec2 toGoal = input.goal - self.position;
  const double distance = engine::Length(toGoal);
  // Toward the goal at the preferred speed, or the speed that would reach it in a second when
  // that is less (within preferred_speed x 1 s of it).
  const double speed = std::min({m_settings.preferredSpeed, limits.vMax, distance});
  const engine::Vec2 preferred = distance > 0.0 ? (speed / distance) * toGoal : engine::Vec2{};
  const OrcaSolution solution = SolveOrca(m_lines, limits.vMax, preferred, hard);
  m_chosen = solution.velocity;

  BrainDecision decision;
  decision.twist = DriveVelocity(input, solution.velocity, m_settings.headingGain, limits.omegaMax);
  decision.values.Push(engine::Value::F64(solution.velocity.x));
  decision.values.Push(engine::Value::F64(solution.velocity.y));
  decision.values.Push(engine::Value::I64(static_cast<std::int64_t>(m_lines.size())));
  decision.values.Push(engine::Value::I64(solution.feasible ? 1 : 0));
  if (!m_tracing) m_lines.clear();
  return decision;
}

void OrcaBrain::Draw(BrainCanvas& canvas, const engine::Pose2& robot) const {
  const engine::Vec2 centre = robot.Position();
  for (const OrcaLine& line : m_lines) {
    const engine::Vec2 from = centre + line.point - 2.0 * line.direction;
    const engine::Vec2 to = centre + line.point + 2.0 * line.direction;
    const engine::Vec2 segment[] = {from, to};
    canvas.Path(segment, {60, 130, 230, 160}, 1.5);
  }
  const engine::Vec2 arrow[] = {centre, centre + m_chosen};
  canvas.Path(arrow, {240, 130, 0, 255}, 3.5);
}

}  // namespace game
