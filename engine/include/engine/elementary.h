// The elementary functions of everything a robot's motion depends on (the Bug0 law, the Euler
// step, bearings): SLEEF's deterministic ones without FMA ("cinz", at most 1 ulp), whose result
// is the same bits in scalar form and in every vector width on any x86-64. That lets D-Bug0
// evaluate candidates in SIMD lanes and still drive them exactly as the live robot drives.
#pragma once

#include <sleef.h>

namespace engine {

/// Which functions these are, as a recording's header names them: a recording made with other
/// functions (glibc's, before this header) cannot be re-simulated to the bit.
inline constexpr char kElementaryFunctions[] = "SLEEF 3.5 cinz u10";

inline double Cos(double x) { return Sleef_cinz_cosd1_u10purec(x); }
inline double Atan2(double y, double x) { return Sleef_cinz_atan2d1_u10purec(y, x); }

/// sin x and cos x.
struct SineCosine {
  double sin, cos;
};
inline SineCosine SinCos(double x) {
  const Sleef_double_2 both = Sleef_cinz_sincosd1_u10purec(x);
  return {both.x, both.y};
}

}  // namespace engine
