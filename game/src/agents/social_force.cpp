// `social_force`: D. Helbing and P. Molnar, "Social force model for pedestrian dynamics",
// Phys. Rev. E 51(5), 4282-4286, 1995. An agent accelerates toward its preferred velocity and
// is pushed off other pedestrians (the agents and robots it sees) and off obstacles by
// exponential potentials; the default parameters are the paper's.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "game/agents/agents.h"
#include "game/core/settings_table.h"

namespace game {
namespace {

// The repulsion of pedestrian b on a, -grad V_ab(b(r)) with V_ab(b) = V0 exp(-b / sigma) and
// 2b = sqrt((|r| + |r - s|)^2 - |s|^2), r = r_a - r_b, s = v_b dt the step b is about to make
// (paper, eqs. 3-4); the gradient in closed form.
engine::Vec2 PedestrianRepulsion(engine::Vec2 r, engine::Vec2 s, double v0, double sigma) {
  const engine::Vec2 rs = r - s;
  const double l1 = engine::Length(r), l2 = engine::Length(rs), step = engine::Length(s);
  if (l1 == 0.0) return {};
  const double sum = l1 + l2;
  const double b = 0.5 * std::sqrt(std::max(0.0, sum * sum - step * step));
  const engine::Vec2 unit1 = (1.0 / l1) * r;
  const engine::Vec2 unit2 = l2 > 0.0 ? (1.0 / l2) * rs : engine::Vec2{};
  // On the segment b sweeps (b = 0) the gradient is unbounded: push straight away with the
  // potential's slope there, and let the speed limit bound the result.
  if (b < 1e-9) return (v0 / sigma) * unit1;
  return (v0 / sigma) * std::exp(-b / sigma) * (sum / (4.0 * b)) * (unit1 + unit2);
}

// The model's parameters (block `parameters` of an agent); defaults the paper's.
struct SocialForce {
  double tau = 0.5;                                       ///< s
  double v0 = 2.1;                                        ///< m^2/s^2
  double sigma = 0.3;                                     ///< m
  double stepTime = 2.0;                                  ///< s, the paper's delta t
  double u0 = 10.0;                                       ///< m^2/s^2
  double r = 0.2;                                         ///< m
  double fieldOfView = 200.0 * std::numbers::pi / 180.0;  ///< rad, 2 phi
  double outsideWeight = 0.5;                             ///< c
  double maxSpeedFactor = 1.3;                            ///< of the preferred speed (eq. 9)
};

using F = SocialForce;
const ParameterTable<F> kParameters({
    bind::Real<F>("tau", &F::tau, 0.0, 100.0, "relaxation time toward the preferred velocity, s",
                  "", true),
    bind::Real<F>("v0", &F::v0, 0.0, 1e3, "strength of the repulsion between pedestrians, m^2/s^2"),
    bind::Real<F>("sigma", &F::sigma, 0.0, 100.0, "range of the repulsion between pedestrians, m",
                  "", true),
    bind::Real<F>("step_time", &F::stepTime, 0.0, 100.0,
                  "how far ahead another's step is taken into account (the paper's delta t), s"),
    bind::Real<F>("u0", &F::u0, 0.0, 1e3, "strength of the repulsion of obstacles, m^2/s^2"),
    bind::Real<F>("r", &F::r, 0.0, 100.0, "range of the repulsion of obstacles, m", "", true),
    bind::Real<F>("field_of_view", &F::fieldOfView, 0.0, 2.0 * std::numbers::pi,
                  "angle about the walking direction in which others count fully (2 phi), rad"),
    bind::Real<F>("outside_weight", &F::outsideWeight, 0.0, 1.0,
                  "weight of the repulsion of those outside the field of view (c)"),
    bind::Real<F>("max_speed_factor", &F::maxSpeedFactor, 1.0, 10.0,
                  "the speed limit as a multiple of the preferred speed"),
});

engine::Vec2 Velocity(const AgentInput& input) {
  const SocialForce& p = ParametersOf<SocialForce>(input);
  const double tau = p.tau, v0 = p.v0, sigma = p.sigma;
  const double stepTime = p.stepTime, u0 = p.u0, range = p.r;
  const double cosPhi = std::cos(p.fieldOfView / 2.0);
  const double outside = p.outsideWeight;
  // The driving term toward the preferred velocity (eq. 2).
  engine::Vec2 force = (1.0 / tau) * (PreferredVelocity(input) - input.velocity);
  const engine::Vec2 heading = PreferredVelocity(input);
  const double headingLength = engine::Length(heading);
  for (const AgentNeighbour& other : input.neighbours) {
    const engine::Vec2 push =
        PedestrianRepulsion(input.position - other.position, stepTime * other.velocity, v0, sigma);
    // Full weight for what is in the field of view, w(e, -f) of eq. 5; the desired direction
    // is that of the preferred velocity (none at the goal: everything counts fully).
    const double along = -(heading.x * push.x + heading.y * push.y);
    const bool inSight =
        headingLength == 0.0 || along >= headingLength * engine::Length(push) * cosPhi;
    force = force + (inSight ? 1.0 : outside) * push;
  }
  // Obstacles: U(d) = U0 exp(-d / R) of the distance to the nearest point of each (eq. 6).
  for (const AgentObstacle& obstacle : input.obstacles) {
    const engine::ShapeMeasure nearest = engine::MeasureShape(
        input.position, 0.0, *obstacle.shape, obstacle.pose, engine::DistanceMode::Surface);
    const engine::Vec2 away = input.position - nearest.closestPoint;
    const double d = engine::Length(away);
    if (d == 0.0) continue;
    // Inside an obstacle the nearest surface point is ahead of the way out, not behind.
    const double sign = nearest.distance < 0.0 ? -1.0 : 1.0;
    force = force + (sign * (u0 / range) * std::exp(-d / range) / d) * away;
  }
  engine::Vec2 velocity = input.velocity + input.dt * force;
  // The speed limit (eq. 9's v_max = 1.3 v0 by default).
  const double most = p.maxSpeedFactor * input.spec->preferredSpeed;
  if (const double speed = engine::Length(velocity); speed > most) {
    velocity = (most / speed) * velocity;
  }
  return velocity;
}

[[maybe_unused]] const bool kRegistered = RegisterAgentBehaviour({
    .name = "social_force",
    .summary = "Helbing and Molnar's social force model (1995), with the paper's parameters",
    .parameters = kParameters.Specs(),
    .velocity = Velocity,
    .read = ReadOnce(kParameters),
});

}  // namespace
}  // namespace game
