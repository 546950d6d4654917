// Navigation as a learning task (game/learning/nav_task.h).
#include "game/learning/nav_task.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "engine/decimal.h"
#include "engine/geometry.h"
#include "engine/input_error.h"
#include "game/planners/planner.h"
#include "game/planners/sarl_network.h"
#include "game/render/scene_figures.h"
#include "game/robot/brain.h"
#include "game/world/navigation.h"

namespace game {

namespace {

// v in the frame of a robot heading theta.
engine::Vec2 IntoFrame(engine::Vec2 v, double theta) { return engine::ToBody(v, {0, 0, theta}); }
engine::Vec2 OutOfFrame(engine::Vec2 v, double theta) { return engine::ToWorld(v, {0, 0, theta}); }

// The bounds of each observed value, in NavLayout's order; an observation is clipped to them.
void ObservationBounds(const NavLayout& layout, double lidarRange, std::vector<float>& low,
                       std::vector<float>& high) {
  const auto P = static_cast<float>(kNavPositionBound), S = static_cast<float>(kNavSpeedBound);
  low.assign(layout.Size(), 0.0f);
  high.assign(layout.Size(), 0.0f);
  const auto set = [&](std::size_t i, float lo, float hi) { low[i] = lo, high[i] = hi; };
  set(NavLayout::kGoal, -P, P);
  set(NavLayout::kGoal + 1, -P, P);
  set(NavLayout::kGoalDistance, 0.0f, 2.0f * P);
  set(NavLayout::kVelocity, -S, S);
  set(NavLayout::kVelocity + 1, -S, S);
  set(NavLayout::kOmega, -S, S);
  set(NavLayout::kRadius, 0.0f, P);
  set(NavLayout::kTopSpeed, 0.0f, S);
  set(NavLayout::kTimeLeft, 0.0f, 1e9f);
  for (std::size_t k = 0; k < layout.neighbours; ++k) {
    const std::size_t at = NavLayout::kRobot + k * NavLayout::kNeighbour;
    set(at, -P, P);
    set(at + 1, -P, P);
    set(at + 2, -S, S);
    set(at + 3, -S, S);
    set(at + 4, 0.0f, P);
    set(at + 5, 0.0f, 1.0f);
  }
  for (std::size_t b = 0; b < layout.beams; ++b)
    set(layout.FirstBeam() + b, 0.0f, static_cast<float>(lidarRange));
}

NavEnd EndOf(Outcome outcome) {
  switch (outcome) {
    case Outcome::Success:
      return NavEnd::Success;
    case Outcome::Collision:
      return NavEnd::Collision;
    case Outcome::Timeout:
      return NavEnd::Timeout;
    case Outcome::NoPath:
      return NavEnd::NoPath;
  }
  return NavEnd::Running;
}

}  // namespace

// A brain that does what it was last told.
class NavTask::Commanded final : public Brain {
 public:
  BrainDecision Decide(const BrainInput&) override {
    BrainDecision decision;
    decision.twist = command;
    return decision;
  }
  Twist command;
};

SceneSource SceneSource::List(std::vector<Scenario> scenes) {
  if (scenes.empty()) throw std::invalid_argument("scenes: give at least one scenario");
  SceneSource source;
  for (Scenario& scene : scenes)
    source.m_scenes.push_back(std::make_shared<const Scenario>(std::move(scene)));
  source.m_example = source.m_scenes.front();
  return source;
}

SceneSource SceneSource::Family(const GeneratorDescriptor& family, ParameterValues parameters,
                                int cases) {
  if (!family.seeded && cases < 1) {
    throw std::invalid_argument("generator " + family.name +
                                " draws its scenes from seeds of its own: say how many cases");
  }
  if (family.seeded && cases != 0) {
    throw std::invalid_argument("generator " + family.name +
                                " draws a new scene at every reset: cases is not for it");
  }
  SceneSource source;
  source.m_family = &family;
  source.m_parameters = std::move(parameters);
  source.m_cases = cases;
  source.m_example = source.Draw(0, std::nullopt);
  return source;
}

void SceneSource::Set(std::vector<std::string> assignments, std::optional<RobotModel> model,
                      bool endOnCollision) {
  m_assignments = std::move(assignments);
  m_model = model;
  m_endOnCollision = endOnCollision;
  for (auto& scene : m_scenes) scene = Prepared(*scene);
  m_example = m_family ? Draw(0, std::nullopt) : m_scenes.front();
}

std::shared_ptr<const Scenario> SceneSource::Prepared(Scenario scene) const {
  if (m_model) scene = WithRobotModel(std::move(scene), *m_model);
  ApplyAssignments(m_assignments, scene.planner);
  CheckSettings(scene);
  if (m_endOnCollision) scene.episode.onCollision = EpisodeSpec::OnCollision::End;
  return std::make_shared<const Scenario>(std::move(scene));
}

std::size_t SceneSource::Count() const {
  if (!m_family) return m_scenes.size();
  return static_cast<std::size_t>(m_cases);
}

std::shared_ptr<const Scenario> SceneSource::Draw(std::uint64_t key,
                                                  std::optional<std::size_t> index) const {
  Random random(key);
  if (index && *index >= Count()) {
    throw std::invalid_argument("scene " + std::to_string(*index) + " of " +
                                std::to_string(Count()) + (Count() ? "" : " (a seeded family)"));
  }
  if (!m_family) return m_scenes[index ? *index : random.Below(m_scenes.size())];
  const int scene = m_cases > 0 ? static_cast<int>(index ? *index : random.Below(m_cases)) : 0;
  Scenario made = m_family->make(m_parameters, random, scene);
  // As the scene would load from the file `generate` writes of it (ParseScenario): where
  // agents decide as they go, the planners (the expert's, other robots') extrapolate.
  ObservedPredictionWhereUnscripted(made);
  return Prepared(std::move(made));
}

const char* NavEndName(NavEnd end) {
  switch (end) {
    case NavEnd::Running:
      return "running";
    case NavEnd::Success:
      return "success";
    case NavEnd::Collision:
      return "collision";
    case NavEnd::Timeout:
      return "timeout";
    case NavEnd::NoPath:
      return "no_path";
    case NavEnd::LeftWorld:
      return "left_world";
  }
  return "?";
}

NavTask::NavTask(std::shared_ptr<const SceneSource> source, const NavTaskConfig& config)
    : m_source(std::move(source)), m_config(config) {
  const Scenario& example = m_source->Example();
  m_model = example.robot.model;
  m_layout.neighbours = config.neighbours;
  if (config.lidar) {
    if (!example.robot.lidar) {
      throw std::invalid_argument("lidar: the robot of " + example.name + " has no lidar");
    }
    m_layout.beams = static_cast<std::size_t>(example.robot.lidar->beams);
  }
  ObservationBounds(m_layout, example.robot.lidar ? example.robot.lidar->range : 0.0, m_low,
                    m_high);
  if (config.expert) CheckPlannerDrives(example, *config.expert, 0);
  const RobotLimits& limits = example.robot.limits;
  m_topSpeed = std::isfinite(limits.vMax) ? limits.vMax : config.speed;
  m_topOmega = std::isfinite(limits.omegaMax) ? limits.omegaMax : config.omega;
  if (config.actions == NavActions::Discrete) {
    m_actions.push_back({});  // ActionXY(0, 0) or ActionRot(0, 0) first
    if (m_model == RobotModel::Holonomic) {
      // cadrl.py, build_action_space: 16 directions over [0, 2 pi), 5 speeds each.
      for (const sarl::Velocity& a : sarl::HolonomicActions(m_topSpeed))
        if (a.vx != 0.0 || a.vy != 0.0) m_actions.push_back({0.0, 0.0, a.vx, a.vy});
    } else {
      // The same for a robot that turns: rotations = np.linspace(-pi/4, pi/4, 16), each with
      // the 5 speeds (itertools.product(rotations, speeds)); ActionRot(v, r) turns by r over
      // the step, here at omega = r / dt.
      const std::vector<double> speeds = sarl::ActionSpeeds(m_topSpeed);
      for (int k = 0; k < sarl::kActionRotations; ++k) {
        const double r =
            -std::numbers::pi / 4 + k * (std::numbers::pi / 2) / (sarl::kActionRotations - 1);
        for (const double speed : speeds) m_actions.push_back({speed, r / example.dt, 0.0, 0.0});
      }
    }
  }
}

void NavTask::Seed(std::uint64_t seed) { m_stream = Random(seed); }

void NavTask::Reset(std::span<float> observation, std::optional<std::size_t> index) {
  const std::uint64_t key = m_stream.Bits();
  std::shared_ptr<const Scenario> scene = m_source->Draw(key, index);
  if (scene->robot.model != m_model) {
    throw std::invalid_argument(scene->name + ": its robot is not of the first scene's model");
  }
  const std::size_t beams =
      m_config.lidar ? static_cast<std::size_t>(scene->robot.lidar ? scene->robot.lidar->beams : 0)
                     : 0;
  if (beams != m_layout.beams) {
    throw std::invalid_argument(scene->name + ": its lidar has " + std::to_string(beams) +
                                " beams, the first scene's " + std::to_string(m_layout.beams));
  }
  m_scene = std::move(scene);
  std::vector<RobotSetup> robots =
      RobotsOf(*m_scene, m_config.expert.value_or(PaperPlanners().front()), SceneSeed(key, 1), 1);
  if (m_config.expert) m_expert = std::move(robots.front().brain);
  auto brain = std::make_unique<Commanded>();
  m_brain = brain.get();
  robots.front().brain = std::move(brain);
  m_simulation.emplace(*m_scene, std::move(robots));
  m_return = 0.0;
  m_steps = 0;
  m_end = NavEnd::Running;
  m_path.clear();
  const engine::Entity robot = m_simulation->Robots().front();
  if (m_config.keepPath) m_path.push_back(m_simulation->Robot(robot).pose.Position());
  Observe(observation);
}

NavStep NavTask::Step(std::span<const float> action, std::span<float> observation) {
  if (!m_simulation) throw std::logic_error("reset before stepping");
  if (m_end != NavEnd::Running) {
    throw std::invalid_argument(std::string("the episode has ended (") + NavEndName(m_end) +
                                "): reset to start another");
  }
  Simulation& sim = *m_simulation;
  const engine::Entity robot = sim.Robots().front();
  const double theta = sim.Robot(robot).pose.theta;
  NavStep step;
  if (sim.Metrics(robot).noPath) {
    // The global planner found no way at the start: the episode ends untouched.
    m_end = NavEnd::NoPath;
    step.terminated = true;
    Observe(observation);
    return step;
  }
  Twist command;
  if (m_config.actions == NavActions::Discrete) {
    const double a = action[0];
    if (!(a >= 0.0 && a < static_cast<double>(m_actions.size())) || a != std::floor(a)) {
      throw std::invalid_argument("the action must be an index from 0 to " +
                                  std::to_string(m_actions.size() - 1) + ", got " +
                                  engine::ShortestDecimal(a));
    }
    command = m_actions[static_cast<std::size_t>(a)];
  } else {
    if (!std::isfinite(action[0]) || !std::isfinite(action[1]))
      throw std::invalid_argument("the action must be two finite numbers");
    // Gymnasium's learners may step out of the box: what is beyond it is clipped to it.
    const double a0 = std::clamp<double>(action[0], -1.0, 1.0);
    const double a1 = std::clamp<double>(action[1], -1.0, 1.0);
    if (m_model == RobotModel::Holonomic) {
      engine::Vec2 v{a0 * m_topSpeed, a1 * m_topSpeed};
      const double speed = engine::Length(v);
      if (speed > m_topSpeed) v = (m_topSpeed / speed) * v;  // CrowdNav: never beyond v_pref
      command = {0.0, 0.0, v.x, v.y};
    } else {
      command = {a0 * m_topSpeed, a1 * m_topOmega, 0.0, 0.0};
    }
  }
  if (m_model == RobotModel::Holonomic) {
    const engine::Vec2 world = OutOfFrame({command.vx, command.vy}, theta);
    command.vx = world.x, command.vy = world.y;
  }
  m_brain->command = command;
  const RunMetrics before = sim.Metrics(robot);
  bool left = false;
  try {
    sim.Tick();
  } catch (const LeftWorldError&) {
    left = true;  // beyond the world nothing is simulated: the episode ends
  }
  ++m_steps;
  const NavReward& reward = m_config.reward;
  if (left) {
    m_end = NavEnd::LeftWorld;
    step.reward = reward.collision;
    step.terminated = true;
  } else {
    const RunMetrics& m = sim.Metrics(robot);
    const bool contact = m.collisionEvents + m.sweptContactEvents >
                         before.collisionEvents + before.sweptContactEvents;
    if (m_config.keepPath) m_path.push_back(sim.Robot(robot).pose.Position());
    if (sim.Robot(robot).finished || sim.Done()) {
      m_end = EndOf(m.Result());
      step.terminated = sim.Robot(robot).finished;
      step.truncated = !step.terminated;
    }
    // crowd_sim.py, step: a collision, else the goal, else discomfort (a timeout gives 0).
    if (contact) {
      step.reward = reward.collision;
    } else if (m.reached && step.terminated) {
      step.reward = reward.success;
    } else if (step.truncated) {
      step.reward = reward.timeout;
    } else if (const double d = Discomfort(); d < reward.discomfortDistance) {
      step.reward = (d - reward.discomfortDistance) * reward.discomfortFactor * m_scene->dt;
    }
  }
  m_return += step.reward;
  Observe(observation);
  return step;
}

void NavTask::ExpertAction(std::span<float> action) {
  if (!m_expert) throw std::logic_error("no expert: give the planner to imitate (expert)");
  const std::size_t width = m_actions.empty() ? 2 : 1;
  std::fill(action.begin(), action.begin() + static_cast<std::ptrdiff_t>(width), 0.0f);
  if (m_end != NavEnd::Running || !m_simulation) return;
  Simulation& sim = *m_simulation;
  const engine::Entity robot = sim.Robots().front();
  const double theta = sim.Robot(robot).pose.theta;
  const Twist twist = m_expert->Decide(sim.NextBrainInput(robot)).twist;
  // Both numbers of the expert's command over what an action of 1 means.
  double a0, a1;
  if (m_model == RobotModel::Holonomic) {
    const engine::Vec2 v = IntoFrame({twist.vx, twist.vy}, theta);
    a0 = v.x / m_topSpeed, a1 = v.y / m_topSpeed;
  } else {
    a0 = twist.v / m_topSpeed, a1 = twist.omega / m_topOmega;
  }
  if (m_actions.empty()) {
    action[0] = static_cast<float>(std::clamp(a0, -1.0, 1.0));
    action[1] = static_cast<float>(std::clamp(a1, -1.0, 1.0));
    return;
  }
  // The discrete action nearest: its velocity over the top speed, and its turn rate over the
  // largest of the set (pi/4 a step).
  const double turnScale = std::numbers::pi / 4 / Dt();
  double best = INFINITY;
  for (std::size_t k = 0; k < m_actions.size(); ++k) {
    const Twist& t = m_actions[k];
    const double b0 = m_model == RobotModel::Holonomic ? t.vx / m_topSpeed : t.v / m_topSpeed;
    const double b1 = m_model == RobotModel::Holonomic ? t.vy / m_topSpeed : t.omega / turnScale;
    const double c1 = m_model == RobotModel::Holonomic ? a1 : a1 * m_topOmega / turnScale;
    const double d = (a0 - b0) * (a0 - b0) + (c1 - b1) * (c1 - b1);
    if (d < best) best = d, action[0] = static_cast<float>(k);
  }
}

double NavTask::Discomfort() {
  // crowd_sim.py, step: each person's closest approach over the step, the robot and the person
  // each moving straight (point_to_segment_dist of the relative motion), surface to surface.
  Simulation& sim = *m_simulation;
  const RobotState& robot = sim.Robot(sim.Robots().front());
  double least = INFINITY;
  for (std::size_t k = 0; k < m_scene->obstacles.size(); ++k) {
    const ObstacleSpec& spec = m_scene->obstacles[k];
    if (!spec.agent) continue;
    const ObstacleState& person = sim.Obstacle(k);
    if (!person.present) continue;
    const engine::Vec2 from = person.previous.Position() - robot.previous.Position();
    const engine::Vec2 to = person.pose.Position() - robot.pose.Position();
    const double gap = engine::Length(engine::NearestOnSegment({}, from, to)) - spec.agent->radius -
                       robot.spec.radius;
    least = std::min(least, gap);
  }
  return least;
}

void NavTask::Observe(std::span<float> out) {
  Simulation& sim = *m_simulation;
  const engine::Entity robot = sim.Robots().front();
  const RobotState& state = sim.Robot(robot);
  const engine::Pose2 pose = state.pose;
  const engine::Vec2 at = pose.Position();
  const auto put = [&](std::size_t i, double value) { out[i] = static_cast<float>(value); };
  const engine::Vec2 goal = IntoFrame(state.goal.position - at, pose.theta);
  put(NavLayout::kGoal, goal.x);
  put(NavLayout::kGoal + 1, goal.y);
  put(NavLayout::kGoalDistance, engine::Length(goal));
  const engine::Vec2 velocity = IntoFrame(state.applied.Velocity(pose.theta), pose.theta);
  put(NavLayout::kVelocity, velocity.x);
  put(NavLayout::kVelocity + 1, velocity.y);
  put(NavLayout::kOmega, state.applied.omega);
  put(NavLayout::kRadius, state.spec.radius);
  put(NavLayout::kTopSpeed, m_topSpeed);
  const double limit = m_scene->episode.timeLimit.value_or(m_scene->duration);
  put(NavLayout::kTimeLeft, std::max(0.0, limit - sim.Time()));

  // The discs about the robot (people, disc obstacles, other robots) as SARL sees them
  // (DiscsInSight), nearest surface first, ties in the view's order; other shapes are for the
  // lidar.
  std::fill(out.begin() + NavLayout::kRobot, out.begin() + m_layout.FirstBeam(), 0.0f);
  if (m_end != NavEnd::LeftWorld) {
    DiscsInSight(sim.InputNow(robot), m_discs);
    m_seen.clear();
    for (std::size_t k = 0; k < m_discs.size(); ++k) {
      const SeenDisc& disc = m_discs[k];
      m_seen.push_back({engine::Distance(disc.position, at) - disc.radius, k});
    }
    const std::size_t kept = std::min(m_seen.size(), m_layout.neighbours);
    std::partial_sort(m_seen.begin(), m_seen.begin() + static_cast<std::ptrdiff_t>(kept),
                      m_seen.end(), [](const Seen& a, const Seen& b) {
                        return a.gap < b.gap || (a.gap == b.gap && a.disc < b.disc);
                      });
    for (std::size_t k = 0; k < kept; ++k) {
      const SeenDisc& disc = m_discs[m_seen[k].disc];
      const std::size_t first = NavLayout::kRobot + k * NavLayout::kNeighbour;
      const engine::Vec2 rel = IntoFrame(disc.position - at, pose.theta);
      const engine::Vec2 v = IntoFrame(disc.velocity, pose.theta);
      put(first, rel.x);
      put(first + 1, rel.y);
      put(first + 2, v.x);
      put(first + 3, v.y);
      put(first + 4, disc.radius);
      put(first + 5, 1.0);
    }
    for (std::size_t b = 0; b < m_layout.beams; ++b) put(m_layout.FirstBeam() + b, state.scan[b]);
  } else {
    // Out of the world nothing is sensed: no neighbours, every beam without a hit.
    for (std::size_t b = m_layout.FirstBeam(); b < out.size(); ++b) out[b] = m_high[b];
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] < m_low[i]) out[i] = m_low[i];
    if (out[i] > m_high[i]) out[i] = m_high[i];
  }
}

