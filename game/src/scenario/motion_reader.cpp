// Reading obstacles: their shapes, and their motion as expressions of t evaluated at every
// tick on load, or waypoints.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/input_error.h"
#include "game/scenario/limits.h"
#include "scenario/scenario_reading.h"
#include "scenario/shape_codec.h"
#include "scenario/yaml_reader.h"

namespace game {

using engine::InputError;

namespace {

// Compiles an expression of t and evaluates it at every tick (into values), so that a motion
// that is not finite, or leaves the world, is reported with its time on load.
Expression ReadExpression(const MapReader& reader, const YAML::Node& value, const std::string& key,
                          const Scenario& scenario, std::uint64_t ticks,
                          std::vector<double>& values) {
  if (!value.IsScalar()) reader.Fail(value, "'" + key + "' must be an expression of t");
  const std::string& text = value.Scalar();
  if (text.size() > kMaxExpressionLength) {
    reader.Fail(value, "'" + key + "' is " + std::to_string(text.size()) +
                           " characters long; the limit is " +
                           std::to_string(kMaxExpressionLength));
  }
  const Place place = PlaceOf(value);
  // yaml-cpp tags quoted scalars "!"; their text starts one column after the quote.
  const int textColumn = place.column + (value.Tag() == "!" ? 1 : 0);
  try {
    Expression expression(text);
    values.resize(ticks + 1);
    for (std::uint64_t tick = 0; tick <= ticks; ++tick) {
      const double t = static_cast<double>(tick) * scenario.dt;
      const double result = expression.Evaluate(t);
      if (!std::isfinite(result)) {
        std::ostringstream problem;
        problem << "'" << key << "' = " << text << " is "
                << (std::isnan(result) ? "not a number" : "infinite") << " at t = " << t << " s";
        reader.Fail(value, problem.str());
      }
      if (std::abs(result) > kMaxMagnitude) {
        std::ostringstream problem;
        problem << "'" << key << "' = " << text << " is " << result << " at t = " << t
                << " s, beyond the " << kMaxMagnitude << " m this dbugsim simulates";
        reader.Fail(value, problem.str());
      }
      values[tick] = result;
    }
    return expression;
  } catch (const ExpressionError& error) {
    const int offset = std::min(error.Position(), static_cast<int>(text.size()));
    throw InputError(reader.File(), place.line, textColumn + offset,
                     "bad expression for '" + key + "': " + error.what());
  }
}

// How far positions xs, ys sampled at consecutive ticks move from each tick to the next.
std::vector<double> StepsOf(const std::vector<double>& xs, const std::vector<double>& ys) {
  std::vector<double> steps;
  for (std::size_t tick = 1; tick < xs.size(); ++tick) {
    steps.push_back(std::hypot(xs[tick] - xs[tick - 1], ys[tick] - ys[tick - 1]));
  }
  return steps;
}

// A warning for the first tick on which an obstacle moves faster than kSuspiciousSpeed.
std::optional<std::string> SpeedWarning(const std::vector<double>& steps, double dt,
                                        const std::string& what, const std::string& file,
                                        Place place) {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double step = steps[i];
    if (step / dt <= kSuspiciousSpeed) continue;
    std::ostringstream problem;
    problem << "warning: " << what << " moves " << step
            << " m between t = " << static_cast<double>(i) * dt
            << " s and t = " << static_cast<double>(i + 1) * dt << " s (" << step / dt
            << " m/s, faster than " << kSuspiciousSpeed << " m/s: a jump in its motion?)";
    return InputError(file, place.line, place.column, problem.str()).what();
  }
  return std::nullopt;
}

// How fast a script sampled at ticks of dt from 0 moves, given its steps (planners' forecasts
// leave out what cannot come near by that speed).
SampledSpeed SampledSpeedOf(const std::vector<double>& steps, double dt) {
  const double longest = steps.empty() ? 0.0 : *std::max_element(steps.begin(), steps.end());
  return {dt, static_cast<double>(steps.size()) * dt, longest / dt};
}

}  // namespace

WaypointPath ReadWaypoints(const YAML::Node& node, const std::string& file,
                           const std::string& what) {
  const MapReader motion(node, file, what + " motion", {"waypoints", "speed", "mode", "wait"});
  const YAML::Node list = motion.Required("waypoints");
  WaypointPath path;
  path.points = ReadPoints(motion, list, "waypoints");
  const YAML::Node speed = motion.Required("speed");
  path.speed = motion.AtMost(speed, "speed", motion.Positive(speed, "speed"), kMaxPathSpeed);
  if (const YAML::Node mode = motion.Optional("mode"); mode.IsDefined()) {
    path.mode = *ModeNamed(motion.Choice(mode, "mode", ModeNames()));
  }
  if (const YAML::Node wait = motion.Optional("wait"); wait.IsDefined()) {
    path.wait = motion.Finite(wait, "wait");
    if (path.wait < 0.0) motion.Fail(wait, "'wait' must be 0 or more, got " + wait.Scalar());
  }
  if (const std::string problem = WaypointProblem(path); !problem.empty()) {
    motion.Fail(list, what + ": " + problem);
  }
  return path;
}

