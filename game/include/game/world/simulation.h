// One run of a scenario: the entity registry, the physics world and the tick loop's systems.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/entity.h"
#include "engine/physics_world.h"
#include "engine/registry.h"
#include "engine/tick_loop.h"
#include "game/core/random.h"
#include "game/robot/brain.h"
#include "game/scenario/scenario.h"
#include "game/world/metrics.h"
#include "game/world/navigation.h"

namespace game {

struct NavigationSlot;  // a robot's Navigator, in simulation.cpp

/// A robot to put in the world.
struct RobotSetup {
  RobotSpec robot;
  GoalSpec goal;
  std::unique_ptr<Brain> brain;
  std::uint64_t seed = 0;  ///< the run's seed: its lidar noise comes from an engine seeded by it
};

/// A robot's state as the systems see it (a component).
struct RobotState {
  RobotSpec spec;
  GoalSpec goal;
  engine::Pose2 pose;
  Perception nearest;  ///< what it sensed at the start of the last tick
  engine::DistanceMode sensing = engine::DistanceMode::Centre;  ///< how, as its brain asks
  BrainDecision decision;  ///< what its brain decided in the last tick
  Twist applied;           ///< what the robot did of it within its limits (ApplyLimits)
  WheelSpeeds wheels;      ///< wheel speeds of the applied twist
  bool finished = false;   ///< reached the goal (or ended by a contact); no longer driven
  engine::BodyId body;
  engine::Pose2 previous;  ///< the pose at the start of the last tick
  /// The time whose scripted pose `pose` is (motion.PoseAt(poseTime)), so that asking for it
  /// again reads it instead of evaluating the script; NaN if none.
  double poseTime = NAN;
  /// Per obstacle (scenario order, the map last), then per robot (itself never): touching at the
  /// current state, and in contact at some moment of the last tick interval (the swept check).
  std::vector<std::uint8_t> touching, sweptTouching;
  /// With a global planner (planner.navigation): the sub-goal its brain is given instead of the
  /// goal, as of the current state.
  std::optional<engine::Vec2> subGoal;
  std::vector<double> scan;          ///< the lidar's last ranges (robot.lidar), m
  std::optional<Random> lidarNoise;  ///< seeded from the run's seed
};

/// A scripted obstacle (a component); index is its place in the scenario, from 0.
struct ObstacleState {
  ObstacleState(std::size_t i, Trajectory trajectory) : index(i), motion(std::move(trajectory)) {}
  std::size_t index = 0;
  Trajectory motion;
  engine::Pose2 pose;
  engine::Pose2 previous;  ///< the pose at the start of the last tick
  /// The time whose scripted pose `pose` is (motion.PoseAt(poseTime)), so that asking for it
  /// again reads it instead of evaluating the script; NaN if none.
  double poseTime = NAN;
  engine::BodyId body;
  /// In the world now, and at the start of the last tick: a recorded person is only between
  /// their first and last samples (Trajectory::PresentAt), a handed-over one until they reach
  /// their last after it. One out of it is not sensed, touched, avoided or measured.
  bool present = true;
  bool presentBefore = true;
  bool map = false;  ///< the scenario's map (after its obstacles, index obstacles.size())
  /// Never moves (ObstacleSpec::Stands, or the map): a static body, in the global planner's grid.
  bool stands = false;
  /// An agent: what it is; if it reacts, its behaviour (nullptr otherwise), the goal it walks
  /// to now (an index into its goals, then its start when it loops) and the velocity it decided
  /// for the coming tick.
  std::optional<AgentSpec> agent;
  const AgentBehaviourDescriptor* reacting = nullptr;
  /// Its parameters as its reacting behaviour reads them (AgentBehaviourDescriptor::read).
  std::shared_ptr<const void> parameters;
  /// A replayed person that may be handed over (AgentHandover) and has not been: their
  /// behaviour's rule for when, and the behaviour they go to.
  const AgentHandover* handover = nullptr;
  const AgentBehaviourDescriptor* handoverTo = nullptr;
  std::size_t goal = 0;
  engine::Vec2 velocity;  ///< over the last tick
  engine::Vec2 planned;
  /// Times it was replaced by a new agent (`respawn:`); its start and goals are then the new
  /// one's.
  std::uint32_t respawns = 0;
};

/// A robot was driven beyond engine::kExactExtent, where the physics world's answers stop being
/// exact: Tick throws this (naming the robot, the time and the pose) instead of simulating it.
class LeftWorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs a scenario tick by tick. Systems, in order (method §1, §2): sensing -> brains -> agents ->
/// kinematics -> trajectories -> physics -> contacts -> swept -> metrics.
/// A tick takes the world from the state at t to the state at t + dt: robots and agents sense
/// and decide on the state at t, then robots, agents and obstacles move to t + dt together and
/// contacts, metrics and goal checks are made on that new state; the swept check looks at every
/// moment between.
class Simulation {
 public:
  /// Builds the world at t = 0 with the scenario's obstacles and the given robots.
  Simulation(const Scenario& scenario, std::vector<RobotSetup> robots);