const RunMetrics& NavTask::Metrics() {
  if (!m_simulation) throw std::logic_error("reset before asking for metrics");
  return m_simulation->Metrics(m_simulation->Robots().front());
}

engine::Image NavTask::Frame() {
  if (!m_simulation) throw std::logic_error("reset before rendering");
  Simulation& sim = *m_simulation;
  const engine::Entity robot = sim.Robots().front();
  const RobotState& state = sim.Robot(robot);
  SceneState scene;
  scene.time = sim.Time();
  scene.robot = state.pose;
  scene.path = m_path;
  scene.obstacles = sim.ObstaclePoses();
  const std::vector<bool> present = sim.ObstaclesPresent();
  scene.present = present;
  scene.scan = state.scan;
  for (std::size_t r = 1; r < sim.Robots().size(); ++r)
    scene.others.push_back(sim.Robot(sim.Robots()[r]).pose);
  scene.otherPaths.assign(scene.others.size(), std::span<const engine::Vec2>{});
  if (const Navigator* navigator = sim.NavigatorOf(robot)) scene.globalPath = navigator->Path();
  scene.subGoal = state.subGoal;
  return RenderFrame(*m_scene, scene, LayoutFor(SceneBox(*m_scene)));
}

namespace {

// As many threads as asked for, but no more than there are tasks.
std::size_t TeamSize(std::size_t count, std::size_t threads) {
  if (count < 1) throw std::invalid_argument("num_envs: at least 1");
  if (threads < 1) throw std::invalid_argument("threads: at least 1");
  return std::min(threads, count);
}

}  // namespace

