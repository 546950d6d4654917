// Navigation as a learning task (dbugsim.gym): episodes of a scenario's robot driven by actions
// from outside, seen as fixed-size float32 observations and scored by CrowdNav's reward, and a
// batch of them stepped on several threads. The Python module binds it; nothing here knows
// Python, so that the C++ tests and benchmarks see what a learner sees.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/workers.h"
#include "game/core/random.h"
#include "game/core/settings.h"
#include "game/generators/generator.h"
#include "game/planners/discs_in_sight.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace game {

/// CrowdNav's reward, per step (crowd_sim.py, step; the values of env.config's [reward]):
/// `success` on reaching the goal, `collision` on a contact, `timeout` when time is up, and
/// otherwise, with a person nearer than discomfortDistance (surface to surface, the closest over
/// the step), (d - discomfortDistance) * discomfortFactor * dt.
struct NavReward {
  double success = 1.0;             ///< success_reward
  double collision = -0.25;         ///< collision_penalty
  double timeout = 0.0;             ///< CrowdNav's Timeout gives 0
  double discomfortDistance = 0.2;  ///< discomfort_dist, m
  double discomfortFactor = 0.5;    ///< discomfort_penalty_factor
};

/// What an action is: two numbers in [-1, 1] scaled to the robot's top speed and turn rate, or
/// the index of one of CrowdNav's 81 (cadrl.py, build_action_space).
enum class NavActions { Continuous, Discrete };

/// How a task shows the world and takes actions.
struct NavTaskConfig {
  std::size_t neighbours = 5;  ///< K: the nearest people and discs observed (CrowdNav: 5 humans)
  bool lidar = false;          ///< the lidar's ranges at the end of the observation
  NavActions actions = NavActions::Continuous;
  NavReward reward;
  /// The top speed (m/s) and turn rate (rad/s) an action of 1 means where the robot has no limit
  /// of its own: CrowdNav's v_pref (env.config [robot]) and circle_crossing's robot_omega_max.
  double speed = 1.0;
  double omega = std::numbers::pi;
  /// Keep the robot's path for Frame() (rendering).
  bool keepPath = false;
  /// A planner (PlannerNames) whose action for the state now ExpertAction gives, to imitate; it
  /// also drives the scene's other robots that have no planner of their own (D-Bug0 without).
  std::optional<std::string> expert;
};

/// The layout of an observation (all in the robot's frame: x ahead, y to its left).
struct NavLayout {
  static constexpr std::size_t kGoal = 0;          ///< gx, gy: the goal, m
  static constexpr std::size_t kGoalDistance = 2;  ///< |g|, m
  static constexpr std::size_t kVelocity = 3;      ///< vx, vy: the robot's velocity, m/s
  static constexpr std::size_t kOmega = 5;         ///< its turn rate, rad/s (0: holonomic)
  static constexpr std::size_t kRadius = 6;        ///< its radius, m
  static constexpr std::size_t kTopSpeed = 7;      ///< what an action of 1 means, m/s
  static constexpr std::size_t kTimeLeft = 8;      ///< until the time limit, s
  static constexpr std::size_t kRobot = 9;         ///< the robot's part
  /// Per neighbour, nearest first: px, py (m), vx, vy (m/s), radius (m), present (1; 0 pads).
  static constexpr std::size_t kNeighbour = 6;

  std::size_t neighbours = 0;
  std::size_t beams = 0;  ///< lidar ranges after the neighbours, m (a miss reads the range)

  std::size_t Size() const { return kRobot + kNeighbour * neighbours + beams; }
  std::size_t FirstBeam() const { return kRobot + kNeighbour * neighbours; }
};

/// The bound on every observed position (m) and velocity (m/s): what is beyond is clipped to it,
/// so that an observation is always inside its space.
inline constexpr double kNavPositionBound = 2.0 * 32768.0;  // twice engine::kExactExtent
inline constexpr double kNavSpeedBound = 1000.0;

/// Where a task's episodes come from: a list of scenarios, or a family of scenes drawn anew at
/// every reset. Settings (--set assignments) and a robot model apply to every scene.
class SceneSource {
 public:
  /// Throws std::invalid_argument for an empty list.
  static SceneSource List(std::vector<Scenario> scenes);
  /// A family's scenes; `cases` > 0 for a family that is not seeded (CrowdNav's cases: scene
  /// index 0 to cases - 1), 0 for one that is (every reset draws a new scene). Throws
  /// GeneratorError if the parameters do not go together (a scene is drawn to check).
  static SceneSource Family(const GeneratorDescriptor& family, ParameterValues parameters,
                            int cases = 0);

  /// Applied to every scene: --set assignments of planner settings, a robot model
  /// (WithRobotModel), and whether a contact ends an episode. Throws engine::InputError if the
  /// settings do not go with a scene.
  void Set(std::vector<std::string> assignments, std::optional<RobotModel> model,
           bool endOnCollision);

  /// How many scenes there are to choose from (0: a seeded family's, without end).
  std::size_t Count() const;
  /// The scene of an episode drawn with key, or scene `index` (< Count()) if given.
  std::shared_ptr<const Scenario> Draw(std::uint64_t key, std::optional<std::size_t> index) const;
  /// A scene as every one will be (the first), to size observations and actions from.
  const Scenario& Example() const { return *m_example; }

 private:
  std::shared_ptr<const Scenario> Prepared(Scenario scene) const;

  std::vector<std::shared_ptr<const Scenario>> m_scenes;
  const GeneratorDescriptor* m_family = nullptr;
  ParameterValues m_parameters;
  int m_cases = 0;
  std::vector<std::string> m_assignments;
  std::optional<RobotModel> m_model;
  bool m_endOnCollision = false;
  std::shared_ptr<const Scenario> m_example;
};

