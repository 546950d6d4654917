// One run of a scenario: entities, systems and the physics world.
#include "game/world/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/decimal.h"
#include "game/planners/planner.h"

namespace game {

namespace {

// Contact categories: robots touch obstacles and each other, obstacles only robots. A robot
// is an obstacle to the others: sensing, rays and clearances (which exclude the robot itself)
// see it.
constexpr std::uint16_t kRobotCategory = 0x0001;
constexpr std::uint16_t kObstacleCategory = 0x0002;

struct BrainSlot {
  std::unique_ptr<Brain> brain;
};

// Contacts a robot began on the way into the current state.
struct ContactTally {
  std::uint64_t begun = 0;
};

}  // namespace

struct NavigationSlot {
  Navigator navigator;
  std::uint64_t retryAt = 0;  // a plan found no path: none is tried before this tick
};

Simulation::Simulation(const Scenario& scenario, std::vector<RobotSetup> robots)
    : m_loop(scenario.dt),
      m_tickLimit(scenario.TickLimit()),
      m_endOnCollision(scenario.episode.onCollision == EpisodeSpec::OnCollision::End) {
  // Bodies are created in scenario order: Box2D is deterministic only for the same input.
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const auto& spec = scenario.obstacles[i];
    const engine::Entity entity = m_registry.Create();
    engine::BodyDef def = engine::DefaultBodyDef();
    def.kind = engine::BodyKind::Scripted;
    def.shape = spec.shape;
    // A copy of the motion: its expressions read their own t, so runs on other threads may
    // share the scenario.
    ObstacleState& state = m_registry.Emplace<ObstacleState>(entity, i, spec.motion);
    state.pose = state.motion.PoseAt(0.0);
    state.previous = state.pose;
    state.agent = spec.agent;
    state.stands = spec.Stands();
    if (spec.Reacts()) {
      // One handed over later follows its script until then.
      state.handoverTo = HandoverBehaviour(*spec.agent);
      if (state.handoverTo != nullptr) {
        state.handover = &*FindAgentBehaviour(spec.agent->behaviour)->handover;
        ++m_handovers;
      } else {
        state.reacting = FindAgentBehaviour(spec.agent->behaviour);
        if (state.reacting->read) state.parameters = state.reacting->read(state.agent->parameters);
      }
      m_agentsReact = true;
    }
    state.poseTime = state.reacting ? NAN : 0.0;
    def.pose = state.pose;
    // What never moves is a static body: Box2D never revisits it.
    if (state.stands) def.kind = engine::BodyKind::Static;
    def.category = kObstacleCategory;
    def.mask = kRobotCategory;
    def.owner = entity;
    state.body = m_world.CreateBody(def);
    SetPresent(state, state.motion.PresentAt(0.0));
    state.presentBefore = state.present;
    m_obstacles.push_back(entity);
  }
  if (scenario.respawn) {
    m_respawn = scenario.respawn;
    m_respawnRule = FindRespawnRule(m_respawn->rule);
    ENGINE_ASSERT(m_respawnRule != nullptr);  // the scenario loader checked it
    m_respawnStream.emplace(m_respawn->seed);
    m_respawnStream->Skip(m_respawn->skip);
  }
  if (scenario.map) {
    // The map is one static body, everything the robot can hit after the obstacles.
    const engine::Entity entity = m_registry.Create();
    ObstacleState& state = m_registry.Emplace<ObstacleState>(
        entity, scenario.obstacles.size(), Trajectory(scenario.map->loaded.origin));
    state.pose = state.previous = scenario.map->loaded.origin;
    state.map = true;
    state.stands = true;
    m_hasMap = true;
    engine::BodyDef def = engine::DefaultBodyDef();
    def.kind = engine::BodyKind::Static;
    def.shape = MapShape(*scenario.map);
    def.pose = state.pose;
    def.category = kObstacleCategory;
    def.mask = kRobotCategory;
    def.owner = entity;
    state.body = m_world.CreateBody(def);
    m_obstacles.push_back(entity);
  }
  for (auto& setup : robots) {
    const engine::Entity entity = m_registry.Create();
    engine::BodyDef def = engine::DefaultBodyDef();
    def.kind = engine::BodyKind::Sensor;
    def.shape = engine::CircleShape{setup.robot.radius};
    def.pose = setup.robot.start;
    def.category = kRobotCategory | kObstacleCategory;
    def.mask = kObstacleCategory | kRobotCategory;
    def.owner = entity;
    RobotState state;
    state.spec = setup.robot;
    state.goal = setup.goal;
    state.pose = setup.robot.start;
    state.previous = state.pose;
    state.touching.assign(m_obstacles.size() + robots.size(), 0);
    state.sweptTouching.assign(m_obstacles.size() + robots.size(), 0);
    state.sensing = setup.brain->Sensing();
    if (setup.robot.lidar) {
      // Its own stream, apart from any the planner draws from the same seed.
      state.lidarNoise.emplace(setup.seed ^ 0x9E3779B97F4A7C15ULL);
      state.scan.assign(static_cast<std::size_t>(setup.robot.lidar->beams), INFINITY);
    }
    state.body = m_world.CreateBody(def);
    m_registry.Emplace<RobotState>(entity, std::move(state));
    m_registry.Emplace<BrainSlot>(entity, std::move(setup.brain));
    m_registry.Emplace<MetricsAccumulator>(entity);
    m_registry.Emplace<ContactTally>(entity);
    m_robots.push_back(entity);
  }
  for (const engine::Entity robot : m_robots) {
    m_views.push_back(std::make_unique<Obstacles>(*this, robot));
  }
  PlaceObstacles(0.0);
  m_navigation = NavigationConfigFrom(scenario.planner);
  if (m_navigation.On()) {
    m_replanTicks =
        static_cast<std::uint64_t>(std::llround(m_navigation.replanPeriod / scenario.dt));
    if (m_navigation.replanPeriod > 0.0) m_replanTicks = std::max<std::uint64_t>(m_replanTicks, 1);
    for (const engine::Entity entity : m_robots) {
      RobotState& robot = m_registry.Get<RobotState>(entity);
      Navigator navigator(scenario, m_navigation, robot.spec.radius, robot.pose.Position(),
                          robot.goal.position);
      // The first plan sees only what never moves: a crowd that has not begun to walk does not
      // stand in the way. With no path the robot is not driven at all (Outcome::NoPath).
      if (navigator.Plan(robot.pose.Position())) {
        robot.subGoal = navigator.SubGoal(robot.pose.Position()).value_or(navigator.Progress());
      } else {
        robot.finished = true;
        m_registry.Get<MetricsAccumulator>(entity).MarkNoPath();
      }
      m_registry.Emplace<NavigationSlot>(entity, std::move(navigator));
    }
  }

