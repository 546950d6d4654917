// The Dynamic Window Approach (Fox, Burgard and Thrun 1997).
#include "game/planners/dwa.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "game/core/previous_implementation.h"
#include "game/planners/planner.h"
#include "game/planners/shared_settings.h"

namespace game {

namespace {

using D = DwaSettings;
const SettingsTable<D> kSettings(
    "planner.dwa",
    {bind::Integer<D>("v_samples", &D::vSamples, 1, 1000, "samples of the window along v"),
     bind::Integer<D>("omega_samples", &D::omegaSamples, 1, 1000,
                      "samples of the window along omega"),
     bind::Real<D>("sim_time", &D::simTime, 0.0, 60.0, "length of each simulated arc, s", "", true),
     bind::Real<D>("heading_weight", &D::headingWeight, 0.0, 1e6,
                   "weight of the heading to the goal (alpha)"),
     bind::Real<D>("clearance_weight", &D::clearanceWeight, 0.0, 1e6,
                   "weight of the clearance (beta)"),
     bind::Real<D>("velocity_weight", &D::velocityWeight, 0.0, 1e6, "weight of the speed (gamma)"),
     bind::Real<D>("clearance_cap", &D::clearanceCap, 1e-6, 1e6,
                   "clearance beyond this, m, scores as this (Fox et al.'s dist)"),
     bind::Choice<D, bool>("smoothing", &D::smoothing, {{"off", false}, {"on", true}},
                           "smooth the scores over the grid (Fox et al.'s sigma)"),
     bind::PredictionOf<D>(&D::prediction),
     bind::FallbackLimit<D>("v_max", &D::fallback, &RobotLimits::vMax, "v, m/s"),
     bind::FallbackLimit<D>("omega_max", &D::fallback, &RobotLimits::omegaMax, "omega, rad/s"),
     bind::FallbackLimit<D>("accel_max", &D::fallback, &RobotLimits::accelMax,
                            "the acceleration, m/s^2"),
     bind::FallbackLimit<D>("alpha_max", &D::fallback, &RobotLimits::alphaMax,
                            "the angular acceleration, rad/s^2")});

int ArcSteps(double simTime, double dt) {
  return std::max(1, static_cast<int>(std::ceil(simTime / dt - 1e-9)));
}

WorkEstimate DwaWork(const PlannerSettings& settings, double dt) {
  const DwaSettings d = DwaSettingsFrom(settings);
  const int steps = ArcSteps(d.simTime, dt);
  return {static_cast<double>(d.vSamples) * d.omegaSamples * steps,
          "planner.dwa: v_samples " + std::to_string(d.vSamples) + " x omega_samples " +
              std::to_string(d.omegaSamples) + " x " + std::to_string(steps) + " arc steps",
          "lower v_samples, omega_samples or sim_time"};
}

[[maybe_unused]] const bool kRegistered = RegisterPlanner({
    .variants = {{"dwa",
                  "the Dynamic Window Approach (Fox, Burgard and Thrun 1997): the best-scored "
                  "safe arc of the velocities reachable within one tick",
                  {}}},
    .settingsBlocks = {"planner.dwa"},
    .values = {{"v_chosen", engine::FieldType::F64, "chosen v (vx of a holonomic robot), m/s", {}},
               {"omega_chosen",
                engine::FieldType::F64,
                "chosen omega, rad/s (vy of a holonomic robot, m/s)",
                {}},
               {"best_score", engine::FieldType::F64, "score of the chosen arc", {}},
               {"admissible", engine::FieldType::I64, "arcs that were admissible", {}}},
    .make = [](const PlannerContext& context) -> std::unique_ptr<Brain> {
      return std::make_unique<DwaBrain>(DwaSettingsFrom(context.settings));
    },
    .models = {RobotModel::DifferentialDrive, RobotModel::Unicycle, RobotModel::Holonomic},
    .work = DwaWork,
});

// The i-th of n evenly spaced values from low to high (low alone when n is 1).
double Sample(double low, double high, int i, int n) {
  return n == 1 ? low : low + (high - low) * static_cast<double>(i) / (n - 1);
}

}  // namespace

DwaSettings DwaSettingsFrom(const PlannerSettings& settings) { return kSettings.Read(settings); }

DynamicWindow WindowOf(const Twist& current, const RobotLimits& limits, double dt,
                       RobotModel model) {
  DynamicWindow window;
  if (model == RobotModel::Holonomic) {
    const double reach = limits.accelMax * dt;
    window.vLow = std::clamp(current.vx - reach, -limits.vMax, limits.vMax);
    window.vHigh = std::clamp(current.vx + reach, -limits.vMax, limits.vMax);
    window.omegaLow = std::clamp(current.vy - reach, -limits.vMax, limits.vMax);
    window.omegaHigh = std::clamp(current.vy + reach, -limits.vMax, limits.vMax);
    return window;
  }
  window.vLow = std::max(0.0, current.v - limits.accelMax * dt);
  window.vHigh = std::min(limits.vMax, current.v + limits.accelMax * dt);
  window.omegaLow = std::max(-limits.omegaMax, current.omega - limits.alphaMax * dt);
  window.omegaHigh = std::min(limits.omegaMax, current.omega + limits.alphaMax * dt);
  // A twist outside the limits (they may have changed) has the nearest reachable one.
  window.vLow = std::min(window.vLow, window.vHigh);
  window.omegaLow = std::min(window.omegaLow, window.omegaHigh);
  return window;
}

DwaPlan PlanDwa(const BrainInput& input, const DwaSettings& settings,
                const ObstacleForecast& forecast, bool keepPaths, DwaGaps gapsNeeded) {
  const bool exact = gapsNeeded == DwaGaps::Exact;
  const RobotLimits limits = input.limits.Or(settings.fallback);
  const bool holonomic = input.model == RobotModel::Holonomic;
  const DynamicWindow window = WindowOf(input.velocity, limits, input.dt, input.model);
  const int steps = ArcSteps(settings.simTime, input.dt);
  const double toGoal = engine::Distance(input.pose.Position(), input.goal);
  // Near the goal the best speed is the one from which the robot can still stop there.
  const double goalSpeed = std::min(limits.vMax, std::sqrt(2.0 * limits.accelMax * toGoal));

  std::vector<double> gaps(forecast.shapes.size());  // each obstacle's at the last step
  std::vector<double> reaches;  // centre distance within which an obstacle can matter
  for (const engine::Shape& shape : forecast.shapes) {
    reaches.push_back(input.robotRadius + engine::BoundingRadius(shape));
  }
  DwaPlan plan;
  plan.arcs.reserve(static_cast<std::size_t>(settings.vSamples * settings.omegaSamples));
  for (int i = 0; i < settings.vSamples; ++i) {
    for (int j = 0; j < settings.omegaSamples; ++j) {
      DwaArc arc;
      const double first = Sample(window.vLow, window.vHigh, i, settings.vSamples);
      const double second = Sample(window.omegaLow, window.omegaHigh, j, settings.omegaSamples);
      // Within what the robot can take: its wheels' limit, or a holonomic robot's two discs.
      bool wheelsOk = true;
      if (holonomic) {
        arc.twist = {0.0, 0.0, first, second};
        const engine::Vec2 change{first - input.velocity.vx, second - input.velocity.vy};
        wheelsOk = std::hypot(first, second) <= limits.vMax &&
                   engine::Length(change) <= limits.accelMax * input.dt * (1.0 + 1e-12);
      } else {
        arc.twist = {first, second};
        const WheelSpeeds wheels = WheelsFromTwist(arc.twist, input.drive);
        wheelsOk = std::max(std::abs(wheels.left), std::abs(wheels.right)) <= limits.wheelSpeedMax;
      }
      const double speed = holonomic ? std::hypot(first, second) : arc.twist.v;
      // The exact constant-twist arc, a tick at a time: the heading turns by omega dt, so its
      // cosine and sine follow by one rotation per step.
      const double turn = arc.twist.omega * input.dt;
      const double turnCos = std::cos(turn), turnSin = std::sin(turn);
      double c = std::cos(input.pose.theta), s = std::sin(input.pose.theta);
      engine::Vec2 p = input.pose.Position();
      double clearance = INFINITY;
      bool reachesGoal = false;
      // What an arc makes of a gap is its least with the capped clearance (and whether it is
      // negative), so a gap is needed exactly only below the cap and what the clearance so far
      // is: a map's nearest-rectangle search then leaves out what lies farther.
      for (std::size_t o = 0; o < gaps.size(); ++o) {
        gaps[o] = engine::ShapeDistance(p, input.robotRadius, forecast.shapes[o],
                                        forecast.Row(0)[o], engine::DistanceMode::Surface,
                                        exact ? INFINITY : settings.clearanceCap);
      }
      if (keepPaths) arc.path.push_back(p);
      double theta = input.pose.theta;
      for (int k = 1; k <= steps && wheelsOk; ++k) {
        const double c2 = c * turnCos - s * turnSin;
        const double s2 = s * turnCos + c * turnSin;
        if (holonomic) {
          p = p + input.dt * engine::Vec2{first, second};  // a straight line, the heading kept
        } else if (std::abs(arc.twist.omega) > 1e-9) {
          const double radius = arc.twist.v / arc.twist.omega;
          p = p + engine::Vec2{radius * (s2 - s), -radius * (c2 - c)};
        } else {
          p = p + (arc.twist.v * input.dt) * engine::Vec2{c, s};
        }
        c = c2;
        s = s2;
        theta += turn;
        if (keepPaths) arc.path.push_back(p);
        // A contact is an overlap that begins or deepens: an arc that leaves an overlap the
        // robot is already in (pushed by a moving obstacle) is a way out, not a collision.
        const auto row = forecast.Row(std::min(k, forecast.steps));
        bool contact = false;
        for (std::size_t o = 0; o < row.size(); ++o) {
          // A shape lies within its bounding circle: one whose centre is farther than the
          // clearance so far (plus both radii) neither touches nor comes closer, and costs no
          // square root.
          const engine::Vec2 d = row[o].Position() - p;
          const double needed = std::min(clearance, settings.clearanceCap);
          const double reach = needed + reaches[o];
          if (d.x * d.x + d.y * d.y >= reach * reach) {
            gaps[o] = INFINITY;
            continue;
          }
          const double gap =
              engine::ShapeDistance(p, input.robotRadius, forecast.shapes[o], row[o],
                                    engine::DistanceMode::Surface, exact ? INFINITY : needed);
          clearance = std::min(clearance, std::max(gap, 0.0));
          contact = contact || (gap < 0.0 && gap < gaps[o]);
          gaps[o] = gap;
        }
        if (contact) {
          clearance = 0.0;
          arc.contactTime = k * input.dt;
          break;
        }
        // The run ends where the arc reaches the goal: nothing after matters.
        const engine::Vec2 g = input.goal - p;
        if (g.x * g.x + g.y * g.y < input.goalTolerance * input.goalTolerance) {
          reachesGoal = true;
          break;
        }
      }
      // Admissible: the robot could stop before the first contact (Fox et al., V_a):
      // v <= sqrt(2 dist vdot_b) and |omega| <= sqrt(2 angle omegadot_b), with dist and angle
      // what the arc covers up to its last free step (none if the very first step touches).
      // A holonomic robot brakes along its line, and does not turn.
      const double free = arc.contactTime - input.dt;
      const double travelled = speed * free;
      const double turned = holonomic ? 0.0 : std::abs(arc.twist.omega) * free;
      const double turnRate = holonomic ? 0.0 : std::abs(arc.twist.omega);
      arc.admissible = wheelsOk && (std::isinf(arc.contactTime) ||
                                    (speed <= std::sqrt(2.0 * travelled * limits.accelMax) &&
                                     turnRate <= std::sqrt(2.0 * turned * limits.alphaMax)));
      if (arc.admissible) {
        // Heading: how far the robot at the arc's end faces away from the goal (none if the arc
        // reaches it).
        // A holonomic robot faces the way it moves (its heading when it stands).
        const engine::Vec2 ahead = input.goal - p;
        const double facing = holonomic && speed > 0.0 ? std::atan2(second, first) : theta;
        const double error =
            reachesGoal ? 0.0 : engine::WrapAngle(std::atan2(ahead.y, ahead.x) - facing);
        arc.heading = 1.0 - std::abs(error) / std::numbers::pi;
        // Fox et al.'s dist: how far the arc goes before its first contact (capped), and no
        // farther than its least clearance on the way.
        const double reach = std::isinf(arc.contactTime) ? INFINITY : travelled;
        arc.clearance = std::min({reach, clearance, settings.clearanceCap}) / settings.clearanceCap;
        arc.velocity = 1.0 - std::abs(speed - goalSpeed) / limits.vMax;
        arc.score = settings.headingWeight * arc.heading +
                    settings.clearanceWeight * arc.clearance +
                    settings.velocityWeight * arc.velocity;
      }
      plan.arcs.push_back(std::move(arc));
    }
  }
  // Fox et al.'s obstacles stand still, so a robot that can stop is safe; ours move, and a
  // stopped robot can still be hit. Where some arc has no predicted contact over sim_time,
  // only those are admissible; the stopping rule decides among the rest when none has.
  const bool anyFree = std::any_of(plan.arcs.begin(), plan.arcs.end(), [](const DwaArc& arc) {
    return arc.admissible && std::isinf(arc.contactTime);
  });
  for (DwaArc& arc : plan.arcs) {
    if (anyFree && !std::isinf(arc.contactTime)) arc.admissible = false;
    plan.admissible += arc.admissible ? 1 : 0;
  }
  // Fox et al.'s smoothing: each score the mean of the admissible ones around it on the grid.
  if (settings.smoothing) {
    std::vector<double> smoothed(plan.arcs.size(), -INFINITY);
    for (int i = 0; i < settings.vSamples; ++i) {
      for (int j = 0; j < settings.omegaSamples; ++j) {
        const auto at = static_cast<std::size_t>(i * settings.omegaSamples + j);
        if (!plan.arcs[at].admissible) continue;
        double sum = 0.0;
        int count = 0;
        for (int di = -1; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            const int ni = i + di, nj = j + dj;
            if (ni < 0 || nj < 0 || ni >= settings.vSamples || nj >= settings.omegaSamples)
              continue;
            const DwaArc& near =
                plan.arcs[static_cast<std::size_t>(ni * settings.omegaSamples + nj)];
            if (!near.admissible) continue;
            sum += near.score;
            ++count;
          }
        }
        smoothed[at] = sum / count;
      }
    }
    for (std::size_t a = 0; a < plan.arcs.size(); ++a) plan.arcs[a].score = smoothed[a];
  }
  // The best admissible arc, the first on ties; none: brake as hard as the window allows.
  if (holonomic) {
    const engine::Vec2 now{input.velocity.vx, input.velocity.vy};
    const double speedNow = engine::Length(now);
    const double kept =
        speedNow > 0.0 ? std::max(0.0, speedNow - limits.accelMax * input.dt) / speedNow : 0.0;
    plan.chosen = {0.0, 0.0, kept * now.x, kept * now.y};
  } else {
    plan.chosen = {window.vLow, std::clamp(0.0, window.omegaLow, window.omegaHigh)};
  }
  for (const DwaArc& arc : plan.arcs) {
    if (arc.admissible && arc.score > plan.bestScore) {
      plan.bestScore = arc.score;
      plan.chosen = arc.twist;
    }
  }
  return plan;
}

