// Scenario loading: YAML through yaml-cpp, motion expressions through muparser. Every
// problem becomes one engine::InputError naming the file, line, column and the problem.
#include "game/scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "engine/assert.h"
#include "engine/file_input.h"
#include "engine/input_error.h"
#include "game/planners/planner.h"
#include "scenario/yaml_reader.h"

namespace game {

namespace {

using engine::InputError;

// Limits that keep a hand-written or damaged file from hanging the program or exhausting
// memory; a real scenario is far below each.
constexpr std::size_t kMaxFileBytes = 1u << 20;
constexpr std::size_t kMaxObstacles = 1000;
constexpr std::size_t kMaxRobots = 100;
constexpr std::uint64_t kMaxTicks = 1'000'000;
constexpr std::uint64_t kMaxObstacleTicks = 10'000'000;  // what loading evaluates
constexpr std::size_t kMaxExpressionLength = 1000;
// A lidar's cost is beams ray casts a tick, and each beam a column of the recording.
constexpr long long kMaxLidarBeams = 2048;
constexpr double kMaxLidarRange = 1000.0;
// Every expression is evaluated at every tick on load; its cost grows with its length.
constexpr double kMaxExpressionWork = 5e9;  // characters x ticks: about 8 s on one core
// dt: above 1 s the explicit Euler step of the goal law stops being a fair model of the
// robot; below 1 us obstacle velocities (displacement / dt) leave float range.
constexpr double kMinDt = 1e-6;
constexpr double kMaxDt = 1.0;
// A scripted obstacle faster than this between two ticks is most likely a jump in its script
// (1/(t - 5) with t = 5 between ticks): worth a warning, not an error.
constexpr double kSuspiciousSpeed = 100.0;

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

// A waypoint path's speed, m/s: faster is a jump, not a walk.
constexpr double kMaxWaypointSpeed = 1000.0;
// A polygon (or a waypoint path) has at most this many points: more is a map, not an obstacle.
constexpr std::size_t kMaxPolygonPoints = 256;

// The keys each shape has, besides shape, motion and pose.
const std::vector<std::pair<std::string, std::vector<std::string>>>& ShapeKeys() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> keys = {
      {"circle", {"radius"}},
      {"box", {"width", "height"}},
      {"polygon", {"points"}},
      {"wall", {"from", "to", "thickness"}},
  };
  return keys;
}

// A point [x, y]; `item` (from 1) names its place in a list of them.
engine::Vec2 ReadPoint(const MapReader& reader, const YAML::Node& value, const std::string& key,
                       std::size_t item = 0) {
  if (!value.IsSequence() || value.size() != 2) {
    reader.Fail(value, "'" + key + "'" + (item ? " item " + std::to_string(item) : "") +
                           " must be a point [x, y]");
  }
  return {reader.Coordinate(value[0], key), reader.Coordinate(value[1], key)};
}

// A list of at most kMaxPolygonPoints points [x, y] (a polygon's, a path's waypoints).
std::vector<engine::Vec2> ReadPoints(const MapReader& reader, const YAML::Node& list,
                                     const std::string& key) {
  if (!list.IsSequence()) reader.Fail(list, "'" + key + "' must be a list of [x, y]");
  if (list.size() > kMaxPolygonPoints) {
    reader.Fail(list, std::to_string(list.size()) + " " + key + "; the limit is " +
                          std::to_string(kMaxPolygonPoints));
  }
  std::vector<engine::Vec2> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    points.push_back(ReadPoint(reader, list[i], key, i + 1));
  }
  return points;
}