  m_loop.AddSystem("sensing", [this](const engine::TickInfo& tick) { Sense(tick); });
  m_loop.AddSystem("brains", [this](const engine::TickInfo& tick) { Decide(tick); });
  m_loop.AddSystem("agents", [this](const engine::TickInfo& tick) { DecideAgents(tick); });
  m_loop.AddSystem("kinematics", [this](const engine::TickInfo& tick) { Drive(tick); });
  m_loop.AddSystem("trajectories", [this](const engine::TickInfo& tick) { MoveObstacles(tick); });
  m_loop.AddSystem("physics", [this](const engine::TickInfo& tick) { StepPhysics(tick); });
  m_loop.AddSystem("contacts", [this](const engine::TickInfo& tick) { CountContacts(tick); });
  m_loop.AddSystem("swept", [this](const engine::TickInfo& tick) { CheckSwept(tick); });
  m_loop.AddSystem("metrics",
                   [this](const engine::TickInfo& tick) { Measure(tick.tick + 1, tick.nextTime); });

  // The initial state is a state like any other: find its contacts and measure it.
  m_world.Step(0.0);
  CountContacts({});
  for (const engine::Entity entity : m_robots) {
    m_registry.Get<RobotState>(entity).touching = TouchingNow(entity);
  }
  Measure(0, 0.0);
}

