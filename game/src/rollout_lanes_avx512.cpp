// spec 3, eqs. 13-14 for 8 candidates at once, one per AVX-512 lane: every operation of the
// scalar rollout (rollout.cpp, RollOut with CircleSensor, Bug0Law, IntegrateEuler) in the same
// order, with SLEEF's deterministic functions (engine/elementary.h) in their 8-lane form, so that
// each lane's outcome is the scalar one to the bit. Built with -mavx512f and without fused
// multiply-adds (-ffp-contract=off); see rollout_lanes.h for what it may include.
#include <immintrin.h>
#include <sleef.h>

#include "rollout_lanes.h"

namespace game::lanes {

namespace {

using V = __m512d;
using M = __mmask8;

constexpr double kPi = 0x1.921fb54442d18p+1;  // std::numbers::pi
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kThreePi = 3.0 * kPi;
constexpr M kAll = 0xFF;

V Set(double value) { return _mm512_set1_pd(value); }
M Greater(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
M AtMost(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
M Less(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
// _mm512_sqrt_pd merges into an undefined vector, which GCC 12 warns of; this merges into zeros.
V Sqrt(V a) { return _mm512_mask_sqrt_pd(_mm512_setzero_pd(), kAll, a); }

// engine::WrapAngle in every lane: the same branches; the rare angle beyond 3 pi goes to the
// scalar function.
V Wrap(V angle) {
  const M within = Greater(angle, Set(-kPi)) & AtMost(angle, Set(kPi));
  if (within == kAll) return angle;
  const M up = Greater(angle, Set(kPi)) & AtMost(angle, Set(kThreePi));
  const M down = Greater(angle, Set(-kThreePi)) & AtMost(angle, Set(-kPi));
  V wrapped = _mm512_mask_sub_pd(angle, up, angle, Set(kTwoPi));
  wrapped = _mm512_mask_add_pd(wrapped, down, angle, Set(kTwoPi));
  const M turned = up | down;
  wrapped =
      _mm512_mask_add_pd(wrapped, _mm512_mask_cmp_pd_mask(turned, wrapped, Set(-kPi), _CMP_LE_OQ),
                         wrapped, Set(kTwoPi));
  if (const M rest = static_cast<M>(~(within | turned)); rest != 0) {
    alignas(64) double lanes[kMaxLanes];
    _mm512_store_pd(lanes, wrapped);
    for (int i = 0; i < kMaxLanes; ++i) {
      if ((rest >> i) & 1) lanes[i] = WrapAngle(lanes[i]);
    }
    wrapped = _mm512_load_pd(lanes);
  }
  return wrapped;
}

// std::clamp(value, low, high) and std::min, std::max as the standard library writes them.
V Clamp(V value, V low, V high) {
  const V upper = _mm512_mask_mov_pd(value, Less(high, value), high);
  return _mm512_mask_mov_pd(upper, Less(value, low), low);
}
V Min(V a, V b) { return _mm512_mask_mov_pd(a, Less(b, a), b); }
V Max(V a, V b) { return _mm512_mask_mov_pd(a, Less(a, b), b); }

// game::WheelsFromTwist and the faster wheel's angular speed.
struct Wheels {
  V left, right;
};
Wheels WheelsOf(V v, V omega, const Limits& l) {
  const V halfTrack = Set(l.axleLength / 2.0), radius = Set(l.wheelRadius);
  return {_mm512_div_pd(_mm512_sub_pd(v, _mm512_mul_pd(omega, halfTrack)), radius),
          _mm512_div_pd(_mm512_add_pd(v, _mm512_mul_pd(omega, halfTrack)), radius)};
}
V FasterWheel(V v, V omega, const Limits& l) {
  const Wheels wheels = WheelsOf(v, omega, l);
  return Max(_mm512_abs_pd(wheels.left), _mm512_abs_pd(wheels.right));
}

// game::ApplyLimits (kinematics.cpp), step by step: the commanded twist (v, omega) given the
// previous one (pv, pomega).
void ApplyLimits(V& v, V& omega, V pv, V pomega, const Limits& l, double dt) {
  const V wheelMax = Set(l.wheelSpeedMax);
  // 1. The motors.
  const V fastest = FasterWheel(v, omega, l);
  const M over = Greater(fastest, wheelMax);
  const V scale = _mm512_div_pd(wheelMax, fastest);
  v = _mm512_mask_mul_pd(v, over, v, scale);
  omega = _mm512_mask_mul_pd(omega, over, omega, scale);
  // 2. The speeds.
  v = Clamp(v, Set(-l.vMax), Set(l.vMax));
  omega = Clamp(omega, Set(-l.omegaMax), Set(l.omegaMax));
  // 3. What one tick can change.
  const V dv = Set(l.accelMax * dt), dw = Set(l.alphaMax * dt);
  v = Clamp(v, _mm512_sub_pd(pv, dv), _mm512_add_pd(pv, dv));
  omega = Clamp(omega, _mm512_sub_pd(pomega, dw), _mm512_add_pd(pomega, dw));
  // 4. Back off toward the previous twist until the faster wheel is at its limit.
  const M backOff = Greater(FasterWheel(v, omega, l), wheelMax);
  if (backOff == 0) return;
  const Wheels from = WheelsOf(pv, pomega, l), to = WheelsOf(v, omega, l);
  V fraction = Set(1.0);
  const V froms[2] = {from.left, from.right}, tos[2] = {to.left, to.right};
  for (int wheel = 0; wheel < 2; ++wheel) {
    const V a = froms[wheel], b = tos[wheel];
    const M beyond = Greater(_mm512_abs_pd(b), wheelMax);
    const V bound = _mm512_mask_mov_pd(Set(-l.wheelSpeedMax), Greater(b, Set(0.0)), wheelMax);
    const V candidate = _mm512_div_pd(_mm512_sub_pd(bound, a), _mm512_sub_pd(b, a));
    fraction = _mm512_mask_mov_pd(fraction, beyond, Min(fraction, candidate));
  }
  fraction = Clamp(fraction, Set(0.0), Set(1.0));
  v = _mm512_mask_add_pd(v, backOff, pv, _mm512_mul_pd(fraction, _mm512_sub_pd(v, pv)));
  omega = _mm512_mask_add_pd(omega, backOff, pomega,
                             _mm512_mul_pd(fraction, _mm512_sub_pd(omega, pomega)));
}

// The nearest obstacle in range of each lane's position at row l (engine::FindNearestShape for
// circles: the first of the least distance), and, when count is set, the collisions there
// (eq. 14) added to collisions in the lanes of count.
struct Nearest {
  M found = 0;
  V distance = Set(0.0), x = Set(0.0), y = Set(0.0);
};

Nearest Measure(const Problem& p, int l, V px, V py, M count, V& collisions) {
  Nearest nearest;
  const double* xs = p.x + static_cast<long>(l) * p.obstacles;
  const double* ys = p.y + static_cast<long>(l) * p.obstacles;
  const V range = Set(p.sensorRange), robotRadius = Set(p.robotRadius), one = Set(1.0);
  for (int k = 0; k < p.obstacles; ++k) {
    const V cx = Set(xs[k]), cy = Set(ys[k]);
    const V dx = _mm512_sub_pd(cx, px), dy = _mm512_sub_pd(cy, py);
    const V core = Sqrt(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)));
    if (count != 0) {
      const M hit = _mm512_mask_cmp_pd_mask(count, core, Set(p.contact[k]), _CMP_LT_OQ);
      collisions = _mm512_mask_add_pd(collisions, hit, collisions, one);
    }
    const V radius = Set(p.radius[k]);
    const M inRange = static_cast<M>(~Greater(_mm512_sub_pd(core, radius), range));
    const V distance = p.centre ? core : _mm512_sub_pd(_mm512_sub_pd(core, radius), robotRadius);
    const M better = inRange & static_cast<M>(~nearest.found | Less(distance, nearest.distance));
    nearest.distance = _mm512_mask_mov_pd(nearest.distance, better, distance);
    nearest.x = _mm512_mask_mov_pd(nearest.x, better, cx);
    nearest.y = _mm512_mask_mov_pd(nearest.y, better, cy);
    nearest.found |= better;
  }
  return nearest;
}

}  // namespace

void RollOut8(const Problem& p, const Candidates& c, Outcomes& o) {
  const V side = _mm512_loadu_pd(c.side), g1 = _mm512_loadu_pd(c.g1), g2 = _mm512_loadu_pd(c.g2);
  const V limit = _mm512_loadu_pd(c.limit);
  const V dMin = Set(p.dMin), dt = Set(p.dt), goalX = Set(p.goalX), goalY = Set(p.goalY);
  const V infinity = Set(__builtin_inf());
  V x = Set(p.startX), y = Set(p.startY), theta = Set(p.startTheta);
  V appliedV = Set(p.startV), appliedOmega = Set(p.startOmega);
  V finalX = x, finalY = y, finalTheta = theta;
  V collisions = _mm512_setzero_pd();
  M active = kAll;  // lanes whose collisions are still within their limit
  Nearest nearest = Measure(p, 0, x, y, 0, collisions);
  for (int l = 1; l <= p.steps && active != 0; ++l) {
    // Bug0Law (spec 2): d_obs > d_min drives to the goal, otherwise along the contour.
    const V sensed = _mm512_mask_mov_pd(infinity, nearest.found, nearest.distance);
    const M goal = Greater(sensed, dMin);
    const M bearing = nearest.found & AtMost(nearest.distance, dMin);
    const V gx = _mm512_sub_pd(goalX, x), gy = _mm512_sub_pd(goalY, y);
    // One atan2 per lane: to the goal, or the bearing of the nearest obstacle.
    const V toY = _mm512_mask_mov_pd(_mm512_sub_pd(nearest.y, y), goal, gy);
    const V toX = _mm512_mask_mov_pd(_mm512_sub_pd(nearest.x, x), goal, gx);
    const V angle = Sleef_cinz_atan2d8_u10avx512fnofma(toY, toX);
    const V obstacleBearing = _mm512_maskz_mov_pd(bearing, angle);
    const V contour =
        _mm512_add_pd(obstacleBearing, _mm512_div_pd(_mm512_mul_pd(side, Set(kPi)), Set(2.0)));
    const V reference = _mm512_mask_mov_pd(contour, goal, angle);
    const V goalGain =
        _mm512_div_pd(Sqrt(_mm512_add_pd(_mm512_mul_pd(gx, gx), _mm512_mul_pd(gy, gy))), Set(2.0));
    const V gain = _mm512_mask_mov_pd(g1, goal, goalGain);
    const V error = Wrap(_mm512_sub_pd(reference, theta));
    V v = _mm512_mul_pd(gain, _mm512_abs_pd(Sleef_cinz_cosd8_u10avx512fnofma(error)));
    V omega = _mm512_mul_pd(g2, error);
    if (p.limits.any) ApplyLimits(v, omega, appliedV, appliedOmega, p.limits, p.dt);  // Limited
    appliedV = v;
    appliedOmega = omega;
    // IntegrateEuler (spec 1, eq. 8).
    const Sleef___m512d_2 heading = Sleef_cinz_sincosd8_u10avx512fnofma(theta);
    x = _mm512_add_pd(x, _mm512_mul_pd(_mm512_mul_pd(v, heading.y), dt));
    y = _mm512_add_pd(y, _mm512_mul_pd(_mm512_mul_pd(v, heading.x), dt));
    theta = Wrap(_mm512_add_pd(theta, _mm512_mul_pd(omega, dt)));
    // eq. 14 at t + l dt, and the sensing of the next step.
    nearest = Measure(p, l, x, y, active, collisions);
    finalX = _mm512_mask_mov_pd(finalX, active, x);
    finalY = _mm512_mask_mov_pd(finalY, active, y);
    finalTheta = _mm512_mask_mov_pd(finalTheta, active, theta);
    active &= static_cast<M>(~Greater(collisions, limit));
  }
  _mm512_storeu_pd(o.x, finalX);
  _mm512_storeu_pd(o.y, finalY);
  _mm512_storeu_pd(o.theta, finalTheta);
  _mm512_storeu_pd(o.collisions, collisions);
  for (int i = 0; i < kMaxLanes; ++i) o.stopped[i] = ((active >> i) & 1) == 0;
}

}  // namespace game::lanes