// A waypoint path (motion: {waypoints, speed, mode, wait}).
WaypointPath ReadWaypoints(const YAML::Node& node, const std::string& file,
                           const std::string& what) {
  const MapReader motion(node, file, what + " motion", {"waypoints", "speed", "mode", "wait"});
  const YAML::Node list = motion.Required("waypoints");
  WaypointPath path;
  path.points = ReadPoints(motion, list, "waypoints");
  const YAML::Node speed = motion.Required("speed");
  path.speed = motion.AtMost(speed, "speed", motion.Positive(speed, "speed"), kMaxWaypointSpeed);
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

// The obstacle's shape description from the keys its kind has.
ShapeSpec ReadShape(const MapReader& obstacle, const std::string& kind, const std::string& what) {
  if (kind == "circle") return CircleSpec{obstacle.Size(obstacle.Required("radius"), "radius")};
  if (kind == "box") {
    return BoxSpec{obstacle.Size(obstacle.Required("width"), "width"),
                   obstacle.Size(obstacle.Required("height"), "height")};
  }
  if (kind == "wall") {
    const YAML::Node fromNode = obstacle.Required("from");
    WallSpec wall{ReadPoint(obstacle, fromNode, "from"),
                  ReadPoint(obstacle, obstacle.Required("to"), "to"),
                  obstacle.Size(obstacle.Required("thickness"), "thickness")};
    if (engine::Distance(wall.from, wall.to) < kMinSize) {
      obstacle.Fail(fromNode, what + ": a wall needs 'from' and 'to' apart");
    }
    return wall;
  }
  return PolygonSpec{ReadPoints(obstacle, obstacle.Required("points"), "points")};
}

// The keys of `robot:`; an item of `robots:` has these and extra.
std::vector<std::string> RobotKeys(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> keys = {"start",        "axle_length", "wheel_radius", "radius",
                                   "sensor_range", "limits",      "lidar",        "sensing"};
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

// A robot's keys (`robot:`, or an item of `robots:`, which also has the keys in extra).
void ReadRobotSpec(const YAML::Node& node, const std::string& file, const std::string& what,
                   const std::vector<std::string>& extra, RobotSpec& spec) {
  MapReader robot(node, file, what, RobotKeys(extra));
  MapReader start(robot.Required("start"), file, what + ".start", {"x", "y", "theta"});
  spec.start.x = start.Coordinate(start.Required("x"), "x");
  spec.start.y = start.Coordinate(start.Required("y"), "y");
  spec.start.theta = engine::WrapAngle(start.CoordinateOr("theta", 0.0));

  spec.drive.axleLength = robot.SizeOr("axle_length", spec.drive.axleLength);
  spec.drive.wheelRadius = robot.SizeOr("wheel_radius", spec.drive.wheelRadius);
  spec.radius = robot.SizeOr("radius", spec.drive.axleLength / 2.0);
  if (const YAML::Node range = robot.Optional("sensor_range"); range.IsDefined()) {
    spec.sensorRange = robot.Number(range, "sensor_range");
    if (std::isnan(spec.sensorRange) || spec.sensorRange <= 0.0) {
      robot.Fail(range, "'sensor_range' must be positive (.inf for unlimited)");
    }
    if (std::isfinite(spec.sensorRange)) robot.Size(range, "sensor_range");
  }
  if (const YAML::Node node = robot.Optional("limits"); node.IsDefined()) {
    MapReader limits(node, file, what + ".limits",
                     {"v_max", "omega_max", "accel_max", "alpha_max", "wheel_speed_max"});
    RobotLimits& l = spec.limits;
    l.vMax = limits.SizeOr("v_max", l.vMax);
    l.omegaMax = limits.SizeOr("omega_max", l.omegaMax);
    l.accelMax = limits.SizeOr("accel_max", l.accelMax);
    l.alphaMax = limits.SizeOr("alpha_max", l.alphaMax);
    l.wheelSpeedMax = limits.SizeOr("wheel_speed_max", l.wheelSpeedMax);
  }
  if (const YAML::Node node = robot.Optional("lidar"); node.IsDefined()) {
    MapReader lidar(node, file, what + ".lidar", {"beams", "fov", "range", "noise_std", "rate"});
    LidarSpec scanner;
    const YAML::Node beams = lidar.Required("beams");
    const long long count = lidar.Integer(beams, "beams");
    if (count < 1 || count > kMaxLidarBeams) {
      lidar.Fail(beams, "'beams' must be between 1 and " + std::to_string(kMaxLidarBeams) +
                            ", got " + beams.Scalar());
    }
    scanner.beams = static_cast<int>(count);
    if (const YAML::Node fov = lidar.Optional("fov"); fov.IsDefined()) {
      scanner.fov = lidar.AtMost(fov, "fov", lidar.Positive(fov, "fov"), 2.0 * std::numbers::pi);
    }
    if (const YAML::Node range = lidar.Optional("range"); range.IsDefined()) {
      scanner.range = lidar.AtMost(range, "range", lidar.Size(range, "range"), kMaxLidarRange);
    }
    if (const YAML::Node noise = lidar.Optional("noise_std"); noise.IsDefined()) {
      scanner.noiseStd = lidar.Finite(noise, "noise_std");
      if (scanner.noiseStd < 0.0) {
        lidar.Fail(noise, "'noise_std' must be 0 or more, got " + noise.Scalar());
      }
      lidar.AtMost(noise, "noise_std", scanner.noiseStd, scanner.range);
    }
    if (const YAML::Node rate = lidar.Optional("rate"); rate.IsDefined()) {
      scanner.rate = lidar.AtMost(rate, "rate", lidar.Positive(rate, "rate"), 1.0 / kMinDt);
    }
    spec.lidar = scanner;
  }
  if (const YAML::Node sensing = robot.Optional("sensing"); sensing.IsDefined()) {
    if (robot.Choice(sensing, "sensing", {"ground_truth", "lidar"}) == "lidar") {
      if (!spec.lidar) robot.Fail(sensing, "'sensing: lidar' needs a " + what + ".lidar");
      spec.sensing = Sensing::Lidar;
    }
  }
}

void ReadEpisode(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  MapReader episode(node, file, "episode", {"time_limit", "on_collision"});
  if (const YAML::Node limit = episode.Optional("time_limit"); limit.IsDefined()) {
    const double seconds = episode.Positive(limit, "time_limit");
    if (seconds > scenario.duration) {
      episode.Fail(limit, "'time_limit' must not exceed the duration (" + Show(scenario.duration) +
                              " s), got " + limit.Scalar());
    }
    scenario.episode.timeLimit = seconds;
    if (scenario.TickLimit() < 1) episode.Fail(limit, "'time_limit' is shorter than one tick (dt)");
  }
  if (const YAML::Node onCollision = episode.Optional("on_collision"); onCollision.IsDefined()) {
    scenario.episode.onCollision =
        episode.Choice(onCollision, "on_collision", {"continue", "end"}) == "end"
            ? EpisodeSpec::OnCollision::End
            : EpisodeSpec::OnCollision::Continue;
  }
}

// The map file is named relative to the scenario's folder, and kept as resolved, so that a
// saved copy or a recording's embedded scenario finds the same file.
void ReadMap(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  MapReader reader(node, file, "map", {"file", "unknown"});
  const YAML::Node fileNode = reader.Required("file");
  std::filesystem::path mapPath = reader.Text(fileNode, "file");
  if (mapPath.is_relative()) mapPath = std::filesystem::path(file).parent_path() / mapPath;
  MapSpec map;
  map.file = std::filesystem::absolute(mapPath).lexically_normal().string();
  const std::string named = mapPath.lexically_normal().string();  // in messages, as the user would
  if (const YAML::Node unknown = reader.Optional("unknown"); unknown.IsDefined()) {
    map.unknown = reader.Choice(unknown, "unknown", {"occupied", "free"}) == "free"
                      ? UnknownCells::Free
                      : UnknownCells::Occupied;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(map.file, error)) {
    reader.Fail(fileNode,
                "map file '" + fileNode.Scalar() + "' does not exist (looked for " + named + ")");
  }
  map.loaded = LoadMap(named, map.unknown);
  scenario.map = std::move(map);
}

void ReadGoal(const YAML::Node& node, const std::string& file, const std::string& what,
              GoalSpec& spec) {
  MapReader goal(node, file, what, {"x", "y", "tolerance"});
  spec.position.x = goal.Coordinate(goal.Required("x"), "x");
  spec.position.y = goal.Coordinate(goal.Required("y"), "y");
  spec.tolerance = goal.SizeOr("tolerance", spec.tolerance);
}

// `robots:`, a list of robots each with its goal and optionally its planner: the first is the
// scenario's robot and goal, the others its other robots.
void ReadRobots(const YAML::Node& list, const MapReader& top, Scenario& scenario) {
  if (!list.IsSequence() || list.size() == 0) top.Fail(list, "'robots' must be a list of robots");
  if (list.size() > kMaxRobots) {
    top.Fail(list,
             std::to_string(list.size()) + " robots; the limit is " + std::to_string(kMaxRobots));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = "robot " + std::to_string(i + 1);
    RobotSpec robot;
    ReadRobotSpec(list[i], top.File(), what, {"goal", "planner"}, robot);
    const MapReader entry(list[i], top.File(), what, RobotKeys({"goal", "planner"}));
    GoalSpec goal;
    ReadGoal(entry.Required("goal"), top.File(), what + ".goal", goal);
    std::optional<std::string> planner;
    if (const YAML::Node name = entry.Optional("planner"); name.IsDefined()) {
      if (i == 0) {
        entry.Fail(name,
                   "robot 1 is driven by the planner the run is given (--planner); 'planner' "
                   "is for the robots after it");
      }
      planner = entry.Choice(name, "planner", PlannerNames());
    }
    if (i == 0) {
      scenario.robot = robot;
      scenario.goal = goal;
    } else {
      scenario.otherRobots.push_back({robot, goal, planner});
    }
  }
}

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
    const auto keys = std::find_if(ShapeKeys().begin(), ShapeKeys().end(),
                                   [&](const auto& entry) { return entry.first == kind; });
    // An unknown shape allows every shape's keys, so its name is what the message is about.
    std::vector<std::string> allowed = {"shape", "motion", "pose"};
    for (const auto& [name, shapeKeys] : ShapeKeys()) {
      if (keys == ShapeKeys().end() || keys->first == name) {
        allowed.insert(allowed.end(), shapeKeys.begin(), shapeKeys.end());
      }
    }
    const MapReader obstacle(node, top.File(), what, allowed);
    const YAML::Node shapeNode = obstacle.Required("shape");
    if (keys == ShapeKeys().end()) {
      obstacle.Fail(shapeNode, "unknown shape '" + obstacle.Text(shapeNode, "shape") +
                                   "' (expected: circle, box, polygon, wall)");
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

// One setting's value from YAML, read by its type and checked against its spec (settings.h).
SettingValue ReadSetting(const MapReader& reader, const YAML::Node& value, const SettingSpec& spec,
                         const std::string& key) {
  SettingValue result;
  switch (spec.type) {
    case SettingType::Real:
      result = reader.Number(value, key);
      break;
    case SettingType::Integer:
      result = static_cast<std::int64_t>(reader.Integer(value, key));
      break;
    case SettingType::Seed: {
      unsigned long long seed;
      if (!value.IsScalar() || value.Scalar().starts_with('-') ||
          !YAML::convert<unsigned long long>::decode(value, seed)) {
        reader.Fail(value, "'" + key + "' must be a whole number >= 0");
      }
      result = static_cast<std::uint64_t>(seed);
      break;
    }
    case SettingType::Choice:
      result = reader.Text(value, key);
      break;
    case SettingType::Interval:
      if (!value.IsSequence() || value.size() != 2) {
        reader.Fail(value, "'" + key + "' must be a list [lower, upper]");
      }
      result = Bounds{reader.Number(value[0], key), reader.Number(value[1], key)};
      break;
  }
  if (const auto problem = CheckSetting(spec, result)) reader.Fail(value, *problem);
  return result;
}

// Reads the mapping at `where` of the planner section: the settings of block (those whose key
// starts with prefix; a dot nests them one mapping deeper) and, at a block's own level, the
// blocks under it. Anything else is an unknown key, rejected with what it could have been.
void ReadSettingsMap(const YAML::Node& node, const std::string& file, const SettingsBlock* block,
                     const std::string& blockPath, const std::string& prefix,
                     PlannerSettings& settings) {
  // The mapping's name in messages, "planner.dbug0.bounds" (appended: GCC 12 warns falsely on
  // "." + string).
  std::string where = blockPath;
  if (!prefix.empty()) where.append(".").append(prefix, 0, prefix.size() - 1);
  std::vector<std::string> allowed;
  auto allow = [&](const std::string& key) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) allowed.push_back(key);
  };
  if (block != nullptr) {
    for (const SettingSpec& spec : block->settings) {
      if (!spec.key.starts_with(prefix)) continue;
      const std::string rest = spec.key.substr(prefix.size());
      allow(rest.substr(0, rest.find('.')));
    }
  }
  std::vector<const SettingsBlock*> children;
  if (prefix.empty()) {
    for (const SettingsBlock* child : SettingsBlocks()) {
      const std::string& path = child->path;
      if (path.starts_with(blockPath + ".") &&
          path.find('.', blockPath.size() + 1) == std::string::npos) {
        allow(path.substr(blockPath.size() + 1));
        children.push_back(child);
      }
    }
  }
  const MapReader reader(node, file, where, allowed);
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const YAML::Node value = reader.Optional(key);
    const auto child = std::find_if(children.begin(), children.end(), [&](const SettingsBlock* c) {
      return c->path == blockPath + "." + key;
    });
    if (child != children.end()) {
      ReadSettingsMap(value, file, *child, (*child)->path, "", settings);
      continue;
    }
    const auto spec = std::find_if(block->settings.begin(), block->settings.end(),
                                   [&](const SettingSpec& s) { return s.key == prefix + key; });
    if (spec != block->settings.end()) {
      settings.Set(blockPath + "." + spec->key, ReadSetting(reader, value, *spec, key));
    } else {
      ReadSettingsMap(value, file, block, blockPath, prefix + key + ".", settings);
    }
  }
}