void Simulation::SetPresent(ObstacleState& obstacle, bool present) {
  if (obstacle.present == present) return;
  obstacle.present = present;
  m_world.SetEnabled(obstacle.body, present);
}

void Simulation::PlaceObstacles(double t) {
  const double dt = m_loop.Dt();
  m_registry.Each<ObstacleState>([&](engine::Entity, ObstacleState& obstacle) {
    obstacle.previous = obstacle.pose;
    obstacle.presentBefore = obstacle.present;
    // Agents that react are not where a script says (MoveAgents moves them).
    if (!obstacle.motion.Moves() || obstacle.reacting) return;
    SetPresent(obstacle, obstacle.motion.PresentAt(t));
    const double earlier = t - dt;
    // Most ticks' t - dt is bit for bit the last tick's t: its pose is known.
    const bool known = earlier == obstacle.poseTime;
    obstacle.pose = obstacle.motion.PoseAt(t);
    obstacle.poseTime = t;
    // The velocity an observer would measure over the last tick (a backward difference). At
    // t = 0 a script need not be defined before 0 (loading checks it from 0 on): then the
    // forward difference, and no velocity if that is not defined either.
    const engine::Pose2 before = known ? obstacle.previous : obstacle.motion.PoseAt(earlier);
    engine::Vec2 velocity = (1.0 / dt) * (obstacle.pose.Position() - before.Position());
    double turnRate = (obstacle.pose.theta - before.theta) / dt;
    // One that was not there a tick ago (a recorded person appearing) is seen moving on.
    if (!engine::Representable(velocity) || !engine::Representable({turnRate, 0.0}) ||
        !obstacle.motion.PresentAt(earlier)) {
      const engine::Pose2 after = obstacle.motion.PoseAt(t + dt);
      velocity = (1.0 / dt) * (after.Position() - obstacle.pose.Position());
      turnRate = (after.theta - obstacle.pose.theta) / dt;
      if (!engine::Representable(velocity) || !engine::Representable({turnRate, 0.0})) {
        velocity = {};
        turnRate = 0.0;
      }
    }
    m_world.SetPose(obstacle.body, obstacle.pose, velocity, turnRate);
  });
}

// method §2's sensing through the lidar: every beam a Box2D ray cast, measured exactly against
// the shape it meets (engine::RayDistance), with the run's seeded noise on each hit.
void Simulation::Scan(RobotState& robot) {
  if (!robot.spec.lidar) return;
  const LidarSpec& lidar = *robot.spec.lidar;
  engine::RayQuery ray;
  ray.origin = robot.pose.Position();
  ray.range = lidar.range;
  ray.mask = kObstacleCategory;
  ray.exclude = robot.body;
  for (int i = 0; i < lidar.beams; ++i) {
    const double angle = robot.pose.theta + lidar.Angle(i);
    ray.direction = {std::cos(angle), std::sin(angle)};
    const auto hit = m_world.CastRay(ray);
    double range = hit ? hit->distance : INFINITY;
    if (hit && lidar.noiseStd > 0.0) {
      range = std::clamp(range + lidar.noiseStd * robot.lidarNoise->Gaussian(), 0.0, lidar.range);
    }
    robot.scan[static_cast<std::size_t>(i)] = range;
  }
}