NavBatch::NavBatch(std::shared_ptr<const SceneSource> source, const NavTaskConfig& config,
                   std::size_t count, std::size_t threads)
    : m_ended(count, 0), m_team(TeamSize(count, threads)) {
  for (std::size_t i = 0; i < count; ++i)
    m_tasks.push_back(std::make_unique<NavTask>(source, config));
}

void NavBatch::Seed(std::span<const std::uint64_t> seeds) {
  if (seeds.size() != m_tasks.size()) throw std::invalid_argument("seeds: one per environment");
  for (std::size_t i = 0; i < seeds.size(); ++i) m_tasks[i]->Seed(seeds[i]);
}

namespace {

// Runs task(i) for i in [0, count) on the team, member m taking the m-th of as many contiguous
// blocks as it has members; the first exception is rethrown once every task has run.
template <class Task>
void Spread(engine::ThreadTeam& team, std::size_t count, const Task& task) {
  std::vector<std::exception_ptr> failures(count);
  const std::size_t members = team.Size();
  team.Run([&](std::size_t member) {
    for (std::size_t i = member * count / members; i < (member + 1) * count / members; ++i) {
      try {
        task(i);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  });
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace

void NavBatch::Reset(std::span<float> observations, std::span<const bool> mask,
                     std::optional<std::size_t> scene) {
  const std::size_t size = Layout().Size();
  if (observations.size() != m_tasks.size() * size)
    throw std::invalid_argument("observations: num_envs x the observation's size");
  if (!mask.empty() && mask.size() != m_tasks.size())
    throw std::invalid_argument("reset_mask: one per environment");
  Spread(m_team, m_tasks.size(), [&](std::size_t i) {
    if (!mask.empty() && !mask[i]) return;
    m_tasks[i]->Reset(observations.subspan(i * size, size), scene);
    m_ended[i] = 0;
  });
}

void NavBatch::Step(std::span<const float> actions, std::span<float> observations,
                    std::span<double> rewards, std::span<bool> terminated,
                    std::span<bool> truncated) {
  const std::size_t n = m_tasks.size(), size = Layout().Size();
  const std::size_t width = m_tasks.front()->ActionCount() > 0 ? 1 : 2;
  if (actions.size() != n * width || observations.size() != n * size || rewards.size() != n ||
      terminated.size() != n || truncated.size() != n) {
    throw std::invalid_argument("the batch's arrays: one row per environment");
  }
  Spread(m_team, n, [&](std::size_t i) {
    const std::span<float> observation = observations.subspan(i * size, size);
    if (m_ended[i]) {
      m_tasks[i]->Reset(observation);
      rewards[i] = 0.0;
      terminated[i] = truncated[i] = false;
      m_ended[i] = 0;
      return;
    }
    const NavStep step = m_tasks[i]->Step(actions.subspan(i * width, width), observation);
    rewards[i] = step.reward;
    terminated[i] = step.terminated;
    truncated[i] = step.truncated;
    m_ended[i] = step.terminated || step.truncated;
  });
}

void NavBatch::ExpertActions(std::span<float> actions) {
  const std::size_t width = m_tasks.front()->ActionCount() > 0 ? 1 : 2;
  if (actions.size() != m_tasks.size() * width)
    throw std::invalid_argument("actions: one row per environment");
  Spread(m_team, m_tasks.size(),
         [&](std::size_t i) { m_tasks[i]->ExpertAction(actions.subspan(i * width, width)); });
}

}  // namespace game