// The agents (`agents:`), appended to the obstacles.
void ReadAgents(const YAML::Node& list, const MapReader& top, Scenario& scenario) {
  if (!list.IsSequence()) top.Fail(list, "'agents' must be a list");
  const std::size_t total = scenario.obstacles.size() + list.size();
  if (total > kMaxObstacles) {
    top.Fail(list, std::to_string(total) + " obstacles and agents; the limit is " +
                       std::to_string(kMaxObstacles));
  }
  if (total * (scenario.DurationTicks() + 1) > kMaxObstacleTicks) {
    top.Fail(list, std::to_string(total) + " obstacles and agents over " +
                       std::to_string(scenario.DurationTicks()) +
                       " ticks is more than this dbugsim simulates (" +
                       std::to_string(kMaxObstacleTicks) + " obstacle-ticks)");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = "agent " + std::to_string(i + 1);
    const MapReader reader(list[i], top.File(), what,
                           {"start", "goal", "goals", "loop", "radius", "preferred_speed",
                            "behaviour", "sees_robot", "parameters"});
    AgentSpec agent;
    agent.start = ReadPoint(reader, reader.Required("start"), "start");
    const YAML::Node goal = reader.Optional("goal"), goals = reader.Optional("goals");
    if (goal.IsDefined() == goals.IsDefined()) {
      reader.Fail(goal.IsDefined() ? goals : list[i],
                  what + " needs either 'goal' [x, y] or 'goals' (a list of [x, y]), not both");
    }
    if (goal.IsDefined()) {
      agent.goals = {ReadPoint(reader, goal, "goal")};
    } else {
      agent.goals = ReadPoints(reader, goals, "goals");
      if (agent.goals.empty()) reader.Fail(goals, "'goals' must hold at least one point");
    }
    if (const YAML::Node loop = reader.Optional("loop"); loop.IsDefined()) {
      agent.loop = reader.Boolean(loop, "loop");
    }
    agent.radius = reader.SizeOr("radius", agent.radius);
    if (const YAML::Node speed = reader.Optional("preferred_speed"); speed.IsDefined()) {
      agent.preferredSpeed = reader.AtMost(
          speed, "preferred_speed", reader.Positive(speed, "preferred_speed"), kMaxWaypointSpeed);
    }
    agent.behaviour = "orca";
    if (const YAML::Node behaviour = reader.Optional("behaviour"); behaviour.IsDefined()) {
      agent.behaviour = reader.Choice(behaviour, "behaviour", AgentBehaviourNames());
    }
    if (const YAML::Node sees = reader.Optional("sees_robot"); sees.IsDefined()) {
      agent.seesRobot = reader.Boolean(sees, "sees_robot");
    }
    const AgentBehaviourDescriptor& behaviour = *FindAgentBehaviour(agent.behaviour);
    agent.parameters = ParameterValues(behaviour.parameters);
    if (const YAML::Node parameters = reader.Optional("parameters"); parameters.IsDefined()) {
      std::vector<std::string> keys;
      for (const SettingSpec& spec : behaviour.parameters) keys.push_back(spec.key);
      if (keys.empty() && parameters.IsMap() && parameters.size() > 0) {
        reader.Fail(parameters, what + ": behaviour '" + agent.behaviour + "' has no parameters");
      }
      const MapReader values(parameters, top.File(), what + "'s " + agent.behaviour + " parameters",
                             keys);
      for (const auto& entry : parameters) {
        const std::string key = entry.first.Scalar();
        const SettingSpec& spec = *agent.parameters.Spec(key);
        agent.parameters.SetValue(key, ReadSetting(values, entry.second, spec, key));
      }
    }
    // A linear agent's path is its start and goals: two in a row the same make no leg.
    if (!AgentReacts(agent)) {
      for (std::size_t g = 0; g < agent.goals.size(); ++g) {
        const engine::Vec2 from = g == 0 ? agent.start : agent.goals[g - 1];
        if (agent.goals[g] == from) {
          reader.Fail(goal.IsDefined() ? goal : goals[g],
                      what + " (linear) has goal " + std::to_string(g + 1) + " where " +
                          (g == 0 ? "it starts" : "goal " + std::to_string(g) + " is"));
        }
      }
    }
    ObstacleSpec obstacle = AgentObstacleSpec(agent);
    scenario.obstacles.push_back(std::move(obstacle));
  }
}

}  // namespace