Perception Simulation::Perceive(const RobotState& robot) const {
  if (robot.spec.sensing == Sensing::Lidar) {
    // The nearest beam: its range is the distance to the surface it meets from the robot's
    // centre (Centre sensing), less the robot's radius for Surface sensing.
    Perception nearest;
    const LidarSpec& lidar = *robot.spec.lidar;
    for (int i = 0; i < lidar.beams; ++i) {
      const double range = robot.scan[static_cast<std::size_t>(i)];
      const double distance =
          robot.sensing == engine::DistanceMode::Surface ? range - robot.spec.radius : range;
      if (distance < nearest.distance) {
        nearest.distance = distance;
        nearest.bearing = engine::WrapAngle(robot.pose.theta + lidar.Angle(i));
      }
    }
    return nearest;
  }
  engine::NearestQuery query;
  query.point = robot.pose.Position();
  query.pointRadius = robot.spec.radius;
  query.range = robot.spec.sensorRange;
  query.mask = kObstacleCategory;
  query.mode = robot.sensing;
  query.exclude = robot.body;
  const auto hit = m_world.QueryNearest(query);
  return hit ? Perception{hit->distance, hit->bearing} : Perception{};
}

BrainInput Simulation::InputFor(engine::Entity entity, const RobotState& robot) const {
  BrainInput input;
  input.tick = m_loop.TickCount();
  input.time = m_loop.Time();
  input.dt = m_loop.Dt();
  input.pose = robot.pose;
  input.model = robot.spec.model;
  input.velocity = robot.applied;
  input.goal = robot.subGoal.value_or(robot.goal.position);
  input.goalTolerance = robot.goal.tolerance;
  input.nearest = robot.nearest;
  input.robotRadius = robot.spec.radius;
  input.sensorRange = robot.spec.sensorRange;
  input.drive = robot.spec.drive;
  input.limits = robot.spec.limits;
  input.obstacles = m_views[RobotIndex(entity)].get();
  if (robot.spec.lidar) {
    input.lidar = &*robot.spec.lidar;
    input.scan = robot.scan;
  }
  return input;
}

BrainInput Simulation::NextBrainInput(engine::Entity robot) {
  RobotState& state = m_registry.Get<RobotState>(robot);
  BrainInput input = InputFor(robot, state);
  input.nearest = Perceive(state);
  return input;
}

BrainInput Simulation::InputNow(engine::Entity robot) {
  return InputFor(robot, m_registry.Get<RobotState>(robot));
}

void Simulation::Sense(const engine::TickInfo&) {
  m_registry.Each<RobotState>([&](engine::Entity, RobotState& robot) {
    if (!robot.finished) robot.nearest = Perceive(robot);
  });
}

std::vector<PlacedShape> Simulation::Standing(engine::Entity robot) {
  std::vector<PlacedShape> standing;
  const ObstacleView& view = *m_views[RobotIndex(robot)];
  for (std::size_t i = 0; i < view.Count(); ++i) {
    if (i < m_obstacles.size()) {
      const ObstacleState& obstacle = m_registry.Get<ObstacleState>(m_obstacles[i]);
      // What never moves is in the grid already.
      if (obstacle.stands) continue;
    }
    if (!view.Present(i) || engine::Length(view.ObservedVelocity(i)) >= kStandingSpeed) continue;
    standing.push_back({&view.ShapeOf(i), view.ObservedPose(i)});
  }
  return standing;
}

