// The agents' systems of the tick: deciding (each agent that reacts, on the state at t) and
// moving by the velocity decided.
#include <algorithm>
#include <cmath>

#include "engine/physics_world.h"
#include "game/agents/agents.h"
#include "game/agents/respawn.h"
#include "game/world/simulation.h"

namespace game {

// The robots as agents see them: where they are and how they moved over the last tick (at rest
// once finished).
std::vector<AgentNeighbour> Simulation::RobotNeighbours() {
  std::vector<AgentNeighbour> robots;
  for (const engine::Entity entity : m_robots) {
    const RobotState& robot = m_registry.Get<RobotState>(entity);
    const engine::Vec2 velocity =
        robot.finished ? engine::Vec2{} : robot.applied.Velocity(robot.pose.theta);
    robots.push_back({robot.pose.Position(), velocity, robot.spec.radius, true});
  }
  return robots;
}

// Every agent that reacts decides on the state at t, as the robots do: what it sees of the
// others is where they are now and the velocity they moved with over the last tick.
void Simulation::DecideAgents(const engine::TickInfo& tick) {
  if (!m_agentsReact) return;
  RespawnAgents();
  HandOver();
  // Kept from tick to tick (m_crowd), so that a tick allocates none of them.
  std::vector<AgentNeighbour>& agents = m_crowd.agents;       // every agent there, in order
  std::vector<AgentObstacle>& obstacles = m_crowd.obstacles;  // all else there but the robots
  std::vector<ObstacleState*>& deciding = m_crowd.deciding;
  std::vector<AgentNeighbour>& neighbours = m_crowd.neighbours;
  agents.clear(), obstacles.clear(), deciding.clear();
  for (const engine::Entity entity : m_obstacles) {
    ObstacleState& obstacle = m_registry.Get<ObstacleState>(entity);
    if (!obstacle.present) continue;
    if (obstacle.agent) {
      // One that does not react is still a pedestrian to the others, one that will not give way.
      const engine::Vec2 velocity =
          obstacle.reacting ? obstacle.velocity : m_world.GetVelocity(obstacle.body);
      agents.push_back({obstacle.pose.Position(), velocity, obstacle.agent->radius,
                        obstacle.reacting != nullptr});
      deciding.push_back(obstacle.reacting ? &obstacle : nullptr);
    } else {
      obstacles.push_back(
          {&m_world.GetShape(obstacle.body), obstacle.pose, m_world.GetVelocity(obstacle.body)});
    }
  }
  const std::vector<AgentNeighbour> robots = RobotNeighbours();
  for (std::size_t i = 0; i < deciding.size(); ++i) {
    if (deciding[i] == nullptr) continue;
    ObstacleState& agent = *deciding[i];
    const AgentSpec& spec = *agent.agent;
    neighbours.clear();
    for (std::size_t j = 0; j < agents.size(); ++j) {
      if (j != i) neighbours.push_back(agents[j]);
    }
    if (spec.seesRobot) neighbours.insert(neighbours.end(), robots.begin(), robots.end());
    AgentInput input;
    input.spec = &spec;
    input.position = agent.pose.Position();
    input.velocity = agent.velocity;
    input.goal = spec.track                       ? spec.track->At(tick.time + kHandoverLookahead)
                 : agent.goal < spec.goals.size() ? spec.goals[agent.goal]
                                                  : spec.start;
    input.dt = tick.dt;
    input.neighbours = neighbours;
    input.obstacles = obstacles;
    input.parameters = agent.parameters.get();
    agent.planned = agent.reacting->velocity(input);
  }
}

// A replayed person that may be handed over is, once a robot they see comes near (their
// behaviour's AgentHandover::now, on the state at t): from then on their reacting behaviour
// decides, with its default parameters, and their recording is only where they head
// (kHandoverLookahead).
void Simulation::HandOver() {
  if (m_handovers == 0) return;
  const std::vector<AgentNeighbour> robots = RobotNeighbours();
  for (const engine::Entity entity : m_obstacles) {
    ObstacleState& obstacle = m_registry.Get<ObstacleState>(entity);
    if (obstacle.handover == nullptr || !obstacle.present || !obstacle.agent->seesRobot) continue;
    AgentSpec& spec = *obstacle.agent;
    const engine::Vec2 velocity = m_world.GetVelocity(obstacle.body);
    AgentInput input;
    input.spec = &spec;
    input.position = obstacle.pose.Position();
    input.velocity = velocity;
    input.dt = m_loop.Dt();
    input.neighbours = robots;
    if (!obstacle.handover->now(input)) continue;
    spec.behaviour = obstacle.handoverTo->name;
    spec.parameters = ParameterValues(obstacle.handoverTo->parameters);
    obstacle.reacting = obstacle.handoverTo;
    if (obstacle.reacting->read) obstacle.parameters = obstacle.reacting->read(spec.parameters);
    obstacle.handover = nullptr;
    obstacle.handoverTo = nullptr;
    --m_handovers;
    obstacle.velocity = velocity;
    obstacle.poseTime = NAN;
  }
}

// CrowdNav++'s step (crowd_sim_var_num.py, end_goal_changing) replaces each human in turn that
// ended the step within its radius of its goal by a new one, drawn clear of the robot and of
// every human as they are then (the replaced one too; those replaced before it as new). It does
// so after making the robot's observation of the state the human arrived in; here that is the
// start of the next tick's agents, after the robots sensed and decided on that state and after
// its contacts were counted, so that none is missed.
void Simulation::RespawnAgents() {
  if (m_respawnRule == nullptr) return;
  std::vector<RespawnClearance> clearance;
  for (const engine::Entity entity : m_robots) {
    const RobotState& robot = m_registry.Get<RobotState>(entity);
    clearance.push_back({robot.pose.Position(), robot.goal.position, robot.spec.radius});
  }
  const std::size_t first = clearance.size();
  std::vector<ObstacleState*> agents;
  for (const engine::Entity entity : m_obstacles) {
    ObstacleState& obstacle = m_registry.Get<ObstacleState>(entity);
    if (!obstacle.agent || !obstacle.present) continue;
    const AgentSpec& spec = *obstacle.agent;
    const engine::Vec2 goal =
        obstacle.goal < spec.goals.size() ? spec.goals[obstacle.goal] : spec.start;
    clearance.push_back({obstacle.pose.Position(), goal, spec.radius});
    agents.push_back(&obstacle);
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    ObstacleState& agent = *agents[i];
    AgentSpec& spec = *agent.agent;
    if (agent.reacting == nullptr || spec.track || spec.loop ||
        agent.goal + 1 != spec.goals.size() ||
        !AtGoal(agent.pose.Position(), spec.goals.back(), spec.radius)) {
      continue;
    }
    const Respawned next = m_respawnRule->draw(
        {m_respawn->parameters, spec.radius, spec.preferredSpeed, clearance, *m_respawnStream});
    spec.start = next.start;
    spec.goals = {next.goal};
    agent.goal = 0;
    agent.pose = agent.previous = {next.start.x, next.start.y, 0.0};
    agent.velocity = {};  // a new human starts at rest (Human.set(px, py, -px, -py, 0, 0, 0))
    ++agent.respawns;
    m_world.SetPose(agent.body, agent.pose, {}, 0.0);
    clearance[first + i] = {next.start, next.goal, spec.radius};
  }
}

void Simulation::MoveAgents(double dt, double t) {
  m_registry.Each<ObstacleState>([&](engine::Entity, ObstacleState& obstacle) {
    if (obstacle.reacting == nullptr || !obstacle.present) return;
    const AgentSpec& spec = *obstacle.agent;
    obstacle.previous = obstacle.pose;
    // A velocity the physics world could not hold (no behaviour should give one) stands still.
    obstacle.velocity =
        engine::Representable(obstacle.planned) &&
                engine::Representable(obstacle.pose.Position() + dt * obstacle.planned)
            ? obstacle.planned
            : engine::Vec2{};
    const engine::Vec2 at = obstacle.pose.Position() + dt * obstacle.velocity;
    obstacle.pose = {at.x, at.y, 0.0};
    m_world.SetPose(obstacle.body, obstacle.pose, obstacle.velocity, 0.0);
    if (spec.track) {
      // A handed-over person leaves at the end of their recording once they are there too.
      if (t >= spec.track->times.back() && AtGoal(at, spec.track->points.back(), spec.radius)) {
        SetPresent(obstacle, false);
      }
      return;
    }
    // On to the next goal; after the last, back to the start if it loops, else stay.
    const std::size_t stops = spec.goals.size() + (spec.loop ? 1 : 0);
    const engine::Vec2 goal =
        obstacle.goal < spec.goals.size() ? spec.goals[obstacle.goal] : spec.start;
    if (AtGoal(at, goal, spec.radius) && (spec.loop || obstacle.goal + 1 < stops)) {
      obstacle.goal = (obstacle.goal + 1) % stops;
    }
  });
}

}  // namespace game