std::variant<engine::Shape, std::string> MakeShape(const ShapeSpec& spec) {
  if (const auto* circle = std::get_if<CircleSpec>(&spec))
    return engine::CircleShape{circle->radius};
  if (const auto* box = std::get_if<BoxSpec>(&spec))
    return engine::MakeBox(box->width, box->height);
  if (const auto* wall = std::get_if<WallSpec>(&spec)) {
    return engine::MakeWall(wall->from, wall->to, wall->thickness);
  }
  auto polygon = engine::MakePolygon(std::get<PolygonSpec>(spec).points);
  if (auto* problem = std::get_if<std::string>(&polygon)) return std::move(*problem);
  return std::get<engine::PolygonShape>(std::move(polygon));
}

ObstacleSpec AgentObstacleSpec(AgentSpec agent) {
  const CircleSpec circle{agent.radius};
  if (AgentReacts(agent)) {
    Trajectory standing(engine::Pose2{agent.start.x, agent.start.y, 0.0});
    return {circle, engine::CircleShape{agent.radius}, std::move(standing), std::move(agent)};
  }
  WaypointPath path;
  path.points.push_back(agent.start);
  path.points.insert(path.points.end(), agent.goals.begin(), agent.goals.end());
  path.speed = agent.preferredSpeed;
  // Once through its goals, or round them and back to the start for ever.
  if (agent.loop) path.mode = WaypointPath::Mode::Loop;
  return {circle, engine::CircleShape{agent.radius}, Trajectory(std::move(path)), std::move(agent)};
}