namespace {

// What evaluating every motion expression at every tick costs, in characters x ticks, found
// before any is evaluated.
double ExpressionWork(const YAML::Node& list, std::uint64_t ticks) {
  double characters = 0.0;
  for (const auto& obstacle : list) {
    if (!obstacle.IsMap()) continue;
    const YAML::Node motion = obstacle["motion"];  // const: looks up, never inserts
    if (!motion.IsDefined() || !motion.IsMap()) continue;
    for (const char* key : {"x", "y", "theta"}) {
      const YAML::Node text = motion[key];
      if (text.IsDefined() && text.IsScalar()) {
        characters += static_cast<double>(text.Scalar().size());
      }
    }
  }
  return characters * static_cast<double>(ticks + 1);
}

}  // namespace

void ReadObstacles(const YAML::Node& list, const MapReader& top, const LoadOptions& options,
                   Scenario& scenario) {
  if (!list.IsSequence()) top.Fail(list, "'obstacles' must be a list");
  const std::uint64_t ticks = scenario.DurationTicks();
  if (list.size() > kMaxObstacles) {
    top.Fail(list, std::to_string(list.size()) + " obstacles; the limit is " +
                       std::to_string(kMaxObstacles));
  }
  if (list.size() * (ticks + 1) > kMaxObstacleTicks) {
    top.Fail(list, std::to_string(list.size()) + " obstacles over " + std::to_string(ticks) +
                       " ticks is more than this dbugsim simulates (" +
                       std::to_string(kMaxObstacleTicks) + " obstacle-ticks)");
  }
  if (const double work = ExpressionWork(list, ticks);
      !options.unlimitedWork && work > kMaxExpressionWork) {
    std::ostringstream problem;
    problem << "evaluating the motion expressions at each of the " << ticks + 1 << " ticks is "
            << work << " expression characters, over the budget of " << kMaxExpressionWork
            << "; shorten the expressions or the duration, or pass --no-work-budget";
    top.Fail(list, problem.str());
  }
  std::vector<double> xs, ys, thetas;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = "obstacle " + std::to_string(i + 1);
    const YAML::Node node = list[i];
    // The keys allowed depend on the shape, so it is read first.
    std::string kind;
    if (node.IsMap() && node["shape"].IsDefined() && node["shape"].IsScalar()) {
      kind = node["shape"].Scalar();
    }
    const auto keys = ShapeKeys(kind);
    // An unknown shape allows every shape's keys, so its name is what the message is about.
    std::vector<std::string> allowed = {"shape", "motion", "pose"};
    std::string kinds;
    for (const std::string& name : ShapeKindNames()) {
      const std::vector<std::string> shapeKeys = *ShapeKeys(name);
      if (!keys || name == kind) allowed.insert(allowed.end(), shapeKeys.begin(), shapeKeys.end());
      kinds += (kinds.empty() ? "" : ", ") + name;
    }
    const MapReader obstacle(node, top.File(), what, allowed);
    const YAML::Node shapeNode = obstacle.Required("shape");
    if (!keys) {
      obstacle.Fail(shapeNode, "unknown shape '" + obstacle.Text(shapeNode, "shape") +
                                   "' (expected: " + kinds + ")");
    }
    const ShapeSpec description = ReadShape(obstacle, kind, what);
    auto made = MakeShape(description);
    if (const auto* problem = std::get_if<std::string>(&made)) {
      obstacle.Fail(obstacle.Optional("points"), what + ": " + *problem);
    }
    engine::Shape shape = std::get<engine::Shape>(std::move(made));
    const YAML::Node motionNode = obstacle.Optional("motion");
    const YAML::Node poseNode = obstacle.Optional("pose");
    if (motionNode.IsDefined() && poseNode.IsDefined()) {
      obstacle.Fail(poseNode, what + " moves (motion) or stands (pose), not both");
    }
    if (!motionNode.IsDefined()) {
      // Standing still, at its pose (default: the world's origin, for shapes given in world
      // coordinates such as walls).
      engine::Pose2 at;
      if (poseNode.IsDefined()) {
        const MapReader pose(poseNode, top.File(), what + " pose", {"x", "y", "theta"});
        at = {pose.Coordinate(pose.Required("x"), "x"), pose.Coordinate(pose.Required("y"), "y"),
              engine::WrapAngle(pose.CoordinateOr("theta", 0.0))};
      }
      scenario.obstacles.push_back({description, std::move(shape), Trajectory(at), {}});
      continue;
    }
    if (motionNode.IsMap() && motionNode["waypoints"].IsDefined()) {
      scenario.obstacles.push_back({description,
                                    std::move(shape),
                                    Trajectory(ReadWaypoints(motionNode, top.File(), what)),
                                    {}});
      continue;
    }
    const MapReader motion(motionNode, top.File(), what + " motion", {"x", "y", "theta"});
    Expression x = ReadExpression(motion, motion.Required("x"), "x", scenario, ticks, xs);
    Expression y = ReadExpression(motion, motion.Required("y"), "y", scenario, ticks, ys);
    std::optional<Expression> theta;
    if (const YAML::Node value = motion.Optional("theta"); value.IsDefined()) {
      theta = ReadExpression(motion, value, "theta", scenario, ticks, thetas);
    }
    const std::vector<double> steps = StepsOf(xs, ys);
    if (auto warning = SpeedWarning(steps, scenario.dt, what, top.File(), PlaceOf(motionNode))) {
      scenario.warnings.push_back(std::move(*warning));
    }
    Trajectory trajectory(std::move(x), std::move(y), std::move(theta));
    trajectory.SetSampledSpeed(SampledSpeedOf(steps, scenario.dt));
    scenario.obstacles.push_back({description, std::move(shape), std::move(trajectory), {}});
  }
}

}  // namespace game