  /// Advances one tick. Does nothing once Done(). Throws LeftWorldError if a robot leaves the
  /// world; the simulation is then not to be ticked again.
  void Tick();

  /// True when every robot has reached its goal or the scenario's time limit is reached.
  bool Done() const;

  /// Ticks until Done().
  void Run();

  /// Time of the current state, s.
  double Time() const { return m_loop.Time(); }

  /// Ticks run so far.
  std::uint64_t TickCount() const { return m_loop.TickCount(); }

  /// The robots, in the order they were given.
  const std::vector<engine::Entity>& Robots() const { return m_robots; }

  /// A robot's state.
  const RobotState& Robot(engine::Entity robot);

  /// A robot's metrics so far.
  const RunMetrics& Metrics(engine::Entity robot);

  /// Obstacle positions of the current state, in scenario order (not the map).
  std::vector<engine::Vec2> ObstaclePositions();
  /// Obstacle poses of the current state, in scenario order (not the map).
  std::vector<engine::Pose2> ObstaclePoses();
  /// Whether each obstacle is in the world now (ObstacleState::present), in scenario order (not
  /// the map).
  std::vector<bool> ObstaclesPresent();
  /// Obstacle k's velocity as an observer measures it over the last tick (its physics body's,
  /// float precision).
  engine::Vec2 ObstacleVelocity(std::size_t k);
  /// Obstacle k's state (scenario order; k = obstacles.size() is the map).
  const ObstacleState& Obstacle(std::size_t k);

  /// True if the scenario has a map.
  bool HasMap() const { return m_hasMap; }

  /// The robot's brain.
  Brain& BrainOf(engine::Entity robot);

  /// The robot's global path and its plans (planner.navigation), or nullptr without one.
  const Navigator* NavigatorOf(engine::Entity robot) const;

  /// Indices (scenario order) of the obstacles the robot touches in the current state; the map,
  /// if any, is index obstacles.size().
  std::vector<std::size_t> ObstaclesTouching(engine::Entity robot);

  /// What the robot's brain will be given on the next tick: its state now and what it senses.
  BrainInput NextBrainInput(engine::Entity robot);
  /// NextBrainInput without measuring the nearest obstacle anew (`nearest` is the last tick's):
  /// for a reader of the view and the scan alone.
  BrainInput InputNow(engine::Entity robot);

 private:
  Perception Perceive(const RobotState& robot) const;
  BrainInput InputFor(engine::Entity entity, const RobotState& robot) const;
  std::size_t RobotIndex(engine::Entity robot) const;
  // Per obstacle (scenario order, the map last), then per robot: touching at the current state.
  std::vector<std::uint8_t> TouchingNow(engine::Entity robot);
  void Sense(const engine::TickInfo& tick);
  void Decide(const engine::TickInfo& tick);
  void DecideAgents(const engine::TickInfo& tick);
  void Drive(const engine::TickInfo& tick);
  void MoveObstacles(const engine::TickInfo& tick);
  void StepPhysics(const engine::TickInfo& tick);
  void CountContacts(const engine::TickInfo& tick);
  void CheckSwept(const engine::TickInfo& tick);
  void Measure(std::uint64_t state, double stateTime);
  void PlaceObstacles(double t);
  void MoveAgents(double dt, double t);  // to the state at t
  void HandOver();
  std::vector<AgentNeighbour> RobotNeighbours();
  void SetPresent(ObstacleState& obstacle, bool present);
  void RespawnAgents();
  void Scan(RobotState& robot);
  void Navigate(engine::Entity entity, RobotState& robot, NavigationSlot& slot);
  std::vector<PlacedShape> Standing(engine::Entity robot);

