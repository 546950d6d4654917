// Optimal Reciprocal Collision Avoidance (J. van den Berg, S. J. Guy, M. Lin, D. Manocha,
// "Reciprocal n-Body Collision Avoidance", Robotics Research, STAR 70, 2011): the half-planes of
// velocities that avoid each neighbour for a time horizon, and the velocity nearest the
// preferred one that they all allow, found by an incremental 2-D linear program, or, when no
// velocity satisfies them all, the one that violates the worst of them least (the paper's 3-D
// linear program). Holonomic and generic: the robot's ORCA planner (game/planners/orca.h) and
// the ORCA agents (game/src/agents/orca_agent.cpp) use it.
#pragma once

#include <span>
#include <vector>

#include "engine/math.h"

namespace game {

/// A disc moving at a velocity (position m, velocity m/s, radius m).
struct OrcaBody {
  engine::Vec2 position;
  engine::Vec2 velocity;
  double radius = 0.0;
};

/// The half-plane of velocities left of the directed line through point along direction (unit).
struct OrcaLine {
  engine::Vec2 point;
  engine::Vec2 direction;
};

/// The ORCA half-plane of self's velocities for avoiding other for timeHorizon seconds
/// (paper, sec. 4): u is the smallest change of the relative velocity that leaves the truncated
/// velocity obstacle, n its outward normal, and self takes `responsibility` of it (1/2 when
/// other runs ORCA too, 1 when other does not react). Bodies that already overlap are pushed
/// apart within dt.
OrcaLine OrcaHalfPlane(const OrcaBody& self, const OrcaBody& other, double timeHorizon, double dt,
                       double responsibility);

/// What the linear programs found.
struct OrcaSolution {
  engine::Vec2 velocity;
  bool feasible = true;  ///< false: no velocity within maxSpeed satisfied every half-plane
};

/// A convex polygon obstacle: its vertices counter-clockwise (world frame), translating at
/// velocity.
struct OrcaPolygon {
  std::vector<engine::Vec2> vertices;
  engine::Vec2 velocity;
};

/// The half-planes of self's velocities that avoid the polygons for timeHorizon seconds: each
/// edge's truncated velocity obstacle (legs from its vertices, the cut-off segment between
/// them), as RVO2 builds its static obstacles' lines (van den Berg et al., RVO2 Library 2.0,
/// Agent::computeNewVelocity; sec. 6 of the paper), edges nearest first, and none for an edge
/// that the lines already in `lines` exclude. Appended to lines.
void OrcaPolygonLines(const OrcaBody& self, std::span<const OrcaPolygon> polygons,
                      double timeHorizon, std::vector<OrcaLine>& lines);

/// The velocity within maxSpeed that satisfies every half-plane and is nearest preferred
/// (paper, sec. 5.2); if there is none, the one that minimises the largest distance by which it
/// violates a half-plane (sec. 5.3), the first hardLines (obstacles', which stopping satisfies)
/// kept satisfied as RVO2 keeps them.
OrcaSolution SolveOrca(std::span<const OrcaLine> lines, double maxSpeed, engine::Vec2 preferred,
                       std::size_t hardLines = 0);

}  // namespace game