ForecastRegion DwaForecastRegion(const BrainInput& input, const DwaSettings& settings) {
  // Every arc's speed is within the dynamic window, so its points stay within steps x dt x |v|
  // of the robot; rounded up a little.
  const DynamicWindow window =
      WindowOf(input.velocity, input.limits.Or(settings.fallback), input.dt, input.model);
  const double fastest =
      input.model == RobotModel::Holonomic
          ? std::hypot(std::max(std::abs(window.vLow), std::abs(window.vHigh)),
                       std::max(std::abs(window.omegaLow), std::abs(window.omegaHigh)))
          : std::max(std::abs(window.vLow), std::abs(window.vHigh));
  const double travel = static_cast<double>(ArcSteps(settings.simTime, input.dt)) * input.dt *
                        fastest * (1.0 + 1e-12);
  const double within = travel + settings.clearanceCap + input.robotRadius;
  return {input.pose.Position(), [within](const engine::Shape& shape) {
            return RoundedUp(within + engine::BoundingRadius(shape));
          }};
}

DwaBrain::DwaBrain(const DwaSettings& settings)
    : m_settings(settings), m_gaps(PreviousImplementation() ? DwaGaps::Exact : DwaGaps::Needed) {}

BrainDecision DwaBrain::Decide(const BrainInput& input) {
  const ForecastRegion region = DwaForecastRegion(input, m_settings);
  Forecast(*input.obstacles, input.time, input.dt, m_settings.prediction,
           ArcSteps(m_settings.simTime, input.dt), m_forecast, &region);
  DwaPlan plan = PlanDwa(input, m_settings, m_forecast, m_tracing, m_gaps);
  BrainDecision decision;
  decision.twist = plan.chosen;
  for (const double value : CommandPair(input.model, plan.chosen)) {
    decision.values.Push(engine::Value::F64(value));
  }
  decision.values.Push(engine::Value::F64(plan.admissible > 0 ? plan.bestScore : 0.0));
  decision.values.Push(engine::Value::I64(plan.admissible));
  if (m_tracing) m_last = std::move(plan);
  return decision;
}

void DwaBrain::Draw(BrainCanvas& canvas, const engine::Pose2&) const {
  if (!m_last) return;
  const DwaArc* chosen = nullptr;
  for (const DwaArc& arc : m_last->arcs) {
    if (!arc.admissible) {
      canvas.Path(arc.path, {150, 150, 150, 50}, 1.0);
      continue;
    }
    // Red (worst) to green (best) over the scores in [0, 1].
    const double share = std::clamp(arc.score, 0.0, 1.0);
    const auto red = static_cast<std::uint8_t>(230 * (1.0 - share));
    const auto green = static_cast<std::uint8_t>(200 * share);
    canvas.Path(arc.path, {red, green, 40, 120}, 1.0);
    if (arc.twist == m_last->chosen && arc.score == m_last->bestScore) chosen = &arc;
  }
  if (chosen != nullptr) canvas.Path(chosen->path, {240, 130, 0, 255}, 3.5);
}

}  // namespace game