std::size_t Scenario::ObstacleCount() const {
  return static_cast<std::size_t>(
      std::find_if(obstacles.begin(), obstacles.end(),
                   [](const ObstacleSpec& obstacle) { return obstacle.agent.has_value(); }) -
      obstacles.begin());
}

std::string Scenario::ObstacleName(std::size_t k) const {
  const std::size_t first = ObstacleCount();
  return k < first ? "obstacle " + std::to_string(k + 1) : "agent " + std::to_string(k - first + 1);
}

const std::string& PlannerOfRobot(const Scenario& scenario, std::size_t k,
                                  const std::string& planner) {
  if (k == 0) return planner;
  const auto& own = scenario.otherRobots[k - 1].planner;
  return own ? *own : planner;
}

bool HasUnscriptedMotion(const Scenario& scenario) {
  return !scenario.otherRobots.empty() ||
         std::any_of(scenario.obstacles.begin(), scenario.obstacles.end(),
                     [](const ObstacleSpec& obstacle) { return obstacle.Reacts(); });
}

void ObservedPredictionWhereUnscripted(Scenario& scenario) {
  if (!HasUnscriptedMotion(scenario)) return;
  for (const SettingsBlock* block : SettingsBlocks()) {
    for (const SettingSpec& spec : block->settings) {
      const std::string key = block->path + "." + spec.key;
      if (spec.role == SettingRole::Prediction && scenario.planner.Choice(key) == "oracle") {
        scenario.planner.Set(key, std::string("constant_velocity"));
      }
    }
  }
}

