// D-Bug0's rollouts 8 at a time, one per AVX-512 lane (rollout_lanes_kernel.h). Built with
// -mavx512f and without fused multiply-adds (-ffp-contract=off); see rollout_lanes.h for what it
// may include.
#include <immintrin.h>
#include <sleef.h>

#include "planners/dbug0/rollout_lanes_kernel.h"

namespace game::lanes {

namespace {

struct Avx512 {
  using V = __m512d;
  using M = __mmask8;
  static constexpr int kLanes = 8;

  static V Set(double value) { return _mm512_set1_pd(value); }
  static V Load(const double* from) { return _mm512_loadu_pd(from); }
  static void Store(double* to, V a) { _mm512_storeu_pd(to, a); }
  static V Add(V a, V b) { return _mm512_add_pd(a, b); }
  static V Sub(V a, V b) { return _mm512_sub_pd(a, b); }
  static V Mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V Div(V a, V b) { return _mm512_div_pd(a, b); }
  // _mm512_sqrt_pd merges into an undefined vector, which GCC 12 warns of; this merges into
  // zeros.
  static V Sqrt(V a) { return _mm512_mask_sqrt_pd(_mm512_setzero_pd(), AllLanes(), a); }
  static V Abs(V a) { return _mm512_abs_pd(a); }
  static M Greater(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
  static M AtMost(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
  static M Less(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static M And(M a, M b) { return a & b; }
  static M Or(M a, M b) { return a | b; }
  static M Not(M a) { return static_cast<M>(~a); }
  static M NoLanes() { return 0; }
  static M AllLanes() { return 0xFF; }
  static unsigned Bits(M a) { return a; }
  static V Select(M m, V a, V b) { return _mm512_mask_mov_pd(b, m, a); }
  static V Atan2(V y, V x) { return Sleef_cinz_atan2d8_u10avx512fnofma(y, x); }
  static V Cos(V a) { return Sleef_cinz_cosd8_u10avx512fnofma(a); }
  static void SinCos(V a, V& sin, V& cos) {
    const Sleef___m512d_2 both = Sleef_cinz_sincosd8_u10avx512fnofma(a);
    sin = both.x;
    cos = both.y;
  }
};

}  // namespace

void RollOut8Avx512(const Problem& problem, const Candidates& candidates, Outcomes& outcomes) {
  RollOut<Avx512>(problem, candidates, outcomes);
}

}  // namespace game::lanes
