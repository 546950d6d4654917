// Scenario files (scenarios/*.yaml): what the world holds and how the planner is set up.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"
#include "game/agents/agents.h"
#include "game/agents/respawn.h"
#include "game/core/settings.h"
#include "game/robot/kinematics.h"
#include "game/scenario/map_file.h"
#include "game/scenario/shapes.h"
#include "game/world/trajectory.h"

namespace game {

/// A planar lidar on the robot's centre (`robot.lidar`): beams evenly over fov about the
/// heading, each ray cast against every shape and the map; hits get N(0, noise_std) added from
/// the run's seeded engine (clamped to [0, range]); a beam with no hit reads infinity.
struct LidarSpec {
  int beams = 0;
  double fov = 2.0 * std::numbers::pi;  ///< rad, at most 2 pi
  double range = 10.0;                  ///< m
  double noiseStd = 0.0;                ///< m
  std::optional<double> rate;           ///< scans per second; default every tick

  /// Beam i's angle from the heading, as a ROS LaserScan lays them out: from -fov / 2 to
  /// +fov / 2 both included; over a full circle from -pi in steps of 2 pi / beams (so none
  /// repeats); a single beam straight ahead.
  double Angle(int i) const {
    if (beams == 1) return 0.0;
    if (fov >= 2.0 * std::numbers::pi)
      return -std::numbers::pi + 2.0 * std::numbers::pi * i / beams;
    return -fov / 2 + fov * i / (beams - 1);
  }
  /// Ticks from one scan to the next.
  std::uint64_t PeriodTicks(double dt) const {
    return rate ? std::max<std::uint64_t>(
                      1, static_cast<std::uint64_t>(std::llround(1.0 / (*rate * dt))))
                : 1;
  }
};

/// Where a brain's nearest-obstacle perception comes from (robot.sensing).
enum class Sensing {
  GroundTruth,  ///< the physics world's exact nearest query (the paper's)
  Lidar,        ///< the nearest beam of the robot's lidar
};

/// The robot: where it starts, its drive and its size.
struct RobotSpec {
  engine::Pose2 start;
  RobotModel model = RobotModel::DifferentialDrive;  ///< the paper's robot by default
  DriveGeometry drive;    ///< a differential drive robot's; the others keep the default's radius
  double radius = 0.075;  ///< footprint radius for contacts; default axleLength / 2
  double sensorRange = INFINITY;  ///< obstacles farther than this are not sensed
  RobotLimits limits;             ///< none by default: the paper's robot (method §1)
  std::optional<LidarSpec> lidar;
  Sensing sensing = Sensing::GroundTruth;
};

/// The goal and when it counts as reached (method §2: default tolerance 0.01 m).
struct GoalSpec {
  engine::Vec2 position;
  double tolerance = 0.01;
};

/// One obstacle: its shape in its own frame, and where that frame is over time (scripted, or
/// standing still). An agent (`agents:`) is an obstacle too, a circle of its radius: one that
/// reacts stands at its start in `motion` and walks by its behaviour in a run; one that does
/// not follows its goals as a waypoint path.
struct ObstacleSpec {
  ShapeSpec description;
  engine::Shape shape;  ///< MakeShape(description)
  Trajectory motion;
  std::optional<AgentSpec> agent;