std::optional<OracleConflict> OracleProblem(const Scenario& scenario,
                                            const PlannerSettings& planner) {
  std::string who;
  for (std::size_t k = 0; k < scenario.obstacles.size() && who.empty(); ++k) {
    if (scenario.obstacles[k].Reacts()) {
      who = scenario.ObstacleName(k) + " (" + scenario.obstacles[k].agent->behaviour + ")";
    }
  }
  if (who.empty() && !scenario.otherRobots.empty()) who = "robot 2 (driven by its planner)";
  if (who.empty()) return std::nullopt;
  for (const SettingsBlock* block : SettingsBlocks()) {
    for (const SettingSpec& spec : block->settings) {
      if (spec.role != SettingRole::Prediction) continue;
      const std::string key = block->path + "." + spec.key;
      if (planner.Choice(key) != "oracle") continue;
      return OracleConflict{key, key + " is 'oracle', but " + who +
                                     " decides where it goes as it goes, so no script "
                                     "foretells it; use constant_velocity"};
    }
  }
  return std::nullopt;
}

std::uint64_t Scenario::DurationTicks() const {
  return static_cast<std::uint64_t>(std::llround(duration / dt));
}

std::uint64_t Scenario::TickLimit() const {
  return static_cast<std::uint64_t>(std::llround(episode.timeLimit.value_or(duration) / dt));
}