// The navigation layer's part of a tick, before the brain decides: replan if the robot strayed
// from its path or, at the replanning period, something stands on it; then the sub-goal.
void Simulation::Navigate(engine::Entity entity, RobotState& robot, NavigationSlot& slot) {
  Navigator& navigator = slot.navigator;
  const engine::Vec2 position = robot.pose.Position();
  const std::uint64_t tick = m_loop.TickCount();
  const bool check = m_replanTicks > 0 && tick > 0 && tick % m_replanTicks == 0;
  // A plan that found no path is tried again only after a replanning period (at least a
  // second): from where there is none, a search is the whole reachable grid, every tick.
  const bool due = tick >= slot.retryAt;
  const auto plan = [&](std::span<const PlacedShape> standing) {
    if (navigator.Plan(position, standing, tick + 1)) return true;
    slot.retryAt =
        tick + std::max<std::uint64_t>(m_replanTicks,
                                       static_cast<std::uint64_t>(std::ceil(1.0 / m_loop.Dt())));
    return false;
  };
  const bool strayed = due && navigator.Deviation(position) > m_navigation.strayDistance;
  if (strayed || check) {
    const std::vector<PlacedShape> standing = Standing(entity);
    if (strayed || navigator.Blocked(standing)) plan(standing);
  }
  std::optional<engine::Vec2> subGoal = navigator.SubGoal(position);
  // No point of its path in sight (it was pushed or drove where the path does not go): a path
  // from here.
  if (!subGoal && tick >= slot.retryAt && plan(Standing(entity))) {
    subGoal = navigator.SubGoal(position);
  }
  robot.subGoal = subGoal.value_or(navigator.Progress());
}

void Simulation::Decide(const engine::TickInfo&) {
  if (m_navigation.On()) {
    m_registry.Each<RobotState, NavigationSlot>(
        [&](engine::Entity entity, RobotState& robot, NavigationSlot& slot) {
          if (!robot.finished) Navigate(entity, robot, slot);
        });
  }
  m_registry.Each<RobotState, BrainSlot>(
      [&](engine::Entity entity, RobotState& robot, BrainSlot& slot) {
        if (robot.finished) return;
        robot.decision = slot.brain->Decide(InputFor(entity, robot));
      });
}

void Simulation::Drive(const engine::TickInfo& tick) {
  m_registry.Each<RobotState, MetricsAccumulator>(
      [&](engine::Entity entity, RobotState& robot, MetricsAccumulator& metrics) {
        if (robot.finished) return;
        const RobotModel model = robot.spec.model;
        robot.applied = Limited(model, robot.decision.twist, robot.applied, robot.spec.limits,
                                robot.spec.drive, tick.dt);
        if (model == RobotModel::DifferentialDrive) {
          robot.wheels = WheelsFromTwist(robot.applied, robot.spec.drive);
        }
        robot.previous = robot.pose;
        robot.pose = Integrate(model, robot.pose, robot.applied, tick.dt);
        if (!(engine::ExtentReach(robot.pose, robot.spec.radius) <= engine::kExactExtent)) {
          const auto index = std::find(m_robots.begin(), m_robots.end(), entity) - m_robots.begin();
          std::string problem = "robot ";
          problem.append(std::to_string(index + 1)).append(" left the world at t = ");
          problem.append(engine::ShortestDecimal(tick.nextTime)).append(" s, at (");
          problem.append(engine::ShortestDecimal(robot.pose.x)).append(", ");
          problem.append(engine::ShortestDecimal(robot.pose.y)).append("): beyond ");
          problem.append(engine::ShortestDecimal(engine::kExactExtent));
          problem.append(" m from the origin contacts are no longer exact");
          throw LeftWorldError(problem);
        }
        metrics.CountTick(robot.decision.optimised);
      });
}

void Simulation::MoveObstacles(const engine::TickInfo& tick) {
  PlaceObstacles(tick.nextTime);
  MoveAgents(tick.dt, tick.nextTime);
}

void Simulation::StepPhysics(const engine::TickInfo& tick) {
  m_registry.Each<RobotState>(
      [&](engine::Entity, RobotState& robot) { m_world.SetPose(robot.body, robot.pose); });
  m_world.Step(tick.dt);
}

void Simulation::CountContacts(const engine::TickInfo&) {
  m_registry.Each<ContactTally>([](engine::Entity, ContactTally& tally) { tally.begun = 0; });
  for (const engine::ContactEvent& event : m_world.StepEvents()) {
    if (!event.begin) continue;
    for (const engine::Entity owner : {event.ownerA, event.ownerB}) {
      if (auto* tally = m_registry.TryGet<ContactTally>(owner)) ++tally->begun;
    }
  }
}

