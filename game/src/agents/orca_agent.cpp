// `orca`: each agent runs ORCA (van den Berg et al. 2011) as CrowdNav's humans do (Chen et al.,
// "Crowd-Robot Interaction", ICRA 2019, with RVO2's parameters there): reciprocal with the
// agents and robots it sees (each takes half of the avoidance, as RVO2 assumes of every
// neighbour), all of it for what does not react, and hard lines for polygons and the map.
#include <algorithm>
#include <vector>

#include "game/agents/agents.h"
#include "game/core/settings_table.h"
#include "game/robot/orca_solver.h"

namespace game {
namespace {

// RVO2's parameters as CrowdNav sets them for its humans.
struct OrcaAgent {
  double neighbourDistance = 10.0;  ///< m, centre to centre
  int maxNeighbours = 10;
  double timeHorizon = 5.0;           ///< s
  double timeHorizonObstacles = 5.0;  ///< s
  double safetySpace = 0.0;           ///< m added to the radius
  double radiusPadding = 0.0;         ///< m added to its radius and to each neighbour's
};

using O = OrcaAgent;
const ParameterTable<O> kParameters({
    bind::Real<O>("neighbour_distance", &O::neighbourDistance, 0.0, 1e3,
                  "agents and robots nearer than this (centre to centre) are avoided, m", "", true),
    bind::Integer<O>("max_neighbours", &O::maxNeighbours, 0, 1000,
                     "at most this many of them, the nearest"),
    bind::Real<O>("time_horizon", &O::timeHorizon, 0.0, 1e3,
                  "how far ahead collisions with agents and robots are avoided, s", "", true),
    bind::Real<O>("time_horizon_obstacles", &O::timeHorizonObstacles, 0.0, 1e3,
                  "how far ahead collisions with obstacles and the map are avoided, s", "", true),
    bind::Real<O>("safety_space", &O::safetySpace, 0.0, 10.0,
                  "added to the agent's radius when it avoids, m"),
    bind::Real<O>("radius_padding", &O::radiusPadding, 0.0, 10.0,
                  "added to the agent's radius and to each agent's and robot's it avoids, m "
                  "(CrowdNav's RVO2 simulations pad every radius by 0.01 m, orca.py)"),
});

engine::Vec2 Velocity(const AgentInput& input) {
  const OrcaAgent& p = ParametersOf<OrcaAgent>(input);
  const double horizon = p.timeHorizon;
  const double obstacleHorizon = p.timeHorizonObstacles;
  const double neighbourDistance = p.neighbourDistance;
  const auto most = static_cast<std::size_t>(p.maxNeighbours);
  const double maxSpeed = input.spec->preferredSpeed;
  const OrcaBody self{input.position, input.velocity,
                      input.spec->radius + p.safetySpace + p.radiusPadding};

  // Kept from call to call on each thread: a tick of a crowd allocates none of them.
  thread_local std::vector<OrcaLine> lines;
  thread_local std::vector<OrcaPolygon> polygons;
  thread_local std::vector<std::pair<double, std::size_t>> near;
  lines.clear(), polygons.clear(), near.clear();
  // RVO2's range for obstacles: what the agent can reach within the obstacle horizon.
  const double reach = obstacleHorizon * maxSpeed + self.radius;
  for (const AgentObstacle& obstacle : input.obstacles) {
    for (engine::ShapePiece& piece :
         engine::NearbyPieces(self.position, *obstacle.shape, obstacle.pose, reach)) {
      polygons.push_back({std::move(piece.vertices), obstacle.velocity});
    }
  }
  OrcaPolygonLines(self, polygons, obstacleHorizon, lines);
  const std::size_t hard = lines.size();
  for (const AgentObstacle& obstacle : input.obstacles) {
    const double radius = engine::CoreRadius(*obstacle.shape);
    if (radius <= 0.0) continue;
    const double gap = engine::Distance(self.position, obstacle.pose.Position()) - radius;
    if (gap - self.radius > reach) continue;
    lines.push_back(OrcaHalfPlane(self, {obstacle.pose.Position(), obstacle.velocity, radius},
                                  obstacleHorizon, input.dt, 1.0));
  }
  // The nearest max_neighbours within neighbour_distance (centre to centre), as RVO2 keeps
  // them; ties by order, so the choice is deterministic.
  for (std::size_t k = 0; k < input.neighbours.size(); ++k) {
    const double distance = engine::Distance(self.position, input.neighbours[k].position);
    if (distance < neighbourDistance) near.emplace_back(distance, k);
  }
  std::sort(near.begin(), near.end());
  if (near.size() > most) near.resize(most);
  for (const auto& [distance, k] : near) {
    const AgentNeighbour& other = input.neighbours[k];
    lines.push_back(OrcaHalfPlane(self,
                                  {other.position, other.velocity, other.radius + p.radiusPadding},
                                  horizon, input.dt, other.reacts ? 0.5 : 1.0));
  }
  return SolveOrca(lines, maxSpeed, PreferredVelocity(input), hard).velocity;
}

[[maybe_unused]] const bool kRegistered = RegisterAgentBehaviour({
    .name = "orca",
    .summary = "ORCA among agents, robots it sees and obstacles (CrowdNav's humans)",
    .parameters = kParameters.Specs(),
    .velocity = Velocity,
    .read = ReadOnce(kParameters),
});

}  // namespace
}  // namespace game
