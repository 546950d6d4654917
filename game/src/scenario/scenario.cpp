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
#include "game/scenario/limits.h"
#include "scenario/scenario_reading.h"
#include "scenario/yaml_reader.h"

namespace game {

namespace {

using engine::InputError;

// The keys of `robot:`; an item of `robots:` has these and extra.
std::vector<std::string> RobotKeys(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> keys = {"start",        "model",  "axle_length",
                                   "wheel_radius", "radius", "sensor_range",
                                   "limits",       "lidar",  "sensing"};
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

  if (const YAML::Node model = robot.Optional("model"); model.IsDefined()) {
    std::vector<std::string> names;
    for (const RobotModel each : RobotModels()) names.emplace_back(RobotModelName(each));
    spec.model = *ParseRobotModel(robot.Choice(model, "model", names));
  }
  const std::string modelName(RobotModelName(spec.model));
  // What a model does not have is refused, not ignored: a wheel setting on a robot without
  // wheels, or a turn limit on one that does not turn, says the file means another robot.
  const auto refuse = [&](const MapReader& reader, const std::string& key) {
    if (const YAML::Node node = reader.Optional(key); node.IsDefined()) {
      reader.Fail(node, "a " + modelName + " robot has no '" + key + "'");
    }
  };
  if (spec.model != RobotModel::DifferentialDrive) {
    refuse(robot, "axle_length");
    refuse(robot, "wheel_radius");
  }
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
    if (spec.model != RobotModel::DifferentialDrive) refuse(limits, "wheel_speed_max");
    if (spec.model == RobotModel::Holonomic) {
      refuse(limits, "omega_max");
      refuse(limits, "alpha_max");
    }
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

}  // namespace

ObstacleSpec AgentObstacleSpec(AgentSpec agent) {
  const CircleSpec circle{agent.radius};
  // A replayed person is where the recording has them until they are handed over, if ever.
  if (agent.track) {
    Trajectory track(*agent.track);
    return {circle, engine::CircleShape{agent.radius}, std::move(track), std::move(agent)};
  }
  if (AgentReacts(agent)) {
    return {circle, engine::CircleShape{agent.radius},
            Trajectory(engine::Pose2{agent.start.x, agent.start.y, 0.0}), std::move(agent)};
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

Scenario WithRobotModel(Scenario scenario, RobotModel model) {
  RobotSpec& robot = scenario.robot;
  RobotLimits& l = robot.limits;
  if (model != RobotModel::DifferentialDrive) {
    l.wheelSpeedMax = INFINITY;
    robot.drive = DriveGeometry{};
  }
  if (model == RobotModel::Holonomic) l.omegaMax = l.alphaMax = INFINITY;
  robot.model = model;
  return scenario;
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
  const YAML::Node root = LoadYaml(text, path);
  if (!root.IsMap()) throw InputError(path, 1, 1, "a scenario must be a mapping of settings");

  Scenario scenario;
  scenario.path = path;
  scenario.sourceText = text;
  MapReader top(root, path, "the scenario",
                {"name", "dt", "duration", "robot", "robots", "goal", "obstacles", "agents", "map",
                 "episode", "planner", "respawn"});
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
  if (const YAML::Node respawn = top.Optional("respawn"); respawn.IsDefined()) {
    ReadRespawn(respawn, top, scenario);
  }
  if (const YAML::Node map = top.Optional("map"); map.IsDefined()) ReadMap(map, path, scenario);
  // A robot that starts inside something that never moves can only be stuck; two robots that
  // start overlapping are in contact from the first state.
  // The same of a goal no position within whose tolerance is clear of something that never
  // moves: the robot could never reach it.
  struct Placed {
    const RobotSpec* robot;
    const GoalSpec* goal;
    YAML::Node start, goalNode;
  };
  std::vector<Placed> robots;
  if (const YAML::Node list = top.Optional("robots"); list.IsDefined()) {
    robots.push_back({&scenario.robot, &scenario.goal, list[0]["start"], list[0]["goal"]});
    for (std::size_t i = 0; i < scenario.otherRobots.size(); ++i) {
      robots.push_back({&scenario.otherRobots[i].robot, &scenario.otherRobots[i].goal,
                        list[i + 1]["start"], list[i + 1]["goal"]});
    }
  } else {
    robots.push_back(
        {&scenario.robot, &scenario.goal, top.Required("robot")["start"], top.Required("goal")});
  }
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const RobotSpec& robot = *robots[r].robot;
    const Place place = PlaceOf(robots[r].start);
    const std::string who = robots.size() == 1 ? "the robot" : "robot " + std::to_string(r + 1);
    const engine::CircleShape disc{robot.radius};
    const GoalSpec& goal = *robots[r].goal;
    // The surface distance is 1-Lipschitz: a centre within tolerance of the goal is at most
    // distance + tolerance from the surface, and clear of it only at robot.radius or more.
    const auto unreachable = [&](const engine::Shape& shape, const engine::Pose2& pose) {
      const double distance =
          engine::CoreDistance(goal.position, shape, pose) - engine::CoreRadius(shape);
      return distance + goal.tolerance < robot.radius;
    };
    const auto refuseGoal = [&](const std::string& what) {
      const Place at = PlaceOf(robots[r].goalNode);
      throw InputError(path, at.line, at.column,
                       who + "'s goal (" + Show(goal.position.x) + ", " + Show(goal.position.y) +
                           ") is within " + what +
                           ": no position within its tolerance is clear of it, so the robot "
                           "could never reach it");
    };
    for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
      const ObstacleSpec& obstacle = scenario.obstacles[k];
      if (!obstacle.Stands()) continue;
      if (engine::ShapesOverlap(disc, robot.start.Position(), obstacle.shape,
                                obstacle.motion.Fixed())) {
        throw InputError(
            path, place.line, place.column,
            who + " starts inside obstacle " + std::to_string(k + 1) + ", which does not move");
      }
      if (unreachable(obstacle.shape, obstacle.motion.Fixed())) {
        refuseGoal("obstacle " + std::to_string(k + 1) + ", which does not move");
      }
    }
    if (scenario.map && engine::ShapesOverlap(disc, robot.start.Position(), MapShape(*scenario.map),
                                              scenario.map->loaded.origin)) {
      throw InputError(path, place.line, place.column, who + " starts inside the map's walls");
    }
    if (scenario.map && unreachable(MapShape(*scenario.map), scenario.map->loaded.origin)) {
      refuseGoal("the map's walls");
    }
    for (std::size_t q = 0; q < r; ++q) {
      const RobotSpec& other = *robots[q].robot;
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