// Every moment of the tick just run, not only its end: the robot and each obstacle move
// linearly (and turn evenly) from one state to the next, and the least gap between them is
// found exactly (engine::SweptGap). A contact at either state counts as one in the interval,
// so the swept count never misses what the per-tick count (method §4) sees.
void Simulation::CheckSwept(const engine::TickInfo&) {
  m_registry.Each<RobotState, MetricsAccumulator>([&](engine::Entity entity, RobotState& robot,
                                                      MetricsAccumulator& metrics) {
    if (robot.finished) return;
    std::vector<std::uint8_t> touching = TouchingNow(entity);
    double least = INFINITY;
    std::uint64_t begun = 0;
    const auto check = [&](std::size_t k, double gap) {
      least = std::min(least, gap);
      const bool contact = gap < 0.0 || touching[k] != 0 || robot.touching[k] != 0;
      if (contact && robot.sweptTouching[k] == 0) ++begun;
      robot.sweptTouching[k] = contact ? 1 : 0;
    };
    for (std::size_t k = 0; k < m_obstacles.size(); ++k) {
      const ObstacleState& obstacle = m_registry.Get<ObstacleState>(m_obstacles[k]);
      const engine::Shape& shape = m_world.GetShape(obstacle.body);
      if (obstacle.present && obstacle.presentBefore) {
        check(k,
              engine::SweptGap(robot.previous.Position(), robot.pose.Position(), robot.spec.radius,
                               shape, obstacle.previous, obstacle.pose, metrics.SweptFloor()));
      } else if (obstacle.present || obstacle.presentBefore) {
        // It appeared or left on this tick: only the state it is in counts.
        const engine::Pose2 robotAt = obstacle.present ? robot.pose : robot.previous;
        const engine::Pose2 at = obstacle.present ? obstacle.pose : obstacle.previous;
        check(k, engine::SweptGap(robotAt.Position(), robotAt.Position(), robot.spec.radius, shape,
                                  at, at, metrics.SweptFloor()));
      } else {
        check(k, INFINITY);
      }
    }
    // The other robots, each a disc moving from its last pose to its pose now.
    for (std::size_t j = 0; j < m_robots.size(); ++j) {
      if (m_robots[j] == entity) continue;
      const RobotState& other = m_registry.Get<RobotState>(m_robots[j]);
      const engine::Pose2 from = other.finished ? other.pose : other.previous;
      check(m_obstacles.size() + j,
            engine::SweptGap(robot.previous.Position(), robot.pose.Position(), robot.spec.radius,
                             engine::Shape{engine::CircleShape{other.spec.radius}}, from,
                             other.pose, metrics.SweptFloor()));
    }
    robot.touching = std::move(touching);
    metrics.ObserveSwept(least, begun);
  });
}

void Simulation::Measure(std::uint64_t state, double stateTime) {
  m_registry.Each<RobotState, MetricsAccumulator, ContactTally>(
      [&](engine::Entity, RobotState& robot, MetricsAccumulator& metrics, ContactTally& tally) {
        if (robot.finished) return;
        engine::NearestQuery query;
        query.point = robot.pose.Position();
        query.pointRadius = robot.spec.radius;
        query.mask = kObstacleCategory;
        query.mode = engine::DistanceMode::Surface;
        query.exclude = robot.body;
        const auto hit = m_world.QueryNearest(query);
        metrics.Observe(robot.pose.Position(), hit ? hit->distance : INFINITY,
                        !m_world.Touching(robot.body).empty(), tally.begun);
        if (engine::Distance(robot.pose.Position(), robot.goal.position) < robot.goal.tolerance) {
          robot.finished = true;
          metrics.MarkArrived(stateTime);
        }
        if (m_endOnCollision && !metrics.Metrics().CollisionFree()) robot.finished = true;
        // State k is scanned if k is a multiple of the lidar's period: state 0 always.
        if (robot.spec.lidar && state % robot.spec.lidar->PeriodTicks(m_loop.Dt()) == 0) {
          Scan(robot);
        }
      });
}

