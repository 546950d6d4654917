// method §3, eqs. 13-14 for several candidates at once, one per SIMD lane: every operation of the
// scalar rollout (rollout.cpp, RollOut with CircleSensor, Bug0Law, IntegrateEuler) in the same
// order, with SLEEF's deterministic functions (engine/elementary.h) in their vector form, so
// that each lane's outcome is the scalar one to the bit. Written once over an instruction set's
// operations S; included only by the kernels' own files (rollout_lanes_*.cpp), each built for
// its instruction set without fused multiply-adds. Everything here has internal linkage, so no
// code built for one instruction set is shared with files built for another.
#pragma once

#include "planners/dbug0/rollout_lanes.h"

namespace game::lanes {

namespace {

// What a kernel's file gives S:
//   V, M: a vector of S::kLanes doubles, a mask of as many lanes;
//   Set, Add, Sub, Mul, Div, Sqrt, Abs, Load, Store on V (IEEE, as the scalar operators);
//   Greater, AtMost, Less (ordered compares) to M; And, Or, Not, Bits (lane i is bit i) on M,
//   NoLanes and AllLanes;
//   Select(m, a, b): a in the lanes of m, else b;
//   Atan2, Cos, SinCos: SLEEF's deterministic u10 functions without FMA (engine/elementary.h).

constexpr double kPi = 0x1.921fb54442d18p+1;  // std::numbers::pi
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kThreePi = 3.0 * kPi;

template <typename S>
constexpr unsigned kAllBits = (1u << S::kLanes) - 1;

template <typename S>
bool None(typename S::M mask) {
  return S::Bits(mask) == 0;
}

// engine::WrapAngle in every lane: the same branches; the rare angle beyond 3 pi goes to the
// scalar function.
template <typename S>
typename S::V Wrap(typename S::V angle) {
  using V = typename S::V;
  using M = typename S::M;
  const V pi = S::Set(kPi), minusPi = S::Set(-kPi), twoPi = S::Set(kTwoPi);
  const M within = S::And(S::Greater(angle, minusPi), S::AtMost(angle, pi));
  if (S::Bits(within) == kAllBits<S>) return angle;
  const M up = S::And(S::Greater(angle, pi), S::AtMost(angle, S::Set(kThreePi)));
  const M down = S::And(S::Greater(angle, S::Set(-kThreePi)), S::AtMost(angle, minusPi));
  V wrapped = S::Select(up, S::Sub(angle, twoPi), angle);
  wrapped = S::Select(down, S::Add(angle, twoPi), wrapped);
  const M turned = S::Or(up, down);
  wrapped = S::Select(S::And(turned, S::AtMost(wrapped, minusPi)), S::Add(wrapped, twoPi), wrapped);
  if (const unsigned rest = S::Bits(S::Not(S::Or(within, turned))); rest != 0) {
    alignas(64) double lanes[kMaxLanes];
    S::Store(lanes, wrapped);
    for (int i = 0; i < S::kLanes; ++i) {
      if ((rest >> i) & 1) lanes[i] = WrapAngle(lanes[i]);
    }
    wrapped = S::Load(lanes);
  }
  return wrapped;
}

// std::clamp(value, low, high) and std::min, std::max as the standard library writes them.
template <typename S>
typename S::V Clamp(typename S::V value, typename S::V low, typename S::V high) {
  const typename S::V upper = S::Select(S::Less(high, value), high, value);
  return S::Select(S::Less(value, low), low, upper);
}
template <typename S>
typename S::V Min(typename S::V a, typename S::V b) {
  return S::Select(S::Less(b, a), b, a);
}
template <typename S>
typename S::V Max(typename S::V a, typename S::V b) {
  return S::Select(S::Less(a, b), b, a);
}

// game::WheelsFromTwist and the faster wheel's angular speed.
template <typename S>
struct Wheels {
  typename S::V left, right;
};
template <typename S>
Wheels<S> WheelsOf(typename S::V v, typename S::V omega, const Limits& l) {
  const typename S::V halfTrack = S::Set(l.axleLength / 2.0), radius = S::Set(l.wheelRadius);
  return {S::Div(S::Sub(v, S::Mul(omega, halfTrack)), radius),
          S::Div(S::Add(v, S::Mul(omega, halfTrack)), radius)};
}
template <typename S>
typename S::V FasterWheel(typename S::V v, typename S::V omega, const Limits& l) {
  const Wheels<S> wheels = WheelsOf<S>(v, omega, l);
  return Max<S>(S::Abs(wheels.left), S::Abs(wheels.right));
}

// game::ApplyLimits (kinematics.cpp), step by step: the commanded twist (v, omega) given the
// previous one (pv, pomega).
template <typename S>
void ApplyLimits(typename S::V& v, typename S::V& omega, typename S::V pv, typename S::V pomega,
                 const Limits& l, double dt) {
  using V = typename S::V;
  using M = typename S::M;
  const V wheelMax = S::Set(l.wheelSpeedMax);
  // 1. The motors.
  const V fastest = FasterWheel<S>(v, omega, l);
  const M over = S::Greater(fastest, wheelMax);
  const V scale = S::Div(wheelMax, fastest);
  v = S::Select(over, S::Mul(v, scale), v);
  omega = S::Select(over, S::Mul(omega, scale), omega);
  // 2. The speeds.
  v = Clamp<S>(v, S::Set(-l.vMax), S::Set(l.vMax));
  omega = Clamp<S>(omega, S::Set(-l.omegaMax), S::Set(l.omegaMax));
  // 3. What one tick can change.
  const V dv = S::Set(l.accelMax * dt), dw = S::Set(l.alphaMax * dt);
  v = Clamp<S>(v, S::Sub(pv, dv), S::Add(pv, dv));
  omega = Clamp<S>(omega, S::Sub(pomega, dw), S::Add(pomega, dw));
  // 4. Back off toward the previous twist until the faster wheel is at its limit.
  const M backOff = S::Greater(FasterWheel<S>(v, omega, l), wheelMax);
  if (None<S>(backOff)) return;
  const Wheels<S> from = WheelsOf<S>(pv, pomega, l), to = WheelsOf<S>(v, omega, l);
  V fraction = S::Set(1.0);
  const V froms[2] = {from.left, from.right}, tos[2] = {to.left, to.right};
  for (int wheel = 0; wheel < 2; ++wheel) {
    const V a = froms[wheel], b = tos[wheel];
    const M beyond = S::Greater(S::Abs(b), wheelMax);
    const V bound = S::Select(S::Greater(b, S::Set(0.0)), wheelMax, S::Set(-l.wheelSpeedMax));
    const V candidate = S::Div(S::Sub(bound, a), S::Sub(b, a));
    fraction = S::Select(beyond, Min<S>(fraction, candidate), fraction);
  }
  fraction = Clamp<S>(fraction, S::Set(0.0), S::Set(1.0));
  v = S::Select(backOff, S::Add(pv, S::Mul(fraction, S::Sub(v, pv))), v);
  omega = S::Select(backOff, S::Add(pomega, S::Mul(fraction, S::Sub(omega, pomega))), omega);
}

// rollout.cpp's SweptCircleHit in every lane: a the robot less the circle at the step's start,
// b the robot's travel less the circle's.
template <typename S>
typename S::M SweptHit(typename S::V ax, typename S::V ay, typename S::V bx, typename S::V by,
                       typename S::V contact) {
  using V = typename S::V;
  const V zero = S::Set(0.0);
  const V b2 = S::Add(S::Mul(bx, bx), S::Mul(by, by));
  const V dot = S::Add(S::Mul(ax, bx), S::Mul(ay, by));
  // -x is x * -1 to the bit; the lanes where b2 is 0 take s = 0 (their quotient is unused).
  const V s = S::Select(S::Greater(b2, zero),
                        Clamp<S>(S::Div(S::Mul(dot, S::Set(-1.0)), b2), zero, S::Set(1.0)), zero);
  const V qx = S::Add(ax, S::Mul(s, bx)), qy = S::Add(ay, S::Mul(s, by));
  return S::Less(S::Sqrt(S::Add(S::Mul(qx, qx), S::Mul(qy, qy))), contact);
}

// The nearest obstacle in range of each lane's position at row l (engine::FindNearestShape for
// circles: the first of the least distance), and, in the lanes of count, the collisions there
// (eq. 14) added to collisions; swept, those of the step from (fromX, fromY) too.
template <typename S>
struct Nearest {
  typename S::M found;
  typename S::V distance, x, y;
};

template <typename S>
Nearest<S> Measure(const Problem& p, int l, typename S::V px, typename S::V py, typename S::V fromX,
                   typename S::V fromY, typename S::M count, typename S::V& collisions) {
  using V = typename S::V;
  using M = typename S::M;
  const V zero = S::Set(0.0);
  Nearest<S> nearest{S::NoLanes(), zero, zero, zero};
  const double* xs = p.x + static_cast<long>(l) * p.obstacles;
  const double* ys = p.y + static_cast<long>(l) * p.obstacles;
  const V range = S::Set(p.sensorRange), robotRadius = S::Set(p.robotRadius), one = S::Set(1.0);
  const bool counting = !None<S>(count);
  for (int k = 0; k < p.obstacles; ++k) {
    const V cx = S::Set(xs[k]), cy = S::Set(ys[k]);
    const V dx = S::Sub(cx, px), dy = S::Sub(cy, py);
    const V core = S::Sqrt(S::Add(S::Mul(dx, dx), S::Mul(dy, dy)));
    if (counting) {
      const V contact = S::Set(p.contact[k]);
      M hit = S::Less(core, contact);
      if (p.swept) {
        const V cx0 = S::Set(xs[k - p.obstacles]), cy0 = S::Set(ys[k - p.obstacles]);
        const V ax = S::Sub(fromX, cx0), ay = S::Sub(fromY, cy0);
        const V bx = S::Sub(S::Sub(px, fromX), S::Sub(cx, cx0));
        const V by = S::Sub(S::Sub(py, fromY), S::Sub(cy, cy0));
        hit = S::Or(hit, SweptHit<S>(ax, ay, bx, by, contact));
      }
      hit = S::And(count, hit);
      collisions = S::Select(hit, S::Add(collisions, one), collisions);
    }
    const V radius = S::Set(p.radius[k]);
    const M inRange = S::Not(S::Greater(S::Sub(core, radius), range));
    const V distance = p.centre ? core : S::Sub(S::Sub(core, radius), robotRadius);
    const M better =
        S::And(inRange, S::Or(S::Not(nearest.found), S::Less(distance, nearest.distance)));
    nearest.distance = S::Select(better, distance, nearest.distance);
    nearest.x = S::Select(better, cx, nearest.x);
    nearest.y = S::Select(better, cy, nearest.y);
    nearest.found = S::Or(nearest.found, better);
  }
  return nearest;
}

// The first S::kLanes candidates of c into the same lanes of o.
template <typename S>
void RollOut(const Problem& p, const Candidates& c, Outcomes& o) {
  using V = typename S::V;
  using M = typename S::M;
  const V side = S::Load(c.side), g1 = S::Load(c.g1), g2 = S::Load(c.g2);
  const V limit = S::Load(c.limit);
  const V dMin = S::Set(p.dMin), dt = S::Set(p.dt), goalX = S::Set(p.goalX),
          goalY = S::Set(p.goalY);
  const V infinity = S::Set(__builtin_inf()), zero = S::Set(0.0);
  V x = S::Set(p.startX), y = S::Set(p.startY), theta = S::Set(p.startTheta);
  V appliedV = S::Set(p.startV), appliedOmega = S::Set(p.startOmega);
  V finalX = x, finalY = y, finalTheta = theta;
  V collisions = zero;
  M active = S::AllLanes();  // lanes whose collisions are still within their limit
  Nearest<S> nearest = Measure<S>(p, 0, x, y, x, y, S::NoLanes(), collisions);
  for (int l = 1; l <= p.steps && !None<S>(active); ++l) {
    // Bug0Law (method §2): d_obs > d_min drives to the goal, otherwise along the contour.
    const V sensed = S::Select(nearest.found, nearest.distance, infinity);
    const M goal = S::Greater(sensed, dMin);
    const M bearing = S::And(nearest.found, S::AtMost(nearest.distance, dMin));
    const V gx = S::Sub(goalX, x), gy = S::Sub(goalY, y);
    // One atan2 per lane: to the goal, or the bearing of the nearest obstacle.
    const V toY = S::Select(goal, gy, S::Sub(nearest.y, y));
    const V toX = S::Select(goal, gx, S::Sub(nearest.x, x));
    const V angle = S::Atan2(toY, toX);
    const V obstacleBearing = S::Select(bearing, angle, zero);
    const V contour = S::Add(obstacleBearing, S::Div(S::Mul(side, S::Set(kPi)), S::Set(2.0)));
    const V reference = S::Select(goal, angle, contour);
    const V goalGain = S::Div(S::Sqrt(S::Add(S::Mul(gx, gx), S::Mul(gy, gy))), S::Set(2.0));
    const V gain = S::Select(goal, p.capGoalGain ? Min<S>(goalGain, g1) : goalGain, g1);
    const V error = Wrap<S>(S::Sub(reference, theta));
    V v = S::Mul(gain, S::Abs(S::Cos(error)));
    V omega = S::Mul(g2, error);
    if (p.limits.any) ApplyLimits<S>(v, omega, appliedV, appliedOmega, p.limits, p.dt);  // Limited
    appliedV = v;
    appliedOmega = omega;
    // IntegrateEuler (method §1, eq. 8).
    V sin, cos;
    S::SinCos(theta, sin, cos);
    const V fromX = x, fromY = y;
    x = S::Add(x, S::Mul(S::Mul(v, cos), dt));
    y = S::Add(y, S::Mul(S::Mul(v, sin), dt));
    theta = Wrap<S>(S::Add(theta, S::Mul(omega, dt)));
    // eq. 14 at t + l dt, and the sensing of the next step.
    nearest = Measure<S>(p, l, x, y, fromX, fromY, active, collisions);
    finalX = S::Select(active, x, finalX);
    finalY = S::Select(active, y, finalY);
    finalTheta = S::Select(active, theta, finalTheta);
    active = S::And(active, S::Not(S::Greater(collisions, limit)));
  }
  S::Store(o.x, finalX);
  S::Store(o.y, finalY);
  S::Store(o.theta, finalTheta);
  S::Store(o.collisions, collisions);
  const unsigned stillActive = S::Bits(active);
  for (int i = 0; i < S::kLanes; ++i) o.stopped[i] = ((stillActive >> i) & 1) == 0;
}

}  // namespace

}  // namespace game::lanes
