// The one source of randomness: a seeded engine passed in explicitly. Distributions are
// written here, not taken from <random>, whose distributions differ between standard
// libraries; std::mt19937_64's output sequence is fixed by the C++ standard.
#pragma once

#include <cstdint>
#include <random>

namespace game {

/// A seeded random engine with portable uniform draws.
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}

  /// A double uniform in [0, 1), from the top 53 bits of one draw.
  double Uniform01() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }

  /// A double uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  /// An integer uniform in [0, n), n > 0, without modulo bias (rejection sampling).
  std::uint64_t Below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t draw;
    do {
      draw = m_engine();
    } while (draw >= limit);
    return draw % n;
  }

 private:
  std::mt19937_64 m_engine;
};

}  // namespace game