/// How an episode ended (NavTask::Outcome): the run's outcomes, or the robot left the world.
enum class NavEnd { Running, Success, Collision, Timeout, NoPath, LeftWorld };
const char* NavEndName(NavEnd end);

/// What one step gave.
struct NavStep {
  double reward = 0.0;
  bool terminated = false;  ///< success, collision, no path or left the world
  bool truncated = false;   ///< the time limit
};

/// One environment: its own stream of episodes (each drawn by a key from its seeded engine) and
/// the episode under way.
class NavTask {
 public:
  NavTask(std::shared_ptr<const SceneSource> source, const NavTaskConfig& config);

  const NavLayout& Layout() const { return m_layout; }
  /// The bounds of each observed value (an observation is clipped to them).
  const std::vector<float>& Low() const { return m_low; }
  const std::vector<float>& High() const { return m_high; }
  RobotModel Model() const { return m_model; }
  /// What an action of 1 means: m/s, and rad/s for a robot that turns.
  double TopSpeed() const { return m_topSpeed; }
  double TopOmega() const { return m_topOmega; }
  /// The tick of the scenes (the first's), s.
  double Dt() const { return m_source->Example().dt; }
  /// How many discrete actions there are (NavActions::Discrete).
  std::size_t ActionCount() const { return m_actions.size(); }

  /// Starts the stream of episodes anew from seed.
  void Seed(std::uint64_t seed);
  /// Starts the next episode of the stream (scene `index` if given), writes its first
  /// observation.
  void Reset(std::span<float> observation, std::optional<std::size_t> index = std::nullopt);
  /// One tick with the action: two numbers (continuous) or one, an index (discrete); writes the
  /// observation after it. Throws std::invalid_argument for an action that is not finite, out of
  /// range or after the episode ended, std::logic_error before a Reset.
  NavStep Step(std::span<const float> action, std::span<float> observation);

  /// What the expert (config.expert) would do now, as an action: two numbers in [-1, 1], or the
  /// index of the discrete action nearest it (in (v, omega) over the top speed and the actions'
  /// largest turn rate; in (vx, vy) for a holonomic robot). Zero once the episode has ended.
  /// Throws std::logic_error without an expert.
  void ExpertAction(std::span<float> action);

  /// The episode's end so far (Running while it goes on).
  NavEnd End() const { return m_end; }
  double Return() const { return m_return; }
  std::uint64_t Steps() const { return m_steps; }
  /// The robot's metrics of the episode so far.
  const RunMetrics& Metrics();
  /// The episode's scene (after a Reset).
  const Scenario& Scene() const { return *m_scene; }
  Simulation& World() { return *m_simulation; }
  /// The scene now as a picture (RGBA), with the robot's path if config.keepPath.
  engine::Image Frame();

 private:
  void Observe(std::span<float> observation);
  double Discomfort();  // the least surface gap to a person over the last tick, m

  std::shared_ptr<const SceneSource> m_source;
  NavTaskConfig m_config;
  NavLayout m_layout;
  std::vector<float> m_low, m_high;
  RobotModel m_model;
  double m_topSpeed = 0.0, m_topOmega = 0.0;
  std::vector<Twist> m_actions;  // the discrete ones, as twists in the robot's frame
  Random m_stream{0};
  std::shared_ptr<const Scenario> m_scene;
  std::optional<Simulation> m_simulation;
  class Commanded;
  Commanded* m_brain = nullptr;
  std::unique_ptr<Brain> m_expert;
  NavEnd m_end = NavEnd::Running;
  double m_return = 0.0;
  std::uint64_t m_steps = 0;
  std::vector<engine::Vec2> m_path;
  std::vector<SeenDisc> m_discs;
  struct Seen {
    double gap;
    std::size_t disc;
  };
  std::vector<Seen> m_seen;
};

/// N tasks stepped together on threads, in Gymnasium's vector conventions: the caller's buffers
/// in and out, a task that ended reset by the next step (autoreset, next-step mode) with reward
/// 0 and neither flag. Each thread steps the same contiguous block of tasks every time, so that a
/// task's simulation stays in one core's cache.
class NavBatch {
 public:
  NavBatch(std::shared_ptr<const SceneSource> source, const NavTaskConfig& config,
           std::size_t count, std::size_t threads);

  std::size_t Count() const { return m_tasks.size(); }
  NavTask& Task(std::size_t i) { return *m_tasks[i]; }
  const NavLayout& Layout() const { return m_tasks.front()->Layout(); }

  /// Seeds task i with seeds[i] (all if empty: left as they are).
  void Seed(std::span<const std::uint64_t> seeds);
  /// Resets the tasks where mask is true (all if empty), each to scene `scene` if given;
  /// observations: Count() x Layout().Size().
  void Reset(std::span<float> observations, std::span<const bool> mask = {},
             std::optional<std::size_t> scene = std::nullopt);
  /// One step of every task: actions are Count() x 2 (continuous) or Count() (discrete). A task
  /// that ended at the last step is reset instead (its action unread). `ended` says which tasks'
  /// episodes ended at this step (terminated or truncated). Exceptions of a task are rethrown
  /// after every task has stepped.
  void Step(std::span<const float> actions, std::span<float> observations,
            std::span<double> rewards, std::span<bool> terminated, std::span<bool> truncated);
  /// Every task's ExpertAction, into actions (as Step takes them).
  void ExpertActions(std::span<float> actions);

 private:
  std::vector<std::unique_ptr<NavTask>> m_tasks;
  std::vector<std::uint8_t> m_ended;  // bytes, not std::vector<bool>: threads write them
  engine::ThreadTeam m_team;
};

}  // namespace game