  /// True for an agent that decides its own velocity: no script says where it will be.
  bool Reacts() const { return agent && AgentReacts(*agent); }
  /// True for what never moves: no script moves it and it is no agent (one that stands still
  /// may still be handed a behaviour). It is a static body, in the global planner's grid, and
  /// the scenario refuses a start or a goal inside it.
  bool Stands() const { return !motion.Moves() && !agent; }
};

/// The obstacle an agent is (agent.start, its goals, radius and behaviour): a circle, with the
/// motion ObstacleSpec describes.
ObstacleSpec AgentObstacleSpec(AgentSpec agent);

/// A map of the static world (`map:`), loaded with the scenario.
struct MapSpec {
  std::string file;  ///< the map's YAML, as resolved on load (what a saved scenario names)
  UnknownCells unknown = UnknownCells::Occupied;
  LoadedMap loaded;
};

/// The map as a shape, posed at map.loaded.origin.
inline engine::Shape MapShape(const MapSpec& map) { return engine::GridShape{map.loaded.grid}; }

/// What ends a robot's run besides reaching its goal.
struct EpisodeSpec {
  enum class OnCollision {
    Continue,  ///< count it and drive on (the paper's runs)
    End,       ///< the run ends with the first contact, at a tick or between two
  };
  std::optional<double> timeLimit;  ///< s, at most the duration; default the duration
  OnCollision onCollision = OnCollision::Continue;
};

/// A robot of `robots:` after the first: its start and build, its goal, and the planner that
/// drives it if not the one the run is given (which always drives the first).
struct OtherRobot {
  RobotSpec robot;
  GoalSpec goal;
  std::optional<std::string> planner;
};

/// The paper's tick, s (method §1).
inline constexpr double kPaperDt = 0.03;

/// A loaded, validated scenario.
struct Scenario {
  std::string path;        ///< the file it came from, as given
  std::string sourceText;  ///< the file's text, verbatim
  std::string name;
  double dt = kPaperDt;
  double duration = 15.0;
  /// The robot and its goal: `robot:` and `goal:`, or the first of `robots:`.
  RobotSpec robot;
  GoalSpec goal;
  std::vector<OtherRobot> otherRobots;  ///< the rest of `robots:`, in order
  /// The `obstacles:` in order, then the `agents:` in order (every agent after every obstacle).
  std::vector<ObstacleSpec> obstacles;
  std::optional<MapSpec> map;
  EpisodeSpec episode;
  /// `respawn:`: agents that react and do not loop are replaced at their last goal.
  std::optional<RespawnSpec> respawn;
  /// The `planner:` section: every registered planner's settings (game/core/settings.h).
  PlannerSettings planner;
  /// One line each (`file:line:col: warning: ...`): things that load but look like mistakes.
  std::vector<std::string> warnings;

  /// How many of the obstacles are `obstacles:` (the rest are agents).
  std::size_t ObstacleCount() const;
  /// "obstacle 3" or "agent 2": obstacles[k] as the file numbers it.
  std::string ObstacleName(std::size_t k) const;

  /// Number of ticks the scripts are defined over: duration / dt, rounded to the nearest tick.
  std::uint64_t DurationTicks() const;
  /// Number of ticks in a full run: the episode's time limit (default the duration) / dt.
  std::uint64_t TickLimit() const;
};

/// The problem with predicting this scenario's obstacles by the given planner settings: a
/// `prediction: oracle` with an agent that reacts or another robot, which no script foretells.
/// Names the setting and the agent or robot; nullopt if there is none.
struct OracleConflict {
  std::string key;      ///< the setting that says oracle, e.g. planner.dbug0.prediction
  std::string message;  ///< what is wrong, naming the setting and what decides as it goes
};
std::optional<OracleConflict> OracleProblem(const Scenario& scenario,
                                            const PlannerSettings& planner);

/// The planner that drives robot k (0: the scenario's robot, k: its other robot k - 1) of a run
/// given planner: that robot's own, or the one given.
const std::string& PlannerOfRobot(const Scenario& scenario, std::size_t k,
                                  const std::string& planner);

/// The seed of robot k of a run given seed: seed + k, so that robots of one planner draw
/// different numbers.
inline std::uint64_t SeedOfRobot(std::uint64_t seed, std::size_t k) { return seed + k; }

/// The scenario with its robot (robot 1) of another model, as a benchmark's NAME:MODEL planner
/// runs it: the same start, radius, sensing, speed and acceleration limits; the limits the model
/// has not are dropped (a holonomic robot's omega_max, alpha_max and wheel_speed_max, a
/// unicycle's wheel_speed_max), and the wheels of a robot that has none.
Scenario WithRobotModel(Scenario scenario, RobotModel model);

/// True if something of the scenario moves by no script: an agent that reacts
/// (ObstacleSpec::Reacts), or another robot, which its planner drives.
bool HasUnscriptedMotion(const Scenario& scenario);

/// Where something moves by no script, every planner's `prediction: oracle` becomes
/// constant_velocity, what such a scene defaults to; otherwise nothing changes.
void ObservedPredictionWhereUnscripted(Scenario& scenario);

/// How a scenario is loaded.
struct LoadOptions {
  /// Load even when evaluating the motion expressions costs more than the work budget.
  bool unlimitedWork = false;
};

/// Reads and validates a scenario file. Throws engine::InputError (`file:line:col: problem`).
Scenario LoadScenario(const std::string& path, const LoadOptions& options = {});

/// Validates scenario text; path is only used in messages and kept in the result.
Scenario ParseScenario(const std::string& text, const std::string& path,
                       const LoadOptions& options = {});

}  // namespace game
