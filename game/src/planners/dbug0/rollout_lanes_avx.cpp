// D-Bug0's rollouts 4 at a time, one per AVX lane (rollout_lanes_kernel.h), for CPUs without
// AVX-512. Built with -mavx and without fused multiply-adds (-ffp-contract=off); see
// rollout_lanes.h for what it may include.
#include <immintrin.h>
#include <sleef.h>

#include "planners/dbug0/rollout_lanes_kernel.h"

namespace game::lanes {

namespace {

struct Avx {
  using V = __m256d;
  using M = __m256d;  // all ones in a lane that is set, all zeros in one that is not
  static constexpr int kLanes = 4;

  static V Set(double value) { return _mm256_set1_pd(value); }
  static V Load(const double* from) { return _mm256_loadu_pd(from); }
  static void Store(double* to, V a) { _mm256_storeu_pd(to, a); }
  static V Add(V a, V b) { return _mm256_add_pd(a, b); }
  static V Sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V Div(V a, V b) { return _mm256_div_pd(a, b); }
  static V Sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V Abs(V a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }  // clears the sign
  static M Greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static M AtMost(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static M Less(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static M And(M a, M b) { return _mm256_and_pd(a, b); }
  static M Or(M a, M b) { return _mm256_or_pd(a, b); }
  static M Not(M a) { return _mm256_xor_pd(a, AllLanes()); }
  static M NoLanes() { return _mm256_setzero_pd(); }
  static M AllLanes() { return _mm256_castsi256_pd(_mm256_set1_epi64x(-1)); }
  static unsigned Bits(M a) { return static_cast<unsigned>(_mm256_movemask_pd(a)); }
  static V Select(M m, V a, V b) { return _mm256_blendv_pd(b, a, m); }
  static V Atan2(V y, V x) { return Sleef_cinz_atan2d4_u10avx(y, x); }
  static V Cos(V a) { return Sleef_cinz_cosd4_u10avx(a); }
  static void SinCos(V a, V& sin, V& cos) {
    const Sleef___m256d_2 both = Sleef_cinz_sincosd4_u10avx(a);
    sin = both.x;
    cos = both.y;
  }
};

}  // namespace

void RollOut4Avx(const Problem& problem, const Candidates& candidates, Outcomes& outcomes) {
  RollOut<Avx>(problem, candidates, outcomes);
}

}  // namespace game::lanes