Scenario LoadScenario(const std::string& path, const LoadOptions& options) {
  return ParseScenario(engine::ReadFileBounded(path, kMaxFileBytes, "scenario file"), path,
                       options);
}

Scenario ParseScenario(const std::string& text, const std::string& path,
                       const LoadOptions& options) {
  if (text.size() > kMaxFileBytes) {
    throw InputError(path, 0, 0,
                     "scenario is " + std::to_string(text.size()) + " bytes; the limit is " +
                         std::to_string(kMaxFileBytes));
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw InputError(path, error.mark.line + 1, error.mark.column + 1, error.msg);
  }
  if (!root.IsMap()) throw InputError(path, 1, 1, "a scenario must be a mapping of settings");

  Scenario scenario;
  scenario.path = path;
  scenario.sourceText = text;
  MapReader top(root, path, "the scenario",
                {"name", "dt", "duration", "robot", "robots", "goal", "obstacles", "agents", "map",
                 "episode", "planner"});
  const YAML::Node name = top.Required("name");
  scenario.name = top.Text(name, "name");
  if (scenario.name.empty()) top.Fail(name, "'name' must not be empty");
  if (const YAML::Node dt = top.Optional("dt"); dt.IsDefined()) {
    scenario.dt = top.Positive(dt, "dt");
    if (scenario.dt < kMinDt || scenario.dt > kMaxDt) {
      top.Fail(dt, "'dt' must be between " + Show(kMinDt) + " and " + Show(kMaxDt) + " s, got " +
                       dt.Scalar());
    }
  }
  const YAML::Node duration = top.Required("duration");
  scenario.duration = top.Positive(duration, "duration");
  if (scenario.DurationTicks() < 1) {
    top.Fail(duration, "'duration' is shorter than one tick (dt)");
  }
  if (scenario.duration / scenario.dt > static_cast<double>(kMaxTicks)) {
    top.Fail(duration, "'duration' / 'dt' is more than " + std::to_string(kMaxTicks) + " ticks");
  }
  if (const YAML::Node episode = top.Optional("episode"); episode.IsDefined()) {
    ReadEpisode(episode, path, scenario);
  }
  if (const YAML::Node robots = top.Optional("robots"); robots.IsDefined()) {
    for (const char* key : {"robot", "goal"}) {
      if (top.Optional(key).IsDefined()) {
        top.Fail(top.Optional(key), std::string("'") + key +
                                        "' and 'robots' cannot both be given: each robot of "
                                        "'robots' has its own goal");
      }
    }
    ReadRobots(robots, top, scenario);
  } else {
    ReadRobotSpec(top.Required("robot"), path, "robot", {}, scenario.robot);
    ReadGoal(top.Required("goal"), path, "goal", scenario.goal);
  }
  ReadObstacles(top.Required("obstacles"), top, options, scenario);
  if (const YAML::Node agents = top.Optional("agents"); agents.IsDefined()) {
    ReadAgents(agents, top, scenario);
  }
  if (const YAML::Node map = top.Optional("map"); map.IsDefined()) ReadMap(map, path, scenario);
  // A robot that starts inside something that never moves can only be stuck; two robots that
  // start overlapping are in contact from the first state.
  std::vector<std::pair<const RobotSpec*, YAML::Node>> robots;
  if (const YAML::Node list = top.Optional("robots"); list.IsDefined()) {
    robots.emplace_back(&scenario.robot, list[0]["start"]);
    for (std::size_t i = 0; i < scenario.otherRobots.size(); ++i) {
      robots.emplace_back(&scenario.otherRobots[i].robot, list[i + 1]["start"]);
    }
  } else {
    robots.emplace_back(&scenario.robot, top.Required("robot")["start"]);
  }
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const RobotSpec& robot = *robots[r].first;
    const Place place = PlaceOf(robots[r].second);
    const std::string who = robots.size() == 1 ? "the robot" : "robot " + std::to_string(r + 1);
    const engine::CircleShape disc{robot.radius};
    for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
      const ObstacleSpec& obstacle = scenario.obstacles[k];
      if (obstacle.motion.Moves() || obstacle.agent) continue;
      if (engine::ShapesOverlap(disc, robot.start.Position(), obstacle.shape,
                                obstacle.motion.Fixed())) {
        throw InputError(
            path, place.line, place.column,
            who + " starts inside obstacle " + std::to_string(k + 1) + ", which does not move");
      }
    }
    if (scenario.map && engine::ShapesOverlap(disc, robot.start.Position(), MapShape(*scenario.map),
                                              scenario.map->loaded.origin)) {
      throw InputError(path, place.line, place.column, who + " starts inside the map's walls");
    }
    for (std::size_t q = 0; q < r; ++q) {
      const RobotSpec& other = *robots[q].first;
      if (engine::Distance(robot.start.Position(), other.start.Position()) <
          robot.radius + other.radius) {
        throw InputError(path, place.line, place.column,
                         who + " starts overlapping robot " + std::to_string(q + 1));
      }
    }
  }
  // Where agents decide as they go, planners extrapolate what they observe unless told
  // otherwise, and may not be told to read scripts that do not exist.
  ObservedPredictionWhereUnscripted(scenario);
  if (const YAML::Node planner = top.Optional("planner"); planner.IsDefined()) {
    ReadSettingsMap(planner, path, FindSettingsBlock("planner"), "planner", "", scenario.planner);
    if (const auto problem = OracleProblem(scenario, scenario.planner)) {
      // At the setting that says oracle: planner.dbug0.prediction is under planner: dbug0:.
      const std::string& key = problem->key;
      YAML::Node node = planner;
      std::size_t from = std::string("planner.").size();
      while (from <= key.size()) {
        const std::size_t dot = std::min(key.find('.', from), key.size());
        // reset, not =, which would assign into the tree.
        node.reset(static_cast<const YAML::Node&>(node)[key.substr(from, dot - from)]);
        from = dot + 1;
      }
      const Place place = PlaceOf(node);
      throw InputError(path, place.line, place.column, problem->message);
    }
  }
  return scenario;
}

}  // namespace game