bool Simulation::Done() const {
  if (m_loop.TickCount() >= m_tickLimit) return true;
  for (const engine::Entity entity : m_robots) {
    if (!m_registry.Get<RobotState>(entity).finished) return false;
  }
  return true;
}

void Simulation::Tick() {
  if (!Done()) m_loop.Tick();
}

void Simulation::Run() {
  while (!Done()) m_loop.Tick();
}

const RobotState& Simulation::Robot(engine::Entity robot) {
  return m_registry.Get<RobotState>(robot);
}

const RunMetrics& Simulation::Metrics(engine::Entity robot) {
  return m_registry.Get<MetricsAccumulator>(robot).Metrics();
}

std::vector<engine::Vec2> Simulation::ObstaclePositions() {
  std::vector<engine::Vec2> positions;
  m_registry.Each<ObstacleState>([&](engine::Entity, ObstacleState& obstacle) {
    if (!obstacle.map) positions.push_back(obstacle.pose.Position());
  });
  return positions;
}

std::vector<bool> Simulation::ObstaclesPresent() {
  std::vector<bool> present;
  m_registry.Each<ObstacleState>([&](engine::Entity, ObstacleState& obstacle) {
    if (!obstacle.map) present.push_back(obstacle.present);
  });
  return present;
}

std::vector<engine::Pose2> Simulation::ObstaclePoses() {
  std::vector<engine::Pose2> poses;
  m_registry.Each<ObstacleState>([&](engine::Entity, ObstacleState& obstacle) {
    if (!obstacle.map) poses.push_back(obstacle.pose);
  });
  return poses;
}

engine::Vec2 Simulation::ObstacleVelocity(std::size_t k) {
  return m_world.GetVelocity(Obstacle(k).body);
}

const ObstacleState& Simulation::Obstacle(std::size_t k) {
  return m_registry.Get<ObstacleState>(m_obstacles.at(k));
}

Brain& Simulation::BrainOf(engine::Entity robot) { return *m_registry.Get<BrainSlot>(robot).brain; }

const Navigator* Simulation::NavigatorOf(engine::Entity robot) const {
  if (!m_registry.Has<NavigationSlot>(robot)) return nullptr;
  return &m_registry.Get<NavigationSlot>(robot).navigator;
}

std::size_t Simulation::RobotIndex(engine::Entity robot) const {
  return static_cast<std::size_t>(std::find(m_robots.begin(), m_robots.end(), robot) -
                                  m_robots.begin());
}

std::vector<std::uint8_t> Simulation::TouchingNow(engine::Entity robot) {
  std::vector<std::uint8_t> touching(m_obstacles.size() + m_robots.size(), 0);
  for (const std::size_t k : ObstaclesTouching(robot)) touching[k] = 1;
  for (const engine::BodyId body : m_world.Touching(m_registry.Get<RobotState>(robot).body)) {
    const engine::Entity owner = m_world.Owner(body);
    if (m_registry.TryGet<RobotState>(owner) != nullptr) {
      touching[m_obstacles.size() + RobotIndex(owner)] = 1;
    }
  }
  return touching;
}

std::vector<std::size_t> Simulation::ObstaclesTouching(engine::Entity robot) {
  std::vector<std::size_t> touching;
  for (const engine::BodyId body : m_world.Touching(m_registry.Get<RobotState>(robot).body)) {
    if (const auto* obstacle = m_registry.TryGet<ObstacleState>(m_world.Owner(body))) {
      touching.push_back(obstacle->index);
    }
  }
  std::sort(touching.begin(), touching.end());
  return touching;
}

}  // namespace game