  // What a robot's brain may know of the obstacles and the other robots (after the obstacles,
  // in order, itself left out), over this simulation's own state.
  class Obstacles final : public ObstacleView {
   public:
    Obstacles(Simulation& simulation, engine::Entity self)
        : m_simulation(simulation), m_self(self) {}
    std::size_t Count() const override;
    const engine::Shape& ShapeOf(std::size_t i) const override;
    engine::Pose2 ScriptedPose(std::size_t i, double t) const override;
    double ScriptedTravel(std::size_t i, double from, double to) const override;
    bool Present(std::size_t i) const override;
    engine::Pose2 ObservedPose(std::size_t i) const override;
    engine::Vec2 ObservedVelocity(std::size_t i) const override;
    double ObservedTurnRate(std::size_t i) const override;

   private:
    const ObstacleState* State(std::size_t i) const;  // nullptr for a robot
    const RobotState& Robot(std::size_t i) const;
    Simulation& m_simulation;
    engine::Entity m_self;
  };

  engine::Registry m_registry;
  engine::PhysicsWorld m_world;
  engine::TickLoop m_loop;
  std::uint64_t m_tickLimit;
  bool m_endOnCollision = false;
  bool m_hasMap = false;
  NavigationConfig m_navigation;
  std::uint64_t m_replanTicks = 0;  // ticks between checks that a path is clear; 0: never
  bool m_agentsReact = false;       // some agent decides its own velocity: DecideAgents has work
  std::size_t m_handovers = 0;      // agents that may yet be handed over: HandOver has work
  // `respawn:`: its spec, its rule and the stream it draws from, or none.
  std::optional<RespawnSpec> m_respawn;
  const RespawnRuleDescriptor* m_respawnRule = nullptr;
  std::optional<NumpyLegacyRandom> m_respawnStream;
  std::vector<engine::Entity> m_robots;
  std::vector<engine::Entity> m_obstacles;  // scenario order, then the map
  // DecideAgents' lists of a tick.
  struct Crowd {
    std::vector<AgentNeighbour> agents, neighbours;
    std::vector<AgentObstacle> obstacles;
    std::vector<ObstacleState*> deciding;
  } m_crowd;
  std::vector<std::unique_ptr<Obstacles>> m_views;  // per robot, in order
};

/// The result of one headless run of the scenario's robot (and its other robots).
struct RunResult {
  RunMetrics metrics;
  std::vector<RunMetrics> others;  ///< the scenario's other robots', in order
  double execTime = 0.0;           ///< wall clock of planning plus simulation, s
  /// Why the global planner found no path for the first robot (Outcome::NoPath), or empty.
  std::string noPath;
  /// The wall clock of each of the first robot's global plans, s (planner.navigation).
  std::vector<double> planningTimes;
  /// The first robot's global paths, each with the tick it was planned on.
  std::vector<PlannedPath> plans;
};

/// Called with the simulation and its robot on the initial state and after every tick.
using StateObserver = std::function<void(Simulation&, engine::Entity robot)>;

/// The scenario's robots as a run given planner and seed sets them up: the first with that
/// planner and seed, robot k with PlannerOfRobot and SeedOfRobot. Refuses (CheckPlannerDrives)
/// a planner that does not drive its robot's model, from robot `checkFrom` (1: the caller drives
/// robot 1 itself).
std::vector<RobotSetup> RobotsOf(const Scenario& scenario, const std::string& planner,
                                 std::uint64_t seed, std::size_t checkFrom = 0);

/// Runs robots (the first is the one observed and measured in RunResult::metrics) until Done().
RunResult RunRobots(const Scenario& scenario, std::vector<RobotSetup> robots,
                    const StateObserver& observe = {});

/// Refuses planner settings that cannot be run on the scenario, once every override is applied:
/// an oracle for what no script foretells (OracleProblem), a planning grid above its cap
/// (NavigationProblem). engine::InputError naming the scenario's file and the setting. The one
/// list of such checks, made wherever settings change after loading (the CLI's --set, a
/// benchmark's, Python's, dbugsim.gym's scenes), so that nothing starts that would fail.
void CheckSettings(const Scenario& scenario);

/// Runs the scenario's robot with the named planner (game/planners/planner.h) and seed until
/// Done(), and its other robots each with its own planner or that one, and seed SeedOfRobot.
/// observe is given the first robot.
RunResult RunScenario(const Scenario& scenario, const std::string& planner, std::uint64_t seed,
                      const StateObserver& observe = {});

}  // namespace game
